#!/usr/bin/python3
"""Runs gait files through gaitforge-trial on one trial set-up and prints how they compare:
forward speed (progress along the start heading / gait time), final and largest heading drift,
lateral deviation and falls (agent/README.md). Each gait keeps its genes, family and fitness
table; its [trial] gets the length, start and ball given here, so every gait walks the same
trial.

  /usr/bin/python3 tools/compare_gaits.py configs/gaits/*.toml runs/demo/best.toml --length 20

The defaults start at (-14, 0) facing +x with the ball 28 m ahead at (14, 0), out of the way of
any walk of 20 s or so."""
import argparse
import re
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

# The shipped walking gaits (configs/gaits/ also holds turns), relative to the checkout: the demo
# compares its best gait with them and the carry-over bench runs them.
WALKING_GAITS = [f"configs/gaits/{name}.toml" for name in
                 ("paper-19-sym-best", "paper-19-sym-straight", "crouch-19-best", "walk-2h-best", "walk-2h-feedback-best",
                  "walk-2h-free-best", "paper-ga-walk", "curve-left", "curve-right")]


def trial_params(gait, length_s, start, ball):
    """The gait file's text with an absolute family path and the given [trial] settings."""
    text = gait.read_text()
    family = re.search(r'(?m)^family\s*=\s*"([^"]*)"', text)
    if family:
        path = (gait.parent / family.group(1)).resolve()
        text = text[:family.start()] + f'family = "{path}"' + text[family.end():]
    settings = {"length_s": f"{length_s}", "start": "[{}, {}, {}]".format(*start), "ball": "[{}, {}]".format(*ball)}
    trial = re.search(r"(?m)^\[trial\]\s*$", text)
    if not trial:
        sys.exit(f"compare_gaits: {gait} has no [trial] table")
    end = re.search(r"(?m)^\[", text[trial.end():])
    body = text[trial.end():trial.end() + end.start()] if end else text[trial.end():]
    for key, value in settings.items():
        body, count = re.subn(rf"(?m)^{key}\s*=.*$", f"{key} = {value}", body)
        if count == 0:
            body = f"\n{key} = {value}" + body
    return text[:trial.end()] + body + (text[trial.end() + end.start():] if end else "")


WALK_FIGURES = ("forward_speed_m_s", "heading_drift_deg", "heading_drift_max_deg", "lateral_deviation_m", "fell")


def walk_figures(fitness):
    """The walk figures of a fitness file (agent/README.md), or a sentence saying why there are none."""
    if not fitness.exists():
        return f"no fitness file {fitness.name}"
    with open(fitness, "rb") as f:
        figures = tomllib.load(f)
    missing = [k for k in WALK_FIGURES if k not in figures]
    if missing:
        return f"not a walk trial: its fitness file has no {', '.join(missing)}"
    return figures


def run_walk_trial(trial_program, params, fitness, seed):
    """Runs params through gaitforge-trial; its walk figures, or a sentence saying why there are none."""
    result = subprocess.run([str(trial_program), "--params", str(params), "--fitness-out", str(fitness),
                             "--seed", str(seed)], capture_output=True, text=True)
    if result.returncode != 0:
        last = (result.stderr or result.stdout).strip().splitlines()[-1:] or ["no output"]
        return f"trial failed: {last[0]}"
    return walk_figures(fitness)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("gaits", nargs="*", type=Path, help="gait or params files")
    parser.add_argument("--shipped", action="store_true", help="also the shipped walking gaits, after the files given")
    parser.add_argument("--trial-program", type=Path, default=Path("build/bin/gaitforge-trial"))
    parser.add_argument("--length", type=float, default=20.0, help="seconds of gait (default 20)")
    parser.add_argument("--start", type=float, nargs=3, default=[-14.0, 0.0, 0.0], metavar=("X", "Y", "YAW_DEG"))
    parser.add_argument("--ball", type=float, nargs=2, default=[14.0, 0.0], metavar=("X", "Y"))
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    if not args.trial_program.exists():
        sys.exit(f"compare_gaits: {args.trial_program} does not exist (build gaitforge-trial, or give --trial-program)")

    print(f"{args.length:g} s from ({args.start[0]:g}, {args.start[1]:g}), yaw {args.start[2]:g} deg, seed {args.seed}:\n")
    print("| gait | forward speed (m/s) | final drift (deg) | largest drift (deg) | lateral deviation (m) | fell |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory(prefix="compare-gaits-") as scratch:
        gaits = args.gaits + ([Path(g) for g in WALKING_GAITS] if args.shipped else [])
        if not gaits:
            sys.exit("compare_gaits: no gait files (name some, or give --shipped)")
        for i, gait in enumerate(gaits):
            params = Path(scratch) / f"{i}.toml"
            fitness = Path(scratch) / f"{i}.fitness.toml"
            params.write_text(trial_params(gait, args.length, args.start, args.ball))
            figures = run_walk_trial(args.trial_program, params, fitness, args.seed)
            if isinstance(figures, str):
                print(f"| {gait} | {figures} | | | | |")
                continue
            fell = f"yes, at {figures['fell_at_s']:.1f} s" if figures["fell"] else "no"
            print(f"| {gait} | {figures['forward_speed_m_s']:.3f} | {figures['heading_drift_deg']:.1f} | "
                  f"{figures['heading_drift_max_deg']:.1f} | {figures['lateral_deviation_m']:.2f} | {fell} |")


if __name__ == "__main__":
    main()
