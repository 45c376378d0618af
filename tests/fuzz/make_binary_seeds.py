#!/usr/bin/env python3
"""Writes the fuzz corpora's binary seeds (the text seeds are copies of content files):
   png_heightmap/h16.png  an 8x8 16-bit grayscale heightmap, a ramp of values
   png_heightmap/s8.png   a 5x3 8-bit surface map
   f32_heightmap/*.bin    two grid-size bytes (width - 2, height - 2, as fuzz_f32_heightmap
                          reads them) and the little-endian float32 heights
Run from anywhere: python3 tests/fuzz/make_binary_seeds.py (standard library only)."""
import os
import struct
import zlib

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def png(width, height, depth, pixels):
    raw = b""
    for r in range(height):
        raw += b"\0"  # filter: none
        for c in range(width):
            v = pixels[r * width + c]
            raw += struct.pack(">H", v) if depth == 16 else bytes([v & 255])

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, depth, 0, 0, 0, 0)  # grayscale
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def write(relative, data):
    path = os.path.join(HERE, relative)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


write("png_heightmap/h16.png", png(8, 8, 16, [i * 500 for i in range(64)]))
write("png_heightmap/s8.png", png(5, 3, 8, [i % 7 for i in range(15)]))
write("f32_heightmap/grid4x4.bin", bytes([2, 2]) + struct.pack("<16f", *[i * 0.1 for i in range(16)]))
write("f32_heightmap/grid3x5.bin", bytes([1, 3]) + struct.pack("<15f", *[1.0] * 15))
