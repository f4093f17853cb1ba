#!/usr/bin/env bash
# studies/perf/frame_steps.sh -- every figure of a series of steps on the fixed cost of a frame
# (issue 27, goal 3), from the commits themselves: each commit's glint is built (ccache; from
# `git archive` into a temporary folder under build/, removed at the end), then
#   1. each step against the one before it: `studies/perf/stage_ab.py BEFORE AFTER --threads 1`
#      on the 128 x 128 sphere (alternating runs, paired ratios per stage);
#   2. the last against the first, at 1 and at 2 threads, and at 512 x 512 (the sphere and the
#      knot, 1 thread);
#   3. where the 2-thread setup goes: `perf record -e cpu-clock` of the last build's 2-thread
#      frame, setup's samples per thread (the caller and the pool's worker), and the share of
#      the emitter's samples on its first store into a record (the stall on cache lines the
#      other core read in the frame before), beside the same at 1 thread;
#   4. docs/performance.md's frame rows: `studies/perf/speed_table.py --parts frames`, the last
#      build against the first.
#
# usage: studies/perf/frame_steps.sh FIRST_COMMIT COMMIT... [--runs N] [--frames N]
#   e.g. studies/perf/frame_steps.sh 942d3c7 c768d9a 5414975 8603b32 d3db0fb
# Each table states the load average; on a shared machine read the paired ratios. Run it
# outside other helpers' busy-loop windows. About 2 minutes a build (most objects from ccache)
# and 40 s a comparison at --runs 9.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
commits=() runs=9 frames=2000
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    -*) echo "$0: unknown option $1" >&2; exit 2 ;;
    *) commits+=("$1"); shift ;;
  esac
done
[ ${#commits[@]} -ge 2 ] || { echo "usage: $0 FIRST_COMMIT COMMIT... [--runs N] [--frames N]" >&2; exit 2; }
# Under build/ and each build in its source's build/, as tools/setup.sh lays them out: ccache
# (base_dir /work) then finds the objects the usual builds made, where a build under /tmp
# compiled everything again.
mkdir -p "$root/build"
work=$(mktemp -d "$root/build/frame_steps.XXXXXX")
trap 'rm -rf "$work"' EXIT
export CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}
export CMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER:-ccache}
bins=()
for c in "${commits[@]}"; do
  sha=$(git -C "$root" rev-parse --short "$c^{commit}")
  echo "frame_steps: building glint at $sha" >&2
  mkdir "$work/$sha"
  git -C "$root" archive "$sha" | tar -x -C "$work/$sha"
  cmake -S "$work/$sha" -B "$work/$sha/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$work/$sha/build" --target glint -- -j2 >/dev/null
  cp "$work/$sha/build/glint" "$work/glint-$sha"
  bins+=("$work/glint-$sha")
done
scene="$root/scenes/table_sphere.json"
ab() { python3 "$root/studies/perf/stage_ab.py" "$@" --scene "$scene" --runs "$runs" --frames "$frames"; echo; }
stages=frame_ms,vertex,setup,raster_and_shade,base_pass
echo "## Each step against the one before it (1 thread)"
echo
for ((i = 1; i < ${#bins[@]}; ++i)); do
  echo "### $(basename "${bins[i-1]}") -> $(basename "${bins[i]}")"
  ab "${bins[i-1]}" "${bins[i]}" --threads 1 --stages $stages
done
first=${bins[0]} last=${bins[${#bins[@]}-1]}
for t in 1 2; do
  echo "## All the steps: $(basename "$first") -> $(basename "$last"), $t thread(s)"
  ab "$first" "$last" --threads "$t" --stages $stages
done
for sc in table_sphere table_knot; do
  echo "## All the steps at 512 x 512, $sc, 1 thread"
  python3 "$root/studies/perf/stage_ab.py" "$first" "$last" --scene "$root/scenes/$sc.json" \
    --size 512x512 --threads 1 --runs "$runs" --frames 300 --stages frame_ms,raster_and_shade
  echo
done
echo "## Setup's samples per thread (perf record -e cpu-clock, $(basename "$last"))"
echo
for t in 1 2; do
  perf record -q -e cpu-clock -F 10000 -o "$work/perf-$t.data" "$last" bench "$scene" \
    --size 128x128 --threads "$t" --frames 10000 >/dev/null 2>&1
  python3 - "$work/perf-$t.data" "$t" <<'EOF'
import re, subprocess, sys
data, threads = sys.argv[1], sys.argv[2]
rep = subprocess.run(["perf", "report", "-i", data, "--no-children", "-n", "--sort", "pid,symbol",
                      "--stdio"], capture_output=True, text=True).stdout
per_pid = {}
for line in rep.splitlines():
    m = re.match(r"\s*[\d.]+%\s+(\d+)\s+(\d+):\S+\s+\[\.\]\s+(.*)$", line)
    if m and re.search(r"setup_triangles|::emit|bin_group", m.group(3)):
        per_pid[m.group(2)] = per_pid.get(m.group(2), 0) + int(m.group(1))
ann = subprocess.run(["perf", "annotate", "-i", data, "--stdio", "-s",
                      "glint::raster::detail::(anonymous namespace)::emit"],
                     capture_output=True, text=True).stdout
# The first store into the new record: the first `mov %rax,-0x70(%r..)` after the end pointer's
# update (emplace_back), the instruction the 2-thread stall lands on.
first_store = [float(l.split(":")[0]) for l in ann.splitlines()
               if re.search(r"mov\s+%rax,-0x70\(%r\d+\)", l)]
share = f"{first_store[0]:.1f} %" if first_store else "not found"
print(f"- {threads} thread(s): setup samples per thread {sorted(per_pid.values(), reverse=True)}"
      f" (10 kHz), emitter's first store {share} of its samples")
EOF
done
echo
echo "## docs/performance.md's frame rows"
python3 "$root/studies/perf/speed_table.py" --glint "$last" --build "$root/build" --baseline "$first" \
  --runs 5 --parts frames
