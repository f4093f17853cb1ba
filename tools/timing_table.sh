#!/usr/bin/env bash
# tools/timing_table.sh -- the paper's timing table beside ours (docs/highlights.md, "Timing
# table"): `glint bench` on scenes/table_*.json, RUNS runs per scene and size, 2 threads.
#
# usage: tools/timing_table.sh [--runs N] [--frames F] [--threads T] [--sizes "512x512 ..."]
#                              [--scenes "sphere knot6 knot head head2 mannequin"] [--glint BIN]
#                              [--baseline OLD_BIN]
#
# With --baseline, every run of BIN is followed by the same run of OLD_BIN, so that both see the
# same swings of the machine's speed (this project's VM runs at two speeds, minutes at a time);
# the ratio is then the median of the per-pair ratios, the only comparison such a machine
# supports. Prints a Markdown table: per scene and size the median, fastest and slowest frame
# (ms), the median FPS, how many runs beat the paper's FPS (GeForce 7800: sphere 2164; knot 808
# with 6 regions, for knot6, and 750 with 7, for knot; the angel's 418 (19 regions) for the
# head, with 13, and head2, with 21; Carlos 147 for the mannequin), and with a baseline its
# median and
# the paired ratio. Progress on stderr. Defaults: 7 runs of 20 frames, 512x512 and 1024x1024,
# build/glint. The head and mannequin need the meshes CMake extracts into the build folder.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=7 frames=20 threads=2 sizes="512x512 1024x1024" scenes="sphere knot6 knot head head2 mannequin"
bin="$root/build/glint" baseline=""
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --glint) bin=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    *) echo "timing_table.sh: unknown argument '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done
for b in "$bin" ${baseline:+"$baseline"}; do
  [ -x "$b" ] || { echo "timing_table.sh: $b: not an executable (build first: tools/setup.sh)" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

frame_ms() {  # BIN SCENE SIZE: one bench run's "frame_ms faces regions"
  "$1" bench "$root/scenes/table_$2.json" --size "$3" --threads "$threads" --frames "$frames" |
    python3 -c 'import json, sys; d = json.load(sys.stdin)
print(d["frame_ms"], d["triangles"], d["highlight_regions"])'
}

for size in $sizes; do
  for scene in $scenes; do
    : >"$work/$scene.$size.new"
    : >"$work/$scene.$size.old"
    for r in $(seq "$runs"); do
      echo "timing_table: $scene $size run $r/$runs" >&2
      frame_ms "$bin" "$scene" "$size" >>"$work/$scene.$size.new"
      [ -z "$baseline" ] || frame_ms "$baseline" "$scene" "$size" >>"$work/$scene.$size.old"
    done
  done
done

python3 - "$work" "$sizes" "$scenes" "$runs" "$baseline" <<'PY'
import statistics, sys
work, sizes, scenes, runs, baseline = sys.argv[1], sys.argv[2].split(), sys.argv[3].split(), int(sys.argv[4]), sys.argv[5]
# The paper's row for each scene: its knot has 6 regions in one row and 7 in the other, as
# table_knot6 and table_knot do.
paper = {"sphere": 2164, "knot6": 808, "knot": 750, "head": 418, "head2": 418, "mannequin": 147}
head = ("| scene | faces | regions | size | median ms | fastest | slowest | median FPS | "
        "paper FPS | runs beating it |")
rule = "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|"
if baseline:
    head += " baseline median ms | paired ratio |"
    rule += "---:|---:|"
print(head)
print(rule)
for size in sizes:
    for scene in scenes:
        lines = [l.split() for l in open(f"{work}/{scene}.{size}.new")]
        new = [float(l[0]) for l in lines]
        faces, regions = int(lines[0][1]), float(lines[0][2])  # regions: mean per frame
        med = statistics.median(new)
        beat = sum(1000.0 / ms > paper[scene] for ms in new)
        row = (f"| {scene} | {faces:,} | {regions:g} | {size} | {med:.3f} | {min(new):.3f} | "
               f"{max(new):.3f} | {1000.0 / med:.0f} | {paper[scene]} | {beat} of {len(new)} |")
        if baseline:
            old = [float(l.split()[0]) for l in open(f"{work}/{scene}.{size}.old")]
            ratio = statistics.median(n / o for n, o in zip(new, old))
            row += f" {statistics.median(old):.3f} | {ratio:.3f} |"
        print(row)
PY
