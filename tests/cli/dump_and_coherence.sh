#!/usr/bin/env bash
# dump_and_coherence.sh GLINT DATA SCRATCH SCENES: --dump writes golden/NAME's files (and the
# mesh, the frame's matrices) that a GPU port compares against, coherence keeps a rotating sphere's highlight still, and
# the rotating knot's projectors turn smoothly.
set -eu
glint=$1 data=$2 dir=$3 scenes=$4
rm -rf "$dir"; mkdir -p "$dir"
"$glint" render "$data/rotating_sphere.json" -o "$dir/f.exr" --dump "$dir/d"
python3 - "$dir/d" <<'PY'
import json, sys, csv
d = sys.argv[1]
p = json.load(open(d + "/projectors.json"))
assert p["version"] == 1 and set(p) == {"version", "projectors"}, p.keys()
assert len(p["projectors"]) == 1, len(p["projectors"])
pr = p["projectors"][0]
for k in ["light", "triangle", "barycentric", "position", "normal", "right", "up", "axis",
          "half_sizes", "kappa_max", "kappa_min", "triangles", "visited"]:
    assert k in pr, k
assert pr["triangles"] == sorted(pr["triangles"]) and len(pr["triangles"]) > 0
assert abs(sum(pr["barycentric"]) - 1) < 1e-12
s = json.load(open(d + "/curvature.json"))
assert s["version"] == 1 and s["vertices"] == 642  # icosphere, 3 subdivisions
f = json.load(open(d + "/frame.json"))
assert f["version"] == 1 and f["frame"] == 0 and not f["scene"].startswith("/"), f["scene"]
for k in ["world_from_object", "object_from_world", "view_from_world", "clip_from_view",
          "clip_from_world"]:
    assert len(f[k]) == 4 and all(len(r) == 4 for r in f[k]), k
assert f["lights"][0]["highlights"] and "direction" in f["lights"][0]
ply = open(d + "/mesh.ply", "rb").read()
head = ply[:ply.index(b"end_header")].decode()
assert "element vertex 642" in head and "property double anisotropy_weight" in head, head
assert "property double nx" in head and "property double kappa_max" in head, head
import os
for f in ["image.exr", "highlight.exr"]:
    assert os.path.exists(d + "/" + f), f
PY
# The dump is laid out like golden/NAME: a dump of a golden scene is a candidate that
# `glint port check` reads as it is, and the same build passes even the exact tier.
"$glint" render "$scenes/table_knot.json" -o "$dir/k.exr" --dump "$dir/candidate/table_knot"
"$glint" port check --candidate "$dir/candidate" --golden "$scenes/../golden" --only table_knot \
  --manifest "$scenes/../golden/manifest.json" | grep -q "^ok: 1 of 1 scenes passed$"
# A scene without highlights dumps what applies to it: the mesh and the frame.
"$glint" render "$data/tiny.json" -o "$dir/t.exr" --dump "$dir/t"
test -f "$dir/t/mesh.ply" && test -f "$dir/t/frame.json" && test -f "$dir/t/image.exr"
test ! -e "$dir/t/projectors.json"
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
# Nor may its box jump: 12 continued steps, the size still to 1 %; in object space (where the
# light and eye turn by 4 degrees a frame) the centre moves with the point, evenly, 0.15 of
# the box's half-size a frame, and eq. 8's box has no offset from it.
j = c["footprint_jump"]
assert j["steps"] == 12, j
assert j["half_size_change"]["max"] < 0.01, j
assert 0.14 < j["centre_move_half_sizes"]["median"] <= j["centre_move_half_sizes"]["max"] < 0.16, j
assert j["offset_move_half_sizes"]["max"] == 0, j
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
