#!/usr/bin/python3
"""Carry-over check: runs each walking gait on gaitforge-server (through gaitforge-trial, as
tools/compare_gaits.py does) and on another SimSpark server started by the command given, and
prints forward speed, largest heading drift and falls on both, with the speed ratio other/ours.
For a curve (a gait whose [trial] commands a yaw rate) the speed compared is the speed along the
arc instead: its forward speed along the start heading measures how far it turned as much as how
fast it walked (on a turn of about 110 deg over 20 s, 10 deg more moves it about 15 % less along
that heading).
Exits 1 if a ratio is below --min-ratio, a run gave no figures, or a gait falls on the other
server only (its speed there is over the seconds before the fall, so the ratio alone would pass
a gait that does not keep walking).

  /usr/bin/python3 tools/bench-carry-over.py --server-command "rcssserver3d"

The other server is started fresh per gait. In its command, {agent_port} and {monitor_port}
become free ports; a command without them must listen on SimSpark's defaults 3100 and 3200.
gaitforge-agent connects to it with --port/--monitor-port, so the trial (placement, PlayOn,
ball, ground truth) is the same as gaitforge-trial's. Without --sync the other server is
assumed to run in real time: each gait takes its length of wall-clock time."""
import argparse
import math
import shlex
import socket
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path

from compare_gaits import WALKING_GAITS, run_walk_trial, trial_params, walk_figures
SIMSPARK_AGENT_PORT = 3100
SIMSPARK_MONITOR_PORT = 3200


def free_port(port_range=None, taken=()):
    """A port nothing is bound to: any (the kernel's choice), or the first free one in port_range
    (inclusive; lets users who share a machine keep to ranges of their own) not in taken."""
    for port in [0] if port_range is None else range(port_range[0], port_range[1] + 1):
        if port in taken:
            continue
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return s.getsockname()[1]
    sys.exit(f"bench-carry-over: no free port in {port_range[0]}..{port_range[1]}")


def server_argv(command, port_range=None):
    """The command split into words, its placeholders replaced; and the agent and monitor ports."""
    ports = {"agent_port": SIMSPARK_AGENT_PORT, "monitor_port": SIMSPARK_MONITOR_PORT}
    for key in ports:
        if "{" + key + "}" in command:
            ports[key] = free_port(port_range, taken=ports.values())
    try:
        words = [word.format(**ports) for word in shlex.split(command)]
    except (KeyError, IndexError, ValueError) as e:
        sys.exit(f"bench-carry-over: --server-command {command!r}: {e} (placeholders: {{agent_port}}, {{monitor_port}})")
    return words, ports["agent_port"], ports["monitor_port"]


def wait_until_accepting(server, port, timeout_s):
    """None once the port accepts a connection, else why not."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if server.poll() is not None:
            return f"the other server exited with {server.returncode} before port {port} accepted"
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.5):
                return None
        except OSError:
            time.sleep(0.1)
    return f"the other server's port {port} did not accept within {timeout_s:g} s"


def stop(server):
    if server.poll() is None:
        server.terminate()
        try:
            server.wait(timeout=5)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()


def run_agent_on_other_server(server_command, agent_program, params, fitness, seed, sync, startup_timeout, timeout_s,
                              figures, port_range=None, agent_args=()):
    """figures(fitness) of one trial of params by agent_program on a fresh other server, or a
    sentence saying why there are none."""
    argv, agent_port, monitor_port = server_argv(server_command, port_range)
    try:
        server = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except OSError as e:
        return f"cannot start the other server {argv[0]}: {e.strerror}"
    try:
        failure = wait_until_accepting(server, agent_port, startup_timeout)
        if failure:
            return failure
        agent = [str(agent_program), "--port", str(agent_port), "--monitor-port", str(monitor_port),
                 "--params", str(params), "--fitness-out", str(fitness), "--seed", str(seed), *agent_args]
        if sync:
            agent.append("--sync")
        try:
            result = subprocess.run(agent, capture_output=True, text=True, timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return "the agent did not finish in time"
        if result.returncode != 0:
            last = (result.stderr or result.stdout).strip().splitlines()[-1:] or ["no output"]
            return f"agent failed: {last[0]}"
        return figures(fitness)
    finally:
        stop(server)


def run_on_other_server(args, params, fitness):
    """The walk figures of params on a fresh other server, or a sentence saying why there are none."""
    return run_agent_on_other_server(args.server_command, args.agent_program, params, fitness, args.seed, args.sync,
                                     args.startup_timeout, args.length * 10 + 60, walk_figures, args.port_range)


def is_curve(params):
    """True if the params file's [trial] commands a yaw rate (heading control walking a curve)."""
    with open(params, "rb") as f:
        return tomllib.load(f).get("trial", {}).get("commanded_yaw_rate_deg_s", 0.0) != 0.0


def arc_speed_m_s(figures):
    """Speed along the circular arc from the start to the end position that turns the heading by
    heading_drift_deg: the straight-line speed times (theta / 2) / sin(theta / 2)."""
    half_rad = math.radians(figures["heading_drift_deg"]) / 2
    stretch = half_rad / math.sin(half_rad) if abs(half_rad) > 1e-9 else 1.0
    return figures["speed_m_s"] * stretch


def compared_speed(figures, curve):
    return arc_speed_m_s(figures) if curve else figures["forward_speed_m_s"]


def cells(figures, curve):
    if isinstance(figures, str):
        return [figures, "", ""]
    fell = f"yes, at {figures['fell_at_s']:.1f} s" if figures["fell"] else "no"
    return [f"{compared_speed(figures, curve):.3f}", f"{figures['heading_drift_max_deg']:.1f}", fell]


def speed_ratio(ours, other, curve=False):
    """other/ours compared speed, or None where either run gave no figures or ours does not walk forward."""
    if isinstance(ours, str) or isinstance(other, str) or compared_speed(ours, curve) <= 0:
        return None
    return compared_speed(other, curve) / compared_speed(ours, curve)


def shortfall(ours, other, min_ratio, curve=False):
    """None if the gait carries over to the other server, else why not."""
    ratio = speed_ratio(ours, other, curve)
    if ratio is None:
        return "not measured"
    if other["fell"] and not ours["fell"]:
        return f"fell on the other server only, at {other['fell_at_s']:.1f} s"
    if ratio < min_ratio:
        return f"speed ratio {ratio:.3f}"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("gaits", nargs="*", type=Path, help="gait files (default: the shipped walking gaits)")
    parser.add_argument("--server-command", required=True,
                        help="starts the other server; {agent_port} and {monitor_port} become free ports")
    parser.add_argument("--sync", action="store_true", help="the other server runs in agent sync mode")
    parser.add_argument("--port-range", type=int, nargs=2, metavar=("LOW", "HIGH"),
                        help="take {agent_port} and {monitor_port} from these ports (default: any free ports)")
    parser.add_argument("--min-ratio", type=float, default=0.9, help="lowest speed ratio other/ours (default 0.9)")
    parser.add_argument("--trial-program", type=Path, default=Path("build/bin/gaitforge-trial"))
    parser.add_argument("--agent-program", type=Path, default=Path("build/bin/gaitforge-agent"))
    parser.add_argument("--length", type=float, default=20.0, help="seconds of gait (default 20)")
    parser.add_argument("--start", type=float, nargs=3, default=[-14.0, 0.0, 0.0], metavar=("X", "Y", "YAW_DEG"))
    parser.add_argument("--ball", type=float, nargs=2, default=[14.0, 0.0], metavar=("X", "Y"))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--startup-timeout", type=float, default=30.0, help="seconds for the other server to accept")
    args = parser.parse_args()
    for program in (args.trial_program, args.agent_program):
        if not program.exists():
            sys.exit(f"bench-carry-over: {program} does not exist (build it, or give --trial-program/--agent-program)")
    gaits = args.gaits or [Path(g) for g in WALKING_GAITS]

    print(f"{args.length:g} s from ({args.start[0]:g}, {args.start[1]:g}), yaw {args.start[2]:g} deg, seed {args.seed}; "
          f"other server: {args.server_command}\n")
    print("| gait | ours: speed (m/s) | ours: largest drift (deg) | ours: fell "
          "| other: speed (m/s) | other: largest drift (deg) | other: fell | speed ratio other/ours |")
    print("|---|---|---|---|---|---|---|---|")
    short = []
    with tempfile.TemporaryDirectory(prefix="bench-carry-over-") as scratch:
        for i, gait in enumerate(gaits):
            params = Path(scratch) / f"{i}.toml"
            params.write_text(trial_params(gait, args.length, args.start, args.ball))
            ours = run_walk_trial(args.trial_program, params, Path(scratch) / f"{i}.ours.toml", args.seed)
            other = run_on_other_server(args, params, Path(scratch) / f"{i}.other.toml")
            curve = is_curve(params)
            ratio = speed_ratio(ours, other, curve)
            why = shortfall(ours, other, args.min_ratio, curve)
            if why:
                short.append(f"{gait} ({why})")
            shown = "n/a" if ratio is None else f"{ratio:.3f}"
            name = f"{gait} (curve: speed along the arc)" if curve else str(gait)
            print("| " + " | ".join([name, *cells(ours, curve), *cells(other, curve), shown]) + " |", flush=True)
    if short:
        print(f"\nnot carried over (speed ratio below {args.min_ratio:g}, not measured, or a fall on the other "
              f"server only): {', '.join(short)}")
        sys.exit(1)


if __name__ == "__main__":
    main()
