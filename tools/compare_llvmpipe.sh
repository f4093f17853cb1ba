#!/usr/bin/env bash
# tools/compare_llvmpipe.sh -- glint's frame time against Mesa llvmpipe's, on the two meshes of
# the frame-time requirement: the knot tube (scenes/bench_knot.json, 2,880 faces) and a ~50k
# face knot (scenes/bench_50k.json), at 1024x1024, 2 threads (LP_NUM_THREADS=2 for llvmpipe,
# --threads 2 for glint), one directional light, per-pixel Blinn-Phong.
#
# Both renderers read the same scene file (llvmpipe_bench --scene uses glint's scene module),
# so mesh, camera, light and material agree by construction. When a scene file is missing,
# llvmpipe_bench falls back to its built-in copy of the same workload (--procedural) and glint
# is skipped for that mesh. Each of RUNS runs times FRAMES frames after a warm-up; glint and
# llvmpipe runs alternate so that load from other processes hits both alike. Reported: the
# median over runs of each run's median frame time, and the range of run medians.
#
# Reported per mesh: draw against draw (the requirement), and glint's whole frame, resolve
# included, against llvmpipe's draw (stricter: only glint pays for its read-back).
#
# Usage: tools/compare_llvmpipe.sh [RUNS [FRAMES]]     (default 5 runs x 20 frames)
# Environment: BUILD=build dir (default build/), SIZE=WxH (default 1024x1024).
# Exit code: 0 when it measured (whatever the verdict), 1 when llvmpipe_bench cannot run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
runs=${1:-5}
frames=${2:-20}
size=${SIZE:-1024x1024}
threads=2

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
fi
if ! cmake --build "$build" --target llvmpipe_bench >&2; then
  echo "compare_llvmpipe: llvmpipe_bench does not build (EGL/GL missing? see cmake's tools: message)" >&2
  exit 1
fi
glint_built=yes
cmake --build "$build" --target glint >&2 || glint_built=no
bench=$build/tools/llvmpipe_bench
glint=$build/glint

# json_field FILE KEY: the first value of KEY anywhere in the JSON object in FILE (depth first).
json_field() {
  python3 - "$1" "$2" <<'PY'
import json, sys
def find(node, key):
    if isinstance(node, dict):
        if key in node:
            return node[key]
        for v in node.values():
            r = find(v, key)
            if r is not None:
                return r
    elif isinstance(node, list):
        for v in node:
            r = find(v, key)
            if r is not None:
                return r
    return None
try:
    with open(sys.argv[1]) as f:
        value = find(json.load(f), sys.argv[2])
except (OSError, ValueError):
    value = None
print("" if value is None else value)
PY
}
# summary V1 V2 ...: "median min max" of the numbers.
summary() {
  python3 -c 'import statistics, sys; v = [float(x) for x in sys.argv[1:]]; print("%.3f %.3f %.3f" % (statistics.median(v), min(v), max(v)))' "$@"
}

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "compare_llvmpipe: $runs runs x $frames frames, $size, $threads threads; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

verdicts=()
for case in knot:bench_knot.json 50k:bench_50k.json; do
  name=${case%%:*}
  scene=$root/scenes/${case#*:}
  if [ -f "$scene" ]; then
    llvmpipe_args=(--scene "$scene" --size "$size")
  else
    echo "compare_llvmpipe: $scene missing; llvmpipe uses its built-in copy (--procedural), glint is skipped" >&2
    llvmpipe_args=(--procedural "$([ "$name" = knot ] && echo knot || echo knot50k)" --size "$size")
  fi

  # Does `glint bench` work on this scene? One short run answers it.
  glint_ok=no
  if [ "$glint_built" = yes ] && [ -f "$scene" ] && [ -x "$glint" ]; then
    if "$glint" bench "$scene" --frames 1 --threads "$threads" --size "$size" \
      >"$tmp/probe.json" 2>"$tmp/probe.err" && [ -n "$(json_field "$tmp/probe.json" frame_ms)" ]; then
      glint_ok=yes
    fi
  fi

  # Per run: llvmpipe's frame (clear + draw + glFinish; its glReadPixels, timed once after
  # the frames, is shown but not compared: a single cold call, dominated by first touches of
  # the 16 MB destination); glint's draw (clear + passes: draw_ms) and its whole frame (draw +
  # resolve, the copy into the output image with its NaN/Inf check: frame_ms). The
  # requirement compares draw with draw; glint's whole frame against llvmpipe's draw (which
  # counts glint's read-back and not llvmpipe's) is printed beside it, the stricter test.
  lp=() lpr=() gl=() glf=() triangles=""
  for ((r = 0; r < runs; r++)); do
    LP_NUM_THREADS=$threads "$bench" "${llvmpipe_args[@]}" --frames "$frames" >"$tmp/lp.json"
    lp+=("$(json_field "$tmp/lp.json" frame_ms)")
    lpr+=("$(python3 -c "import sys; print(float(sys.argv[1]) + float(sys.argv[2]))" \
      "$(json_field "$tmp/lp.json" frame_ms)" "$(json_field "$tmp/lp.json" readback_ms)")")
    triangles=$(json_field "$tmp/lp.json" triangles)
    if [ "$glint_ok" = yes ]; then
      "$glint" bench "$scene" --frames "$frames" --threads "$threads" --size "$size" >"$tmp/gl.json"
      gl+=("$(json_field "$tmp/gl.json" draw_ms)")
      glf+=("$(json_field "$tmp/gl.json" frame_ms)")
    fi
  done
  read -r lp_med lp_min lp_max < <(summary "${lp[@]}")
  read -r lpr_med lpr_min lpr_max < <(summary "${lpr[@]}")
  echo "$name ($triangles triangles): llvmpipe draw $lp_med ms (run medians $lp_min..$lp_max); one cold glReadPixels $(python3 -c "import sys; print('%.1f' % (float(sys.argv[1]) - float(sys.argv[2])))" "$lpr_med" "$lp_med") ms"
  if [ "$glint_ok" = yes ]; then
    read -r gl_med gl_min gl_max < <(summary "${gl[@]}")
    read -r glf_med glf_min glf_max < <(summary "${glf[@]}")
    ratio=$(python3 -c "import sys; print('%.3f' % (float(sys.argv[1]) / float(sys.argv[2])))" "$gl_med" "$lp_med")
    ratio_rb=$(python3 -c "import sys; print('%.3f' % (float(sys.argv[1]) / float(sys.argv[2])))" "$glf_med" "$lp_med")
    met=$(python3 -c "import sys; print('met' if float(sys.argv[1]) < 1 else 'NOT met')" "$ratio")
    echo "$name ($triangles triangles): glint    draw $gl_med ms (run medians $gl_min..$gl_max), with resolve $glf_med ms ($glf_min..$glf_max)"
    echo "$name: glint/llvmpipe draw = $ratio  (requirement < 1: $met); glint frame with resolve / llvmpipe draw = $ratio_rb"
    verdicts+=("$name: $met")
  else
    why="glint bench is unavailable"
    [ "$glint_built" = no ] && why="$why (glint does not build)"
    [ ! -f "$scene" ] && why="$why (no $scene)"
    [ -s "$tmp/probe.err" ] && why="$why: $(head -c 200 "$tmp/probe.err" | head -n 1)"
    echo "$name: $why"
    verdicts+=("$name: not measured")
  fi
  rm -f "$tmp/probe.err"
done
echo "compare_llvmpipe: load average at end: $(cut -d' ' -f1-3 /proc/loadavg); ${verdicts[*]}"
