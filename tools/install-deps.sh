#!/usr/bin/env bash
# Installs gaitforge's build and test dependencies from Debian's packages.
# Idempotent: when every package is present it asks apt nothing and returns at once.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  dpkg-dev                        # dpkg-shlibdeps: the Debian package's dependencies (cpack -G DEB)
  clang libclang-rt-dev           # libFuzzer and the sanitizer runtime
  libode-dev libeigen3-dev libboost-dev
  libcli11-dev libtomlplusplus-dev libspdlog-dev libfmt-dev libpagmo-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-pil
  libjs-three chromium            # gaitforge-view serves three.js; its browser test runs headless chromium
  slurm-wlm munge                 # the Slurm executor's tests start a one-node cluster
  linux-perf strace               # tools/bench-trial.sh
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
