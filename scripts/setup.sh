#!/usr/bin/env bash
# Installs the Debian packages etasim needs (only the missing ones) and builds it in Release.
# Usage: scripts/setup.sh [build-dir]     (default: build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"

packages=(
  cmake g++ ninja-build pkg-config
  libembree-dev libpcl-dev libopencv-dev libopencv-contrib-dev libeigen3-dev libglm-dev
  libtinygltf-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  opencv-doc  # real chessboard stereo pairs for the calibration test (examples/data/left01.jpg)
  slurm-wlm munge  # the one-node Slurm cluster of the scale-out test (scripts/slurm-cluster.sh)
  clang-14 libclang-rt-14-dev  # libFuzzer targets of the loaders (scripts/fuzz.sh)
  clang-format  # the style check of .ci/run (scripts/format-check.sh)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "etasim setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

jobs="$(nproc)"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  # ccache, where the machine has it, makes a rebuild in a fresh clone cheap (not required).
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
fi
cmake --build "$build" -j "$jobs"
