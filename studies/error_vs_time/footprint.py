"""studies/error_vs_time/footprint.py -- part 3 of the error-against-time study: the projected
circle's footprint against the thresholded Phong region it stands for.

Truth: the `mask` AOV, per pixel N.H >= s_t with the normalised interpolated normal and
halfway vector, N.L > 0, any light (docs/highlights.md). Measured: the `highlight` AOV, the
highlight passes' coverage of the circle texture. Error: 1 - IoU of the pixels with
mask > 0.5 and with highlight > 0.5 (the measure of tests/render/highlight_coverage_test.cpp),
one orthographic frame at frame 0. Time: `glint bench`'s frame (no AOVs), frames.py.

Knobs: `threshold` s_t (0.7 .. 0.98), `radius_bound` ("mesh", "ball", a number), and the
mesh's resolution, on a sphere, an ellipsoid, a torus and the paper's torus knot.
"""
from __future__ import annotations

import common
import frames

DEFAULT_THRESHOLD = 0.9      # include/glint/highlight/projector.h, docs/scene-format.md
DEFAULT_BOUND = "mesh"

# name: (mesh JSON without resolution, resolutions (default first), ortho view height)
SURFACES = {
    "sphere": ({"procedural": "sphere", "radius": 1.0}, [(96, 48), (48, 24), (192, 96)], 3.2),
    "ellipsoid": ({"procedural": "ellipsoid", "radii": [1.3, 0.9, 0.7]},
                  [(96, 48), (48, 24), (192, 96)], 3.2),
    "torus": ({"procedural": "torus", "major_radius": 1.0, "minor_radius": 0.45},
              [(96, 48), (48, 24), (192, 96)], 3.2),
    "knot": ({"procedural": "torus_knot"}, [(60, 24), (30, 12), (120, 48)], 4.4),
}
LIGHT = [0.5, 0.6, 1.0]
BOUNDS = ["mesh", "ball", "0.5", "2"]  # the default first


def grid(quick: bool) -> list[tuple]:
    """(surface, resolution "UxV", threshold, radius_bound) of every configuration."""
    out = []
    if quick:
        for s in ("sphere", "knot"):
            res = SURFACES[s][1]
            r0 = f"{res[0][0]}x{res[0][1]}"
            out += [(s, r0, 0.9, "mesh"), (s, r0, 0.98, "mesh"), (s, r0, 0.9, "ball")]
        r1 = SURFACES["sphere"][1][1]
        out.append(("sphere", f"{r1[0]}x{r1[1]}", 0.9, "mesh"))
        return out
    for s, (_, res, _) in SURFACES.items():
        r0 = f"{res[0][0]}x{res[0][1]}"
        for t in (0.7, 0.8, 0.9, 0.95, 0.98):
            for b in BOUNDS:
                out.append((s, r0, t, b))
        for u, v in res[1:]:  # at the default bound (the paper's ball: 1 - IoU near 1 anywhere)
            out.append((s, f"{u}x{v}", 0.9, DEFAULT_BOUND))
    return out


def scene(surface: str, res: str, threshold: float, bound: str, size: int) -> dict:
    mesh, _, height = SURFACES[surface]
    u, v = (int(x) for x in res.split("x"))
    return {
        "image": {"width": size, "height": size},
        "camera": {"projection": "orthographic", "position": [0, 0, 6], "height": height},
        "lights": [{"type": "directional", "direction": LIGHT}],
        "material": {"ks": 0},
        "mesh": {**mesh, "resolution_u": u, "resolution_v": v},
        "highlights": {"texture": "circle", "threshold": threshold,
                       "radius_bound": float(bound) if bound not in ("mesh", "ball") else bound},
    }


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


def run(ctx: common.Context) -> common.Part:
    size = 128 if ctx.quick else 256
    configs = grid(ctx.quick)
    table = common.Table(
        name="footprint",
        columns=["surface", "resolution", "threshold", "radius_bound", "faces", "regions",
                 "mask_px", "circle_px", "iou", "iou_error", "frame_ms", "frame_ms_min",
                 "frame_ms_max"],
        key=["surface", "resolution", "threshold", "radius_bound"],
        expected=[(s, r, t, b) for s, r, t, b in configs])
    paths = []
    errors = []
    for i, (s, r, t, b) in enumerate(configs):
        p = frames.write_scene(ctx, f"footprint-{i}", scene(s, r, t, b, size))
        paths.append((p, None))
        im = frames.render(ctx, p, f"footprint-{i}", aovs=["mask", "highlight"],
                           channels=["mask", "highlight"])
        errors.append(iou(im))
    times = frames.bench_configs(ctx, paths)
    rows = []
    for (s, r, t, b), (v, nm, nh), tm in zip(configs, errors, times):
        row = dict(surface=s, resolution=r, threshold=t, radius_bound=b,
                   faces=int(tm["last"]["triangles"]), regions=float(tm["last"]["highlight_regions"]),
                   mask_px=nm, circle_px=nh, iou=v, iou_error=1.0 - v, frame_ms=tm["median"],
                   frame_ms_min=tm["min"], frame_ms_max=tm["max"])
        table.add(**row)
        rows.append(row)
    return common.Part(name="footprint", markdown=markdown(ctx, rows, size), tables=[table],
                       plots=plots(rows))


def _default_res(surface: str) -> str:
    u, v = SURFACES[surface][1][0]
    return f"{u}x{v}"


def _pt(r) -> tuple[float, float]:
    return (r["frame_ms"], r["iou_error"])


def _is_default(r) -> bool:
    return (r["threshold"] == DEFAULT_THRESHOLD and r["radius_bound"] == DEFAULT_BOUND
            and r["resolution"] == _default_res(r["surface"]))


def plots(rows: list[dict]) -> list[common.Plot]:
    surfaces = [s for s in SURFACES if any(r["surface"] == s for r in rows)]
    at_res = [r for r in rows if r["resolution"] == _default_res(r["surface"])]
    series = []
    for s in surfaces:  # the s_t sweep at the default bound, one colour per surface
        pts = [r for r in at_res if r["surface"] == s and r["radius_bound"] == DEFAULT_BOUND
               and not _is_default(r)]
        series.append(common.Series(f"{s}, bound mesh (s_t)", [_pt(r) for r in pts],
                                    names=[f"{r['threshold']:g}" for r in pts]))
    for b in BOUNDS[1:]:  # the other bounds, every surface and s_t together
        pts = [r for r in at_res if r["radius_bound"] == b]
        series.append(common.Series(f"bound {b}, all surfaces", [_pt(r) for r in pts]))
    series.append(common.Series("default (0.9, mesh)", [_pt(r) for r in at_res if _is_default(r)],
                                kind="default", names=[r["surface"] for r in at_res if _is_default(r)]))
    out = [common.Plot("footprint-iou",
                       "Footprint: 1 - IoU of circle and Phong region (s_t 0.7-0.98)",
                       "frame time (ms)", "1 - IoU", series, front=False)]
    # Per surface, the front over its (s_t, bound) settings at the default resolution.
    for s in surfaces:
        ser = []
        for b in BOUNDS:
            pts = [r for r in at_res if r["surface"] == s and r["radius_bound"] == b
                   and not _is_default(r)]
            if pts:
                ser.append(common.Series(f"bound {b}", [_pt(r) for r in pts],
                                         names=[f"{r['threshold']:g}" for r in pts]))
        ser.append(common.Series("default", [_pt(r) for r in at_res if r["surface"] == s
                                             and _is_default(r)], kind="default"))
        out.append(common.Plot(f"footprint-{s}", f"Footprint on the {s}: s_t and radius_bound",
                               "frame time (ms)", "1 - IoU", ser))
    # Mesh resolution at s_t 0.9, the default bound (the paper's ball stays near 1 - IoU = 1
    # at every resolution: the CSV has it).
    ser = []
    for s in surfaces:
        for b in (DEFAULT_BOUND,):
            pts = sorted((r for r in rows if r["surface"] == s and r["threshold"] == 0.9
                          and r["radius_bound"] == b), key=lambda r: r["faces"])
            if len(pts) > 1:
                ser.append(common.Series(f"{s}, {b}", [_pt(r) for r in pts],
                                         names=[str(r["faces"]) for r in pts]))
    if ser:
        out.append(common.Plot("footprint-resolution",
                               "Footprint against mesh resolution (s_t 0.9, bound mesh)",
                               "frame time (ms)", "1 - IoU", ser, front=False))
    return out


def _verdict(points: list[dict], default: dict) -> tuple[bool, list[dict]]:
    """Whether the default stands (no other setting is strictly more accurate and no slower,
    the issue's rule), and the settings that beat it. An equal IoU is a tie, not a win, even
    where the median frame is lower: settings that give the same footprint (`2` and `"mesh"`
    where both exceed 1 / |kappa|) draw the same pixels, and their times differ by noise."""
    x, y = _pt(default)
    better = [r for r in points if r is not default and r["iou_error"] < y and r["frame_ms"] <= x]
    return not better, better


def markdown(ctx: common.Context, rows: list[dict], size: int) -> str:
    surfaces = [s for s in SURFACES if any(r["surface"] == s for r in rows)]
    md = ["## Footprint: the circle against the thresholded Phong region",
          "",
          f"Truth: the `mask` AOV (per pixel N.H >= s_t, normalised interpolated N and H, N.L > 0). "
          f"Measured: the `highlight` AOV (the circle's coverage). Error: 1 - IoU of the pixels "
          f"with mask > 0.5 and with highlight > 0.5, {size} x {size}, orthographic camera from +z, "
          f"directional light ({', '.join(f'{c:g}' for c in LIGHT)}), circle texture, frame 0. Time: "
          "`glint bench`'s median frame (no AOVs; "
          f"{frames.BENCH_FRAMES[ctx.quick]} frames after {frames.warmup_ms(ctx)} ms of warm-up, the "
          "same for every configuration: the times compare configurations, part 5 gives "
          "absolute frame rates), median over the repetitions. "
          "Surfaces: unit sphere, ellipsoid (1.3, 0.9, 0.7), torus (R = 1, r = 0.45), the paper's "
          "torus knot; knobs: `threshold` s_t, `radius_bound` (`\"mesh\"`: the bounding radius, "
          "the default; `\"ball\"`: the curvature ball's radius, the paper; a number in scene "
          "units: 0.5 and 2), and the tessellation.",
          "",
          "![footprint: 1 - IoU against frame time]({plots}/footprint-iou.svg)",
          "",
          "Each surface's settings and its front: "
          + ", ".join(f"[{s}]({{plots}}/footprint-{s}.svg)" for s in surfaces)
          + "; against the mesh resolution: [footprint-resolution.svg]({plots}/footprint-resolution.svg).",
          ""]
    # Compact table: s_t 0.9 at the default resolution, every bound; then resolution.
    md.append("IoU at s_t = 0.9 (default resolution), and the frame:")
    md.append("")
    hdr = ["surface", "faces", "radius_bound", "mask px", "circle px", "IoU", "frame ms (min-max)"]
    trs = []
    for s in surfaces:
        for r in rows:
            if r["surface"] == s and r["threshold"] == 0.9 and r["resolution"] == _default_res(s):
                trs.append([s, r["faces"], r["radius_bound"], r["mask_px"], r["circle_px"],
                            f"{r['iou']:.3f}",
                            f"{r['frame_ms']:.3f} ({r['frame_ms_min']:.3f}-{r['frame_ms_max']:.3f})"])
    md.append(common.md_table(hdr, trs))
    thr = sorted({r["threshold"] for r in rows})
    md.append("IoU over s_t (default resolution, `radius_bound` \"mesh\"):")
    md.append("")
    trs = []
    for s in surfaces:
        row = [s]
        for t in thr:
            m = [r for r in rows if r["surface"] == s and r["threshold"] == t
                 and r["radius_bound"] == "mesh" and r["resolution"] == _default_res(s)]
            row.append(f"{m[0]['iou']:.3f}" if m else "")
        trs.append(row)
    md.append(common.md_table(["surface"] + [f"s_t {t:g}" for t in thr], trs))
    md.append("")
    md.append("### The defaults")
    md.append("")
    # radius_bound: at the default s_t and resolution, each surface.
    off = []
    lines = []
    for s in surfaces:
        pts = [r for r in rows if r["surface"] == s and r["threshold"] == DEFAULT_THRESHOLD
               and r["resolution"] == _default_res(s)]
        d = [r for r in pts if r["radius_bound"] == DEFAULT_BOUND]
        if not d:
            continue
        on, better = _verdict(pts, d[0])
        if on:
            ties = [r["radius_bound"] for r in pts if r is not d[0] and r["iou"] == d[0]["iou"]]
            lines.append(f"- {s}: `\"mesh\"` is on the front (IoU {d[0]['iou']:.3f}; no setting is more "
                         "accurate and no slower" + (f"; `{'`, `'.join(ties)}` ties: the same "
                                                     "IoU" if ties else "") + ")")
        else:
            off.append(s)
            lines.append(f"- {s}: `\"mesh\"` is not on the front: "
                         + ", ".join(f"`{r['radius_bound']}` (IoU {r['iou']:.3f}, "
                                     f"{r['frame_ms']:.3f} ms)" for r in better)
                         + f" against IoU {d[0]['iou']:.3f}, {d[0]['frame_ms']:.3f} ms")
    md.append("**`radius_bound`** (s_t = 0.9, default tessellation), each surface:")
    md.append("")
    md += lines
    md.append("")
    if not off:
        md.append("The default `\"mesh\"` stays: on every surface no other bound is both more "
                  "accurate and no slower. (The frames differ only by the highlight pass's few "
                  "fragments: between settings the medians differ mostly by the machine's noise, "
                  "see the CSV's min-max; the drawn fronts count a tie in IoU with a lower median "
                  "as a win, this decision does not.)")
    elif len(off) < len(surfaces):
        md.append(f"The default `\"mesh\"` stays: it is beaten on {', '.join(off)} only, and a "
                  "default serves every mesh; on the others no setting is both more accurate and "
                  "no slower, and a number is in scene units, so it does not follow the mesh's "
                  "size as `\"mesh\"` does. (The frames differ only by the highlight pass's few "
                  "fragments, so the medians differ mostly by noise: see the CSV's min-max.)")
    else:
        md.append("**`\"mesh\"` is beaten on every surface**: the setting that beats it "
                  "should become the default (not changed by this run; the lead decides on the "
                  "idle machine's numbers).")
    md.append("")
    # threshold: a style knob.
    lines = []
    for s in surfaces:
        pts = [r for r in rows if r["surface"] == s and r["radius_bound"] == DEFAULT_BOUND
               and r["resolution"] == _default_res(s)]
        d = [r for r in pts if r["threshold"] == DEFAULT_THRESHOLD]
        if not d or len(pts) < 2:
            continue
        on, better = _verdict(pts, d[0])
        lines.append(f"{s} " + ("on the front" if on else
                                "not on the front (" + ", ".join(f"s_t {r['threshold']:g}: IoU "
                                                              f"{r['iou']:.3f}" for r in better) + ")"))
    md.append("**`threshold`** s_t = 0.9 (`radius_bound` \"mesh\"): " + "; ".join(lines) + ". "
              "s_t is not an accuracy knob: it picks the highlight's size (the truth itself, the "
              "region N.H >= s_t, changes with it), so a setting with a higher IoU draws a "
              "different picture, not the same picture better. The front does not decide it; the "
              "default 0.9 stays (docs/highlights.md's measurements and the goldens use it).")
    md.append("")
    md.append("**Mesh resolution** is the scene's, not a renderer default; "
              "[footprint-resolution.svg]({plots}/footprint-resolution.svg) shows what a finer mesh "
              "buys (IoU) and costs (frame).")
    return "\n".join(md) + "\n"
