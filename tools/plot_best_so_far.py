#!/usr/bin/python3
"""Best-so-far fitness against evaluations for finished or running gaitforge-evolve runs, from
their evaluations.csv: one panel per label (median, min-max band and each run of it), as
docs/RESULTS.md's figures; then a Markdown table of each run's best gait (fitness, forward
speed of its trial, fall-free or not).

  /usr/bin/python3 tools/plot_best_so_far.py --out docs/figures/p19.png \\
      --run "paper-ga=runs/p19-ga-s1" --run "paper-ga=runs/p19-ga-s2" --run "cmaes=runs/p19-cmaes-s1"

A label may hold any number of runs (seeds); the curves are cut to the shortest run of each
label, or to --budget."""
import argparse
import sys
from pathlib import Path

from run_logs import best_gait_figures, best_so_far, evaluations, plot_best_so_far


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--run", action="append", required=True, metavar="LABEL=RUN_DIR",
                        help="a run folder and the panel it belongs to (repeatable)")
    parser.add_argument("--out", type=Path, required=True, help="PNG to write")
    parser.add_argument("--budget", type=int, help="evaluations shown (default: the longest run)")
    parser.add_argument("--title", default="best-so-far fitness: median, range and each run")
    args = parser.parse_args()

    curves, table = {}, []
    for item in args.run:
        label, sep, folder = item.partition("=")
        if not sep or not label or not folder:
            sys.exit(f"plot_best_so_far: --run {item!r}: give LABEL=RUN_DIR")
        folder = Path(folder)
        if not (folder / "evaluations.csv").exists():
            sys.exit(f"plot_best_so_far: {folder / 'evaluations.csv'} does not exist (not a run folder?)")
        rows = evaluations(folder, args.budget)
        if not rows:
            sys.exit(f"plot_best_so_far: {folder} has no evaluation yet")
        curves.setdefault(label, []).append(best_so_far(rows))
        table.append((label, folder, len(rows)) + best_gait_figures(folder, rows))
    budget = args.budget or max(len(c) for runs in curves.values() for c in runs)
    plot_best_so_far(curves, budget, args.out, args.title)
    print(args.out)
    print("\n| label | run | evaluations | best fitness | forward speed (m/s) | fall-free |")
    print("|---|---|---|---|---|---|")
    for label, folder, count, fitness, speed, fell in table:
        print(f"| {label} | {folder.name} | {count} | {fitness:.3f} | {speed:.3f} | {'no' if fell else 'yes'} |")


if __name__ == "__main__":
    main()
