#!/usr/bin/env bash
# curvature_json.sh GLINT OUTDIR -- `glint curvature --json` against the exact surface: the
# per-vertex errors the study reads (studies/error_vs_time/curvature.py) are finite and rank as known
# (the exact ball at least 30 % more accurate than the paper's ball at 3 edges on the ellipsoid (1, 0.7, 0.5)),
# --param shapes the surface, --jet-degree keeps one CGAL degree, --margin drops boundary
# vertices of the saddle.
set -eu
glint=$1 out=$2
mkdir -p "$out"
e="procedural:ellipsoid --param radii=1,0.7,0.5 --resolution 56x28 --threads 2"
$glint curvature $e --ball paper --json "$out/cj_paper.json" > /dev/null
$glint curvature $e --ball exact --compare cgal --jet-degree 2 --json "$out/cj_exact.json" > /dev/null
# The paper's ball: its balls cut by the boundary are the worst vertices (the p95 check below).
$glint curvature procedural:saddle --ball paper --json "$out/cj_saddle_all.json" > /dev/null
$glint curvature procedural:saddle --ball paper --margin 0.5 --json "$out/cj_saddle_inner.json" > /dev/null
python3 - "$out" <<'PY'
import json, math, sys
d = sys.argv[1]
p, x = (json.load(open(f"{d}/cj_{n}.json")) for n in ("paper", "exact"))
s_all, s_in = (json.load(open(f"{d}/cj_saddle_{n}.json")) for n in ("all", "inner"))
bad = []
def check(cond, what):
    if not cond: bad.append(what)
for doc in (p, x, s_all, s_in):
    for k, v in doc["truth"].items():
        check(isinstance(v, (int, float)) and math.isfinite(v), f"{doc['mesh']} truth {k} = {v}")
check(p["ball"] == "paper" and x["ball"] == "exact", "ball names")
check(abs(p["radius_factor"] - 3) < 1e-9, f"radius factor {p['radius_factor']}")
# A sphere of radius 1 at 56x28 has a mean edge near 0.1; the (1, 0.7, 0.5) ellipsoid's is smaller.
check(p["mean_edge"] < 0.09, f"--param radii ignored? mean edge {p['mean_edge']}")
check(x["truth"]["kappa_max_median"] < 0.7 * p["truth"]["kappa_max_median"],
      f"exact ball {x['truth']['kappa_max_median']} not below 0.7 x the paper's {p['truth']['kappa_max_median']}")
check(x["truth"]["kappa_max_median"] < 0.08, f"exact ball kappa_max median {x['truth']['kappa_max_median']}")
check([c["degree"] for c in x["cgal"]] == [2] and "truth" in x["cgal"][0], f"cgal {x['cgal']}")
check(p["cgal"] == [], "no --compare: no cgal entries")
check(0 < s_in["truth"]["vertices"] < 0.5 * s_all["truth"]["vertices"],
      f"--margin 0.5: {s_in['truth']['vertices']} of {s_all['truth']['vertices']} vertices")
check(s_in["truth"]["kappa_max_p95"] < s_all["truth"]["kappa_max_p95"], "boundary balls dominate p95")
for b in bad: print("curvature_json:", b)
print("curvature_json:", "FAIL" if bad else "ok")
sys.exit(1 if bad else 0)
PY
