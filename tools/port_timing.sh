#!/usr/bin/env bash
# tools/port_timing.sh [REPS] [FRAMES] -- glint against its ports, the GLSL port on llvmpipe
# and the Vulkan port on lavapipe, frame time side by side (README, "glint and its ports").
#
# For the knot, head and mannequin table scenes, at 512x512 and 1024x1024, the base pass alone
# (the scene without its "highlights" section) and with highlights: `glint bench --threads 2`,
# `glint-gl bench` and `glint-vk bench` (GLINT_VK_VALIDATION=off: no validation layer) with
# LP_NUM_THREADS=2, REPS (default 5) alternating runs (glint, glint-gl, glint-vk, glint, ...)
# of FRAMES (default 20) frames each; the median of the runs' frame_ms medians, and glint /
# port for each port, from the same runs. glint's goal: at most half of a port's frame time in
# every row. SCENES="a b" picks others. Prints a markdown table on stdout, progress on stderr.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
reps=${1:-5}
frames=${2:-20}
glint=${GLINT:-$root/build/glint}
port=${GLINT_GL:-$root/build/glint-gl}
vk=${GLINT_VK:-$root/build/glint-vk}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The base-pass variant of a scene: the same file without "highlights", its mesh path made
# absolute so that the copy can live elsewhere ("$GLINT_MESH_DIR/..." resolves anywhere).
base_variant() {
  python3 - "$1" "$2" <<'PY'
import json, os, sys
src, dst = sys.argv[1], sys.argv[2]
scene = json.load(open(src))
scene.pop("highlights", None)
mesh = scene.get("mesh", {})
if "file" in mesh and not os.path.isabs(mesh["file"]) and not mesh["file"].startswith("$"):
    mesh["file"] = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(src)), mesh["file"]))
json.dump(scene, open(dst, "w"))
PY
}

frame_ms() { python3 -c 'import json,sys; print(json.load(sys.stdin)["frame_ms"])'; }
median() { python3 -c 'import statistics,sys; print("%.3f" % statistics.median(float(x) for x in sys.argv[1:]))' "$@"; }

echo "| scene | size | passes | glint frame ms | glint-gl (llvmpipe) frame ms | glint-vk (lavapipe) frame ms | glint / glint-gl | glint / glint-vk |"
echo "|---|---|---|---:|---:|---:|---:|---:|"
for name in ${SCENES:-table_knot table_head table_mannequin}; do
  base_variant "$root/scenes/$name.json" "$tmp/$name-base.json"
  for size in 512 1024; do
    for mode in base highlights; do
      scene=$root/scenes/$name.json
      [ $mode = base ] && scene=$tmp/$name-base.json
      g=() p=() v=()
      for ((r = 0; r < reps; ++r)); do
        echo "port_timing: $name ${size}^2 $mode run $((r + 1))/$reps" >&2
        g+=("$("$glint" bench "$scene" --size ${size}x${size} --threads 2 --frames "$frames" | frame_ms)")
        p+=("$(LP_NUM_THREADS=2 "$port" bench "$scene" --size ${size}x${size} --frames "$frames" 2>/dev/null | frame_ms)")
        v+=("$(GLINT_VK_VALIDATION=off LP_NUM_THREADS=2 "$vk" bench "$scene" --size ${size}x${size} --frames "$frames" 2>/dev/null | frame_ms)")
      done
      gm=$(median "${g[@]}")
      pm=$(median "${p[@]}")
      vm=$(median "${v[@]}")
      ratios=$(python3 -c "print('%.2f | %.2f' % ($gm / $pm, $gm / $vm))")
      echo "| $name | ${size}x${size} | $mode | $gm | $pm | $vm | $ratios |"
    done
  done
done
