#!/usr/bin/env python3
"""tools/port_margins_table.py -- the port tier's margins: each figure of `glint port check` as a
ratio to its fail threshold, for the correct port, its variants and the fault builds
(docs/porting.md, "Margins").

  port_margins_table.py collect OUT LABEL... --manifest M --csv CSV
      reads OUT/<label>/report/report.json (tools/port_study.sh writes them; a label is
      "correct", "variant:NAME" or "fault:NAME", its folder has '-' for ':') and writes CSV:
      one row per build and scene, each figure's ratio to the threshold it has there.
  port_margins_table.py table CSV [--update DOC | --check DOC]
      prints the markdown made from CSV; --update rewrites DOC's port-margins section with
      it; --check exits 1 when DOC's section is not exactly that (ctest "port: margins table
      is the study's").

The figures (ratio = value / the manifest's fail threshold for the scene):
  count     % of the pixels over image.fail / image.failpercent
  cluster   largest 8-connected cluster of failing pixels / structure.max_cluster
  coverage  % of the golden's highlight coverage over highlight_fail / highlight_failpercent
  json      the largest share of its tolerance any float of projectors.json or curvature.json
            uses (1 = at the tolerance); a structural difference (a count, a seed triangle,
            an integer) is inf
  image missing or non-finite: every figure inf.
FLIP gates nothing in the shipped tier: its mean is given as a ratio to the correct port's
worst scene (the tightest gate that would pass it), outside the targets.
Targets: a correct build (correct, variant:*) has every figure <= 1/3 on every scene; a fault
has some figure >= 3 on at least two scenes. snap4 is measured against the correct target and
reported, not required (docs/porting.md says why).
"""
import argparse
import csv
import json
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from doc_section import read_section, replace_section  # noqa: E402

FIGURES = ["count", "cluster", "coverage", "json"]
VALUES = ["count_pct", "cluster_px", "coverage_pct"]  # the first three figures themselves
TITLES = {"count": "pixels over", "cluster": "largest cluster", "coverage": "highlight coverage",
          "json": "per-stage JSON"}
SECTION = "port-margins"
INF = math.inf


def thresholds(manifest, scene):
    m = json.loads(pathlib.Path(manifest).read_text())
    t = {k: dict(v) for k, v in m["default"].items() if isinstance(v, dict)}
    for section, fields in m.get("scenes", {}).get(scene, {}).items():
        if isinstance(fields, dict):
            t.setdefault(section, {}).update(fields)
    return t


def scene_ratios(s, t):
    if s["status"] in ("MISSING", "ERROR") or not s.get("image"):
        return {f: INF for f in FIGURES + VALUES}
    im = s["image"]
    if any(c.get("nonfinite", 0) for c in s.get("channels", [])):
        return {f: INF for f in FIGURES + VALUES}
    r = {}
    r["count_pct"] = 100.0 * im["pixels_over"]["fail"] / im["pixels"]
    r["count"] = r["count_pct"] / t["image"]["failpercent"]
    st = s.get("structure") or {}
    r["cluster_px"] = st.get("largest_cluster", {}).get("pixels", 0)
    r["cluster"] = r["cluster_px"] / t["structure"]["max_cluster"]
    hp = st.get("highlight_pixels") or 0
    r["coverage_pct"] = 100.0 * st.get("highlight_over", 0) / hp if hp else 0.0
    r["coverage"] = r["coverage_pct"] / t["structure"]["highlight_failpercent"]
    js = 0.0
    for d in s.get("documents", []):
        if d["status"] == "NOT PROVIDED":
            continue
        used = d.get("max_tolerance_used", 0.0)
        # A FAIL within tolerance on every float is a structural difference.
        js = max(js, INF if d["status"] == "FAIL" and used <= 1.0 else used)
    r["json"] = js
    return r


def collect(a):
    rows = []
    for label in a.labels:
        report = json.loads((pathlib.Path(a.out) / label.replace(":", "-") / "report" /
                             "report.json").read_text())
        for s in sorted(report["scenes"], key=lambda s: s["name"]):
            r = scene_ratios(s, thresholds(a.manifest, s["name"]))
            f = s.get("flip") or {}
            rows.append([label, s["name"], s["status"]] +
                        ["%.6g" % r[k] for k in FIGURES + VALUES] +
                        ["%.6g" % f["mean"] if f.get("computed") else ""])
    with open(a.csv, "w", newline="") as out:
        w = csv.writer(out, lineterminator="\n")
        w.writerow(["build", "scene", "status"] + FIGURES + VALUES + ["flip_mean"])
        w.writerows(rows)
    print(f"port_margins_table.py: {len(rows)} rows -> {a.csv}", file=sys.stderr)


def fmt(v):
    if v == INF:
        return "inf"
    return "0" if v == 0 else ("%.2g" % v if v < 10 else "%.0f" % v)


def markdown(csv_path):
    rows = list(csv.DictReader(open(csv_path)))
    builds = []
    for r in rows:
        if r["build"] not in builds:
            builds.append(r["build"])
        for k in FIGURES + VALUES:
            r[k] = float(r[k])
        r["flip_mean"] = float(r["flip_mean"]) if r["flip_mean"] else None
    by = {b: [r for r in rows if r["build"] == b] for b in builds}
    correct = by["correct"]
    flip_worst = max((r["flip_mean"] for r in correct if r["flip_mean"] is not None), default=0)
    n_scenes = len(correct)
    out = []
    # The correct port's own figures, which the page's prose quotes.
    worst_cl = max(correct, key=lambda r: r["cluster"])
    worst_cov = max(correct, key=lambda r: r["coverage"])
    out.append(f"Made by `tools/port_study.sh --update` from `{csv_path_name(csv_path)}`; "
               "do not edit by hand.")
    out.append("")
    worst_n = max(correct, key=lambda r: r["count"])
    out.append(f"Scenes: {n_scenes}. The correct port (`build/glint-gl`, llvmpipe): "
               f"{sum(r['status'] == 'PASS' for r in correct)} PASS; its largest failing cluster "
               f"{worst_cl['cluster_px']:.0f} px ({worst_cl['scene']}), its worst highlight "
               f"coverage {worst_cov['coverage_pct']:.2f} % over ({worst_cov['scene']}), its "
               f"most pixels over {worst_n['count_pct']:.3f} % ({worst_n['scene']}).")
    out.append("")
    out.append("Each figure as a ratio to its fail threshold; correct builds: the worst scene, "
               "target <= 0.33 everywhere; faults: the largest ratio and, in brackets, the "
               "scenes at >= 3, target >= 3 on two scenes or more. FLIP mean: over the correct "
               "port's worst scene (FLIP gates nothing).")
    out.append("")
    out.append("| build | verdicts | " + " | ".join(TITLES[k] for k in FIGURES) +
               " | FLIP mean | target | met |")
    out.append("|---|---|" + "---|" * len(FIGURES) + "---|---|---|")
    for b in builds:
        rs = by[b]
        verdicts = {}
        for r in rs:
            verdicts[r["status"]] = verdicts.get(r["status"], 0) + 1
        vtext = ", ".join(f"{n} {s}" for s, n in sorted(verdicts.items()))
        cells = []
        fault = b.startswith("fault:")
        for k in FIGURES:
            w = max(rs, key=lambda r: r[k])
            if fault:
                n3 = sum(r[k] >= 3 for r in rs)
                cells.append(f"{fmt(w[k])} [{n3}]")
            else:
                cells.append(f"{fmt(w[k])} ({w['scene']})" if w[k] > 0 else "0")
        fl = [r for r in rs if r["flip_mean"] is not None]
        if fl and flip_worst > 0:
            w = max(fl, key=lambda r: r["flip_mean"])
            cells.append(f"{fmt(w['flip_mean'] / flip_worst)} ({w['scene']})")
        else:
            cells.append("-")
        if fault:
            n = sum(max(r[k] for k in FIGURES) >= 3 for r in rs)
            target, met = f">= 3 on 2 scenes: {n}", "yes" if n >= 2 else "**no**"
        else:
            worst = max(max(r[k] for k in FIGURES) for r in rs)
            over = sorted({r["scene"] for r in rs if max(r[k] for k in FIGURES) > 1 / 3})
            target = f"<= 0.33: worst {fmt(worst)}"
            met = "yes" if not over else f"**no** ({len(over)} scenes over)"
        out.append(f"| `{b}` | {vtext} | " + " | ".join(cells) + f" | {target} | {met} |")
    out.append("")
    return "\n".join(out) + "\n"


def csv_path_name(p):
    p = pathlib.Path(p).resolve()
    root = pathlib.Path(__file__).resolve().parent.parent
    try:
        return str(p.relative_to(root))
    except ValueError:
        return p.name


def table(a):
    text = markdown(a.csv)
    if a.check:
        have = read_section(a.check, SECTION)
        if have != text:
            print(f"port_margins_table.py: {a.check}: its {SECTION} section is not what {a.csv} "
                  "makes (run tools/port_study.sh --update)", file=sys.stderr)
            return 1
        print(f"ok: {a.check}'s {SECTION} section is {a.csv}'s table")
        return 0
    if a.update and not replace_section(a.update, SECTION, text):
        print(f"port_margins_table.py: {a.update}: no {SECTION} section", file=sys.stderr)
        return 1
    sys.stdout.write(text)
    return 0


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="command", required=True)
    c = sub.add_parser("collect")
    c.add_argument("out")
    c.add_argument("labels", nargs="+")
    c.add_argument("--manifest", required=True)
    c.add_argument("--csv", required=True)
    t = sub.add_parser("table")
    t.add_argument("csv")
    g = t.add_mutually_exclusive_group()
    g.add_argument("--update")
    g.add_argument("--check")
    a = ap.parse_args()
    return collect(a) if a.command == "collect" else table(a)


if __name__ == "__main__":
    sys.exit(main() or 0)
