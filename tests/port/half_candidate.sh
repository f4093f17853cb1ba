#!/usr/bin/env bash
# tests/port/half_candidate.sh GLINT SOURCE CANDIDATE OUT -- the correct port's table_knot
# (CANDIDATE/table_knot, from "port: render") written as a half-float EXR by oiiotool, as most
# GPU ports write, must PASS `glint port check` (issue 24: its channels were read in storage
# order, A, B, G, R, and 95 % of its pixels failed). Exit 77 (skipped) when the port rendered
# no candidate (no OpenGL here).
set -u
glint=$1 src=$2 candidate=$3 out=$4
[ -f "$candidate/table_knot/image.exr" ] || { echo "SKIP: no port candidate" >&2; exit 77; }
rm -rf "$out" && mkdir -p "$out/table_knot" || exit 1
oiiotool "$candidate/table_knot/image.exr" -d half -o "$out/table_knot/image.exr" || exit 1
cp "$candidate/table_knot/projectors.json" "$out/table_knot/" || exit 1
"$glint" port check --candidate "$out" --golden "$src/golden" --only table_knot
