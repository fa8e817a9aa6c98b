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
# scatter, so read the ratios printed in the same run. The new build also runs as `kept`: its
# trials on a worker's kept server (gaitforge-trial --worker), whose CPU is counted by attaching
# perf to it (`perf stat -p`, `perf record -p`) for the trials' duration; old and new trials run
# with a server of their own (--fresh-server where the build knows it). With server_bench in the
# new build's bin, it also prints the floor: what the walk's cycles cost to pass between two
# processes that do nothing else.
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

export XDG_RUNTIME_DIR="$work/runtime"  # the kept server's folder, ended with the bench
mkdir -p "$XDG_RUNTIME_DIR"
export kept_worker="bench-$$"

# gaitforge-trial's server flag for a tag: the kept server, or one of its own where the build
# has kept servers at all (an old build has neither flag).
server_flag() {  # bin_dir tag
  if [ "$2" = kept ]; then echo "--worker $kept_worker"
  elif "$1/gaitforge-trial" --help | grep -q -- --fresh-server; then echo --fresh-server; fi
}

run_trials() {  # bin_dir out_prefix count flags [wrapper...]
  local bin=$1 out=$2 count=$3 flags=$4
  shift 4
  for ((i = 0; i < count; i++)); do
    # shellcheck disable=SC2086
    "$@" "$bin/gaitforge-trial" --params "$gait" --fitness-out "$out-$i.toml" --seed 1 $flags 2>/dev/null
  done
}

kept_pid() { cut -d' ' -f1 "$XDG_RUNTIME_DIR"/gaitforge-kept-servers/*/state; }

# Runs `command...` with, for the kept tag, perf attached to the kept server meanwhile.
with_kept_server() {  # tag perf_args_for_server... -- command...
  local tag=$1
  shift
  local server_args=()
  while [ "$1" != -- ]; do server_args+=("$1"); shift; done
  shift
  if [ "$tag" != kept ]; then "$@"; return; fi
  perf "${server_args[@]}" -p "$(kept_pid)" 2>/dev/null &
  local watcher=$!
  sleep 0.5  # perf attached
  "$@"
  kill -INT "$watcher" 2>/dev/null || true
  wait "$watcher" || true
}

# Total CPU (ms per trial) of gaitforge-trial and its children (and the kept server).
total_cpu_ms() {  # bin_dir tag
  local stat="$work/$2.stat" flags
  flags=$(server_flag "$1" "$2")
  [ "$2" = kept ] && run_trials "$1" "$work/warm" 1 "$flags"
  with_kept_server "$2" stat -x, -e task-clock -o "$work/$2-srv.stat" -- \
    perf stat -x, -e task-clock -o "$stat" -- bash -c "$(declare -f run_trials); run_trials '$1' '$work/$2' $trials '$flags'"
  [ "$2" = kept ] && cat "$work/$2-srv.stat" >> "$stat"
  awk -F, -v n="$trials" '$3 == "task-clock" { s += $1 } END { printf "%.1f", s / n }' "$stat"
}

# Inclusive share (%) of samples per process and function, of the samples in one recording.
shares_of() {  # perf_file shares_file
  perf report -i "$1" --children --sort comm,sym --stdio -g none --percent-limit 0 2>/dev/null |
    awk '$1 ~ /%$/ { comm = $3; p = $1; sub(/^[^[]*\[[.k]\] /, ""); sub(/[ \t]+$/, ""); printf "%s\t%s\t%s\n", comm, $0, p }' \
      > "$2"
  # Self samples per process (its whole CPU).
  perf report -i "$1" --no-children --sort comm --stdio -g none 2>/dev/null |
    awk '$1 ~ /%$/ { printf "%s\tTOTAL\t%s\n", $2, $1 }' >> "$2"
}

profile() {  # bin_dir tag
  local flags
  flags=$(server_flag "$1" "$2")
  with_kept_server "$2" record -q -F 2000 --call-graph dwarf,16384 -o "$work/$2-srv.perf" -- \
    perf record -q -F 2000 --call-graph dwarf,16384 -o "$work/$2.perf" -- \
    bash -c "$(declare -f run_trials); run_trials '$1' '$work/$2-p' $trials '$flags'" 2>/dev/null
  shares_of "$work/$2.perf" "$work/$2.shares"
  if [ "$2" = kept ]; then
    # The kept server's own recording, as shares of the whole trial's CPU.
    shares_of "$work/$2-srv.perf" "$work/$2-srv.shares"
    local server_ms trials_ms
    server_ms=$(awk -F, -v n="$trials" '$3 == "task-clock" { printf "%.3f", $1 / n }' "$work/$2-srv.stat")
    trials_ms=$(awk -v a="${cpu[$2]}" -v b="$server_ms" 'BEGIN { printf "%.3f", a - b }')
    awk -F'\t' -v f="$(awk -v a="$trials_ms" -v t="${cpu[$2]}" 'BEGIN { print a / t }')" \
      '{ gsub(/%/, "", $3); printf "%s\t%s\t%.4f\n", $1, $2, $3 * f }' "$work/$2.shares" > "$work/$2.tmp"
    awk -F'\t' -v f="$(awk -v a="$server_ms" -v t="${cpu[$2]}" 'BEGIN { print a / t }')" \
      '{ gsub(/%/, "", $3); printf "%s\t%s\t%.4f\n", $1, $2, $3 * f }' "$work/$2-srv.shares" >> "$work/$2.tmp"
    mv "$work/$2.tmp" "$work/$2.shares"
  fi
}

share() {  # tag comm symbol -> percent of all samples
  awk -F'\t' -v c="$2" -v s="$3" '$1 == c && $2 == s { gsub(/%/, "", $3); v += $3 } END { printf "%.2f", v + 0 }' "$work/$1.shares"
}

syscalls_per_trial() {  # bin_dir tag
  local flags
  flags=$(server_flag "$1" "$2")
  # shellcheck disable=SC2086
  strace -f -c -o "$work/$2.strace" "$1/gaitforge-trial" --params "$gait" --fitness-out "$work/$2-s.toml" --seed 1 \
    $flags 2>/dev/null
  if [ "$2" = kept ]; then
    # The kept server's own, for the same trial.
    strace -f -c -o "$work/$2-srv.strace" -p "$(kept_pid)" 2>/dev/null &
    local watcher=$!
    sleep 0.5
    # shellcheck disable=SC2086
    "$1/gaitforge-trial" --params "$gait" --fitness-out "$work/$2-s2.toml" --seed 1 $flags 2>/dev/null
    sleep 0.2
    kill -INT "$watcher" 2>/dev/null || true
    wait "$watcher" || true
    awk '$NF == "total" { s += $(NF-2) } END { print s }' "$work/$2.strace" "$work/$2-srv.strace"
    return
  fi
  awk '$NF == "total" { print $(NF-2) }' "$work/$2.strace"
}

tags=(old new kept)
dir_of() { if [ "$1" = old ]; then echo "$old_dir"; else echo "$new_dir"; fi; }
declare -A cpu syscalls
for tag in "${tags[@]}"; do
  dir=$(dir_of "$tag")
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
  cmp -s "$work/new-$i.toml" "$work/kept-$i.toml" || echo "FITNESS FILES DIFFER: walk trial $i, kept server"
done
# The new build's evolution runs on kept servers by default; "new" here asks for fresh ones.
sed 's|"{seed}"\]|"{seed}", "--fresh-server"]|' "$repo/configs/ga/paper.toml" > "$work/paper-fresh.toml"
for tag in "${tags[@]}"; do
  config=$repo/configs/ga/paper.toml
  [ "$tag" = new ] && config=$work/paper-fresh.toml
  # An older build reads its own tree's config (the same GA and genes, without the newer keys).
  [ "$tag" = old ] && [ -f "$old_dir/../configs/ga/paper.toml" ] && config=$old_dir/../configs/ga/paper.toml
  "$(dir_of "$tag")/bin/gaitforge-evolve" --config "$config" --out "$work/$tag-run" --population 32 \
    --generations 1 --workers 2 > /dev/null 2>&1
done
compared=0
fell=0
for fitness in "$work"/old-run/gen-*/ind-*/fitness.toml; do
  twin=$work/new-run/${fitness#"$work/old-run/"}
  same_fitness "$fitness" "$twin" || echo "FITNESS FILES DIFFER: ${fitness#"$work/old-run/"}"
  cmp -s "$twin" "$work/kept-run/${fitness#"$work/old-run/"}" || echo "FITNESS FILES DIFFER: ${fitness#"$work/old-run/"}, kept server"
  compared=$((compared + 1))
  grep -q '^fell = true' "$fitness" && fell=$((fell + 1))
done
echo "fitness files compared (every shared key = value line), old against new: $((compared + trials)) ($fell of them falls)"
echo "and byte for byte, new (a server per trial) against kept (the worker's kept server): $((compared + trials))"
grep -q 'kept server' "$work"/kept-run/gen-000/ind-000/log.txt 2>/dev/null && echo "(the kept run fell back: see its logs)"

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
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a > 0) printf "%.2f", b / a }'; }
printf "\n%-52s %9s %9s %9s %8s %8s\n" "CPU per trial (ms), stage" old new kept new/old kept/old
for entry in "${stages[@]}"; do
  IFS='|' read -r comm symbol label <<<"$entry"
  o=$(ms "$(share old "$comm" "$symbol")" "${cpu[old]}")
  n=$(ms "$(share new "$comm" "$symbol")" "${cpu[new]}")
  k=$(ms "$(share kept "$comm" "$symbol")" "${cpu[kept]}")
  printf "%-52s %9s %9s %9s %8s %8s\n" "$label" "$o" "$n" "$k" "$(ratio "$o" "$n")" "$(ratio "$o" "$k")"
done
printf "%-52s %9s %9s %9s %8s %8s\n" "all processes (perf stat)" "${cpu[old]}" "${cpu[new]}" "${cpu[kept]}" \
  "$(ratio "${cpu[old]}" "${cpu[new]}")" "$(ratio "${cpu[old]}" "${cpu[kept]}")"
for tag in "${tags[@]}"; do
  step=$(ms "$(share $tag gaitforge-serve gaitforge::sim::step)" "${cpu[$tag]}")
  printf "%s: all / simulation steps = %s; syscalls per trial (strace -f -c) %s\n" "$tag" \
    "$(awk -v a="${cpu[$tag]}" -v b="$step" 'BEGIN { printf "%.2f", a / b }')" "${syscalls[$tag]}"
done
# The floor under any two-process trial: the same cycle's bytes passed between two processes
# that do nothing else (server_bench's BM_TwoProcessCycleExchange over loopback TCP, with a
# step's length of work on the server's side), times the walk's cycles.
if [ -x "$new_dir/bin/server_bench" ]; then
  per_cycle_us=$("$new_dir/bin/server_bench" --benchmark_filter='TwoProcessCycleExchange/unix:0/step_us:230' 2>/dev/null |
    awk '/^BM_/ { for (i = 1; i <= NF; i++) if ($i ~ /^both_processes_cpu_us\/cycle=/) { v = $i; sub(/.*=/, "", v); print v } }')
  step=$(ms "$(share kept gaitforge-serve gaitforge::sim::step)" "${cpu[kept]}")
  awk -v us="$per_cycle_us" -v step="$step" 'BEGIN { ms = us * 557 / 1000;
    printf "the bare exchange of the walk'"'"'s 557 cycles between two processes: %.1f ms = %.2f of the kept trial'"'"'s steps\n", ms, ms / step }'
fi

echo
echo "evaluations per minute (ga_bench, wall time), rounds alternating old and new (new: on kept servers):"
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
