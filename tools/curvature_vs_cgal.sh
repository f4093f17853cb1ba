#!/usr/bin/env bash
# tools/curvature_vs_cgal.sh -- issue 3's performance target: glint's curvature tensor against
# CGAL's degree-2 jet fitting on the same neighbourhoods (the same ball radius, the same
# ThreadPool), for a 50k-triangle mesh. Runs `glint curvature MESH --compare cgal --threads T`
# RUNS times for each T in THREADS, the thread counts alternating so that the VM's speed swings
# hit both alike, and prints per T the median tensor time, the median CGAL degree-2 time and
# the median of the per-run ratios (each ratio is measured within one process, seconds apart).
#
# The estimator is issue 3's, which docs/curvature.md's table measured: the paper's ball at 3
# mean edges (`--ball paper --radius 3 x the mesh's mean edge`), target at least 10x. Since
# then the default has become the balanced ball at 1.5 mean edges (issues 20 and 27); BALL=default
# measures that, against issue 27's target of at least 5x (whose rows, on the scanned meshes,
# come from studies/perf/speed_table.py --parts curvature).
#
# Usage: tools/curvature_vs_cgal.sh [RUNS [MESH]]   (default 9 runs, procedural:torus 320x80)
# Environment: BUILD=build dir (default build/), THREADS="1 2", BALL=paper (issue 3's, default)
# or default (glint's default estimator), RADIUS_EDGES=3 (with BALL=paper: the ball's radius
# in mean edges).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
runs=${1:-9}
mesh=${2:-procedural:torus}
extra=()
[[ $mesh == procedural:torus ]] && extra=(--resolution 320x80)
threads=${THREADS:-1 2}
ball=${BALL:-paper}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
case $ball in
  paper)
    # The mesh's mean edge, as glint curvature reports it, times RADIUS_EDGES.
    edge=$("$build/glint" curvature "$mesh" "${extra[@]}" --threads 1 |
      grep -oE 'mean edge [0-9.e+-]+' | grep -oE '[0-9.e+-]+$')
    radius=$(python3 -c "print(repr(${RADIUS_EDGES:-3} * $edge))")
    extra+=(--ball paper --radius "$radius")
    target=10 label="issue 3's estimator, the paper ball at ${RADIUS_EDGES:-3} mean edges (radius $radius)" ;;
  default) target=5 label="glint's default estimator" ;;
  *) echo "curvature_vs_cgal: BALL must be paper or default, got $ball" >&2; exit 2 ;;
esac
echo "curvature_vs_cgal: $mesh, $label, $runs runs per thread count; load average: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for r in $(seq "$runs"); do
  for t in $threads; do
    out=$("$build/glint" curvature "$mesh" "${extra[@]}" --compare cgal --threads "$t")
    ours=$(grep -oE 'glint tensor: [0-9.]+' <<<"$out" | grep -oE '[0-9.]+$')
    cgal=$(grep -oE 'degree 2: [0-9.]+' <<<"$out" | grep -oE '[0-9.]+$')
    echo "$ours $cgal" >>"$tmp/t$t"
    echo "  run $r, $t thread(s): glint $ours s, CGAL degree 2 $cgal s" >&2
  done
done
for t in $threads; do
  python3 - "$tmp/t$t" "$t" "$target" <<'PY'
import statistics, sys
rows = [tuple(map(float, l.split())) for l in open(sys.argv[1])]
ours = [a for a, _ in rows]; cgal = [b for _, b in rows]; ratio = [b / a for a, b in rows]
print(f"{sys.argv[2]} thread(s): glint tensor median {statistics.median(ours):.4f} s "
      f"({min(ours):.4f}..{max(ours):.4f}), CGAL degree 2 median {statistics.median(cgal):.3f} s "
      f"({min(cgal):.3f}..{max(cgal):.3f}), ratio median {statistics.median(ratio):.1f}x "
      f"({min(ratio):.1f}..{max(ratio):.1f}); target >= {sys.argv[3]}x: "
      f"{'met' if statistics.median(ratio) >= float(sys.argv[3]) else 'not met'}")
PY
done
echo "curvature_vs_cgal: load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
