#!/usr/bin/env python3
"""studies/perf/shared_threads.py -- issue 27's goal 4 (a shared machine): does giving the pool
more workers than cores keep a frame near its idle time when another process takes a core?

    python3 studies/perf/shared_threads.py [--glint build/glint] [--threads default,2,3,4] [--runs 5]
        [--frames 20] [--perf-stat] [--baseline OLD_GLINT] [--hog-log FILE]

The 1M-face torus of speed_table.py's "shared" part (1024 x 1024, base pass) is benched with each
thread count of --threads ("default": no --threads, the adaptive pool; the baseline's default
then too), without and then with a busy loop taking one core, the thread counts
alternating run by run. Printed: per thread count, the frame's median and range idle and with the
loop, its own slow-down (loop / idle, per run) and the one that goal 4 asks for: the frame with
the loop against the idle frame of the first thread count (the user's, per run). With --perf-stat
each bench runs under `perf stat` and the table gains the cores a run had (task-clock over wall)
and its context switches. With --baseline, that build runs too, at the first thread count, in
the same alternation (its row is the reference of the last column then: the old build at the
user's thread count); --hog-log appends each busy loop's window to FILE ("START END UTC").

The busy loop is speed_table.py's (under `timeout`, killed with its process group when each
measurement ends, also on error). speed_table.py's shared part gives the same frame times at 3 and
4 threads (--oversubscribe); this study adds what perf stat sees.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

sys.path.insert(0, HERE)
from speed_table import Hog, load, torus_scene  # noqa: E402  (the shared part's loop and torus)


def bench(glint: str, scene: str, threads: int, frames: int, perf_stat: bool) -> dict:
    # threads 0: the build's default (no --threads)
    cmd = [glint, "bench", scene] + (["--threads", str(threads)] if threads else []) + [
        "--frames", str(frames), "--warmup-ms", "300"]
    stat_file = None
    if perf_stat:
        fd, stat_file = tempfile.mkstemp(suffix=".perf")
        os.close(fd)
        cmd = ["perf", "stat", "-x", ",", "-o", stat_file, "-e",
               "task-clock,context-switches,cpu-migrations"] + cmd
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        raise SystemExit(f"shared_threads: {' '.join(cmd)} exited {p.returncode}: {p.stderr[-400:]}")
    d = json.loads(p.stdout)
    out = {"frame_ms": float(d["frame_ms"]), "used": float(d.get("threads_mean", d["threads"]))}
    if stat_file:
        with open(stat_file) as f:
            for line in f:
                cells = line.strip().split(",")
                if len(cells) > 2 and cells[0] and cells[0][0].isdigit():
                    out[cells[2]] = float(cells[0])
        os.unlink(stat_file)
        out["cores"] = out.get("task-clock", 0.0) / 1000.0 / wall
    return out


def cell(v: list[float], f: str = "{:.2f}") -> str:
    return f"{f.format(statistics.median(v))} ({f.format(min(v))}-{f.format(max(v))})"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--glint", default=os.path.join(ROOT, "build", "glint"))
    ap.add_argument("--threads", default="default,2,3,4")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--perf-stat", action="store_true")
    ap.add_argument("--baseline")
    ap.add_argument("--hog-log")
    a = ap.parse_args()
    counts = [0 if t == "default" else int(t) for t in a.threads.split(",") if t]
    name = lambda t: str(t) if t else "default"  # noqa: E731
    # (label, binary, threads): the baseline first, at the first count
    who = ([(f"baseline {name(counts[0])}", a.baseline, counts[0])] if a.baseline else []) + \
        [(name(t), a.glint, t) for t in counts]
    work_dir = tempfile.TemporaryDirectory(prefix="shared_threads.")  # removed at exit
    work = work_dir.name
    scene = os.path.join(work, "torus.json")
    with open(scene, "w") as f:
        json.dump(torus_scene(1000, 500), f)
    got = {(w, k): [] for w, _, _ in who for k in ("idle", "hog")}
    start = load()
    for r in range(a.runs):
        print(f"shared_threads: run {r + 1}/{a.runs} (load {load()})", file=sys.stderr, flush=True)
        for w, b, t in who:
            got[(w, "idle")].append(bench(b, scene, t, a.frames, a.perf_stat))
            with Hog(a.hog_log):
                got[(w, "hog")].append(bench(b, scene, t, a.frames, a.perf_stat))
    ref = who[0][0]
    base = [d["frame_ms"] for d in got[(ref, "idle")]]
    print(f"The torus at 1000 x 500 x 2 faces, 1024 x 1024, base pass, `glint bench --frames "
          f"{a.frames} --warmup-ms 300`; each thread count without and then with a busy loop "
          f"taking one core, {a.runs} alternating runs; {os.cpu_count()} logical cores; load "
          f"{start} at the start, {load()} at the end.\n")
    head = ["threads", "frame ms", "frame ms, one core taken", "taken / idle (per run)",
            f"taken / idle of {'the baseline at ' if a.baseline else ''}{name(counts[0])} (per run)",
            "threads used, idle / taken"]
    if a.perf_stat:
        head += ["cores idle", "cores taken", "context switches idle", "taken"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for w, _, _ in who:
        idle = [d["frame_ms"] for d in got[(w, "idle")]]
        hog = [d["frame_ms"] for d in got[(w, "hog")]]
        row = [w, cell(idle, "{:.1f}"), cell(hog, "{:.1f}"),
               cell([y / x for x, y in zip(idle, hog)]), cell([y / x for x, y in zip(base, hog)]),
               cell([d["used"] for d in got[(w, "idle")]]) + " / " +
               cell([d["used"] for d in got[(w, "hog")]])]
        if a.perf_stat:
            for k in ("idle", "hog"):
                row.append(cell([d["cores"] for d in got[(w, k)]]))
            for k in ("idle", "hog"):
                row.append(cell([d.get("context-switches", 0.0) for d in got[(w, k)]], "{:.0f}"))
        print("| " + " | ".join(row) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
