"""studies/error_vs_time/footprint_ab.py --before BIN --after BIN [--reps N] [--threads T]
[--paper] [--cpu] [--scenes A,B] [--frames N] [--meshes DIR] [--quick] -- the traced footprint's frame cost, one glint build
against another: the timing table's scenes with the most projectors (table_head, table_head2,
table_mannequin) with "footprint": "traced", 512 x 512, 2 worker threads (--threads 1: the
stages' cost on one thread), timed as the footprint part times them (frames.bench_once: glint
bench's median frame of 20 after its warm-up; --frames N: of N, steadier on a loaded machine),
the two builds alternated pair by pair. Prints per
scene the median over the pairs of after / before for the frame, and the medians of both
builds' frame and projectors_and_walk stage (where the footprint is computed). For a change to
the traced footprint's own cost (e.g. its ellipse fit), where the footprint part's table
compares traced with paper instead.

--paper also times each build with "footprint": "paper" just before its traced run and
prints each build's traced / paper ratio, paired run by run: median (min-max) over the
repetitions, and both builds' highlight fragment counts (issue 28's frame-time goal, traced at
most 1.10 x paper, measured on one build and as what a change bought). --cpu: instead of
bench's median wall-clock frame, the process's CPU time (user + sys) per frame, from the
difference between a run of N + 50 frames (--frames N, default 400) and one of 50, without
warm-up (loading, preprocessing and the first frames cancel): steadier than wall time on a
loaded machine, where preemption does not count but caches still suffer. --quick: bench's short
runs (5 frames), for the smoke test only; the figures then mean nothing. Progress on
stderr."""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
import frames  # noqa: E402

SCENES = ["table_head", "table_head2", "table_mannequin"]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--before", required=True)
    ap.add_argument("--after", required=True)
    ap.add_argument("--reps", type=int, default=11)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--paper", action="store_true", help="also time paper, for traced / paper")
    ap.add_argument("--scenes", default=",".join(SCENES), help="comma-separated, of " + ", ".join(SCENES))
    ap.add_argument("--frames", type=int, default=0, help="frames per bench run (default: the study's 20)")
    ap.add_argument("--quick", action="store_true", help="short bench runs (smoke test)")
    ap.add_argument("--cpu", action="store_true", help="per-frame CPU time instead of wall time")
    ap.add_argument("--meshes", help="GLINT_MESH_DIR for both builds (default: the environment's, "
                    "else this tree's build/meshes)")
    a = ap.parse_args()
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    # Both builds read the same meshes (a build's own default may point elsewhere).
    if a.meshes:
        os.environ["GLINT_MESH_DIR"] = os.path.abspath(a.meshes)
    os.environ.setdefault("GLINT_MESH_DIR", os.path.join(root, "build", "meshes"))
    work_dir = tempfile.TemporaryDirectory(prefix="footprint-ab-")  # removed at exit
    work = work_dir.name
    bins = {"before": os.path.abspath(a.before), "after": os.path.abspath(a.after)}
    footprints = ["paper", "traced"] if a.paper else ["traced"]
    print(f"{a.threads} worker thread(s); load average at start {' '.join(open('/proc/loadavg').read().split()[:3])}")
    for n in a.scenes.split(","):
        if n not in SCENES:
            raise SystemExit(f"footprint_ab: --scenes: unknown scene {n!r} (known: {', '.join(SCENES)})")
        s = json.load(open(os.path.join(root, "scenes", n + ".json")))
        s.pop("comment", None)
        ctx0 = common.Context(glint=bins["before"], root=root, build=os.path.join(root, "build"),
                              work=work, quick=a.quick, reps=1, threads=a.threads)
        paths = {}
        for f in footprints:
            s["highlights"]["footprint"] = f
            paths[f] = frames.write_scene(ctx0, f"ab-{n}-{f}", s)
        # res[build][footprint]: (frame ms, projectors_and_walk ms, highlight fragments) per rep
        res: dict[str, dict[str, list[tuple[float, float, float]]]] = {
            k: {f: [] for f in footprints} for k in bins}
        for i in range(a.reps):
            for k, b in bins.items():
                ctx = common.Context(glint=b, root=root, build=os.path.join(root, "build"), work=work,
                                     quick=a.quick, reps=1, threads=a.threads)
                for f in footprints:
                    if a.cpu:
                        n_frames = (a.frames or 400) if not a.quick else 5
                        used, j = {}, None
                        for count in (50, 50 + n_frames):
                            p = subprocess.Popen([b, "bench", paths[f], "--threads", str(a.threads), "--frames",
                                                  str(count), "--warmup-ms", "0", "--size", "512x512"],
                                                 stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, cwd=root)
                            out = p.stdout.read()
                            _, status, ru = os.wait4(p.pid, 0)
                            if status != 0:
                                raise SystemExit(f"footprint_ab: {b} bench {paths[f]} failed")
                            used[count], j = ru.ru_utime + ru.ru_stime, json.loads(out)
                        j["frame_ms"] = (used[50 + n_frames] - used[50]) / n_frames * 1e3
                    elif a.frames > 0:
                        j = json.loads(ctx.run(["bench", paths[f], "--threads", str(a.threads), "--frames",
                                                str(a.frames), "--warmup-ms", str(frames.warmup_ms(ctx)),
                                                "--size", "512x512"]).stdout)
                    else:
                        j = frames.bench_once(ctx, paths[f], (512, 512))
                    res[k][f].append((float(j["frame_ms"]), float(j["stages_ms"]["projectors_and_walk"]),
                                      float(j["counts"]["highlight_fragments_shaded"])))
            print(f"footprint_ab: {n}: pair {i + 1} of {a.reps}", file=sys.stderr, flush=True)
        tr = {k: r["traced"] for k, r in res.items()}
        ratios = [x[0] / y[0] for x, y in zip(tr["after"], tr["before"])]
        ratio = statistics.median(ratios)
        med = {k: (statistics.median(v[0] for v in r), statistics.median(v[1] for v in r))
               for k, r in tr.items()}
        print(f"{n}: frame after / before {ratio:.3f} (paired median of {a.reps}, "
              f"{min(ratios):.3f}-{max(ratios):.3f}); frame ms "
              f"{med['before'][0]:.3f} -> {med['after'][0]:.3f}; projectors_and_walk ms "
              f"{med['before'][1]:.3f} -> {med['after'][1]:.3f}", flush=True)
        if a.paper:
            for k in bins:
                r = [t[0] / p[0] for t, p in zip(res[k]["traced"], res[k]["paper"])]
                fr = (res[k]["paper"][0][2], res[k]["traced"][0][2])
                print(f"{n}: {k}: traced / paper {statistics.median(r):.3f} ({min(r):.3f}-{max(r):.3f}); "
                      f"frame ms paper {statistics.median(v[0] for v in res[k]['paper']):.3f}, traced "
                      f"{statistics.median(v[0] for v in res[k]['traced']):.3f}; highlight fragments "
                      f"{fr[0]:.0f} / {fr[1]:.0f}", flush=True)
    print(f"load average at end {' '.join(open('/proc/loadavg').read().split()[:3])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
