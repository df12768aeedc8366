#!/usr/bin/env python3
"""Checks an 8-bit RGB/RGBA PNG (standard library only: zlib, struct):
   check_png.py FILE WIDTHxHEIGHT [X,Y=R,G,B]...
the size, and the 0..255 values of the pixels named (origin top left)."""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        sys.exit(f'{path}: not a PNG')
    pos, idat, header = 8, b'', None
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            header = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        sys.exit(f'{path}: expected 8-bit RGB or RGBA, not interlaced (depth {depth}, colour type {colour})')
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        previous = line
    return width, height, channels, rows


path, size = sys.argv[1], sys.argv[2]
width, height, channels, rows = read_png(path)
failed = False
if f'{width}x{height}' != size:
    print(f'{path}: {width}x{height}, expected {size}')
    failed = True
for check in sys.argv[3:]:
    where, value = check.split('=')
    x, y = (int(v) for v in where.split(','))
    expected = [int(v) for v in value.split(',')]
    actual = list(rows[y][x * channels:x * channels + len(expected)])
    if actual != expected:
        print(f'{path}: pixel ({x}, {y}) is {actual}, expected {expected}')
        failed = True
sys.exit(1 if failed else 0)
