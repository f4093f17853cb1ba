#!/usr/bin/env bash
# docs/ci/candidate.sh SOURCE OUT K/N -- stands in for a port's renders in the CI templates:
# writes OUT/NAME/{image.exr, projectors.json, curvature.json} for the golden scenes of shard
# K of N (the scenes `glint port check --shard K/N` checks: index in name order = K-1 mod N)
# with `glint render --dump`, glint's own outputs (so every check passes). A port team puts its
# port's renders here, laid out the same way (docs/porting.md, "Checking a port").
# SOURCE is a glint checkout (its golden/ and scenes/); the real meshes some scenes use are
# extracted from Debian's libcgal-demo into OUT/.meshes ($GLINT_MESH_DIR).
set -euo pipefail
src=$1 out=$2 shard=$3
k=${shard%/*} n=${shard#*/}
mkdir -p "$out/.meshes"
tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$out/.meshes" --strip-components=2 \
  data/meshes/head.off data/meshes/mannequin-devil.off data/meshes/knot1.off
export GLINT_MESH_DIR=$out/.meshes
i=0
for d in $(find "$src/golden" -mindepth 1 -maxdepth 1 -type d -exec test -f {}/image.exr \; \
             -print | LC_ALL=C sort); do
  name=$(basename "$d")
  if [ $((i % n)) -eq $((k - 1)) ]; then
    echo "candidate: $name" >&2
    glint render "$src/scenes/$name.json" -o "$out/$name.render.exr" --dump "$out/$name" >/dev/null
  fi
  i=$((i + 1))
done
