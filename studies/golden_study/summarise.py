#!/usr/bin/env python3
"""Summarise golden_study.sh's study.tsv per variant: the worst scene's max error, the
largest mean error, scenes with any difference, and the worst share of pixels over each
threshold (percent of the scene's pixels). Markdown on stdout.

usage: studies/golden_study/summarise.py /tmp/glint-study/study.tsv SCENES_DIR
"""
import json
import pathlib
import sys

rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])]
head, rows = rows[0], rows[1:]
scenes = pathlib.Path(sys.argv[2])
pixels = {}
for r in rows:
    if r[1] not in pixels:
        s = json.load(open(scenes / (r[1] + ".json")))
        img = s.get("image", {})
        pixels[r[1]] = img.get("width", 512) * img.get("height", 512)
thresholds = head[4:]
print("| variant | scenes differing | max error (scene) | max mean error | "
      + " | ".join("worst % " + t for t in thresholds) + " |")
print("|---" * (4 + len(thresholds)) + "|")
variants = []
for r in rows:
    if r[0] not in variants:
        variants.append(r[0])
for v in variants:
    rs = [r for r in rows if r[0] == v]
    worst = max(rs, key=lambda r: float(r[2]))
    differing = sum(1 for r in rs if int(r[4]) > 0)
    shares = []
    for i in range(len(thresholds)):
        w = max(rs, key=lambda r: int(r[4 + i]) / pixels[r[1]])
        share = 100.0 * int(w[4 + i]) / pixels[w[1]]
        shares.append("%.3g (%s px, %s)" % (share, w[4 + i], w[1]) if share > 0 else "0")
    print("| %s | %d of %d | %.3g (%s) | %.3g | %s |" % (
        v, differing, len(rs), float(worst[2]), worst[1] if float(worst[2]) > 0 else "-",
        max(float(r[3]) for r in rs), " | ".join(shares)))
