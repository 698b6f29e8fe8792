#!/usr/bin/env python3
"""LOAD BMP: BMP files of 1, 4, 8, 16 and 24 bits (bottom-up and top-down, odd
widths, short palettes) built here from the BMP format are loaded in MODE 2
(and one in MODE 1)
at positions on and across the screen's edges, some cropped with xr, yr;
the screenshot is compared pixel for pixel with the model: each image
pixel's colour through RGB121 (fwdraw.rgb121) where it lands on the
screen. Also the firmware's texts for files it refuses.

usage: load_bmp.py RAYMITE
"""
import os
import struct
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402
from run_pixels import decode_png  # noqa: E402

W, H = 320, 240
COLOURS = [0x000000, 0xFF0000, 0x00FF00, 0x0000FF, 0xFFFF00, 0x00FFFF, 0xFF00FF,
           0xFFFFFF, 0x804000, 0x408080, 0x7F7F7F, 0xC0C0C0, 0x004000, 0x008000,
           0xFF8000, 0x123456]


def image(w, h, seed):
    """w x h colours (rows top first): a pattern that differs everywhere."""
    return [[COLOURS[(x * 3 + y * 5 + seed) % 16] for x in range(w)] for y in range(h)]


def bmp(pixels, bpp, topdown=False, used=0):
    h, w = len(pixels), len(pixels[0])
    pal = []
    if bpp <= 8:
        pal = sorted({c for row in pixels for c in row})
        n = used or (1 << bpp)
        assert len(pal) <= n
        pal += [0] * (n - len(pal))
    row = (bpp * w + 31) // 32 * 4
    data = b""
    order = pixels if topdown else pixels[::-1]
    for r in order:
        line = bytearray(row)
        for x, c in enumerate(r):
            if bpp == 24:
                line[x * 3:x * 3 + 3] = bytes([c & 255, c >> 8 & 255, c >> 16])
            elif bpp == 8:
                line[x] = pal.index(c)
            elif bpp == 4:
                line[x // 2] |= pal.index(c) << (0 if x & 1 else 4)
            else:
                line[x // 8] |= pal.index(c) << (7 - x % 8)
        data += bytes(line)
    palb = b"".join(bytes([c & 255, c >> 8 & 255, c >> 16, 0]) for c in pal)
    off = 54 + len(palb)
    hdr = b"BM" + struct.pack("<IHHI", off + len(data), 0, 0, off)
    info = struct.pack("<IiiHHIIiiII", 40, w, -h if topdown else h, 1, bpp, 0, len(data),
                       2835, 2835, used, 0)
    return hdr + info + palb + data


def rle(pixels, bpp, delta_row=None):
    """An RLE8 (bpp 8) or RLE4 (bpp 4) file of the image: each line as
    runs of equal pixels (2+) and absolute runs (3+ literals, padded to a
    word) ending in end-of-line, the last in end-of-bitmap. delta_row:
    that line (a file line) starts with a delta of 3 pixels right, so its
    first 3 pixels are palette index 0."""
    h, w = len(pixels), len(pixels[0])
    pal = sorted({c for row in pixels for c in row})
    n = 1 << bpp
    pal += [0] * (n - len(pal))
    data = bytearray()
    for fr, r in enumerate(pixels[::-1]):
        idx = [pal.index(c) for c in r]
        x = 0
        if fr == delta_row:
            data += bytes([0, 2, 3, 0])
            x = 3
        while x < w:
            k = x
            while k < w and idx[k] == idx[x] and k - x < 255:
                k += 1
            if k - x >= 2 or w - x < 3:
                cnt = k - x
                v = idx[x] if bpp == 8 else (idx[x] << 4 | idx[x])
                data += bytes([cnt, v])
                x = k
                continue
            lit = idx[x:x + 3]  # an absolute run of 3
            if bpp == 8:
                data += bytes([0, 3] + lit + [0])
            else:
                data += bytes([0, 3, lit[0] << 4 | lit[1], lit[2] << 4, ])
            x += 3
        data += bytes([0, 0])
    data[-1] = 1  # the last end-of-line becomes end-of-bitmap
    palb = b"".join(bytes([c & 255, c >> 8 & 255, c >> 16, 0]) for c in pal)
    off = 54 + len(palb)
    hdr = b"BM" + struct.pack("<IHHI", off + len(data), 0, 0, off)
    info = struct.pack("<IiiHHIIiiII", 40, w, h, 1, bpp, 1 if bpp == 8 else 2, len(data),
                       2835, 2835, 0, 0)
    return hdr + info + palb + bytes(data), pal[0]


def bmp16(words, comp, masks, isz=40, room=True):
    """A 16-bit file of the pixel words (rows top first, bottom-up in the
    file). comp 3 with room: the three masks follow the info header
    (before the pixels); a V4/V5 header (isz 108/124) holds masks of its
    own at 54.. which the firmware does not read."""
    h, w = len(words), len(words[0])
    row = (16 * w + 31) // 32 * 4
    data = b""
    for r in words[::-1]:
        line = bytearray(row)
        for x, v in enumerate(r):
            line[2 * x:2 * x + 2] = struct.pack("<H", v)
        data += bytes(line)
    extra = b"\0" * (isz - 40)
    if isz > 40:  # the V4 header's own masks: blue-only, to be ignored
        extra = struct.pack("<IIII", 0, 0, 0x1F, 0) + b"\0" * (isz - 56)
    after = struct.pack("<III", *masks) if comp == 3 and room else b""
    off = 14 + isz + len(after)
    hdr = b"BM" + struct.pack("<IHHI", off + len(data), 0, 0, off)
    info = struct.pack("<IiiHHIIiiII", isz, w, h, 1, 16, comp, len(data),
                       2835, 2835, 0, 0)
    return hdr + info + extra + after + data


def decode16(v, masks):
    """The model: each field's lowest run of mask bits, scaled to 0..255
    by value * 255 // (2^bits - 1) (an empty mask gives 0), kept to 8
    bits."""
    out = 0
    for m in masks:
        shift = bits = 0
        mm = m
        while mm and not mm & 1:
            mm >>= 1
            shift += 1
        while mm & 1:
            mm >>= 1
            bits += 1
        mx = (1 << bits) - 1 if bits else 1
        out = out << 8 | (((v & m) >> shift) * 255 // mx) & 255
    return out


def tdiv(a, b):
    """C's integer division (towards zero)"""
    q = abs(a) // b
    return q if a >= 0 else -q


def dither(rows, mode):
    """The model of LOAD BMP's dither modes, rows top first (every row is
    drawn here): Floyd-Steinberg (mode 0-2) or Atkinson (4-6) to RGB121,
    RGB222 or RGB332; the firmware clears the two rows below before each
    row, so Atkinson's share two rows down is lost."""
    method, fmt = mode >> 2, mode & 3
    w = len(rows[0])

    def q(v, steps):
        return (v * steps + 127) // 255 * 255 // steps

    def quant(c):
        r, g, b = c
        if fmt == 0:
            return (255 if r >= 128 else 0, (g * 3 + 127) // 255 * 85, 255 if b >= 128 else 0)
        if fmt == 1:
            return tuple((v * 3 + 127) // 255 * 85 for v in c)
        return (q(r, 7), q(g, 7), q(b, 3))
    cur = [[0, 0, 0] for _ in range(w)]
    out = []
    for row in rows:
        nxt = [[0, 0, 0] for _ in range(w)]
        res = []
        for x, c in enumerate(row):
            old = [min(255, max(0, (c >> (16 - 8 * k) & 255) + cur[x][k])) for k in range(3)]
            new = quant(old)
            err = [old[k] - new[k] for k in range(3)]
            if method == 0:
                share = [(cur, x + 1, 7), (nxt, x - 1, 3), (nxt, x, 5), (nxt, x + 1, 1)]
                den = 16
            else:
                share = [(cur, x + 1, 1), (cur, x + 2, 1), (nxt, x - 1, 1), (nxt, x, 1),
                         (nxt, x + 1, 1)]
                den = 8
            for buf, xx, num in share:
                if 0 <= xx < w:
                    for k in range(3):
                        buf[xx][k] += tdiv(err[k] * num, den)
            res.append(new[0] << 16 | new[1] << 8 | new[2])
        out.append(res)
        cur = nxt
    return out


def two(seed):
    """An image of two colours (for 1-bit files)."""
    return lambda w, h: [[COLOURS[[1, 7][(x // 3 + y // 2 + seed) % 2]] for x in range(w)]
                         for y in range(h)]


# name, bpp, w, h, make, topdown, used, x, y, xr, yr
CASES = [
    ("c24", 24, 37, 21, lambda w, h: image(w, h, 0), False, 0, 5, 7, 0, 0),
    ("c24t", 24, 30, 11, lambda w, h: image(w, h, 3), True, 0, -9, 200, 0, 0),
    ("c8", 8, 41, 33, lambda w, h: image(w, h, 5), False, 0, 300, 220, 0, 0),
    ("c8u", 8, 17, 9, lambda w, h: image(w, h, 1), False, 16, 60, 100, 4, 2),
    ("c4", 4, 25, 19, lambda w, h: image(w, h, 7), False, 0, 100, -5, 0, 0),
    ("c4t", 4, 26, 12, lambda w, h: image(w, h, 2), True, 0, 150, 60, 3, 5),
    ("c1", 1, 45, 13, two(0), False, 0, 200, 120, 0, 0),
    ("c1t", 1, 9, 30, two(1), True, 0, 10, 150, 0, 0),
]

ERRORS = [
    ("notbmp", b"GIF89a" + b"\0" * 60, "BMP: Invalid file signature (not a BMP file)"),
    ("short", b"BM" + b"\0" * 10, "BMP: Invalid file signature (not a BMP file)"),
    ("huge", b"BM" + struct.pack("<IHHI", 0, 0, 0, 54) +
     struct.pack("<IiiHHIIiiII", 40, 5000, 10, 1, 24, 0, 0, 0, 0, 0, 0),
     "BMP: Image dimensions invalid or exceed 3840x2160"),
    ("depth", b"BM" + struct.pack("<IHHI", 0, 0, 0, 54) +
     struct.pack("<IiiHHIIiiII", 40, 5, 10, 1, 2, 0, 0, 0, 0, 0, 0),
     "Unsupported bit depth"),
    ("rle", b"BM" + struct.pack("<IHHI", 0, 0, 0, 54) +
     struct.pack("<IiiHHIIiiII", 40, 5, 10, 1, 24, 1, 0, 0, 0, 0, 0),
     "RLE8 compression requires 8-bit color"),
    ("masks", b"BM" + struct.pack("<IHHI", 0, 0, 0, 66) +
     struct.pack("<IiiHHIIiiII", 40, 5, 10, 1, 16, 3, 0, 0, 0, 0, 0) + b"\0" * 6,
     "Failed to read bitfield masks"),
]


def main():
    exe = sys.argv[1]
    bad = 0
    with tempfile.TemporaryDirectory() as d:
        screen = [[0] * W for _ in range(H)]
        lines = ["MODE 2", "CLS"]
        for name, bpp, w, h, make, top, used, x, y, xr, yr in CASES:
            px = make(w, h)
            with open(os.path.join(d, name + ".bmp"), "wb") as f:
                f.write(bmp(px, bpp, top, used))
            lines.append('LOAD BMP "%s", %d, %d, , %d, %d' % (name, x, y, xr, yr))
            for iy in range(yr, h):
                for ix in range(xr, w):
                    sx, sy = ix - xr + x, iy - yr + y
                    if 0 <= sx < W and 0 <= sy < H:
                        screen[sy][sx] = fwdraw.rgb121(px[iy][ix])
        # 16 bits: RGB555 by default, BI_BITFIELDS masks after the header
        # (565, 444), a V4 header whose own masks are not read, a
        # BI_BITFIELDS file without room for masks (555), all words
        R555, R565 = (0x7C00, 0x03E0, 0x001F), (0xF800, 0x07E0, 0x001F)
        for name, w, h, x, y, comp, masks, isz, room, eff in [
                ("w555", 19, 13, 3, 40, 0, R555, 40, True, R555),
                ("w565", 22, 9, 290, 100, 3, R565, 40, True, R565),
                ("w444", 16, 16, 120, 230, 3, (0x0F00, 0x00F0, 0x000F), 40, True,
                 (0x0F00, 0x00F0, 0x000F)),
                ("wv4", 11, 12, 250, 5, 3, R565, 108, True, R565),
                ("wnr", 13, 7, -4, 120, 3, R565, 40, False, R555)]:
            words = [[(ix * 2731 + iy * 977 + w * 13) & 0xFFFF for ix in range(w)]
                     for iy in range(h)]
            with open(os.path.join(d, name + ".bmp"), "wb") as f:
                f.write(bmp16(words, comp, masks, isz, room))
            lines.append('LOAD BMP "%s", %d, %d' % (name, x, y))
            for iy in range(h):
                for ix in range(w):
                    sx, sy = ix + x, iy + y
                    if 0 <= sx < W and 0 <= sy < H:
                        screen[sy][sx] = fwdraw.rgb121(decode16(words[iy][ix], eff))
        # dithering: a smooth 24-bit gradient, each mode, one cropped
        for name, w, h, x, y, mode in [("d0", 30, 14, 10, 60, 0), ("d1", 25, 10, 50, 60, 1),
                                       ("d2", 21, 12, 90, 60, 2), ("d4", 30, 14, 10, 80, 4),
                                       ("d5", 25, 10, 50, 80, 5), ("d6", 21, 12, 90, 80, 6)]:
            px = [[(ix * 255 // w) << 16 | (iy * 255 // h) << 8 | ((ix + iy) * 9 % 256)
                   for ix in range(w)] for iy in range(h)]
            with open(os.path.join(d, name + ".bmp"), "wb") as f:
                f.write(bmp(px, 24))
            lines.append('LOAD BMP "%s", %d, %d, %d' % (name, x, y, mode))
            for iy, row in enumerate(dither(px, mode)):
                for ix, c in enumerate(row):
                    screen[y + iy][x + ix] = fwdraw.rgb121(c)
        # cropped (xr 5: the row is still dithered from its first pixel;
        # yr 3: the first rows are not dithered at all) and off the top
        px = [[(ix * 37 + iy * 11) % 256 * 0x010101 for ix in range(19)] for iy in range(11)]
        with open(os.path.join(d, "dc.bmp"), "wb") as f:
            f.write(bmp(px, 24))
        lines.append('LOAD BMP "dc", 140, -2, 4, 5, 3')
        for iy, row in enumerate(dither(px[3 + 2:], 4)):
            for ix, c in enumerate(row[5:]):
                screen[iy][140 + ix] = fwdraw.rgb121(c)
        # RLE8 and RLE4: runs, absolute runs, a delta (its pixels keep
        # palette index 0), clipped at the right edge
        for name, bpp, w, h, seed, x, y, dr in [("r8", 8, 29, 15, 4, 20, 150, None),
                                                  ("r4", 4, 23, 17, 6, 250, 40, None),
                                                  ("r8d", 8, 12, 6, 1, 305, 200, 2),
                                                  ("r4d", 4, 15, 7, 2, 120, 200, 4)]:
            px = [[COLOURS[((ix // 3) * 3 + iy * 5 + seed) % 16] if (ix + iy) % 7 else
                   COLOURS[(ix + seed) % 16] for ix in range(w)] for iy in range(h)]
            data, p0 = rle(px, bpp, dr)
            if dr is not None:
                px[h - 1 - dr][0:3] = [p0] * 3
            with open(os.path.join(d, name + ".bmp"), "wb") as f:
                f.write(data)
            lines.append('LOAD BMP "%s", %d, %d' % (name, x, y))
            for iy in range(h):
                for ix in range(w):
                    sx, sy = ix + x, iy + y
                    if 0 <= sx < W and 0 <= sy < H:
                        screen[sy][sx] = fwdraw.rgb121(px[iy][ix])
        bas = os.path.join(d, "prog.bas")
        png = os.path.join(d, "shot.png")
        with open(bas, "w") as f:
            f.write("\n".join(lines) + "\n")
        r = subprocess.run([exe, "--headless", "--screenshot", png, bas],
                           capture_output=True, text=True, timeout=60)
        if r.returncode != 0:
            print("run failed:", r.stdout, r.stderr)
            return 1
        w, h, got = decode_png(png)
        if (w, h) != (W, H):
            print("screenshot is %dx%d" % (w, h))
            return 1
        diffs = [(x, y) for y in range(H) for x in range(W) if got[y][x] != screen[y][x]]
        if diffs:
            x, y = diffs[0]
            print("%d pixels differ, first at (%d, %d): got %d want %d"
                  % (len(diffs), x, y, got[y][x], screen[y][x]))
            bad += 1
        # MODE 1: a pixel is set (white on the boot tiles) when one of its
        # colour's bytes is &H40 or more
        mono = [[[0x000000, 0x3F3F3F, 0x400000, 0x004000, 0x000040, 0x123456,
                  0xFFFFFF][(x + y) % 7] for x in range(23)] for y in range(11)]
        with open(os.path.join(d, "m24.bmp"), "wb") as f:
            f.write(bmp(mono, 24))
        with open(bas, "w") as f:
            f.write('MODE 1\nCLS\nLOAD BMP "m24", 630, 3\n')
        r = subprocess.run([exe, "--headless", "--screenshot", png, bas],
                           capture_output=True, text=True, timeout=60)
        w, h, got = decode_png(png)
        want = [[0] * 640 for _ in range(480)]
        for iy in range(11):
            for ix in range(23):
                c = mono[iy][ix]
                if 630 + ix < 640 and any((c >> k & 255) >= 0x40 for k in (0, 8, 16)):
                    want[3 + iy][630 + ix] = 15
        if (w, h) != (640, 480) or got != want:
            print("MODE 1: pixels differ (%dx%d)" % (w, h))
            bad += 1
        cut, _ = rle(image(20, 10, 3), 8)
        errors = ERRORS + [("rlecut", cut[:len(cut) - 30], "Failed to build line start table")]
        for name, data, msg in errors:
            with open(os.path.join(d, name + ".bmp"), "wb") as f:
                f.write(data)
            with open(bas, "w") as f:
                f.write('LOAD BMP "%s"\n' % name)
            r = subprocess.run([exe, "--headless", bas], capture_output=True, text=True,
                               timeout=60)
            if "Error : " + msg not in r.stdout + r.stderr:
                print("%s: want %r, got %r %r" % (name, msg, r.stdout, r.stderr))
                bad += 1
    print("load_bmp: %s" % ("FAIL" if bad else "ok"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
