#!/usr/bin/env python3
"""tools/port_warn_levels.py REPORT.json... [--manifest golden/port-manifest.json] [--markdown]

The port tier's WARN levels from data (docs/porting.md, "What WARN means"). Each REPORT.json
is a `glint port check --report` of a correct port (ctest "port: check" writes glint-gl's to
build/test-scratch/port/report/report.json, "vk: check" glint-vk's to
build/test-scratch/vk/report/report.json). For each figure the level is the larger of half
its fail threshold and the worst any correct port reaches on any scene, rounded up to two
significant digits (integers: the worst itself), so that no correct port shows a WARN and a
port is warned only where it is both within 2x of failing and worse than every correct port.
A scene is named with its report's port (the folder above report/: port is glint-gl, vk
glint-vk).
Prints the table (--markdown: as docs/porting.md holds it) and exits 1 when the manifest's
level for a figure is lower than the derived one (the correct port would WARN).
"""
import argparse
import json
import math
import os
import sys


def up2(v):
    """v rounded up to two significant digits (0 stays 0)."""
    if v <= 0:
        return 0.0
    e = math.floor(math.log10(v)) - 1
    return math.ceil(round(v / 10 ** e, 9)) * 10 ** e


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("report", nargs="+")
    ap.add_argument("--manifest", default="golden/port-manifest.json")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    # ctest's scratch folders name the ports: test-scratch/port is glint-gl's, /vk glint-vk's.
    ports = {"port": "glint-gl", "vk": "glint-vk"}
    folder = lambda r: os.path.basename(os.path.dirname(os.path.dirname(os.path.abspath(r))))
    reports = [(ports.get(folder(r), folder(r)), json.load(open(r))) for r in a.report]
    tier = json.load(open(a.manifest))["default"]
    im, st, js = tier["image"], tier["structure"], tier["json"]

    worst = {k: (0.0, "-") for k in ("count", "cluster", "coverage", "json")}

    def keep(k, v, scene):
        if v > worst[k][0]:
            worst[k] = (v, scene)

    for port, s in ((p, s) for p, r in reports for s in r["scenes"]):
        name = (port + " " if len(reports) > 1 else "") + s["name"]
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
    out = ["| figure | fails over | half of it | correct ports' worst (scene) | WARN over | manifest |",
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
        print("scenes: " + ", ".join("%s %d" % (p, len(r["scenes"])) for p, r in reports))
    for b in bad:
        print("port_warn_levels.py: " + b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
