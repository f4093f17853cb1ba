"""studies/error_vs_time/work.py -- part 5 of the error-against-time study: frame time against work.

No error here: what a frame costs as its work grows, each time `glint bench`'s median frame
(frames.py), `ctx.reps` processes interleaved:
- faces: the timing table's knot (scenes/table_knot.json) and sphere (scenes/table_sphere.json)
  at five tessellations each, 512 x 512;
- covered pixels: the knot, the sphere and the mannequin at 256^2 .. 2048^2 (the x axis is
  the base pass's shaded fragments, bench's `counts.base_fragments_shaded`: at one sample per
  pixel, the pixels the mesh covers after the depth test's early rejections);
- highlight regions: the paper's Table 1 rows (scenes/table_*.json, 512 x 512) beside the
  paper's figures, and the knot lit by one to four lights.
"""
from __future__ import annotations

import json
import os

import common
import frames

# The paper's Table 1 (Lee & Choi 2006; docs/method.md §8): DirectX 9.0c, GeForce 7800,
# AMD Athlon XP 3200+, resolution not given. Ours: (scene, paper model, paper faces,
# paper regions, paper FPS).
TABLE1 = [
    ("table_sphere", "sphere", None, 1, 2164),
    ("table_knot6", "knot", 2880, 6, 808),
    ("table_knot", "knot", 2880, 7, 750),
    ("table_head", "angel", 2232, 19, 418),
    ("table_head2", "angel", 2232, 29, 289),
    ("table_mannequin", "\"Carlos\"", 23829, 9, 147),
]
KNOT_RES = [(30, 12), (60, 24), (90, 36), (120, 48), (240, 96)]
SPHERE_RES = [(24, 12), (48, 24), (64, 32), (128, 64), (256, 128)]
LIGHTS = [[1, 1, 1], [-1, 0.5, 1], [0.3, -1, 1], [-0.8, -0.7, 0.9]]


def _load(ctx, name: str) -> dict:
    s = json.load(open(os.path.join(ctx.root, "scenes", name + ".json")))
    s.pop("comment", None)
    return s


def grid(quick: bool):
    """Three lists of configurations: faces (mesh, u, v), pixels (scene, side), table and
    lights (scene, lights)."""
    if quick:
        return ([("knot", 30, 12), ("knot", 60, 24), ("sphere", 24, 12), ("sphere", 64, 32)],
                [("table_knot", 128), ("table_knot", 256)],
                [("table_knot6", 1), ("table_knot", 1), ("table_knot", 2)])
    faces = [("knot", u, v) for u, v in KNOT_RES] + [("sphere", u, v) for u, v in SPHERE_RES]
    pixels = [(s, n) for s in ("table_sphere", "table_knot", "table_mannequin")
              for n in (256, 512, 1024, 2048)]
    regions = [(t[0], 1) for t in TABLE1] + [("table_knot", k) for k in (2, 3, 4)]
    return faces, pixels, regions


def run(ctx: common.Context) -> common.Part:
    faces, pixels, regions = grid(ctx.quick)
    table_size = 128 if ctx.quick else 512
    configs = []   # (kind, key, scene path, size)
    for m, u, v in faces:
        s = _load(ctx, "table_knot" if m == "knot" else "table_sphere")
        s["mesh"]["resolution_u"], s["mesh"]["resolution_v"] = u, v
        p = frames.write_scene(ctx, f"work-faces-{m}-{u}x{v}", s)
        configs.append(("faces", (m, f"{u}x{v}"), p, (table_size, table_size)))
    for name, n in pixels:
        p = frames.write_scene(ctx, f"work-{name}", _load(ctx, name))
        configs.append(("pixels", (name, n), p, (n, n)))
    for name, k in regions:
        s = _load(ctx, name)
        if k > 1:
            s["lights"] = [{"type": "directional", "direction": d} for d in LIGHTS[:k]]
        p = frames.write_scene(ctx, f"work-{name}-{k}", s)
        configs.append(("regions", (name, k), p, (table_size, table_size)))
    # A frame that two tables hold (the knot's and the sphere's table tessellation at the
    # table size, the table scenes at 512^2) is timed once and reported in both.
    unique: dict[tuple, int] = {}
    for _, _, p, size in configs:
        unique.setdefault((open(p).read(), size), len(unique))
    paths = [None] * len(unique)
    for _, _, p, size in configs:
        paths[unique[(open(p).read(), size)]] = (p, size)
    measured = frames.bench_configs(ctx, paths, absolute=True)
    times = [measured[unique[(open(p).read(), size)]] for _, _, p, size in configs]

    cols_t = ["frame_ms", "frame_ms_min", "frame_ms_max"]
    t_faces = common.Table("work-faces", ["mesh", "resolution", "faces", "regions",
                                          "covered_px"] + cols_t, ["mesh", "resolution"],
                           [(m, f"{u}x{v}") for m, u, v in faces])
    t_pixels = common.Table("work-pixels", ["scene", "side", "faces", "regions", "covered_px"]
                            + cols_t, ["scene", "side"], [(s, n) for s, n in pixels])
    t_regions = common.Table("work-regions", ["scene", "lights", "faces", "regions", "covered_px",
                                              "highlight_px", "fps"] + cols_t,
                             ["scene", "lights"], [(s, k) for s, k in regions])
    rows = {"faces": [], "pixels": [], "regions": []}
    for (kind, key, _, size), tm in zip(configs, times):
        j = tm["last"]
        common_cols = dict(faces=int(j["triangles"]), regions=float(j["highlight_regions"]),
                           covered_px=float(j["counts"]["base_fragments_shaded"]),
                           frame_ms=tm["median"], frame_ms_min=tm["min"], frame_ms_max=tm["max"])
        if kind == "faces":
            r = dict(mesh=key[0], resolution=key[1], **common_cols)
            t_faces.add(**r)
        elif kind == "pixels":
            r = dict(scene=key[0], side=key[1], **common_cols)
            t_pixels.add(**r)
        else:
            r = dict(scene=key[0], lights=key[1],
                     highlight_px=float(j["counts"]["highlight_fragments_shaded"]),
                     fps=1000.0 / tm["median"], **common_cols)
            t_regions.add(**r)
        rows[kind].append(r)
    return common.Part("work", markdown(ctx, rows, table_size), [t_faces, t_pixels, t_regions],
                       plots(rows))


def plots(rows):
    ser = []
    for m in ("knot", "sphere"):
        pts = [r for r in rows["faces"] if r["mesh"] == m]
        ser.append(common.Series(m, [(r["faces"], r["frame_ms"]) for r in pts],
                                 names=[r["resolution"] for r in pts]))
    out = [common.Plot("work-faces", "Frame time against face count", "faces", "frame time (ms)",
                       ser, front=False)]
    ser = []
    for s in dict.fromkeys(r["scene"] for r in rows["pixels"]):
        pts = [r for r in rows["pixels"] if r["scene"] == s]
        ser.append(common.Series(s.replace("table_", ""), [(r["covered_px"], r["frame_ms"]) for r in pts],
                                 names=[f"{r['side']}^2" for r in pts]))
    out.append(common.Plot("work-pixels", "Frame time against covered pixels",
                           "covered pixels (base pass fragments)", "frame time (ms)", ser, front=False))
    pts = rows["regions"]
    ours = common.Series("glint (this machine)",
                         [(max(r["regions"], 0.1), r["frame_ms"]) for r in pts],
                         names=[f"{r['scene'].replace('table_', '')}" + (f" x{r['lights']}" if r["lights"] > 1 else "")
                                for r in pts])
    paper = common.Series("paper (GeForce 7800)", [(float(t[3]), 1000.0 / t[4]) for t in TABLE1],
                          kind="paper", names=[t[1] for t in TABLE1])
    out.append(common.Plot("work-regions", "Frame time against highlight regions",
                           "highlight regions", "frame time (ms)", [ours, paper], front=False))
    return out


def _fit_slope(pts):
    """Least-squares slope of log(time) against log(work): the exponent of the growth."""
    import math
    xs = [math.log(x) for x, _ in pts]
    ys = [math.log(y) for _, y in pts]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


def markdown(ctx, rows, table_size) -> str:
    md = ["## Frame time against work",
          "",
          "Time only (no error): `glint bench`'s median frame "
          f"({frames.BENCH_FRAMES[ctx.quick]} frames after an untimed warm-up of "
          f"{frames.warmup_ms(ctx, True)} ms"
          + (", bench's own" if frames.warmup_ms(ctx, True) == frames.BENCH_WARMUP_MS_ABSOLUTE else "")
          + "), the median over the repetitions "
          "(min-max in the CSV files). Log-log plots, no front (there is no knob to choose here).",
          "",
          "![frame time against faces]({plots}/work-faces.svg)",
          "![frame time against covered pixels]({plots}/work-pixels.svg)",
          "",
          "Regions: [work-regions.svg]({plots}/work-regions.svg).",
          ""]
    # Slopes.
    lines = []
    for m in ("knot", "sphere"):
        pts = [(r["faces"], r["frame_ms"]) for r in rows["faces"] if r["mesh"] == m]
        if len(pts) > 1:
            lines.append(f"{m} {pts[0][0]:,}-{pts[-1][0]:,} faces: time ~ faces^{_fit_slope(pts):.2f}")
    for s in dict.fromkeys(r["scene"] for r in rows["pixels"]):
        pts = [(r["covered_px"], r["frame_ms"]) for r in rows["pixels"] if r["scene"] == s]
        if len(pts) > 1:
            lines.append(f"{s.replace('table_', '')} {pts[0][0]:,.0f}-{pts[-1][0]:,.0f} covered pixels: "
                         f"time ~ pixels^{_fit_slope(pts):.2f}")
    md.append("Growth (least-squares slope of log time against log work): " + "; ".join(lines) + ".")
    md.append("")
    trs = [[r["mesh"], r["resolution"], f"{r['faces']:,}", f"{r['regions']:g}",
            f"{r['frame_ms']:.3f} ({r['frame_ms_min']:.3f}-{r['frame_ms_max']:.3f})"]
           for r in rows["faces"]]
    md.append(f"Faces ({table_size} x {table_size}):")
    md.append("")
    md.append(common.md_table(["mesh", "tessellation", "faces", "regions", "frame ms (min-max)"], trs))
    trs = [[r["scene"].replace("table_", ""), f"{r['side']}^2", f"{r['covered_px']:,.0f}",
            f"{r['frame_ms']:.3f} ({r['frame_ms_min']:.3f}-{r['frame_ms_max']:.3f})"]
           for r in rows["pixels"]]
    md.append("Covered pixels:")
    md.append("")
    md.append(common.md_table(["scene", "size", "covered px", "frame ms (min-max)"], trs))
    md.append(f"### The paper's Table 1 beside ours ({table_size} x {table_size})")
    md.append("")
    md.append("The paper: DirectX 9.0c on an NVIDIA GeForce 7800 with an AMD Athlon XP 3200+, "
              "resolution not given (docs/method.md §8). Ours: this machine's CPU (above), "
              f"{ctx.threads} threads, {table_size} x {table_size}; regions are the frame's "
              "projectors. Our stand-ins: the head (CGAL's head.off) for the angel, the mannequin "
              "(mannequin-devil.off) for \"Carlos\".")
    md.append("")
    paper = {t[0]: t for t in TABLE1}
    trs = []
    for r in rows["regions"]:
        if r["lights"] != 1 or r["scene"] not in paper:
            continue
        _, pm, pf, pr, pfps = paper[r["scene"]]
        trs.append([r["scene"].replace("table_", ""), f"{r['faces']:,}", f"{r['regions']:g}",
                    f"{r['frame_ms']:.3f} ({r['frame_ms_min']:.3f}-{r['frame_ms_max']:.3f})",
                    f"{r['fps']:.0f}", pm, "—" if pf is None else f"{pf:,}", pr, pfps,
                    f"{r['fps'] / pfps:.2f}"])
    md.append(common.md_table(["ours", "faces", "regions", "frame ms (min-max)", "FPS",
                               "paper", "faces", "regions", "FPS", "ours / paper"], trs))
    trs = [[r["scene"].replace("table_", ""), r["lights"], f"{r['regions']:g}",
            f"{r['highlight_px']:,.0f}", f"{r['frame_ms']:.3f} ({r['frame_ms_min']:.3f}-{r['frame_ms_max']:.3f})",
            f"{r['fps']:.0f}"]
           for r in rows["regions"] if r["scene"] == "table_knot"]
    md.append("The knot with more lights (more regions, the same faces and pixels):")
    md.append("")
    md.append(common.md_table(["scene", "lights", "regions", "highlight fragments",
                               "frame ms (min-max)", "FPS"], trs))
    pts = [(r["regions"], r["frame_ms"]) for r in rows["regions"] if r["scene"] == "table_knot"]
    if len(pts) > 1 and pts[-1][0] > pts[0][0]:
        per = (pts[-1][1] - pts[0][1]) / (pts[-1][0] - pts[0][0])
        md.append(f"On the knot each further region costs about {per * 1000:.0f} us of frame "
                  f"({pts[0][0]:g} to {pts[-1][0]:g} regions); the paper found the frame rate "
                  "depended on the regions more than on the faces.")
    return "\n".join(md) + "\n"
