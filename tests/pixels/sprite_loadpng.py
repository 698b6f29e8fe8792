#!/usr/bin/env python3
"""SPRITE LOADPNG: RGBA and indexed PNG files built here (zlib + the PNG
chunk format, load_png.py's writer) are loaded into sprite buffers and the
buffer's bytes read back with PEEK(BYTE SPRITE(A, n) + i); they are
compared with this file's model of the firmware's loader (graphics/Sprite.c,
read for behaviour): alpha above cutoff (default 30) keeps the pixel's
colour, reduced to RGB121 (red's top bit = 8, green's two top bits = 2 and
4, blue's top bit = 1; MODE 1: 15 when R + G + B >= 384, else 0); the
others get colour code `transparent` (default 0) reduced from its nominal
colour with red and blue exchanged; a negative transparent -c keeps 0
there and turns opaque black into c. Two pixels a byte, the even one in
the low nibble, no padding at row ends. Then one sprite is shown and the
screenshot checked, and the refusals' texts.

usage: sprite_loadpng.py RAYMITE
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from load_png import NOMINAL, png, rgba_image, chunk  # noqa: E402
from run_pixels import decode_png_rgb  # noqa: E402
from editions import FORMATS  # noqa: E402
import struct  # noqa: E402


def reduce(r, g, b, mono):
    if mono:
        return 0 if r + g + b < 0x180 else 15
    return (8 if r & 0x80 else 0) | ((g >> 6) << 1) | (1 if b & 0x80 else 0)


def model(img, tr=0, cut=30, mono=False):
    remap = -tr if tr < 0 else -1
    t = 0 if tr < 0 else tr
    c = NOMINAL[t]
    swapped = (c & 0xFF, (c >> 8) & 0xFF, c >> 16)  # red and blue exchanged
    out = []
    for row in img:
        for (r, g, b, a) in row:
            opaque = a > cut
            v = reduce(r, g, b, mono) if opaque else reduce(*swapped, mono)
            if remap >= 0 and v == 0 and opaque:
                v = remap
            out.append(v)
    if len(out) & 1:
        out.append(0)
    return [out[i] | out[i + 1] << 4 for i in range(0, len(out), 2)]


def run(exe, lines, tmp, shot=None):
    bas = os.path.join(tmp, "t.bas")
    with open(bas, "w") as f:
        f.write("\n".join(lines) + "\n")
    cmd = [exe, "--headless"] + (["--screenshot", shot] if shot else []) + [bas]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=60, cwd=tmp)


def main():
    exe = sys.argv[1]
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        img = rgba_image(23, 17, 3)
        # some pure blacks so the remap form has something to change
        img[0][0] = (0, 0, 0, 255)
        img[5][7] = (10, 20, 30, 200)
        with open(os.path.join(tmp, "a.png"), "wb") as f:
            f.write(png(23, 17, 6, img))
        plte = [(255, 0, 0), (0, 0, 0), (0, 0, 255), (250, 250, 250)]
        idx = [[((x + y) % 4,) for x in range(9)] for y in range(5)]
        with open(os.path.join(tmp, "p.png"), "wb") as f:
            f.write(png(9, 5, 3, idx, plte, [0, 200, 10]))
        pimg = [[plte[i[0]] + ([0, 200, 10, 255][i[0]],) for i in row] for row in idx]
        cases = [  # (mode, load line, image, transparent, cutoff, mono)
            ("MODE 2", 'SPRITE LOADPNG 1, "a"', img, 0, 30, False),
            ("MODE 2", 'SPRITE LOADPNG #1, "a.png", 1', img, 1, 30, False),
            ("MODE 2", 'SPRITE LOADPNG 1, "a", 12, 128', img, 12, 128, False),
            ("MODE 2", 'SPRITE LOADPNG 1, "a", -5', img, -5, 30, False),
            ("MODE 2", 'SPRITE LOADPNG 1, "a", , 1', img, 0, 1, False),
            ("MODE 2", 'SPRITE LOADPNG 1, "p", 9', pimg, 9, 30, False),
            ("MODE 1", 'SPRITE LOADPNG 1, "a", 7, 254', img, 7, 254, True),
            ("MODE 1", 'SPRITE LOADPNG 1, "p"', pimg, 0, 30, True),
        ]
        for mode, load, image, tr, cut, mono in cases:
            w, h = len(image[0]), len(image)
            n = (w * h + 1) // 2
            r = run(exe, [mode, load, "PRINT SPRITE(W, 1); SPRITE(H, 1)",
                          "a% = SPRITE(A, 1)",
                          "FOR i = 0 TO %d : PRINT PEEK(BYTE a%% + i); : NEXT" % (n - 1),
                          "PRINT"], tmp)
            want = " %d %d\n" % (w, h) + "".join(" %d" % v for v in model(image, tr, cut, mono)) + "\n"
            if r.returncode != 0 or r.stdout != want:
                bad += 1
                print("%s / %s:\n got %r\nwant %r %s" % (mode, load, r.stdout, want, r.stderr))
        # shown on the screen: each opaque pixel in its palette colour, the
        # see-through ones (index 0, SPRITE's default) leave the background
        shot = os.path.join(tmp, "s.png")
        r = run(exe, ["MODE 2", "CLS RGB(WHITE)", 'SPRITE LOADPNG 1, "a"',
                      "SPRITE SHOW 1, 50, 40, 1"], tmp, shot)
        gw, gh, got = decode_png_rgb(shot)
        vals = model(img)
        nib = [vals[i >> 1] >> (4 * (i & 1)) & 15 for i in range(23 * 17)]
        show = FORMATS["121"][2]  # a palette index as the window shows it
        diff = 0
        for y in range(gh):
            for x in range(gw):
                want = show(15)
                if 50 <= x < 73 and 40 <= y < 57:
                    v = nib[(y - 40) * 23 + x - 50]
                    if v:
                        want = show(v)
                if got[y][x] != want:
                    diff += 1
        if r.returncode != 0 or diff:
            bad += 1
            print("shown: %d pixels differ %s" % (diff, r.stderr))
        # refusals, in the firmware's order
        with open(os.path.join(tmp, "rgb.png"), "wb") as f:
            f.write(png(4, 4, 2, [[(1, 2, 3)] * 4] * 4))
        with open(os.path.join(tmp, "junk.png"), "wb") as f:
            f.write(bytes(range(256)) * 4)
        whole = png(23, 17, 6, img)
        with open(os.path.join(tmp, "cut.png"), "wb") as f:
            f.write(whole[:len(whole) // 2])
        with open(os.path.join(tmp, "wide.png"), "wb") as f:
            f.write(png(321, 1, 6, [[(1, 2, 3, 255)] * 321]))
        with open(os.path.join(tmp, "huge.png"), "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 10**9, 10**9, 8, 6, 0, 0, 0)))
        for lines, msg in [(['SPRITE LOADPNG 1, "wide"'], "Image too large"),
                           (['SPRITE LOADPNG 1, "huge"'], "Image too large"),
                           (['SPRITE LOADPNG 1, "rgb"'], "Invalid format, must be RGBA8888 or indexed PNG"),
                           (['SPRITE LOADPNG 1, "junk"'], "Invalid format, must be RGBA8888 or indexed PNG"),
                           (['SPRITE LOADPNG 1, "cut"'], "Invalid format, must be RGBA8888 or indexed PNG"),
                           (['SPRITE LOADPNG 1, "a"', 'SPRITE LOADPNG 1, "a"'], "Buffer 1 in use"),
                           (['SPRITE LOADPNG 65, "a"'], "65 is invalid (valid is 1 to 64)"),
                           (['SPRITE LOADPNG 1, "a", 16'], "16 is invalid (valid is -15 to 15)"),
                           (['SPRITE LOADPNG 1, "a", -16'], "-16 is invalid (valid is -15 to 15)"),
                           (['SPRITE LOADPNG 1, "a", 0, 255'], "255 is invalid (valid is 1 to 254)"),
                           (['SPRITE LOADPNG 1, "a", 0, 0'], "0 is invalid (valid is 1 to 254)"),
                           (['SPRITE LOADPNG 1, "a", 0, 20, 1'], "Argument count"),
                           (['SPRITE LOADPNG 1, "nosuch"'], "Could not find the file")]:
            r = run(exe, ["MODE 2"] + lines, tmp)
            if "Error : " + msg not in r.stdout + r.stderr:
                bad += 1
                print("%s: want %r, got %r" % (lines, msg, r.stdout + r.stderr))
        # a failed load leaves the buffer free
        r = run(exe, ["MODE 2", "ON ERROR SKIP", 'SPRITE LOADPNG 1, "junk"',
                      'SPRITE LOADPNG 1, "a"', "PRINT SPRITE(W, 1)"], tmp)
        if r.stdout != " 23\n":
            bad += 1
            print("after a refusal: %r %r" % (r.stdout, r.stderr))
    print("sprite_loadpng: %d problem(s)" % bad)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
