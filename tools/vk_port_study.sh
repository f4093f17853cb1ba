#!/usr/bin/env bash
# tools/vk_port_study.sh [--update] [OUT] -- the Vulkan port's tables of docs/porting.md ("The
# Vulkan port, measured"), made from one run (about 20 minutes on 2 cores; progress on stderr,
# markdown on stdout; with --update, also rewrites the three generated sections of
# docs/porting.md, vk-goldens, vk-unseen and vk-faults):
#  1. every golden scene rendered by build/glint-vk under validation (as ctest "vk: render"),
#     `glint port check`, and every figure against its threshold (tools/port_margins.py);
#  2. the two unseen scenes (tests/port/unseen_scenes.sh, ctest "vk: unseen scenes"), the same;
#  3. every fault build build/faults/glint-vk-NAME on every golden scene: what catches it (the
#     validation message that fails the render, or port check), how many scenes FAIL, and the
#     largest figure-to-threshold ratio of any scene (issue 24 wants a fault to fail by 3x).
# OUT (default build/vk-study) keeps the candidates and reports.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
update=0
if [ "${1:-}" = "--update" ]; then
  update=1
  shift
fi
out=${1:-$root/build/vk-study}
build=${BUILD:-$root/build}
glint=$build/glint
vk=$build/glint-vk
rm -rf "$out"
mkdir -p "$out"
echo "vk_port_study: $("$vk" info)" >&2

# What each fault build gets wrong (ports/vk/vk_renderer.cpp, GLINT_VK_FAULT_*).
declare -A wrong=(
  [barrier_stage]="the colour target's barrier before the read-back with the right layouts and no source stage"
  [depth_range]="OpenGL's clip depth, z/w in [-1, 1] (glm's \`*_NO\` matrices)"
  [front_face]="\`VK_FRONT_FACE_CLOCKWISE\` after the y flip"
  [mat3_packing]="the normal matrix uploaded as glm::mat3's 36 bytes into std140's 48"
  [missing_barrier]="no barrier (and no layout transition) between the passes and the read-back"
  [object_leak]="an object (the resolve's sampler) left alive when the device is destroyed"
  [srgb_texture]="the highlight texture stored as \`R8G8B8A8_SRGB\`"
  [straight_alpha]="over blending with \`SRC_ALPHA\` on the premultiplied texture"
  [viewport_origin]="the negative viewport height without moving its origin to the bottom"
  [write_mask]="the highlight pipeline's \`colorWriteMask\` left at its zero"
  [y_flip_twice]="y flipped by the viewport and in the projection"
)

echo "vk_port_study: the golden scenes" >&2
bash "$root/tests/port/render_candidate.sh" "$vk" "$root" "$out/candidate"
"$glint" port check --candidate "$out/candidate" --golden "$root/golden" --report "$out/report" \
  >"$out/check.txt" || true
{
  python3 "$root/tools/port_margins.py" "$out/report/report.json" --candidate "$out/candidate" \
    --golden "$root/golden" --markdown 2>"$out/worst.txt"
  echo
  echo "\`glint port check\`: $(grep -E '^(ok|FAILED):' "$out/check.txt"); $(sed 's/ (limit inf)//' "$out/worst.txt")"
  echo
} >"$out/vk-goldens.md"

echo "vk_port_study: the unseen scenes" >&2
bash "$root/tests/port/unseen_scenes.sh" "$glint" "$vk" "$root" "$out/unseen" >"$out/unseen.txt" \
  2>&1 || true
{
  python3 "$root/tools/port_margins.py" "$out/unseen/report/report.json" \
    --candidate "$out/unseen/candidate" --golden "$out/unseen/reference" --markdown \
    2>"$out/unseen-worst.txt"
  echo
  sed 's/ (limit inf)//' "$out/unseen-worst.txt"
  echo
} >"$out/vk-unseen.md"

scenes=0
for d in "$root"/golden/*/; do [ -f "$root/scenes/$(basename "$d").json" ] && scenes=$((scenes + 1)); done
{
  echo "| fault | what the port gets wrong | caught by | scenes that FAIL | of them by 3x | strongest figure (scene, figure: ratio to its threshold) |"
  echo "|---|---|---|---:|---:|---|"
} >"$out/vk-faults.md"
for f in "$build"/faults/glint-vk-*; do
  name=${f##*/glint-vk-}
  echo "vk_port_study: fault $name" >&2
  dir=$out/fault-$name
  bash "$root/tests/port/render_candidate.sh" "$f" "$root" "$dir" 2>"$dir.stderr" || true
  message=$(grep -ho 'Vulkan validation [a-z]* \[[^]]*\]' "$dir"/*/stderr.txt 2>/dev/null |
    sort | uniq -c | sort -rn | head -n 1 | sed 's/^ *[0-9]* //' || true)
  if [ -n "$message" ]; then
    failed=$(grep -l 'Vulkan validation' "$dir"/*/stderr.txt | wc -l || true)
    echo "| \`$name\` | ${wrong[$name]:-?} | the layer: \`${message#Vulkan validation error }\`, the render fails | $failed of $scenes | - | no image |" >>"$out/vk-faults.md"
    continue
  fi
  "$glint" port check --candidate "$dir" --golden "$root/golden" --report "$dir-report" \
    >"$dir-check.txt" 2>&1 || true
  # MISSING fails a scene too: a render the port refused (a NaN image) writes no image.
  failed=$(grep -cE '^(FAIL|MISSING) ' "$dir-check.txt" || true)
  python3 "$root/tools/port_margins.py" "$dir-report/report.json" --candidate "$dir" \
    --golden "$root/golden" >"$dir-margins.txt" 2>"$dir-worst.txt" || true
  missing=$(grep -c '^MISSING ' "$dir-check.txt" || true)
  by3=$(awk -v m="$missing" '$2 == "FAIL" && $4 >= 3 { n++ } END { print n + m }' "$dir-margins.txt")
  strongest=$(sed 's/^worst ratio \([0-9.inf]*\): \([^,]*\), \(.*\) (limit.*/\2, \3: \1/' "$dir-worst.txt")
  echo "| \`$name\` | ${wrong[$name]:-?} | the images (port check) | $failed of $scenes | $by3 | $strongest |" >>"$out/vk-faults.md"
done
echo >>"$out/vk-faults.md"

for section in vk-goldens vk-unseen vk-faults; do
  echo "### $section"
  echo
  cat "$out/$section.md"
done
if [ $update -eq 1 ]; then
  python3 - "$root" "$out" <<'PY'
import sys
sys.path.insert(0, sys.argv[1] + "/tools")
from doc_section import replace_section
for name in ("vk-goldens", "vk-unseen", "vk-faults"):
    text = open(f"{sys.argv[2]}/{name}.md").read()
    if not replace_section(sys.argv[1] + "/docs/porting.md", name, text):
        sys.exit(f"vk_port_study.sh: docs/porting.md has no {name} section")
PY
  echo "vk_port_study: docs/porting.md rewritten" >&2
fi
