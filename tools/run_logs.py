"""Reading gaitforge-evolve run folders for the plot and comparison scripts: the evaluations in
(generation, individual) order, best-so-far curves, the best gait's trial figures, and the
best-so-far panel figure (median, min-max band and every run of each group)."""
import csv
import math
import statistics
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def evaluations(folder, budget=None):
    """The run's first `budget` (all when None) evaluations as (generation, individual, fitness),
    in (generation, individual) order, which does not depend on the number of workers."""
    with open(folder / "evaluations.csv", newline="") as f:
        rows = [(int(r["generation"]), int(r["individual"]), float(r["fitness"])) for r in csv.DictReader(f)]
    rows.sort()
    return rows if budget is None else rows[:budget]


def best_so_far(rows):
    best, out = math.inf, []
    for _, _, fitness in rows:
        best = min(best, fitness)
        out.append(best)
    return out


def best_gait_figures(folder, rows):
    """(fitness, forward speed m/s, fell) of the best of `rows`, from its trial's fitness file."""
    generation, individual, fitness = min(rows, key=lambda r: r[2])
    path = folder / f"gen-{generation:03d}" / f"ind-{individual:03d}" / "fitness.toml"
    with open(path, "rb") as f:
        figures = tomllib.load(f)
    speed = figures.get("forward_speed_m_s", figures.get("speed_m_s", math.nan))
    return fitness, speed, bool(figures.get("fell", False))


def plot_best_so_far(curves, budget, png, title):
    """One panel per group of `curves` ({label: [curve, ...]}): median, min-max band, each run."""
    fig, axes = plt.subplots(1, len(curves), figsize=(max(3.2, 2.3 * len(curves)), 3.2), dpi=90, sharey=True,
                             squeeze=False)
    for ax, (label, runs) in zip(axes[0], curves.items()):
        length = min(len(r) for r in runs)
        x = range(1, length + 1)
        columns = [[r[i] for r in runs] for i in range(length)]
        ax.fill_between(x, [min(c) for c in columns], [max(c) for c in columns], alpha=0.25, color="tab:blue")
        for r in runs:
            ax.plot(x, r[:length], color="tab:blue", linewidth=0.6, alpha=0.6)
        ax.plot(x, [statistics.median(c) for c in columns], color="black", linewidth=1.6, label="median")
        ax.set_title(label, fontsize="small")
        ax.set_xlim(1, budget)
        ax.set_xlabel("evaluations")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("best fitness so far")
    axes[0][0].legend(loc="upper right", fontsize="small")
    fig.suptitle(title, fontsize="medium")
    fig.tight_layout()
    fig.savefig(png)
