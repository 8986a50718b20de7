"""Reads an 8-bit RGB or RGBA PNG into rows of bytes with the standard library only (the package
test runs where no imaging module may be installed): zlib, and PNG's five row filters."""
import struct
import zlib

BACKGROUND = (24, 26, 32)  # the renderer's default background


def pixels(path):
    """(width, height, bytes per pixel, rows) of the PNG at `path`."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, w, h, colour = 8, b"", 0, 0, 2
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8, depth
        if kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, bpp = zlib.decompress(idat), {2: 3, 6: 4}[colour]
    rows, prev = [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (w * bpp + 1)], bytearray(raw[y * (w * bpp + 1) + 1:(y + 1) * (w * bpp + 1)])
        for i in range(len(line)):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + [0, a, b, (a + b) // 2, a if pa <= pb and pa <= pc else b if pb <= pc else c][f]) & 255
        rows.append(line)
        prev = line
    return w, h, bpp, rows


def lit(path):
    """(pixels not the background, all pixels) of the PNG at `path`."""
    w, h, bpp, rows = pixels(path)
    return sum(1 for y in range(h) for x in range(w) if tuple(rows[y][x * bpp:x * bpp + 3]) != BACKGROUND), w * h
