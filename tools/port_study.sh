#!/usr/bin/env bash
# tools/port_study.sh [--update] [--margins-only | --classes-only] [OUT] -- the GLSL port measured against
# glint, scene by scene (docs/porting.md, "The GLSL port, measured" and "Margins").
#
# 1. (not with --margins-only) Renders every scene that has a golden with glint (with the Z
#    and highlight AOVs, frame 0) and with build/glint-gl, then build/tools/port_study
#    classifies each pixel (silhouette, texture border, interior) and counts the pixels over
#    1e-4, 1e-3, 1e-2 and 1e-1 per class: a markdown table on stdout (and in OUT/gl-classes.md;
#    --update rewrites the page's gl-classes section with it).
# 2. The margins: every build of the port (BUILD/glint-gl, each correct-port variant
#    BUILD/variants/glint-gl-NAME, each fault BUILD/faults/glint-gl-NAME) renders every golden
#    scene (tests/port/render_candidate.sh) and `glint port check` judges it under the shipped
#    manifest; tools/port_margins_table.py writes each figure's ratio to its threshold to a
#    CSV and prints the margins table. --update writes the CSV to studies/port_study/margins.csv
#    (committed; ctest "port: margins table is the study's" holds docs/porting.md to it) and
#    rewrites the page's generated section; without it the CSV goes to OUT.
# JOBS=N renders N builds at a time; KEEP=1 keeps a build's report from an earlier run
# into the same OUT (its candidate and report left as they are; a rebuilt port needs KEEP=0);
# RECHECK=1 keeps the candidates of an earlier run and checks them again (a changed check or
# manifest); MANIFEST=FILE checks under FILE instead of golden/port-manifest.json (without
# --update: how another tier would judge the same candidates). The images, candidates and reports stay in OUT (default out/port_study). Progress on stderr.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
update=0 classes=1 margins=1
while [ $# -gt 0 ]; do
  case $1 in
    --update) update=1 ;;
    --margins-only) classes=0 ;;
    --classes-only) margins=0 ;;
    *) break ;;
  esac
  shift
done
out=${1:-$root/out/port_study}
mkdir -p "$out"
if [ $classes -eq 1 ]; then
table=$out/gl-classes.md
{
echo "Made by \`tools/port_study.sh --update\` (part 1) at $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?'); do not edit by hand."
echo
echo "| scene | pixels | max error | > 1e-4 | > 1e-3 | > 1e-2 | silhouette > 1e-3 | texture border > 1e-3 | interior > 1e-3 | interior max |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
} >"$table"
for d in "$root"/golden/*/; do
  n=$(basename "$d")
  scene=$root/scenes/$n.json
  [ -f "$scene" ] || continue
  echo "port_study: $n" >&2
  "$build/glint" render "$scene" -o "$out/$n.glint.exr" --aov Z,highlight >/dev/null
  # A scene whose point search the port refuses is drawn with glint's (--cpu-points), as
  # tests/port/render_candidate.sh does, and named so in the table.
  label=$n
  if ! "$build/glint-gl" "$scene" -o "$out/$n.port.exr" 2>"$out/$n.stderr.txt"; then
    grep -q -- "(--cpu-points uses glint's)" "$out/$n.stderr.txt" || { cat "$out/$n.stderr.txt" >&2; exit 1; }
    "$build/glint-gl" "$scene" -o "$out/$n.port.exr" --cpu-points
    label="$n (--cpu-points)"
  fi
  "$build/tools/port_study" "$out/$n.glint.exr" "$out/$n.port.exr" >"$out/$n.json"
  python3 - "$label" "$out/$n.json" <<'PY'
import json, sys
name, j = sys.argv[1], json.load(open(sys.argv[2]))
cls = ["silhouette", "texture_border", "interior"]
tot = lambda key: sum(j[c][key] for c in cls)
pct = lambda k: "%d (%.3f %%)" % (k, 100.0 * k / j["pixels"])
mx = max(j[c]["max_error"] for c in cls)
print("| %s | %d | %.2e | %s | %s | %s | %d | %d | %d | %.1e |" % (
    name, j["pixels"], mx, pct(tot("over_1e-4")), pct(tot("over_1e-3")), pct(tot("over_1e-2")),
    j["silhouette"]["over_1e-3"], j["texture_border"]["over_1e-3"], j["interior"]["over_1e-3"],
    j["interior"]["max_error"]))
PY
done >>"$table"
python3 - "$table" <<'PY' >>"$table"
# The summary the page's prose reads: the scenes, and where each class's worst pixel is.
import sys
rows = [l.split("|")[1:-1] for l in open(sys.argv[1]) if l.startswith("| ") and
        not l.startswith("| scene")]
worst = lambda col: max(rows, key=lambda r: float(r[col]))
sil, inner = worst(6), worst(9)
print("\n%d scenes. Silhouette pixels over 1e-3: at most %s in a scene (%s); interior: "
      "within %s (%s)." % (len(rows), sil[6].strip(), sil[0].strip(), inner[9].strip(),
                           inner[0].strip()))
PY
cat "$table"
if [ $update -eq 1 ]; then
  python3 - "$root" "$table" <<'PY'
import sys
sys.path.insert(0, sys.argv[1] + "/tools")
from doc_section import replace_section
if not replace_section(sys.argv[1] + "/docs/porting.md", "gl-classes", open(sys.argv[2]).read()):
    sys.exit("port_study.sh: docs/porting.md has no gl-classes section")
PY
  echo "port_study: docs/porting.md's per-scene table rewritten" >&2
fi
fi
[ $margins -eq 1 ] || exit 0

# 2. The margins of every build.
builds=("correct=$build/glint-gl")
for kind in variants faults; do
  for gl in "$build/$kind"/glint-gl-*; do
    [ -x "$gl" ] || continue
    builds+=("${kind%s}:${gl##*/glint-gl-}=$gl")
  done
done
manifest=${MANIFEST:-$root/golden/port-manifest.json}
# One build: render, check. JOBS (default 1) builds at a time.
margins_one() {
  local label=${1%%=*} gl=${1#*=}
  local dir=$out/margins/${label//:/-} rc
  if [ "${KEEP:-0}" = 1 ] && [ -f "$dir/report/report.json" ]; then
    echo "port_study: margins: $label kept from an earlier run" >&2
    return 0
  fi
  rm -rf "$dir/report"
  mkdir -p "$dir"
  if [ "${RECHECK:-0}" = 1 ] && [ -d "$dir/candidate" ]; then
    echo "port_study: margins: $label: its earlier candidate checked again" >&2
    rc=0
  else
    echo "port_study: margins: $label ($gl)" >&2
    bash "$root/tests/port/render_candidate.sh" "$gl" "$root" "$dir/candidate" 2>"$dir/render.log"
    rc=$?
  fi
  [ $rc -eq 77 ] && { cat "$dir/render.log" >&2; return 77; }
  [ $rc -eq 0 ] ||
    { echo "port_study: $label failed to render (see $dir/render.log)" >&2; return 1; }
  # A fault's check fails (exit 1): that is the measurement, not an error.
  "$build/glint" port check --candidate "$dir/candidate" --golden "$root/golden" \
    --manifest "$manifest" --report "$dir/report" >"$dir/check.txt"
  [ -f "$dir/report/report.json" ] || { echo "port_study: no report for $label" >&2; return 1; }
  echo "port_study: margins: $label done" >&2
}
export -f margins_one
export root build out manifest KEEP RECHECK
printf '%s\0' "${builds[@]}" |
  xargs -0 -n 1 -P "${JOBS:-1}" bash -c 'margins_one "$1" || exit 255' _
labels=("${builds[@]%%=*}")
csv=$out/margins.csv
[ $update -eq 1 ] && csv=$root/studies/port_study/margins.csv
python3 "$root/tools/port_margins_table.py" collect "$out/margins" "${labels[@]}" \
  --manifest "$manifest" --csv "$csv"
if [ $update -eq 1 ]; then
  python3 "$root/tools/port_margins_table.py" table "$csv" --update "$root/docs/porting.md"
else
  python3 "$root/tools/port_margins_table.py" table "$csv"
fi
