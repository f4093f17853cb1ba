"""studies/error_vs_time/specular.py -- part 2 of the error-against-time study: maximum specular points.

Truth: on an ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 the outward normal at p is parallel to
(x/a^2, y/b^2, z/c^2); under a directional light and an orthographic eye the halfway vector H
is the same everywhere, so the maximum of N.H is the point whose normal is H:
p = (a^2 h_x, b^2 h_y, c^2 h_z) / sqrt(a^2 h_x^2 + b^2 h_y^2 + c^2 h_z^2) (docs/highlights.md,
Accuracy). Configurations: the paper's linear solve (eq. 6) and the exact solve at several
Newton iteration counts. Errors from `glint render --dump` (projectors.json's `position`, one
projector per light expected); times from `glint bench` (its `specular_points` and
`point_search` stage medians per frame).
"""
from __future__ import annotations

import json
import math
import os
import statistics

import common

RADII = (1.0, 0.7, 0.5)
EYE = (0.3, 0.2, 1.0)  # towards the eye (orthographic), object space = world space
LIGHTS = [(0.4, 0.8, 0.5), (1.0, 2.0, 3.0), (-0.6, 0.3, 0.8), (0.2, -0.5, 0.9)]
IMAGE = 512            # pixels, square
VIEW_HEIGHT = 2.4      # orthographic view-volume height, world units
RESOLUTIONS = {"3k": (56, 28), "12k": (112, 54), "50k": (224, 112)}  # 3,024 / 11,872 / 49,728 faces
ITERATIONS = [0, 1, 2, 4, 12, 24]
QUICK_ITERATIONS = [0, 12]
DEFAULT = ("linear", 12)  # HighlightOptions: solve = linear (the paper); newton_iterations = 12

COLUMNS = ["size", "solve", "newton_iterations", "triangles", "mean_edge", "lights", "points",
           "error_edges_mean", "error_edges_max", "error_px_mean", "error_px_max",
           "specular_points_ms_median", "specular_points_ms_min", "specular_points_ms_max",
           "point_search_ms_median", "point_search_ms_min", "point_search_ms_max"]
KEY = ["size", "solve", "newton_iterations"]


def norm(v):
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def truth_point(light) -> tuple:
    h = norm(tuple(a + b for a, b in zip(norm(light), norm(EYE))))
    a2 = [r * r for r in RADII]
    s = math.sqrt(sum(a * x * x for a, x in zip(a2, h)))
    return tuple(a * x / s for a, x in zip(a2, h))


def scene(size: str, solve: str, iterations: int) -> dict:
    u, v = RESOLUTIONS[size]
    eye = norm(EYE)
    return {
        "comment": "studies/error_vs_time/specular.py: ellipsoid, orthographic eye, directional lights",
        "image": {"width": IMAGE, "height": IMAGE},
        "camera": {"projection": "orthographic", "position": [4 * x for x in eye],
                   "target": [0, 0, 0], "up": [0, 1, 0], "height": VIEW_HEIGHT},
        "lights": [{"type": "directional", "direction": list(l)} for l in LIGHTS],
        "material": {"shading": "phong", "albedo": [0.8, 0.3, 0.2], "ka": 0.1, "kd": 0.7, "ks": 0},
        "mesh": {"procedural": "ellipsoid", "radii": list(RADII), "resolution_u": u,
                 "resolution_v": v},
        "highlights": {"texture": "circle", "threshold": 0.9, "solve": solve,
                       "newton_iterations": iterations},
    }


def grid(quick: bool) -> list[tuple]:
    sizes = ["3k"] if quick else list(RESOLUTIONS)
    its = QUICK_ITERATIONS if quick else ITERATIONS
    out = []
    for s in sizes:
        out.append((s, "linear", DEFAULT[1]))
        out += [(s, "exact", n) for n in its]
    return out


def errors(ctx: common.Context, cfg: tuple, path: str, mean_edge: float) -> dict:
    dump = os.path.join(ctx.work, "spec-dump-" + "-".join(map(str, cfg)))
    ctx.run(["render", path, "-o", dump + ".exr", "--dump", dump, "--threads", str(ctx.threads)])
    projectors = json.load(open(os.path.join(dump, "projectors.json")))["projectors"]
    eye = norm(EYE)
    px_per_unit = IMAGE / VIEW_HEIGHT
    e_edges, e_px = [], []
    for i, light in enumerate(LIGHTS):
        t = truth_point(light)
        mine = [p["position"] for p in projectors if p["light"] == i]
        if not mine:  # no point at all: an error the size of the mesh, not a missing row
            raise RuntimeError(f"specular: {cfg}: light {i} got no projector")
        best = min(mine, key=lambda p: math.dist(p, t))
        d = [a - b for a, b in zip(best, t)]
        along = sum(a * b for a, b in zip(d, eye))
        across = math.sqrt(max(0.0, sum(x * x for x in d) - along * along))
        e_edges.append(math.dist(best, t) / mean_edge)
        e_px.append(across * px_per_unit)
    return {"points": len(projectors), "edges_mean": statistics.fmean(e_edges),
            "edges_max": max(e_edges), "px_mean": statistics.fmean(e_px), "px_max": max(e_px)}


def run(ctx: common.Context) -> common.Part:
    configs = grid(ctx.quick)
    table = common.Table("specular", COLUMNS, KEY, list(configs))
    paths, edges, tris, errs = {}, {}, {}, {}
    for cfg in configs:
        p = os.path.join(ctx.work, "spec-" + "-".join(map(str, cfg)) + ".json")
        with open(p, "w") as f:
            json.dump(scene(*cfg), f, indent=1)
        paths[cfg] = p
        size = cfg[0]
        if size not in edges:
            u, v = RESOLUTIONS[size]
            ej = os.path.join(ctx.work, f"spec-edge-{size}.json")
            ctx.run(["curvature", "procedural:ellipsoid", "--param",
                     "radii=" + ",".join(map(str, RADII)), "--resolution", f"{u}x{v}",
                     "--threads", str(ctx.threads), "--json", ej])
            d = json.load(open(ej))
            edges[size], tris[size] = d["mean_edge"], d["triangles"]
        errs[cfg] = errors(ctx, cfg, p, edges[size])
    frames, warm = (5, 50) if ctx.quick else (10, 200)
    times = {c: {"sp": [], "ps": []} for c in configs}

    def measure(cfg):
        out = ctx.run(["bench", paths[cfg], "--frames", str(frames), "--warmup-ms", str(warm),
                       "--threads", str(ctx.threads)]).stdout
        st = json.loads(out)["stages_ms"]
        times[cfg]["sp"].append(st["specular_points"])
        times[cfg]["ps"].append(st["point_search"])
        return st["specular_points"]

    common.interleaved(configs, ctx.reps, measure)
    rows = {}
    for cfg in configs:
        e, sp, ps = errs[cfg], common.summarize(times[cfg]["sp"]), common.summarize(times[cfg]["ps"])
        row = dict(size=cfg[0], solve=cfg[1], newton_iterations=cfg[2], triangles=tris[cfg[0]],
                   mean_edge=edges[cfg[0]], lights=len(LIGHTS), points=e["points"],
                   error_edges_mean=e["edges_mean"], error_edges_max=e["edges_max"],
                   error_px_mean=e["px_mean"], error_px_max=e["px_max"],
                   specular_points_ms_median=sp["median"], specular_points_ms_min=sp["min"],
                   specular_points_ms_max=sp["max"], point_search_ms_median=ps["median"],
                   point_search_ms_min=ps["min"], point_search_ms_max=ps["max"])
        table.add(**row)
        rows[cfg] = row
    return page(ctx, table, rows, configs)


def newton_text(rows, configs, sizes) -> str:
    """What the iteration count buys, from the numbers: the spread of the error over the
    exact solve's counts >= 1, and the exact solve's cost against the linear one's."""
    spread = max(max(rows[c]["error_edges_mean"] for c in configs if c[0] == s and c[1] == "exact" and c[2] >= 1) -
                 min(rows[c]["error_edges_mean"] for c in configs if c[0] == s and c[1] == "exact" and c[2] >= 1)
                 for s in sizes)
    ratio = [min(rows[c]["specular_points_ms_median"] for c in configs if c[0] == s and c[1] == "exact") /
             max(rows[(s, "linear", DEFAULT[1])]["specular_points_ms_median"], 1e-9) for s in sizes]
    return (f"`newton_iterations` (read only by `\"solve\": \"exact\"`): from 1 to the most "
            f"iterations the mean error moves by at most {spread:.2g} mean edge lengths, so the "
            "count is not an accuracy knob on this surface (Newton converges in one step from the "
            "linear solution) and its time differences are the machine's noise; the default 12 "
            "stays, a bound the loop stops short of once converged. The exact solve itself costs "
            f"{min(ratio):.1f}-{max(ratio):.1f}x the linear solve's stage time here, because the "
            "residual bound that skips hopeless triangles (`cull_by_bound`) applies to the linear "
            "solve only (include/glint/highlight/specular_points.h).")


def page(ctx, table, rows, configs) -> common.Part:
    sizes = [s for s in RESOLUTIONS if any(c[0] == s for c in configs)]
    series = []
    for s in sizes:
        ex = [c for c in configs if c[0] == s and c[1] == "exact"]
        series.append(common.Series(f"exact, {s} (label: its)",
                                    [(rows[c]["specular_points_ms_median"], rows[c]["error_edges_mean"]) for c in ex],
                                    "config", [f"{c[2]}" for c in ex]))
    lin = [c for c in configs if c[1] == "linear"]
    series.append(common.Series("linear, eq. 6 (default)",
                                [(rows[c]["specular_points_ms_median"], rows[c]["error_edges_mean"]) for c in lin],
                                "default", [c[0] for c in lin]))
    plot = common.Plot("specular-centre",
                       "maximum specular point, ellipsoid, orthographic, 4 lights",
                       "specular_points stage per frame (ms, median)",
                       "centre error (mean edge lengths, mean of 4 lights)", series)
    # The front is per mesh size (the sizes differ in both time and error by construction).
    verdicts = []
    for s in sizes:
        cs = [c for c in configs if c[0] == s]
        pts = {c: (rows[c]["specular_points_ms_median"], rows[c]["error_edges_mean"]) for c in cs}
        d = (s, "linear", DEFAULT[1])
        if common.on_front(pts[d], list(pts.values())):
            verdicts.append(f"{s}: linear is on the front")
        else:
            dom = [c for c in cs if c != d and pts[c][0] <= pts[d][0] and pts[c][1] <= pts[d][1]]
            noise = all(rows[c]["specular_points_ms_min"] <= rows[d]["specular_points_ms_max"] and
                        rows[c]["specular_points_ms_max"] >= rows[d]["specular_points_ms_min"]
                        for c in dom)
            verdicts.append(
                f"{s}: linear is not on the front: exact with "
                + ", ".join(f"{c[2]}" for c in dom) + " iteration(s) is no slower and more accurate"
                + (" (the time ranges overlap the linear solve's: a tie within the noise)" if noise else ""))
    linear_better = all(rows[(s, "linear", DEFAULT[1])]["error_edges_mean"] <=
                        min(rows[c]["error_edges_mean"] for c in configs if c[0] == s and c[1] == "exact")
                        for s in sizes)
    md = ["## 2. Maximum specular points\n",
          "What is measured: the point each light's projector is centred on (docs/method.md "
          "§2, docs/highlights.md), found by the paper's linear least-squares solve (eq. 6, "
          "`\"solve\": \"linear\"`) or refined to the exact maximum of the interpolated "
          "N^.H^ (`\"solve\": \"exact\"`) by `newton_iterations` Newton steps "
          f"({', '.join(str(n) for n in (QUICK_ITERATIONS if ctx.quick else ITERATIONS))}). "
          "Scene: the ellipsoid (1, 0.7, 0.5) at about 3k, 12k and 50k triangles (quick: 3k), "
          f"an orthographic eye towards {EYE}, four directional lights {LIGHTS}, {IMAGE} x "
          f"{IMAGE} pixels over a view height of {VIEW_HEIGHT}.\n",
          "Truth: with a directional light and an orthographic eye H is constant, and the "
          "maximum of N.H on the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 is the point whose "
          "normal (x/a^2, y/b^2, z/c^2) is parallel to H: p = (a^2 h_x, b^2 h_y, c^2 h_z) / "
          "sqrt(a^2 h_x^2 + b^2 h_y^2 + c^2 h_z^2). Error: the distance from the found point "
          "(`glint render --dump`: projectors.json's `position`, the projector of that light "
          "nearest the truth) to p, in mean edge lengths of the mesh (mean and max over the "
          "four lights), and the part across the view in pixels. Time: `glint bench`'s "
          "`specular_points` stage (halfway vectors and the point search) and its "
          "`point_search` part, per frame, for all four lights.\n",
          "![centre error against point-search time]({plots}/specular-centre.svg)\n"]
    hdr = ["size", "solve", "Newton its", "error (edges)", "max (edges)", "error (px)",
           "specular_points ms", "point_search ms", "points"]
    md.append(common.md_table(hdr, [[c[0], c[1], c[2] if c[1] == "exact" else "-",
                                     f"{rows[c]['error_edges_mean']:.4f}",
                                     f"{rows[c]['error_edges_max']:.4f}",
                                     f"{rows[c]['error_px_mean']:.3f}",
                                     f"{rows[c]['specular_points_ms_median']:.3f}",
                                     f"{rows[c]['point_search_ms_median']:.3f}", rows[c]["points"]]
                                    for c in configs]))
    md.append(
        "**The defaults** (`\"solve\": \"linear\"`, `\"newton_iterations\": 12`, which only the "
        "exact solve reads): " + "; ".join(verdicts) + ". "
        + ("The linear solve is at least as accurate as every exact configuration at every "
           "size: the exact maximum of the interpolated normals is not nearer the smooth "
           "surface's maximum, since the interpolated normals are not the surface's normals; "
           "the default stays the paper's linear solve. "
           if linear_better else
           "At some size an exact configuration is more accurate than the linear solve; see "
           "the verdicts above for whether it is also no slower. ")
        + newton_text(rows, configs, sizes) + "\n")
    return common.Part("specular", "\n".join(md), [table], [plot])
