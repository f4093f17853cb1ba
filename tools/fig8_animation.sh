#!/usr/bin/env bash
# tools/fig8_animation.sh -- paper Fig. 8: render the rotating knot's 90 frames into out/fig8/
# (EXR + PNG, progress on stderr) and a contact sheet of every 6th frame, out/fig8_contact.png.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/setup.sh"
out="$root/out/fig8"
mkdir -p "$out"
"$root/build/glint" render "$root/scenes/fig8_knot_rotating.json" --frames 0:89 \
  -o "$out/knot_%04d.exr" --png "$out/knot_%04d.png"
frames=()
for f in $(seq 0 6 89); do frames+=("$(printf '%s/knot_%04d.png' "$out" "$f")"); done
oiiotool "${frames[@]}" --mosaic:pad=4 5x3 -o "$root/out/fig8_contact.png"
echo "fig8: frames in out/fig8/, contact sheet out/fig8_contact.png" >&2
