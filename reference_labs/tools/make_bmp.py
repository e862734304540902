#!/usr/bin/env python3
"""Writes the 24-bit BMP textures used by lab10 (incarcare_textura.c, app4_texgen_bmp.c).

The patterns are asymmetric on purpose: a flipped, mirrored or BGR/RGB-swapped load shows up as a
different picture, so a grader can tell a correct auxDIBImageLoad from a wrong one.
Run from the repository root: python3 reference_labs/tools/make_bmp.py
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'lab10')


def write_bmp(path, width, height, pixel):
    """pixel(x, y) -> (r, g, b); y = 0 is the bottom row, as BMP stores it."""
    row_bytes = (width * 3 + 3) & ~3
    image = bytearray()
    for y in range(height):
        row = bytearray()
        for x in range(width):
            r, g, b = pixel(x, y)
            row += bytes((b, g, r))
        row += b'\0' * (row_bytes - len(row))
        image += row
    header_size = 14 + 40
    file_header = struct.pack('<2sIHHI', b'BM', header_size + len(image), 0, 0, header_size)
    info_header = struct.pack('<IiiHHIIiiII', 40, width, height, 1, 24, 0, len(image), 2835, 2835, 0, 0)
    with open(path, 'wb') as f:
        f.write(file_header + info_header + image)


def covor(x, y):
    """64x64: red square bottom-left, green bar near the top, yellow bar right of centre."""
    if x < 24 and y < 24:
        return (220, 30, 30)
    if 48 <= y < 56:
        return (30, 200, 60)
    if 40 <= x < 44:
        return (240, 220, 20)
    if x == y:
        return (255, 255, 255)
    return (20, 30, 110)


def marmura(x, y):
    """32x32: light/grey checks of 8 texels, a black column at x = 4 and a magenta top-right texel block."""
    if x >= 28 and y >= 28:
        return (230, 0, 230)
    if x == 4:
        return (0, 0, 0)
    return (235, 235, 225) if ((x // 8) + (y // 8)) % 2 == 0 else (140, 140, 150)


if __name__ == '__main__':
    write_bmp(os.path.join(OUT, 'covor.bmp'), 64, 64, covor)
    write_bmp(os.path.join(OUT, 'marmura.bmp'), 32, 32, marmura)
