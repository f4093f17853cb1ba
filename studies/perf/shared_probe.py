#!/usr/bin/env python3
"""studies/perf/shared_probe.py -- what a shared-machine detector would read, idle and with one
core taken (issue 27, goal 4). No test and no decision: a log to choose the detector from.

    python3 studies/perf/shared_probe.py [--glint build/glint] [--seconds 3] [--window-ms 20]
        [--hog-log FILE] [--scenes sphere128,torus]

Each scene is benched (`glint bench --threads 2`, the fixed pool) for --seconds, first alone,
then beside a busy loop taking one core (speed_table.py's Hog: under `timeout`, killed with its
process group, also on error; --hog-log appends its window). Every --window-ms the probe reads
every thread's /proc/PID/task/TID/schedstat (on a core, runnable but waiting, timeslices) and
/proc/stat (the machine's idle time). Per window it prints, for the busiest worker thread:
  wait_ms      runqueue wait in the window (what share6's pool read)
  slices       timeslices (schedule-ins) in the window
  wait/slice   the mean wait per schedule-in, microseconds
and for the machine: own = this process's time on a core (schedstat), others = cores busy (from
/proc/stat: not idle, iowait or stolen) minus own, both in cores, and k = others * 2 / own, the
other runnable threads that a fair scheduler's shares imply beside the bench's 2 participants. The summary gives each reading's median and range per state.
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
from speed_table import Hog, load, torus_scene  # noqa: E402

HZ = os.sysconf("SC_CLK_TCK")


def machine_idle_s() -> float:
    with open("/proc/stat") as f:
        cells = f.readline().split()
    return (int(cells[4]) + int(cells[5]) + int(cells[8])) / HZ  # idle + iowait + steal


def tasks(pid: int) -> dict[int, tuple[int, int, int]]:
    out = {}
    try:
        for tid in os.listdir(f"/proc/{pid}/task"):
            try:
                with open(f"/proc/{pid}/task/{tid}/schedstat") as f:
                    r, w, s = f.read().split()
                out[int(tid)] = (int(r), int(w), int(s))
            except (OSError, ValueError):
                pass
    except OSError:
        pass
    return out


def probe(cmd: list[str], window: float, seconds: float) -> list[dict]:
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = []
    try:
        time.sleep(0.4)  # past the scene's load
        t0, idle0, prev = time.monotonic(), machine_idle_s(), tasks(p.pid)
        end = t0 + seconds
        while p.poll() is None and time.monotonic() < end:
            time.sleep(window)
            t1, idle1, cur = time.monotonic(), machine_idle_s(), tasks(p.pid)
            dt = t1 - t0
            d = {tid: tuple(c - q for c, q in zip(cur[tid], prev[tid])) for tid in cur if tid in prev}
            own = sum(v[0] for v in d.values()) / 1e9
            workers = [v for tid, v in d.items() if tid != p.pid]
            if workers and dt > 0:
                w = max(workers, key=lambda v: v[0] + v[1])
                others = (os.cpu_count() * dt - (idle1 - idle0)) / dt - own / dt
                rows.append({"wait_ms": w[1] / 1e6, "slices": w[2],
                             "wait_per_slice_us": w[1] / 1e3 / max(w[2], 1),
                             "own": own / dt, "others": others,
                             # the other runnable threads a fair scheduler's shares imply, with
                             # the bench's 2 participants (the pool's adaptive_extra reads this)
                             "k": others * 2 / max(own / dt, 1e-3)})
            t0, idle0, prev = t1, idle1, cur
    finally:
        if p.poll() is None:
            p.kill()
        p.wait()
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--glint", default=os.path.join(ROOT, "build", "glint"))
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--window-ms", type=float, default=20.0)
    ap.add_argument("--hog-log")
    ap.add_argument("--scenes", default="sphere128,torus")
    ap.add_argument("--verbose", action="store_true", help="print every window")
    a = ap.parse_args()
    work_dir = tempfile.TemporaryDirectory(prefix="shared_probe.")  # removed at exit
    work = work_dir.name
    torus = os.path.join(work, "torus.json")
    with open(torus, "w") as f:
        json.dump(torus_scene(1000, 500), f)
    scenes = {"sphere128": ["scenes/table_sphere.json", "--size", "128x128"],
              "sphere512": ["scenes/table_sphere.json", "--size", "512x512"],
              "knot512": ["scenes/table_knot.json", "--size", "512x512"],
              "torus": [torus]}
    print(f"shared_probe: load {load()}, windows of {a.window_ms:g} ms, {os.cpu_count()} cores",
          flush=True)
    keys = ("wait_ms", "slices", "wait_per_slice_us", "own", "others", "k")
    print("| scene | state | windows | " + " | ".join(keys) + " |")
    print("|---|---|---|" + "---|" * len(keys))
    for name in a.scenes.split(","):
        # More frames than --seconds takes; the probe stops the bench at the end.
        cmd = [a.glint, "bench", *scenes[name], "--threads", "2", "--frames", "100000",
               "--warmup-ms", "0"]
        for state in ("idle", "hog"):
            print(f"shared_probe: {name} {state} (load {load()})", file=sys.stderr, flush=True)
            if state == "hog":
                with Hog(a.hog_log):
                    rows = probe(cmd, a.window_ms / 1e3, a.seconds)
            else:
                rows = probe(cmd, a.window_ms / 1e3, a.seconds)
            if a.verbose:
                for r in rows:
                    print("  " + " ".join(f"{k}={r[k]:.2f}" for k in keys), file=sys.stderr)
            cells = []
            for k in keys:
                v = [r[k] for r in rows] or [0.0]
                cells.append(f"{statistics.median(v):.2f} ({min(v):.2f}-{max(v):.2f})")
            print(f"| {name} | {state} | {len(rows)} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
