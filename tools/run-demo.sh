#!/usr/bin/env bash
# The main job, from nothing: install, build, then an evolution from a random population on the
# in-repo server (gaitforge-evolve -> gaitforge-trial -> gaitforge-server + gaitforge-agent):
# configs/ga/demo.toml, the paper's GA in the crouch-19 family (the paper's 19 genes), at most
# 905 trials of 8 s, its best gaits validated over 20 s. It prints one line per generation, the
# best gait as a Table-1-style table with its speed and the validation, then how the best gait
# and the shipped gaits compare over 20 s (tools/compare_gaits.py).
# Settings: SEED (1), WORKERS (2), OUT; POPULATION, GENERATIONS, TRIAL_S override the config.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"${JOBS:-2}" --target gaitforge-evolve gaitforge-trial gaitforge-server gaitforge-agent

out=${OUT:-runs/demo-$(date +%Y%m%d-%H%M%S)}
overrides=()
[[ -n ${POPULATION:-} ]] && overrides+=(--population "$POPULATION")
[[ -n ${GENERATIONS:-} ]] && overrides+=(--generations "$GENERATIONS")
[[ -n ${TRIAL_S:-} ]] && overrides+=(--trial "$TRIAL_S")
build/bin/gaitforge-evolve --config configs/ga/demo.toml --out "$out" \
  --workers "${WORKERS:-2}" --seed "${SEED:-1}" "${overrides[@]}"

/usr/bin/python3 tools/plot_fitness.py "$out" >/dev/null && echo "fitness plot: $out/fitness.png"
best=$out/best.toml
[[ -f $out/best-validated.toml ]] && best=$out/best-validated.toml
echo
echo "How the run's best gait ($best) compares with the shipped ones:"
/usr/bin/python3 tools/compare_gaits.py "$best" --shipped --length 20
echo
echo "replay the best gait: build/bin/gaitforge-trial --params $best --fitness-out /tmp/f.toml --trace-out /tmp/t.csv"
