#!/usr/bin/env bash
# Where the CPU of one walking trial goes, and evaluations per minute, for two builds in one run.
#
#   tools/bench-trial.sh OLD_BUILD_DIR NEW_BUILD_DIR [TRIALS] [ROUNDS]
#
# Each BUILD_DIR/bin holds gaitforge-trial, gaitforge-server, gaitforge-agent and ga_bench. For
# each build, TRIALS trials of configs/gaits/paper-ga-walk.toml (seed 1) run through
# gaitforge-trial: under `perf stat` for the CPU of all three processes, and under
# `perf record --call-graph dwarf` for the share of each stage (inclusive samples of the
# functions named below, scaled to the measured CPU); one more under `strace -f -c` counts the
# syscalls. A syscall's user-side stack is not always unwound, so the kernel-side rows are the
# ones to read for syscalls. Then ga_bench's real-trial benchmarks (a standing genome, 16 random genomes of the
# paper's bounds; 1 and 2 workers) run ROUNDS times, old and new alternating. Needs perf and
# strace; the figures are per trial (the walk runs 557 cycles) and shares of a loaded machine
# scatter, so read the ratios printed in the same run.
set -euo pipefail

old_dir=${1:?old build dir}
new_dir=${2:?new build dir}
trials=${3:-5}
rounds=${4:-2}
repo=$(cd "$(dirname "$0")/.." && pwd)
export gait="$repo/configs/gaits/paper-ga-walk.toml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"

run_trials() {  # bin_dir out_prefix count [wrapper...]
  local bin=$1 out=$2 count=$3
  shift 3
  for ((i = 0; i < count; i++)); do
    "$@" "$bin/gaitforge-trial" --params "$gait" --fitness-out "$out-$i.toml" --seed 1 2>/dev/null
  done
}

# Total CPU (ms per trial) of gaitforge-trial and its children.
total_cpu_ms() {  # bin_dir tag
  local stat="$work/$2.stat"
  perf stat -x, -e task-clock -o "$stat" -- bash -c "$(declare -f run_trials); run_trials '$1' '$work/$2' $trials"
  awk -F, -v n="$trials" '$3 == "task-clock" { printf "%.1f", $1 / n }' "$stat"
}

# Inclusive share (%) of samples per process and function.
profile() {  # bin_dir tag
  perf record -q -F 2000 --call-graph dwarf,16384 -o "$work/$2.perf" -- \
    bash -c "$(declare -f run_trials); run_trials '$1' '$work/$2-p' $trials" 2>/dev/null
  perf report -i "$work/$2.perf" --children --sort comm,sym --stdio -g none --percent-limit 0 2>/dev/null |
    awk '$1 ~ /%$/ { comm = $3; p = $1; sub(/^[^[]*\[[.k]\] /, ""); sub(/[ \t]+$/, ""); printf "%s\t%s\t%s\n", comm, $0, p }' \
      > "$work/$2.shares"
  # Self samples per process (its whole CPU).
  perf report -i "$work/$2.perf" --no-children --sort comm --stdio -g none 2>/dev/null |
    awk '$1 ~ /%$/ { printf "%s\tTOTAL\t%s\n", $2, $1 }' >> "$work/$2.shares"
}

share() {  # tag comm symbol -> percent of all samples
  awk -F'\t' -v c="$2" -v s="$3" '$1 == c && $2 == s { gsub(/%/, "", $3); v += $3 } END { printf "%.2f", v + 0 }' "$work/$1.shares"
}

syscalls_per_trial() {  # bin_dir tag
  strace -f -c -o "$work/$2.strace" "$1/gaitforge-trial" --params "$gait" --fitness-out "$work/$2-s.toml" --seed 1 2>/dev/null
  awk '$NF == "total" { print $(NF-2) }' "$work/$2.strace"
}

declare -A cpu syscalls
for tag in old new; do
  dir=$old_dir
  [ "$tag" = new ] && dir=$new_dir
  cpu[$tag]=$(total_cpu_ms "$dir/bin" "$tag")
  profile "$dir/bin" "$tag"
  syscalls[$tag]=$(syscalls_per_trial "$dir/bin" "$tag")
done

# The same fitness bits: the walk above, and the paper config's first generation (32 random
# genomes of seed 1, most of them falling) through each build's gaitforge-evolve. Every
# `key = value` line the two files both hold must be identical (an older build may write fewer).
same_fitness() {  # file_a file_b
  awk -F' = ' 'NR == FNR { if (NF == 2) value[$1] = $2; next }
    NF == 2 && ($1 in value) { shared++; if (value[$1] != $2) differ = 1 }
    END { exit (differ || !shared) }' "$1" "$2"
}
for ((i = 0; i < trials; i++)); do
  same_fitness "$work/old-$i.toml" "$work/new-$i.toml" || echo "FITNESS FILES DIFFER: walk trial $i"
done
for tag in old new; do
  dir=$old_dir
  [ "$tag" = new ] && dir=$new_dir
  "$dir/bin/gaitforge-evolve" --config "$repo/configs/ga/paper.toml" --out "$work/$tag-run" --population 32 \
    --generations 1 --workers 2 > /dev/null 2>&1
done
compared=0
fell=0
for fitness in "$work"/old-run/gen-*/ind-*/fitness.toml; do
  twin=$work/new-run/${fitness#"$work/old-run/"}
  same_fitness "$fitness" "$twin" || echo "FITNESS FILES DIFFER: ${fitness#"$work/old-run/"}"
  compared=$((compared + 1))
  grep -q '^fell = true' "$fitness" && fell=$((fell + 1))
done
echo "fitness files compared (every shared key = value line), old against new: $((compared + trials)) ($fell of them falls)"

stages=(
  "gaitforge-serve|gaitforge::sim::step|server: simulation steps (sim::step)"
  "gaitforge-serve|gaitforge::server::Match::agent_frame|server: agent frames (parse, realise)"
  "gaitforge-serve|gaitforge::server::Match::generate_percept|server: percepts (sensors, write)"
  "gaitforge-serve|gaitforge::server::Match::delta_monitor_frame[abi:cxx11]|server: monitor delta frames (build, write)"
  "gaitforge-serve|gaitforge::server::Match::full_monitor_frame[abi:cxx11]|server: monitor full frames (build, write)"
  "gaitforge-serve|entry_SYSCALL_64_after_hwframe|server: syscalls (kernel side)"
  "gaitforge-serve|TOTAL|server: all"
  "gaitforge-agent|gaitforge::agent::Trial::on_percept|agent: percepts (parse, gait, compose)"
  "gaitforge-agent|gaitforge::protocol::parse_percept|agent:   of which parse_percept"
  "gaitforge-agent|gaitforge::agent::Trial::on_monitor_frame|agent: monitor frames (parse, apply, read)"
  "gaitforge-agent|entry_SYSCALL_64_after_hwframe|agent: syscalls (kernel side)"
  "gaitforge-agent|TOTAL|agent: all"
  "gaitforge-trial|TOTAL|gaitforge-trial (wrapper, forks, the children's exec)"
  "gaitforge-serve|_dl_start|server: dynamic loading (ld.so)"
  "gaitforge-agent|_dl_start|agent: dynamic loading (ld.so)"
  "gaitforge-trial|_dl_start|gaitforge-trial: dynamic loading (ld.so)"
)

ms() { awk -v p="$1" -v c="$2" 'BEGIN { printf "%.1f", p * c / 100 }'; }
printf "\n%-52s %10s %10s %7s\n" "CPU per trial (ms), stage" old new new/old
for entry in "${stages[@]}"; do
  IFS='|' read -r comm symbol label <<<"$entry"
  o=$(ms "$(share old "$comm" "$symbol")" "${cpu[old]}")
  n=$(ms "$(share new "$comm" "$symbol")" "${cpu[new]}")
  printf "%-52s %10s %10s %7s\n" "$label" "$o" "$n" "$(awk -v a="$o" -v b="$n" 'BEGIN { if (a > 0) printf "%.2f", b / a }')"
done
printf "%-52s %10s %10s %7s\n" "all processes (perf stat)" "${cpu[old]}" "${cpu[new]}" \
  "$(awk -v a="${cpu[old]}" -v b="${cpu[new]}" 'BEGIN { printf "%.2f", b / a }')"
for tag in old new; do
  step=$(ms "$(share $tag gaitforge-serve gaitforge::sim::step)" "${cpu[$tag]}")
  printf "%s: all / simulation steps = %s; syscalls per trial (strace -f -c) %s\n" "$tag" \
    "$(awk -v a="${cpu[$tag]}" -v b="$step" 'BEGIN { printf "%.2f", a / b }')" "${syscalls[$tag]}"
done

echo
echo "evaluations per minute (ga_bench, wall time), rounds alternating old and new:"
touch "$work/evals"
for ((r = 1; r <= rounds; r++)); do
  for tag in old new; do
    dir=$old_dir
    [ "$tag" = new ] && dir=$new_dir
    "$dir/bin/ga_bench" --benchmark_filter='RealTrials' 2>/dev/null |
      awk -v tag="$tag" -v r="$r" '/^BM_RealTrials/ { for (i = 1; i <= NF; i++) if ($i ~ /^evaluations=/) {
        v = $i; sub(/evaluations=/, "", v); m = 1; if (v ~ /k\/s$/) m = 1000; sub(/k?\/s$/, "", v)
        printf "%s\t%s\t%s\t%.0f\n", r, tag, $1, v * m * 60 } }' >> "$work/evals"
  done
done
printf "%-34s %10s %10s %7s\n" benchmark "old/min" "new/min" new/old
awk -F'\t' '{ s[$3, $2] += $4; n[$3, $2]++; names[$3] = 1 }
  END { for (b in names) printf "%-34s %10.0f %10.0f %7.2f\n", b, s[b, "old"] / n[b, "old"], s[b, "new"] / n[b, "new"],
        (s[b, "new"] / n[b, "new"]) / (s[b, "old"] / n[b, "old"]) }' "$work/evals" | sort
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
