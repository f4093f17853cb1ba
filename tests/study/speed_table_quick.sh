#!/usr/bin/env bash
# speed_table_quick.sh GLINT OUTDIR -- studies/perf/speed_table.py --quick runs every part (tiny
# meshes and sizes, one run: the numbers mean nothing) and prints every table with finite
# figures: the command that makes docs/performance.md's tables still works.
set -eu
glint=$1 out=$2
rm -rf "$out"; mkdir -p "$out"
root=$(cd "$(dirname "$0")/../.." && pwd)
python3 "$root/studies/perf/speed_table.py" --quick --glint "$glint" --out "$out" \
  --hog-log "$out/hog.log" >"$out/tables.md" 2>"$out/log"
python3 - "$out" <<'PY'
import os, re, sys
d = sys.argv[1]
md = open(os.path.join(d, "tables.md")).read()
bad = []
for title in ("Curvature against CGAL", "Time to the first image", "Frame time", "A shared machine",
              "Scale"):
    if f"### {title}" not in md:
        bad.append(f"no section '{title}'")
if re.search(r"\bnan\b|\binf\b", md):
    bad.append("a figure is not a finite number")
if not re.search(r"Growth with faces .*~ x\^-?[0-9.]+", md):
    bad.append("no growth exponents")
for svg in ("scale-faces.svg", "scale-pixels.svg"):
    p = os.path.join(d, svg)
    if not os.path.exists(p) or "<circle" not in open(p).read():
        bad.append(f"{svg} missing or empty")
# --hog-log: one line "START END UTC" for each busy loop the shared part ran (at --quick: glint
# at its default and at --threads 2, llvmpipe, and the CPU-time runs of glint and llvmpipe;
# four without llvmpipe).
hog = open(os.path.join(d, "hog.log")).read().splitlines() if os.path.exists(os.path.join(d, "hog.log")) else []
stamp = r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d"
if len(hog) < 4 or not all(re.fullmatch(f"{stamp} {stamp} UTC", h) for h in hog):
    bad.append(f"--hog-log wrote {len(hog)} lines, not four or more of START END UTC")
for b in bad:
    print("speed_table_quick:", b)
print("speed_table_quick:", "FAIL" if bad else "ok")
sys.exit(1 if bad else 0)
PY
