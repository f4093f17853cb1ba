#!/usr/bin/env bash
# tools/port_study.sh [OUT] -- the GLSL port measured against glint, scene by scene
# (docs/porting.md, "The GLSL port, measured").
#
# Renders every scene that has a golden with glint (with the Z and highlight AOVs, frame 0)
# and with build/glint-gl, then build/tools/port_study classifies each pixel (silhouette,
# texture border, interior) and counts the pixels over 1e-4, 1e-3, 1e-2 and 1e-1 per class.
# Prints a markdown table on stdout; the images and JSON stay in OUT (default out/port_study).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
out=${1:-$root/out/port_study}
mkdir -p "$out"
echo "| scene | pixels | max error | > 1e-4 | > 1e-3 | > 1e-2 | silhouette > 1e-3 | texture border > 1e-3 | interior > 1e-3 | interior max |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for d in "$root"/golden/*/; do
  n=$(basename "$d")
  scene=$root/scenes/$n.json
  [ -f "$scene" ] || continue
  echo "port_study: $n" >&2
  "$build/glint" render "$scene" -o "$out/$n.glint.exr" --aov Z,highlight >/dev/null
  "$build/glint-gl" "$scene" -o "$out/$n.port.exr" 2>/dev/null
  "$build/tools/port_study" "$out/$n.glint.exr" "$out/$n.port.exr" >"$out/$n.json"
  python3 - "$n" "$out/$n.json" <<'PY'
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
done
