#!/usr/bin/env bash
# tests/cli/exr_channels.sh GLINT OUT -- issue 24's repro: the same values written by oiiotool
# as half and as float EXRs, 1 to 4 channels, scanline and tiled, must PASS `glint diff`
# (OpenEXR 3.1.5's C core read a half RGBA file in its storage order, A, B, G, R: the half file
# FAILED against the float one with "R 0.25 vs 1", where idiff passes).
set -u
glint=$1 out=$2
rm -rf "$out" && mkdir -p "$out" && cd "$out" || exit 1
status=0
check() {  # check NAME ARGS...: glint diff ARGS must exit 0
  local name=$1
  shift
  if ! "$glint" diff "$@" >"$name.txt" 2>&1; then
    echo "FAIL: $name: glint diff $*" >&2
    cat "$name.txt" >&2
    status=1
  fi
}
# The exact commands first.
oiiotool --create 4x4 4 --fill:color=0.25,0.5,0.75,1 4x4 -d half -o h4.exr || exit 1
oiiotool --create 4x4 4 --fill:color=0.25,0.5,0.75,1 4x4 -d float -o f4.exr || exit 1
check h4-f4 h4.exr f4.exr
# Every channel count, scanline and tiled, ZIP and PIZ; values exact in half. One oiiotool
# run makes them all (each --create puts a new image on its stack, each -o writes the top).
colors=(0.25 0.25,0.5 0.25,0.5,0.75 0.25,0.5,0.75,1)
args=() names=()
for n in 1 2 3 4; do
  for layout in scanline tiled; do
    for c in zip piz; do
      base="c$n-$layout-$c"
      args+=(--create 19x13 $n --fill:color=${colors[$((n - 1))]} 19x13 --compression $c)
      if [ "$layout" = tiled ]; then args+=(--tile 8 8); else args+=(--scanline); fi
      args+=(-d half -o "$base-half.exr" -d float -o "$base-float.exr")
      names+=("$base")
    done
  done
done
oiiotool "${args[@]}" || exit 1
for base in "${names[@]}"; do check "$base" "$base-half.exr" "$base-float.exr" --fail 0; done
[ $status -eq 0 ] && echo "ok: half and float EXRs of the same values pass glint diff"
exit $status
