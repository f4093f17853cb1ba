#!/usr/bin/env python3
"""studies/perf/stage_ab.py -- two builds of glint, one scene: `glint bench` alternating run by run,
each stage's median and range and the paired ratio (the median of the per-run ratios B / A). The
figures of docs/performance.md's "what each step bought" and of the commit messages of issue 27's
steps come from it, with A the build before a step and B the build after it.

    python3 studies/perf/stage_ab.py A_GLINT B_GLINT [--scene scenes/table_sphere.json]
        [--size 128x128] [--threads 1] [--threads-b N] [--frames 1000] [--runs 9]
        [--stages frame_ms,base_pass,specular_points]

Stages are the keys of `glint bench`'s "stages_ms" (vertex, setup, raster_and_shade, base_pass,
specular_points, halfway_per_vertex, point_search, projectors_and_walk, ...) or frame_ms. --threads-b runs B
at another thread count than A (a default thread count against the old one); 0 is the build's
default (no --threads: since share6 the adaptive pool, whose threads_mean is printed). The load
average is printed before and after: on a shared machine read the paired ratio, not the times.
"""
from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys


def load() -> str:
    return " ".join(open("/proc/loadavg").read().split()[:3])


def bench(binary: str, threads: int, a: argparse.Namespace) -> dict:
    cmd = [binary, "bench", a.scene, "--size", a.size] + (
        ["--threads", str(threads)] if threads else []) + ["--frames", str(a.frames)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"stage_ab: {' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[:400]}")
    return json.loads(p.stdout)


def value(d: dict, stage: str) -> float:
    if stage == "frame_ms":
        return float(d["frame_ms"])
    if stage not in d["stages_ms"]:
        raise SystemExit(f"stage_ab: no stage {stage!r}; stages: frame_ms, {', '.join(d['stages_ms'])}")
    return float(d["stages_ms"][stage])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--scene", default="scenes/table_sphere.json")
    ap.add_argument("--size", default="128x128")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--threads-b", type=int, help="B's thread count (default: --threads)")
    ap.add_argument("--frames", type=int, default=1000)
    ap.add_argument("--runs", type=int, default=9)
    ap.add_argument("--stages", default="frame_ms,base_pass,specular_points")
    a = ap.parse_args()
    threads = {"A": a.threads, "B": a.threads if a.threads_b is None else a.threads_b}
    stages = [s for s in a.stages.split(",") if s]
    got = {(who, s): [] for who in ("A", "B") for s in stages}
    ran = {"A": set(), "B": set()}  # the thread counts `glint bench` reports it ran with
    used = {"A": [], "B": []}  # threads_mean: the participants of its pooled runs, where reported
    start = load()
    for r in range(a.runs):
        print(f"stage_ab: run {r + 1}/{a.runs}", file=sys.stderr, flush=True)
        for who, binary in (("A", a.a), ("B", a.b)):
            d = bench(binary, threads[who], a)
            ran[who].add(int(d["threads"]))
            if "threads_mean" in d:
                used[who].append(float(d["threads_mean"]))
            for s in stages:
                got[(who, s)].append(value(d, s))
    reported = {who: "/".join(map(str, sorted(ran[who]))) for who in ran}
    counts = (f"{reported['A']} thread(s)" if reported["A"] == reported["B"]
              else f"A {reported['A']} thread(s), B {reported['B']}")
    print(f"{a.scene} at {a.size}, {counts}, {a.frames} frames a run, {a.runs} "
          f"alternating runs; load {start} at the start, {load()} at the end" +
          "".join(f"; {w}'s runs used {statistics.median(v):.2f} threads ({min(v):.2f}-{max(v):.2f})"
                  for w, v in used.items() if v))
    print("| stage | A ms | B ms | B / A (paired) |")
    print("|---|---|---|---|")
    for s in stages:
        x, y = got[("A", s)], got[("B", s)]
        ratio = [q / p for p, q in zip(x, y) if p > 0]
        cells = [f"{statistics.median(v):.4f} ({min(v):.4f}-{max(v):.4f})" for v in (x, y)]
        paired = (f"{statistics.median(ratio):.3f} ({min(ratio):.3f}-{max(ratio):.3f})"
                  if ratio else "n/a")
        print(f"| {s} | {cells[0]} | {cells[1]} | {paired} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
