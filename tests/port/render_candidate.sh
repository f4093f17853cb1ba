#!/usr/bin/env bash
# tests/port/render_candidate.sh PORT SOURCE OUT [NAME...] -- renders every scene that has a
# golden (or the NAMEs given) with the port PORT (any port: the contract is
# include/glint/port/command_line.h) into OUT/NAME, laid out as golden/ is, for `glint port
# check --candidate OUT`: `PORT scenes/NAME.json --dump OUT/NAME` writes image.exr and, for
# scenes with highlights, the port's own projectors.json and curvature.json, with port.json
# saying which stages it computed. Exit 77 (ctest: skipped) when `PORT info` cannot open the
# port's device at all, with the reason on stderr; 1 when a render fails.
set -u
gl=$1 src=$2 out=$3
shift 3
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
rm -rf "$out"
mkdir -p "$out"
status=0
for n in "${names[@]}"; do
  mkdir -p "$out/$n"
  if ! "$gl" "$src/scenes/$n.json" --dump "$out/$n" 2>"$out/$n/stderr.txt"; then
    echo "render failed: $n: $(tail -n 1 "$out/$n/stderr.txt")" >&2
    status=1
  fi
done
exit $status
