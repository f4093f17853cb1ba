#!/usr/bin/env bash
# tests/port/unseen_scenes.sh GLINT PORT SOURCE OUT -- a port held against scenes it has never
# seen: two scenes that no golden holds, written here into OUT/scenes (not scenes/), rendered
# by glint as the reference (`glint render --dump`, the layout port check reads) and by the
# port (`PORT SCENE --dump`: its own point search and projectors), then `glint port check`
# under the shipped port tier, and every figure at most a third of its threshold (issue 24's
# margin for a correct port; tools/port_margins.py). Between them the two scenes take what
# the goldens use least: an open mesh, an orthographic camera, a point light and a coloured
# one, Gouraud and cartoon shading with highlights, "blend": "add", the e_max up axis, the
# rotation, translation and scale controls per light, 2x2 and 3x3 supersampling, an
# animation frame other than 0. Exit 0 when all holds, 1 when not, 77 (skipped) when the
# port cannot open its device.
set -u
glint=$1 port=$2 src=$3 out=$4
if ! reason=$("$port" info 2>&1); then
  echo "SKIP: $(basename "$port") cannot open its device here: $reason" >&2
  exit 77
fi
rm -rf "$out"
mkdir -p "$out/scenes"
cat >"$out/scenes/unseen_saddle.json" <<'JSON'
{
  "comment": "an open saddle, orthographic, a point and a coloured directional light, Gouraud, exclamation marks added on e_max, 2x2 samples",
  "image": {"width": 160, "height": 120, "samples": 2, "background": [0.05, 0.07, 0.1, 1]},
  "camera": {"projection": "orthographic", "position": [2.2, 2.6, 3.0], "target": [0, 0, 0], "up": [0, 1, 0], "height": 2.6, "near": 0.5, "far": 20},
  "lights": [
    {"type": "point", "position": [1.5, 3, 2], "color": [1, 0.95, 0.9]},
    {"type": "directional", "direction": [-1, 0.6, 0.4], "color": [0.3, 0.45, 0.9]}
  ],
  "material": {"shading": "gouraud", "albedo": [0.55, 0.6, 0.35], "ka": 0.08, "kd": 0.75, "ks": 0.25, "shininess": 30},
  "mesh": {"procedural": "saddle", "size": 2.0, "saddle_scale": 0.6, "resolution_u": 40, "resolution_v": 40},
  "transform": {"translate": [0.1, -0.1, 0], "rotate": {"axis": [0, 1, 0], "degrees": 25}, "scale": 1.1},
  "highlights": {"texture": "exclamation", "texture_size": 64, "blend": "add", "up": "e_max", "rotate": 20, "threshold": 0.85, "color": [1, 0.9, 0.6], "intensity": 0.8}
}
JSON
cat >"$out/scenes/unseen_torus.json" <<'JSON'
{
  "comment": "a spinning torus at frame 3, cartoon with its specular step, two coloured lights, one with its own projector settings, tinted circles blended over, 3x3 samples",
  "image": {"width": 144, "height": 108, "samples": 3},
  "camera": {"position": [0.4, 1.8, 3.4], "target": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "near": 0.3, "far": 30},
  "lights": [
    {"type": "directional", "direction": [0.6, 1, 0.8], "color": [1, 0.85, 0.8]},
    {"type": "point", "position": [-3, 1.5, 2.5], "color": [0.5, 0.7, 1.0],
     "highlight": {"threshold": 0.8, "translate": [0.2, -0.1], "scale": [1.2, 0.9]}}
  ],
  "material": {"shading": "cartoon", "albedo": [0.7, 0.35, 0.5], "ka": 0.1, "kd": 0.8, "ks": 0.4, "shininess": 25,
               "ramp": {"thresholds": [0.1, 0.4, 0.75], "levels": [0.2, 0.45, 0.7, 1.0]}, "cartoon_specular": true},
  "mesh": {"procedural": "torus", "major_radius": 1.0, "minor_radius": 0.38, "resolution_u": 48, "resolution_v": 24},
  "transform": {"rotate": {"axis": [1, 0, 0], "degrees": 30}},
  "animation": {"axis": [0, 1, 0], "degrees_per_frame": 9, "frames": 6},
  "highlights": {"texture": "circle", "texture_size": 64, "color": [1, 1, 0.8], "intensity": 0.9, "rotate": -15}
}
JSON
status=0
for scene in "$out"/scenes/*.json; do
  n=$(basename "$scene" .json)
  frame=0
  [ "$n" = unseen_torus ] && frame=3
  mkdir -p "$out/candidate/$n"
  if ! "$glint" render "$scene" -o "$out/reference-$n.exr" --frame $frame --dump "$out/reference/$n" \
      2>"$out/reference-$n.stderr"; then
    echo "glint failed on $n: $(tail -n 1 "$out/reference-$n.stderr")" >&2
    exit 1
  fi
  if ! "$port" "$scene" --dump "$out/candidate/$n" --frame $frame \
      2>"$out/candidate/$n/stderr.txt"; then
    echo "$(basename "$port") failed on $n: $(tail -n 1 "$out/candidate/$n/stderr.txt")" >&2
    status=1
  fi
done
[ $status -eq 0 ] || exit 1
"$glint" port check --candidate "$out/candidate" --golden "$out/reference" \
  --manifest "$src/golden/port-manifest.json" --report "$out/report" || exit 1
python3 "$src/tools/port_margins.py" "$out/report/report.json" --candidate "$out/candidate" \
  --golden "$out/reference" --max-ratio 0.3334
