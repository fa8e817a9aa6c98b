#!/usr/bin/env bash
# The whole test suite from nothing: install dependencies, build, test.
#   1. the main build tree (build/): every test program, ctest
#   2. a clang libFuzzer tree (build-fuzz/): each fuzz target for FUZZ_SECONDS (default 60)
#   3. an ASan+UBSan tree (build-asan/): the tests labelled `sanitize` (last, so ctest's summary
#      closes the output)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}

tools/install-deps.sh

echo "== main build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== fuzz build (libFuzzer)"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGAITFORGE_FUZZ=ON -DGAITFORGE_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j"$jobs" --target fuzz_targets
tools/fuzz.sh build-fuzz "${FUZZ_SECONDS:-60}"

echo "== sanitizer build (ASan+UBSan)"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DGAITFORGE_SANITIZE=ON \
  -DGAITFORGE_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$jobs" --target sanitize_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L sanitize
