"""studies/error_vs_time/exr.py -- a small pure-Python reader for the EXR files glint writes.

glint writes scanline OpenEXR files of float32 channels (R, G, B, A and the AOVs) with ZIP
compression (src/image/write_image.cpp). The study needs their pixels (the `mask` and
`highlight` AOVs, the colour of supersampled renders) and this machine has neither numpy nor
Python bindings of OpenEXR, so this reads exactly that subset and refuses anything else:

- single-part scanline files (no tiles, no deep data, no multi-part), version 2;
- channels of pixel type FLOAT (2) only (no HALF, no UINT), sampling 1 x 1;
- compression NONE (0), ZIPS (2, one scanline per chunk) or ZIP (3, 16 scanlines per chunk).

ZIP chunk layout (OpenEXR's ZipCompressor): zlib data; inflated bytes t are "predicted"
(t[0] kept, t[i] = t[i-1] + d[i] - 128 mod 256) and "interleaved" (the first half of the
buffer holds the even bytes of the original, the second half the odd bytes). Within a chunk,
scanlines follow each other; within a scanline, channels in the header's (alphabetical)
order, each `width` little-endian values. Pixel (x, y) of channel c is
`Image.channels[c][y * width + x]` (y = 0 is the top row, data window origin).
"""
from __future__ import annotations

import array
import dataclasses
import struct
import sys
import zlib

@dataclasses.dataclass
class Image:
    width: int
    height: int
    channels: dict[str, array.array]   # name -> width * height float32 values, row-major

    def channel(self, name: str) -> array.array:
        if name not in self.channels:
            raise KeyError(f"no channel {name!r} (has {sorted(self.channels)})")
        return self.channels[name]


_MINUS_128 = bytes((b - 128) & 0xFF for b in range(256))


def _prefix_sum_mod_256(d: bytes) -> bytes:
    """t[i] = d[0] + ... + d[i] (mod 256), without a Python loop per byte: the bytes sit in
    16-bit lanes of one big integer (lane i at bit 16 i), and log2(n) shifted additions
    (Hillis-Steele) each followed by masking every lane to its low byte compute the scan; the
    lanes never carry into each other (255 + 255 < 2^16)."""
    n = len(d)
    lanes = bytearray(2 * n)
    lanes[0::2] = d
    x = int.from_bytes(lanes, "little")
    mask = int.from_bytes(b"\xff\x00" * n, "little")
    k = 1
    while k < n:
        x = (x + (x << (16 * k))) & mask
        k *= 2
    return x.to_bytes(2 * n, "little")[0::2]


def _undo_predictor_and_interleave(d: bytes) -> bytes:
    """OpenEXR ZIP's two steps, reversed: the predictor t[0] = d[0], t[i] = t[i-1] + d[i] - 128
    (mod 256) is a prefix sum of d[0], d[1] - 128, d[2] - 128, ...; then the first half of t
    holds the even bytes and the second half the odd bytes."""
    n = len(d)
    if n == 0:
        return b""
    t = _prefix_sum_mod_256(d[:1] + d[1:].translate(_MINUS_128))
    out = bytearray(n)
    half = (n + 1) // 2
    out[0::2] = t[:half]
    out[1::2] = t[half:]
    return bytes(out)


def _undo_predictor_slow(d: bytes) -> bytes:
    """The predictor's definition, one byte at a time (the tests' reference)."""
    t = bytearray(d)
    for i in range(1, len(t)):
        t[i] = (t[i - 1] + d[i] - 128) & 0xFF
    out = bytearray(len(t))
    half = (len(t) + 1) // 2
    out[0::2] = t[:half]
    out[1::2] = t[half:]
    return bytes(out)


def read(path: str) -> Image:
    """Reads the file (compression NONE, ZIPS or ZIP)."""
    with open(path, "rb") as f:
        data = f.read()
    def fail(msg):
        raise ValueError(f"{path}: {msg}")
    if len(data) < 8 or struct.unpack_from("<i", data, 0)[0] != 20000630:
        fail("not an OpenEXR file")
    version = struct.unpack_from("<I", data, 4)[0]
    if version & 0xFF != 2 or version & (0x200 | 0x800 | 0x1000):  # tiled, deep, multi-part
        fail(f"unsupported EXR version/flags {version:#x} (single-part scanline only)")
    pos = 8
    chans: list[tuple[str, int]] = []
    compression = None
    window = None
    while True:
        end = data.index(b"\0", pos)
        name = data[pos:end].decode()
        pos = end + 1
        if not name:
            break
        end = data.index(b"\0", pos)
        typ = data[pos:end].decode()
        pos = end + 1
        size = struct.unpack_from("<i", data, pos)[0]
        pos += 4
        value = data[pos:pos + size]
        pos += size
        if name == "channels" and typ == "chlist":
            p = 0
            while value[p] != 0:
                e = value.index(b"\0", p)
                cname = value[p:e].decode()
                ptype, _linear, xs, ys = struct.unpack_from("<iB3xii", value, e + 1)
                if (xs, ys) != (1, 1):
                    fail(f"channel {cname}: subsampled channels are not supported")
                chans.append((cname, ptype))
                p = e + 1 + 16
        elif name == "compression":
            compression = value[0]
        elif name == "dataWindow":
            window = struct.unpack("<iiii", value)
    if window is None or compression is None or not chans:
        fail("header lacks channels, compression or dataWindow")
    if any(t != 2 for _, t in chans):
        fail("only FLOAT (32-bit) channels are supported")
    lines_per_chunk = {0: 1, 2: 1, 3: 16}.get(compression)
    if lines_per_chunk is None:
        fail(f"compression {compression} is not supported (NONE, ZIPS, ZIP only)")
    xmin, ymin, xmax, ymax = window
    width, height = xmax - xmin + 1, ymax - ymin + 1
    chunks = (height + lines_per_chunk - 1) // lines_per_chunk
    offsets = struct.unpack_from(f"<{chunks}Q", data, pos)
    out = {name: array.array("f", bytes(4 * width * height)) for name, _ in chans}
    row_bytes = 4 * width
    for off in offsets:
        y, size = struct.unpack_from("<ii", data, off)
        raw = data[off + 8:off + 8 + size]
        lines = min(lines_per_chunk, ymax + 1 - y)
        expect = lines * row_bytes * len(chans)
        if compression != 0 and size < expect:
            raw = _undo_predictor_and_interleave(zlib.decompress(raw))
        if len(raw) != expect:
            fail(f"chunk at line {y}: {len(raw)} bytes, expected {expect}")
        p = 0
        for line in range(lines):
            row = y - ymin + line
            for name, _ in chans:
                vals = array.array("f", raw[p:p + row_bytes])
                if sys.byteorder != "little":
                    vals.byteswap()
                out[name][row * width:(row + 1) * width] = vals
                p += row_bytes
    return Image(width, height, out)
