"""studies/error_vs_time/coherence_events.py [--glint BIN] [--frames A:B] -- why fig. 8's rotating
knot has other tracker events with "footprint": "traced" than with "paper" (issue 28's
coherence goal): for every frame whose events differ, the projectors involved, the distance
from each to its nearest projector of the other frame (same light), and that distance in
each footprint's gate unit (the tracker matches within gate * the larger of the two
projectors' largest half-sizes, gate 2; highlight/tracking.h). Checks first that both
footprints give the same projectors (light, maximum point) in every frame, so that any
difference is the gate's unit and not a point found or lost. Markdown on stdout, progress on
stderr. About 20 s (2 x 90 renders of a 2,880-face knot with --dump, and two coherence runs)."""
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

FOOTPRINTS = ("paper", "traced")
GATE = 2.0  # glint coherence's default


def main() -> int:
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    ap = argparse.ArgumentParser()
    ap.add_argument("--glint", default=os.path.join(root, "build", "glint"))
    ap.add_argument("--frames", default="0:89")
    a = ap.parse_args()
    first, last = (int(x) for x in a.frames.split(":"))
    work = tempfile.mkdtemp(prefix="coherence-events-")
    scene = json.load(open(os.path.join(root, "scenes", "fig8_knot_rotating.json")))
    scene.pop("comment", None)
    proj: dict[str, list[list[dict]]] = {}
    events: dict[str, dict[int, dict]] = {}
    for f in FOOTPRINTS:
        scene["highlights"]["footprint"] = f
        path = os.path.join(work, f"fig8-{f}.json")
        json.dump(scene, open(path, "w"))
        j = json.loads(subprocess.run([a.glint, "coherence", path, "--frames", a.frames, "--gate",
                                       f"{GATE:g}", "--threads", "2"], check=True,
                                      capture_output=True, text=True).stdout)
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

    print("| frame | paper's events | traced's events | projector | nearest in the other frame "
          "(scene units) | over paper's gate | over traced's gate |")
    print("|---|---|---|---|---|---|---|")
    for k in range(first + 1, last + 1):
        ep, et = events["paper"].get(k), events["traced"].get(k)
        if (ep or {}) == (et or {}):
            continue
        i = k - first
        # The projectors whose match differs: the current ones the traced run calls appeared,
        # the previous ones it calls vanished (the indices are the same in both runs).
        rows = [("current", c) for c in (et or {}).get("appeared", []) + (ep or {}).get("appeared", [])]
        rows += [("previous", c) for c in (et or {}).get("vanished", []) + (ep or {}).get("vanished", [])]
        for side, c in sorted(set(rows)):
            here, there = (i, i - 1) if side == "current" else (i - 1, i)
            r = {f: nearest(proj[f][here][c], proj[f][there]) for f in FOOTPRINTS}
            print(f"| {k} | {fmt(ep)} | {fmt(et)} | {side} {c} | {r['paper'][1]:.3f} "
                  f"({'previous' if side == 'current' else 'current'} {r['paper'][0]}) | "
                  f"{r['paper'][2] / GATE:.2f} | {r['traced'][2] / GATE:.2f} |")
    print(f"\n(Over a gate: the distance / ({GATE:g} x the larger of the two projectors' largest "
          "half-sizes), with that footprint's half-sizes; above 1, no match.)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
