#!/usr/bin/env python3
"""studies/perf/frame_profile.py -- where a frame's time goes, by what it scales with: `perf record
-e cpu-clock` (the VM has no hardware counters) of `glint bench` at each size, every symbol's
samples put in one class, printed as a markdown table of shares and of microseconds a frame (the
share times the same run's frame time, so perf's own overhead is in it).

    python3 studies/perf/frame_profile.py [--glint build/glint] [--scene scenes/table_sphere.json]
        [--sizes 128x128,512x512] [--threads 1] [--seconds 3]

The classes (issue 27, goal 3: what a frame costs that the picture does not need):
  covered pixels   work per fragment: the coverage scans, the fragment batch (interpolation,
                   depth test, merge), the pixel shaders and the texture sampler;
  target pixels    work per pixel of the image whether drawn or not: the tile clear, the copy
                   of each tile into the image with its NaN check, the fill of untouched tiles;
  triangles        setup, binning, the tile walk, the highlight draw's geometry and the
                   specular-point search's per-triangle cull and solve;
  vertices         the vertex stage and the search's per-vertex terms;
  other            the rest (the pool, the clock, the kernel, loading and preprocessing, which
                   the run's frame count makes a few per cent).
Each run prints progress on stderr; the table goes to stdout.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

# First match wins; patterns are searched in the demangled symbol.
CLASSES = [
    ("covered pixels", r"flush_avx2|flush_baseline|scan_small_box|append_span|span_occluded|"
                       r"shade_pixels|avx2::shade\b|::shade$|sample_batch|sample_gray|sample_"),
    ("target pixels", r"clear_tile|copy_and_find|fill_pixels|tile_done|memmove|memset|memcpy"),
    ("triangles", r"setup_triangles|::emit|bin_group|render_tile|run_tile_program|culled_lanes|"
                  r"solve_triangle|restrict_projector|collect_highlight_geometry|"
                  r"HighlightTextureSupport|triangle_overlaps_box|introsort|point_search|"
                  r"find_specular_points|projector"),
    ("vertices", r"shade_vertices|window_vertices|vertex_terms|halfway"),
]
ORDER = [c for c, _ in CLASSES] + ["other"]


def load() -> str:
    return " ".join(open("/proc/loadavg").read().split()[:3])


def short(symbol: str) -> str:
    """The last two parts of a symbol's name, without namespaces' noise or arguments."""
    name = re.sub(r"\(anonymous namespace\)::", "", symbol)
    name = re.sub(r"[(<].*$", "", name)
    return "::".join(name.split("::")[-2:])


def classify(symbol: str) -> str:
    for name, pattern in CLASSES:
        if re.search(pattern, symbol):
            return name
    return "other"


def profile(a: argparse.Namespace, size: str, work: str) -> tuple[dict, dict, float]:
    w, h = (int(v) for v in size.split("x"))
    # A first short run for the frame time, to size the profiled run to about --seconds.
    probe = subprocess.run([a.glint, "bench", a.scene, "--size", size, "--threads", str(a.threads),
                            "--frames", "200"], capture_output=True, text=True, check=True)
    frames = max(200, int(a.seconds * 1000.0 / max(json.loads(probe.stdout)["frame_ms"], 1e-3)))
    data = os.path.join(work, f"perf-{w}x{h}.data")
    print(f"frame_profile: {size}, {frames} frames under perf", file=sys.stderr)
    rec = subprocess.run(["perf", "record", "-q", "-e", "cpu-clock", "-F", "10000", "-o", data,
                          a.glint, "bench", a.scene, "--size", size, "--threads", str(a.threads),
                          "--frames", str(frames)], capture_output=True, text=True)
    if rec.returncode != 0:
        raise SystemExit(f"frame_profile: perf record failed: {rec.stderr.strip()[:400]}")
    frame_ms = float(json.loads(rec.stdout)["frame_ms"])
    rep = subprocess.run(["perf", "report", "-i", data, "--no-children", "-n", "--sort", "symbol",
                          "--stdio"], capture_output=True, text=True, check=True).stdout
    per_class = {c: 0 for c in ORDER}
    per_symbol: dict[str, int] = {}
    for line in rep.splitlines():
        m = re.match(r"\s*[\d.]+%\s+(\d+)\s+\[[.k]\]\s+(.*?)\s*$", line)
        if not m:
            continue
        # perf pads the symbol column and may append the "-" of empty columns after it.
        n, sym = int(m.group(1)), re.sub(r"(\s+-)+$", "", m.group(2)).strip()
        per_class[classify(sym)] += n
        per_symbol[sym] = per_symbol.get(sym, 0) + n
    return per_class, per_symbol, frame_ms


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--glint", default="build/glint")
    ap.add_argument("--scene", default="scenes/table_sphere.json")
    ap.add_argument("--sizes", default="128x128,512x512")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--seconds", type=float, default=3.0, help="profiled time a size")
    ap.add_argument("--top", type=int, default=8, help="symbols listed a size")
    a = ap.parse_args()
    sizes = [s for s in a.sizes.split(",") if s]
    start = load()
    results = {}
    with tempfile.TemporaryDirectory() as work:
        for size in sizes:
            results[size] = profile(a, size, work)
    print(f"{a.scene}, {a.threads} thread(s), perf record -e cpu-clock at 10 kHz; load {start} "
          f"at the start, {load()} at the end\n")
    print("| class | " + " | ".join(f"{s} share | {s} us a frame" for s in sizes) + " |")
    print("|---|" + "---:|---:|" * len(sizes))
    for c in ORDER:
        cells = []
        for s in sizes:
            per_class, _, frame_ms = results[s]
            share = per_class[c] / max(1, sum(per_class.values()))
            cells += [f"{100 * share:.1f} %", f"{1000 * frame_ms * share:.1f}"]
        print(f"| {c} | " + " | ".join(cells) + " |")
    print("| frame (bench under perf) | " +
          " | ".join(f"100 % | {1000 * results[s][2]:.1f}" for s in sizes) + " |")
    for s in sizes:
        _, per_symbol, _ = results[s]
        total = max(1, sum(per_symbol.values()))
        top = sorted(per_symbol.items(), key=lambda kv: -kv[1])[:a.top]
        print(f"\n{s}, the top symbols: " + "; ".join(
            f"{short(sym)} {100 * n / total:.1f} % "
            f"({classify(sym)})" for sym, n in top))
    return 0


if __name__ == "__main__":
    sys.exit(main())
