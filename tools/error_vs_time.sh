#!/usr/bin/env bash
# tools/error_vs_time.sh [--quick] [--out DIR] [--parts a,b] -- the error-against-run-time
# study (issue 20): curvature, maximum specular points, footprint, image (supersampling) and
# frame time against work, each against its truth, errors and times measured in one run.
#
# Full (default): builds what is out of date, measures the whole grid (at least 5 timed
# repetitions per configuration) and rewrites docs/error-vs-time.md, docs/error-vs-time/*.csv
# and docs/error-vs-time/*.svg. Run it on an idle machine; it says the load on the page.
# --quick: a reduced grid in under a minute, written to build/error-vs-time-quick/ (never to
# docs/), then checked by studies/error_vs_time/check.py; ctest runs this ("study: error_vs_time --quick").
# Environment: BUILD=build folder (default build/), REPS=repetitions (default 5).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
quick=0; out=""; parts=""
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --out) out=$2; shift ;;
    --parts) parts=$2; shift ;;
    *) echo "usage: tools/error_vs_time.sh [--quick] [--out DIR] [--parts a,b]" >&2; exit 2 ;;
  esac
  shift
done
if [ ! -x "$build/glint" ]; then
  "$root/tools/setup.sh" >&2
fi
[ "$quick" = 1 ] || cmake --build "$build" >&2
args=(--glint "$build/glint" --reps "${REPS:-5}")
[ -n "$parts" ] && args+=(--parts "$parts")
if [ "$quick" = 1 ]; then
  out=${out:-$build/error-vs-time-quick}
  rm -rf "$out"
  python3 "$root/studies/error_vs_time/error_vs_time.py" "${args[@]}" --quick --out "$out" --page "$out/error-vs-time.md"
  python3 "$root/studies/error_vs_time/check.py" "$out"
else
  out=${out:-$root/docs/error-vs-time}
  page="$root/docs/error-vs-time.md"
  [ "$out" = "$root/docs/error-vs-time" ] || page="$out/error-vs-time.md"
  python3 "$root/studies/error_vs_time/error_vs_time.py" "${args[@]}" --out "$out" --page "$page"
  rm -rf "$out/.work"
  python3 "$root/studies/error_vs_time/check.py" "$out"
fi
