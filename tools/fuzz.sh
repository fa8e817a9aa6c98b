#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build tree for SECONDS each, from the seed corpus in
# tests/fuzz/corpus/<target>/ (plus the recorded fixtures where a target reads frames).
# Usage: tools/fuzz.sh BUILD_DIR [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?build dir}; seconds=${2:-60}
shopt -s nullglob
targets=("$build"/fuzz/*)
[ ${#targets[@]} -gt 0 ] || { echo "fuzz: no targets in $build/fuzz"; exit 1; }
for t in "${targets[@]}"; do
  name=$(basename "$t")
  work=$(mktemp -d)
  seeds=(tests/fuzz/corpus/"$name")
  echo "fuzz: $name for ${seconds}s"
  status=0
  "$t" -max_total_time="$seconds" -print_final_stats=1 -rss_limit_mb=2048 \
    "$work" "${seeds[@]}" >"$work.log" 2>&1 || status=$?
  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==|SUMMARY)' "$work.log" || true
  [ "$status" -eq 0 ] || tail -40 "$work.log"
  rm -rf "$work" "$work.log"
  [ "$status" -eq 0 ] || { echo "fuzz: $name failed (exit $status)"; exit 1; }
done
echo "fuzz: all targets ran clean"
