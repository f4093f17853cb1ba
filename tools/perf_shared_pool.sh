#!/usr/bin/env bash
# tools/perf_shared_pool.sh -- every figure of the pool's shared-machine steps (issue 27, goal 4):
# the adaptive default pool (share6's standby workers that join while a core is taken, share7's
# detector that reads the machine's idle time), and before it the waits that yield the core
# (share5).
#
# usage: tools/perf_shared_pool.sh OLD_GLINT NEW_GLINT [--runs N] [--hog-log FILE] [--meshes DIR]
#        [--no-hog]
#
# 1. Idle frames, `studies/perf/stage_ab.py OLD NEW --threads 0` (alternating runs, paired
#    ratios; both at their default thread count, which for NEW is the adaptive pool): the
#    sphere at 128 x 128 and 512 x 512, table_knot at 512 x 512 and CGAL's knot1.off at
#    1024 x 1024. Run it when no busy loop is running: on a loaded machine the adaptive pool
#    rightly takes more threads (the threads it used are printed).
# 2. The fixed pool's path, `--threads 2` each: table_knot at 512 x 512 (frame and
#    raster_and_shade) and the sphere at 128 x 128 (goal 3's row).
# 3. What the detector reads (`studies/perf/shared_probe.py`, OLD's bench at 2 threads), idle
#    and with one core taken.
# 4. The 1M-face torus at 1024 x 1024 with one core taken by a busy loop,
#    `studies/perf/shared_threads.py --baseline OLD --threads default,2` (OLD at its default;
#    NEW at its default and fixed at 2 threads). --no-hog leaves 3 and 4 out.
# Each table states the load average; on a shared machine read the paired ratios, and the
# fastest runs (the range's low end) for what an idle machine gives. Every busy loop runs under
# `timeout` in its own process group and is killed when its measurement ends, also on error;
# --hog-log appends each loop's window ("START END UTC") to FILE. About 4 minutes at --runs 9.
# knot1.off comes from --meshes (default: build/meshes, which CMake extracts).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 2 ] || { echo "usage: $0 OLD_GLINT NEW_GLINT [--runs N] [--hog-log FILE] [--meshes DIR] [--no-hog]" >&2; exit 2; }
old=$(realpath "$1") new=$(realpath "$2")
shift 2
runs=9 hog_log=() meshes="$root/build/meshes" hog=1
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --hog-log) hog_log=(--hog-log "$2"); shift 2 ;;
    --meshes) meshes=$2; shift 2 ;;
    --no-hog) hog=0; shift ;;
    *) echo "$0: unknown argument $1" >&2; exit 2 ;;
  esac
done
for b in "$old" "$new"; do [ -x "$b" ] || { echo "$0: $b: not an executable" >&2; exit 2; }; done
knot1=$(realpath -m "$meshes/knot1.off")
[ -f "$knot1" ] || { echo "$0: $knot1: no such mesh (--meshes)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 -c 'import json, sys; sys.path.insert(0, sys.argv[1]); from knot1_state import knot1_scene
json.dump(knot1_scene(sys.argv[2]), open(sys.argv[3], "w"))' "$root/studies/perf" "$knot1" "$work/knot1.json"
ab() { python3 "$root/studies/perf/stage_ab.py" "$old" "$new" --runs "$runs" --stages frame_ms "$@"; echo; }
cd "$root"
echo "## Idle small frames, each build at its default thread count (A = OLD, B = NEW)"; echo
ab --size 128x128 --threads 0
ab --size 512x512 --frames 500 --threads 0
ab --scene scenes/table_knot.json --size 512x512 --frames 200 --threads 0
ab --scene "$work/knot1.json" --size 1024x1024 --frames 200 --threads 0
echo "## The fixed pool, --threads 2 (A = OLD, B = NEW)"; echo
ab --scene scenes/table_knot.json --size 512x512 --threads 2 --stages frame_ms,raster_and_shade
ab --size 128x128 --frames 2000 --threads 2
[ "$hog" = 1 ] || exit 0
echo "## What the detector reads"; echo
python3 "$root/studies/perf/shared_probe.py" --glint "$old" --window-ms 200 "${hog_log[@]}"; echo
echo "## One core taken"; echo
python3 "$root/studies/perf/shared_threads.py" --glint "$new" --baseline "$old" --threads default,2 \
  --runs $(( runs < 5 ? runs : 5 )) "${hog_log[@]}"
