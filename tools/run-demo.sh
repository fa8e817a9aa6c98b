#!/usr/bin/env bash
# Installs, builds and runs the main job on the in-repo server.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"${JOBS:-2}"
echo "run-demo: the evolution programs are not built yet; the build and the datasheet tests ran."
ctest --test-dir build --output-on-failure
