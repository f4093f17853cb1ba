#!/usr/bin/env python3
"""studies/perf/core_states.py -- the frame at 1 and 2 threads, pair after pair, each pair
classed by the speed-up it measured: does the machine give the two threads two cores?

    python3 studies/perf/core_states.py [--glint build/glint] [--rounds 20] [--frames 300]
        [--case scenes/table_sphere.json:128x128] [--case scenes/table_sphere.json:512x512]

Why: on the 2-vCPU VM glint is timed on, a 2-thread frame is sometimes 1.8 times faster
than the 1-thread one and sometimes much less (session 27, before its steps: 1.8 and 0.98; after
them, 1.8 and 1.4), in spells of seconds to minutes, while the 1-thread frame stays within a few
per cent. Medians over runs that mix the states measure the mix. Each round runs every case at
1 thread and then at 2, back to back (`glint bench CASE --threads T --frames F`); a pair whose
speed-up (1-thread frame / 2-thread frame) is at least --two-cores is counted as run on two
cores, one at most --one-core as run on one, the rest as mixed. The table gives, per case and
class, the pairs, the 1- and 2-thread frames (median, range), the speed-up and, where
`build/tools/vcpu_probe` is built (--probe), a cache line's hand-off between CPUs 0 and 1
measured before and after each pair (`vcpu_probe --handoff 3`). Read a goal's 2-thread figure
in the class it is about, and the 1-thread one, which all classes share, as the build's own
cost. The hand-off column is there to be read, not to class by: it was 145-250 ns in session
27's slow spells and 60 ns in session 28's fast ones, but also 60 ns in a slow spell of
session 28 (12:34 UTC, the 128 x 128 frame 1.46 times faster at 2 threads).
"""
from __future__ import annotations

import argparse
import json
import os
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


def handoff(probe: str) -> float:
    p = subprocess.run([probe, "--handoff", "3"], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"core_states: {probe} --handoff exited {p.returncode}: {p.stderr.strip()[:400]}")
    return float(p.stdout)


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
    ap.add_argument("--probe", default=None,
                    help="vcpu_probe (default: tools/vcpu_probe beside --glint, if built); '' for none")
    ap.add_argument("--two-cores", type=float, default=1.4)
    ap.add_argument("--one-core", type=float, default=1.15)
    a = ap.parse_args()
    probe = a.probe
    if probe is None:
        beside = os.path.join(os.path.dirname(a.glint) or ".", "tools", "vcpu_probe")
        probe = beside if os.access(beside, os.X_OK) else ""
    cases = a.case or ["scenes/table_sphere.json:128x128", "scenes/table_sphere.json:512x512"]
    parsed = []
    for c in cases:
        scene, sep, size = c.rpartition(":")
        if not sep or "x" not in size:
            ap.error(f"--case {c!r}: SCENE:WxH")
        parsed.append((scene, size))
    start_load, t0 = load(), time.time()
    start = time.strftime("%H:%M:%S", time.gmtime())
    # Per case, (1-thread ms, 2-thread ms, hand-off ns before, after; None without a probe).
    pairs: dict[tuple[str, str], list[tuple]] = {c: [] for c in parsed}
    for r in range(a.rounds):
        print(f"core_states: round {r + 1}/{a.rounds}", file=sys.stderr)
        for scene, size in parsed:
            before = handoff(probe) if probe else None
            one = bench(a.glint, scene, size, 1, a.frames)
            two = bench(a.glint, scene, size, 2, a.frames)
            after = handoff(probe) if probe else None
            pairs[(scene, size)].append((one, two, before, after))
    end = time.strftime("%H:%M:%S", time.gmtime())
    print(f"## Measured by `studies/perf/core_states.py` ({a.glint}; {a.rounds} rounds of "
          f"`glint bench CASE --threads 1` then `--threads 2`, {a.frames} frames each, "
          f"{start}-{end} UTC, {time.time() - t0:.0f} s; load {start_load} at the start, {load()} "
          f"at the end)\n")
    print(f"Classes by the pair's speed-up s = 1-thread frame / 2-thread frame: two cores "
          f"s >= {a.two_cores}, one core s <= {a.one_core}, mixed between. Frames in ms, "
          f"median (range)" + (f"; the hand-off by `{probe} --handoff 3`, before and after each "
                               f"pair, in ns." if probe else ".") + "\n")
    print("| case | class | pairs | 1 thread ms | 2 threads ms | speed-up | hand-off ns |")
    print("|---|---|---|---|---|---|---|")
    for (scene, size), ps in pairs.items():
        classes = {"two cores": [], "mixed": [], "one core": []}
        for one, two, before, after in ps:
            s = one / two
            key = "two cores" if s >= a.two_cores else "one core" if s <= a.one_core else "mixed"
            classes[key].append((one, two, before, after))
        for key, cs in classes.items():
            if not cs:
                print(f"| {scene} {size} | {key} | 0 |  |  |  |  |")
                continue
            hand = spread([h for c in cs for h in c[2:]], 0) if probe else ""
            print(f"| {scene} {size} | {key} | {len(cs)} | {spread([c[0] for c in cs])} | "
                  f"{spread([c[1] for c in cs])} | {spread([c[0] / c[1] for c in cs], 2)} | {hand} |")
    print("\nEvery pair in order (1 thread / 2 threads ms, speed-up"
          + (", hand-off ns before-after" if probe else "") + "):\n")
    for (scene, size), ps in pairs.items():
        row = ", ".join(f"{o:.3f}/{t:.3f} {o / t:.2f}" + (f" {b:.0f}-{e:.0f}" if probe else "")
                        for o, t, b, e in ps)
        print(f"- {scene} {size}: {row}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
