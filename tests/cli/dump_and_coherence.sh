#!/usr/bin/env bash
# dump_and_coherence.sh GLINT DATA SCRATCH SCENES: --dump writes the projector and curvature
# data a GPU port compares against, coherence keeps a rotating sphere's highlight still, and
# the rotating knot's projectors turn smoothly.
set -eu
glint=$1 data=$2 dir=$3 scenes=$4
rm -rf "$dir"; mkdir -p "$dir"
"$glint" render "$data/rotating_sphere.json" -o "$dir/f.exr" --dump "$dir/d"
python3 - "$dir/d" <<'PY'
import json, sys, csv
d = sys.argv[1]
p = json.load(open(d + "/projectors.json"))
assert p["version"] == 1 and p["frame"] == 0, p.keys()
assert len(p["projectors"]) == 1, len(p["projectors"])
pr = p["projectors"][0]
for k in ["light", "triangle", "barycentric", "position", "normal", "right", "up", "axis",
          "half_sizes", "kappa_max", "kappa_min", "triangles", "visited"]:
    assert k in pr, k
assert pr["triangles"] == sorted(pr["triangles"]) and len(pr["triangles"]) > 0
assert abs(sum(pr["barycentric"]) - 1) < 1e-12
rows = list(csv.reader(open(d + "/curvature.csv")))
assert rows[0][:4] == ["vertex", "x", "y", "z"] and len(rows[0]) == 15, rows[0]
assert len(rows) == 1 + 642, len(rows)  # icosphere, 3 subdivisions
s = json.load(open(d + "/curvature_summary.json"))
assert s["vertices"] == 642
PY
"$glint" coherence "$data/rotating_sphere.json" --frames 0:12 --json "$dir/c.json" 2>/dev/null
python3 - "$dir/c.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
assert c["projectors_per_frame"] == [1] * 13, c["projectors_per_frame"]
assert len(c["tracks"]) == 1 and c["tracks"][0]["length"] == 13
# The sphere turns 4 degrees a frame under a still light and camera: its highlight must not.
assert c["max_rotation_per_frame_deg"] < 0.01, c["max_rotation_per_frame_deg"]
assert c["tracks"][0]["mean_speed_px"] < 0.1, c["tracks"][0]["mean_speed_px"]
assert c["events"] == []
PY
# The knot (paper Fig. 8): its vertex frames differ by up to ~90 degrees within a triangle
# (2,880 faces); interpolated as a tangent line field, no projector may jump between frames
# (it did by up to 87 degrees when the directions were aligned in 3D with the first vertex).
"$glint" coherence "$scenes/fig8_knot_rotating.json" --frames 0:30 --json "$dir/k.json" 2>/dev/null
python3 - "$dir/k.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
assert c["max_rotation_per_frame_deg"] < 10, c["max_rotation_per_frame_deg"]
long = [t for t in c["tracks"] if t["length"] == 31]
assert len(long) >= 6, len(long)  # the main highlights are followed through all 31 frames
assert max(t["rotation_per_frame_deg"]["mean"] for t in long) < 2
PY
echo ok
