"""studies/error_vs_time/loop_subdivision.py -- Loop subdivision of a triangle mesh in OFF, for the
footprint part's faceting bound: a finer mesh of the smooth surface a coarse real mesh (CGAL's
head.off) stands for, so that the thresholded region of the coarse mesh can be compared with
that of the surface (docs/error-vs-time.md, "The faceting bound").

Loop (1987): each edge gets a new vertex, 3/8 of its two ends plus 1/8 of the two opposite
vertices (1/2 and 1/2 on a boundary edge); each old vertex of valence n moves to
(1 - n beta) v + beta * (sum of its neighbours), beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n
(a boundary vertex: 3/4 v + 1/8 of each of its two boundary neighbours); each triangle becomes
four, wound as the original. Pure Python: a few thousand faces in about a second.
"""
from __future__ import annotations

import math


def read_off(path: str) -> tuple[list[tuple[float, float, float]], list[tuple[int, int, int]]]:
    tok = open(path).read().split()
    if not tok or tok[0] != "OFF":
        raise ValueError(f"{path}: not an OFF file")
    nv, nf = int(tok[1]), int(tok[2])
    i = 4
    vertices = [(float(tok[i + 3 * k]), float(tok[i + 3 * k + 1]), float(tok[i + 3 * k + 2]))
                for k in range(nv)]
    i += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(tok[i])
        if n != 3:
            raise ValueError(f"{path}: a face of {n} corners (triangles only)")
        faces.append((int(tok[i + 1]), int(tok[i + 2]), int(tok[i + 3])))
        i += n + 1
    return vertices, faces


def write_off(path: str, vertices, faces) -> None:
    with open(path, "w") as f:
        f.write(f"OFF\n{len(vertices)} {len(faces)} 0\n")
        for v in vertices:
            f.write(f"{v[0]!r} {v[1]!r} {v[2]!r}\n")
        for t in faces:
            f.write(f"3 {t[0]} {t[1]} {t[2]}\n")


def subdivide(vertices, faces):
    """One Loop step: (vertices, faces) of the finer mesh."""
    opposite: dict[tuple[int, int], list[int]] = {}
    for t in faces:
        for k in range(3):
            a, b = t[k], t[(k + 1) % 3]
            opposite.setdefault((min(a, b), max(a, b)), []).append(t[(k + 2) % 3])
    neighbours = [set() for _ in vertices]
    boundary = [[] for _ in vertices]
    for (a, b), opp in opposite.items():
        neighbours[a].add(b)
        neighbours[b].add(a)
        if len(opp) == 1:
            boundary[a].append(b)
            boundary[b].append(a)
    out = []
    for i, v in enumerate(vertices):
        if boundary[i]:
            if len(boundary[i]) == 2:
                a, b = vertices[boundary[i][0]], vertices[boundary[i][1]]
                out.append(tuple(0.75 * v[c] + 0.125 * (a[c] + b[c]) for c in range(3)))
            else:  # a non-manifold corner: kept
                out.append(v)
            continue
        n = len(neighbours[i])
        beta = (5 / 8 - (3 / 8 + math.cos(2 * math.pi / n) / 4) ** 2) / n
        s = [sum(vertices[j][c] for j in sorted(neighbours[i])) for c in range(3)]
        out.append(tuple((1 - n * beta) * v[c] + beta * s[c] for c in range(3)))
    edge_vertex: dict[tuple[int, int], int] = {}
    for (a, b), opp in sorted(opposite.items()):
        if len(opp) == 2:
            c, d = opp
            p = tuple(0.375 * (vertices[a][k] + vertices[b][k]) + 0.125 * (vertices[c][k] + vertices[d][k])
                      for k in range(3))
        else:
            p = tuple(0.5 * (vertices[a][k] + vertices[b][k]) for k in range(3))
        edge_vertex[(a, b)] = len(out)
        out.append(p)

    def e(a, b):
        return edge_vertex[(min(a, b), max(a, b))]

    finer = []
    for a, b, c in faces:
        ab, bc, ca = e(a, b), e(b, c), e(c, a)
        finer += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    return out, finer


def subdivide_file(src: str, dst: str, levels: int) -> int:
    """Writes src subdivided `levels` times to dst; returns the face count."""
    v, f = read_off(src)
    for _ in range(levels):
        v, f = subdivide(v, f)
    write_off(dst, v, f)
    return len(f)
