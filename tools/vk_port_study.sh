#!/usr/bin/env bash
# tools/vk_port_study.sh [OUT] -- the Vulkan port's tables of docs/porting.md ("The Vulkan
# port, measured"), made from one run (about 10 minutes on 2 cores; progress on stderr,
# markdown on stdout):
#  1. every golden scene rendered by build/glint-vk under validation (as ctest "vk: render"),
#     `glint port check`, and every figure against its threshold (tools/port_margins.py);
#  2. the two unseen scenes (tests/port/unseen_scenes.sh, ctest "vk: unseen scenes"), the same;
#  3. every fault build build/faults/glint-vk-NAME on every golden scene: what catches it (the
#     validation message that fails the render, or port check), how many scenes FAIL, and the
#     largest figure-to-threshold ratio of any scene (issue 24 wants a fault to fail by 3x).
# OUT (default build/vk-study) keeps the candidates and reports.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/vk-study}
build=${BUILD:-$root/build}
glint=$build/glint
vk=$build/glint-vk
rm -rf "$out"
mkdir -p "$out"
echo "vk_port_study: $("$vk" info)" >&2

echo "vk_port_study: the golden scenes" >&2
bash "$root/tests/port/render_candidate.sh" "$vk" "$root" "$out/candidate"
"$glint" port check --candidate "$out/candidate" --golden "$root/golden" --report "$out/report" \
  >"$out/check.txt" || true
echo "### glint-vk against the goldens: every figure against its threshold"
echo
python3 "$root/tools/port_margins.py" "$out/report/report.json" --candidate "$out/candidate" \
  --golden "$root/golden" --markdown 2>"$out/worst.txt"
echo
echo "$(tail -n 1 "$out/check.txt"); $(cat "$out/worst.txt")"
echo

echo "vk_port_study: the unseen scenes" >&2
bash "$root/tests/port/unseen_scenes.sh" "$glint" "$vk" "$root" "$out/unseen" >"$out/unseen.txt" \
  2>&1 || true
echo "### glint-vk on scenes no golden holds"
echo
python3 "$root/tools/port_margins.py" "$out/unseen/report/report.json" \
  --candidate "$out/unseen/candidate" --golden "$out/unseen/reference" --markdown \
  2>"$out/unseen-worst.txt"
echo
cat "$out/unseen-worst.txt"
echo

echo "### Vulkan port bugs the goldens and the layer must catch"
echo
echo "| fault | caught by | scenes that FAIL (of all) | strongest figure (scene: ratio to its threshold) |"
echo "|---|---|---:|---|"
scenes=0
for d in "$root"/golden/*/; do [ -f "$root/scenes/$(basename "$d").json" ] && scenes=$((scenes + 1)); done
for f in "$build"/faults/glint-vk-*; do
  name=${f##*/glint-vk-}
  echo "vk_port_study: fault $name" >&2
  dir=$out/fault-$name
  bash "$root/tests/port/render_candidate.sh" "$f" "$root" "$dir" 2>"$dir.stderr" || true
  message=$(grep -ho 'Vulkan validation [a-z]* \[[^]]*\]' "$dir"/*/stderr.txt 2>/dev/null |
    sort | uniq -c | sort -rn | head -n 1 | sed 's/^ *[0-9]* //' || true)
  if [ -n "$message" ]; then
    failed=$(grep -l 'Vulkan validation' "$dir"/*/stderr.txt | wc -l || true)
    echo "| \`$name\` | the layer: \`${message#Vulkan validation error }\`, the render fails | $failed of $scenes | no image |"
    continue
  fi
  "$glint" port check --candidate "$dir" --golden "$root/golden" --report "$dir-report" \
    >"$dir-check.txt" 2>&1 || true
  failed=$(grep -c '^FAIL ' "$dir-check.txt" || true)
  strongest=$(python3 "$root/tools/port_margins.py" "$dir-report/report.json" --candidate "$dir" \
    --golden "$root/golden" 2>&1 >/dev/null | sed 's/^worst ratio \([0-9.inf]*\): \([^,]*\), \(.*\) (limit.*/\2, \3: \1/')
  echo "| \`$name\` | the images (port check) | $failed of $scenes | $strongest |"
done
