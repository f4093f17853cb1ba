"""studies/error_vs_time/curvature.py -- part 1 of the error-against-time study: principal curvatures.

Truth: the closed form of the procedural surfaces (include/glint/mesh/procedural.h) at every
vertex. Configurations: the paper's ball and the exact ball (include/glint/curvature/
curvature_tensor.h) over ball radii of 1.5 to 6 mean edge lengths, and CGAL's jet fitting at
degrees 2 and 4 (the peer, on the default ball's neighbourhood) as anchors; on a torus, an
ellipsoid and a saddle at about 3k, 12k and 50k triangles. Every number comes from
`glint curvature MESH --json OUT` (its "seconds": the estimation alone, glint's own timer;
its "truth": the per-vertex errors); the whole process is timed around the same run.
"""
from __future__ import annotations

import json
import os
import re
import statistics

import common

# (name, glint arguments, --margin). Torus R = 1, r = 0.4 (the reference torus);
# ellipsoid radii (1, 0.7, 0.5); saddle y = x^2 - z^2 over [-1, 1]^2, errors only farther
# than 0.5 from its boundary (the central quarter; the largest ball, 6 edges of the 3k mesh,
# is 0.33 across), so that boundary-cut balls do not weigh on the comparison.
SURFACES = {
    "torus": (["procedural:torus", "--param", "minor_radius=0.4"], 0.0),
    "ellipsoid": (["procedural:ellipsoid", "--param", "radii=1,0.7,0.5"], 0.0),
    "saddle": (["procedural:saddle"], 0.5),
}
# Tessellations of about 3k, 12k and 50k triangles (counts: procedural.h).
RESOLUTIONS = {
    "torus": {"3k": (64, 24), "12k": (128, 48), "50k": (256, 96)},
    "ellipsoid": {"3k": (56, 28), "12k": (112, 54), "50k": (224, 112)},
    "saddle": {"3k": (40, 40), "12k": (80, 80), "50k": (160, 160)},
}
FACTORS = [1.5, 2, 2.5, 3, 4, 5, 6]
QUICK_FACTORS = [2, 3]
CGAL_FACTOR = 3.0         # the jets fit the vertices of the default-sized ball

COLUMNS = ["mesh", "size", "method", "radius_factor", "triangles", "vertices", "counted",
           "kmax_median", "kmax_p95", "kmin_median", "kmin_p95", "anisotropic",
           "emax_deg_median", "emax_deg_p95",
           "estimate_ms_median", "estimate_ms_min", "estimate_ms_max",
           "process_ms_median", "process_ms_min", "process_ms_max"]
KEY = ["mesh", "size", "method", "radius_factor"]
METHOD_LABEL = {"paper": "paper ball", "exact": "exact ball", "cgal2": "CGAL jet, degree 2",
                "cgal4": "CGAL jet, degree 4"}


def current_default(root: str) -> tuple[str, float]:
    """The default as the code states it (CurvatureOptions in curvature_tensor.h), so that
    the page marks the default the measured binary has, not one this file remembers."""
    text = open(os.path.join(root, "include/glint/curvature/curvature_tensor.h")).read()
    factor = re.search(r"double default_radius_factor = ([0-9.]+);", text)
    exact = re.search(r"bool exact_ball = (true|false);", text)
    if not factor or not exact:
        raise RuntimeError("curvature: CurvatureOptions' defaults not found in curvature_tensor.h")
    return ("exact" if exact.group(1) == "true" else "paper", float(factor.group(1)))


def grid(quick: bool) -> list[tuple]:
    meshes = ["torus", "ellipsoid"] if quick else list(SURFACES)
    sizes = ["3k"] if quick else ["3k", "12k", "50k"]
    factors = QUICK_FACTORS if quick else FACTORS
    out = []
    for m in meshes:
        for s in sizes:
            for ball in ("paper", "exact"):
                for f in factors:
                    out.append((m, s, ball, float(f)))
            for method in (["cgal2"] if quick else ["cgal2", "cgal4"]):
                out.append((m, s, method, CGAL_FACTOR))
    return out


def args_for(ctx: common.Context, cfg: tuple, out_json: str) -> list[str]:
    mesh, size, method, factor = cfg
    base, margin = SURFACES[mesh]
    u, v = RESOLUTIONS[mesh][size]
    a = ["curvature", *base, "--resolution", f"{u}x{v}", "--threads", str(ctx.threads), "--json", out_json]
    if margin > 0:
        a += ["--margin", str(margin)]
    if method in ("paper", "exact"):
        a += ["--ball", method]
    else:
        # The anchor: the tensor's own pass (the paper ball) gives the normals and the
        # neighbourhood radius, then one jet degree.
        a += ["--ball", "paper", "--compare", "cgal", "--jet-degree", method[-1]]
    return a, factor


def measure_all(ctx: common.Context, configs: list[tuple]) -> list[dict]:
    # The ball radius is factor x mean edge; the mean edge comes from a first (untimed) run
    # of each mesh, so --radius is an exact multiple (glint reports the factor it used).
    edges: dict[tuple, float] = {}
    for m, s, _, _ in configs:
        if (m, s) in edges:
            continue
        path = os.path.join(ctx.work, f"curv-{m}-{s}-edge.json")
        a, _ = args_for(ctx, (m, s, "paper", 3.0), path)
        ctx.run(a)
        edges[(m, s)] = json.load(open(path))["mean_edge"]
    docs: list[dict | None] = [None] * len(configs)

    def measure(i: int) -> float:
        cfg = configs[i]
        path = os.path.join(ctx.work, f"curv-{i}.json")
        a, factor = args_for(ctx, cfg, path)
        a += ["--radius", repr(factor * edges[cfg[:2]])]
        t = common.process_ms(ctx, a)
        d = json.load(open(path))
        est = d["seconds"] * 1e3 if cfg[2] in ("paper", "exact") else d["cgal"][0]["seconds"] * 1e3
        truth = d["truth"] if cfg[2] in ("paper", "exact") else d["cgal"][0]["truth"]
        if docs[i] is None:
            docs[i] = {"doc": d, "truth": truth, "est": [], "proc": []}
        elif docs[i]["truth"] != truth:  # deterministic: every repetition gives the same errors
            raise RuntimeError(f"curvature: {cfg}: errors differ between repetitions")
        docs[i]["est"].append(est)
        docs[i]["proc"].append(t)
        return t

    common.interleaved(list(range(len(configs))), ctx.reps, measure)
    return docs


def run(ctx: common.Context) -> common.Part:
    configs = grid(ctx.quick)
    table = common.Table("curvature", COLUMNS, KEY, [c for c in configs])
    res = measure_all(ctx, configs)
    rows = {}
    for cfg, r in zip(configs, res):
        d, t = r["doc"], r["truth"]
        est, proc = common.summarize(r["est"]), common.summarize(r["proc"])
        row = dict(mesh=cfg[0], size=cfg[1], method=cfg[2], radius_factor=cfg[3],
                   triangles=d["triangles"], vertices=d["vertices"], counted=t["vertices"],
                   kmax_median=t["kappa_max_median"], kmax_p95=t["kappa_max_p95"],
                   kmin_median=t["kappa_min_median"], kmin_p95=t["kappa_min_p95"],
                   anisotropic=t["anisotropic_vertices"],
                   emax_deg_median=t["e_max_angle_median_deg"], emax_deg_p95=t["e_max_angle_p95_deg"],
                   estimate_ms_median=est["median"], estimate_ms_min=est["min"],
                   estimate_ms_max=est["max"], process_ms_median=proc["median"],
                   process_ms_min=proc["min"], process_ms_max=proc["max"])
        table.add(**row)
        rows[cfg] = row
    return summarise(ctx, table, rows, configs)


# ----------------------------------------------------------------------------------------
# The page: the plots aggregate one size over the three surfaces (the mean of the three
# medians, the mean of the three times), so that each configuration is one point and the
# front compares configurations, not surfaces.


def aggregate(rows: dict, configs: list[tuple], size: str, column: str, time_col: str) -> dict:
    by: dict[tuple, list[dict]] = {}
    for cfg in configs:
        if cfg[1] == size:
            by.setdefault((cfg[2], cfg[3]), []).append(rows[cfg])
    return {k: (statistics.fmean(r[time_col] for r in v), statistics.fmean(r[column] for r in v))
            for k, v in by.items()}


def plot_for(name, title, ylabel, agg: dict, default: tuple) -> common.Plot:
    series = []
    for ball in ("paper", "exact"):
        keys = sorted(k for k in agg if k[0] == ball)
        series.append(common.Series(METHOD_LABEL[ball] + " (label: r)", [agg[k] for k in keys], "config",
                                    [f"{k[1]:g}" for k in keys]))
    if default in agg:
        series.append(common.Series(f"default: {default[0]}, r = {default[1]:g}",
                                    [agg[default]], "default"))
    for m in ("cgal2", "cgal4"):
        keys = [k for k in agg if k[0] == m]
        if keys:
            series.append(common.Series(METHOD_LABEL[m], [agg[k] for k in keys], "anchor"))
    return common.Plot(name, title, "estimation time (ms, glint's timer; r in mean edges)", ylabel,
                       series)


def choose(agg_kmax: dict, agg_angle: dict) -> tuple[tuple, str]:
    """The default the data asks for: on the kappa_max front of the ball configurations, the
    fastest one whose kappa_max error is at most CGAL's degree-2 jet's (the peer's accuracy);
    when none is, the most accurate one. (The e_max angle is reported, not ruled on: the
    highlight's size follows kappa, its orientation only where the surface is anisotropic.)"""
    balls = {k: v for k, v in agg_kmax.items() if k[0] in ("paper", "exact")}
    pts = list(balls.values())
    front = [k for k, v in balls.items() if common.on_front(v, pts)]
    peer = agg_kmax.get(("cgal2", CGAL_FACTOR))
    if peer:
        ok = [k for k in front if balls[k][1] <= peer[1]]
        if ok:
            best = min(ok, key=lambda k: balls[k][0])
            return best, ("the fastest configuration on the kappa_max front whose kappa_max error "
                          "is at most CGAL's degree-2 jet's")
    best = min(front, key=lambda k: balls[k][1])
    return best, "no ball configuration reaches CGAL's degree-2 accuracy; the most accurate one"


def other_fronts(default: tuple, kmin: dict, angle: dict) -> str:
    """The default's place on the kappa_min and e_max fronts (reported; the rule is kappa_max's)."""
    out = []
    for what, agg in (("kappa_min", kmin), ("e_max angle", angle)):
        balls = {k: v for k, v in agg.items() if k[0] in ("paper", "exact")}
        if default not in balls:
            continue
        d = balls[default]
        dom = sorted((k for k, v in balls.items() if k != default and v[0] <= d[0] and v[1] <= d[1]),
                     key=lambda k: balls[k][0])
        if not dom:
            out.append(f"on the {what} front")
        else:
            out.append(f"not on the {what} front ("
                       + ", ".join(f"{METHOD_LABEL[k[0]]} {k[1]:g}" for k in dom)
                       + " faster and more accurate there)")
    return ("The default is also " + "; ".join(out) + ".") if out else ""


def summarise(ctx, table, rows, configs) -> common.Part:
    size = "3k" if ctx.quick else "12k"
    default = current_default(ctx.root)
    t = "estimate_ms_median"
    kmax = aggregate(rows, configs, size, "kmax_median", t)
    kmin = aggregate(rows, configs, size, "kmin_median", t)
    angle = aggregate(rows, configs, size, "emax_deg_median", t)
    plots = [
        plot_for("curvature-kmax", f"kappa_max, {size} meshes (mean over torus, ellipsoid, saddle)",
                 "median |kappa_max error| / |kappa|", kmax, default),
        plot_for("curvature-kmin", f"kappa_min, {size} meshes",
                 "median |kappa_min error| / max(|kappa_min|, s/10)", kmin, default),
        plot_for("curvature-emax", f"e_max direction, {size} meshes, anisotropic vertices",
                 "median e_max angle (degrees)", angle, default),
    ]
    balls = [v for k, v in kmax.items() if k[0] in ("paper", "exact")]
    chosen, why = choose(kmax, angle)
    d_on = common.on_front(kmax[default], balls) if default in kmax else False
    md = []
    md.append("## 1. Curvature\n")
    md.append(
        "What is measured: the principal curvatures and directions of `glint curvature` "
        "(docs/curvature.md) with the paper's ball (whole triangles) and the exact ball "
        "(edges clipped by the sphere, partial triangle areas), each over ball radii of "
        f"{', '.join(f'{f:g}' for f in (QUICK_FACTORS if ctx.quick else FACTORS))} mean edge "
        "lengths, and CGAL's jet fitting (`Monge_via_jet_fitting`, degrees 2 and 4, on the "
        f"vertices of the {CGAL_FACTOR:g}-edge ball) as the peer. Surfaces: torus (R = 1, "
        "r = 0.4), ellipsoid (1, 0.7, 0.5), saddle y = x^2 - z^2 over [-1, 1]^2 (errors only "
        "at vertices farther than 0.5 from its boundary), at about 3k, 12k and 50k triangles "
        "(the quick run: 3k only).\n")
    md.append(
        "Truth: the closed form of each procedural surface at every vertex "
        "(include/glint/mesh/procedural.h). Errors, per vertex, then the median and 95th "
        "percentile over the vertices: |kappa_max - kappa| / |kappa|, and the same for "
        "kappa_min, where the denominator is never below a tenth of the vertex's larger "
        "curvature s = max(|kappa_max|, |kappa_min|) (the torus's kappa_min crosses 0 on top of "
        "the tube); the e_max angle in degrees (modulo 180) at anisotropic vertices "
        "(kappa_max - kappa_min >= s / 2). Times: the estimation alone (`\"seconds\"` of "
        "`glint curvature --json`: glint's timer around `compute_curvature`, or around CGAL's "
        "fit for the anchors, which also need the tensor's normals) and the whole "
        "`glint curvature` process (in the CSV file). Each point of the plots is the mean over "
        f"the three {size} surfaces of the median error and of the median estimation time; "
        "every mesh's own row is in [curvature.csv]({plots}/curvature.csv).\n")
    md.append(f"![kappa_max error against estimation time]({{plots}}/curvature-kmax.svg)\n")
    md.append(f"![kappa_min error against estimation time]({{plots}}/curvature-kmin.svg)\n")
    md.append(f"![e_max angle against estimation time]({{plots}}/curvature-emax.svg)\n")
    # Compact table: the size's configurations, per surface kappa_max median.
    meshes = sorted({c[0] for c in configs}, key=list(SURFACES).index)
    hdr = ["method", "radius (edges)"] + [f"{m} kmax" for m in meshes] + \
        ["mean kmax", "mean kmin", "e_max deg", "estimate ms", "process ms"]
    trs = []
    for k in sorted(kmax, key=lambda k: (list(METHOD_LABEL).index(k[0]), k[1])):
        per = [rows[(m, size, k[0], k[1])] for m in meshes]
        trs.append([METHOD_LABEL[k[0]], k[1]] + [f"{r['kmax_median'] * 100:.2f} %" for r in per] +
                   [f"{kmax[k][1] * 100:.2f} %", f"{kmin[k][1] * 100:.2f} %",
                    f"{angle[k][1]:.2f}", f"{kmax[k][0]:.1f}",
                    f"{statistics.fmean(r['process_ms_median'] for r in per):.1f}"])
    md.append(f"Medians at {size} (errors: median over vertices; times: median of {ctx.reps}):\n")
    md.append(common.md_table(hdr, trs))
    dn = f"{METHOD_LABEL[default[0]]}, {default[1]:g} mean edges"
    cn = f"{METHOD_LABEL[chosen[0]]}, {chosen[1]:g} mean edges"
    md.append("**The default** (`highlights.curvature`: `\"ball\"` and `\"radius_factor\"`, "
              f"docs/scene-format.md): {dn}: "
              + ("on the kappa_max front." if d_on else
                 "not on the kappa_max front: another configuration is faster and more accurate.")
              + f" Decision rule: {why}: {cn} "
              f"(kappa_max {kmax[chosen][1] * 100:.2f} % in {kmax[chosen][0]:.1f} ms"
              + ("" if chosen == default else
                 f" against the default's {kmax[default][1] * 100:.2f} % in {kmax[default][0]:.1f} ms")
              + (f"; CGAL degree 2: {kmax[('cgal2', CGAL_FACTOR)][1] * 100:.2f} % in "
                 f"{kmax[('cgal2', CGAL_FACTOR)][0]:.1f} ms" if ("cgal2", CGAL_FACTOR) in kmax else "")
              + "). "
              + ("The default is that configuration." if chosen == default else
                 f"**The data asks for {cn} instead of the default.**"
                 + (" (The quick grid has the 3k meshes and two radii only: the full study "
                    "decides the default.)" if ctx.quick else ""))
              + " " + other_fronts(default, kmin, angle)
              + " Curvature is computed once per scene (preprocessing, not per frame), so the "
              "exact ball's extra time is paid once. What changed (issue 20): the default was the "
              "paper's ball at 3 edges, on the front only as its cheap end, about 9 % off in "
              "kappa_max at 12k triangles; it is now the exact ball at 3 edges "
              "(`CurvatureOptions::exact_ball = true`), and every highlight scene's golden was "
              "re-made with it (the circles grow or shrink by the paper ball's few-percent bias). "
              "The paper's ball stays selectable by name: `glint curvature --ball paper`, scene "
              "`\"curvature\": {\"ball\": \"paper\"}` (docs/scene-format.md).\n")
    return common.Part("curvature", "\n".join(md), [table], plots)
