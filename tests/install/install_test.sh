#!/usr/bin/env bash
# install_test.sh BUILD_DIR: installs BUILD_DIR into a fresh prefix and, from an empty working
# directory with only that prefix's bin/ on the PATH, runs a server with an installed config, a
# trial of an installed gait and a short evolution of the installed GA config, each named by its
# relative path under share/gaitforge as in a checkout.
set -euo pipefail
build=$(cd "${1:?BUILD_DIR}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "install test: $*" >&2; exit 1; }

prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log" >&2; fail "cmake --install failed"; }
for file in bin/gaitforge-server bin/gaitforge-agent bin/gaitforge-trial bin/gaitforge-evolve bin/gaitforge-slurm-worker \
            share/gaitforge/configs/ga/paper.toml share/gaitforge/configs/gaits/paper-ga-walk.toml \
            share/gaitforge/configs/server/default.toml share/gaitforge/tools/plot_fitness.py share/gaitforge/tools/plot_trace.py; do
  [ -e "$prefix/$file" ] || fail "cmake --install left no $file"
done
[ -x "$prefix/share/gaitforge/tools/plot_fitness.py" ] || fail "plot_fitness.py is not executable"

mkdir "$work/elsewhere"
cd "$work/elsewhere"
export PATH="$prefix/bin:/usr/bin:/bin"

gaitforge-server --config configs/server/default.toml --agent-port 0 --server-port 0 --max-time 0.04 --quiet \
  >server.log 2>&1 || { cat server.log >&2; fail "gaitforge-server --config configs/server/default.toml failed"; }

gaitforge-trial --params configs/gaits/paper-ga-walk.toml --fitness-out fitness.toml --seed 1 >trial.log 2>&1 ||
  { cat trial.log >&2; fail "gaitforge-trial failed"; }
grep -Eq '^fitness = [0-9]' fitness.toml || fail "the trial wrote no fitness: $(cat fitness.toml)"

gaitforge-evolve --config configs/ga/paper.toml --out run --population 4 --generations 2 --trial 0.5 --workers 2 \
  >evolve.log 2>&1 || { cat evolve.log >&2; fail "gaitforge-evolve failed"; }
evaluations=$(($(wc -l <run/evaluations.csv) - 1))
[ "$evaluations" -ge 4 ] || fail "$evaluations evaluations in run/evaluations.csv"
if grep -v ',ok,' <(tail -n +2 run/evaluations.csv) >&2; then fail "an evaluation failed (above)"; fi
grep -q "plot: /usr/bin/python3 $prefix/share/gaitforge/tools/plot_fitness.py" evolve.log ||
  fail "gaitforge-evolve names no installed plot script: $(grep plot: evolve.log)"
echo "install test: trial and $evaluations evaluations from $prefix"
