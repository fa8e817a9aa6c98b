#!/usr/bin/python3
"""Draw the paper's Fig. 4 and Fig. 5 from a gaitforge-agent trace (--trace-out CSV).

Fig. 4: the centre of mass and the feet in the XY plane (feet drawn where they touch down).
Fig. 5: (a) average forward velocity over time, (b) torso average oscillation over time
        (Eq. 9 over the gait cycles so far, deg/s as in the paper).
ZMP:    (a) the ZMP and the centre of pressure in the XY plane over the support polygons (the
        soles of the feet carrying weight, drawn from their position and yaw), (b) the ZMP's
        support margin over time.

Usage: /usr/bin/python3 tools/plot_trace.py TRACE.csv [--out PREFIX]
writes PREFIX-fig4.png, PREFIX-fig5.png and PREFIX-zmp.png (PREFIX defaults to the trace path
without .csv).
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# A foot counts as down while its centre is this close above its lowest height in the trace.
FOOT_DOWN_TOLERANCE_M = 0.005
# The sole of the NAO's foot box (nao/ datasheet): across and along the foot.
SOLE_WIDTH_M, SOLE_LENGTH_M = 0.08, 0.16
# A foot carrying less than this is not support (agent: kSupportForceN).
SUPPORT_FORCE_N = 1.0
# The support polygon is drawn every this many rows (each row is one 0.02 s cycle).
POLYGON_EVERY_ROWS = 10


def number(text):
    return float(text) if text not in ("", None) else math.nan


def read_gait_rows(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["phase"] in ("gait", "done")]
    if not rows:
        sys.exit(f"{path}: no gait rows (phase 'gait'): did the trial reach its gait?")
    return rows


def column(rows, name):
    if name not in rows[0]:
        sys.exit(f"trace has no column {name}")
    return [number(r[name]) for r in rows]


def footprints(xs, ys, zs):
    """Touch-down points: the first cycle of each stretch in which the foot is down."""
    valid = [z for z in zs if not math.isnan(z)]
    if not valid:
        return [], []
    floor = min(valid)
    px, py, down = [], [], False
    for x, y, z in zip(xs, ys, zs):
        now_down = not math.isnan(z) and z <= floor + FOOT_DOWN_TOLERANCE_M
        if now_down and not down:
            px.append(x)
            py.append(y)
        down = now_down
    return px, py


def fig4(rows, out):
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(column(rows, "com_x_m"), column(rows, "com_y_m"), "k-", lw=1, label="CoM")
    for side, marker, colour in (("lfoot", "s", "tab:blue"), ("rfoot", "o", "tab:red")):
        px, py = footprints(column(rows, f"{side}_x_m"), column(rows, f"{side}_y_m"), column(rows, f"{side}_z_m"))
        ax.plot(px, py, marker, color=colour, ls="none", label=f"{side[0].upper()} foot down")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Fig. 4: the CoM and the feet in the XY plane")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def fig5(rows, out):
    t = column(rows, "trial_time_s")
    x, y = column(rows, "torso_x_m"), column(rows, "torso_y_m")
    heading = math.radians(column(rows, "torso_heading_deg")[0])
    t0, x0, y0 = t[0], x[0], y[0]
    times, speeds = [], []
    for ti, xi, yi in zip(t, x, y):
        if ti - t0 > 0.1 and not math.isnan(xi):
            forward = (xi - x0) * math.cos(heading) + (yi - y0) * math.sin(heading)
            times.append(ti - t0)
            speeds.append(forward / (ti - t0))
    gyro = list(zip(column(rows, "gyro_x_deg_s"), column(rows, "gyro_y_deg_s"), column(rows, "gyro_z_deg_s")))
    theta_t, theta = [], []
    n, mean, m2 = 0, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    for ti, g in zip(t, gyro):
        n += 1
        for i in range(3):
            delta = g[i] - mean[i]
            mean[i] += delta / n
            m2[i] += delta * (g[i] - mean[i])
        theta_t.append(ti - t0)
        theta.append(math.sqrt(sum(m2)) / n)  # Eq. 9, deg/s
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot(times, speeds, "k-")
    a.set_xlabel("Time (s)")
    a.set_ylabel("Average velocity (m/s)")
    a.set_title("(a) Average velocity over time")
    a.grid(True, alpha=0.3)
    b.plot(theta_t, theta, "k-")
    b.set_xlabel("Time (s)")
    b.set_ylabel("Torso average oscillation (deg/s)")
    b.set_title("(b) Torso average oscillation over time")
    b.grid(True, alpha=0.3)
    fig.suptitle("Fig. 5")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def sole_corners(x, y, yaw_deg):
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    corners = []
    for along, across in ((1, 1), (1, -1), (-1, -1), (-1, 1)):
        a, b = along * SOLE_LENGTH_M / 2, across * SOLE_WIDTH_M / 2
        corners.append((x + a * c - b * s, y + a * s + b * c))
    return corners


def convex_hull(points):
    points = sorted(set(points))
    if len(points) < 3:
        return points

    def chain(ordered):
        out = []
        for p in ordered:
            while len(out) >= 2 and (out[-1][0] - out[-2][0]) * (p[1] - out[-2][1]) - (out[-1][1] - out[-2][1]) * (
                p[0] - out[-2][0]
            ) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return chain(points) + chain(points[::-1])


def support_polygon(row):
    corners = []
    for side in ("lfoot", "rfoot"):
        if number(row[f"{side}_force_n"]) >= SUPPORT_FORCE_N:
            corners += sole_corners(number(row[f"{side}_x_m"]), number(row[f"{side}_y_m"]), number(row[f"{side}_yaw_deg"]))
    return convex_hull(corners)


def fig_zmp(rows, out):
    for name in ("zmp_x_m", "cop_x_m", "support_margin_m", "lfoot_yaw_deg", "lfoot_force_n"):
        column(rows, name)  # a clear message for a trace older than these columns
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [2, 1]})
    label = "support polygon"
    for row in rows[::POLYGON_EVERY_ROWS]:
        polygon = support_polygon(row)
        if len(polygon) >= 3:
            a.fill(*zip(*polygon), facecolor="tab:green", edgecolor="tab:green", alpha=0.12, label=label)
            label = None
    a.plot(column(rows, "cop_x_m"), column(rows, "cop_y_m"), ".", color="tab:orange", ms=2, label="CoP")
    a.plot(column(rows, "zmp_x_m"), column(rows, "zmp_y_m"), "k-", lw=1, label="ZMP")
    a.plot(column(rows, "com_x_m"), column(rows, "com_y_m"), "--", color="tab:gray", lw=0.8, label="CoM")
    a.set_xlabel("x (m)")
    a.set_ylabel("y (m)")
    a.set_title(f"(a) ZMP and CoP over the support polygon (every {POLYGON_EVERY_ROWS} cycles)")
    a.set_aspect("equal", adjustable="datalim")
    a.grid(True, alpha=0.3)
    a.legend(loc="best", fontsize="small")
    t = column(rows, "trial_time_s")
    margin = column(rows, "support_margin_m")
    b.plot(t, margin, "k-", lw=1)
    b.axhline(0.0, color="tab:red", lw=0.8)
    b.set_xlabel("Time (s)")
    b.set_ylabel("Support margin (m)")
    known = [m for m in margin if not math.isnan(m)]
    b.set_title(f"(b) ZMP support margin, smallest {min(known):.3f} m" if known else "(b) ZMP support margin")
    b.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace", help="CSV written by gaitforge-agent --trace-out")
    parser.add_argument("--out", help="output prefix (default: the trace path without .csv)")
    args = parser.parse_args()
    prefix = args.out or (args.trace[:-4] if args.trace.endswith(".csv") else args.trace)
    rows = read_gait_rows(args.trace)
    fig4(rows, f"{prefix}-fig4.png")
    fig5(rows, f"{prefix}-fig5.png")
    fig_zmp(rows, f"{prefix}-zmp.png")
    print(f"{prefix}-fig4.png {prefix}-fig5.png {prefix}-zmp.png")


if __name__ == "__main__":
    main()
