"""studies/error_vs_time/regions.py -- what the footprint part measures of the thresholded regions
beyond the IoU (studies/error_vs_time/footprint.py):

- components: the 8-connected components of a binary pixel set (the mask's regions);
- uncovered: the mask's pixels in regions the highlight does not touch at all (a region with
  no maximum specular point, so no projector: no footprint can cover it);
- best_ellipse: per region, the ellipse in screen space with the region's pixel moments
  (centroid, covariance: semi-axes 2 sqrt(eigenvalue)), then polished by Nelder-Mead on the
  IoU itself: an estimate of the best IoU one ellipse per region can reach against the mask,
  whatever the method (a projected circle is an ellipse on the tangent plane, nearly one on
  the screen); and the same over the regions a footprint touches, the others left uncovered
  (the best a footprint with one ellipse per projector can reach);
- tangent_centroid: the centroid of a region's surface points (lifted from the pixels by the
  Z AOV, orthographic camera) projected on the tangent plane at a point, each pixel weighted
  by the area its surface patch projects to there: |n . N_p| / |n . V| (n the N AOV).
Pure Python; deterministic.
"""
from __future__ import annotations

import math


def components(inside: list[bool], w: int, h: int) -> list[list[int]]:
    """8-connected components of the pixels where inside[i], each a list of pixel indices,
    in the order of their first pixel."""
    label = [-1] * (w * h)
    out: list[list[int]] = []
    for i in range(w * h):
        if label[i] >= 0 or not inside[i]:
            continue
        c = len(out)
        label[i] = c
        stack, px = [i], []
        while stack:
            j = stack.pop()
            px.append(j)
            x, y = j % w, j // w
            for dy in (-1, 0, 1):
                yy = y + dy
                if not 0 <= yy < h:
                    continue
                for dx in (-1, 0, 1):
                    xx = x + dx
                    if 0 <= xx < w:
                        k = yy * w + xx
                        if label[k] < 0 and inside[k]:
                            label[k] = c
                            stack.append(k)
        out.append(sorted(px))
    return out


def uncovered(mask: list[bool], highlight: list[bool], w: int, h: int) -> tuple[int, int]:
    """(regions, pixels) of the mask that no highlight pixel touches."""
    n = px = 0
    for comp in components(mask, w, h):
        if not any(highlight[i] for i in comp):
            n += 1
            px += len(comp)
    return n, px


def _ellipse_pixels(params, w: int, h: int) -> set[int]:
    cx, cy, a, b, ang = params
    if not (a > 0 and b > 0):
        return set()
    ca, sa = math.cos(ang), math.sin(ang)
    r = max(a, b)
    out = set()
    for y in range(max(0, int(cy - r) - 1), min(h, int(cy + r) + 2)):
        for x in range(max(0, int(cx - r) - 1), min(w, int(cx + r) + 2)):
            dx, dy = x + 0.5 - cx, y + 0.5 - cy
            u, v = ca * dx + sa * dy, -sa * dx + ca * dy
            if (u / a) ** 2 + (v / b) ** 2 <= 1:
                out.add(y * w + x)
    return out


def _iou(region: set[int], params, w: int, h: int) -> float:
    e = _ellipse_pixels(params, w, h)
    union = len(region | e)
    return len(region & e) / union if union else 0.0


def moment_ellipse(px: list[int], w: int):
    """(cx, cy, a, b, angle) of the ellipse with the pixels' centroid and covariance."""
    n = len(px)
    xs = [j % w + 0.5 for j in px]
    ys = [j // w + 0.5 for j in px]
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs) / n
    syy = sum((y - my) ** 2 for y in ys) / n
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / n
    tr, det = (sxx + syy) / 2, sxx * syy - sxy * sxy
    d = math.sqrt(max(0.0, tr * tr - det))
    l1, l2 = tr + d, max(tr - d, 1.0 / 12)  # a one-pixel-wide region has variance 1/12
    return (mx, my, 2 * math.sqrt(l1), 2 * math.sqrt(l2), 0.5 * math.atan2(2 * sxy, sxx - syy))


def best_ellipse(px: list[int], w: int, h: int, iterations: int = 150):
    """(moment ellipse, polished ellipse) of one region: the moment ellipse's parameters,
    then Nelder-Mead's on the IoU itself from there."""
    region = set(px)
    p0 = list(moment_ellipse(px, w))
    f = lambda p: -_iou(region, p, w, h)  # noqa: E731
    steps = [1.0, 1.0, 0.1 * p0[2], 0.1 * p0[3], 0.05]
    simplex = [p0] + [[p0[i] + (steps[i] if i == j else 0.0) for i in range(5)] for j in range(5)]
    vals = [f(p) for p in simplex]
    for _ in range(iterations):
        order = sorted(range(6), key=lambda i: (vals[i], i))
        simplex = [simplex[i] for i in order]
        vals = [vals[i] for i in order]
        cen = [sum(simplex[i][k] for i in range(5)) / 5 for k in range(5)]
        xr = [cen[k] + (cen[k] - simplex[5][k]) for k in range(5)]
        fr = f(xr)
        if fr < vals[0]:
            xe = [cen[k] + 2 * (cen[k] - simplex[5][k]) for k in range(5)]
            fe = f(xe)
            simplex[5], vals[5] = (xe, fe) if fe < fr else (xr, fr)
        elif fr < vals[4]:
            simplex[5], vals[5] = xr, fr
        else:
            xc = [cen[k] + 0.5 * (simplex[5][k] - cen[k]) for k in range(5)]
            fc = f(xc)
            if fc < vals[5]:
                simplex[5], vals[5] = xc, fc
            else:
                for i in range(1, 6):
                    simplex[i] = [simplex[0][k] + 0.5 * (simplex[i][k] - simplex[0][k]) for k in range(5)]
                    vals[i] = f(simplex[i])
    best = min(range(6), key=lambda i: (vals[i], i))
    return p0, simplex[best] if vals[best] < f(p0) else p0


def ellipse_bound(mask: list[bool], w: int, h: int, highlight: list[bool] | None = None,
                  iterations: int = 150) -> tuple[float, ...]:
    """One ellipse per region of the mask: the IoU over all regions together (intersections
    and unions summed region by region) of the moment ellipses and of the polished ones.
    Given the highlight, also the same two over the regions it touches, each region it does
    not touch (no projector there: no per-projector footprint covers it) counted whole in the
    union and not in the intersection: what a footprint with one ellipse per projector can
    reach. Returns (moments, polished) or (moments, polished, moments with a projector,
    polished with a projector); `iterations`: best_ellipse's polish (0: the moments only,
    the polished figures then meaningless)."""
    sums = [[0, 0] for _ in range(4)]  # [moment, polished, ...] x [intersection, union]
    for px in components(mask, w, h):
        region = set(px)
        reached = highlight is None or any(highlight[i] for i in px)
        for k, params in enumerate(best_ellipse(px, w, h, iterations)):
            e = _ellipse_pixels(params, w, h)
            inter, union = len(region & e), len(region | e)
            sums[k][0] += inter
            sums[k][1] += union
            sums[k + 2][0] += inter if reached else 0
            sums[k + 2][1] += union if reached else len(region)
    out = tuple(a / b if b else 0.0 for a, b in sums)
    return out if highlight is not None else out[:2]


def tangent_centroid(px: list[int], w: int, h: int, view_height: float, eye_z: float,
                     z: list[float], nx: list[float], ny: list[float], nz: list[float],
                     p, n_p, e_max, e_min) -> tuple[float, float]:
    """The region's centroid on the tangent plane at p (coordinates along e_max, e_min) for an
    orthographic camera at (0, 0, eye_z) looking down -z with view height `view_height`
    (square image), object space = world space."""
    def dot(a, b):
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    sw = su = sv = 0.0
    for i in range(len(px)):
        j = px[i]
        x, y = j % w, j // w
        q = ((x + 0.5) / w * view_height - view_height / 2,
             view_height / 2 - (y + 0.5) / h * view_height, eye_z - z[j])
        n = (nx[j], ny[j], nz[j])
        wgt = abs(dot(n, n_p)) / max(1e-6, abs(n[2]))
        d = (q[0] - p[0], q[1] - p[1], q[2] - p[2])
        sw += wgt
        su += wgt * dot(d, e_max)
        sv += wgt * dot(d, e_min)
    return (su / sw, sv / sw) if sw > 0 else (math.nan, math.nan)
