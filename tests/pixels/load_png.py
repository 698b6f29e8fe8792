#!/usr/bin/env python3
"""LOAD PNG: RGBA and indexed PNG files built here (zlib + the PNG chunk
format, no library) are loaded in MODE 2, HDMI MODE 5 and on the PicoCalc
at positions on and off the edges, with each transparent / alphacut form;
the screenshot is compared pixel for pixel with the model of the
firmware's LoadPNG (misc/FileIO.c, read for behaviour): alpha above
alphacut (default 20) draws the pixel's colour; otherwise colour code
`transparent` (default 0; its nominal colour with red and blue exchanged,
as the firmware writes its bytes) or, with -1, nothing. Also its texts for
files it refuses.

usage: load_png.py RAYMITE
"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402
from editions import FORMATS  # noqa: E402
from run_pixels import decode_png_rgb  # noqa: E402

NOMINAL = [0x000000, 0x0000FF, 0x004000, 0x0040FF, 0x008000, 0x0080FF, 0x00FF00,
           0x00FFFF, 0xFF0000, 0xFF00FF, 0xFF4000, 0xFF40FF, 0xFF8000, 0xFF80FF,
           0xFFFF00, 0xFFFFFF]
BG = 0x808000  # the screen before the load (CLS)


def chunk(kind, body):
    return (struct.pack(">I", len(body)) + kind + body +
            struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))


def png(w, h, ctype, rows, plte=None, trns=None):
    """rows: lists of byte tuples per pixel (4 for RGBA, 3 for RGB, 1 index)."""
    raw = b"".join(b"\0" + bytes(v for px in row for v in px) for row in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, ctype, 0, 0, 0))
    if plte:
        out += chunk(b"PLTE", bytes(v for c in plte for v in c))
    if trns:
        out += chunk(b"tRNS", bytes(trns))
    return out + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def rgba_image(w, h, seed):
    """RGBA pixels: colours from a pattern, alphas 0, 20, 21, 128, 255."""
    alphas = [0, 20, 21, 128, 255, 255]
    return [[((x * 37 + seed) & 255, (y * 53 + seed) & 255, ((x + y) * 29) & 255,
              alphas[(x + 2 * y + seed) % 6]) for x in range(w)] for y in range(h)]


def model(conv, w, h, img, x0, y0, tr=0, cut=20):
    s = fwdraw.Screen(w, h, conv=conv)
    s.rect(0, 0, w - 1, h - 1, BG)
    trc = None
    if tr >= 0:
        c = NOMINAL[tr]
        trc = ((c & 0xFF) << 16) | (c & 0xFF00) | (c >> 16)
    for r, row in enumerate(img):
        for k, (cr, cg, cb, ca) in enumerate(row):
            colour = (cr << 16) | (cg << 8) | cb if ca > cut else trc
            if colour is not None:
                s.pixel(x0 + k, y0 + r, colour)
    return s


def run(exe, args, lines, tmp, shot=None):
    bas = os.path.join(tmp, "t.bas")
    with open(bas, "w") as f:
        f.write("\n".join(lines) + "\n")
    cmd = [exe, "--headless"] + args + (["--screenshot", shot] if shot else []) + [bas]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=60, cwd=tmp)


def main():
    exe = sys.argv[1]
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        img = rgba_image(23, 17, 3)
        with open(os.path.join(tmp, "a.png"), "wb") as f:
            f.write(png(23, 17, 6, img))
        # indexed: 4 palette entries, tRNS alphas 0, 200, 10, (255)
        plte = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (250, 250, 250)]
        idx = [[((x + y) % 4,) for x in range(9)] for y in range(5)]
        with open(os.path.join(tmp, "p.png"), "wb") as f:
            f.write(png(9, 5, 3, idx, plte, [0, 200, 10]))
        pimg = [[plte[i[0]] + ([0, 200, 10, 255][i[0]],) for i in row] for row in idx]
        cases = [  # (args, mode line, format, w, h, load line, image, x, y, tr, cut)
            ([], "MODE 2", "121", 320, 240, 'LOAD PNG "a"', img, 0, 0, 0, 20),
            ([], "MODE 2", "121", 320, 240, 'LOAD PNG "a.png", 100, 50, 1', img, 100, 50, 1, 20),
            ([], "MODE 2", "121", 320, 240, 'LOAD PNG "a", 297, 223, -1, 100', img, 297, 223, -1, 100),
            ([], "MODE 2", "121", 320, 240, 'LOAD PNG "a", -10, -5, 9, 254', img, -10, -5, 9, 254),
            ([], "MODE 2", "121", 320, 240, 'LOAD PNG "p", 3, 4', pimg, 3, 4, 0, 20),
            (["--edition", "hdmi"], "MODE 5", "332", 320, 240, 'LOAD PNG "a", 40, 30, -1', img, 40, 30, -1, 20),
            (["--edition", "picocalc"], "", "565", 320, 320, 'LOAD PNG "a", 200, 300, 8, 1', img, 200, 300, 8, 1),
            (["--edition", "picocalc"], "", "565", 320, 320, 'LOAD PNG "p", 0, 0, -1', pimg, 0, 0, -1, 20),
        ]
        for args, mode, fmt, w, h, load, image, x0, y0, tr, cut in cases:
            shot = os.path.join(tmp, "s.png")
            r = run(exe, args, [mode, "CLS &H%06X" % BG, load], tmp, shot)
            if r.returncode != 0:
                bad += 1
                print("%s %s: exit %d %s" % (args, load, r.returncode, r.stdout + r.stderr))
                continue
            store, _, show = FORMATS[fmt]
            want = model(store, w, h, image, x0, y0, tr, cut)
            gw, gh, got = decode_png_rgb(shot)
            diff = [(x, y, got[y][x], show(want.px[y][x])) for y in range(h) for x in range(w)
                    if got[y][x] != show(want.px[y][x])]
            if (gw, gh) != (w, h) or diff:
                bad += 1
                print("%s %s: %d pixels differ; first %s" % (args, load, len(diff), ", ".join(
                    "(%d,%d) got %06X want %06X" % d for d in diff[:5])))
        # refusals
        with open(os.path.join(tmp, "rgb.png"), "wb") as f:
            f.write(png(4, 4, 2, [[(1, 2, 3)] * 4] * 4))
        with open(os.path.join(tmp, "junk.png"), "wb") as f:
            f.write(bytes(range(256)) * 4)
        whole = png(23, 17, 6, img)
        with open(os.path.join(tmp, "cut.png"), "wb") as f:
            f.write(whole[:len(whole) // 2])
        with open(os.path.join(tmp, "huge.png"), "wb") as f:  # a header claiming 10^9 x 10^9
            f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 10**9, 10**9, 8, 6, 0, 0, 0)))
        for line, msg in [('LOAD PNG "a", 300, 0', "Image too large"),
                          ('LOAD PNG "a", 0, 224', "Image too large"),
                          ('LOAD PNG "huge"', "Image too large"),
                          ('LOAD PNG "rgb"', "Invalid format, must be RGBA8888 or indexed PNG"),
                          ('LOAD PNG "junk"', "Invalid format, must be RGBA8888 or indexed PNG"),
                          ('LOAD PNG "cut"', "Invalid format, must be RGBA8888 or indexed PNG"),
                          ('LOAD PNG "a", 0, 0, 16', "16 is invalid (valid is -1 to 15)"),
                          ('LOAD PNG "a", 0, 0, 0, 255', "255 is invalid (valid is 1 to 254)"),
                          ('LOAD PNG "a", 0, 0, 0, 20, 1', "Argument count"),
                          ('LOAD PNG "nosuch"', "Could not find the file")]:
            r = run(exe, [], ["MODE 2", line], tmp)
            if "Error : " + msg not in r.stdout + r.stderr:
                bad += 1
                print("%s: want %r, got %r" % (line, msg, r.stdout + r.stderr))
    print("load_png: %d problem(s)" % bad)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
