#!/usr/bin/env bash
# Evaluations per minute through `gaitforge-evolve --executor slurm` against the local executor on
# the same machine, on a throw-away one-node cluster (tools/slurm-cluster.sh; as root):
#   tools/bench-slurm.sh BUILD_DIR [POPULATION] [GENERATIONS]
# Two evaluators: `sh -c "echo fitness"` (no work: the scheduling cost alone) and real trials
# (gaitforge-trial, the paper config). Both executors run 2 evaluations at once.
set -euo pipefail
build=$(cd "${1:?BUILD_DIR}" && pwd); population=${2:-32}; generations=${3:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'tools_stop' EXIT
tools_stop() { "$root/tools/slurm-cluster.sh" stop "$work/cluster" >/dev/null 2>&1 || true; rm -rf "$work"; }
eval "$("$root/tools/slurm-cluster.sh" start "$work/cluster")"

# config FILE COMMAND: paper.toml with another evaluation command and a [slurm] table.
config() {
  sed -e "s|^command = .*|command = $2|" "$root/configs/ga/paper.toml" >"$1"
  printf '\n[slurm]\nevaluations_per_task = 8\ncpus_per_task = 1\npoll_s = 0.2\n' >>"$1"
}
config "$work/empty.toml" '["sh", "-c", "echo fitness = 1.0 > {fitness}"]'
config "$work/trial.toml" '["{bindir}/gaitforge-trial", "--params", "{params}", "--fitness-out", "{fitness}", "--seed", "{seed}"]'

# run NAME CONFIG EXECUTOR: prints evaluations, wall seconds, evaluations per minute.
run() {
  local out="$work/$1"
  "$build/bin/gaitforge-evolve" --config "$2" --out "$out" --population "$population" --generations "$generations" \
    --workers 2 --executor "$3" >"$out.log" 2>&1 || { cat "$out.log" >&2; exit 1; }
  local evaluations wall
  evaluations=$(($(wc -l <"$out/evaluations.csv") - 1))
  wall=$(tail -1 "$out/generations.csv" | awk -F, '{print $NF}')
  awk -v n="$evaluations" -v w="$wall" -v name="$1" 'BEGIN {printf "%-14s %5d evaluations %8.2f s %8.0f evaluations/min\n", name, n, w, 60 * n / w}'
}
echo "population $population, $generations generations, $(nproc) cores"
run empty-local "$work/empty.toml" local
run empty-slurm "$work/empty.toml" slurm
run trial-local "$work/trial.toml" local
run trial-slurm "$work/trial.toml" slurm
