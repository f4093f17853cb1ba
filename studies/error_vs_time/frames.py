"""studies/error_vs_time/frames.py -- frame renders and frame times for the study's parts 3-5
(footprint, image, work).

A configuration is a scene (a Python dict written to the part's scratch folder as JSON) and
an image size. Its errors come from one `glint render` of it (EXR with the AOVs the part
asks for, read by exr.py); its time is `glint bench`'s `frame_ms` (the median frame of one
process, after its untimed warm-up), taken `ctx.reps` times in separate processes with the
configurations interleaved (common.interleaved), so that each configuration's median, min
and max are over the same spells of the machine's speed. Bench frames draw no AOVs: the
time is that of the frame a user renders, not of the measurement's extra passes.
"""
from __future__ import annotations

import json
import os
from typing import Sequence

import common
import exr

# glint bench per timed process: the frames timed and the untimed warm-up (at least two
# frames). Quick mode keeps both small: its times are checked for being finite, not read.
# The full study's parts 3 and 4 compare configurations with each other, all after the same
# 100 ms; part 5 reports absolute frame rates beside the paper's, so it keeps bench's own
# 750 ms (cmd_bench.cpp: shorter warm-ups left the first frames on a CPU that had not been
# busy, 2-2.5x slower), as tools/timing_table.sh does.
BENCH_FRAMES = {True: 5, False: 20}
BENCH_WARMUP_MS = {True: 20, False: 100}
BENCH_WARMUP_MS_ABSOLUTE = 750


def write_scene(ctx: common.Context, name: str, scene: dict) -> str:
    """Writes the scene as ctx.work/<name>.json and returns its path."""
    path = os.path.join(ctx.work, name + ".json")
    with open(path, "w") as f:
        json.dump(scene, f, indent=1, sort_keys=True)
        f.write("\n")
    return path


def render(ctx: common.Context, scene_path: str, out_name: str, aovs: Sequence[str] = (),
           size: tuple[int, int] | None = None, channels: Sequence[str] | None = None) -> exr.Image:
    """Renders the scene (frame 0) and returns the EXR's channels (all, or `channels`)."""
    out = os.path.join(ctx.work, out_name + ".exr")
    args = ["render", scene_path, "-o", out, "--threads", str(ctx.threads)]
    if aovs:
        args += ["--aov", ",".join(aovs)]
    if size:
        args += ["--size", f"{size[0]}x{size[1]}"]
    ctx.run(args)
    im = exr.read(out)
    os.remove(out)
    if channels is not None:
        im.channels = {c: im.channel(c) for c in channels}
    return im


def warmup_ms(ctx: common.Context, absolute: bool = False) -> int:
    return BENCH_WARMUP_MS_ABSOLUTE if absolute and not ctx.quick else BENCH_WARMUP_MS[ctx.quick]


def bench_once(ctx: common.Context, scene_path: str, size: tuple[int, int] | None = None,
               absolute: bool = False) -> dict:
    """One `glint bench` process: its JSON (frame_ms, counts, highlight_regions, ...)."""
    args = ["bench", scene_path, "--threads", str(ctx.threads),
            "--frames", str(BENCH_FRAMES[ctx.quick]), "--warmup-ms", str(warmup_ms(ctx, absolute))]
    if size:
        args += ["--size", f"{size[0]}x{size[1]}"]
    return json.loads(ctx.run(args).stdout)


def bench_configs(ctx: common.Context, configs: Sequence[tuple[str, tuple[int, int] | None]],
                  absolute: bool = False) -> list[dict]:
    """Times every (scene path, size) ctx.reps times, interleaved (absolute: with bench's
    full warm-up, for times reported as frame rates). Per configuration:
    {"median", "min", "max"} of frame_ms over the repetitions, and "last": the last
    repetition's whole bench JSON (for its counts, which do not depend on the run)."""
    last: dict[int, dict] = {}

    def measure(i):
        j = bench_once(ctx, *configs[i], absolute=absolute)
        last[i] = j
        return float(j["frame_ms"])

    samples = common.interleaved(list(range(len(configs))), ctx.reps, measure)
    out = []
    for i, s in enumerate(samples):
        d = common.summarize(s)
        d["last"] = last[i]
        out.append(d)
    return out
