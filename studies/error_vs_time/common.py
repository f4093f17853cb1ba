"""studies/error_vs_time/common.py -- what every part of the error-against-time study shares.

A part (studies/error_vs_time/<part>.py) measures one knob family against a truth and returns a Part:
its CSV tables, its plots and a Markdown section. The driver (error_vs_time.py) runs the
parts, writes the files and the page. Everything here is deterministic except the times
themselves: the configuration grid, the CSV column order, the number formatting and the SVG
drawing depend only on the measured numbers, so two runs differ only where a time differs.

Conventions:
- Times are wall-clock milliseconds; each configuration is timed `reps` times (at least 5 in
  the full study) and reported as median, min and max. Repetitions of all configurations of
  one table are interleaved (config A, B, C, A, B, C, ...) so that the VM's speed swings hit
  every configuration alike.
- Errors are dimensionless unless the column name says otherwise (`_px`, `_edges`).
- A Pareto front is over (time, error), both minimised: a point is on it when no other point
  is at most as slow and at most as wrong, and strictly better in one.
"""
from __future__ import annotations

import csv
import dataclasses
import math
import os
import statistics
import subprocess
import time
from typing import Callable, Iterable, Sequence


@dataclasses.dataclass
class Context:
    """What a part is given: the binary, the grid size and the repetitions."""
    glint: str            # absolute path of the glint binary
    root: str             # the source tree (scenes/, build/meshes/)
    build: str            # the build folder (meshes under build/meshes)
    work: str             # scratch folder for the part's intermediate files (not committed)
    quick: bool           # reduced grid (ctest; under a minute for all parts together)
    reps: int             # timing repetitions per configuration (>= 5 in the full study)
    threads: int          # worker threads for every timed glint run

    def run(self, args: Sequence[str], **kw) -> subprocess.CompletedProcess:
        """Runs glint with args; raises with glint's stderr when it fails."""
        cmd = [self.glint, *args]
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=self.root, **kw)
        if p.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
        return p


@dataclasses.dataclass
class Table:
    """One CSV file: one row per configuration. `key` names the columns that identify a
    configuration; `expected` lists every configuration's key tuple, fixed by the grid before
    anything is measured, so that a configuration whose measurement went missing fails the
    check (studies/error_vs_time/check.py)."""
    name: str                       # file name without .csv
    columns: list[str]              # all columns, in order
    key: list[str]                  # the identifying columns (a prefix of the row's meaning)
    expected: list[tuple]           # key tuples of every configuration of the grid
    rows: list[dict] = dataclasses.field(default_factory=list)

    def add(self, **row):
        missing = [c for c in self.columns if c not in row]
        extra = [c for c in row if c not in self.columns]
        if missing or extra:
            raise ValueError(f"table {self.name}: missing columns {missing}, unknown {extra}")
        self.rows.append(row)


@dataclasses.dataclass
class Series:
    label: str
    points: list[tuple[float, float]]   # (time_ms, error)
    kind: str = "config"                # config | default | anchor | paper
    names: list[str] | None = None      # per-point label (drawn beside the point when short)


@dataclasses.dataclass
class Plot:
    name: str                # file name without .svg
    title: str
    xlabel: str
    ylabel: str
    series: list[Series]
    front: bool = True       # draw the Pareto front over every non-anchor point


@dataclasses.dataclass
class Part:
    name: str
    markdown: str            # the page's section for this part (starts with "## ")
    tables: list[Table]
    plots: list[Plot]


# ----------------------------------------------------------------------------------------
# Timing


def timed(fn: Callable[[], object]) -> tuple[float, object]:
    t0 = time.perf_counter()
    r = fn()
    return (time.perf_counter() - t0) * 1e3, r


def summarize(samples: Sequence[float]) -> dict:
    """median, min, max of a list of times (ms)."""
    return {"median": statistics.median(samples), "min": min(samples), "max": max(samples)}


def interleaved(configs: Sequence, reps: int, measure: Callable[[object], float]) -> list[list[float]]:
    """Runs measure(config) reps times per config, interleaving configs; returns per-config
    lists of the values measure returned (times in ms)."""
    out: list[list[float]] = [[] for _ in configs]
    for _ in range(reps):
        for i, c in enumerate(configs):
            out[i].append(measure(c))
    return out


def process_ms(ctx: Context, args: Sequence[str]) -> float:
    """Whole-process wall time of one glint run, output discarded."""
    t, _ = timed(lambda: ctx.run(args))
    return t


# ----------------------------------------------------------------------------------------
# Statistics


def percentile(values: Sequence[float], p: float) -> float:
    """Linear-interpolated percentile, p in [0, 100] (numpy's default method)."""
    v = sorted(values)
    if not v:
        return math.nan
    k = (len(v) - 1) * p / 100.0
    lo = math.floor(k)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def pareto_front(points: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
    """The points no other point dominates (both coordinates minimised), sorted by x."""
    pts = sorted(set(points))
    front: list[tuple[float, float]] = []
    best = math.inf
    for x, y in pts:
        if y < best:
            front.append((x, y))
            best = y
    return front


def on_front(p: tuple[float, float], points: Iterable[tuple[float, float]]) -> bool:
    """True when no other point is at most as slow and at most as wrong, better in one."""
    x, y = p
    return not any((a <= x and b <= y) and (a < x or b < y) for a, b in points)


# ----------------------------------------------------------------------------------------
# Output


def fmt(v) -> str:
    """Numbers in CSV files and tables: 6 significant digits, no locale, no exponent noise."""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v) or math.isinf(v):
            return repr(v)  # 'nan' / 'inf': check.py refuses them
        return f"{v:.6g}"
    return str(v)


def write_csv(path: str, table: Table) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(table.columns)
        for r in table.rows:
            w.writerow([fmt(r[c]) for c in table.columns])


def md_table(header: Sequence[str], rows: Iterable[Sequence]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(fmt(c) for c in r) + " |")
    return "\n".join(lines) + "\n"


_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf",
            "#bcbd22", "#7f7f7f"]


def _log_range(values: Sequence[float]) -> tuple[float, float]:
    lo, hi = min(values), max(values)
    lo_d = math.floor(math.log10(lo))
    hi_d = math.ceil(math.log10(hi))
    if hi_d == lo_d:
        hi_d += 1
    return float(lo_d), float(hi_d)


def write_svg(path: str, plot: Plot) -> None:
    """A log-log scatter: one marker per configuration, the Pareto front as a dashed step
    line, the default as a ringed marker, anchors (peer libraries, the paper) as squares and
    triangles of their own series. Non-positive values cannot be drawn on a log axis and are
    clipped to a tenth of the smallest positive value (the legend says so)."""
    W, H = 720, 480
    L, R, T, B = 78, 200, 40, 56
    pw, ph = W - L - R, H - T - B
    xs = [x for s in plot.series for x, _ in s.points]
    ys = [y for s in plot.series for _, y in s.points]
    pos_x = [x for x in xs if x > 0] or [1.0]
    pos_y = [y for y in ys if y > 0] or [1.0]
    clip_x, clip_y = min(pos_x) / 10, min(pos_y) / 10
    clipped = any(x <= 0 for x in xs) or any(y <= 0 for y in ys)
    x0, x1 = _log_range([max(x, clip_x) for x in xs] or [1.0])
    y0, y1 = _log_range([max(y, clip_y) for y in ys] or [1.0])

    def px(x):
        return L + (math.log10(max(x, clip_x)) - x0) / (x1 - x0) * pw

    def py(y):
        return T + ph - (math.log10(max(y, clip_y)) - y0) / (y1 - y0) * ph

    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
         f'viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H}" fill="white"/>',
         f'<text x="{L + pw / 2:.1f}" y="22" text-anchor="middle" font-size="14">{_esc(plot.title)}</text>']
    # Decade grid with 2..9 minor ticks.
    for d in range(int(x0), int(x1) + 1):
        for m in range(1, 10):
            v = m * 10.0 ** d
            if v < 10 ** x0 or v > 10 ** x1:
                continue
            X = px(v)
            o.append(f'<line x1="{X:.1f}" y1="{T}" x2="{X:.1f}" y2="{T + ph}" stroke="#ddd" '
                     f'stroke-width="{1 if m == 1 else 0.5}"/>')
            if m == 1:
                o.append(f'<text x="{X:.1f}" y="{T + ph + 16}" text-anchor="middle">{_dec(d)}</text>')
    for d in range(int(y0), int(y1) + 1):
        for m in range(1, 10):
            v = m * 10.0 ** d
            if v < 10 ** y0 or v > 10 ** y1:
                continue
            Y = py(v)
            o.append(f'<line x1="{L}" y1="{Y:.1f}" x2="{L + pw}" y2="{Y:.1f}" stroke="#ddd" '
                     f'stroke-width="{1 if m == 1 else 0.5}"/>')
            if m == 1:
                o.append(f'<text x="{L - 6}" y="{Y + 4:.1f}" text-anchor="end">{_dec(d)}</text>')
    o.append(f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>')
    o.append(f'<text x="{L + pw / 2:.1f}" y="{H - 14}" text-anchor="middle">{_esc(plot.xlabel)}</text>')
    o.append(f'<text transform="translate(18 {T + ph / 2:.1f}) rotate(-90)" '
             f'text-anchor="middle">{_esc(plot.ylabel)}</text>')
    if plot.front:
        pts = [p for s in plot.series if s.kind in ("config", "default") for p in s.points]
        front = pareto_front(pts)
        if front:
            d = f"M{px(front[0][0]):.1f},{py(front[0][1]):.1f}"
            for (xa, ya), (xb, yb) in zip(front, front[1:]):
                d += f" H{px(xb):.1f} V{py(yb):.1f}"
            o.append(f'<path d="{d}" fill="none" stroke="#444" stroke-dasharray="5,3"/>')
    legend = []
    ci = 0
    for s in plot.series:
        if s.kind == "default":
            colour = "#d62728"
        else:
            colour = _COLOURS[ci % len(_COLOURS)]
            ci += 1
        for i, (x, y) in enumerate(s.points):
            X, Y = px(x), py(y)
            o.append(_marker(s.kind, X, Y, colour))
            if s.names and i < len(s.names) and s.names[i]:
                o.append(f'<text x="{X + 6:.1f}" y="{Y - 5:.1f}" font-size="9" fill="{colour}">'
                         f'{_esc(s.names[i])}</text>')
        legend.append((s.kind, colour, s.label))
    if plot.front:
        legend.append(("front", "#444", "Pareto front"))
    if clipped:
        legend.append(("note", "#000", "values <= 0 drawn at the edge"))
    for i, (kind, colour, label) in enumerate(legend):
        Y = T + 12 + i * 18
        X = L + pw + 16
        if kind == "front":
            o.append(f'<line x1="{X - 6}" y1="{Y}" x2="{X + 6}" y2="{Y}" stroke="{colour}" stroke-dasharray="5,3"/>')
        elif kind != "note":
            o.append(_marker(kind, X, Y, colour))
        o.append(f'<text x="{X + 12}" y="{Y + 4}" font-size="11">{_esc(label)}</text>')
    o.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(o) + "\n")


def _marker(kind: str, X: float, Y: float, colour: str) -> str:
    if kind == "default":
        return (f'<circle cx="{X:.1f}" cy="{Y:.1f}" r="7" fill="none" stroke="{colour}" stroke-width="2"/>'
                f'<circle cx="{X:.1f}" cy="{Y:.1f}" r="3" fill="{colour}"/>')
    if kind == "anchor":
        return f'<rect x="{X - 4:.1f}" y="{Y - 4:.1f}" width="8" height="8" fill="{colour}"/>'
    if kind == "paper":
        return (f'<path d="M{X:.1f},{Y - 5:.1f} L{X + 5:.1f},{Y + 4:.1f} L{X - 5:.1f},{Y + 4:.1f} Z" '
                f'fill="{colour}"/>')
    return f'<circle cx="{X:.1f}" cy="{Y:.1f}" r="3.5" fill="{colour}"/>'


def _dec(d: int) -> str:
    return f"10<tspan dy='-6' font-size='9'>{d}</tspan>"


def _esc(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def ensure_dir(path: str) -> str:
    os.makedirs(path, exist_ok=True)
    return path
