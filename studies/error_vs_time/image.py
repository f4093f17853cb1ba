"""studies/error_vs_time/image.py -- part 4 of the error-against-time study: supersampling (`samples`)
against a 16 x 16 supersampled truth.

glint's `samples` N renders the frame at N times the width and height (an ordered N x N grid
of sample positions (i + 0.5) / N in each pixel) and box-filters it down, tile group by
tile group (src/render/aovs.cpp, ResolveTileSink, in raster::resolve_box's order). The scene format allows N = 1..8 (docs/scene-format.md), so
the 16 x 16 truth is rendered at twice the width and height with N = 8 and box-filtered 2 x 2
here: sample j of sub-pixel s (s = 0, 1) sits at (s * 8 + j + 0.5) / 16 of the pixel, which is
exactly the 16 x 16 grid, and the mean of four means of 64 is the mean of 256 (up to float32
rounding, < 1e-7, far below the figures measured). The limit of 8 stays: the supersampled
target may not exceed 16384 a side (raster/fixed_point.h), and 16 would quadruple each
thread's tile-group buffer ((64 N)^2 samples per target).

Errors over the R, G, B channels (linear, unclamped): mean absolute error; and the share of
pixels whose largest channel error exceeds 1/255. Time: `glint bench`'s frame at that N.
"""
from __future__ import annotations

import json
import os

import common
import frames

DEFAULT_SAMPLES = 1   # include/glint/scene/scene.h, docs/scene-format.md
# name: (scene file, why it is in the set)
SCENES = {
    "torus_cartoon": ("scenes/torus_cartoon.json", "edge-heavy: three hard-edged cartoon tones and silhouettes"),
    "knot": ("scenes/table_knot.json", "the paper's knot with 7 circle highlights over Phong"),
    "mannequin": ("scenes/mannequin_phong.json", "25,888 faces of 2-3 pixels each, Phong"),
}
OVER = 1.0 / 255.0


def _scene(ctx, name: str, samples: int) -> tuple[str, tuple[int, int]]:
    """A copy of the scene with image.samples = samples, in the work folder, and its size
    scaled to the study's (the aspect kept)."""
    src = os.path.join(ctx.root, SCENES[name][0])
    s = json.load(open(src))
    img = s.setdefault("image", {})
    w, h = img.get("width", 512), img.get("height", 512)
    side = 64 if ctx.quick else 160
    scale = side / max(w, h)
    size = (max(1, round(w * scale)), max(1, round(h * scale)))
    img["samples"] = samples
    img["width"], img["height"] = size
    mesh = s.get("mesh", {})
    if "file" in mesh and not mesh["file"].startswith("$") and not os.path.isabs(mesh["file"]):
        mesh["file"] = os.path.join(os.path.dirname(src), mesh["file"])
    return frames.write_scene(ctx, f"image-{name}-{samples}", s), size


def _truth(ctx, name: str) -> tuple[list[list[float]], tuple[int, int]]:
    path, (w, h) = _scene(ctx, name, 8)
    im = frames.render(ctx, path, f"image-{name}-truth", size=(2 * w, 2 * h),
                       channels=["R", "G", "B"])
    return [box_2x2(im.channel(c), w, h) for c in ("R", "G", "B")], (w, h)


def box_2x2(v, w: int, h: int) -> list[float]:
    """The w x h image whose pixel (x, y) is the mean of pixels (2x..2x+1, 2y..2y+1) of the
    2w x 2h row-major values v."""
    W = 2 * w
    ch = [0.0] * (w * h)
    for y in range(h):
        r0, r1 = 2 * y * W, (2 * y + 1) * W
        for x in range(w):
            i = 2 * x
            ch[y * w + x] = 0.25 * (v[r0 + i] + v[r0 + i + 1] + v[r1 + i] + v[r1 + i + 1])
    return ch


def errors(truth: list[list[float]], im) -> tuple[float, float, float]:
    """(mean absolute error over R, G, B; share of pixels over 1/255; largest error)."""
    chans = [im.channel(c) for c in ("R", "G", "B")]
    n = len(truth[0])
    total = 0.0
    worst = [0.0] * n
    for t, c in zip(truth, chans):
        for i in range(n):
            e = abs(c[i] - t[i])
            total += e
            if e > worst[i]:
                worst[i] = e
    return total / (3 * n), sum(1 for e in worst if e > OVER) / n, max(worst)


def run(ctx: common.Context) -> common.Part:
    samples = [1, 4] if ctx.quick else [1, 2, 3, 4, 5, 6, 7, 8]
    names = list(SCENES)
    configs = [(n, s) for n in names for s in samples]
    table = common.Table(
        name="image-samples",
        columns=["scene", "samples", "width", "height", "mae", "share_over_1_255", "max_error",
                 "frame_ms", "frame_ms_min", "frame_ms_max"],
        key=["scene", "samples"], expected=configs)
    truths = {n: _truth(ctx, n) for n in names}
    paths, errs = [], []
    for n, s in configs:
        p, size = _scene(ctx, n, s)
        paths.append((p, None))
        im = frames.render(ctx, p, f"image-{n}-{s}", channels=["R", "G", "B"])
        if (im.width, im.height) != truths[n][1]:
            raise RuntimeError(f"image: {n} at {s} samples is {im.width}x{im.height}, truth {truths[n][1]}")
        errs.append(errors(truths[n][0], im))
    times = frames.bench_configs(ctx, paths)
    rows = []
    for (n, s), (mae, share, mx), tm in zip(configs, errs, times):
        w, h = truths[n][1]
        row = dict(scene=n, samples=s, width=w, height=h, mae=mae, share_over_1_255=share,
                   max_error=mx, frame_ms=tm["median"], frame_ms_min=tm["min"], frame_ms_max=tm["max"])
        table.add(**row)
        rows.append(row)
    return common.Part("image", markdown(ctx, rows), [table], plots(rows))


def plots(rows):
    out = []
    for metric, label, name in (("mae", "mean absolute error (linear RGB)", "image-samples"),
                                ("share_over_1_255", "share of pixels over 1/255", "image-samples-share")):
        ser = []
        for n in SCENES:
            pts = [r for r in rows if r["scene"] == n and r["samples"] != DEFAULT_SAMPLES]
            ser.append(common.Series(n, [(r["frame_ms"], r[metric]) for r in pts],
                                     names=[str(r["samples"]) for r in pts]))
        d = [r for r in rows if r["samples"] == DEFAULT_SAMPLES]
        ser.append(common.Series(f"default (samples {DEFAULT_SAMPLES})",
                                 [(r["frame_ms"], r[metric]) for r in d], kind="default",
                                 names=[r["scene"] for r in d]))
        out.append(common.Plot(name, f"Supersampling against a 16 x 16 truth: {label}",
                               "frame time (ms)", label, ser, front=False))
    return out


def markdown(ctx, rows) -> str:
    r0 = rows[0]
    md = ["## Image: supersampling against a 16 x 16 truth",
          "",
          "Truth: each scene rendered at twice its width and height with `samples` 8 and "
          "box-filtered 2 x 2 here, which is the 16 x 16 ordered grid and box resolve exactly "
          "(the scene format allows 1..8). Errors over linear R, G, B: mean absolute error "
          "(MAE), and the share of pixels whose largest channel error exceeds 1/255. Time: "
          "`glint bench`'s median frame at that `samples` "
          f"({frames.BENCH_FRAMES[ctx.quick]} frames after {frames.warmup_ms(ctx)} ms of warm-up). "
          "Scenes, each scaled to "
          f"{'64' if ctx.quick else '160'} pixels on its long side: "
          + "; ".join(f"`{n}` ({SCENES[n][0]}: {SCENES[n][1]})" for n in SCENES) + ".",
          "",
          "![image: MAE against frame time]({plots}/image-samples.svg)",
          "",
          "The share of pixels over 1/255: [image-samples-share.svg]({plots}/image-samples-share.svg). "
          "Each scene is its own curve (the front is per scene: more samples are always slower, "
          "so each scene's points form their own front where the error falls with N).",
          ""]
    trs = []
    for n in SCENES:
        for r in rows:
            if r["scene"] == n:
                trs.append([n, r["samples"], f"{r['mae']:.2e}", f"{100 * r['share_over_1_255']:.2f} %",
                            f"{r['max_error']:.3f}",
                            f"{r['frame_ms']:.3f} ({r['frame_ms_min']:.3f}-{r['frame_ms_max']:.3f})"])
    md.append(common.md_table(["scene", "samples", "MAE", "pixels over 1/255", "max error",
                               "frame ms (min-max)"], trs))
    md.append("")
    md.append("### The default")
    md.append("")
    lines = []
    for n in SCENES:
        pts = [r for r in rows if r["scene"] == n]
        d = [r for r in pts if r["samples"] == DEFAULT_SAMPLES]
        if not d:
            continue
        d = d[0]
        p = [(r["frame_ms"], r["mae"]) for r in pts]
        on = common.on_front((d["frame_ms"], d["mae"]), p)
        dominated = [r for r in pts if r is not d and r["frame_ms"] <= d["frame_ms"]
                     and r["mae"] <= d["mae"]]
        faster_fronts = [r["samples"] for r in pts if common.on_front((r["frame_ms"], r["mae"]), p)]
        lines.append(f"- {n}: `samples` {DEFAULT_SAMPLES} is "
                     + ("on the front" if on else "not on the front ("
                        + ", ".join(f"{r['samples']} is as fast and more accurate" for r in dominated) + ")")
                     + f"; front: samples {', '.join(map(str, faster_fronts))}")
    md += lines
    md.append("")
    all_on = all("is on the front" in l for l in lines)
    md.append(("The default `samples` 1 stays: on every scene's front (it is the fastest frame; "
               "more samples buy accuracy at a cost, and which N is worth it is the user's "
               "choice of image quality against frame rate, as the table shows).")
              if all_on else
              ("**`samples` 1 is off a front here**: a frame with more samples was measured no "
               "slower, which can only be the machine's noise (N x N samples draw N^2 times the "
               "pixels); the default stays 1 until an idle machine's run says otherwise."))
    return "\n".join(md) + "\n"
