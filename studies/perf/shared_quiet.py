#!/usr/bin/env python3
"""studies/perf/shared_quiet.py -- issue 27's goal 4 (a shared machine) measured on a machine that
others are using too: every run also measures what the rest of the machine ran meanwhile, and only
the runs in which it ran next to nothing count.

    python3 studies/perf/shared_quiet.py CONFIG... [--runs 5] [--max-others 0.15] [--max-tries 40]
        [--frames 10] [--hog-log FILE]

Each CONFIG is LABEL=GLINT[:THREADS][,ENV=VALUE...] (THREADS: `--threads`; none: the build's
default, the adaptive pool), e.g. `main=/work/tmp/base18/glint new=build/glint:4`. The 1M-face
torus of speed_table.py's "shared" part (1024 x 1024, base pass) is benched (`glint bench
--frames N --warmup-ms 300`) by every config, idle and then beside a busy loop taking one core
(speed_table.py's Hog, but stopped by SIGTERM first, so that its CPU time is counted: under
`timeout`, its process group killed when the run ends, also on error; --hog-log appends its
window), the configs alternating. Around each run the script reads
/proc/stat's first line (every core's busy time, stolen time included: what the hypervisor gave
other machines) and its children's CPU time (the bench's and the loop's, getrusage); what is left,
over the run's wall time, is the cores the rest of the machine took ("others"). A config's pair of
runs (idle, loaded) counts only when both had others <= --max-others; tries go on until every
config has --runs pairs or --max-tries tries were made. Printed: per config, over its counted
pairs, the idle frame, the loaded frame, loaded over idle per pair, loaded over the FIRST config's
median idle frame (goal 4's ratio when the first config is the user's default), how many of those
are at most 1.4, the threads the runs used, the others' cores measured and, for builds whose
bench has --pool-timing, the share of the pooled runs' wall time that was their tails (from the first
thread out of chunks to the run's end: include/glint/core/parallel.h, PoolTrace::times); every
pair, counted or not, is listed on stderr with its figures. Exits 1 when a config has no pair
counted.
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import signal
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from speed_table import Hog, load, torus_scene  # noqa: E402  (the shared part's loop, torus)


def stat_busy_s() -> float:
    """Every core's busy time since boot, in s: all of /proc/stat's first line but idle and
    iowait (steal counts as busy: another machine ran on the core)."""
    with open("/proc/stat") as f:
        cells = f.readline().split()
    ticks = [int(x) for x in cells[1:9]]
    return (sum(ticks) - ticks[3] - ticks[4]) / os.sysconf("SC_CLK_TCK")


def children_cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


class Loop(Hog):
    """speed_table.py's busy loop, stopped by SIGTERM first, so that its CPU time reaches this
    process's children (`timeout` passes it on and waits for the loop); then Hog's own end (its
    process group killed in any case, the window logged)."""

    def __exit__(self, *exc):
        try:
            self.p.send_signal(signal.SIGTERM)
            self.p.wait(timeout=5)
        except Exception:
            pass
        super().__exit__(*exc)


def parse_config(text: str) -> tuple[str, str, int | None, dict]:
    label, _, rest = text.partition("=")
    parts = rest.split(",")
    binary, _, threads = parts[0].partition(":")
    env = dict(p.split("=", 1) for p in parts[1:])
    return label, os.path.abspath(binary), int(threads) if threads else None, env


def has_pool_timing(binary: str) -> bool:
    p = subprocess.run([binary, "bench", "--help"], capture_output=True, text=True)
    return "--pool-timing" in p.stdout + p.stderr


def bench(binary: str, threads: int | None, env: dict, scene: str, frames: int) -> dict:
    cmd = [binary, "bench", scene] + (["--threads", str(threads)] if threads else []) + [
        "--frames", str(frames), "--warmup-ms", "300"] + (
        ["--pool-timing"] if has_pool_timing(binary) else [])
    p = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, **env})
    if p.returncode != 0:
        raise SystemExit(f"shared_quiet: {' '.join(cmd)} exited {p.returncode}: {p.stderr[-400:]}")
    d = json.loads(p.stdout)
    return {"frame_ms": float(d["frame_ms"]),
            "used": float(d.get("threads_mean", d.get("threads", 0))),
            "tail_ms": d.get("pool_tail_ms"), "pool_ms": d.get("pool_wall_ms")}


def measured(fn) -> tuple[dict, float]:
    """fn()'s result and the cores the rest of the machine took meanwhile."""
    b0, c0, t0 = stat_busy_s(), children_cpu_s(), time.monotonic()
    out = fn()
    b1, c1, t1 = stat_busy_s(), children_cpu_s(), time.monotonic()
    return out, max(0.0, (b1 - b0) - (c1 - c0)) / (t1 - t0)


def tails(pairs: list) -> str:
    """The share of the pooled runs' wall time that was their tails, idle / taken (builds with
    `glint bench --pool-timing`)."""
    if any(p[i]["tail_ms"] is None for p in pairs for i in (0, 1)):
        return ""
    return " / ".join(cell([p[i]["tail_ms"] / p[i]["pool_ms"] for p in pairs]) for i in (0, 1))


def cell(v: list[float], f: str = "{:.2f}") -> str:
    if not v:
        return ""
    return f"{f.format(statistics.median(v))} ({f.format(min(v))}-{f.format(max(v))})"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("configs", nargs="+")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--max-others", type=float, default=0.15)
    ap.add_argument("--max-tries", type=int, default=40)
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--hog-log")
    a = ap.parse_args()
    # Killed with SIGTERM, unwind, so that a running loop is stopped (Loop.__exit__).
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    configs = [parse_config(c) for c in a.configs]
    work_dir = tempfile.TemporaryDirectory(prefix="shared_quiet.")  # removed at exit
    work = work_dir.name
    scene = os.path.join(work, "torus.json")
    with open(scene, "w") as f:
        json.dump(torus_scene(1000, 500), f)
    kept: dict[str, list] = {c[0]: [] for c in configs}  # (idle, hog, others idle, others hog)
    start, tries = load(), 0
    while tries < a.max_tries and any(len(v) < a.runs for v in kept.values()):
        tries += 1
        line = []
        for label, binary, threads, env in configs:
            if len(kept[label]) >= a.runs:
                continue
            idle, o_idle = measured(lambda: bench(binary, threads, env, scene, a.frames))

            def loaded():
                with Loop(a.hog_log):
                    return bench(binary, threads, env, scene, a.frames)
            hog, o_hog = measured(loaded)
            ok = max(o_idle, o_hog) <= a.max_others
            if ok:
                kept[label].append((idle, hog, o_idle, o_hog))
            line.append(f"{label} {idle['frame_ms']:.1f}/{hog['frame_ms']:.1f} ms (others "
                        f"{o_idle:.2f}/{o_hog:.2f}{'' if ok else ', dropped'})")
        print(f"shared_quiet: try {tries} (load {load()}): " + "; ".join(line) + "; kept " +
              ", ".join(f"{k} {len(v)}" for k, v in kept.items()), file=sys.stderr, flush=True)
    print(f"The torus at 1000 x 500 x 2 faces, 1024 x 1024, base pass, `glint bench --frames "
          f"{a.frames} --warmup-ms 300`; each config idle and then beside a busy loop taking one "
          f"core, the configs alternating, {tries} tries; a pair of runs counts only when the rest "
          f"of the machine took at most {a.max_others} cores in both; {os.cpu_count()} logical "
          f"cores; load {start} at the start, {load()} at the end.\n")
    head = ["config", "pairs kept", "frame ms", "frame ms, one core taken",
            "taken / idle (per pair)", f"taken / median idle of {configs[0][0]}",
            "at most 1.4", "threads used, idle / taken", "others' cores, idle / taken",
            "pool tail / pool runs' time, idle / taken"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    ref_runs = [p[0]["frame_ms"] for p in kept[configs[0][0]]]
    ref = statistics.median(ref_runs) if ref_runs else float("nan")
    for label, _, _, _ in configs:
        k = kept[label]
        if not k:
            print(f"| {label} | 0 |" + " |" * (len(head) - 2))
            continue
        idle = [p[0]["frame_ms"] for p in k]
        hog = [p[1]["frame_ms"] for p in k]
        against = [y / ref for y in hog]
        print("| " + " | ".join([
            label, str(len(k)), cell(idle, "{:.1f}"), cell(hog, "{:.1f}"),
            cell([y / x for x, y in zip(idle, hog)]), cell(against),
            f"{sum(x <= 1.4 for x in against)} of {len(against)}",
            cell([p[0]["used"] for p in k]) + " / " + cell([p[1]["used"] for p in k]),
            cell([p[2] for p in k]) + " / " + cell([p[3] for p in k]),
            tails(k)]) + " |")
    return 0 if all(kept.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
