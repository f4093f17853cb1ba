#!/usr/bin/env bash
# golden_update.sh GLINT SOURCE SCRATCH: the committed goldens are this code's output bit for
# bit, so `glint golden update` on a copy of golden/ rewrites nothing (issue 15: a fresh
# clone's update rewrote 30 JSON files, blessed before the eigensolver change). Then
# `golden update --failing`, on a copy where one scene's image is another's, re-blesses that
# scene and keeps the one within tolerance; and a stale document shows as a listed WARN.
set -u
glint=$1 source=$2 scratch=$3
fail() { echo "golden_update.sh: $*" >&2; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch"
cp -r "$source/golden" "$scratch/golden"
"$glint" golden update --threads 2 --scenes "$source/scenes" --golden "$scratch/golden" \
  > "$scratch/update.txt" || fail "update exit code $?"
grep -v '^unchanged ' "$scratch/update.txt"
grep -q '^0 file(s) written or removed' "$scratch/update.txt" || fail "update rewrote files"
grep -vq '^unchanged \|^0 file' "$scratch/update.txt" && fail "update printed a change"

mkdir -p "$scratch/failing"
cp -r "$source/golden/sphere_phong" "$source/golden/knot_gouraud" "$source/golden/manifest.json" \
  "$scratch/failing/"
cp "$scratch/failing/knot_gouraud/image.exr" "$scratch/failing/sphere_phong/image.exr"
out=$("$glint" golden update --failing --only sphere_phong,knot_gouraud \
  --scenes "$source/scenes" --golden "$scratch/failing") || fail "update --failing exit code $?"
echo "$out"
grep -q '^changed   sphere_phong/image.exr' <<<"$out" || fail "sphere_phong not re-blessed"
grep -q '^within tolerance, kept: knot_gouraud' <<<"$out" || fail "knot_gouraud not kept"
# (EXR headers carry a timestamp: compare the values, bit for bit.)
"$glint" diff "$scratch/failing/sphere_phong/image.exr" "$source/golden/sphere_phong/image.exr" \
  --fail 0 --warn 0 > /dev/null || fail "re-blessed sphere_phong differs from the committed golden"
# WARN is visible: a golden document within tolerance but not bit-identical (a stale golden)
# passes with a WARN that the summary lists with its figures, and JUnit carries it.
python3 - "$scratch/golden/table_sphere/curvature.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["mean_edge_length"] *= 1 + 1e-12
json.dump(d, open(sys.argv[1], "w"), indent=2)
PY
out=$("$glint" golden check --only table_sphere --scenes "$source/scenes" --golden "$scratch/golden" \
  --junit "$scratch/warn.xml") || fail "golden check with a WARN: exit code $?"
echo "$out"
grep -q '^warned: 1 scene(s)' <<<"$out" || fail "no WARN list"
grep -q '^  WARN table_sphere: curvature.json: within tolerance but not bit-identical' <<<"$out" ||
  fail "WARN list lacks the scene"
grep -q '<system-out>WARN: curvature.json' "$scratch/warn.xml" || fail "JUnit lacks the WARN"
echo "golden_update.sh: ok"
