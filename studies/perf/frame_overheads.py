#!/usr/bin/env python3
"""studies/perf/frame_overheads.py -- issue 27's goal 3: what a frame costs beside its work. Counts,
per frame of `glint bench`, the pool runs and the chunks of each, the heap allocations and the
context switches, then times an empty run's hand-off and join (build/tools/pool_handoff, at the
same thread count):

    python3 studies/perf/frame_overheads.py [--glint build/glint] [--scene scenes/table_sphere.json]
        [--size 128x128] [--threads 2] [--frames 1000] [--handoff build/tools/pool_handoff]

Each count is the difference between a bench of 2 * FRAMES and one of FRAMES timed frames (both
with `--warmup-ms 0`, so the same two warm-up frames and the same preparation) over FRAMES: exact
per frame, whatever the start-up does. Pool runs and allocations are counted with `perf probe`
uprobes on glint::ThreadPool::run (its first argument, the chunk count, recorded) and on libc's
malloc, so the study needs perf and the rights to add uprobes (root, or perf_event_paranoid -1);
the probes are removed at the end, also on error. Context switches come from `perf stat`. A run
of one chunk executes inline on the caller (parallel.cpp), so it is counted apart. The figures are
counts, not timings: the load does not change them, but for the context switches (a worker that
loses its core sleeps past its poll). The hand-off times are timings: state the load with them.
"""
from __future__ import annotations

import argparse
import collections
import json
import re
import subprocess
import sys


def sh(cmd: list[str], check: bool = True) -> subprocess.CompletedProcess:
    p = subprocess.run(cmd, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise SystemExit(f"frame_overheads: {' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[:400]}")
    return p


def bench_cmd(a: argparse.Namespace, frames: int) -> list[str]:
    return [a.glint, "bench", a.scene, "--size", a.size, "--threads", str(a.threads), "--frames",
            str(frames), "--warmup-ms", "0"]


def stat_counts(a: argparse.Namespace, events: list[str], frames: int) -> dict[str, float]:
    p = sh(["perf", "stat", "-x,", "-e", ",".join(events)] + bench_cmd(a, frames))
    out = {}
    for line in p.stderr.splitlines():
        f = line.split(",")
        if len(f) > 2 and re.fullmatch(r"[0-9.]+", f[0]):
            out[f[2]] = float(f[0])
    return out


def per_frame(a: argparse.Namespace, events: list[str]) -> dict[str, float]:
    one = stat_counts(a, events, a.frames)
    two = stat_counts(a, events, 2 * a.frames)
    return {e: (two.get(e, 0.0) - one.get(e, 0.0)) / a.frames for e in events}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--glint", default="build/glint")
    ap.add_argument("--scene", default="scenes/table_sphere.json")
    ap.add_argument("--size", default="128x128")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--frames", type=int, default=1000)
    ap.add_argument("--handoff", default="build/tools/pool_handoff")
    a = ap.parse_args()

    nm = sh(["nm", a.glint]).stdout
    m = re.search(r"^([0-9a-f]+) T (_ZN5glint10ThreadPool3runE\S*)$", nm, re.M)
    if not m:
        raise SystemExit(f"frame_overheads: no glint::ThreadPool::run in {a.glint}'s symbols")
    libc = next((l.split("=>")[1].split()[0] for l in sh(["ldd", a.glint]).stdout.splitlines()
                 if "libc.so" in l), None)
    if not libc:
        raise SystemExit(f"frame_overheads: {a.glint} links no libc.so")
    # Before any probe: a uprobe's trap would count as a switch.
    print("frame_overheads: counting context switches", file=sys.stderr, flush=True)
    switches = per_frame(a, ["context-switches"])["context-switches"]
    group = "glint_frame_overheads"
    probes = [f"{group}:pool_run", f"{group}:malloc"]
    print("frame_overheads: adding uprobes", file=sys.stderr, flush=True)
    try:
        sh(["perf", "probe", "-q", "-x", a.glint, "-a", f"{group}:pool_run=0x{m.group(1)} chunks=%si:s64"])
        sh(["perf", "probe", "-q", "-x", libc, "-a", f"{group}:malloc=malloc"])
        print("frame_overheads: counting", file=sys.stderr, flush=True)
        counts = per_frame(a, probes)
        # The chunk counts of the runs: recorded over one bench, each count's runs per frame.
        chunks = collections.Counter()
        for frames, sign in ((a.frames, -1), (2 * a.frames, 1)):
            sh(["perf", "record", "-q", "-o", "/tmp/frame_overheads.data", "-e", probes[0]] +
               bench_cmd(a, frames))
            script = sh(["perf", "script", "-i", "/tmp/frame_overheads.data"]).stdout
            for c in re.findall(r"chunks=(-?\d+)", script):
                chunks[int(c)] += sign
    finally:
        sh(["perf", "probe", "-q", "-d", f"{group}:*"], check=False)
        sh(["rm", "-f", "/tmp/frame_overheads.data"], check=False)

    print(f"{a.scene} at {a.size}, {a.threads} thread(s): per frame (a bench of {2 * a.frames} frames "
          f"less one of {a.frames}, over {a.frames})\n")
    print("| what | per frame |\n|---|---|")
    print(f"| ThreadPool::run calls | {counts[probes[0]]:.2f} |")
    runs = {c: n / a.frames for c, n in sorted(chunks.items()) if abs(n / a.frames) > 0.005}
    pooled = sum(n for c, n in runs.items() if c > 1)
    print(f"| of which with more than one chunk (a hand-off and a join each) | {pooled:.2f} |")
    print("| their chunk counts | " +
          ", ".join(f"{c} ({n:.2f})" for c, n in runs.items()) + " |")
    print(f"| heap allocations (malloc) | {counts[probes[1]]:.2f} |")
    print(f"| context switches (all threads; counted without the probes) | {switches:.3f} |")
    if a.threads > 1:
        print("\nAn empty run's hand-off and join (pool_handoff; load "
              f"{' '.join(open('/proc/loadavg').read().split()[:3])}):\n")
        print(sh([a.handoff, str(a.threads), "100000", "7"]).stdout, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
