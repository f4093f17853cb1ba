"""studies/error_vs_time/coherence_events.py [--glint BIN] [--frames A:B] -- fig. 8's rotating
knot with "footprint": "paper" and "traced" (issue 28's coherence goal), on the tracker's one
ruler: its gate counts in eq. 8's half-sizes for both footprints (highlight/tracking.h), so
the events must be the same wherever the projectors are. Checks first that both footprints
give the same projectors (light, maximum point) in every frame, then lists every frame whose
events differ (none, unless a point is found or lost), with the distance from each projector
involved to its nearest projector of the other frame in gate units; then how much each
footprint's drawn box jumps between frames for the projectors the tracker continues (glint
coherence's footprint_jump; a step where a traced box starts or stops drawing, its rays
finding no region, is counted apart), which the gate does not see, and the tracks where
traced's jumps most. Markdown on stdout, progress on stderr. About 20 s (2 x 90 renders of a 2,880-face
knot with --dump, and two coherence runs)."""
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from collections import Counter

FOOTPRINTS = ("paper", "traced")
GATE = 2.0  # glint coherence's default


def main() -> int:
    # The 2 x 90 dumps (about 2 MB) go in a scratch folder that is removed at the end.
    with tempfile.TemporaryDirectory(prefix="coherence-events-") as work:
        return study(work)


def study(work: str) -> int:
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    ap = argparse.ArgumentParser()
    ap.add_argument("--glint", default=os.path.join(root, "build", "glint"))
    ap.add_argument("--frames", default="0:89")
    a = ap.parse_args()
    first, last = (int(x) for x in a.frames.split(":"))
    scene = json.load(open(os.path.join(root, "scenes", "fig8_knot_rotating.json")))
    scene.pop("comment", None)
    proj: dict[str, list[list[dict]]] = {}
    events: dict[str, dict[int, dict]] = {}
    report: dict[str, dict] = {}
    for f in FOOTPRINTS:
        scene["highlights"]["footprint"] = f
        path = os.path.join(work, f"fig8-{f}.json")
        json.dump(scene, open(path, "w"))
        j = json.loads(subprocess.run([a.glint, "coherence", path, "--frames", a.frames, "--gate",
                                       f"{GATE:g}", "--threads", "2"], check=True,
                                      capture_output=True, text=True).stdout)
        report[f] = j
        events[f] = {e["frame"]: {k: e[k] for k in ("appeared", "vanished", "split", "merged")}
                     for e in j["events"]}
        proj[f] = []
        for k in range(first, last + 1):
            d = os.path.join(work, f"{f}-{k}")
            subprocess.run([a.glint, "render", path, "--frame", str(k), "-o", d + ".exr", "--dump", d],
                           check=True, capture_output=True)
            proj[f].append(json.load(open(os.path.join(d, "projectors.json")))["projectors"])
            if k % 10 == 0:
                print(f"coherence_events: {f}: frame {k} of {first}:{last}", file=sys.stderr, flush=True)
    same = all(len(p) == len(t) and all(x["light"] == y["light"] and x["position"] == y["position"]
                                        for x, y in zip(p, t))
               for p, t in zip(proj["paper"], proj["traced"]))
    print(f"Same projectors (light, maximum point) with both footprints in every frame {a.frames}: "
          f"{'yes' if same else 'NO'}.\n")
    if not same:
        return 1

    def size(p: dict) -> float:
        # The gate's unit: eq. 8's larger half-size, which is the paper projector's box (the
        # projectors are the same in both runs, checked above).
        return max(p["half_sizes"][0], p["half_sizes"][1])

    def nearest(p: dict, others: list[dict]) -> tuple[int, float, float]:
        """(index, distance, gate ratio) of p's nearest same-light projector in `others`."""
        best = (-1, math.inf, math.inf)
        for j, q in enumerate(others):
            if q["light"] != p["light"]:
                continue
            dist = math.dist(p["position"], q["position"])
            if dist < best[1]:
                best = (j, dist, dist / max(size(p), size(q)))
        return best

    def fmt(e: dict | None) -> str:
        e = e or {}
        return ", ".join(f"{k} {e[k]}" for k in ("appeared", "vanished", "split", "merged") if e.get(k)) or "none"

    differ = [k for k in range(first + 1, last + 1)
              if (events["paper"].get(k) or {}) != (events["traced"].get(k) or {})]
    print(f"Frames whose events differ (gate {GATE:g} x eq. 8's half-sizes for both footprints): "
          f"{', '.join(map(str, differ)) if differ else 'none'}.\n")
    if differ:
        print("| frame | paper's events | traced's events | projector | nearest in the other frame "
              "(scene units) | over the gate |")
        print("|---|---|---|---|---|---|")
    for k in differ:
        ep, et = events["paper"].get(k), events["traced"].get(k)
        i = k - first
        rows = [("current", c) for c in (et or {}).get("appeared", []) + (ep or {}).get("appeared", [])]
        rows += [("previous", c) for c in (et or {}).get("vanished", []) + (ep or {}).get("vanished", [])]
        for side, c in sorted(set(rows)):
            here, there = (i, i - 1) if side == "current" else (i - 1, i)
            p = proj["paper"][here][c]
            j, dist, ratio = nearest(p, proj["paper"][there])
            print(f"| {k} | {fmt(ep)} | {fmt(et)} | {side} {c} | {dist:.3f} "
                  f"({'previous' if side == 'current' else 'current'} {j}) | {ratio / GATE:.2f} |")
    if differ:
        print(f"\n(Over the gate: the distance / ({GATE:g} x the larger of the two projectors' eq. 8 "
              "half-sizes); above 1, no match.)\n")

    print("How much the drawn box jumps per frame, over every continued step (`glint coherence`'s "
          "footprint_jump: the larger half-size change as larger / smaller - 1; the centre's move "
          "and its move relative to the maximum point, in the previous box's half-sizes; over the "
          "steps with both boxes drawn: a traced box whose rays find no region draws nothing, and a "
          "step that starts or stops drawing, or draws in neither frame, has no size change):\n")
    print("| footprint | steps | both drawn | starts / stops drawing | neither drawn | "
          "half-size change, median / max | centre move, median / max | "
          "offset move, median / max | largest rotation per frame (deg) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for f in FOOTPRINTS:
        j = report[f]["footprint_jump"]
        cells = [f"{j[m]['median']:.3f} / {j[m]['max']:.3f}"
                 for m in ("half_size_change", "centre_move_half_sizes", "offset_move_half_sizes")]
        print(f"| {f} | {j['steps']} | {j['drawn_steps']} | {j['starts_drawing']} / "
              f"{j['stops_drawing']} | {j['draws_neither']} | " + " | ".join(cells)
              + f" | {report[f]['max_rotation_per_frame_deg']:.2f} |")
    tracks = {f: {t["track"]: t for t in report[f]["tracks"]} for f in FOOTPRINTS}
    if not differ and tracks["paper"].keys() == tracks["traced"].keys():
        worst = sorted((t for t in tracks["traced"].values() if t["length"] > 1),
                       key=lambda t: -t["footprint_jump"]["half_size_change"]["max"])[:5]
        print("\nThe tracks where the traced box's size jumps most (the same tracks in both runs):\n")
        print("| track | frames | traced: half-size change max / offset move max | "
              "paper: half-size change max |")
        print("|---|---|---|---|")
        for t in worst:
            p = tracks["paper"][t["track"]]["footprint_jump"]
            tj = t["footprint_jump"]
            print(f"| {t['track']} | {t['first_frame']}:{t['last_frame']} | "
                  f"{tj['half_size_change']['max']:.3f} / {tj['offset_move_half_sizes']['max']:.3f} | "
                  f"{p['half_size_change']['max']:.3f} |")

    # Where a box drawn in both frames more than doubles or halves in a step: is it a region
    # the rays found almost nothing of (every ray ending within 1 % of eq. 8's size: a sliver
    # the moments still fit), and how did the other steps' rays end? (Steps with a box that
    # draws nothing, half-sizes 0, have no size change: counted above.)
    def drawn(p: dict) -> bool:
        return p["half_sizes"][0] > 0 and p["half_sizes"][1] > 0

    def change(p: dict, c: dict) -> float:  # footprint_step's half_size_change
        if not (drawn(p) and drawn(c)):
            return 0.0
        return max(max(a, b) / min(a, b) - 1 for a, b in zip(p["half_sizes"][:2], c["half_sizes"][:2]))

    def empty(f: int, i: int) -> bool:
        q = proj["traced"][f][i]
        return max(q["traced"]["extents"]) < 0.01 * size(proj["paper"][f][i])

    big = {f: 0 for f in FOOTPRINTS}
    empty_side, ends = 0, Counter()
    for t in tracks["traced"].values():
        idx = t["projector_index"]
        for k in range(1, len(idx)):
            fr = t["first_frame"] + k - first
            for f in FOOTPRINTS:
                pair = proj[f][fr - 1][idx[k - 1]], proj[f][fr][idx[k]]
                if change(*pair) <= 1:
                    continue
                big[f] += 1
                if f != "traced":
                    continue
                if empty(fr - 1, idx[k - 1]) or empty(fr, idx[k]):
                    empty_side += 1
                else:
                    for q in pair:
                        ends.update(q["traced"]["ends"])
    steps = report["traced"]["footprint_jump"]["steps"]
    print(f"\nSteps whose box, drawn in both frames, more than doubles or halves (half-size "
          f"change above 1): traced {big['traced']}, paper {big['paper']}, of {steps}. Of "
          f"traced's, {empty_side} have on one side a box whose rays all ended within 1 % of eq. "
          "8's half-size of p (a sliver the moments still fit); the rays of both boxes of the "
          "other " + str(big["traced"] - empty_side) + " ended: "
          + (", ".join(f"{k} {v}" for k, v in sorted(ends.items(), key=lambda x: -x[1])) or "-")
          + ".")
    # The boxes that draw nothing (not fitted: the empty box), by why: every ray ended at p,
    # the point outside its own region (N.H below s_t, or N.L <= 0: every ray's end is
    # "threshold" at 0) or its seed facing away from the eye ("silhouette"); or the rays
    # reached past p but the moments made no ellipse (the aspect-ratio test).
    unfitted = [q for frame in proj["traced"] for q in frame if not q["traced"]["fitted"]]
    at_p = Counter(q["traced"]["ends"][0] for q in unfitted if max(q["traced"]["extents"]) == 0)
    total = sum(len(frame) for frame in proj["traced"])
    print(f"\nTraced boxes that draw nothing (their rays found no region): {len(unfitted)} of "
          f"{total} projectors; every ray ended at p {sum(at_p.values())} (the point outside its "
          f"own region {at_p['threshold']}, its seed facing away {at_p['silhouette']}, other "
          f"{sum(at_p.values()) - at_p['threshold'] - at_p['silhouette']}), the moments made no "
          f"ellipse {len(unfitted) - sum(at_p.values())}.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
