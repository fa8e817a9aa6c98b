#!/usr/bin/python3
"""Compares gaitforge-evolve's optimisers on one budget of trials: runs every algorithm over
several seeds (a run folder already there is resumed, a finished one reused), then draws
best-so-far fitness against evaluations (median over the seeds, min-max band) as a PNG and
prints a Markdown table of each run's best gait: fitness, forward speed, fall-free or not.

  /usr/bin/python3 tools/compare_algorithms.py --out runs/compare --budget 300 --seeds 1 2 3

Every algorithm gets the same population size. A pagmo2 algorithm runs budget / population
generations; the paper's GA (elites and repeated genomes are not evaluated again) runs until it
has spent the budget. Evaluations count in (generation, individual) order, which does not
depend on the number of workers."""
import argparse
import csv
import math
import re
import statistics
import subprocess
import sys
import tomllib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ALGORITHMS = ["paper-ga", "cmaes", "xnes", "pso", "de"]


def derived_config(base, out_dir, population):
    """The base config with elite_count scaled to the population as the paper's 10 of 100."""
    text = base.read_text()
    elites = max(1, round(population / 10))
    text, count = re.subn(r"(?m)^elite_count\s*=\s*\d+", f"elite_count = {elites}", text)
    if count != 1:
        sys.exit(f"compare_algorithms: {base} has no single 'elite_count = N' line")
    path = out_dir / "config.toml"
    path.write_text(text)
    return path, elites


def generations_for(algorithm, budget, population, elites):
    if algorithm == "paper-ga":
        # Cache hits (clones from crossover of a parent with itself) make some generations cheaper.
        return 1 + math.ceil(1.15 * (budget - population) / (population - elites))
    return math.ceil(budget / population)


def finished(folder):
    try:
        with open(folder / "checkpoint.toml", "rb") as f:
            next_generation = tomllib.load(f)["run"]["next_generation"]
        with open(folder / "overrides.toml", "rb") as f:
            return next_generation >= tomllib.load(f)["generations"]
    except (OSError, KeyError, tomllib.TOMLDecodeError):
        return False


def run(args, algorithm, seed, config, elites):
    folder = args.out / f"{algorithm}-seed{seed}"
    if finished(folder):
        return folder
    if (folder / "config.toml").exists():
        command = [str(args.evolve), "--resume", str(folder)]
    else:
        command = [str(args.evolve), "--config", str(config), "--out", str(folder), "--algorithm", algorithm,
                   "--seed", str(seed), "--population", str(args.population), "--trial", str(args.trial),
                   "--generations", str(generations_for(algorithm, args.budget, args.population, elites))]
    command += ["--workers", str(args.workers)]
    with open(args.out / f"{algorithm}-seed{seed}.log", "a") as log:
        result = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT)
    if result.returncode != 0:
        sys.exit(f"compare_algorithms: {' '.join(command)} exited {result.returncode} (log in {log.name})")
    return folder


def evaluations(folder, budget):
    """The run's first `budget` evaluations as (generation, individual, fitness), in order."""
    with open(folder / "evaluations.csv", newline="") as f:
        rows = [(int(r["generation"]), int(r["individual"]), float(r["fitness"])) for r in csv.DictReader(f)]
    return sorted(rows)[:budget]


def best_so_far(rows):
    best, out = math.inf, []
    for _, _, fitness in rows:
        best = min(best, fitness)
        out.append(best)
    return out


def best_gait_figures(folder, rows):
    generation, individual, fitness = min(rows, key=lambda r: r[2])
    path = folder / f"gen-{generation:03d}" / f"ind-{individual:03d}" / "fitness.toml"
    with open(path, "rb") as f:
        figures = tomllib.load(f)
    return fitness, figures.get("speed_m_s", math.nan), bool(figures.get("fell", False))


def plot(curves, budget, png):
    """One panel per algorithm: median, min-max band and every seed's curve."""
    fig, axes = plt.subplots(1, len(curves), figsize=(2.3 * len(curves), 3.2), dpi=90, sharey=True, squeeze=False)
    for ax, (algorithm, runs) in zip(axes[0], curves.items()):
        length = min(len(r) for r in runs)
        x = range(1, length + 1)
        columns = [[r[i] for r in runs] for i in range(length)]
        ax.fill_between(x, [min(c) for c in columns], [max(c) for c in columns], alpha=0.25, color="tab:blue")
        for r in runs:
            ax.plot(x, r[:length], color="tab:blue", linewidth=0.6, alpha=0.6)
        ax.plot(x, [statistics.median(c) for c in columns], color="black", linewidth=1.6, label="median")
        ax.set_title(algorithm)
        ax.set_xlim(1, budget)
        ax.set_xlabel("evaluations")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("best fitness so far")
    axes[0][0].legend(loc="upper right", fontsize="small")
    fig.suptitle(f"best-so-far fitness (dBall + θ, + fall penalty): median, range and each of {len(runs)} seeds",
                 fontsize="medium")
    fig.tight_layout()
    fig.savefig(png)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, required=True, help="folder for the runs")
    parser.add_argument("--config", type=Path, default=Path("configs/ga/paper.toml"))
    parser.add_argument("--evolve", type=Path, default=Path("build/bin/gaitforge-evolve"))
    parser.add_argument("--algorithms", nargs="+", default=ALGORITHMS, choices=ALGORITHMS)
    parser.add_argument("--seeds", nargs="+", type=int, default=[1, 2, 3])
    parser.add_argument("--budget", type=int, default=300, help="evaluations per run")
    parser.add_argument("--population", type=int, default=20)
    parser.add_argument("--trial", type=float, default=5.0, help="trial length_s")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--plot", type=Path, help="PNG to write (default OUT/comparison.png)")
    args = parser.parse_args()
    if args.budget < args.population:
        sys.exit("compare_algorithms: --budget must be at least --population")
    args.out.mkdir(parents=True, exist_ok=True)
    args.evolve = args.evolve.resolve()
    config, elites = derived_config(args.config, args.out, args.population)

    curves, table = {}, []
    for algorithm in args.algorithms:
        for seed in args.seeds:
            folder = run(args, algorithm, seed, config, elites)
            rows = evaluations(folder, args.budget)
            curves.setdefault(algorithm, []).append(best_so_far(rows))
            table.append((algorithm, seed, len(rows)) + best_gait_figures(folder, rows))
    plot(curves, args.budget, args.plot or args.out / "comparison.png")

    print("| algorithm | seed | evaluations | best fitness | forward speed (m/s) | fall-free |")
    print("|---|---|---|---|---|---|")
    for algorithm, seed, count, fitness, speed, fell in table:
        print(f"| {algorithm} | {seed} | {count} | {fitness:.3f} | {speed:.3f} | {'no' if fell else 'yes'} |")
    print("\n| algorithm | median best fitness | median speed (m/s) | fall-free runs |")
    print("|---|---|---|---|")
    for algorithm in args.algorithms:
        mine = [row for row in table if row[0] == algorithm]
        print(f"| {algorithm} | {statistics.median(r[3] for r in mine):.3f} | "
              f"{statistics.median(r[4] for r in mine):.3f} | {sum(not r[5] for r in mine)} of {len(mine)} |")


if __name__ == "__main__":
    main()
