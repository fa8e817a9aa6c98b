#!/usr/bin/python3
"""One evaluation of the file loop as several trials of the same gait from perturbed starts, for
`[evaluation] command`: a gait scores well only if it walks straight from every start, not just
from the exact start of [trial] (docs/RESULTS.md: heading drift depends on the start).
With --pose-seed, each start runs once per [trial] seed given: a get-up trial draws its
perturbed lying pose from that seed, so a get-up motion scores well only if it gets up from each.
With --robot-type N every trial runs the agent as NAO type N (a get-up evolved for that type).

  command = ["/usr/bin/python3", "tools/multi_start_trial.py", "--params", "{params}",
             "--fitness-out", "{fitness}", "--seed", "{seed}", "--trial-program", "{bindir}/gaitforge-trial",
             "--start=0,0,0", "--start=0.07,-0.05,3", "--start=-0.06,0.08,-3"]

Each --start dx,dy,dyaw_deg moves [trial] start; the fitness file written holds the mean
fitness over the trials (--combine worst: the largest, so a gait scores only as well as its worst
start), and for the figures the worst trial's: the slowest forward speed, the
largest |heading drift| and lateral deviation, fell if any fell; trial_fitness lists them all; for
get-up trials got_up if every trial got up and getup_time_s the slowest (-1 if one did not)."""
import argparse
import re
import subprocess
import sys
import tomllib
from pathlib import Path


def trial_table(text):
    trial = re.search(r"(?ms)^\[trial\]\s*$(.*?)(?=^\[|\Z)", text)
    if not trial:
        sys.exit("multi_start_trial: the params file has no [trial] table")
    return trial


def moved_params(text, dx, dy, dyaw):
    trial = trial_table(text)
    start = re.search(r"(?m)^start\s*=\s*\[([^\]]*)\]", trial.group(1))
    if not start:
        sys.exit("multi_start_trial: the params file's [trial] has no start = [x, y, yaw_deg]")
    x, y, yaw = (float(v) for v in start.group(1).split(","))
    begin = trial.start(1) + start.start()
    end = trial.start(1) + start.end()
    return text[:begin] + f"start = [{x + dx!r}, {y + dy!r}, {yaw + dyaw!r}]" + text[end:]


def reseeded_params(text, seed):
    """[trial] seed set to seed (replaced, or added at the table's top)."""
    trial = trial_table(text)
    line = re.search(r"(?m)^seed\s*=.*$", trial.group(1))
    if line:
        return text[:trial.start(1) + line.start()] + f"seed = {seed}" + text[trial.start(1) + line.end():]
    return text[:trial.start(1)] + f"\nseed = {seed}" + text[trial.start(1):]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--params", type=Path, required=True)
    parser.add_argument("--fitness-out", type=Path, required=True)
    parser.add_argument("--seed", default="1")
    parser.add_argument("--trial-program", required=True)
    parser.add_argument("--start", action="append", metavar="DX,DY,DYAW_DEG",
                        help="a start offset (repeatable; --start=-0.1,0,2 for a negative one; default 0,0,0)")
    parser.add_argument("--pose-seed", action="append", type=int, metavar="SEED",
                        help="run each start once per [trial] seed (repeatable): a get-up trial's lying pose")
    parser.add_argument("--robot-type", type=int, default=0, choices=range(5),
                        help="run every trial as this heterogeneous NAO type (gaitforge-trial --robot-type)")
    parser.add_argument("--combine", choices=["mean", "worst"], default="mean",
                        help="the fitness written: the mean over the starts, or the worst (largest)")
    args = parser.parse_args()
    text = args.params.read_text()
    results = []
    for i, start in enumerate(args.start or ["0,0,0"]):
        dx, dy, dyaw = (float(v) for v in start.split(","))
        moved = moved_params(text, dx, dy, dyaw)
        for pose_seed in args.pose_seed or [None]:
            name = f"start-{i}" if pose_seed is None else f"start-{i}-seed-{pose_seed}"
            params = args.params.with_name(f"{name}.params.toml")
            fitness = args.params.with_name(f"{name}.fitness.toml")
            params.write_text(moved if pose_seed is None else reseeded_params(moved, pose_seed))
            run = subprocess.run([args.trial_program, "--params", str(params), "--fitness-out", str(fitness), "--seed", args.seed,
                                  "--robot-type", str(args.robot_type)])
            if run.returncode != 0:
                sys.exit(f"multi_start_trial: the trial {name} ({start}) exited {run.returncode}")
            with open(fitness, "rb") as f:
                results.append(tomllib.load(f))
    fitnesses = [r["fitness"] for r in results]
    combined = max(fitnesses) if args.combine == "worst" else sum(fitnesses) / len(fitnesses)
    lines = [
        f"# multi_start_trial: {args.combine} fitness over the starts; figures of the worst trial",
        f"fitness = {combined!r}",
        f"trial_fitness = [{', '.join(repr(r['fitness']) for r in results)}]",
        f"fell = {'true' if any(r['fell'] for r in results) else 'false'}",
        f"forward_speed_m_s = {min(r['forward_speed_m_s'] for r in results)!r}",
        f"heading_drift_deg = {max((r['heading_drift_deg'] for r in results), key=abs)!r}",
        f"heading_drift_max_deg = {max(abs(r['heading_drift_max_deg']) for r in results)!r}",
        f"lateral_deviation_m = {max(r['lateral_deviation_m'] for r in results)!r}",
    ]
    if all("got_up" in r for r in results):
        got_up = all(r["got_up"] for r in results)
        lines += [f"got_up = {'true' if got_up else 'false'}",
                  f"getup_time_s = {max(r['getup_time_s'] for r in results) if got_up else -1.0!r}"]
    temporary = args.fitness_out.with_name(args.fitness_out.name + ".tmp")
    temporary.write_text("\n".join(lines) + "\n")
    temporary.rename(args.fitness_out)


if __name__ == "__main__":
    main()
