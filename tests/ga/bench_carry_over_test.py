#!/usr/bin/python3
"""tools/bench-carry-over.py with gaitforge-server itself as the other server: the same gait on
the same server must walk the same speed (ratio 1 within 1 %), and a --min-ratio above 1 must
make the script exit 1.

  bench_carry_over_test.py SOURCE_DIR GAITFORGE_TRIAL GAITFORGE_AGENT GAITFORGE_SERVER"""
import re
import subprocess
import sys

source, trial, agent, server = sys.argv[1:5]
gait = f"{source}/configs/gaits/walk-2h-best.toml"
other = f"{server} --sync --agent-port {{agent_port}} --server-port {{monitor_port}} --no-referee --seed 1 --quiet"


def bench(min_ratio):
    return subprocess.run(["/usr/bin/python3", f"{source}/tools/bench-carry-over.py", gait, "--length", "3",
                           "--trial-program", trial, "--agent-program", agent, "--server-command", other,
                           "--min-ratio", str(min_ratio)], capture_output=True, text=True, timeout=120)


run = bench(0.99)
rows = [line for line in run.stdout.splitlines() if line.startswith(f"| {gait} |")]
if run.returncode != 0 or len(rows) != 1:
    sys.exit(f"bench-carry-over exited {run.returncode} with {len(rows)} rows:\n{run.stdout}{run.stderr}")
cells = [cell.strip() for cell in rows[0].strip("|").split("|")]
ours_speed, other_speed, ratio = float(cells[1]), float(cells[4]), float(cells[7])
if ours_speed < 0.1:
    sys.exit(f"{gait} walks {ours_speed} m/s on gaitforge-server: not a walk to compare\n{run.stdout}")
if abs(ratio - 1.0) > 0.01 or cells[2] != cells[5] or cells[3] != cells[6]:
    sys.exit(f"the same server gave different figures:\n{run.stdout}")

strict = bench(1.5)
if strict.returncode != 1 or not re.search(r"below 1\.5", strict.stdout):
    sys.exit(f"--min-ratio 1.5 exited {strict.returncode}, expected 1:\n{strict.stdout}{strict.stderr}")
print(rows[0])
