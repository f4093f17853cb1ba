#!/usr/bin/env python3
"""studies/perf/bench_meshes.py -- the large meshes the speed benchmarks read, made on demand.

The 1M-face torus and torus knot (and the smaller rungs of the face-count ladder) come from
glint's own procedural generators (include/glint/mesh/procedural.h), written as OFF files so
that a benchmark loads them as a user's scan is loaded (the OFF reader, then adjacency and
curvature). Never committed: they are made into a scratch folder (default build/bench-meshes/)
and reused while the generator's output is the same.

    python3 studies/perf/bench_meshes.py [--glint build/glint] [--out DIR] NAME...
        NAME: KIND-UxV, e.g. torus-1000x500 (1,000,000 faces), torus_knot-3000x167

How: `glint curvature procedural:KIND --resolution UxV --ply` writes the mesh as glint makes it
(binary PLY, positions in double); this script keeps the positions and triangles and writes
them as ASCII OFF with 17 significant digits (the doubles round-trip exactly), so the OFF
mesh is the procedural mesh, bit for bit.
"""
from __future__ import annotations

import argparse
import os
import struct
import subprocess
import sys


def read_glint_ply(path: str) -> tuple[list[tuple[float, float, float]], list[tuple[int, int, int]]]:
    """The positions and triangles of a binary little-endian PLY as glint's write_ply writes
    it: every vertex property a double, faces as uchar count + int indices."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    if "format binary_little_endian 1.0" not in header:
        raise RuntimeError(f"{path}: not a binary little-endian PLY")
    nv = nf = 0
    props = 0
    element = None
    for line in header:
        w = line.split()
        if w[:2] == ["element", "vertex"]:
            nv, element = int(w[2]), "vertex"
        elif w[:2] == ["element", "face"]:
            nf, element = int(w[2]), "face"
        elif w and w[0] == "property" and element == "vertex":
            if w[1] != "double":
                raise RuntimeError(f"{path}: vertex property {w[-1]} is not a double")
            props += 1
    row = struct.Struct("<" + "d" * props)
    pos = []
    off = end
    for _ in range(nv):
        v = row.unpack_from(data, off)
        pos.append(v[:3])
        off += row.size
    face = struct.Struct("<Biii")
    tris = []
    for _ in range(nf):
        n, a, b, c = face.unpack_from(data, off)
        if n != 3:
            raise RuntimeError(f"{path}: a face with {n} corners")
        tris.append((a, b, c))
        off += face.size
    return pos, tris


def write_off(path: str, pos, tris) -> None:
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(f"OFF\n{len(pos)} {len(tris)} 0\n")
        f.writelines(f"{x!r} {y!r} {z!r}\n" for x, y, z in pos)
        f.writelines(f"3 {a} {b} {c}\n" for a, b, c in tris)
    os.replace(tmp, path)


def make(glint: str, name: str, out: str) -> str:
    """The OFF file for NAME (KIND-UxV), made unless it is there already."""
    kind, res = name.rsplit("-", 1)
    path = os.path.join(out, f"{name}.off")
    if os.path.exists(path):
        return path
    os.makedirs(out, exist_ok=True)
    ply = os.path.join(out, f"{name}.ply")
    print(f"bench_meshes: making {path}", file=sys.stderr)
    subprocess.run([glint, "curvature", f"procedural:{kind}", "--resolution", res, "--ball",
                    "paper", "--ply", ply], check=True, stdout=subprocess.DEVNULL)
    pos, tris = read_glint_ply(ply)
    write_off(path, pos, tris)
    os.remove(ply)
    return path


def main() -> int:
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap = argparse.ArgumentParser()
    ap.add_argument("--glint", default=os.path.join(root, "build", "glint"))
    ap.add_argument("--out", default=os.path.join(root, "build", "bench-meshes"))
    ap.add_argument("names", nargs="+")
    a = ap.parse_args()
    for n in a.names:
        print(make(a.glint, n, a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
