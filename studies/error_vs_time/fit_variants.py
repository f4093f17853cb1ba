"""studies/error_vs_time/fit_variants.py [GLINT] -- EXPERIMENT (issue 28, session 13): the
traced footprint's ellipse fit variants (GLINT_TRACE_VARIANT in src/highlight/traced_footprint.cpp
at this commit only; the next commit reverts both; bits: 1 area-matched, 2 full covariance,
4 radius-bound rays at eq. 8's radius, 8 orientation blend, 16 polygon moments, 32 4-d polish,
64 its centre fixed, 128 scale-only polish, 256 2-d polish of the semi-axes), measured as the footprint part measures
them: IoU against the mask at s_t 0.8 / 0.9 / 0.95 on the five surfaces (footprint.py's
scenes, 256 x 256, bound "mesh", 16 rays), fig. 8's coherence (gate 2 events, largest rotation)
and table_mannequin at 512 x 512 (IoU, highlight pixels). Prints a Markdown table."""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
import exr  # noqa: E402
import footprint as fp  # noqa: E402
import frames  # noqa: E402

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
glint = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "glint")
VARIANTS = [("0", {}, "committed: moments in the principal frame"), ("1", {}, "area-matched"),
            ("2", {}, "full covariance (orientation)"), ("3", {}, "full covariance, area-matched"),
            ("10", {"GLINT_TRACE_P": "2", "GLINT_TRACE_E0": "0.2"}, "orientation blended (cos^2 2phi, e0 0.2)"),
            ("10", {"GLINT_TRACE_P": "8", "GLINT_TRACE_E0": "0.5"}, "orientation blended (cos^8 2phi, e0 0.5)"),
            ("16", {}, "polygon moments"), ("4", {}, "radius-bound rays at eq. 8's radius"),
            ("32", {}, "polished centre and semi-axes (4-d Nelder-Mead, 120 steps)"),
            ("128", {}, "polished scale only (golden section)"),
            ("256", {"GLINT_TRACE_IT": "40"}, "polished semi-axes, centre fixed (2-d Nelder-Mead, 40 steps)")]
work = tempfile.mkdtemp(prefix="fit-variants-")
ctx = common.Context(glint=glint, root=root, build=os.path.join(root, "build"), work=work,
                     quick=False, reps=1, threads=2)
head = ["variant"] + [f"{s} {t:g}" for s in fp.SURFACES for t in fp.GOAL_THRESHOLDS] + \
    ["fig8 appeared / vanished / split / merged (gate 2)", "fig8 largest rotation (deg)",
     "mannequin IoU (highlight px)"]
rows = []
for v, extra, label in VARIANTS:
    os.environ["GLINT_TRACE_VARIANT"] = v
    for k in ("GLINT_TRACE_P", "GLINT_TRACE_E0", "GLINT_TRACE_IT"):
        os.environ.pop(k, None)
    os.environ.update(extra)
    row = [label]
    for s in fp.SURFACES:
        for t in fp.GOAL_THRESHOLDS:
            c = fp.Config(s, fp._default_res(s), "traced", t, "mesh", fp.DEFAULT_RAYS)
            row.append(f"{fp._measure(ctx, c, f'v-{s}-{t}', 256)['iou']:.3f}")
    sc = json.load(open(os.path.join(root, "scenes", "fig8_knot_rotating.json")))
    sc.pop("comment", None)
    sc["highlights"]["footprint"] = "traced"
    path = frames.write_scene(ctx, "v-fig8", sc)
    j = json.loads(ctx.run(["coherence", path, "--frames", "0:89", "--gate", "2", "--threads", "2"]).stdout)
    ev = [sum(len(e[k]) for e in j["events"]) for k in ("appeared", "vanished", "split", "merged")]
    row += [" / ".join(map(str, ev)), f"{j['max_rotation_per_frame_deg']:.2f}"]
    sc = json.load(open(os.path.join(root, "scenes", "table_mannequin.json")))
    sc.pop("comment", None)
    sc["highlights"]["footprint"] = "traced"
    path = frames.write_scene(ctx, "v-mann", sc)
    out = os.path.join(work, "v-mann.exr")
    ctx.run(["render", path, "-o", out, "--size", "512x512", "--aov", "mask,highlight"])
    iou, _, nh = fp.iou(exr.read(out))
    row.append(f"{iou:.3f} ({nh})")
    print(f"fit_variants: {label} done", file=sys.stderr, flush=True)
    rows.append(row)
print(common.md_table(head, rows))
