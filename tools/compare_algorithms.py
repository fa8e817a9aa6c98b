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
import math
import re
import statistics
import subprocess
import sys
import tomllib
from pathlib import Path

from run_logs import best_gait_figures, best_so_far, evaluations, plot_best_so_far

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
    plot_best_so_far(curves, args.budget, args.plot or args.out / "comparison.png",
                     f"best-so-far fitness (dBall + θ, + fall penalty): median, range and each of {len(args.seeds)} seeds")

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
