#!/usr/bin/env bash
# determinism.sh GLINT SCENE SCRATCH: the scene rendered with 1, 2, 3 and 8 threads gives
# bit-identical pixels (every channel, AOVs included).
set -eu
glint=$1 scene=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"
for t in 1 2 3 8; do
  "$glint" render "$scene" -o "$dir/t$t.exr" --threads $t --aov Z,N
done
for t in 2 3 8; do
  "$glint" diff "$dir/t1.exr" "$dir/t$t.exr" --fail 0 --warn 0 > "$dir/diff$t.txt" ||
    { cat "$dir/diff$t.txt"; echo "threads=$t differs from threads=1" >&2; exit 1; }
done
echo "identical for 1, 2, 3, 8 threads"
