#!/usr/bin/python3
"""Writes the 16x16 test pictures of tests/pov/image_formats*.pov in the formats POV-Ray
3.7 reads besides PNG: Targa (raw, RLE, 8/16/24/32-bit, colour-mapped), PPM/PGM (binary,
ASCII, 16-bit), Radiance HDR (run-length and flat) and GIF (palette with a transparent
entry, LZW written with a clear code before the codes would widen). JPEG pictures come
from make-jpeg.c (libjpeg). Run from the top folder: /usr/bin/python3 tests/data/io/make-formats.py
"""
import struct
import numpy as np

OUT = "tests/pov/"
W = H = 16
y, x = np.mgrid[0:H, 0:W]
RGB = np.stack([16 * x + y, 255 - (16 * y + x), (x * y * 7 + 40) % 256], -1).astype(np.uint8)
ALPHA = (17 * x).astype(np.uint8)
GREY = ((x * 16 + y * 3) % 256).astype(np.uint8)
# 16 colours in 4x4 blocks, for palette files
PAL = np.array([[(i * 53) % 256, (i * 97 + 30) % 256, (255 - i * 16)] for i in range(16)],
               np.uint8)
IDX = ((y // 4) * 4 + (x // 4)).astype(np.uint8)
# wide runs that cross rows, for RLE
BLOCKS = np.stack([(y * 40) % 256, (y * 13 + x // 6 * 90) % 256, 200 - y * 8], -1).astype(np.uint8)
BLOCKS[8:] = BLOCKS[8:, :1] // 2 * 0 + BLOCKS[8::2, :1].repeat(2, 0)  # pairs of equal rows


def tga(name, kind, pix, bits, top_down=False, cmap=None, rle=False):
    """pix: H x W x bytes-per-pixel array of stored bytes (BGR(A) order already)."""
    desc = (0x20 if top_down else 0) | (8 if bits == 32 else 1 if bits == 16 else 0)
    cm = b""
    cmlen = cmsiz = 0
    if cmap is not None:
        cmlen, cmsiz = len(cmap), 24
        cm = bytes(cmap[:, ::-1].tobytes())
    head = struct.pack("<BBBHHBHHHHBB", 0, 1 if cmap is not None else 0, kind, 0, cmlen, cmsiz,
                       0, 0, W, H, bits, desc)
    rows = pix if top_down else pix[::-1]
    flat = [bytes(p) for p in rows.reshape(W * H, -1)]
    if not rle:
        data = b"".join(flat)
    else:  # greedy packets of up to 128 across row ends, as many writers make them
        data, i = b"", 0
        while i < len(flat):
            j = i
            while j + 1 < len(flat) and flat[j + 1] == flat[i] and j - i < 127:
                j += 1
            if j > i:
                data += bytes([0x80 | (j - i)]) + flat[i]
                i = j + 1
                continue
            j = i
            while j + 1 < len(flat) and flat[j + 1] != flat[j] and j - i < 127:
                j += 1
            data += bytes([j - i]) + b"".join(flat[i:j + 1])
            i = j + 1
    open(OUT + name, "wb").write(head + cm + data)


def pnm(name, magic, arr, maxval):
    chans = arr.reshape(H, W, -1)
    head = b"%s\n%d %d\n%d\n" % (magic.encode(), W, H, maxval)
    if magic in ("P3", "P2"):
        body = "\n".join(" ".join(str(v) for v in row.ravel()) for row in chans).encode() + b"\n"
    elif maxval > 255:
        body = chans.astype(">u2").tobytes()
    else:
        body = chans.astype(np.uint8).tobytes()
    open(OUT + name, "wb").write(head + body)


def rgbe(c):
    m = max(c)
    if m < 1e-32:
        return (0, 0, 0, 0)
    f, e = np.frexp(m)
    s = f * 256.0 / m
    return tuple(int(v * s) for v in c) + (int(e) + 128,)


def hdr(name, rle):
    img = RGB.astype(np.float64) / 255.0 * (0.4 + x[..., None] / 16.0)
    out = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (H, W)
    for row in img:
        px = [rgbe(c) for c in row]
        if not rle:
            out += b"".join(bytes(p) for p in px)
            continue
        out += bytes([2, 2, W >> 8, W & 255])
        for ch in range(4):
            vals = [p[ch] for p in px]
            i = 0
            while i < W:  # runs of 3 or more, else literals
                j = i
                while j + 1 < W and vals[j + 1] == vals[i] and j - i < 126:
                    j += 1
                if j - i >= 2:
                    out += bytes([128 + j - i + 1, vals[i]])
                    i = j + 1
                else:
                    k = min(W, i + 2)
                    out += bytes([k - i]) + bytes(vals[i:k])
                    i = k
    open(OUT + name, "wb").write(out)


def gif(name, transparent):
    n = len(PAL)
    bits = 4
    head = b"GIF89a" + struct.pack("<HHBBB", W, H, 0x80 | (bits - 1), 0, 0) + PAL.tobytes()
    gce = b"!\xf9\x04" + bytes([1 if transparent is not None else 0, 0, 0,
                                 transparent or 0]) + b"\x00"
    desc = b"," + struct.pack("<HHHHB", 0, 0, W, H, 0)
    # LZW with code size 4: codes 0..15 literal, 16 clear, 17 end; 5-bit codes. A clear
    # code every 14 literals keeps the table from growing past 31 entries.
    codes, acc, nbits, out = [], 0, 0, b""
    for i, v in enumerate(IDX.ravel()):
        if i % 14 == 0:
            codes.append(16)
        codes.append(int(v))
    codes.append(17)
    for c in codes:
        acc |= c << nbits
        nbits += 5
        while nbits >= 8:
            out += bytes([acc & 255])
            acc >>= 8
            nbits -= 8
    if nbits:
        out += bytes([acc & 255])
    blocks = b"".join(bytes([len(out[i:i + 255])]) + out[i:i + 255] for i in range(0, len(out), 255))
    open(OUT + name, "wb").write(head + gce + desc + bytes([bits]) + blocks + b"\x00;")


bgr = RGB[..., ::-1]
tga("fmt_rgb24.tga", 2, bgr, 24)
tga("fmt_rgba32_top.tga", 2, np.concatenate([bgr, ALPHA[..., None]], -1), 32, top_down=True)
r5, g5, b5 = (RGB[..., 0] >> 3).astype(np.uint16), (RGB[..., 1] >> 3).astype(np.uint16), (RGB[..., 2] >> 3).astype(np.uint16)
v16 = (((x % 2) << 15) | (r5 << 10) | (g5 << 5) | b5).astype("<u2")
tga("fmt_rgb16.tga", 2, v16.view(np.uint8).reshape(H, W, 2), 16)
tga("fmt_grey8.tga", 3, GREY[..., None], 8)
tga("fmt_cmap.tga", 1, IDX[..., None], 8, cmap=PAL)
tga("fmt_cmap_rle.tga", 9, IDX[..., None], 8, cmap=PAL, top_down=True, rle=True)
tga("fmt_rle24.tga", 10, BLOCKS[..., ::-1], 24, rle=True)
pnm("fmt_p6.ppm", "P6", RGB, 255)
pnm("fmt_p3.ppm", "P3", RGB, 255)
pnm("fmt_p6_16.ppm", "P6", RGB.astype(np.uint32) * 257 - x[..., None] * 3, 65535)
pnm("fmt_p5.pgm", "P5", GREY, 255)
pnm("fmt_p2.pgm", "P2", GREY // 4, 63)
hdr("fmt_rle.hdr", True)
hdr("fmt_flat.hdr", False)
gif("fmt_pal.gif", 5)
