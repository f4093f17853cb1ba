#!/usr/bin/env python3
"""studies/perf/speed_table.py -- every figure of issue 27 ("fast where it is slow today"), from one
command: the tables docs/performance.md shows, and its log-log plots.

    python3 studies/perf/speed_table.py [--glint build/glint] [--baseline OLD_GLINT] [--runs 5]
        [--parts curvature,first-image,frames,shared,scale] [--out docs/performance] [--quick]
        [--build DIR]   (meshes/ and tools/llvmpipe_bench; default: the folder of --glint)
        [--oversubscribe 3,4] [--hog-log FILE]   (the shared part: see below)

Parts (each a Markdown section on stdout; progress on stderr):
  curvature    `glint curvature MESH --compare cgal --jet-degree 2 --threads 2` on the scanned
               models (armadillo, bunny00, mannequin-devil: build/meshes): glint's estimate,
               CGAL's degree-2 jet fit and their ratio, per run; the 1M-face torus's estimate
               and whole process.
  first-image  `glint render` of the 1M-face torus knot with highlights at 1024 x 1024, whole
               process (load or generation, adjacency, curvature, first frame, the EXR written),
               wall time and peak memory; procedural and read from an OFF file; and the stages
               of `glint bench --frames 1`.
  frames       `glint bench --threads 2` on the paper's timing-table scenes at 512 x 512 (FPS
               against the paper's GeForce 7800), the sphere at 128 x 128, and CGAL's knots
               (knot.off, knot1.off, knot2.off)
               at 1024 x 1024 against Mesa llvmpipe's frame (tools/llvmpipe_bench, 2 threads).
  shared       the 1M-face torus at 1024 x 1024 (base pass, each build's default thread count:
               glint's adaptive pool, one thread a core idle) with one core taken by another
               process (a busy loop) against the same frame without it, glint, baseline and
               llvmpipe (2 threads), runs alternating; glint also fixed at 2 (`--threads 2`)
               and at the --oversubscribe thread counts (default none); with each, the
               threads its runs used (`glint bench`'s threads_mean). --hog-log appends each
               busy loop's window to FILE ("START END UTC"), for others measuring on the
               same machine.
  scale        frame time, preprocessing time and peak memory against faces (the torus knot,
               2,880 to 1,000,000 faces, 1024 x 1024) and pixels (256^2 to 4096^2, 46,080
               faces), beside llvmpipe's frame; least-squares growth exponents; SVG plots.

Every timing is the median of --runs runs (ranges beside), runs of the things compared
alternating (glint, baseline, llvmpipe, ...) so that the machine's swings hit all alike; the
load average is printed with every table. With --baseline, the same measurements of an older
build run in the same alternation and each table gains its column and the paired ratio.
--quick: one run, small meshes and sizes, for the smoke test (ctest "perf: speed_table
--quick"); its numbers mean nothing.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "studies", "error_vs_time"))
import common  # noqa: E402  (studies/error_vs_time/common.py: Markdown tables, log-log SVG)

# The paper's Table 1 (GeForce 7800): frames per second (docs/highlights.md, "Timing table").
PAPER_FPS = {"sphere": 2164, "knot6": 808, "knot": 750, "head": 418, "head2": 418, "mannequin": 147}


def log(msg: str) -> None:
    print(f"speed_table: {msg}", file=sys.stderr, flush=True)


def load() -> str:
    return " ".join(open("/proc/loadavg").read().split()[:3])


def run_process(cmd: list[str], env: dict | None = None) -> tuple[float, float, str]:
    """(wall seconds, 0, stdout) of one process; raises with its stderr when it fails."""
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, **(env or {})})
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[:400]}")
    return wall, 0.0, p.stdout


def run_measured(cmd: list[str], env: dict | None = None) -> tuple[float, float, str]:
    """Like run_process, with the process's peak resident set in MiB, as GNU time reports it
    (/usr/bin/time -f %M): not this script's own ru_maxrss of the child, which Linux carries
    over exec from the forking process (this script's own peak, once it has read a large
    mesh)."""
    wall, rss, _, out = run_timed(cmd, env)
    return wall, rss, out


def run_timed(cmd: list[str], env: dict | None = None) -> tuple[float, float, float, str]:
    """(wall seconds, peak resident set MiB, CPU seconds: user + system, stdout) of one
    process, the peak and CPU as GNU time reports them. On a loaded machine the CPU time is
    the steadier figure: the wall time counts the waits for a core."""
    t0 = time.perf_counter()
    p = subprocess.run(["/usr/bin/time", "-f", "glint-peak-kb %M cpu %U %S", *cmd],
                       capture_output=True, text=True, env={**os.environ, **(env or {})})
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[:400]}")
    m = re.findall(r"glint-peak-kb ([0-9]+) cpu ([0-9.]+) ([0-9.]+)", p.stderr)
    if not m:
        raise RuntimeError(f"/usr/bin/time gave no peak for {' '.join(cmd)}")
    kb, user, system = m[-1]
    return wall, int(kb) / 1024.0, float(user) + float(system), p.stdout


def med(v: list[float]) -> float:
    return statistics.median(v) if v else float("nan")


def rng(v: list[float], f: str = "{:.3f}") -> str:
    return (f.format(min(v)) + "-" + f.format(max(v))) if v else ""


def fmt_ms(v: list[float]) -> str:
    return f"{med(v):.3f} ({rng(v)})"


def slope(xs: list[float], ys: list[float]) -> float:
    """Least-squares slope of log y against log x: the growth exponent."""
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = statistics.fmean(lx), statistics.fmean(ly)
    sxx = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx if sxx > 0 else float("nan")


def autogroup() -> str:
    """How the kernel weighs the busy loop against the benchmark: with autogroups on, by
    session, so one started in the benchmark's session shares its weight."""
    try:
        with open("/proc/sys/kernel/sched_autogroup_enabled") as f:
            return "; the kernel's autogroups are " + ("on" if f.read().strip() == "1" else "off")
    except OSError:
        return ""


class Hog:
    """Another process taking one core: a busy loop, started and stopped around a run, and
    under `timeout`, so that it ends within two minutes even if this script is killed. With
    `log`, each window is appended to that file as a line "START END UTC" (ISO times), so that
    others measuring on the same machine can discard what they timed meanwhile."""

    def __init__(self, log: str | None = None):
        self.log = log

    @staticmethod
    def utc() -> str:
        return time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime())

    def __enter__(self):
        self.start = self.utc()
        # Its own process group, not its own session (with the kernel's autogroups a new
        # session would weigh the loop against all of the benchmark's threads together, not
        # against each): killing the group ends `timeout` and the loop alike, where killing
        # `timeout` alone would leave the loop running.
        self.p = subprocess.Popen(["timeout", "120", sys.executable, "-c", "while True: pass"],
                                  process_group=0)
        time.sleep(0.3)  # let it reach its loop
        return self

    def __exit__(self, *exc):
        try:
            os.killpg(self.p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.p.wait()
        if self.log:
            with open(self.log, "a") as f:
                f.write(f"{self.start} {self.utc()} UTC\n")


class Ctx:
    def __init__(self, a):
        self.glint = os.path.abspath(a.glint)
        self.baseline = os.path.abspath(a.baseline) if a.baseline else None
        self.runs = 1 if a.quick else a.runs
        self.quick = a.quick
        self.oversubscribe = [int(t) for t in a.oversubscribe.split(",") if t]
        self.hog_log = a.hog_log
        self.build = os.path.abspath(a.build) if a.build else os.path.dirname(self.glint)
        self.meshes = os.path.join(self.build, "meshes")
        self.llvmpipe = os.path.join(self.build, "tools", "llvmpipe_bench")
        if not os.access(self.llvmpipe, os.X_OK):
            self.llvmpipe = None
        self.work = tempfile.mkdtemp(prefix="speed_table.")
        self.bench_meshes = os.path.join(self.build, "bench-meshes")

    def bins(self) -> list[tuple[str, str]]:
        return [("glint", self.glint)] + ([("baseline", self.baseline)] if self.baseline else [])

    def scene(self, name: str, d: dict) -> str:
        path = os.path.join(self.work, name + ".json")
        with open(path, "w") as f:
            json.dump(d, f)
        return path

    def bench(self, binary: str, scene: str, size: str | None = None, frames: int = 20,
              warmup_ms: int = 300, threads: int | None = 2) -> dict:
        # threads None: the binary's default (no --threads; since share6 an adaptive pool).
        cmd = [binary, "bench", scene] + (["--threads", str(threads)] if threads else []) + [
            "--frames", str(2 if self.quick else frames), "--warmup-ms",
            str(0 if self.quick else warmup_ms)]
        if size:
            cmd += ["--size", size]
        return json.loads(run_process(cmd)[2])

    def llvmpipe_ms(self, scene: str, size: str, frames: int = 20) -> float | None:
        if not self.llvmpipe:
            return None
        cmd = [self.llvmpipe, "--scene", scene, "--size", size, "--frames", str(2 if self.quick else frames)]
        out = run_process(cmd, env={"LP_NUM_THREADS": "2"})[2]
        return json.loads(out)["frame_ms"]


# Scenes ------------------------------------------------------------------------------------

CAMERA_KNOT = {"position": [0, 0, 5.2], "fov": 45}
LIGHTS = [{"type": "directional", "direction": [1, 1, 1]}]
PHONG_HL = {"shading": "phong", "albedo": [0.8, 0.3, 0.2], "ka": 0.1, "kd": 0.7, "ks": 0.0}
PHONG = {"shading": "phong", "albedo": [0.8, 0.3, 0.2], "ka": 0.1, "kd": 0.7, "ks": 0.5,
         "shininess": 40}


def knot_scene(u: int, v: int, highlights: bool, mesh: dict | None = None) -> dict:
    d = {"image": {"width": 1024, "height": 1024}, "camera": CAMERA_KNOT, "lights": LIGHTS,
         "material": PHONG_HL if highlights else PHONG,
         "mesh": mesh or {"procedural": "torus_knot", "resolution_u": u, "resolution_v": v}}
    if highlights:
        d["highlights"] = {"texture": "circle"}
    return d


def torus_scene(u: int, v: int) -> dict:
    return {"image": {"width": 1024, "height": 1024},
            "camera": {"position": [0, 1.5, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov": 45},
            "lights": LIGHTS, "material": PHONG,
            "mesh": {"procedural": "torus", "resolution_u": u, "resolution_v": v}}


# Parts ----------------------------------------------------------------------------------------

def part_curvature(ctx: Ctx) -> str:
    meshes = ["armadillo.off"] if ctx.quick else ["armadillo.off", "bunny00.off", "mannequin-devil.off"]
    rows = []
    start = load()
    for m in meshes:
        path = os.path.join(ctx.meshes, m)
        res = {name: {"glint": [], "cgal": [], "ratio": []} for name, _ in ctx.bins()}
        faces = ""
        for r in range(ctx.runs):
            for name, b in ctx.bins():
                log(f"curvature {m} {name} run {r + 1}/{ctx.runs}")
                out = run_process([b, "curvature", path, "--compare", "cgal", "--jet-degree", "2",
                                   "--threads", "2"])[2]
                g = float(re.search(r"glint tensor: ([0-9.]+) s", out).group(1))
                c = float(re.search(r"degree 2: ([0-9.]+) s", out).group(1))
                faces = re.search(r"vertices, ([0-9]+) triangles", out).group(1)
                res[name]["glint"].append(g)
                res[name]["cgal"].append(c)
                res[name]["ratio"].append(c / g)
        row = [m, f"{int(faces):,}", fmt_ms(res["glint"]["glint"]), fmt_ms(res["glint"]["cgal"]),
               f"{med(res['glint']['ratio']):.1f} ({rng(res['glint']['ratio'], '{:.1f}')})"]
        if ctx.baseline:
            b = res["baseline"]
            row += [fmt_ms(b["glint"]), f"{med(b['ratio']):.1f}",
                    f"{med([x / y for x, y in zip(res['glint']['glint'], b['glint'])]):.3f}"]
        rows.append(row)
    hdr = ["mesh", "faces", "glint estimate s", "CGAL degree 2 s", "CGAL / glint"]
    if ctx.baseline:
        hdr += ["baseline estimate s", "baseline CGAL / glint", "glint / baseline (paired)"]
    md = [f"### Curvature against CGAL (load {start} at the start, {load()} at the end)\n",
          f"`glint curvature MESH --compare cgal --jet-degree 2 --threads 2`, {ctx.runs} runs each; "
          "times from glint's own timers around the estimate and around CGAL's fit, one process "
          "for both (median, range); ratios per run.\n", common.md_table(hdr, rows)]
    # The 1M-face torus: estimate and whole process.
    u, v = (100, 50) if ctx.quick else (1000, 500)
    res = {name: {"est": [], "wall": []} for name, _ in ctx.bins()}
    for r in range(ctx.runs):
        for name, b in ctx.bins():
            log(f"curvature torus {u}x{v} {name} run {r + 1}/{ctx.runs}")
            wall, _, out = run_process([b, "curvature", "procedural:torus", "--resolution", f"{u}x{v}",
                                        "--threads", "2"])
            res[name]["est"].append(float(re.search(r", ([0-9.]+) s on 2 threads", out).group(1)))
            res[name]["wall"].append(wall)
    hdr = ["mesh", "faces", "glint estimate s", "whole `glint curvature` s"]
    row = [f"procedural:torus {u}x{v}", f"{2 * u * v:,}", fmt_ms(res["glint"]["est"]),
           fmt_ms(res["glint"]["wall"])]
    if ctx.baseline:
        hdr += ["baseline estimate s", "baseline whole s"]
        row += [fmt_ms(res["baseline"]["est"]), fmt_ms(res["baseline"]["wall"])]
    md += [f"\nThe torus (load {load()}):\n", common.md_table(hdr, [row])]
    return "\n".join(md)


def part_first_image(ctx: Ctx) -> str:
    u, v = (100, 50) if ctx.quick else (1000, 500)
    start = load()
    proc = ctx.scene("knot-first", knot_scene(u, v, True))
    # In a process of its own: reading the mesh back would grow this one by hundreds of MiB.
    off = run_process([sys.executable, os.path.join(HERE, "bench_meshes.py"), "--glint", ctx.glint,
                       "--out", ctx.bench_meshes, f"torus_knot-{u}x{v}"])[2].strip()
    from_file = ctx.scene("knot-first-off", knot_scene(u, v, True, {"file": off}))
    rows = []
    for label, scene in (("procedural", proc), ("OFF file", from_file)):
        res = {name: {"wall": [], "rss": [], "cpu": []} for name, _ in ctx.bins()}
        for r in range(ctx.runs):
            for name, b in ctx.bins():
                log(f"first image {label} {name} run {r + 1}/{ctx.runs}")
                wall, rss, cpu, _ = run_timed([b, "render", scene, "-o",
                                               os.path.join(ctx.work, "first.exr"), "--threads", "2"])
                res[name]["wall"].append(wall)
                res[name]["rss"].append(rss)
                res[name]["cpu"].append(cpu)
        g = res["glint"]
        row = [label, f"{2 * u * v:,}", fmt_ms(g["wall"]), fmt_ms(g["cpu"]), f"{med(g['rss']):.0f}"]
        if ctx.baseline:
            b = res["baseline"]
            row += [fmt_ms(b["wall"]), fmt_ms(b["cpu"]), f"{med(b['rss']):.0f}",
                    f"{med([x / y for x, y in zip(g['wall'], b['wall'])]):.3f}",
                    f"{med([x / y for x, y in zip(g['cpu'], b['cpu'])]):.3f}"]
        rows.append(row)
    hdr = ["mesh", "faces", "glint render s (to the EXR)", "CPU s (user + sys)", "peak MiB"]
    if ctx.baseline:
        hdr += ["baseline s", "baseline CPU s", "baseline peak MiB", "glint / baseline s (paired)",
                "glint / baseline CPU (paired)"]
    # The stages, from one bench run each.
    stages = []
    for name, b in ctx.bins():
        for label, scene in (("procedural", proc), ("OFF file", from_file)):
            d = json.loads(run_process([b, "bench", scene, "--threads", "2", "--frames", "1",
                                        "--warmup-ms", "0"])[2])
            ps = d.get("preprocess_stages_ms", {})
            stages.append([name, label, f"{d['load_ms']:.0f}", f"{ps.get('adjacency', 0):.0f}",
                           f"{ps.get('curvature', 0):.0f}", f"{d['frame_ms']:.0f}"])
    return "\n".join([
        f"### Time to the first image (load {start} at the start, {load()} at the end)\n",
        f"`glint render KNOT.json -o OUT.exr --threads 2`: the (2, 3) torus knot at {u} x {v} x 2 "
        "faces with circle highlights, 1024 x 1024; the whole process (the mesh generated, or "
        "read from an OFF file that studies/perf/bench_meshes.py writes; adjacency; curvature; the "
        f"first frame; the EXR written), {ctx.runs} runs, glint and baseline alternating; CPU: the "
        "process's user + system time; peak memory: its maximum resident set.\n",
        common.md_table(hdr, rows),
        "\nStages (`glint bench --frames 1 --warmup-ms 0`, one run; ms):\n",
        common.md_table(["build", "mesh", "load", "adjacency", "curvature", "frame (the first)"], stages)])


def part_frames(ctx: Ctx) -> str:
    start = load()
    scenes = ["sphere"] if ctx.quick else ["sphere", "knot6", "knot", "head", "head2", "mannequin"]
    cases = [(s, os.path.join(ROOT, "scenes", f"table_{s}.json"), "512x512") for s in scenes]
    cases.append(("sphere", os.path.join(ROOT, "scenes", "table_sphere.json"), "128x128"))
    res: dict = {}
    for r in range(ctx.runs):
        for name, b in ctx.bins():
            for label, scene, size in cases:
                log(f"frames {label} {size} {name} run {r + 1}/{ctx.runs}")
                res.setdefault((label, size, name), []).append(ctx.bench(b, scene, size, frames=50)["frame_ms"])
    rows = []
    for label, _, size in cases:
        v = res[(label, size, "glint")]
        paper = PAPER_FPS[label]
        row = [label, size, fmt_ms(v), f"{1000 / med(v):.0f}",
               f"{paper}" if size == "512x512" else "",
               f"{sum(1000 / x > paper for x in v)} of {len(v)}" if size == "512x512" else ""]
        if ctx.baseline:
            bv = res[(label, size, "baseline")]
            row += [fmt_ms(bv), f"{med([x / y for x, y in zip(v, bv)]):.3f}"]
        rows.append(row)
    hdr = ["scene", "size", "frame ms", "FPS", "paper FPS", "runs beating it"]
    if ctx.baseline:
        hdr += ["baseline ms", "glint / baseline (paired)"]
    md = [f"### Frame time: the paper's table and the fixed cost (load {start} at the start, {load()} at the end)\n",
          f"`glint bench SCENE --size S --threads 2 --frames 50 --warmup-ms 300`, {ctx.runs} runs "
          "(median of each run's median frame; range of the runs).\n", common.md_table(hdr, rows)]
    # Where the fixed cost goes: the 128 x 128 sphere's stages (`glint bench`'s stages_ms) on 1
    # and 2 threads, runs alternating.
    stages: dict = {}
    sphere = os.path.join(ROOT, "scenes", "table_sphere.json")
    for r in range(ctx.runs):
        for threads in (1, 2):
            log(f"fixed cost, {threads} thread(s), run {r + 1}/{ctx.runs}")
            d = ctx.bench(ctx.glint, sphere, "128x128", frames=200, threads=threads)
            stages.setdefault((threads, "frame"), []).append(d["frame_ms"])
            for k, v in d["stages_ms"].items():
                stages.setdefault((threads, k), []).append(v)
    names = ["frame"] + [k for k in d["stages_ms"] if max(stages[(1, k)]) > 0.0005]
    md += [f"\nWhere the sphere's frame at 128 x 128 goes (`glint bench scenes/table_sphere.json --size "
           f"128x128 --frames 200 --threads T`, the stages `glint bench` times, ms a frame; "
           f"{ctx.runs} alternating runs, load {load()}; specular_points holds halfway_per_vertex, "
           "point_search and the principal frames' check, projectors_and_walk follows it; "
           "base_pass holds vertex, setup and "
           "raster_and_shade, which covers every pass's tiles):\n",
           common.md_table(["stage", "1 thread ms", "2 threads ms"],
                           [[k, fmt_ms(stages[(1, k)]), fmt_ms(stages[(2, k)])] for k in names])]
    # CGAL's three knots at 1024 x 1024 against llvmpipe: the issue's "hidden knot.off" may be
    # any of them (knot.off 4,160 faces, knot1.off 6,400, knot2.off 11,520; build/meshes).
    knots = [("knot.off", "4,160"), ("knot1.off", "6,400"), ("knot2.off", "11,520")]
    scenes = {m: ctx.scene(m.replace(".off", ""),
                           {"image": {"width": 1024, "height": 1024},
                            "camera": {"position": [0, 0, 2.2], "target": [0, 0, 0], "up": [0, 1, 0],
                                       "fov": 45, "near": 0.1, "far": 100},
                            "lights": LIGHTS, "material": PHONG,
                            "mesh": {"file": os.path.join(ctx.meshes, m)}})
              for m, _ in knots}
    if ctx.llvmpipe:
        g = {m: [] for m, _ in knots}
        l = {m: [] for m, _ in knots}
        ratio = {m: [] for m, _ in knots}
        for r in range(ctx.runs):
            for m, _ in knots:  # each run: every knot, llvmpipe then glint
                log(f"{m} against llvmpipe run {r + 1}/{ctx.runs}")
                lp = ctx.llvmpipe_ms(scenes[m], "1024x1024")
                gl = ctx.bench(ctx.glint, scenes[m], "1024x1024")["frame_ms"]
                g[m].append(gl)
                l[m].append(lp)
                ratio[m].append(gl / lp)
        md += [f"\nCGAL's knots (data/meshes/knot.off, knot1.off, knot2.off), 1024 x 1024, base pass "
               f"(Blinn-Phong), 2 threads (`LP_NUM_THREADS=2` for llvmpipe), {ctx.runs} alternating "
               f"runs (load {load()}):\n",
               common.md_table(["mesh", "faces", "glint frame ms", "llvmpipe frame ms",
                                "glint / llvmpipe (per run)", "runs at most 1/3"],
                               [[m, faces, fmt_ms(g[m]), fmt_ms(l[m]),
                                 f"{med(ratio[m]):.3f} ({rng(ratio[m])})",
                                 f"{sum(x <= 1 / 3 for x in ratio[m])} of {len(ratio[m])}"]
                                for m, faces in knots])]
    return "\n".join(md)


def part_shared(ctx: Ctx) -> str:
    u, v = (100, 50) if ctx.quick else (1000, 500)
    scene = ctx.scene("torus-shared", torus_scene(u, v))
    start = load()
    # Goal 4 is the user's frame: each build at its default thread count (no --threads). On 2
    # cores the baseline's (942d3c7's) default is 2 threads; glint's is the adaptive pool (one
    # thread a core while the machine is idle, up to 2 standby threads more while a core is
    # taken: include/glint/core/parallel.h). "glint, --threads 2" is the fixed pool at the
    # cores, today's code path with --threads. With the loop, T threads of glint and the loop
    # share two cores, so a fair scheduler gives glint 2 T / (T + 1) cores instead of 4/3 --
    # 1.5 at T = 3, 1.6 at T = 4 -- if the chunks, handed out dynamically, keep every thread
    # busy; idle, extra threads cost their switches. --oversubscribe adds fixed counts.
    who_all = [("glint", ctx.glint, None)] + (
        [("baseline", ctx.baseline, None)] if ctx.baseline else []) + [
        ("glint, --threads 2", ctx.glint, 2)] + [
        (f"glint, --threads {t}", ctx.glint, t) for t in ctx.oversubscribe]
    names = [w for w, _, _ in who_all] + ["llvmpipe"]
    res = {f"{w} {k}": [] for w in names for k in ("idle", "hog")}
    used = {f"{w} {k}": [] for w, _, _ in who_all for k in ("idle", "hog")}  # threads_mean
    # The CPU time of a frame (user + system) and the cores it had: the difference of two runs
    # of 10 and 40 frames under GNU time (the same start, load, warm-up and exit in both) over
    # the 30 frames, and that over the frame time. A frame that is parallel throughout keeps
    # its two threads busy (2 cores); with a third busy thread (the loop) on two cores a fair
    # scheduler gives each thread 2/3 of a core, so such a frame gets 4/3 and takes 1.5x its
    # idle time, while a frame that is partly serial loses less (its serial part shares no
    # core). glint (its default) and llvmpipe.
    few, many = 10, 40
    cpu = {f"{w} {k}": [] for w in ("glint", "llvmpipe") for k in ("idle", "hog")}
    cores = {k: [] for k in cpu}

    def cpu_and_cores(who: str, key: str) -> None:
        if who == "llvmpipe" and not ctx.llvmpipe:
            return
        c, f = [], 0.0
        for frames in (few, many):
            n = str(2 if ctx.quick else frames)
            if who == "glint":
                cmd = [ctx.glint, "bench", scene, "--frames", n,
                       "--warmup-ms", str(0 if ctx.quick else 300)]
                env = None
            else:
                cmd = [ctx.llvmpipe, "--scene", scene, "--size", "1024x1024", "--frames", n]
                env = {"LP_NUM_THREADS": "2"}
            _, _, seconds, out = run_timed(cmd, env)
            c.append(seconds)
            f = json.loads(out)["frame_ms"]
        per_frame = 1000 * (c[1] - c[0]) / (1 if ctx.quick else many - few)
        cpu[f"{who} {key}"].append(per_frame)
        cores[f"{who} {key}"].append(per_frame / f)

    def bench(name: str, binary: str, threads: int | None, key: str) -> None:
        d = ctx.bench(binary, scene, frames=20, threads=threads)
        res[f"{name} {key}"].append(d["frame_ms"])
        used[f"{name} {key}"].append(float(d.get("threads_mean", d.get("threads", 0))))

    for r in range(ctx.runs):
        log(f"shared run {r + 1}/{ctx.runs} (load {load()})")
        for name, b, t in who_all:
            bench(name, b, t, "idle")
            with Hog(ctx.hog_log):
                bench(name, b, t, "hog")
        if ctx.llvmpipe:
            res["llvmpipe idle"].append(ctx.llvmpipe_ms(scene, "1024x1024"))
            with Hog(ctx.hog_log):
                res["llvmpipe hog"].append(ctx.llvmpipe_ms(scene, "1024x1024"))
        for who in ("glint", "llvmpipe"):
            cpu_and_cores(who, "idle")
            with Hog(ctx.hog_log):
                cpu_and_cores(who, "hog")
    rows = []
    ref = res["glint idle"]  # goal 4's reference: glint's idle frame at its default
    for who in names:
        a, b = res[f"{who} idle"], res[f"{who} hog"]
        if a:
            per_run = [y / x for x, y in zip(a, b)]
            against = [y / x for x, y in zip(ref, b)]
            u_idle, u_hog = used.get(f"{who} idle"), used.get(f"{who} hog")
            rows.append([who, fmt_ms(a), fmt_ms(b), f"{med(b) / med(a):.2f}",
                         f"{med(per_run):.2f} ({rng(per_run, '{:.2f}')})",
                         f"{med(against):.2f} ({rng(against, '{:.2f}')})"
                         if who.startswith("glint") else "",
                         f"{sum(x <= 1.4 for x in per_run)} of {len(per_run)}",
                         f"{med(u_idle):.2f} / {med(u_hog):.2f}" if u_idle else ""])
    cpu_rows = []
    for who in ("glint", "llvmpipe"):
        if cpu[f"{who} idle"]:
            cpu_rows.append([who, fmt_ms(cpu[f"{who} idle"]),
                             f"{med(cores[f'{who} idle']):.2f} ({rng(cores[f'{who} idle'], '{:.2f}')})",
                             fmt_ms(cpu[f"{who} hog"]),
                             f"{med(cores[f'{who} hog']):.2f} ({rng(cores[f'{who} hog'], '{:.2f}')})"])
    return "\n".join([
        f"### A shared machine (load {start} at the start, {load()} at the end)\n",
        f"The torus at {u} x {v} x 2 faces, 1024 x 1024, base pass, `glint bench --frames 20 "
        "--warmup-ms 300` at each build's default thread count (glint: the adaptive pool; the "
        "baseline: one thread a core), glint also with the thread count fixed, llvmpipe at 2 "
        "threads; each run without and then with another process taking one core (`python3 -c "
        "'while True: pass'`, unpinned, started by this script: in the benchmark's "
        f"session{autogroup()}), {ctx.runs} runs. Threads used: `glint bench`'s threads_mean, the "
        "participants a pooled run of the timed frames had on average (median over runs), idle "
        "/ one core taken.\n",
        common.md_table(["renderer", "frame ms", "frame ms, one core taken", "ratio of medians",
                         "ratio per run", "one core taken / glint idle (per run)",
                         "runs at most 1.4", "threads used"], rows),
        "",
        f"The CPU time of a frame and the cores it had (GNU time's user + system over a {few}- and a "
        f"{many}-frame run, the difference per frame; over the frame time), in the same runs "
        "(glint at its default):\n",
        common.md_table(["renderer", "CPU ms a frame", "cores", "CPU ms a frame, one core taken",
                         "cores, one core taken"], cpu_rows)])


def part_scale(ctx: Ctx, out_dir: str | None) -> str:
    start = load()
    ladder = [(60, 24), (120, 48)] if ctx.quick else [(60, 24), (120, 48), (240, 96), (480, 192), (1000, 500)]
    sizes = [256, 512] if ctx.quick else [256, 512, 1024, 2048, 4096]
    fixed = (120, 48) if ctx.quick else (240, 96)
    rows_f, rows_p = [], []
    data_f, data_p = [], []
    for (u, v) in ladder:
        hl = ctx.scene(f"scale-hl-{u}", knot_scene(u, v, True))
        base = ctx.scene(f"scale-base-{u}", knot_scene(u, v, False))
        fr, fb, pre, rss, lp = [], [], [], [], []
        for r in range(ctx.runs):
            log(f"scale faces {2 * u * v} run {r + 1}/{ctx.runs}")
            d = ctx.bench(ctx.glint, hl, frames=10)
            fr.append(d["frame_ms"])
            pre.append(d["preprocess_ms"])
            fb.append(ctx.bench(ctx.glint, base, frames=10)["frame_ms"])
            rss.append(run_measured([ctx.glint, "render", hl, "-o", os.path.join(ctx.work, "s.exr"),
                                     "--threads", "2"])[1])
            l = ctx.llvmpipe_ms(base, "1024x1024", frames=10)
            if l is not None:
                lp.append(l)
        faces = 2 * u * v
        data_f.append((faces, med(fr), med(fb), med(pre), med(rss), med(lp) if lp else None))
        rows_f.append([f"{faces:,}", fmt_ms(fr), fmt_ms(fb), fmt_ms(lp) if lp else "", fmt_ms(pre),
                       f"{med(rss):.0f}"])
    for s in sizes:
        hl = ctx.scene(f"px-hl-{s}", knot_scene(*fixed, True))
        base = ctx.scene(f"px-base-{s}", knot_scene(*fixed, False))
        size = f"{s}x{s}"
        fr, fb, rss, lp = [], [], [], []
        for r in range(ctx.runs):
            log(f"scale pixels {size} run {r + 1}/{ctx.runs}")
            fr.append(ctx.bench(ctx.glint, hl, size, frames=10)["frame_ms"])
            fb.append(ctx.bench(ctx.glint, base, size, frames=10)["frame_ms"])
            rss.append(run_measured([ctx.glint, "bench", hl, "--size", size, "--frames", "1",
                                     "--warmup-ms", "0", "--threads", "2"])[1])
            l = ctx.llvmpipe_ms(base, size, frames=10)
            if l is not None:
                lp.append(l)
        data_p.append((s * s, med(fr), med(fb), None, med(rss), med(lp) if lp else None))
        rows_p.append([size, fmt_ms(fr), fmt_ms(fb), fmt_ms(lp) if lp else "", f"{med(rss):.0f}"])

    def exps(data, cols):
        out = []
        for name, i in cols:
            pts = [(d[0], d[i]) for d in data if d[i] is not None and d[i] > 0]
            if len(pts) >= 2:
                out.append(f"{name} ~ x^{slope([p[0] for p in pts], [p[1] for p in pts]):.2f}")
        return "; ".join(out)

    ef = exps(data_f, [("glint frame (highlights)", 1), ("glint frame (base)", 2),
                       ("llvmpipe frame", 5), ("preprocessing", 3), ("peak memory", 4)])
    ep = exps(data_p, [("glint frame (highlights)", 1), ("glint frame (base)", 2),
                       ("llvmpipe frame", 5), ("peak memory", 4)])
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)

        def series(data, i, label, kind="config"):
            return common.Series(label, [(d[0], d[i]) for d in data if d[i]], kind)
        common.write_svg(os.path.join(out_dir, "scale-faces.svg"), common.Plot(
            "scale-faces", "against faces (torus knot, 1024 x 1024, 2 threads)", "faces",
            "ms (frame, preprocessing) and MiB (peak memory)",
            [series(data_f, 1, "glint frame, highlights (ms)"), series(data_f, 2, "glint frame, base (ms)"),
             series(data_f, 5, "llvmpipe frame, base (ms)", "anchor"),
             series(data_f, 3, "glint preprocessing (ms)"), series(data_f, 4, "glint peak memory (MiB)")],
            front=False))
        common.write_svg(os.path.join(out_dir, "scale-pixels.svg"), common.Plot(
            "scale-pixels", f"against pixels (torus knot, {2 * fixed[0] * fixed[1]:,} faces, 2 threads)",
            "pixels", "ms (frame) and MiB (peak memory)",
            [series(data_p, 1, "glint frame, highlights (ms)"), series(data_p, 2, "glint frame, base (ms)"),
             series(data_p, 5, "llvmpipe frame, base (ms)", "anchor"),
             series(data_p, 4, "glint peak memory (MiB)")], front=False))
    return "\n".join([
        f"### Scale (load {start} at the start, {load()} at the end)\n",
        "Against faces: the (2, 3) torus knot (`procedural: torus_knot`) from 2,880 to "
        f"{2 * ladder[-1][0] * ladder[-1][1]:,} faces, 1024 x 1024, 2 threads. Frame: `glint bench` with "
        "circle highlights and without (the base pass, Blinn-Phong, as llvmpipe draws it: "
        "tools/llvmpipe_bench on the same scene, `LP_NUM_THREADS=2`); preprocessing: bench's "
        "adjacency, curvature and texture; peak memory: the maximum resident set of `glint "
        f"render` with highlights. {ctx.runs} runs each, medians (ranges).\n",
        common.md_table(["faces", "glint frame ms", "glint base frame ms", "llvmpipe frame ms",
                         "preprocessing ms", "peak MiB"], rows_f),
        f"\nGrowth with faces (least-squares slope of log against log): {ef}.\n",
        f"Against pixels: the knot at {2 * fixed[0] * fixed[1]:,} faces from 256 x 256 to "
        f"{sizes[-1]} x {sizes[-1]}; peak memory of a one-frame `glint bench`.\n",
        common.md_table(["size", "glint frame ms", "glint base frame ms", "llvmpipe frame ms", "peak MiB"],
                        rows_p),
        f"\nGrowth with pixels: {ep}.\n"])


PARTS = ["curvature", "first-image", "frames", "shared", "scale"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--glint", default=os.path.join(ROOT, "build", "glint"))
    ap.add_argument("--baseline")
    ap.add_argument("--build", help="build folder with meshes/ and tools/llvmpipe_bench "
                    "(default: the folder of --glint)")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--parts", default=",".join(PARTS))
    ap.add_argument("--out", help="folder for the plots (default: none; docs/performance for the page)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--hog-log", help="append each busy loop's window (\"START END UTC\") to this file")
    ap.add_argument("--oversubscribe", default="",
                    help="the shared part's extra fixed thread counts for glint, e.g. 3,4")
    a = ap.parse_args()
    parts = [p for p in a.parts.split(",") if p]
    bad = [p for p in parts if p not in PARTS]
    if bad:
        print(f"speed_table: unknown part(s) {bad}; parts: {PARTS}", file=sys.stderr)
        return 2
    ctx = Ctx(a)
    try:
        cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
        print(f"## Measured by `studies/perf/speed_table.py` ({cpu}, {os.cpu_count()} logical cores; "
              f"glint {ctx.glint}" + (f", baseline {ctx.baseline}" if ctx.baseline else "") +
              f"; load {load()} at the start)\n")
        t0 = time.time()
        for p in parts:
            log(f"part {p}")
            md = {"curvature": lambda: part_curvature(ctx),
                  "first-image": lambda: part_first_image(ctx),
                  "frames": lambda: part_frames(ctx),
                  "shared": lambda: part_shared(ctx),
                  "scale": lambda: part_scale(ctx, a.out)}[p]()
            print(md + "\n", flush=True)
        print(f"(took {time.time() - t0:.0f} s; load {load()} at the end)")
    finally:
        shutil.rmtree(ctx.work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
