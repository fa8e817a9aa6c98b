#!/usr/bin/env python3
"""Two builds of one Google Benchmark program, old against new, in one sitting.

Runs OLD and NEW alternately (old, new, old, new, ...) so that a drift of the machine's speed
hits both alike, collects every repetition from their JSON output, and prints per benchmark and
figure the median and the best of each side with the new/old ratio of the medians. The figures:
CPU time per iteration, throughput (bytes_per_second, MB = 2^20 bytes) when the benchmark sets
it, and any user counter named with --counter. The load average before and after is printed too.

  tools/bench-compare.py OLD_BIN NEW_BIN --rounds 3 -- --benchmark_filter=X --benchmark_repetitions=10
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def run_once(binary, benchmark_args):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        done = subprocess.run([binary, *benchmark_args, f"--benchmark_out={out.name}", "--benchmark_out_format=json"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            sys.exit(f"{binary} failed ({done.returncode}):\n{done.stderr}")
        with open(out.name, encoding="utf-8") as f:
            return json.load(f)["benchmarks"]


def collect(samples, benchmarks, counters):
    for b in benchmarks:
        if b.get("run_type") != "iteration" or b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        figures = samples.setdefault(name, {})
        unit = b.get("time_unit", "ns")
        figures.setdefault(f"cpu_time ({unit})", []).append(b["cpu_time"])
        if "bytes_per_second" in b:
            figures.setdefault("MB/s", []).append(b["bytes_per_second"] / 2**20)
        for counter in counters:
            if counter in b:
                figures.setdefault(counter, []).append(b[counter])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old", help="the old build's benchmark program")
    parser.add_argument("new", help="the new build's benchmark program")
    parser.add_argument("--rounds", type=int, default=3, help="runs of each program, alternating (default 3)")
    parser.add_argument("--counter", action="append", default=[], help="a user counter to compare too")
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    args = parser.parse_args(argv[:split])
    args.benchmark_args = argv[split + 1:]  # passed to both programs

    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    samples = {"old": {}, "new": {}}
    for round_index in range(args.rounds):
        for side, binary in (("old", args.old), ("new", args.new)):
            print(f"round {round_index + 1}/{args.rounds}: {side}", file=sys.stderr)
            collect(samples[side], run_once(binary, args.benchmark_args), args.counter)
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")

    print(f"{'benchmark':<40} {'figure':<26} {'old median (best)':>22} {'new median (best)':>22} {'new/old':>8}")
    for name, figures in samples["old"].items():
        for figure, old_values in figures.items():
            new_values = samples["new"].get(name, {}).get(figure)
            if not new_values:
                continue
            # Best is the smallest time and the largest rate.
            best = max if figure == "MB/s" or figure.endswith("/s") else min
            old_median, new_median = statistics.median(old_values), statistics.median(new_values)
            print(f"{name:<40} {figure:<26} {old_median:>12.4g} ({best(old_values):>7.4g}) "
                  f"{new_median:>12.4g} ({best(new_values):>7.4g}) {new_median / old_median:>8.3f}"
                  f"   n={len(old_values)}/{len(new_values)}")


if __name__ == "__main__":
    main()
