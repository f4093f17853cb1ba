"""studies/error_vs_time/footprint_ab.py --before BIN --after BIN [--reps N] [--threads T] --
the traced footprint's frame cost, one glint build against another: the timing table's scenes
with the most projectors (table_head, table_head2, table_mannequin) with "footprint":
"traced", 512 x 512, 2 worker threads (--threads 1: the stages' cost on one thread), timed as
the footprint part times them (frames.bench_once: glint bench's median frame after its
warm-up), the two builds alternated pair by pair. Prints per scene the
median over the pairs of after / before for the frame, and the medians of both builds' frame
and projectors_and_walk stage (where the footprint is computed). For a change to the traced
footprint's own cost (e.g. its ellipse fit), where the footprint part's table compares traced
with paper instead. Progress on stderr."""
from __future__ import annotations

import argparse
import json
import os
import statistics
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
    a = ap.parse_args()
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    work = tempfile.mkdtemp(prefix="footprint-ab-")
    bins = {"before": os.path.abspath(a.before), "after": os.path.abspath(a.after)}
    print(f"{a.threads} worker thread(s); load average at start {' '.join(open('/proc/loadavg').read().split()[:3])}")
    for n in SCENES:
        s = json.load(open(os.path.join(root, "scenes", n + ".json")))
        s.pop("comment", None)
        s["highlights"]["footprint"] = "traced"
        ctx0 = common.Context(glint=bins["before"], root=root, build=os.path.join(root, "build"),
                              work=work, quick=False, reps=1, threads=a.threads)
        path = frames.write_scene(ctx0, f"ab-{n}", s)
        res: dict[str, list[tuple[float, float]]] = {k: [] for k in bins}
        for i in range(a.reps):
            for k, b in bins.items():
                ctx = common.Context(glint=b, root=root, build=os.path.join(root, "build"), work=work,
                                     quick=False, reps=1, threads=a.threads)
                j = frames.bench_once(ctx, path, (512, 512))
                res[k].append((float(j["frame_ms"]), float(j["stages_ms"]["projectors_and_walk"])))
            print(f"footprint_ab: {n}: pair {i + 1} of {a.reps}", file=sys.stderr, flush=True)
        ratio = statistics.median(x[0] / y[0] for x, y in zip(res["after"], res["before"]))
        med = {k: (statistics.median(v[0] for v in r), statistics.median(v[1] for v in r))
               for k, r in res.items()}
        print(f"{n}: frame after / before {ratio:.3f} (paired median of {a.reps}); frame ms "
              f"{med['before'][0]:.3f} -> {med['after'][0]:.3f}; projectors_and_walk ms "
              f"{med['before'][1]:.3f} -> {med['after'][1]:.3f}", flush=True)
    print(f"load average at end {' '.join(open('/proc/loadavg').read().split()[:3])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
