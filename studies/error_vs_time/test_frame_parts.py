#!/usr/bin/env python3
"""studies/error_vs_time/test_frame_parts.py GLINT -- checks of what the footprint, image and work
parts compute their errors with, against references that do not share their code:

1. exr.py's fast reversal of OpenEXR ZIP's predictor and interleaving (big-integer prefix
   sums) against the byte-by-byte definition, on random data of awkward lengths;
2. exr.py on two real glint renders against `glint diff --json` on the same files: the mean
   absolute error over R, G, B, the number of pixels over 1/255 and the largest error with
   its place must agree (so the reader's rows, channels and values are glint's), and
   image.errors (the image part's figures) must give the same three numbers;
3. footprint.iou and image.box_2x2 on hand-made images whose answers are counted by hand.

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


def main() -> int:
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    test_predictor()
    test_against_glint_diff(os.path.abspath(sys.argv[1]))
    test_counts()
    print(f"test_frame_parts: {'FAIL' if failures else 'ok'} ({len(failures)} failures)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
