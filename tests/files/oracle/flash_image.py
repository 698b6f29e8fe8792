#!/usr/bin/env python3
"""Independent oracle for FLASH LOAD IMAGE: writes BMP files and the bytes
the firmware's writetoflashcallback leaves in the flash slot for each:
width and height as little-endian 32-bit words, then each row top first,
w // 2 bytes a row, RGB121 of the even pixel in the low nibble and of the
odd one in the high nibble (RGB121: red's top bit, green's top two bits,
blue's top bit = index bits 3, 2-1, 0).

usage: flash_image.py OUTDIR   (writes OUTDIR/B/*.bmp and OUTDIR/*.slot)"""
import struct
import sys


def rgb121(r, g, b):
    return (r >> 7) << 3 | (g >> 6) << 1 | (b >> 7)


def slot_bytes(w, h, pix):
    out = bytearray(struct.pack('<II', w, h))
    for y in range(h):
        for k in range(w // 2):
            lo = rgb121(*pix[y][2 * k])
            hi = rgb121(*pix[y][2 * k + 1])
            out.append(lo | hi << 4)
    return bytes(out)


def bmp24(w, h, pix, topdown=False):
    row = (24 * w + 31) // 32 * 4
    data = bytearray()
    rows = range(h) if topdown else range(h - 1, -1, -1)
    for y in rows:
        line = bytearray()
        for (r, g, b) in pix[y]:
            line += bytes((b, g, r))
        line += b'\0' * (row - len(line))
        data += line
    hdr = struct.pack('<2sIHHI', b'BM', 54 + len(data), 0, 0, 54)
    info = struct.pack('<IiiHHIIiiII', 40, w, -h if topdown else h, 1, 24, 0,
                       len(data), 2835, 2835, 0, 0)
    return hdr + info + bytes(data)


def bmp4(w, h, pix, palette):
    """4-bit bottom-up; pix holds palette indexes."""
    row = (4 * w + 31) // 32 * 4
    data = bytearray()
    for y in range(h - 1, -1, -1):
        line = bytearray(row)
        for x, i in enumerate(pix[y]):
            line[x // 2] |= i << (0 if x & 1 else 4)
        data += line
    pal = b''.join(bytes((b, g, r, 0)) for (r, g, b) in palette)
    off = 54 + len(pal)
    hdr = struct.pack('<2sIHHI', b'BM', off + len(data), 0, 0, off)
    info = struct.pack('<IiiHHIIiiII', 40, w, h, 1, 4, 0, len(data), 2835, 2835,
                       len(palette), 0)
    return hdr + info + pal + bytes(data)


def main():
    out = sys.argv[1]
    # 6 x 3, 24-bit bottom-up: colours on both sides of each bit's edge
    cols = [(0, 0, 0), (255, 255, 255), (128, 0, 0), (127, 255, 127),
            (0, 64, 0), (0, 192, 128), (0, 63, 255), (200, 100, 50)]
    w, h = 6, 3
    pix = [[cols[(x + 3 * y) % len(cols)] for x in range(w)] for y in range(h)]
    open(out + '/B/tiles.bmp', 'wb').write(bmp24(w, h, pix))
    open(out + '/tiles.slot', 'wb').write(slot_bytes(w, h, pix))
    # 5 x 2, 24-bit top-down: an odd width drops its last column
    w, h = 5, 2
    pix = [[cols[(7 * x + y) % len(cols)] for x in range(w)] for y in range(h)]
    open(out + '/B/odd.bmp', 'wb').write(bmp24(w, h, pix, topdown=True))
    open(out + '/odd.slot', 'wb').write(slot_bytes(w, h, pix))
    # 4 x 2, 4-bit with a palette
    palette = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0)]
    idx = [[0, 1, 2, 3], [3, 2, 1, 0]]
    open(out + '/B/pal.bmp', 'wb').write(bmp4(4, 2, idx, palette))
    open(out + '/pal.slot', 'wb').write(
        slot_bytes(4, 2, [[palette[i] for i in r] for r in idx]))
    # too big for a slot: 600 x 600 / 2 > 172032 - 4 (only the header is read)
    w, h = 600, 600
    open(out + '/B/huge.bmp', 'wb').write(bmp24(w, h, [[(0, 0, 0)] * w] * h))


main()
