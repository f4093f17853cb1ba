#!/usr/bin/env python3
"""studies/perf/core_states.py -- the frame at 1 and 2 threads, pair after pair, each pair
classed by the speed-up it measured: does the machine give the two threads two cores?

    python3 studies/perf/core_states.py [--glint build/glint] [--rounds 20] [--frames 300]
        [--case scenes/table_sphere.json:128x128] [--case scenes/table_sphere.json:512x512]

Why: on the 2-vCPU VM glint is timed on, a 2-thread frame is sometimes 1.7-1.8 times faster
than the 1-thread one and sometimes not faster at all, in spells of seconds to minutes, while
the 1-thread frame stays within a few per cent (session 27: the 128 x 128 sphere 0.101-0.103 ms
at 2 threads in one spell, 0.184-0.191 in the next, 0.183-0.190 at 1 thread in both). Medians
over runs that mix the two states measure the mix. Each round runs every case at 1 thread and
then at 2, back to back (`glint bench CASE --threads T --frames F`); a pair whose speed-up
(1-thread frame / 2-thread frame) is at least --two-cores is counted as run on two cores, one
at most --one-core as run on one, the rest as mixed. The table gives, per case and class, the
pairs, the 1- and 2-thread frames (median, range) and the speed-up; read a goal's 2-thread
figure in the class it is about, and the 1-thread one, which both classes share, as the
build's own cost.
"""
from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time


def load() -> str:
    return " ".join(open("/proc/loadavg").read().split()[:3])


def bench(glint: str, scene: str, size: str, threads: int, frames: int) -> float:
    cmd = [glint, "bench", scene, "--size", size, "--threads", str(threads), "--frames", str(frames)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"core_states: {' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[:400]}")
    return float(json.loads(p.stdout)["frame_ms"])


def spread(xs: list[float], digits: int = 3) -> str:
    if not xs:
        return ""
    return f"{statistics.median(xs):.{digits}f} ({min(xs):.{digits}f}-{max(xs):.{digits}f})"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--glint", default="build/glint")
    ap.add_argument("--case", action="append", help="SCENE:WxH (repeatable)")
    ap.add_argument("--rounds", type=int, default=20)
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--two-cores", type=float, default=1.4)
    ap.add_argument("--one-core", type=float, default=1.15)
    a = ap.parse_args()
    cases = a.case or ["scenes/table_sphere.json:128x128", "scenes/table_sphere.json:512x512"]
    parsed = []
    for c in cases:
        scene, sep, size = c.rpartition(":")
        if not sep or "x" not in size:
            ap.error(f"--case {c!r}: SCENE:WxH")
        parsed.append((scene, size))
    start_load, t0 = load(), time.time()
    start = time.strftime("%H:%M:%S", time.gmtime())
    pairs: dict[tuple[str, str], list[tuple[float, float]]] = {c: [] for c in parsed}
    for r in range(a.rounds):
        print(f"core_states: round {r + 1}/{a.rounds}", file=sys.stderr)
        for scene, size in parsed:
            one = bench(a.glint, scene, size, 1, a.frames)
            two = bench(a.glint, scene, size, 2, a.frames)
            pairs[(scene, size)].append((one, two))
    end = time.strftime("%H:%M:%S", time.gmtime())
    print(f"## Measured by `studies/perf/core_states.py` ({a.glint}; {a.rounds} rounds of "
          f"`glint bench CASE --threads 1` then `--threads 2`, {a.frames} frames each, "
          f"{start}-{end} UTC, {time.time() - t0:.0f} s; load {start_load} at the start, {load()} "
          f"at the end)\n")
    print(f"Classes by the pair's speed-up s = 1-thread frame / 2-thread frame: two cores "
          f"s >= {a.two_cores}, one core s <= {a.one_core}, mixed between. Frames in ms, "
          f"median (range).\n")
    print("| case | class | pairs | 1 thread ms | 2 threads ms | speed-up |")
    print("|---|---|---|---|---|---|")
    for (scene, size), ps in pairs.items():
        classes = {"two cores": [], "mixed": [], "one core": []}
        for one, two in ps:
            s = one / two
            key = "two cores" if s >= a.two_cores else "one core" if s <= a.one_core else "mixed"
            classes[key].append((one, two))
        for key, cs in classes.items():
            if not cs:
                print(f"| {scene} {size} | {key} | 0 |  |  |  |")
                continue
            print(f"| {scene} {size} | {key} | {len(cs)} | {spread([o for o, _ in cs])} | "
                  f"{spread([t for _, t in cs])} | {spread([o / t for o, t in cs], 2)} |")
    print("\nEvery pair in order (1 thread / 2 threads ms, speed-up):\n")
    for (scene, size), ps in pairs.items():
        row = ", ".join(f"{o:.3f}/{t:.3f} {o / t:.2f}" for o, t in ps)
        print(f"- {scene} {size}: {row}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
