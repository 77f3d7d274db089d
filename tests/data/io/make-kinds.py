#!/usr/bin/env python3
"""Writes the small PNGs of other colour types that tests/test_png.c reads back.

Each is 4x2 pixels with known samples (listed in test_png.c), unfiltered, written by hand
so the test does not depend on the encoder it checks."""
import struct, zlib

def png(name, w, h, depth, ctype, rows, extra=b''):
    def chunk(t, d):
        return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
    raw = b''.join(b'\0' + r for r in rows)
    data = (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, depth, ctype, 0, 0, 0))
            + extra + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
    open(name, 'wb').write(data)
    return chunk

def pack_bits(vals, depth):
    out, acc, n = bytearray(), 0, 0
    for v in vals:
        acc = (acc << depth) | v; n += depth
        if n == 8: out.append(acc); acc, n = 0, 0
    if n: out.append(acc << (8 - n))
    return bytes(out)

# grey, 2 bits: values 0..3
png('grey2.png', 4, 2, 2, 0, [pack_bits([0, 1, 2, 3], 2), pack_bits([3, 2, 1, 0], 2)])
# grey, 8 bits
png('grey8.png', 4, 2, 8, 0, [bytes([0, 51, 124, 255]), bytes([1, 2, 254, 128])])
# grey + alpha, 16 bits
png('greya16.png', 4, 2, 16, 4, [struct.pack('>8H', 0, 65535, 1000, 32768, 65535, 0, 12345, 1),
                                   struct.pack('>8H', 7, 7, 8, 8, 9, 9, 10, 10)])
# palette, 8-bit indices, with tRNS (entry 1 half transparent)
def chunk(t, d):
    return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
plte = chunk(b'PLTE', bytes([255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30]))
trns = chunk(b'tRNS', bytes([255, 128]))
png('palette.png', 4, 2, 8, 3, [bytes([0, 1, 2, 3]), bytes([3, 2, 1, 0])], plte + trns)
# RGB 16 bits, big-endian samples as PNG stores them
png('rgb16.png', 4, 2, 16, 2, [struct.pack('>12H', *range(0, 12 * 5000, 5000)),
                                 struct.pack('>12H', *range(65535, 65535 - 12 * 7, -7))])
# not a PNG at all
open('broken.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + b'garbage' * 10)
