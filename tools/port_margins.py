#!/usr/bin/env python3
"""tools/port_margins.py REPORT.json [--candidate DIR --golden DIR] [--max-ratio R] [--markdown]

Every figure of a `glint port check` run (its --report folder's report.json) against its
threshold, per scene:
  - the share of pixels over the per-value fail level, against failpercent;
  - the largest 8-connected cluster of failing pixels, against max_cluster;
  - the share of the golden's highlight coverage over highlight_fail, against
    highlight_failpercent;
  - the worst float of each JSON document against its tolerance, as the check measured it
    (the report's documents[].max_tolerance_used, after its rules for the documents, e.g. a
    principal frame turned by pi); for a report without it, with --candidate and --golden:
    the worst float of each JSON document the two folders hold, against its tolerance (compare_json's rule: it passes when |a - b| <= abs or
    |a - b| <= rel max(|a|, |b|), so its figure is the smaller of |a - b| / abs and
    |a - b| / (rel max(|a|, |b|)); the tolerance looked up by the leaf's key, ignored keys
    skipped, integers not figures: they must be equal).
Issue 24's margin is that a correct port's every figure is at most a third of its threshold.
Prints a row per scene (a markdown table with --markdown), then on stderr the worst ratio and
where; exits 1 when a ratio is above --max-ratio (default: no limit).
"""
import argparse
import json
import math
import os
import sys


def leaf_ratio(g, c, tol, key):
    if not (isinstance(g, float) and isinstance(c, float)):
        return 0.0
    t = tol["fields"].get(key, tol["number"])
    d = abs(g - c)
    if d == 0:
        return 0.0
    by_abs = d / t["abs"] if t.get("abs", 0) > 0 else math.inf
    scale = max(abs(g), abs(c))
    by_rel = d / (t["rel"] * scale) if t.get("rel", 0) > 0 and scale > 0 else math.inf
    return min(by_abs, by_rel)


def json_worst(g, c, tol, pointer="", key=""):
    """(ratio, pointer) of the worst float leaf where the structure is the same."""
    if isinstance(g, dict) and isinstance(c, dict):
        pairs = [(k, g[k], c[k], k) for k in g if k in c and k not in tol["ignore"]]
    elif isinstance(g, list) and isinstance(c, list) and len(g) == len(c):
        pairs = [(str(i), a, b, key) for i, (a, b) in enumerate(zip(g, c))]
    else:
        return (leaf_ratio(g, c, tol, key), pointer)
    worst = (0.0, "")
    for name, a, b, k in pairs:
        worst = max(worst, json_worst(a, b, tol, pointer + "/" + name, k))
    return worst


def scene_figures(s, candidate, golden):
    """[(what, value, threshold)] of one scene of the report."""
    tol, img, st = s["tolerances"], s.get("image") or {}, s.get("structure") or {}
    out = []
    if img:
        out.append(("px over fail %", 100.0 * img["pixels_over"]["fail"] / img["pixels"],
                    tol["image"]["failpercent"]))
    if st:
        out.append(("cluster px", st["largest_cluster"]["pixels"], tol["structure"]["max_cluster"]))
        covered = st["highlight_pixels"]
        out.append(("coverage %", 100.0 * st["highlight_over"] / covered if covered else 0.0,
                    tol["structure"]["highlight_failpercent"]))
    documents = [d for d in s.get("documents", []) if "max_tolerance_used" in d]
    if documents:
        # The check's own figure: compare_json's after port check's rules for the documents
        # (a principal frame turned by pi compared as turned back), which recomputing from the
        # files below does not know.
        for d in documents:
            p = d.get("max_tolerance_pointer", "")
            out.append((d["file"] + (" " + p if p else ""), d["max_tolerance_used"], 1.0))
    elif candidate and golden:
        j = tol["json"]
        jt = {"number": {"abs": j.get("abs", 0), "rel": j.get("rel", 0)},
              "fields": j.get("fields", {}), "ignore": set(j.get("ignore", []))}
        for f in sorted(os.listdir(os.path.join(golden, s["name"]))):
            gf, cf = os.path.join(golden, s["name"], f), os.path.join(candidate, s["name"], f)
            if f.endswith(".json") and os.path.exists(cf):
                r, p = json_worst(json.load(open(gf)), json.load(open(cf)), jt)
                out.append((f + (" " + p if p else ""), r, 1.0))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("report")
    ap.add_argument("--candidate")
    ap.add_argument("--golden")
    ap.add_argument("--max-ratio", type=float, default=math.inf)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    report = json.load(open(a.report))
    if a.markdown:
        print("| scene | verdict | px over fail (% / limit) | largest cluster (px / limit) | "
              "highlight coverage over (% / limit) | worst JSON float (/ tolerance) | worst ratio |")
        print("|---|---|---:|---:|---:|---|---:|")
    worst = (0.0, "-", "-")
    for s in report["scenes"]:
        figs = scene_figures(s, a.candidate, a.golden)
        ratio = lambda v, t: v / t if t > 0 else (math.inf if v > 0 else 0.0)
        top = max([(ratio(v, t), w) for w, v, t in figs], default=(0.0, "-"))
        worst = max(worst, (top[0], s["name"], top[1]))
        if not a.markdown:
            print("%-26s %-7s worst %.3f (%s)" % (s["name"], s["status"], top[0], top[1]))
            continue
        cell = lambda w: next(("%.3g / %g (%.2f)" % (v, t, ratio(v, t)) for x, v, t in figs
                               if x == w), "-")
        js = [(v, w) for w, v, t in figs if ".json" in w]
        jcell = "%.2f (`%s`)" % max(js) if js else "-"
        print("| %s | %s | %s | %s | %s | %s | %.2f |" % (
            s["name"], s["status"], cell("px over fail %"), cell("cluster px"),
            cell("coverage %"), jcell, top[0]))
    print("worst ratio %.3f: %s, %s (limit %g)" % (worst + (a.max_ratio,)), file=sys.stderr)
    return 1 if worst[0] > a.max_ratio else 0


if __name__ == "__main__":
    sys.exit(main())
