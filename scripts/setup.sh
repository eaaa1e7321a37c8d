#!/usr/bin/env bash
# Set-up for a fresh Debian 12 machine: installs the Debian packages hydroflex needs when they are
# missing, then configures and builds in Release (build/). Needs no standard input.
#   bash scripts/setup.sh              # Release build in build/
#   bash scripts/setup.sh --sanitize   # ASan + UBSan build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libeigen3-dev libsuitesparse-dev libspectra-dev
          libnlopt-cxx-dev libnlopt-dev coinor-libipopt-dev libyaml-cpp-dev libgtest-dev libgmock-dev
          libbenchmark-dev libcli11-dev nlohmann-json3-dev python3 python3-matplotlib calculix-ccx
          libopenblas0-openmp)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" < /dev/null
fi

build=build
opts=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  build=build-asan
  opts=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DHF_ENABLE_SANITIZERS=ON -DHF_BUILD_BENCHMARKS=OFF)
fi
cmake -S . -B "$build" "${opts[@]}" > /dev/null
cmake --build "$build" -j"$(nproc)"
