#!/usr/bin/env python3
"""studies/error_vs_time/test_frame_parts.py GLINT -- checks of what the footprint, image and work
parts compute their errors with, against references that do not share their code:

1. exr.py's fast reversal of OpenEXR ZIP's predictor and interleaving (big-integer prefix
   sums) against the byte-by-byte definition, on random data of awkward lengths;
2. exr.py on two real glint renders against `glint diff --json` on the same files: the mean
   absolute error over R, G, B, the number of pixels over 1/255 and the largest error with
   its place must agree (so the reader's rows, channels and values are glint's), and
   image.errors (the image part's figures) must give the same three numbers;
3. footprint.iou and image.box_2x2 on hand-made images whose answers are counted by hand;
4. regions.py (components, uncovered regions, the ellipse bound, the tangent-plane centroid)
   and loop_subdivision.py on cases whose answers are known in closed form.

Exit 0 when all pass, 1 otherwise (each failure printed)."""
from __future__ import annotations

import array
import json
import os
import random
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exr  # noqa: E402
import footprint  # noqa: E402
import image  # noqa: E402
import loop_subdivision  # noqa: E402
import regions  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
failures: list[str] = []


def check(cond: bool, what: str) -> None:
    if not cond:
        failures.append(what)
        print(f"FAIL: {what}")


def test_predictor() -> None:
    rng = random.Random(20)
    for n in (0, 1, 2, 3, 17, 4096, 40001):
        d = bytes(rng.randrange(256) for _ in range(n))
        check(exr._undo_predictor_and_interleave(d) == exr._undo_predictor_slow(d),
              f"predictor reversal differs from the definition at length {n}")


def test_against_glint_diff(glint: str) -> None:
    with tempfile.TemporaryDirectory(prefix="glint-study-test-") as tmp:
        files = []
        for name in ("table_knot", "fig7_knot_cartoon"):
            out = os.path.join(tmp, name + ".exr")
            subprocess.run([glint, "render", os.path.join(ROOT, "scenes", name + ".json"), "-o", out,
                            "--size", "72x40", "--threads", "1"], check=True, capture_output=True)
            files.append(out)
        p = subprocess.run([glint, "diff", *files, "--channels", "R,G,B", "--fail", repr(image.OVER),
                            "--json"], capture_output=True, text=True)
        j = json.loads(p.stdout)
        a, b = (exr.read(f) for f in files)
        check((a.width, a.height) == (72, 40), f"size {a.width}x{a.height}, expected 72x40")
        check(sorted(a.channels) == ["A", "B", "G", "R"], f"channels {sorted(a.channels)}")
        truth = [list(b.channel(c)) for c in ("R", "G", "B")]
        mae, share, mx = image.errors(truth, a)
        n = a.width * a.height
        check(abs(mae - j["mean_error"]) <= 1e-9 * max(1.0, j["mean_error"]),
              f"mean error {mae} against glint diff's {j['mean_error']}")
        check(round(share * n) == j["pixels_over"]["fail"],
              f"pixels over 1/255: {share * n} against glint diff's {j['pixels_over']['fail']}")
        check(mx == j["max_error"], f"max error {mx} against glint diff's {j['max_error']}")
        m = j["max"]
        i = m["y"] * a.width + m["x"]
        check(a.channel(m["channel"])[i] == array.array("f", [m["a"]])[0]
              and b.channel(m["channel"])[i] == array.array("f", [m["b"]])[0],
              f"values at glint diff's max ({m['x']}, {m['y']}, {m['channel']}) differ")


def test_counts() -> None:
    # mask: 4 pixels, highlight: 3, both: 2 -> IoU 2 / 5; 0.5 itself is outside.
    m = array.array("f", [1, 1, 1, 0.6, 0, 0.5, 0, 0])
    h = array.array("f", [0, 0, 1, 0.9, 0.7, 0.2, 0.5, 0])
    v, nm, nh = footprint.iou(exr.Image(4, 2, {"mask": m, "highlight": h}))
    check((nm, nh) == (4, 3) and abs(v - 0.4) < 1e-12, f"IoU {v}, counts {nm}, {nh}; expected 0.4, 4, 3")
    v = [float(i) for i in range(16)]  # 4 x 4 -> 2 x 2
    check(image.box_2x2(v, 2, 2) == [2.5, 4.5, 10.5, 12.5], f"box_2x2 {image.box_2x2(v, 2, 2)}")


def test_regions() -> None:
    # Two blobs joined only diagonally are one 8-connected component; a third apart.
    w, h = 6, 4
    on = {(0, 0), (1, 0), (2, 1), (5, 3), (5, 2)}
    mask = [(i % w, i // w) in on for i in range(w * h)]
    comps = regions.components(mask, w, h)
    check(sorted(len(c) for c in comps) == [2, 3], f"components {comps}")
    hl = [(i % w, i // w) == (1, 0) for i in range(w * h)]
    check(regions.uncovered(mask, hl, w, h) == (1, 2), f"uncovered {regions.uncovered(mask, hl, w, h)}")
    # A rasterised ellipse (pixel centres inside) is its own best ellipse, to the pixels on
    # its edge.
    w = h = 64
    e = regions._ellipse_pixels((30.3, 33.7, 20.0, 9.0, 0.4), w, h)
    mask = [i in e for i in range(w * h)]
    m0, m1 = regions.ellipse_bound(mask, w, h)
    check(m0 > 0.95 and m1 >= m0 - 1e-12, f"ellipse bound {m0}, {m1} for an ellipse")
    # Beside it a 4 x 4 square the highlight does not touch: with the highlight given, the
    # bounds over the regions a projector reaches count the square's 16 pixels in the union
    # only (its own best ellipse not at all); the bounds over every region do not depend on
    # the highlight.
    square = {(x, y) for x in range(2, 6) for y in range(2, 6)}
    mask2 = [mask[i] or (i % w, i // w) in square for i in range(w * h)]
    b = regions.ellipse_bound(mask2, w, h, mask)  # the highlight: the ellipse's pixels
    check(len(b) == 4 and b[:2] == regions.ellipse_bound(mask2, w, h),
          f"ellipse bounds {b}: the first two must not depend on the highlight")
    px = [i for i in range(w * h) if mask[i]]
    for k, params in enumerate(regions.best_ellipse(px, w, h)):
        pe = regions._ellipse_pixels(params, w, h)
        expect = len(set(px) & pe) / (len(set(px) | pe) + len(square))
        check(abs(b[2 + k] - expect) < 1e-12, f"projector bound {k}: {b[2 + k]}, expected {expect}")
    # A flat square facing the camera: the tangent-plane centroid is its centre, whatever the
    # depth; the plane z = 1 at the point p = (0.1, 0, 1), e_max = x, e_min = y.
    w = h = 32
    px = [y * w + x for y in range(8, 16) for x in range(20, 28)]
    z = [5.0] * (w * h)  # eye at z = 6
    one, zero = [1.0] * (w * h), [0.0] * (w * h)
    cu, cv = regions.tangent_centroid(px, w, h, 3.2, 6.0, z, zero, zero, one, (0.1, 0.0, 1.0),
                                      (0, 0, 1), (1, 0, 0), (0, 1, 0))
    ex = (24 / w) * 3.2 - 1.6 - 0.1
    ey = 1.6 - (12 / h) * 3.2
    check(abs(cu - ex) < 1e-12 and abs(cv - ey) < 1e-12, f"centroid {cu, cv}, expected {ex, ey}")


def test_loop() -> None:
    # A tetrahedron: 4 + 6 vertices, 16 faces, closed (every edge twice), centroid kept.
    v = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
    f = [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]
    v2, f2 = loop_subdivision.subdivide(v, f)
    check((len(v2), len(f2)) == (10, 16), f"tetrahedron subdivided: {len(v2)} vertices, {len(f2)} faces")
    edges = {}
    for t in f2:
        for k in range(3):
            a, b = t[k], t[(k + 1) % 3]
            edges[(min(a, b), max(a, b))] = edges.get((min(a, b), max(a, b)), 0) + 1
    check(all(c == 2 for c in edges.values()), "the subdivided tetrahedron is not closed")
    c = [sum(p[k] for p in v2[:4]) for k in range(3)]
    check(all(abs(x) < 1e-12 for x in c), f"old vertices' centroid moved: {c}")
    # Valence 3: beta = (5/8 - (3/8 + cos(2 pi / 3) / 4)^2) / 3 = 3/16, so (1, 1, 1), whose
    # neighbours sum to (-1, -1, -1), moves to (1 - 9/16) - 3/16 = 1/4 on every axis.
    check(all(abs(x - 0.25) < 1e-12 for x in v2[0]), f"the valence-3 rule moved (1, 1, 1) to {v2[0]}")
    # The new vertex of edge (0, 1): 3/8 of its ends plus 1/8 of the opposite vertices.
    check(all(abs(x - y) < 1e-12 for x, y in zip(v2[4], (0.5, 0, 0))), f"edge vertex {v2[4]}")
    # One triangle: every edge and vertex on the boundary (midpoints; 3/4 and 1/8, 1/8).
    v3, f3 = loop_subdivision.subdivide([(0, 0, 0), (8, 0, 0), (0, 8, 0)], [(0, 1, 2)])
    check(len(f3) == 4 and v3[0] == (1.0, 1.0, 0.0) and v3[3] == (4.0, 0.0, 0.0),
          f"boundary rules: {v3[0]}, {v3[3]}")


def main() -> int:
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    test_predictor()
    test_against_glint_diff(os.path.abspath(sys.argv[1]))
    test_counts()
    test_regions()
    test_loop()
    print(f"test_frame_parts: {'FAIL' if failures else 'ok'} ({len(failures)} failures)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
