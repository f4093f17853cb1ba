#!/bin/bash
# studies/perf/same_bits.sh -- does a change keep every output byte? Renders every scene of
# scenes/ (and any extra scene files given) with two glint builds, each with the Z, N, mask and
# highlight AOVs and --dump, at 1 and 3 threads, and compares the two outputs file by file
# (diff -r: the EXR, the dump's JSON and images, and stderr). Prints each scene that differs
# and a count; exits 1 if any does. A faster check than the goldens' (every AOV, the dump's
# projectors and curvature, and two thread counts), for a change meant to keep the bits.
#
# usage: studies/perf/same_bits.sh OLD_GLINT NEW_GLINT [EXTRA_SCENE.json ...]
#   GLINT_MESH_DIR as for glint (default build/meshes beside the repository's root), OUT the
#   folder for the renders (default a temporary one, removed after).
set -u
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD_GLINT NEW_GLINT [EXTRA_SCENE.json ...]" >&2
  exit 2
fi
old=$1 new=$2
shift 2
root=$(cd "$(dirname "$0")/../.." && pwd)
export GLINT_MESH_DIR=${GLINT_MESH_DIR:-$root/build/meshes}
out=${OUT:-$(mktemp -d)}
[ -z "${OUT:-}" ] && trap 'rm -rf "$out"' EXIT
compared=0 differing=0
for scene in "$root"/scenes/*.json "$@"; do
  name=$(basename "$scene" .json)
  for threads in 1 3; do
    for side in old new; do
      bin=$old
      [ $side = new ] && bin=$new
      dir=$out/$side/$name.t$threads
      mkdir -p "$dir"
      "$bin" render "$scene" -o "$dir/out.exr" --dump "$dir/dump" --threads $threads \
        --aov Z,N,mask,highlight > /dev/null 2> "$dir/stderr" || echo "exit $?" >> "$dir/stderr"
    done
    compared=$((compared + 1))
    if ! diff -r -q "$out/old/$name.t$threads" "$out/new/$name.t$threads" > /dev/null; then
      echo "differs: $name at $threads threads"
      diff -r -q "$out/old/$name.t$threads" "$out/new/$name.t$threads" | head -3
      differing=$((differing + 1))
    fi
  done
  echo -n . >&2
done
echo >&2
echo "same_bits: $compared renders compared, $differing differ"
[ $differing -eq 0 ]
