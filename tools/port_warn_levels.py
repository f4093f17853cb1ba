#!/usr/bin/env python3
"""tools/port_warn_levels.py REPORT.json [--manifest golden/port-manifest.json] [--markdown]

The port tier's WARN levels from data (docs/porting.md, "What WARN means"). REPORT.json is a
`glint port check --report` of the correct port (ctest "port: check" writes one to
build/test-scratch/port/report/report.json). For each figure the level is the larger of half
its fail threshold and the worst the correct port reaches on any scene, rounded up to two
significant digits (integers: the worst itself), so that the correct port shows no WARN and a
port is warned only where it is both within 2x of failing and worse than the correct port.
Prints the table (--markdown: as docs/porting.md holds it) and exits 1 when the manifest's
level for a figure is lower than the derived one (the correct port would WARN).
"""
import argparse
import json
import math
import sys


def up2(v):
    """v rounded up to two significant digits (0 stays 0)."""
    if v <= 0:
        return 0.0
    e = math.floor(math.log10(v)) - 1
    return math.ceil(round(v / 10 ** e, 9)) * 10 ** e


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("report")
    ap.add_argument("--manifest", default="golden/port-manifest.json")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    report = json.load(open(a.report))
    tier = json.load(open(a.manifest))["default"]
    im, st, js = tier["image"], tier["structure"], tier["json"]

    worst = {k: (0.0, "-") for k in ("count", "cluster", "coverage", "json")}

    def keep(k, v, scene):
        if v > worst[k][0]:
            worst[k] = (v, scene)

    for s in report["scenes"]:
        name = s["name"]
        if s["image"]:
            keep("count", 100.0 * s["image"]["pixels_over"]["fail"] / s["image"]["pixels"], name)
        if s["structure"]:
            keep("cluster", float(s["structure"]["largest_cluster"]["pixels"]), name)
            if s["structure"]["highlight_pixels"]:
                keep("coverage", 100.0 * s["structure"]["highlight_over"] /
                     s["structure"]["highlight_pixels"], name)
        for d in s["documents"]:
            keep("json", d.get("max_tolerance_used", 0.0), name + " " + d["file"])

    rows = [
        ("pixels over 1e-3, % of the image", "count", im["failpercent"], im.get("warnpercent"), False),
        ("largest failing cluster, px", "cluster", st["max_cluster"], st.get("warn_cluster"), True),
        ("highlight coverage over 1e-3, %", "coverage", st["highlight_failpercent"],
         st.get("highlight_warnpercent"), False),
        ("per-stage float, share of its tolerance", "json", 1.0, js.get("warn"), False),
    ]
    bad = []
    out = ["| figure | fails over | half of it | correct port's worst (scene) | WARN over | manifest |",
           "|---|---:|---:|---|---:|---:|"]
    for label, key, fail, given, integer in rows:
        w, scene = worst[key]
        level = max(fail / 2, w if integer else up2(w))
        if integer:
            level = math.floor(level)
        fmt = (lambda v: "%d" % v) if integer else (lambda v: "%.3g" % v)
        out.append("| %s | %s | %s | %s (%s) | %s | %s |" % (
            label, fmt(fail), fmt(fail / 2) if not integer else "%g" % (fail / 2),
            ("%.3g" % w) if not integer else "%d" % w, scene, fmt(level),
            "-" if given is None else fmt(given)))
        if given is None or given + 1e-12 < level:
            bad.append("%s: the manifest's level %s is under %s" % (key, given, fmt(level)))
    print("\n".join(out))
    if not a.markdown:
        print("scenes: %d" % len(report["scenes"]))
    for b in bad:
        print("port_warn_levels.py: " + b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
