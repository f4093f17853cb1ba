#!/usr/bin/env python3
"""studies/perf/startup_times.py BEFORE AFTER [--runs N] -- whole-process times of glint's
everyday commands with two glint binaries (issue 17), beside OpenImageIO's idiff on the same
diff pair. Runs from the source tree (scenes/, golden/, build/meshes/); writes its inputs and
outputs under build/perf-startup/. Each command runs N times per binary, the binaries
alternating run by run (before, after, idiff, before, after, idiff, ...), after one warm-up
run each; prints the medians as a Markdown table. Timing is the wall time of the child
process (time.perf_counter around subprocess.run), output discarded."""
import os
import statistics
import subprocess
import sys
import time

def main():
    args = sys.argv[1:]
    runs = 10
    if "--runs" in args:
        i = args.index("--runs")
        runs = int(args[i + 1])
        del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    before, after = (os.path.abspath(a) for a in args)
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    os.chdir(root)
    out = os.path.join("build", "perf-startup")
    os.makedirs(out, exist_ok=True)
    a, b = os.path.join(out, "a.exr"), os.path.join(out, "b.exr")
    # Two 512x512 EXRs that differ: frames 0 and 1 of the rotating knot.
    for frame, path in ((0, a), (1, b)):
        subprocess.run([after, "render", "scenes/fig8_knot_rotating.json", "--size", "512x512",
                        "--frame", str(frame), "-o", path], check=True, stdout=subprocess.DEVNULL)
    commands = [
        ("glint --help", ["--help"], None),
        ("glint diff a.exr b.exr (512x512)", ["diff", a, b], ["idiff", a, b]),
        ("glint render scenes/table_knot.json", ["render", "scenes/table_knot.json", "-o",
                                                  os.path.join(out, "knot.exr")], None),
        ("glint golden check", ["golden", "check"], None),
        ("glint curvature build/meshes/mannequin-devil.off",
         ["curvature", "build/meshes/mannequin-devil.off"], None),
    ]
    print("| command | before | after | after / before | idiff on the same files |")
    print("|---|---:|---:|---:|---:|")
    for name, glint_args, idiff in commands:
        variants = [[before] + glint_args, [after] + glint_args] + ([idiff] if idiff else [])
        times = [[] for _ in variants]
        for v in variants:  # warm-up: page cache, dynamic loader cache
            subprocess.run(v, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(runs):
            for k, v in enumerate(variants):
                t0 = time.perf_counter()
                subprocess.run(v, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                times[k].append(time.perf_counter() - t0)
        med = [statistics.median(t) * 1000 for t in times]
        idiff_cell = f"{med[2]:.1f} ms" if idiff else ""
        print(f"| `{name}` | {med[0]:.1f} ms | {med[1]:.1f} ms | {med[1] / med[0]:.3f} | {idiff_cell} |",
              flush=True)

if __name__ == "__main__":
    main()
