#!/usr/bin/env python3
"""studies/error_vs_time/error_vs_time.py -- the error-against-time study's driver (issue 20).

Usage: error_vs_time.py --glint BIN --out DIR [--quick] [--parts a,b] [--reps N] [--page FILE]

Runs each part (studies/error_vs_time/<part>.py, a function `run(ctx) -> common.Part`), then writes
into DIR one CSV per table (DIR/<table>.csv), one SVG per plot (DIR/<plot>.svg) and
DIR/manifest.json (every table's columns and expected configurations, which check.py holds
the CSVs to), and the page (--page, default: none) with the machine, the commit, the load
and the repetitions above the parts' sections. Progress goes to stderr.
"""
from __future__ import annotations

import argparse
import datetime
import importlib
import json
import os
import platform
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

# The page's order. Every part is required: a missing part is an error, not a skipped section.
PARTS = ["curvature", "specular", "footprint", "image", "work"]


def machine() -> str:
    model = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = ""
    try:
        for line in open("/proc/meminfo"):
            if line.startswith("MemTotal"):
                mem = f", {int(line.split()[1]) / 2**20:.0f} GiB"
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} logical cores{mem}, {platform.system()} {platform.release()}"


def commit(root: str) -> str:
    def git(*a):
        return subprocess.run(["git", "-C", root, *a], capture_output=True, text=True).stdout.strip()
    h = git("rev-parse", "--short=7", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--untracked-files=no", "--", "src", "include")
    return h + (" (with uncommitted changes in src/ or include/)" if dirty else "")


def load() -> str:
    try:
        return " ".join(open("/proc/loadavg").read().split()[:3])
    except OSError:
        return "unknown"


def previous(out: str, page: str | None, quick: bool) -> dict | None:
    """What a run of some parts keeps: the folder's manifest, each part's run record and the
    page's sections (between the <!-- part: NAME --> markers; a page written before the
    markers: its "## " sections in PARTS order, the run of its header for every part)."""
    try:
        manifest = json.load(open(os.path.join(out, "manifest.json")))
    except (OSError, ValueError):
        return None
    if manifest.get("quick") != quick:
        return None
    text = open(page).read() if page and os.path.exists(page) else ""
    sections: dict[str, str] = {}
    runs = manifest.get("runs") or {}
    plots_by_part = manifest.get("plots_by_part") or {}
    if "<!-- part: " in text:
        for name in PARTS:
            a, b = f"<!-- part: {name} -->\n", f"\n<!-- /part: {name} -->"
            if a in text and b in text:
                sections[name] = text[text.index(a) + len(a):text.index(b)]
    elif text:
        chunks = re.split(r"(?m)^(?=## )", text)
        body = [c for c in chunks if c.startswith("## ")]
        if len(body) != len(manifest.get("parts", [])):
            sys.exit(f"error_vs_time: {page} has {len(body)} sections for {len(manifest.get('parts', []))} "
                     "parts: run the whole study (no --parts)")
        for name, c in zip(manifest["parts"], body):
            sections[name] = c
        m = re.search(r"Commit: (\S+?);? run on (\S+)", text)
        l = re.search(r"Load average at start: ([^;]+); at end: ([^;]+); the study took (\d+) s", text)
        r = re.search(r"median of (\d+) runs.*?; (\d+) worker threads", text)
        legacy = {"commit": m.group(1) if m else "unknown", "date": m.group(2) if m else "unknown",
                  "load_start": l.group(1) if l else "unknown", "load_end": l.group(2) if l else "unknown",
                  "seconds": int(l.group(3)) if l else 0, "reps": int(r.group(1)) if r else manifest.get("reps"),
                  "threads": int(r.group(2)) if r else 0}
        for name in manifest.get("parts", []):
            runs.setdefault(name, legacy)
        if not plots_by_part:  # plots named after their part
            for p in manifest.get("plots", []):
                plots_by_part.setdefault(p.split("-")[0], []).append(p)
    return {"manifest": manifest, "runs": runs, "sections": sections, "plots_by_part": plots_by_part}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--glint", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--page")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--parts", default=",".join(PARTS))
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    glint = os.path.abspath(a.glint)
    build = os.path.dirname(glint)
    out = common.ensure_dir(os.path.abspath(a.out))
    parts = [p for p in a.parts.split(",") if p]
    unknown = [p for p in parts if p not in PARTS]
    if unknown:
        print(f"error_vs_time: unknown part(s) {unknown}; parts: {PARTS}", file=sys.stderr)
        return 2
    ctx = common.Context(glint=glint, root=root, build=build,
                         work=common.ensure_dir(os.path.join(out, ".work")),
                         quick=a.quick, reps=a.reps, threads=a.threads)
    started = time.time()
    load_start = load()
    results: list[common.Part] = []
    for name in parts:
        print(f"error_vs_time: part {name} ({'quick' if a.quick else 'full'}, {a.reps} reps, "
              f"load {load()})", file=sys.stderr)
        t0 = time.time()
        mod = importlib.import_module(name)
        part = mod.run(ctx)
        results.append(part)
        print(f"error_vs_time: part {name} done in {time.time() - t0:.1f} s", file=sys.stderr)
    elapsed = time.time() - started
    run = {"commit": commit(root), "date": datetime.date.today().isoformat(), "load_start": load_start,
           "load_end": load(), "seconds": round(elapsed), "reps": a.reps, "threads": a.threads}
    # A run of some parts (--parts) keeps the others' tables, plots, page sections and run
    # records from the folder's manifest and the page; a full run replaces everything.
    old = previous(out, a.page, a.quick) if set(parts) != set(PARTS) else None
    manifest = {"quick": a.quick, "reps": a.reps, "parts": [], "tables": {}, "plots": [], "runs": {},
                "plots_by_part": {}}
    sections = {}
    for name in PARTS:
        part = next((p for p in results if p.name == name), None)
        if part is not None:
            for t in part.tables:
                common.write_csv(os.path.join(out, t.name + ".csv"), t)
                manifest["tables"][t.name] = {"part": part.name, "columns": t.columns, "key": t.key,
                                              "expected": [list(map(common.fmt, k)) for k in t.expected]}
            for p in part.plots:
                common.write_svg(os.path.join(out, p.name + ".svg"), p)
            manifest["plots_by_part"][name] = [p.name for p in part.plots]
            manifest["runs"][name] = run
            sections[name] = part.markdown
        elif old is not None and name in old["runs"]:
            for t, spec in old["manifest"]["tables"].items():
                if spec["part"] == name:
                    manifest["tables"][t] = spec
            manifest["plots_by_part"][name] = old["plots_by_part"].get(name, [])
            manifest["runs"][name] = old["runs"][name]
            sections[name] = old["sections"].get(name)
        else:
            continue
        manifest["parts"].append(name)
        manifest["plots"] += manifest["plots_by_part"][name]
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=1)
        f.write("\n")
    if a.page:
        rel = os.path.relpath(out, os.path.dirname(os.path.abspath(a.page)))
        distinct = []
        for name in manifest["parts"]:
            r = manifest["runs"][name]
            for d in distinct:
                if d[0] == r:
                    d[1].append(name)
                    break
            else:
                distinct.append((r, [name]))
        head = [
            "# Error against run time: what each knob buys and what it costs",
            "",
            "Generated by `tools/error_vs_time.sh` (do not edit by hand: the next run rewrites this",
            "page, its CSV files and its plots; `--parts a,b` rewrites those parts' sections and",
            "keeps the others'). Every error and every time of a section was measured in the same",
            "run (the runs below). Each plot is error (log) against time (log), one point per",
            "configuration; the dashed line is the Pareto front (no other configuration is both",
            "faster and more accurate), the ringed red point is the current default, squares and",
            "triangles are anchors (the peer library, the paper).",
            "",
            f"- Machine: {machine()}",
        ]
        for r, names in distinct:
            head.append(f"- {', '.join(names)}: commit {r['commit']}, run on {r['date']}; load average "
                        f"at start {r['load_start']}, at end {r['load_end']}; took {r['seconds']} s; every "
                        f"time the median of {r['reps']} runs (range in the CSV files), configurations "
                        f"interleaved; {r['threads']} worker threads")
        head += [f"- Tables: {', '.join(f'[{t}.csv]({rel}/{t}.csv)' for t in manifest['tables'])}", ""]
        with open(a.page, "w") as f:
            f.write("\n".join(head) + "\n")
            for name in manifest["parts"]:
                text = sections[name]
                if text is None:
                    continue
                if name in {p.name for p in results}:
                    text = text.replace("{plots}", rel)
                f.write(f"<!-- part: {name} -->\n" + text.rstrip() + f"\n<!-- /part: {name} -->\n\n")
    print(f"error_vs_time: wrote {out} in {elapsed:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
