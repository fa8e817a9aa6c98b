#!/usr/bin/python3
"""Fitness evolution of a gaitforge-evolve run, as the paper's Fig. 3: best and mean fitness
per generation, drawn from RUN_DIR/generations.csv into RUN_DIR/fitness.png (or --out)."""
import argparse
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_generations(path):
    generations, best, mean = [], [], []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            generations.append(int(row["generation"]))
            best.append(float(row["best"]))
            mean.append(float(row["mean"]))
    return generations, best, mean


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--out", type=Path, help="PNG to write (default RUN_DIR/fitness.png)")
    parser.add_argument("--log", action="store_true", help="logarithmic fitness axis")
    args = parser.parse_args()

    csv_path = args.run_dir / "generations.csv"
    if not csv_path.exists():
        sys.exit(f"plot_fitness: {csv_path} does not exist (not a run folder?)")
    generations, best, mean = read_generations(csv_path)
    if not generations:
        sys.exit(f"plot_fitness: {csv_path} has no generation yet")
    if not all(math.isfinite(v) for v in best + mean):
        sys.exit(f"plot_fitness: {csv_path} holds a non-finite fitness")

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    ax.plot(generations, best, "k.", markersize=4, label="best fitness")
    ax.plot(generations, mean, "b.", markersize=4, label="mean fitness")
    ax.set_xlabel("Generation")
    ax.set_ylabel("Fitness value")
    if args.log and min(best) > 0:
        ax.set_yscale("log")
    ax.set_title(f"Best: {best[-1]:.5g}   Mean: {mean[-1]:.5g}")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    out = args.out or args.run_dir / "fitness.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    main()
