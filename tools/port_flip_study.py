#!/usr/bin/env python3
"""tools/port_flip_study.py [--update DOC] OUT LABEL... -- FLIP against the port tier.

Reads OUT/<label>/report/report.json (written by tools/port_flip_study.sh: `glint port check`
of each build of the GLSL port, with FLIP's figures per scene) for every LABEL ("correct",
"variant:NAME", "fault:NAME"; a folder name has '-' for ':') and prints, as markdown:
  1. the correct port per scene: the tier's verdict and figures beside FLIP's;
  2. per build: scenes the tier fails (any check, and the image checks alone) against scenes
     over a FLIP gate on the mean and on the 95th percentile; a gate is the largest value
     any correct build (the correct port and its variants) reaches on any scene, times a
     margin (1: the tightest gate that passes every correct build; 2: with room for builds
     not measured); and the scenes where FLIP and the tier disagree.
With --update DOC, the text between DOC's <!-- port-flip-study:begin --> and
<!-- port-flip-study:end --> lines is replaced by the same tables.
"""
import json
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from doc_section import replace_section  # noqa: E402



def load(out, label):
    report = json.loads((out / label.replace(":", "-") / "report" / "report.json").read_text())
    scenes = {}
    for s in report["scenes"]:
        f = s.get("flip") or {}
        im = s.get("image") or {}
        problems = [p for p in s["message"].split("; ") if p] if s["status"] == "FAIL" else []
        # The tier's own checks, without the manifest's FLIP gate ("image: FLIP ...").
        tier = [p for p in problems if not p.startswith("image: FLIP")]
        scenes[s["name"]] = {
            "status": s["status"],
            "tier_fail": bool(tier) or s["status"] in ("MISSING", "ERROR"),
            "image_fail": any(p.startswith("image:") for p in tier),
            "over": im.get("pixels_over", {}).get("fail"),
            "pixels": im.get("pixels"),
            "cluster": (s.get("structure") or {}).get("largest_cluster", {}).get("pixels"),
            "flip": f if f.get("computed") else None,
        }
    return scenes


def g(v, digits=3):
    return "-" if v is None else f"{v:.{digits}g}"


def tables(out, labels):
    data = {label: load(out, label) for label in labels}
    correct = [l for l in labels if l == "correct" or l.startswith("variant:")]
    faults = [l for l in labels if l.startswith("fault:")]
    order = ["golden", "edges", "bias", "lost-211", "lost-59", "shift", "lost-projector"]
    cases = sorted((l for l in labels if l.startswith("case:")),
                   key=lambda l: (order.index(l[5:]) if l[5:] in order else len(order), l))
    names = sorted(data["correct"])
    lines = []
    lines.append("The correct port (`build/glint-gl`, llvmpipe) per scene, the tier's figures "
                 "beside FLIP's (HDR-FLIP, 67 ppd, automatic exposures):")
    lines.append("")
    lines.append("| scene | verdict | px > 1e-3 | largest cluster | FLIP mean | weighted median "
                 "| p95 | p99 | max |")
    lines.append("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for n in names:
        s = data["correct"][n]
        f = s["flip"] or {}
        lines.append(f"| {n} | {s['status']} | {s['over']} | {s['cluster']} | {g(f.get('mean'))} "
                     f"| {g(f.get('weighted_median'))} | {g(f.get('p95'))} | {g(f.get('p99'))} "
                     f"| {g(f.get('max'))} |")
    lines.append("")

    def worst(metric):
        values = [(data[l][n]["flip"][metric], l, n) for l in correct for n in names
                  if data[l][n]["flip"]]
        return max(values)

    mean_max, mean_where, mean_scene = worst("mean")
    p95_max, p95_where, p95_scene = worst("p95")
    lines.append(f"Correct builds measured: {', '.join('`' + l + '`' for l in correct)}. Their "
                 f"largest FLIP mean is {g(mean_max)} ({mean_scene}), their largest 95th "
                 f"percentile {g(p95_max)} ({p95_scene}): the gates below are those times "
                 "1 and times 2.")
    lines.append("")
    lines.append("| build | tier FAIL | tier image FAIL | mean > 1x | mean > 2x | p95 > 1x "
                 "| p95 > 2x | mean > 2x, not the tier | the tier, not mean > 2x "
                 "| p95 > 2x, not the tier | the tier, not p95 > 2x | median mean / correct "
                 "mean |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---|---|---|---|---:|")
    for l in correct + faults:
        sc = data[l]
        fail = sum(sc[n]["tier_fail"] for n in names)
        tier_image = {n for n in names if sc[n]["image_fail"]}

        def over(metric, gate):
            return {n for n in names if sc[n]["flip"] and sc[n]["flip"][metric] > gate}

        mean_2, p95_2 = over("mean", 2 * mean_max), over("p95", 2 * p95_max)
        ratios = sorted(sc[n]["flip"]["mean"] / data["correct"][n]["flip"]["mean"]
                        for n in names if sc[n]["flip"] and data["correct"][n]["flip"] and
                        data["correct"][n]["flip"]["mean"] > 0)
        median_ratio = ratios[len(ratios) // 2] if ratios else None
        listed = lambda v: ", ".join(sorted(v)) or "-"
        lines.append(f"| `{l}` | {fail} | {len(tier_image)} | {len(over('mean', mean_max))} "
                     f"| {len(mean_2)} | {len(over('p95', p95_max))} | {len(p95_2)} "
                     f"| {listed(mean_2 - tier_image)} | {listed(tier_image - mean_2)} "
                     f"| {listed(p95_2 - tier_image)} | {listed(tier_image - p95_2)} "
                     f"| {g(median_ratio, 2)} |")
    tier_total = sum(data[l][n]["image_fail"] for l in faults for n in names)
    union = sum(data[l][n]["image_fail"] or bool(data[l][n]["flip"] and
                                                  data[l][n]["flip"]["mean"] > 2 * mean_max)
                for l in faults for n in names)
    lines.append("")
    lines.append(f"Of the {len(faults)} fault builds' {len(faults) * len(names)} scene renders, "
                 f"the tier's image checks fail {tier_total}; with a FLIP gate on the mean at 2x "
                 f"beside them, {union}.")
    if cases:
        lines.append("")
        lines.append("The port tier's own cases (tests/golden/port_cases_test.cpp, on table_knot; "
                     "the tier's verdict is what the tests require of it), with FLIP's figures "
                     "and the mean over the 2x gate (over 1: the gate would fail it):")
        lines.append("")
        lines.append("| case | tier | FLIP mean | p95 | max | mean / gate (2x) |")
        lines.append("|---|---|---:|---:|---:|---:|")
        for l in cases:
            s = data[l].get("table_knot")
            if not s:
                continue
            f = s["flip"] or {}
            verdict = "FAIL" if s["tier_fail"] else s["status"]
            ratio = f.get("mean") / (2 * mean_max) if f.get("mean") is not None else None
            lines.append(f"| {l[5:]} | {verdict} | {g(f.get('mean'))} | {g(f.get('p95'))} "
                         f"| {g(f.get('max'))} | {g(ratio, 2)} |")
    lines.append("")
    lines.append(f"Scenes: {len(names)}. \"tier image FAIL\": scenes failed by the per-value and "
                 "structure checks of the image (not only by projectors.json); the four "
                 "columns after the counts name the scenes where a FLIP gate and the tier's "
                 "image checks disagree; the last is the median over the scenes of the build's "
                 "FLIP mean over the correct port's on the same scene.")
    return "\n".join(lines) + "\n"


def main(argv):
    args = argv[1:]
    doc = None
    if args[:1] == ["--update"]:
        doc = pathlib.Path(args[1])
        args = args[2:]
    if len(args) < 2:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    out = pathlib.Path(args[0])
    text = tables(out, args[1:])
    print(text, end="")
    if doc:
        root = pathlib.Path(__file__).resolve().parent.parent
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "--short=7", "HEAD"],
                                capture_output=True, text=True).stdout.strip() or "unknown"
        header = (f"Made by `tools/port_flip_study.sh --update` at {commit} (plus the work in "
                  "progress of its tree); do not edit by hand.\n\n")
        if not replace_section(doc, "port-flip-study", header + text):
            print(f"{doc}: no port-flip-study section", file=sys.stderr)
            return 1
        print(f"port_flip_study: {doc} updated", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
