#!/usr/bin/env bash
# tools/flip_timing.sh CANDIDATE [RUNS] -- what FLIP costs `glint port check`: CPU seconds of
# the check of CANDIDATE (a port's outputs, e.g. out/port_flip_study/correct/candidate) under
# the shipped port manifest (FLIP on) and under the same manifest without its "flip" entry,
# RUNS (default 5) alternating runs each on one thread, medians, with the load before and
# after. Prints one markdown row.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
candidate=$1 runs=${2:-5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$root/golden/port-manifest.json" "$tmp/noflip.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
m["default"].pop("flip", None)
json.dump(m, open(sys.argv[2], "w"))
PY
load_before=$(cut -d' ' -f1 /proc/loadavg)
for i in $(seq "$runs"); do
  for m in "$root/golden/port-manifest.json" "$tmp/noflip.json"; do
    tag=$([ "$m" = "$tmp/noflip.json" ] && echo without || echo with)
    /usr/bin/time -f "%U %S" -o "$tmp/t" "$build/glint" port check --candidate "$candidate" \
      --golden "$root/golden" --manifest "$m" --threads 1 >/dev/null || true
    awk '{print $1 + $2}' "$tmp/t" >>"$tmp/$tag"
  done
done
median() { sort -g "$1" | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }
with=$(median "$tmp/with") without=$(median "$tmp/without")
echo "| $(basename "$candidate") | $runs | $without | $with | $(awk -v a="$with" -v b="$without" 'BEGIN {printf "%.1f", a / b}') | $load_before .. $(cut -d' ' -f1 /proc/loadavg) |"
