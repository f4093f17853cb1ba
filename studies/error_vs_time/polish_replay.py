"""studies/error_vs_time/polish_replay.py --glint BIN [--tolerances A,B] [--scenes A,B]
[--thresholds A,B] [--meshes DIR] -- what a stop rule for the traced footprint's polish
(highlight/traced_footprint.h, step 4) would cost and buy, in seconds instead of a footprint
study run: each scene is rendered with "footprint": "traced" and with "paper" at each s_t
(`glint render --dump`), and every traced projector's polish is replayed from its dumped ray
extents (eq. 8's semi-axes a0, b0 from the paper dump's half-sizes, the moments, then
core/nelder_mead.h's search written again here, with its objective as docs/porting.md's step 4
gives it).

The replay at glint's own stop (1e-7, 40 steps) must give glint's dumped half-sizes to 1e-9
relative, or the script fails (exit 1): the check that the replay is the polish. Then, per
tolerance, it prints the evaluations a polish and how far the IoU on the rays' own region
falls below 1e-7's: the largest and the mean. That IoU is the polish's objective, not the
study's: docs/highlights.md, session 18, says what a 1e-5 stop did to the study. Defaults:
the table scenes with the most projectors and the five traced goldens, s_t 0.8, 0.85, 0.9,
0.95. Progress on stderr."""
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = ["table_head", "table_head2", "table_mannequin", "table_knot", "footprint_sphere",
          "footprint_torus", "footprint_ellipsoid", "footprint_knot", "footprint_head"]


def nelder_mead_2d(f, x0, y0, step, max_steps, tolerance):
    """core/nelder_mead.cpp, step for step: (x, y, f) of the best vertex, the start's value,
    the evaluations, the steps."""
    evaluations = steps = 0

    def at(x, y):
        nonlocal evaluations
        evaluations += 1
        return (x, y, f(x, y))

    v = [at(x0, y0), at(x0 + step, y0), at(x0, y0 + step)]
    start = v[0][2]
    for steps in range(max_steps + 1):
        if steps == max_steps:
            break
        if v[1][2] < v[0][2]:
            v[0], v[1] = v[1], v[0]
        if v[2][2] < v[1][2]:
            v[1], v[2] = v[2], v[1]
        if v[1][2] < v[0][2]:
            v[0], v[1] = v[1], v[0]
        if v[2][2] - v[0][2] <= tolerance:
            break
        mx, my = 0.5 * (v[0][0] + v[1][0]), 0.5 * (v[0][1] + v[1][1])
        reflected = at(2 * mx - v[2][0], 2 * my - v[2][1])
        if reflected[2] < v[0][2]:
            expanded = at(3 * mx - 2 * v[2][0], 3 * my - 2 * v[2][1])
            v[2] = expanded if expanded[2] < reflected[2] else reflected
        elif reflected[2] < v[1][2]:
            v[2] = reflected
        else:
            contracted = at(0.5 * (mx + v[2][0]), 0.5 * (my + v[2][1]))
            if contracted[2] < v[2][2]:
                v[2] = contracted
            else:
                v[1] = at(0.5 * (v[0][0] + v[1][0]), 0.5 * (v[0][1] + v[1][1]))
                v[2] = at(0.5 * (v[0][0] + v[2][0]), 0.5 * (v[0][1] + v[2][1]))
    best = min(range(3), key=lambda i: (v[i][2], i))
    return v[best], start, evaluations, steps


def negative_iou(r, c, n, uc, vc, la, lb):
    """docs/porting.md, step 4's cost."""
    ia, ib = math.exp(-2 * la), math.exp(-2 * lb)
    c0 = uc * uc * ia + vc * vc * ib - 1
    if not c0 < 0:
        return 1.0
    inter = union = 0.0
    for k in range(len(r)):
        qa = c[k] * c[k] * ia + n[k] * n[k] * ib
        qb = c[k] * uc * ia + n[k] * vc * ib
        rho = (qb + math.sqrt(qb * qb - qa * c0)) / qa
        inter += min(r[k], rho) ** 2
        union += max(r[k], rho) ** 2
    return -inter / union if union > 0 else 1.0


def polishes(traced, paper):
    """Per traced, fitted projector with a polish: (objective, log A, log B, a0, b0, the
    dumped half-sizes along e_max and e_min)."""
    out = []
    for t, p in zip(traced, paper):
        tr = t.get("traced")
        if not tr or tr["rays"] == 0 or not tr["fitted"]:
            continue
        along_e_max = abs(sum(a * b for a, b in zip(p["right"], p["e_max"]))) > 0.5
        a0, b0 = p["half_sizes"][:2] if along_e_max else p["half_sizes"][1::-1]
        h_max, h_min = t["half_sizes"][:2] if along_e_max else t["half_sizes"][1::-1]
        rays = tr["rays"]
        c = [math.cos(2.0 * math.pi * k / rays) for k in range(rays)]
        n = [math.sin(2.0 * math.pi * k / rays) for k in range(rays)]
        r = [tr["extents"][k] / math.hypot(a0 * c[k], b0 * n[k]) for k in range(rays)]
        area = mu = mv = muu = mvv = 0.0
        for k in range(rays):
            r2 = r[k] * r[k]
            area += 0.5 * r2
            mu += r2 * r[k] / 3 * c[k]
            mv += r2 * r[k] / 3 * n[k]
            muu += r2 * r2 / 4 * c[k] * c[k]
            mvv += r2 * r2 / 4 * n[k] * n[k]
        uc, vc = mu / area, mv / area
        A = 2 * math.sqrt(max(0.0, muu / area - uc * uc))
        B = 2 * math.sqrt(max(0.0, mvv / area - vc * vc))
        if not (A > 0 and B > 0):
            continue

        def f(x, y, r=r, c=c, n=n, uc=uc, vc=vc):
            return negative_iou(r, c, n, uc, vc, x, y)

        out.append((f, math.log(A), math.log(B), a0, b0, h_max, h_min))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--glint", required=True)
    ap.add_argument("--tolerances", default="1e-7,1e-5,3e-6")
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--thresholds", default="0.8,0.85,0.9,0.95")
    ap.add_argument("--meshes", default=os.environ.get("GLINT_MESH_DIR",
                                                       os.path.join(ROOT, "build", "meshes")))
    args = ap.parse_args()
    env = dict(os.environ, GLINT_MESH_DIR=args.meshes)
    tolerances = [float(x) for x in args.tolerances.split(",")]
    cases = []  # (scene, polishes)
    with tempfile.TemporaryDirectory() as tmp:
        for scene in args.scenes.split(","):
            for s_t in [float(x) for x in args.thresholds.split(",")]:
                dumps = {}
                for footprint in ("paper", "traced"):
                    with open(os.path.join(ROOT, "scenes", scene + ".json")) as fh:
                        doc = json.load(fh)
                    doc.setdefault("highlights", {})
                    doc["highlights"]["threshold"] = s_t
                    doc["highlights"]["footprint"] = footprint
                    # The scale controls divide both dumps' half-sizes but not the rays'
                    # directions (eq. 8 at scale 1): left out, a0 and b0 are the dump's.
                    doc["highlights"].pop("scale", None)
                    for light in doc.get("lights", []):
                        over = light.get("highlight", {})
                        over.pop("scale", None)
                        if "footprint" in over:
                            over["footprint"] = footprint
                        if "threshold" in over:
                            over["threshold"] = s_t
                    path = os.path.join(tmp, f"{scene}_{s_t}_{footprint}.json")
                    with open(path, "w") as fh:
                        json.dump(doc, fh)
                    out = os.path.join(tmp, f"{scene}_{s_t}_{footprint}")
                    subprocess.run([args.glint, "render", path, "-o", out + ".exr", "--dump", out],
                                   check=True, env=env, stdout=subprocess.DEVNULL)
                    with open(os.path.join(out, "projectors.json")) as fh:
                        dumps[footprint] = json.load(fh)["projectors"]
                if len(dumps["paper"]) != len(dumps["traced"]):
                    print(f"polish_replay: {scene} at s_t {s_t}: {len(dumps['paper'])} paper "
                          f"projectors against {len(dumps['traced'])} traced", file=sys.stderr)
                    return 1
                cases.append((scene, polishes(dumps["traced"], dumps["paper"])))
                print(f"polish_replay: {scene} s_t {s_t}: {len(cases[-1][1])} polishes",
                      file=sys.stderr)
    # The replay is the polish: at glint's stop it gives glint's half-sizes.
    reference = {}
    worst = 0.0
    for j, (scene, ps) in enumerate(cases):
        for i, (f, la, lb, a0, b0, h_max, h_min) in enumerate(ps):
            best, start, evaluations, _ = nelder_mead_2d(f, la, lb, 0.1, 40, 1e-7)
            x, y = (best[0], best[1]) if best[2] < start else (la, lb)
            worst = max(worst, abs(a0 * math.exp(x) - h_max) / h_max,
                        abs(b0 * math.exp(y) - h_min) / h_min)
            reference[(j, i)] = min(best[2], start)
    total = sum(len(ps) for _, ps in cases)
    print(f"{total} polishes; the replay at 1e-7 against glint's half-sizes: largest relative "
          f"difference {worst:.1e}")
    if not worst <= 1e-9:
        print("polish_replay: the replay does not reproduce glint's polish", file=sys.stderr)
        return 1
    print("| tolerance | evaluations a polish | of them, per scene | polishes of 39 or 40 steps "
          "| IoU below 1e-7's: largest | mean |")
    print("|---|---|---|---|---|---|")
    for tolerance in tolerances:
        evaluations_all, losses, per_scene, long = 0, [], {}, 0
        for j, (scene, ps) in enumerate(cases):
            for i, (f, la, lb, *_rest) in enumerate(ps):
                best, start, evaluations, steps = nelder_mead_2d(f, la, lb, 0.1, 40, tolerance)
                evaluations_all += evaluations
                long += steps >= 39
                losses.append(min(best[2], start) - reference[(j, i)])
                count, sum_evaluations = per_scene.get(scene, (0, 0))
                per_scene[scene] = (count + 1, sum_evaluations + evaluations)
        scenes = ", ".join(f"{s} {e / c:.1f}" for s, (c, e) in per_scene.items() if c)
        print(f"| {tolerance:g} | {evaluations_all / total:.1f} | {scenes} | {long} of {total} | "
              f"{max(losses):.1e} | {sum(losses) / total:.1e} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
