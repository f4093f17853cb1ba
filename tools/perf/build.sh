#!/usr/bin/env bash
# tools/perf/build.sh BUILD_DIR -- links tools/perf/frame_bench against the static libraries of
# BUILD_DIR (ninja -C BUILD_DIR glint_render glint_scene first). By hand, not in CMake: a scratch
# tool that must link without OpenImageIO at run time (--as-needed) for valgrind (glint itself
# no longer links it either: issue 17).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
b=${1:?usage: build.sh BUILD_DIR}
g++ -std=c++20 -O2 -ffp-contract=off -fno-fast-math -I "$root/include" -I "$root/src" \
  "$root/tools/perf/frame_bench.cpp" -o "$b/frame_bench" -Wl,--as-needed \
  "$b/libglint_render.a" "$b/libglint_scene.a" "$b/libglint_highlight.a" "$b/libglint_curvature.a" \
  "$b/libglint_shading.a" "$b/libglint_image.a" "$b/libglint_raster.a" "$b/libglint_mesh.a" \
  "$b/libglint_core.a" -lOpenEXR-3_1 -lOpenEXRCore-3_1 -lIlmThread-3_1 -lIex-3_1 -lImath-3_1 \
  -lpng16 -lz -ldl -lgmp -lmpfr -lpthread
