#!/usr/bin/env python3
"""tools/flip_published.py [--update DOC] [--glint BUILD/glint] DIR -- glint's FLIP against the
reference implementation's published figures.

DIR holds the example pair of the nv-flip bindings (github.com/gfx-rs/nv-flip-rs, etc/:
tree-ref.png, tree-test.png, and tree-comparison-cli.png, the reference FLIP tool's magma
error map of the pair; Unsplash licence), which that repository's test holds to the figures
the reference tool printed for them at 67 ppd. The images are not part of glint: fetch them
and point DIR at them. Runs `glint diff --metric flip` on the pair and prints, as markdown,
glint's figures beside the published ones and the per-code difference of the heat maps (the
map part of glint's -o, without its colour bar). With --update, the text between DOC's
<!-- flip-published:begin --> and <!-- flip-published:end --> lines is replaced by the same.
"""
import json
import pathlib
import struct
import subprocess
import sys
import tempfile
import zlib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from doc_section import replace_section  # noqa: E402

# nv-flip-rs, nv-flip/src/lib.rs, test end_to_end ("pulled directly from the command line
# tool"): the mean, the reference's weighted percentile at 0.5, the maximum.
PUBLISHED = {"mean": 0.133285, "weighted_median": 0.333241, "max": 0.983044}


def read_png(path):
    """8-bit, non-interlaced PNG -> (width, height, channels, bytes); enough for these files."""
    data = pathlib.Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
    if depth != 8 or interlace != 0:
        raise ValueError(f"{path}: only 8-bit non-interlaced PNGs")
    ch = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
    raw, stride = zlib.decompress(idat), w * ch
    out, prev, i = bytearray(), bytearray(stride), 0
    for _ in range(h):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - ch] if x >= ch else 0
            b = prev[x]
            c = prev[x - ch] if x >= ch else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += line
        prev = line
    return w, h, ch, bytes(out)


def main(argv):
    args = argv[1:]
    doc, glint = None, str(pathlib.Path(__file__).resolve().parent.parent / "build" / "glint")
    while args and args[0].startswith("--"):
        if args[0] == "--update":
            doc, args = pathlib.Path(args[1]), args[2:]
        elif args[0] == "--glint":
            glint, args = args[1], args[2:]
        else:
            break
    if len(args) != 1:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    d = pathlib.Path(args[0])
    with tempfile.TemporaryDirectory() as tmp:
        heat = pathlib.Path(tmp) / "heat.png"
        run = subprocess.run([glint, "diff", str(d / "tree-ref.png"), str(d / "tree-test.png"),
                              "--metric", "flip", "--json", "-o", str(heat)],
                             capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stdout + run.stderr, file=sys.stderr)
            return 1
        ours = json.loads(run.stdout)
        w, h, c, theirs_map = read_png(d / "tree-comparison-cli.png")
        w2, h2, c2, ours_map = read_png(heat)
    hist = {}
    for y in range(h):
        for x in range(w):
            for k in range(3):
                diff = abs(theirs_map[(y * w + x) * c + k] - ours_map[(y * w2 + x) * c2 + k])
                hist[diff] = hist.get(diff, 0) + 1
    total = sum(hist.values())
    lines = ["`tools/flip_published.py DIR` on the nv-flip example pair "
             f"({w} x {h}, sRGB PNGs, LDR-FLIP at 67 ppd):", "",
             "| figure | published (reference tool) | glint | difference |",
             "|---|---:|---:|---:|"]
    for key, label in [("mean", "mean"), ("weighted_median", "weighted median"), ("max", "max")]:
        lines.append(f"| {label} | {PUBLISHED[key]:.6f} | {ours[key]:.6f} "
                     f"| {ours[key] - PUBLISHED[key]:+.1e} |")
    lines.append("")
    same = hist.get(0, 0)
    worst = max(hist)
    lines.append(f"Heat map against the reference tool's (tree-comparison-cli.png), per 8-bit "
                 f"code of R, G, B: {same} of {total} identical ({100.0 * same / total:.3f} %), "
                 + ", ".join(f"{hist[k]} off by {k}" for k in sorted(hist) if k > 0)
                 + f"; largest difference {worst}.")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if doc and not replace_section(doc, "flip-published", text):
        print(f"{doc}: no flip-published section", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
