"""studies/error_vs_time/footprint.py -- part 3 of the error-against-time study: the projected
circle's footprint against the thresholded Phong region it stands for, for the three
footprints there are to choose from: eq. 8's ("footprint": "paper", the default), the
second-order model of N.H at the maximum, and the traced footprint ("footprint": "traced",
issue 28, include/glint/highlight/traced_footprint.h).

Truth: the `mask` AOV, per pixel N.H >= s_t with the normalised interpolated normal and
halfway vector, N.L > 0, any light (docs/highlights.md). Measured: the `highlight` AOV, the
highlight passes' coverage of the circle texture. Error: 1 - IoU of the pixels with
mask > 0.5 and with highlight > 0.5 (the measure of tests/render/highlight_coverage_test.cpp),
one orthographic frame at frame 0; on the analytic surfaces also the footprint's centre
against the visible region's centroid on the tangent plane (regions.tangent_centroid), in
mean edge lengths. Time: `glint bench`'s frame (no AOVs) and its `projectors_and_walk`
stage, where the footprint is computed.

The second-order model: with H constant (a directional light, an orthographic eye: this
part's every scene) and N = H at the maximum, N.H = 1 - |S w|^2 / 2 + O(|w|^3) for a tangent
offset w, S the shape operator; its region |S w|^2 <= 2 (1 - s_t) is the ellipse of eq. 8
with sqrt(2 (1 - s_t)) / |kappa| for sqrt(1 - s_t^2) / |kappa|: eq. 8 with both curvatures
scaled by sqrt((1 + s_t) / 2), which is how it is measured here (the paper's footprint with
that `scale`). It holds no information eq. 8 lacks: the curvature at the point alone.

Knobs: `footprint`, `threshold` s_t (0.7 .. 0.98), `radius_bound` ("mesh", "ball", a number),
`footprint_rays` (traced: 4 .. 32) and the mesh's resolution (the head: CGAL's head.off and
its Loop subdivisions, loop_subdivision.py), on a sphere, an ellipsoid, a torus, the paper's
torus knot and CGAL's head. Beside them: the knot's and the head's faceting bound (the coarse
mesh's region against the finest mesh's, and the best one ellipse per region can do,
regions.py), the table scenes' frame time with the traced footprint against the paper's, and
the coherence of fig. 8's rotating knot with both.
"""
from __future__ import annotations

import collections
import json
import math
import os
import statistics
import sys

import common
import exr
import frames
import loop_subdivision
import regions

DEFAULT_THRESHOLD = 0.9      # include/glint/highlight/projector.h, docs/scene-format.md
DEFAULT_BOUND = "mesh"
DEFAULT_FOOTPRINT = "paper"
DEFAULT_RAYS = 16            # ProjectorParams::footprint_rays
FOOTPRINTS = ["paper", "second_order", "traced"]
LABEL = {"paper": "eq. 8 (paper)", "second_order": "second-order model", "traced": "traced"}
LIGHT = [0.5, 0.6, 1.0]
BOUNDS = ["mesh", "ball", "0.5", "2"]  # the default first
THRESHOLDS = [0.7, 0.8, 0.9, 0.95, 0.98]
GOAL_THRESHOLDS = [0.8, 0.9, 0.95]    # the goals hold for s_t from 0.8 to 0.95
RAYS = [4, 8, 16, 32]
HEAD_TRANSFORM = {"translate": [0, -0.87, 0], "scale": 0.1,
                  "rotate": {"axis": [0, 1, 0], "degrees": -60}}  # scenes/table_head.json's

# name: (mesh JSON without resolution, resolutions (default first, finest last), ortho view
# height, analytic: one visible region around one point, whose centre is measured)
SURFACES = {
    "sphere": ({"procedural": "sphere", "radius": 1.0}, ["96x48", "48x24", "192x96"], 3.2, True),
    "ellipsoid": ({"procedural": "ellipsoid", "radii": [1.3, 0.9, 0.7]},
                  ["96x48", "48x24", "192x96"], 3.2, True),
    "torus": ({"procedural": "torus", "major_radius": 1.0, "minor_radius": 0.45},
              ["96x48", "48x24", "192x96"], 3.2, True),
    "knot": ({"procedural": "torus_knot"}, ["60x24", "30x12", "120x48", "240x96"], 4.4, False),
    "head": ({"file": "$GLINT_MESH_DIR/head.off"}, ["head.off", "loop1", "loop2"], 2.0, False),
}
FACETED = ["knot", "head"]  # the 0.85 goal and its faceting bound
TABLE_SCENES = ["table_sphere", "table_knot", "table_knot6", "table_head", "table_head2",
                "table_mannequin"]
GOAL_IOU = {"sphere": 0.95, "ellipsoid": 0.9, "torus": 0.9, "knot": 0.85, "head": 0.85}
GOAL_CENTRE_EDGES = 0.1
GOAL_FRAME_RATIO = 1.10
TABLE_REPS = 11  # repetitions of the table scenes' paired timing (full study)

Config = collections.namedtuple("Config", "surface resolution footprint threshold radius_bound rays")


def _default_res(surface: str) -> str:
    return SURFACES[surface][1][0]


def _finest(surface: str) -> str:
    return SURFACES[surface][1][-1]


def grid(quick: bool) -> list[Config]:
    """Every configuration, fixed before anything is measured."""
    out: list[Config] = []

    def add(s, r, f, t, b, rays=0):
        c = Config(s, r, f, t, b, rays if f == "traced" else 0)
        if c not in out:
            out.append(c)

    if quick:
        for s in ("sphere", "knot"):
            r0 = _default_res(s)
            add(s, r0, "paper", 0.9, "mesh")
            add(s, r0, "paper", 0.98, "mesh")
            add(s, r0, "paper", 0.9, "ball")
            add(s, r0, "second_order", 0.9, "mesh")
            add(s, r0, "traced", 0.9, "mesh", DEFAULT_RAYS)
            add(s, r0, "traced", 0.9, "mesh", 8)
        add("sphere", SURFACES["sphere"][1][1], "paper", 0.9, "mesh")
        add("sphere", SURFACES["sphere"][1][1], "traced", 0.9, "mesh", DEFAULT_RAYS)
        add("knot", "120x48", "paper", 0.9, "mesh")
        add("knot", "120x48", "traced", 0.9, "mesh", DEFAULT_RAYS)
        return out
    for s, (_, res, _, _) in SURFACES.items():
        r0 = res[0]
        for t in THRESHOLDS:
            for b in BOUNDS:
                add(s, r0, "paper", t, b)
                add(s, r0, "traced", t, b, DEFAULT_RAYS)
            add(s, r0, "second_order", t, "mesh")
        for rays in RAYS:
            add(s, r0, "traced", 0.9, "mesh", rays)
        for r in res[1:]:
            add(s, r, "paper", 0.9, DEFAULT_BOUND)
            add(s, r, "traced", 0.9, DEFAULT_BOUND, DEFAULT_RAYS)
        if s in FACETED:  # the finest mesh at every goal threshold: the faceting bound
            for t in GOAL_THRESHOLDS:
                add(s, _finest(s), "paper", t, DEFAULT_BOUND)
                add(s, _finest(s), "traced", t, DEFAULT_BOUND, DEFAULT_RAYS)
    return out


def _mesh(ctx: common.Context, surface: str, res: str) -> dict:
    mesh = dict(SURFACES[surface][0])
    if surface == "head":
        if res != "head.off":  # a Loop subdivision, made once into the work folder
            levels = int(res[len("loop"):])
            path = os.path.join(ctx.work, f"head-loop{levels}.off")
            if not os.path.exists(path):
                src = os.path.join(ctx.build, "meshes", "head.off")
                loop_subdivision.subdivide_file(src, path, levels)
            mesh = {"file": path}
        return mesh
    u, v = (int(x) for x in res.split("x"))
    mesh.update(resolution_u=u, resolution_v=v)
    return mesh


def scene(ctx: common.Context, c: Config, size: int) -> dict:
    height = SURFACES[c.surface][2]
    h = {"texture": "circle", "threshold": c.threshold,
         "radius_bound": float(c.radius_bound) if c.radius_bound not in ("mesh", "ball")
         else c.radius_bound}
    if c.footprint == "second_order":  # eq. 8 with sqrt(2 (1 - s_t)) for sqrt(1 - s_t^2)
        k = math.sqrt((1 + c.threshold) / 2)
        h["scale"] = [k, k]
    if c.footprint == "traced":
        h["footprint"] = "traced"
        h["footprint_rays"] = c.rays
    s = {"image": {"width": size, "height": size},
         "camera": {"projection": "orthographic", "position": [0, 0, 6], "height": height},
         "lights": [{"type": "directional", "direction": LIGHT}],
         "material": {"ks": 0},
         "mesh": _mesh(ctx, c.surface, c.resolution),
         "highlights": h}
    if c.surface == "head":
        s["transform"] = HEAD_TRANSFORM
    return s


def iou(im) -> tuple[float, int, int]:
    m, h = im.channel("mask"), im.channel("highlight")
    both = either = nm = nh = 0
    for a, b in zip(m, h):
        ia, ib = a > 0.5, b > 0.5
        nm += ia
        nh += ib
        both += ia and ib
        either += ia or ib
    return (both / either if either else 0.0), nm, nh


def _centre(c: Config, im: exr.Image, projectors: list[dict], edge: float, size: int) -> tuple[float, float]:
    """(the footprint's centre's distance from the visible region's centroid, the centroid's
    distance from the point), mean edge lengths, for the front projector (nearest the camera:
    the torus has one on its far side) and the mask region holding its point."""
    front = max(projectors, key=lambda p: p["position"][2])
    p, n = front["position"], front["normal"]
    em = front["e_max"]
    d = sum(a * b for a, b in zip(em, n))
    em = [a - d * b for a, b in zip(em, n)]
    ln = math.sqrt(sum(a * a for a in em))
    em = [a / ln for a in em]
    en = [n[1] * em[2] - n[2] * em[1], n[2] * em[0] - n[0] * em[2], n[0] * em[1] - n[1] * em[0]]
    height = SURFACES[c.surface][2]
    mask = [v > 0.5 for v in im.channel("mask")]
    comps = regions.components(mask, size, size)
    x = min(size - 1, max(0, int((p[0] + height / 2) / height * size)))
    y = min(size - 1, max(0, int((height / 2 - p[1]) / height * size)))

    def dist(comp):
        return min(((j % size - x) ** 2 + (j // size - y) ** 2, j) for j in comp)

    comp = min(comps, key=dist)
    cu, cv = regions.tangent_centroid(comp, size, size, height, 6.0, im.channel("Z"),
                                      im.channel("N.x"), im.channel("N.y"), im.channel("N.z"),
                                      p, n, em, en)
    cc = [a - b for a, b in zip(front["centre"], p)]
    ou = sum(a * b for a, b in zip(cc, em))
    ov = sum(a * b for a, b in zip(cc, en))
    return math.hypot(cu - ou, cv - ov) / edge, math.hypot(cu, cv) / edge


def _measure(ctx: common.Context, c: Config, name: str, size: int) -> dict:
    """One render of the configuration with the AOVs and the dump: its errors."""
    path = frames.write_scene(ctx, name, scene(ctx, c, size))
    out = os.path.join(ctx.work, name + ".exr")
    dump = os.path.join(ctx.work, name + "-dump")
    ctx.run(["render", path, "-o", out, "--threads", str(ctx.threads), "--aov", "mask,highlight,Z,N",
             "--dump", dump])
    im = exr.read(out)
    projectors = json.load(open(os.path.join(dump, "projectors.json")))["projectors"]
    edge = json.load(open(os.path.join(dump, "curvature.json")))["mean_edge_length"]
    v, nm, nh = iou(im)
    mask = [x > 0.5 for x in im.channel("mask")]
    hl = [x > 0.5 for x in im.channel("highlight")]
    n_unc, px_unc = regions.uncovered(mask, hl, size, size)
    ends = collections.Counter()
    unfitted = 0
    for p in projectors:
        t = p.get("traced")
        if t:
            ends.update(t["ends"])
            unfitted += not t["fitted"]
    r = dict(path=path, iou=v, mask_px=nm, circle_px=nh, uncovered_regions=n_unc,
             uncovered_px=px_unc, ends=dict(ends), unfitted=unfitted, mask=mask,
             projectors=len(projectors), edge=edge)
    if c.surface in FACETED and c.footprint == "traced":  # the faceting bound's regions
        r["highlight"] = hl
    if SURFACES[c.surface][3] and projectors:
        r["centre_error_edges"], r["centroid_offset_edges"] = _centre(c, im, projectors, edge, size)
    os.remove(out)
    for f in os.listdir(dump):
        os.remove(os.path.join(dump, f))
    os.rmdir(dump)
    return r


def _bench(ctx: common.Context, paths: list[tuple[str, tuple[int, int] | None]],
           reps: int | None = None) -> list[dict]:
    """Every path timed ctx.reps times, interleaved: per configuration the frame's median,
    min, max, the projectors stage's median, the paired samples (in repetition order) and the
    last repetition's bench JSON."""
    last: dict[int, dict] = {}
    stage: dict[int, list[float]] = collections.defaultdict(list)

    runs = [0]
    total = len(paths) * (reps or ctx.reps)

    def measure(i):
        j = frames.bench_once(ctx, *paths[i])
        last[i] = j
        runs[0] += 1
        if runs[0] % 200 == 0 or runs[0] == total:
            print(f"error_vs_time: footprint: timed {runs[0]} of {total}", file=sys.stderr)
        stage[i].append(float(j["stages_ms"]["projectors_and_walk"]))
        return float(j["frame_ms"])

    samples = common.interleaved(list(range(len(paths))), reps or ctx.reps, measure)
    out = []
    for i, s in enumerate(samples):
        d = common.summarize(s)
        d.update(samples=s, projectors_ms=statistics.median(stage[i]), last=last[i])
        out.append(d)
    return out


def _table_scenes(ctx: common.Context) -> list[dict]:
    """The timing table's scenes at 512 x 512 (quick: table_knot at 128 x 128), the paper's
    footprint and the traced one, timed in alternation: a paired ratio per repetition."""
    names = ["table_knot"] if ctx.quick else TABLE_SCENES
    size = (128, 128) if ctx.quick else (512, 512)
    paths = []
    for n in names:
        s = json.load(open(os.path.join(ctx.root, "scenes", n + ".json")))
        s.pop("comment", None)
        for f in ("paper", "traced"):
            s["highlights"]["footprint"] = f
            paths.append((frames.write_scene(ctx, f"footprint-table-{n}-{f}", s), size))
    # More repetitions than the grid's: the ratio is a goal's measure, and a loaded machine's
    # pairs scatter.
    times = _bench(ctx, paths, reps=ctx.reps if ctx.quick else max(ctx.reps, TABLE_REPS))
    # The pixels each footprint paints: the `highlight` AOV (the highlight passes' coverage)
    # above zero, one render at the timed size. Where the traced footprint paints more, the
    # highlight pass costs more, whatever the footprint's own computation costs.
    painted = []
    for path, (w, h) in paths:
        im = frames.render(ctx, path, os.path.basename(path)[:-5] + "-painted", aovs=["highlight"],
                           size=(w, h), channels=["highlight"])
        painted.append(sum(1 for x in im.channel("highlight") if x > 0))
    rows = []
    for k, n in enumerate(names):
        a, b = times[2 * k], times[2 * k + 1]
        ratios = [y / x for x, y in zip(a["samples"], b["samples"])]
        for f, t, px in (("paper", a, painted[2 * k]), ("traced", b, painted[2 * k + 1])):
            rows.append(dict(scene=n, footprint=f, size=f"{size[0]}x{size[1]}", painted_px=px,
                             regions=float(t["last"]["highlight_regions"]), frame_ms=t["median"],
                             frame_ms_min=t["min"], frame_ms_max=t["max"],
                             projectors_ms=t["projectors_ms"],
                             highlight_fragments=float(t["last"]["counts"]["highlight_fragments_shaded"]),
                             paired_ratio=statistics.median(ratios) if f == "traced" else 1.0,
                             stage_share=(t["projectors_ms"] - a["projectors_ms"]) / a["median"]))
    return rows


# (footprint, tracker gate): the gate counts in eq. 8's half-sizes for both (tracking.h).
COHERENCE_RUNS = [("paper", 2.0), ("traced", 2.0)]
JUMPS = ("half_size_change", "centre_move_half_sizes", "offset_move_half_sizes")
# The continued steps by what is drawn (a traced box whose rays find no region draws nothing:
# its steps have no size change and are counted apart).
DRAWING = ("steps", "drawn_steps", "starts_drawing", "stops_drawing", "draws_neither")


def _coherence(ctx: common.Context) -> list[dict]:
    """`glint coherence` of fig. 8's rotating knot over its period, paper and traced, at the
    tracker's default gate (2 of eq. 8's half-sizes, for both footprints), with how much each
    footprint's drawn box jumps between frames (footprint_jump), which the gate does not see."""
    frames_arg = "0:4" if ctx.quick else "0:89"
    s = json.load(open(os.path.join(ctx.root, "scenes", "fig8_knot_rotating.json")))
    s.pop("comment", None)
    rows = []
    for f, gate in COHERENCE_RUNS:
        s["highlights"]["footprint"] = f
        path = frames.write_scene(ctx, f"footprint-fig8-{f}", s)
        j = json.loads(ctx.run(["coherence", path, "--frames", frames_arg, "--gate", f"{gate:g}",
                                "--threads", str(ctx.threads)]).stdout)
        ev = {k: sum(len(e[k]) for e in j["events"]) for k in ("appeared", "vanished", "split", "merged")}
        rows.append(dict(footprint=f, frames=frames_arg, gate=gate,
                         projectors_mean=statistics.mean(j["projectors_per_frame"]),
                         tracks=len(j["tracks"]), frames_with_events=len(j["events"]), **ev,
                         max_rotation_deg=j["max_rotation_per_frame_deg"],
                         **{k: j["footprint_jump"][k] for k in DRAWING},
                         **{f"{m}_{q}": j["footprint_jump"][m][q] for m in JUMPS
                            for q in ("median", "max")}))
    return rows


def run(ctx: common.Context) -> common.Part:
    size = 128 if ctx.quick else 256
    configs = grid(ctx.quick)
    cols = ["surface", "resolution", "footprint", "threshold", "radius_bound", "rays"]
    table = common.Table(
        name="footprint",
        columns=cols + ["faces", "regions", "mask_px", "circle_px", "iou", "iou_error",
                        "uncovered_px", "ends_threshold", "ends_boundary", "ends_silhouette",
                        "ends_radius_bound", "ends_stalled", "unfitted", "frame_ms",
                        "frame_ms_min", "frame_ms_max", "projectors_ms"],
        key=cols, expected=[tuple(c) for c in configs])
    analytic = [c for c in configs if SURFACES[c.surface][3]]
    centre_table = common.Table(
        name="footprint-centre", columns=cols + ["centre_error_edges", "centroid_offset_edges"],
        key=cols, expected=[tuple(c) for c in analytic])
    measured = []
    for i, c in enumerate(configs):
        measured.append(_measure(ctx, c, f"footprint-{i}", size))
        if (i + 1) % 20 == 0 or i + 1 == len(configs):
            print(f"error_vs_time: footprint: rendered {i + 1} of {len(configs)}", file=sys.stderr)
    times = _bench(ctx, [(m["path"], None) for m in measured])
    rows = []
    for c, m, tm in zip(configs, measured, times):
        e = m["ends"]
        row = dict(zip(cols, c), faces=int(tm["last"]["triangles"]),
                   regions=float(tm["last"]["highlight_regions"]), mask_px=m["mask_px"],
                   circle_px=m["circle_px"], iou=m["iou"], iou_error=1.0 - m["iou"],
                   uncovered_px=m["uncovered_px"], ends_threshold=e.get("threshold", 0),
                   ends_boundary=e.get("boundary", 0), ends_silhouette=e.get("silhouette", 0),
                   ends_radius_bound=e.get("radius_bound", 0), ends_stalled=e.get("stalled", 0),
                   unfitted=m["unfitted"], frame_ms=tm["median"], frame_ms_min=tm["min"],
                   frame_ms_max=tm["max"], projectors_ms=tm["projectors_ms"])
        table.add(**row)
        row = dict(row, mask=m["mask"], **{k: m[k] for k in ("centre_error_edges", "centroid_offset_edges",
                                                             "highlight") if k in m})
        rows.append(row)
        if SURFACES[c.surface][3]:
            centre_table.add(**dict(zip(cols, c)), centre_error_edges=m["centre_error_edges"],
                             centroid_offset_edges=m["centroid_offset_edges"])
    facets = _faceting(ctx, rows, size)
    facet_table = common.Table(
        name="footprint-faceting",
        columns=["surface", "threshold", "coarse_faces", "fine_faces", "mask_iou_coarse_fine",
                 "ellipse_bound_moments", "ellipse_bound_polished", "projector_bound_moments",
                 "projector_bound_polished", "uncovered_px", "mask_px",
                 "traced_iou_coarse", "traced_iou_fine", "paper_iou_coarse"],
        key=["surface", "threshold"],
        expected=[(s, t) for s, t in _facet_keys(ctx.quick)])
    for f in facets:
        facet_table.add(**f)
    tables_rows = _table_scenes(ctx)
    frames_table = common.Table(
        name="footprint-frames",
        columns=["scene", "footprint", "size", "regions", "frame_ms", "frame_ms_min",
                 "frame_ms_max", "projectors_ms", "highlight_fragments", "painted_px",
                 "paired_ratio", "stage_share"],
        key=["scene", "footprint", "size"],
        expected=[(n, f, "128x128" if ctx.quick else "512x512")
                  for n in (["table_knot"] if ctx.quick else TABLE_SCENES) for f in ("paper", "traced")])
    for r in tables_rows:
        frames_table.add(**r)
    coherence = _coherence(ctx)
    coherence_table = common.Table(
        name="footprint-coherence",
        columns=["footprint", "frames", "gate", "projectors_mean", "tracks", "frames_with_events",
                 "appeared", "vanished", "split", "merged", "max_rotation_deg", *DRAWING]
        + [f"{m}_{q}" for m in JUMPS for q in ("median", "max")],
        key=["footprint", "frames", "gate"],
        expected=[(f, "0:4" if ctx.quick else "0:89", g) for f, g in COHERENCE_RUNS])
    for r in coherence:
        coherence_table.add(**r)
    return common.Part(name="footprint",
                       markdown=markdown(ctx, rows, facets, tables_rows, coherence, size),
                       tables=[table, centre_table, facet_table, frames_table, coherence_table],
                       plots=plots(rows))


def _facet_keys(quick: bool) -> list[tuple[str, float]]:
    return [("knot", 0.9)] if quick else [(s, t) for s in FACETED for t in GOAL_THRESHOLDS]


def _faceting(ctx: common.Context, rows: list[dict], size: int) -> list[dict]:
    """Per faceted surface and goal threshold: the coarse mesh's mask against the finest
    mesh's (how far the faceting moves the truth itself), the best one ellipse per region
    can do against the coarse mask, and what the footprints reach on both meshes."""
    out = []

    def find(s, r, f, t):
        m = [x for x in rows if (x["surface"], x["resolution"], x["footprint"], x["threshold"],
                                 x["radius_bound"]) == (s, r, f, t, DEFAULT_BOUND)
             and x["rays"] in (0, DEFAULT_RAYS)]
        return m[0] if m else None

    for s, t in _facet_keys(ctx.quick):
        fine_res = "120x48" if ctx.quick else _finest(s)
        coarse, fine = find(s, _default_res(s), "paper", t), find(s, fine_res, "paper", t)
        tc, tf = find(s, _default_res(s), "traced", t), find(s, fine_res, "traced", t)
        a, b = coarse["mask"], fine["mask"]
        both = sum(x and y for x, y in zip(a, b))
        either = sum(x or y for x, y in zip(a, b))
        if ctx.quick:  # the moments only: the polish is the full study's
            m0, _, p0, _ = regions.ellipse_bound(a, size, size, tc["highlight"], iterations=0)
            m1, p1 = m0, p0
        else:
            m0, m1, p0, p1 = regions.ellipse_bound(a, size, size, tc["highlight"])
        out.append(dict(surface=s, threshold=t, coarse_faces=coarse["faces"], fine_faces=fine["faces"],
                        mask_iou_coarse_fine=both / either if either else 0.0,
                        ellipse_bound_moments=m0, ellipse_bound_polished=m1,
                        projector_bound_moments=p0, projector_bound_polished=p1,
                        uncovered_px=tc["uncovered_px"], mask_px=coarse["mask_px"],
                        traced_iou_coarse=tc["iou"], traced_iou_fine=tf["iou"],
                        paper_iou_coarse=coarse["iou"]))
    return out


# ----------------------------------------------------------------------------------------
# Plots


def _pt(r, x="projectors_ms") -> tuple[float, float]:
    return (r[x], r["iou_error"])


def _is_default(r) -> bool:
    return (r["footprint"] == DEFAULT_FOOTPRINT and r["threshold"] == DEFAULT_THRESHOLD
            and r["radius_bound"] == DEFAULT_BOUND and r["resolution"] == _default_res(r["surface"]))


def _sel(rows, **kw):
    return [r for r in rows if all(r[k] == v for k, v in kw.items())]


def plots(rows: list[dict]) -> list[common.Plot]:
    surfaces = [s for s in SURFACES if any(r["surface"] == s for r in rows)]
    at_res = [r for r in rows if r["resolution"] == _default_res(r["surface"])]
    out = []
    # Overview: every surface, s_t 0.8-0.95, bound "mesh", the three footprints (traced at its
    # default rays), against the projectors stage's time, where the footprint is computed.
    series = []
    for f in FOOTPRINTS:
        pts = [r for r in at_res if r["footprint"] == f and r["radius_bound"] == DEFAULT_BOUND
               and r["rays"] in (0, DEFAULT_RAYS) and r["threshold"] in GOAL_THRESHOLDS
               and not _is_default(r)]
        series.append(common.Series(LABEL[f], [_pt(r) for r in pts],
                                    names=[f"{r['surface'][:2]} {r['threshold']:g}" for r in pts]))
    d = [r for r in at_res if _is_default(r)]
    series.append(common.Series("default (paper, 0.9, mesh)", [_pt(r) for r in d], kind="default",
                                names=[r["surface"] for r in d]))
    out.append(common.Plot("footprint-iou", "Footprint: 1 - IoU against the Phong region, s_t 0.8-0.95",
                           "projectors and walks per frame (ms)", "1 - IoU", series, front=False))
    for s in surfaces:
        ser = []
        for f in FOOTPRINTS:
            pts = [r for r in at_res if r["surface"] == s and r["footprint"] == f
                   and r["radius_bound"] == DEFAULT_BOUND and r["rays"] in (0, DEFAULT_RAYS)
                   and not _is_default(r)]
            ser.append(common.Series(f"{LABEL[f]} (s_t)", [_pt(r) for r in pts],
                                     names=[f"{r['threshold']:g}" for r in pts]))
        for f in ("paper", "traced"):
            pts = [r for r in at_res if r["surface"] == s and r["footprint"] == f
                   and r["radius_bound"] != DEFAULT_BOUND and r["rays"] in (0, DEFAULT_RAYS)]
            if pts:
                ser.append(common.Series(f"{LABEL[f]}, other bounds", [_pt(r) for r in pts]))
        pts = [r for r in at_res if r["surface"] == s and r["footprint"] == "traced"
               and r["rays"] != DEFAULT_RAYS and r["radius_bound"] == DEFAULT_BOUND]
        if pts:
            ser.append(common.Series("traced, other rays (s_t 0.9)", [_pt(r) for r in pts],
                                     names=[f"{r['rays']} rays" for r in pts]))
        ser.append(common.Series("default", [_pt(r) for r in at_res if r["surface"] == s
                                             and _is_default(r)], kind="default"))
        out.append(common.Plot(f"footprint-{s}", f"Footprint on the {s}: footprint, s_t, bound, rays",
                               "projectors and walks per frame (ms)", "1 - IoU", ser))
    ser = []
    for s in surfaces:
        pts = sorted(_sel(at_res, surface=s, footprint="traced", threshold=0.9,
                          radius_bound=DEFAULT_BOUND), key=lambda r: r["rays"])
        if len(pts) > 1:
            ser.append(common.Series(s, [_pt(r) for r in pts], names=[str(r["rays"]) for r in pts]))
    if ser:
        out.append(common.Plot("footprint-rays", "Traced footprint: rays (s_t 0.9, bound mesh)",
                               "projectors and walks per frame (ms)", "1 - IoU", ser, front=False))
    ser = []
    for s in surfaces:
        for f in ("paper", "traced"):
            pts = sorted((r for r in rows if r["surface"] == s and r["footprint"] == f
                          and r["threshold"] == 0.9 and r["radius_bound"] == DEFAULT_BOUND
                          and r["rays"] in (0, DEFAULT_RAYS)), key=lambda r: r["faces"])
            if len(pts) > 1:
                ser.append(common.Series(f"{s}, {f}", [_pt(r, "frame_ms") for r in pts],
                                         names=[str(r["faces"]) for r in pts]))
    if ser:
        out.append(common.Plot("footprint-resolution",
                               "Footprint against mesh resolution (s_t 0.9, bound mesh)",
                               "frame time (ms)", "1 - IoU", ser, front=False))
    return out


# ----------------------------------------------------------------------------------------
# The page


def _verdict(points: list[dict], default: dict, x="frame_ms") -> tuple[bool, list[dict]]:
    """Whether the default stands (no other setting is strictly more accurate and no slower),
    and the settings that beat it. An equal IoU is a tie, not a win."""
    y = default["iou_error"]
    better = [r for r in points if r is not default and r["iou_error"] < y and r[x] <= default[x]]
    return not better, better


def _f3(v: float) -> str:
    return f"{v:.3f}"


def markdown(ctx, rows, facets, table_rows, coherence, size) -> str:
    surfaces = [s for s in SURFACES if any(r["surface"] == s for r in rows)]
    at_res = [r for r in rows if r["resolution"] == _default_res(r["surface"])]

    def one(**kw):
        m = _sel(at_res, **kw)
        return m[0] if m else None

    def cell(s, f, t, b=DEFAULT_BOUND, rays=None):
        r = one(surface=s, footprint=f, threshold=t, radius_bound=b,
                rays=(DEFAULT_RAYS if f == "traced" else 0) if rays is None else rays)
        return r

    md = ["## Footprint: the circle against the thresholded Phong region", "",
          f"Truth: the `mask` AOV (per pixel N.H >= s_t, normalised interpolated N and H, N.L > 0). "
          f"Measured: the `highlight` AOV (the circle's coverage). Error: 1 - IoU of the pixels "
          f"with mask > 0.5 and with highlight > 0.5, {size} x {size}, orthographic camera from +z, "
          f"directional light ({', '.join(f'{c:g}' for c in LIGHT)}), circle texture, frame 0; on "
          "the analytic surfaces also the footprint's centre against the visible region's centroid "
          "on the tangent plane at the point (mask pixels lifted to the surface by the `Z` AOV, "
          "weighted by their patch's projected area), in mean edge lengths. Time: `glint bench`'s "
          f"median frame (no AOVs; {frames.BENCH_FRAMES[ctx.quick]} frames after "
          f"{frames.warmup_ms(ctx)} ms of warm-up, the same for every configuration) and its "
          "`projectors_and_walk` stage (points' frames, footprints, restriction walks: where a "
          "footprint's cost is), median over the repetitions. Surfaces: unit sphere, ellipsoid "
          "(1.3, 0.9, 0.7), torus (R = 1, r = 0.45), the paper's torus knot, CGAL's head "
          "(head.off, placed as scenes/table_head.json; its finer meshes are Loop subdivisions, "
          "studies/error_vs_time/loop_subdivision.py).", "",
          "The footprints: **eq. 8** (`\"footprint\": \"paper\"`, the default: the curvatures at "
          "the point, an ellipse centred there); the **second-order model** of N.H at the point "
          "(with H constant, as in every scene here, N.H = 1 - |S w|^2 / 2 to second order in the "
          "tangent offset w, S the shape operator: the ellipse |S w|^2 <= 2 (1 - s_t), eq. 8's "
          "axes with sqrt(2 (1 - s_t)) for sqrt(1 - s_t^2), measured as eq. 8 with `scale` "
          "sqrt((1 + s_t) / 2) on both curvatures; with a point light or a perspective eye its "
          "Hessian gains terms from H's derivatives, which no scene here has); the **traced** "
          "footprint (`\"footprint\": \"traced\"`, include/glint/highlight/traced_footprint.h: "
          "rays walked across the mesh to where the interpolated N.H falls to s_t, the ellipse of "
          "their region's moments, off-centre where the region is).", "",
          "![footprint: 1 - IoU against the projectors' time]({plots}/footprint-iou.svg)", "",
          "Each surface's settings and its front: "
          + ", ".join(f"[{s}]({{plots}}/footprint-{s}.svg)" for s in surfaces)
          + "; the traced footprint's rays: [footprint-rays.svg]({plots}/footprint-rays.svg); "
          "against the mesh resolution: [footprint-resolution.svg]({plots}/footprint-resolution.svg). "
          "Tables: [footprint.csv]({plots}/footprint.csv) (every configuration, with the traced "
          "rays' ends), [footprint-centre.csv]({plots}/footprint-centre.csv), "
          "[footprint-faceting.csv]({plots}/footprint-faceting.csv), "
          "[footprint-frames.csv]({plots}/footprint-frames.csv), "
          "[footprint-coherence.csv]({plots}/footprint-coherence.csv).", ""]
    thr = sorted({r["threshold"] for r in at_res if r["radius_bound"] == DEFAULT_BOUND})
    md.append("IoU over s_t (default resolution, `radius_bound` \"mesh\"; traced with "
              f"{DEFAULT_RAYS} rays), and the projectors stage at s_t 0.9:")
    md.append("")
    trs = []
    for s in surfaces:
        for f in FOOTPRINTS:
            row = [s, LABEL[f]]
            for t in thr:
                r = cell(s, f, t)
                row.append(_f3(r["iou"]) if r else "")
            r = cell(s, f, 0.9)
            row += [f"{r['projectors_ms']:.3f}" if r else "", f"{r['frame_ms']:.3f}" if r else ""]
            trs.append(row)
    md.append(common.md_table(["surface", "footprint"] + [f"s_t {t:g}" for t in thr]
                              + ["projectors ms (0.9)", "frame ms (0.9)"], trs))
    # The centre.
    trs = []
    for s in [s for s in surfaces if SURFACES[s][3]]:
        for t in thr:
            tr = cell(s, "traced", t)
            if tr and "centre_error_edges" in tr:
                trs.append([s, f"{t:g}", f"{tr['centroid_offset_edges']:.3f}",
                            f"{tr['centre_error_edges']:.3f}"])
    if trs:
        md.append("The centre (analytic surfaces; mean edge lengths): the visible region's centroid "
                  "on the tangent plane, its distance from the maximum point (where eq. 8 and the "
                  "second-order model centre their ellipse) and from the traced footprint's centre:")
        md.append("")
        md.append(common.md_table(["surface", "s_t", "centroid from the point (eq. 8's error)",
                                   "centroid from the traced centre"], trs))
    # The rays' ends.
    trs = []
    for s in surfaces:
        r = cell(s, "traced", 0.9)
        if r:
            trs.append([s, r["regions"], r["ends_threshold"], r["ends_boundary"], r["ends_silhouette"],
                        r["ends_radius_bound"], r["ends_stalled"], r["unfitted"]])
    md.append(f"How the traced rays ended (s_t 0.9, bound \"mesh\", {DEFAULT_RAYS} rays per "
              "projector; every end but the threshold keeps the extent where the walk stopped, "
              "and is counted in projectors.json):")
    md.append("")
    md.append(common.md_table(["surface", "projectors", "threshold", "boundary", "silhouette",
                               "radius bound", "stalled", "unfitted (draws nothing)"], trs))
    # Rays.
    trs = []
    for s in surfaces:
        row = [s]
        for k in RAYS:
            r = cell(s, "traced", 0.9, rays=k)
            row.append(f"{r['iou']:.3f} / {r['projectors_ms']:.3f}" if r else "")
        trs.append(row)
    md.append("The traced footprint's rays (s_t 0.9, bound \"mesh\"): IoU / projectors ms:")
    md.append("")
    md.append(common.md_table(["surface"] + [f"{k} rays" for k in RAYS], trs))
    # radius_bound.
    md.append("IoU at s_t = 0.9 (default resolution) for each `radius_bound`, and the frame:")
    md.append("")
    trs = []
    for s in surfaces:
        for f in ("paper", "traced"):
            for b in BOUNDS:
                r = cell(s, f, 0.9, b)
                if r:
                    trs.append([s, r["faces"], LABEL[f], b, r["mask_px"], r["circle_px"], _f3(r["iou"]),
                                f"{r['frame_ms']:.3f} ({r['frame_ms_min']:.3f}-{r['frame_ms_max']:.3f})"])
    md.append(common.md_table(["surface", "faces", "footprint", "radius_bound", "mask px",
                               "circle px", "IoU", "frame ms (min-max)"], trs))
    md += _faceting_md(facets)
    md += _frames_md(table_rows)
    md += _coherence_md(coherence)
    md += _goals_md(ctx, rows, facets, table_rows, coherence, surfaces, cell, thr)
    md += _choice_md(surfaces, cell, thr)
    md += _defaults_md(rows, surfaces, cell)
    return "\n".join(md) + "\n"


def _faceting_md(facets) -> list[str]:
    if not facets:
        return []
    md = ["### The faceting bound: the knot and the head", "",
          "On a coarse mesh the thresholded region is that of the interpolated normals of flat "
          "triangles, not of the smooth surface the mesh stands for. Measured against a finer mesh "
          "of the same surface (the knot at the finest tessellation; the head subdivided twice by "
          "Loop's scheme), at the same camera: the coarse mask's IoU against the fine mask (a "
          "footprint that matched the smooth surface's region exactly would score about this "
          "against the coarse mask); the best one ellipse per mask region can do against the coarse "
          "mask (the regions' moment ellipses on the screen, then polished by Nelder-Mead on the "
          "IoU itself: what any one-ellipse-per-region footprint can reach, whichever way it is "
          "computed); the same over the regions the traced highlight touches, each region it does "
          "not touch counted whole in the union (what a footprint with one ellipse per projector "
          "can reach: the bound the traced footprint is measured against); the mask pixels in "
          "those regions (no maximum specular point: no projector, no footprint covers them); "
          "and what the footprints reach on the coarse and on the fine mesh.", ""]
    trs = [[f["surface"], f"{f['threshold']:g}", f"{f['coarse_faces']:,}", f"{f['fine_faces']:,}",
            _f3(f["mask_iou_coarse_fine"]), f"{_f3(f['ellipse_bound_moments'])} / "
            f"{_f3(f['ellipse_bound_polished'])}", f"{_f3(f['projector_bound_moments'])} / "
            f"{_f3(f['projector_bound_polished'])}", f"{f['uncovered_px']} of {f['mask_px']}",
            _f3(f["paper_iou_coarse"]), _f3(f["traced_iou_coarse"]), _f3(f["traced_iou_fine"])]
           for f in facets]
    md.append(common.md_table(["surface", "s_t", "faces", "finer mesh's faces",
                               "coarse mask against fine mask", "best ellipses (moments / polished)",
                               "best ellipses, regions with a projector (moments / polished)",
                               "mask px with no projector", "eq. 8 IoU", "traced IoU",
                               "traced IoU, finer mesh"], trs))
    return md


def _frames_md(table_rows) -> list[str]:
    if not table_rows:
        return []
    md = ["### Frame time of the table scenes: traced against eq. 8", "",
          "The timing table's scenes (docs/highlights.md) as they are (`\"footprint\": \"paper\"`) "
          "and with `\"footprint\": \"traced\"`, timed in alternation (paper, traced, paper, ...), "
          f"at {table_rows[0]['size']}; the paired ratio is the median over the repetitions of "
          "traced / paper, each pair timed back to back; the stage's share is the traced "
          "projectors stage's extra time over the paper's, as a share of the paper's frame (the "
          "footprint's own cost, which the machine's load scatters less than whole frames):", ""]
    trs = []
    names = []
    for r in table_rows:
        if r["scene"] not in names:
            names.append(r["scene"])
    for n in names:
        a = [r for r in table_rows if r["scene"] == n and r["footprint"] == "paper"][0]
        b = [r for r in table_rows if r["scene"] == n and r["footprint"] == "traced"][0]
        trs.append([n, f"{a['regions']:g}", f"{a['frame_ms']:.3f}", f"{b['frame_ms']:.3f}",
                    f"{b['paired_ratio']:.3f}", f"{a['projectors_ms']:.3f}", f"{b['projectors_ms']:.3f}",
                    f"{100 * b['stage_share']:.1f} %",
                    f"{100 * (b['paired_ratio'] - 1 - b['stage_share']):+.1f} %",
                    f"{a['highlight_fragments']:,.0f} / {b['highlight_fragments']:,.0f}",
                    f"{a['painted_px']:,} / {b['painted_px']:,}"])
    md.append(common.md_table(["scene", "regions", "paper frame ms", "traced frame ms",
                               "paired ratio", "paper projectors ms", "traced projectors ms",
                               "stage's share", "the rest", "highlight fragments (paper / traced)",
                               "painted px (paper / traced)"], trs))
    md.append("The highlight fragments are counts, not times: where they differ the two "
              "footprints paint different areas (the traced one the region's, up to the radius "
              "bound r where eq. 8 stops at sqrt(1 - s_t^2) r), and the highlight pass's cost "
              "differs with them. The painted pixels are those the highlight passes cover (the "
              "`highlight` AOV above zero, one render at the same size). The rest is the paired "
              "ratio less 1 and the stage's share: what the frame's other stages add, mostly the "
              "highlight pass drawing the larger region (and the machine's noise: it can be "
              "negative). The goal (at most 10 % above) needs the stage's share and the rest "
              "together within 10 %.")
    md.append("")
    return md


def _coherence_md(coherence) -> list[str]:
    if not coherence:
        return []
    md = ["### Coherence of the rotating knot (fig. 8)", "",
          f"`glint coherence scenes/fig8_knot_rotating.json --frames {coherence[0]['frames']} --gate G`, "
          "the scene as it is and with `\"footprint\": \"traced\"` (two lights, s_t 0.96). The points, "
          "and so the projectors' existence and their frames, do not depend on the footprint, and "
          "the tracker matches projectors within G of eq. 8's half-sizes whatever the footprint "
          "(highlight/tracking.h): the events are counted on one ruler. What the footprint does "
          "move is the drawn box: the rotation of `up` on the screen at the box's centre, and its "
          "jumps between frames for the projectors the tracker continues: the larger half-size "
          "change (larger / smaller - 1), the centre's move and its move relative to the maximum "
          "point (the offset), in the previous box's half-sizes; median / max over every "
          "continued step with both boxes drawn. A traced box whose rays find no region draws "
          "nothing (traced_footprint.h): a step that starts or stops drawing, or draws in "
          "neither frame, has no size change and is counted apart.", ""]
    trs = [[LABEL[c["footprint"]], f"{c['gate']:g}", f"{c['projectors_mean']:.2f}", c["tracks"],
            c["frames_with_events"], c["appeared"], c["vanished"], c["split"], c["merged"],
            f"{c['max_rotation_deg']:.2f}", c["steps"], c["drawn_steps"],
            f"{c['starts_drawing']} / {c['stops_drawing']}", c["draws_neither"]]
           + [f"{c[m + '_median']:.3f} / {c[m + '_max']:.3f}" for m in JUMPS] for c in coherence]
    md.append(common.md_table(["footprint", "gate", "projectors per frame", "tracks",
                               "frames with events", "appeared", "vanished", "split", "merged",
                               "largest rotation per frame (deg)", "continued steps",
                               "both drawn", "starts / stops drawing", "neither drawn",
                               "half-size change",
                               "centre move (half-sizes)", "offset move (half-sizes)"], trs))
    return md


def _bound_note(s, facets, goal_t) -> str:
    """The faceting bounds beside a faceted surface's goal line."""
    f = {x["threshold"]: x for x in facets if x["surface"] == s}
    if not all(t in f for t in goal_t):
        return ""
    above = [t for t in goal_t if f[t]["projector_bound_polished"] < GOAL_IOU[s]]
    return ("; the best one ellipse per projector reaches "
            + ", ".join(_f3(f[t]["projector_bound_polished"]) for t in goal_t)
            + ", one per region with or without a projector "
            + ", ".join(_f3(f[t]["ellipse_bound_polished"]) for t in goal_t)
            + (f": {GOAL_IOU[s]:g} is out of reach of any one-ellipse-per-projector footprint at "
               "s_t " + ", ".join(f"{t:g}" for t in above) if above else ""))


def _goals_md(ctx, rows, facets, table_rows, coherence, surfaces, cell, thr) -> list[str]:
    md = ["### The issue's goals (issue 28), measured", ""]
    goal_t = [t for t in GOAL_THRESHOLDS if t in thr]
    for s in surfaces:
        vals = [cell(s, "traced", t) for t in goal_t]
        vals = [v for v in vals if v]
        if not vals:
            continue
        lo = min(v["iou"] for v in vals)
        met = lo >= GOAL_IOU[s]
        md.append(f"- IoU on the {s} at least {GOAL_IOU[s]:g} for s_t "
                  f"{', '.join(f'{t:g}' for t in goal_t)}: **{'met' if met else 'not met'}** "
                  f"(traced: {', '.join(_f3(v['iou']) for v in vals)}; eq. 8: "
                  + ", ".join(_f3(cell(s, 'paper', t)['iou']) for t in goal_t if cell(s, 'paper', t))
                  + ")" + _bound_note(s, facets, goal_t))
    errs = [cell(s, "traced", t).get("centre_error_edges") for s in surfaces if SURFACES[s][3]
            for t in goal_t if cell(s, "traced", t)]
    errs = [e for e in errs if e is not None]
    if errs:
        md.append(f"- The traced centre within {GOAL_CENTRE_EDGES:g} mean edges of the region's "
                  f"centroid on the analytic surfaces: **{'met' if max(errs) <= GOAL_CENTRE_EDGES else 'not met'}** "
                  f"(largest {max(errs):.3f} edges, s_t {', '.join(f'{t:g}' for t in goal_t)})")
    if table_rows:
        ratios = [r for r in table_rows if r["footprint"] == "traced"]
        worst = max(ratios, key=lambda r: r["paired_ratio"])
        md.append(f"- The table scenes' frame with the traced footprint at most "
                  f"{(GOAL_FRAME_RATIO - 1) * 100:.0f} % above eq. 8's: "
                  f"**{'met' if worst['paired_ratio'] <= GOAL_FRAME_RATIO else 'not met'}** "
                  "(paired ratios " + ", ".join(f"{r['scene']} {r['paired_ratio']:.3f}" for r in ratios)
                  + "; the projectors stage's extra time "
                  + ", ".join(f"{100 * r['stage_share']:.1f} %" for r in ratios) + " of the frame, "
                  "the rest " + ", ".join(f"{100 * (r['paired_ratio'] - 1 - r['stage_share']):+.1f} %"
                                          for r in ratios)
                  + "; painted px traced / paper "
                  + ", ".join(f"{r['painted_px'] / max(1, p['painted_px']):.2f}"
                              for r, p in zip(ratios, [q for q in table_rows if q["footprint"] == "paper"]))
                  + ")")
    if len(coherence) == 2:
        p, t = coherence
        kinds = ("appeared", "vanished", "split", "merged")
        events_ok = all(t[k] - p[k] <= 0 for k in kinds)
        rot_ok = t["max_rotation_deg"] <= p["max_rotation_deg"]
        larger = [m for m in JUMPS[:2] if t[m + "_median"] > p[m + "_median"]]
        NAMES = {"half_size_change": "size", "centre_move_half_sizes": "centre"}
        md.append(f"- Fig. 8's coherence no worse with traced: events "
                  f"**{'met' if events_ok else 'not met'}** (traced minus paper: "
                  + ", ".join(f"{k} {t[k] - p[k]:+d}" for k in kinds)
                  + ", the gate in eq. 8's half-sizes for both); rotation per frame "
                  f"**{'met' if rot_ok else 'not met'}** (largest {t['max_rotation_deg']:.2f} "
                  f"against {p['max_rotation_deg']:.2f} degrees). The drawn box's jumps, which the "
                  "gate does not see: half-size change median "
                  f"{t['half_size_change_median']:.3f} against {p['half_size_change_median']:.3f} "
                  f"(max {t['half_size_change_max']:.3f} against {p['half_size_change_max']:.3f}), "
                  f"centre move {t['centre_move_half_sizes_median']:.3f} against "
                  f"{p['centre_move_half_sizes_median']:.3f} half-sizes (max "
                  f"{t['centre_move_half_sizes_max']:.3f} against {p['centre_move_half_sizes_max']:.3f})"
                  + (f": traced's {' and '.join(NAMES[m] for m in larger)} jump more"
                     if larger else ": traced's jump no more")
                  + f", over the steps with both boxes drawn ({t['drawn_steps']} of traced's "
                  f"{t['steps']}; {t['starts_drawing']} start and {t['stops_drawing']} stop "
                  f"drawing, {t['draws_neither']} draw in neither frame)"
                  + " (`python3 studies/error_vs_time/coherence_events.py`; docs/highlights.md)")
    md.append("")
    return md


def _choice_md(surfaces, cell, thr) -> list[str]:
    md = ["### The choice: the walk, not the second-order model", ""]
    parts = []
    for s in surfaces:
        p, q, t = cell(s, "paper", 0.9), cell(s, "second_order", 0.9), cell(s, "traced", 0.9)
        if p and q and t:
            parts.append(f"{s} {_f3(p['iou'])} / {_f3(q['iou'])} / {_f3(t['iou'])}")
    md.append("IoU at s_t 0.9, eq. 8 / second-order model / traced: " + "; ".join(parts) + ". "
              "The second-order model is eq. 8 up to a constant: both take the region's shape from "
              "the curvature at the maximum point alone, centred there, so neither can follow a "
              "region whose curvature changes across it (the ellipsoid: larger and off-centre on "
              "its flatter side; the knot: curvature estimates that do not describe the faceted "
              "normals' region). The walk measures the region on the same interpolated normals the "
              "mask thresholds, so its size and centre follow the region, at the cost of walking "
              "the mesh once per ray and projector (the projectors column). What else was tried "
              "and not kept is in docs/highlights.md (\"The traced footprint\").")
    md.append("")
    return md


def _defaults_md(rows, surfaces, cell) -> list[str]:
    md = ["### The defaults", ""]
    md.append("**`footprint`** stays `\"paper\"` (eq. 8): the issue keeps the paper's footprint "
              "the default, so that ports that follow the paper literally stay checkable; the "
              "traced footprint is a scene's choice.")
    md.append("")
    lines = []
    for s in surfaces:
        pts = [cell(s, "traced", 0.9, rays=k) for k in RAYS]
        pts = [r for r in pts if r]
        d = [r for r in pts if r["rays"] == DEFAULT_RAYS]
        if not d or len(pts) < 2:
            continue
        on, better = _verdict(pts, d[0], "projectors_ms")
        lines.append(f"{s} " + ("on the front" if on else "not on the front ("
                                + ", ".join(f"{r['rays']} rays: IoU {r['iou']:.3f} in "
                                            f"{r['projectors_ms']:.3f} ms" for r in better) + ")"))
    if lines:
        md.append(f"**`footprint_rays`** {DEFAULT_RAYS} (IoU against the projectors stage's time, "
                  "s_t 0.9): " + "; ".join(lines) + ".")
        loss = []
        for s in surfaces:
            a, b = cell(s, "traced", 0.9, rays=DEFAULT_RAYS), cell(s, "traced", 0.9, rays=DEFAULT_RAYS // 2)
            if a and b:
                loss.append((a["iou"] - b["iou"], s))
        if loss:
            worst = max(loss)
            md.append(f"It stays {DEFAULT_RAYS}: {DEFAULT_RAYS // 2} rays save part of the walks' time "
                      f"but lose up to {worst[0]:.3f} IoU (the {worst[1]}), where the region is least "
                      "like an ellipse; where they are as good, the regions are nearly ellipses and "
                      "the two counts differ by the walks' time alone.")
        md.append("")
    # radius_bound (eq. 8's, the default footprint).
    off, lines = [], []
    for s in surfaces:
        pts = [cell(s, "paper", DEFAULT_THRESHOLD, b) for b in BOUNDS]
        pts = [r for r in pts if r]
        d = [r for r in pts if r["radius_bound"] == DEFAULT_BOUND]
        if not d:
            continue
        on, better = _verdict(pts, d[0])
        if on:
            lines.append(f"- {s}: `\"mesh\"` is on the front (IoU {d[0]['iou']:.3f}; no setting is "
                         "more accurate and no slower)")
        else:
            off.append(s)
            lines.append(f"- {s}: `\"mesh\"` is not on the front: "
                         + ", ".join(f"`{r['radius_bound']}` (IoU {r['iou']:.3f}, "
                                     f"{r['frame_ms']:.3f} ms)" for r in better)
                         + f" against IoU {d[0]['iou']:.3f}, {d[0]['frame_ms']:.3f} ms")
    md.append("**`radius_bound`** (eq. 8, s_t = 0.9, default tessellation), each surface:")
    md.append("")
    md += lines
    md.append("")
    if not off:
        md.append("The default `\"mesh\"` stays: on every surface no other bound is both more "
                  "accurate and no slower.")
    elif len(off) < len(surfaces):
        md.append(f"The default `\"mesh\"` stays: it is beaten on {', '.join(off)} only, and a "
                  "default serves every mesh; a number is in scene units, so it does not follow the "
                  "mesh's size as `\"mesh\"` does. (The frames differ only by the highlight pass's "
                  "few fragments, so the medians differ mostly by noise: see the CSV's min-max.)")
    else:
        md.append("**`\"mesh\"` is beaten on every surface**: the setting that beats it should "
                  "become the default (not changed by this run; the lead decides on the idle "
                  "machine's numbers).")
    md.append("")
    lines = []
    for s in surfaces:
        pts = [cell(s, "paper", t) for t in THRESHOLDS]
        pts = [r for r in pts if r]
        d = [r for r in pts if r["threshold"] == DEFAULT_THRESHOLD]
        if not d or len(pts) < 2:
            continue
        on, better = _verdict(pts, d[0])
        lines.append(f"{s} " + ("on the front" if on else "not on the front ("
                                + ", ".join(f"s_t {r['threshold']:g}: IoU {r['iou']:.3f}"
                                            for r in better) + ")"))
    if lines:
        md.append("**`threshold`** s_t = 0.9 (eq. 8, `radius_bound` \"mesh\"): " + "; ".join(lines)
                  + ". s_t is not an accuracy knob: it picks the highlight's size (the truth itself, "
                  "the region N.H >= s_t, changes with it), so a setting with a higher IoU draws a "
                  "different picture, not the same picture better. The default 0.9 stays.")
        md.append("")
    md.append("**Mesh resolution** is the scene's, not a renderer default; "
              "[footprint-resolution.svg]({plots}/footprint-resolution.svg) shows what a finer mesh "
              "buys (IoU) and costs (frame).")
    return md
