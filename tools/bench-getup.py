#!/usr/bin/python3
"""Get-up harness: runs a get-up motion after the lay-down motion of its side, over
--poses lying poses varied by perturbing every lay-down target by up to --perturb-deg (pose i
draws with trial seed --seed + i), and prints per side the success rate, the median and worst
get-up time (agent/README.md "Getting up": from the get-up's start until the robot is upright
and then stands still for 2 s) and how the robot lay; with --retries, how many runs gave no figures
and why (a pose is then run again). Exits 1 when a side gets up from fewer
than --min-success of its poses or its worst success takes more than --max-time-s.

  /usr/bin/python3 tools/bench-getup.py --poses 20 --seed 1

Our server by default (gaitforge-trial); with --server-command, another SimSpark server started
fresh per trial (as tools/bench-carry-over.py does: {agent_port} and {monitor_port} become free
ports) with gaitforge-agent connecting to it, the same trial."""
import argparse
import importlib.util
import re
import statistics
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

TOOLS = Path(__file__).resolve().parent
SIDES = ("front", "back")


def carry_over():
    """tools/bench-carry-over.py as a module: how it starts, waits for and stops another server."""
    spec = importlib.util.spec_from_file_location("bench_carry_over", TOOLS / "bench-carry-over.py")
    module = importlib.util.module_from_spec(spec)
    sys.path.insert(0, str(TOOLS))
    spec.loader.exec_module(module)
    return module


def motion_text(motion):
    """The motion file without its [trial] and [fitness] tables, its family path made absolute."""
    kept = []
    for section in re.split(r"(?m)^(?=\[)", motion.read_text()):
        if not re.match(r"\[(trial|fitness)\]\s*$", section.splitlines()[0] if section else ""):
            kept.append(section)
    text = "".join(kept)
    family = re.search(r'(?m)^family\s*=\s*"([^"]*)"', text)
    if family:
        path = (motion.parent / family.group(1)).resolve()
        text = text[:family.start()] + f'family = "{path}"' + text[family.end():]
    return text


def getup_params(motion, lay_down, args, seed):
    return (motion_text(motion) +
            f"\n[trial]\nlength_s = {args.length_s}\nstart = [{args.start[0]}, {args.start[1]}, {args.start[2]}]\n"
            f"ball = [{args.start[0] + 5.0}, {args.start[1] + 5.0}]\nseed = {seed}\n"
            f'\n[fitness]\nkind = "getup"\nlay_down = "{lay_down.resolve()}"\nlay_down_perturb_deg = {args.perturb_deg}\n')


def getup_figures(fitness):
    if not fitness.exists():
        return f"no fitness file {fitness.name}"
    with open(fitness, "rb") as f:
        figures = tomllib.load(f)
    return figures if "got_up" in figures else "not a get-up trial: its fitness file has no got_up"


def run_ours(args, params, fitness, seed):
    result = subprocess.run([str(args.trial_program), "--params", str(params), "--fitness-out", str(fitness),
                             "--seed", str(seed), "--robot-type", str(args.robot_type)], capture_output=True, text=True)
    if result.returncode != 0:
        last = (result.stderr or result.stdout).strip().splitlines()[-1:] or ["no output"]
        return f"trial failed: {last[0]}"
    return getup_figures(fitness)


def run_other(args, params, fitness, seed, other):
    return other.run_agent_on_other_server(args.server_command, args.agent_program, params, fitness, seed, args.sync,
                                           args.startup_timeout, args.length_s * 10 + 60, getup_figures, args.port_range,
                                           ["--type", str(args.robot_type)])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    for side in SIDES:
        parser.add_argument(f"--motion-{side}", type=Path, default=Path(f"configs/motions/getup-{side}.toml"))
        parser.add_argument(f"--lay-down-{side}", type=Path, default=Path(f"configs/motions/lay-down-{side}.toml"))
    parser.add_argument("--sides", nargs="+", choices=SIDES, default=list(SIDES))
    parser.add_argument("--poses", type=int, default=20, help="lying poses per side (default 20)")
    parser.add_argument("--perturb-deg", type=float, default=10.0, help="largest change of a lay-down target (default 10)")
    parser.add_argument("--seed", type=int, default=1, help="trial seed of the first pose; pose i uses seed + i")
    # Not the centre spot: rcssserver3d 0.7.3 did not carry out a trainer move there in 4 of 4 tries; (-5, 0) it did.
    parser.add_argument("--start", type=float, nargs=3, default=[-5.0, 0.0, 0.0], metavar=("X", "Y", "YAW_DEG"))
    parser.add_argument("--length-s", type=float, default=8.0, help="seconds the get-up may take, standing still included")
    parser.add_argument("--min-success", type=float, default=0.9, help="lowest share of poses got up from (default 0.9)")
    parser.add_argument("--max-time-s", type=float, default=5.0, help="longest get-up allowed (default 5 s)")
    parser.add_argument("--trial-program", type=Path, default=Path("build/bin/gaitforge-trial"))
    parser.add_argument("--agent-program", type=Path, default=Path("build/bin/gaitforge-agent"))
    parser.add_argument("--server-command", help="another SimSpark server to run the trials on instead of ours")
    parser.add_argument("--sync", action="store_true", help="the other server runs in agent sync mode")
    parser.add_argument("--startup-timeout", type=float, default=30.0, help="seconds for the other server to accept")
    parser.add_argument("--robot-type", type=int, default=0, choices=range(5), help="heterogeneous NAO type (default 0)")
    parser.add_argument("--retries", type=int, default=0,
                        help="run a pose again this often when a run gives no figures (a server that stalls)")
    parser.add_argument("--port-range", type=int, nargs=2, metavar=("LOW", "HIGH"),
                        help="take {agent_port}/{monitor_port} from these ports (default: any free port)")
    parser.add_argument("--verbose", action="store_true", help="print every pose")
    args = parser.parse_args()
    program = args.agent_program if args.server_command else args.trial_program
    if not program.exists():
        sys.exit(f"bench-getup: {program} does not exist (build it, or give --trial-program/--agent-program)")
    other = carry_over() if args.server_command else None
    where = f"other server: {args.server_command}" if other else "gaitforge-server"
    print(f"{args.poses} poses per side, lay-down targets perturbed by up to {args.perturb_deg:g} deg, seeds "
          f"{args.seed}..{args.seed + args.poses - 1}, {args.length_s:g} s per get-up, robot type {args.robot_type}; {where}\n")
    print("| side | motion | got up | median time (s) | worst time (s) | lying on (front/back/side/not) | not measured |")
    print("|---|---|---|---|---|---|---|")
    short = False
    with tempfile.TemporaryDirectory(prefix="bench-getup-") as scratch:
        for side in args.sides:
            motion = getattr(args, f"motion_{side}")
            lay_down = getattr(args, f"lay_down_{side}")
            times, lying, failures, failed_runs = [], {"front": 0, "back": 0, "side": 0, "not-lying": 0}, [], []
            for i in range(args.poses):
                seed = args.seed + i
                params = Path(scratch) / f"{side}-{seed}.toml"
                params.write_text(getup_params(motion, lay_down, args, seed))
                fitness = Path(scratch) / f"{side}-{seed}.fitness.toml"
                for attempt in range(1 + args.retries):
                    fitness.unlink(missing_ok=True)
                    figures = run_other(args, params, fitness, seed, other) if other else run_ours(args, params, fitness, seed)
                    if not isinstance(figures, str):
                        break
                    failed_runs.append(f"seed {seed}, run {attempt + 1}: {figures}")
                if isinstance(figures, str):
                    failures.append(f"seed {seed}: {figures}")
                    continue
                lying[figures["lying_side"]] += 1
                if figures["got_up"]:
                    times.append(figures["getup_time_s"])
                if args.verbose:
                    print(f"  {side} seed {seed}: lying {figures['lying_side']}, "
                          + (f"up in {figures['getup_time_s']:.2f} s" if figures["got_up"] else "did not get up"), flush=True)
            measured = args.poses - len(failures)
            share = len(times) / args.poses
            median = f"{statistics.median(times):.2f}" if times else "-"
            worst = f"{max(times):.2f}" if times else "-"
            print(f"| {side} | {motion} | {len(times)} of {args.poses} ({100 * share:.0f} %) | {median} | {worst} | "
                  f"{lying['front']}/{lying['back']}/{lying['side']}/{lying['not-lying']} | {args.poses - measured} |", flush=True)
            for failure in failures:
                print(f"  not measured: {failure}")
            if args.retries:
                print(f"  {len(failed_runs)} runs gave no figures" + "".join(f"\n    {run}" for run in failed_runs))
            short = short or share < args.min_success or (times and max(times) > args.max_time_s)
    if short:
        print(f"\nbelow {100 * args.min_success:g} % of the poses or slower than {args.max_time_s:g} s on a side")
        sys.exit(1)


if __name__ == "__main__":
    main()
