#!/usr/bin/env bash
# tests/port/same_dump.sh GLINT PORT SOURCE OUT NAME -- `glint render --dump` and the port's
# --dump write the same documents for scenes/NAME.json (the one writer, port/dump.h, fed by
# the one frame set-up, render/frame_inputs.h): frame.json identical, and the port's
# projectors.json (its own points and eqs. 7-9) against glint's within the port tier, by
# `glint port check` with glint's dump as the golden. Exit 77 when the port's device does
# not open (skipped, with the reason).
set -u
glint=$1 port=$2 src=$3 out=$4 name=$5
if ! reason=$("$port" info 2>&1); then
  echo "SKIP: $(basename "$port") cannot open its device here: $reason" >&2
  exit 77
fi
rm -rf "$out"
mkdir -p "$out/glint" "$out/port"
"$glint" render "$src/scenes/$name.json" -o "$out/glint.exr" --dump "$out/glint/$name" || exit 1
"$port" "$src/scenes/$name.json" --dump "$out/port/$name" || exit 1
"$glint" diff "$out/glint/$name/frame.json" "$out/port/$name/frame.json" || {
  echo "frame.json differs between glint and $(basename "$port")" >&2
  exit 1
}
"$glint" port check --candidate "$out/port" --golden "$out/glint" \
  --manifest "$src/golden/port-manifest.json" --only "$name" || exit 1
grep -q '"projectors.json": "port"' "$out/port/$name/port.json" || {
  echo "the port's projectors.json is not its own (port.json)" >&2
  exit 1
}
echo "ok: frame.json identical, projectors.json within the port tier"
