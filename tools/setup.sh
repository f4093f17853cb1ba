#!/usr/bin/env bash
# tools/setup.sh -- everything the two README commands need, done once, quick when done.
#  1. Debian packages that are missing are installed (as root, with apt-get).
#  2. CMake configures build/ (Ninja, Release) if it has not, and builds. (Configuring also
#     extracts the real meshes the scenes use from Debian's libcgal-demo into build/meshes/.)
# Usage: tools/setup.sh [--packages-only | ninja targets...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build"

packages=(cmake ninja-build g++ pkg-config libcgal-dev libeigen3-dev libopenimageio-dev
  openimageio-tools libopenexr-dev libpng-dev libglm-dev nlohmann-json3-dev doctest-dev libcgal-demo
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libvulkan-dev mesa-vulkan-drivers glslc
  vulkan-validationlayers python3 python3-yaml dpkg-dev libmd-dev chromium
  clang-format  # ctest "style: every C++ file is clang-format clean"
  clang-14  # ctest "build: the AVX2 blocks compile with clang" (tools/fuzz.sh's compiler)
  time  # GNU time: the peak memory studies/perf/speed_table.py reports
  linux-perf)  # perf: studies/perf/knot1_state.py's wake-up probe, shared_threads.py --perf-stat
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: missing packages and not root; run: sudo apt-get install ${missing[*]}" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

if [ "${1:-}" = "--packages-only" ]; then
  exit 0
fi

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
fi
cmake --build "$build" -- "$@" >&2
