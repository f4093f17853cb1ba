#!/usr/bin/env python3
"""studies/perf/knot1_state.py -- issue 27's knot1.off row (glint's frame at most 1/3 of
llvmpipe's in every run): does the ratio move with the cost of waking a sleeping thread?

    python3 studies/perf/knot1_state.py [--glint build/glint] [--build DIR] [--rounds 10]
        [--frames 200]

The same pair of programs gave 0.30 in one state of the host and 0.40 in another, llvmpipe's
frame moving 1.5x and glint's 1.17x. This VM shows no hardware counters (`perf stat`: cycles,
instructions and cache misses "not supported") and no steal time, so the host's state cannot be
read directly; what can be measured is how often each program sleeps and what a wake-up costs.

First, each program's voluntary context switches per frame (GNU time, the difference of a
--frames run and a 10-frame run over the frames between): how often its threads sleep and must
be woken. Then --rounds rounds, each: `perf bench sched pipe -T` (two threads of one process
wake each other through a pipe, 20,000 round trips: microseconds a round trip, i.e. two
wake-ups), then `glint bench` and llvmpipe (tools/llvmpipe_bench) on CGAL's knot1.off at
1024 x 1024, 2 threads each (speed_table.py's frames part's scene). Printed: a row a round and
the rank correlation (Spearman) of each frame, and of the ratio, with the wake-up cost. Progress
on stderr; the load average before and after.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def load() -> str:
    return " ".join(open("/proc/loadavg").read().split()[:3])


def run(cmd: list[str], env: dict | None = None) -> subprocess.CompletedProcess:
    p = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, **(env or {})})
    if p.returncode != 0:
        raise SystemExit(f"knot1_state: {' '.join(cmd)} exited {p.returncode}: {p.stderr[-400:]}")
    return p


def frame_ms(cmd: list[str], env: dict | None = None) -> float:
    return float(json.loads(run(cmd, env).stdout)["frame_ms"])


def voluntary_switches(cmd: list[str], env: dict | None = None) -> int:
    p = run(["/usr/bin/time", "-f", "VOLUNTARY %w"] + cmd, env)
    return int(re.findall(r"VOLUNTARY (\d+)", p.stderr)[-1])


def wake_us() -> float:
    out = run(["perf", "bench", "sched", "pipe", "-T", "-l", "20000"]).stdout
    return float(re.search(r"([\d.]+)\s+usecs/op", out).group(1))


def ranks(v: list[float]) -> list[float]:
    order = sorted(range(len(v)), key=lambda i: v[i])
    r = [0.0] * len(v)
    for k, i in enumerate(order):
        r[i] = float(k)
    return r


def spearman(x: list[float], y: list[float]) -> float:
    rx, ry = ranks(x), ranks(y)
    mx, my = statistics.fmean(rx), statistics.fmean(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx = sum((a - mx) ** 2 for a in rx)
    syy = sum((b - my) ** 2 for b in ry)
    return sxy / (sxx * syy) ** 0.5 if sxx > 0 and syy > 0 else float("nan")


def knot1_scene(mesh: str) -> dict:
    """speed_table.py's frames part's knot1.off scene (1024 x 1024, Phong, one light)."""
    return {"image": {"width": 1024, "height": 1024},
            "camera": {"position": [0, 0, 2.2], "target": [0, 0, 0], "up": [0, 1, 0],
                       "fov": 45, "near": 0.1, "far": 100},
            "lights": [{"type": "directional", "direction": [1, 1, 1]}],
            "material": {"shading": "phong", "albedo": [0.8, 0.3, 0.2], "ka": 0.1, "kd": 0.7,
                         "ks": 0.5, "shininess": 40},
            "mesh": {"file": mesh}}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--glint", default=os.path.join(ROOT, "build", "glint"))
    ap.add_argument("--build", help="folder with meshes/ and tools/llvmpipe_bench "
                    "(default: the folder of --glint)")
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--frames", type=int, default=200)
    a = ap.parse_args()
    build = os.path.abspath(a.build) if a.build else os.path.dirname(os.path.abspath(a.glint))
    llvmpipe = os.path.join(build, "tools", "llvmpipe_bench")
    mesh = os.path.join(build, "meshes", "knot1.off")
    for path in (a.glint, llvmpipe, mesh):
        if not os.path.exists(path):
            raise SystemExit(f"knot1_state: {path}: no such file")
    if a.frames <= 10:
        raise SystemExit("knot1_state: --frames must be above 10")
    if a.rounds < 2:
        raise SystemExit("knot1_state: --rounds must be 2 or more (a rank correlation)")
    scene_dir = tempfile.TemporaryDirectory(prefix="knot1_state.")  # removed at exit
    scene = os.path.join(scene_dir.name, "knot1.json")
    with open(scene, "w") as f:
        json.dump(knot1_scene(mesh), f)
    lp_env = {"LP_NUM_THREADS": "2"}

    def glint_cmd(n: int) -> list[str]:
        return [a.glint, "bench", scene, "--threads", "2", "--frames", str(n), "--warmup-ms", "0"]

    def llvmpipe_cmd(n: int) -> list[str]:
        return [llvmpipe, "--scene", scene, "--size", "1024x1024", "--frames", str(n)]

    start = load()
    print("knot1_state: context switches", file=sys.stderr, flush=True)
    per_frame = {}
    for who, cmd, env in (("glint", glint_cmd, None), ("llvmpipe", llvmpipe_cmd, lp_env)):
        few, many = voluntary_switches(cmd(10), env), voluntary_switches(cmd(a.frames), env)
        per_frame[who] = (many - few) / (a.frames - 10)
    rows = []
    for r in range(a.rounds):
        print(f"knot1_state: round {r + 1}/{a.rounds} (load {load()})", file=sys.stderr, flush=True)
        w = wake_us()
        g = frame_ms(glint_cmd(a.frames))
        lp = frame_ms(llvmpipe_cmd(a.frames), lp_env)
        rows.append((w, g, lp, g / lp))
    print(f"CGAL's knot1.off at 1024 x 1024, 2 threads each, {a.frames} frames a run, {a.rounds} "
          f"rounds; load {start} at the start, {load()} at the end.\n")
    print(f"Voluntary context switches a frame: glint {per_frame['glint']:.2f}, llvmpipe "
          f"{per_frame['llvmpipe']:.2f}.\n")
    print("| round | wake-up round trip us | glint ms | llvmpipe ms | glint / llvmpipe |")
    print("|---|---|---|---|---|")
    for i, (w, g, lp, q) in enumerate(rows):
        print(f"| {i + 1} | {w:.2f} | {g:.3f} | {lp:.3f} | {q:.3f} |")
    cols = list(zip(*rows))
    print(f"\nRank correlation with the wake-up round trip: glint's frame "
          f"{spearman(list(cols[0]), list(cols[1])):+.2f}, llvmpipe's "
          f"{spearman(list(cols[0]), list(cols[2])):+.2f}, the ratio "
          f"{spearman(list(cols[0]), list(cols[3])):+.2f}; runs at most 1/3: "
          f"{sum(q <= 1 / 3 for q in cols[3])} of {len(rows)}.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
