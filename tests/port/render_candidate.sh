#!/usr/bin/env bash
# tests/port/render_candidate.sh PORT SOURCE OUT [NAME...] -- renders every scene that has a
# golden (or the NAMEs given) with the port PORT (any port: the contract is
# include/glint/port/command_line.h) into OUT/NAME, laid out as golden/ is, for `glint port
# check --candidate OUT`: `PORT scenes/NAME.json --dump OUT/NAME` writes image.exr and, for
# scenes with highlights, the port's own projectors.json and curvature.json, with port.json
# saying which stages it computed. OUT is emptied first only when this script made it (its
# marker file OUT/.glint-candidate says so) or it is empty: a folder that holds anything else
# is refused, untouched (exit 2), never deleted. Exit 77 (ctest: skipped) when `PORT info`
# cannot open the port's device at all, with the reason on stderr; 1 when a render fails.
set -u
gl=$1 src=$2 out=$3
shift 3
marker=.glint-candidate
if [ -e "$out" ] && { [ ! -d "$out" ] || [ -L "$out" ]; }; then
  echo "render_candidate.sh: $out: not a folder; refused (name a new or empty folder)" >&2
  exit 2
fi
if [ -d "$out" ] && [ -n "$(ls -A "$out")" ] && [ ! -f "$out/$marker" ]; then
  echo "render_candidate.sh: $out: a folder this script did not make (no $marker in it) and" \
    "not empty; refused, nothing deleted (name a new or empty folder, or remove it yourself)" >&2
  exit 2
fi
if ! reason=$("$gl" info 2>&1); then
  echo "SKIP: $(basename "$gl") cannot open its device here: $reason" >&2
  exit 77
fi
echo "port: $reason" >&2
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for d in "$src"/golden/*/; do
    n=$(basename "$d")
    [ -f "$src/scenes/$n.json" ] && names+=("$n")
  done
fi
# Ours (the marker) or empty: emptied, then marked as ours.
rm -rf "$out"
mkdir -p "$out" && echo "made by tests/port/render_candidate.sh; emptied by its next run" >"$out/$marker"
status=0
for n in "${names[@]}"; do
  mkdir -p "$out/$n"
  "$gl" "$src/scenes/$n.json" --dump "$out/$n" 2>"$out/$n/stderr.txt"
  rc=$?
  # A scene the port's own point search does not support ("solve": "exact", "ridges"): drawn
  # with glint's CPU search instead (--cpu-points), which port.json then says ("reference").
  if [ $rc -eq 2 ] && grep -q -- "(--cpu-points uses glint's)" "$out/$n/stderr.txt"; then
    echo "port: $n: $(tail -n 1 "$out/$n/stderr.txt"); drawn with --cpu-points" >&2
    "$gl" "$src/scenes/$n.json" --dump "$out/$n" --cpu-points 2>>"$out/$n/stderr.txt"
    rc=$?
  fi
  if [ $rc -ne 0 ]; then
    echo "render failed: $n: $(tail -n 1 "$out/$n/stderr.txt")" >&2
    status=1
  fi
done
exit $status
