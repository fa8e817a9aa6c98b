#!/usr/bin/env bash
# The main job, from nothing: install, build, then a short evolution of the paper's 19-gene walk
# on the in-repo server (gaitforge-evolve -> gaitforge-trial -> gaitforge-server + gaitforge-agent).
# It prints one line per generation, then the best gait as a Table-1-style table with its speed.
# Settings: POPULATION (40), GENERATIONS (20), TRIAL_S (5), WORKERS (2), SEED (1), OUT.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"${JOBS:-2}" --target gaitforge-evolve gaitforge-trial gaitforge-server gaitforge-agent

out=${OUT:-runs/demo-$(date +%Y%m%d-%H%M%S)}
build/bin/gaitforge-evolve --config configs/ga/paper.toml --out "$out" \
  --population "${POPULATION:-40}" --generations "${GENERATIONS:-20}" --trial "${TRIAL_S:-5}" \
  --workers "${WORKERS:-2}" --seed "${SEED:-1}"

/usr/bin/python3 tools/plot_fitness.py "$out" >/dev/null && echo "fitness plot: $out/fitness.png"
echo "replay the best gait: build/bin/gaitforge-trial --params $out/best.toml --fitness-out /tmp/f.toml --trace-out /tmp/t.csv"
