#!/usr/bin/env python3
"""studies/error_vs_time/check.py DIR -- checks the study's output folder (ctest runs it after
`tools/error_vs_time.sh --quick`): every table of DIR/manifest.json exists as DIR/<t>.csv
with exactly its columns; every configuration the grid expected has exactly one row (none
missing, none extra); every value outside the key columns is a finite number; every plot
is a non-empty SVG; the full study used at least 5 repetitions. Prints each failure and
exits 1 on any, 0 otherwise."""
import csv
import json
import math
import os
import sys


def main() -> int:
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    bad: list[str] = []
    try:
        m = json.load(open(os.path.join(d, "manifest.json")))
    except (OSError, ValueError) as e:
        print(f"check: {d}/manifest.json: {e}")
        return 1
    if not m.get("quick") and m.get("reps", 0) < 5:
        bad.append(f"full study with {m.get('reps')} repetitions (at least 5)")
    if not m["tables"]:
        bad.append("no tables")
    for name, t in m["tables"].items():
        path = os.path.join(d, name + ".csv")
        try:
            rows = list(csv.reader(open(path, newline="")))
        except OSError as e:
            bad.append(f"{path}: {e}")
            continue
        if not rows or rows[0] != t["columns"]:
            bad.append(f"{path}: header {rows[0] if rows else None} is not {t['columns']}")
            continue
        cols = rows[0]
        key_idx = [cols.index(k) for k in t["key"]]
        seen: dict[tuple, int] = {}
        for n, r in enumerate(rows[1:], start=2):
            if len(r) != len(cols):
                bad.append(f"{path}:{n}: {len(r)} fields, expected {len(cols)}")
                continue
            k = tuple(r[i] for i in key_idx)
            seen[k] = seen.get(k, 0) + 1
            for i, v in enumerate(r):
                if i in key_idx:
                    continue
                try:
                    x = float(v)
                except ValueError:
                    bad.append(f"{path}:{n}: column {cols[i]} = {v!r} is not a number")
                    continue
                if not math.isfinite(x):
                    bad.append(f"{path}:{n}: column {cols[i]} = {v} is not finite")
        expected = [tuple(k) for k in t["expected"]]
        if not expected:
            bad.append(f"{path}: the grid expects no configuration")
        for k in expected:
            if seen.get(k, 0) == 0:
                bad.append(f"{path}: configuration {dict(zip(t['key'], k))} missing")
        for k, c in seen.items():
            if k not in expected:
                bad.append(f"{path}: configuration {dict(zip(t['key'], k))} not in the grid")
            elif c > 1:
                bad.append(f"{path}: configuration {dict(zip(t['key'], k))} appears {c} times")
    for p in m.get("plots", []):
        path = os.path.join(d, p + ".svg")
        if not os.path.isfile(path) or os.path.getsize(path) < 200 or "</svg>" not in open(path).read():
            bad.append(f"{path}: missing or not a complete SVG")
    for b in bad:
        print(f"check: {b}")
    print(f"check: {d}: {len(m['tables'])} tables, {len(m.get('plots', []))} plots, "
          f"{'FAIL' if bad else 'ok'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
