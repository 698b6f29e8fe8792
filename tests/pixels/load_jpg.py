#!/usr/bin/env python3
"""LOAD JPG: baseline JPEG files are built here by a minimal encoder (no
library): every 8 x 8 block (16 x 16 with 2x2 luma sampling) is one flat
colour, coded as its DC coefficient alone with all quantisers 1, so any
correct decoder gives back exactly the block's Y, Cb, Cr and then RGB by
the JFIF formulas. The colours are chosen at least 20 levels from every
RGB121 threshold, so the decoder's rounding of the colour conversion (a
unit or two; the firmware's picojpeg rounds differently from
libjpeg-turbo) cannot change a pixel. Each file is loaded in MODE 2 at
positions on and off the edges, cropped (xoff, yoff) and binned (scale),
and the screenshot compared pixel for pixel with the model of the
firmware's cmd_LoadJPGImage (misc/FileIO.c, read for behaviour). Also the
texts for files and arguments it refuses.

usage: load_jpg.py RAYMITE
"""
import os
import struct
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402
from run_pixels import decode_png  # noqa: E402

BG = 0x808000  # the screen before the load (CLS)


# -- the encoder -------------------------------------------------------
def seg(marker, body):
    return struct.pack(">BBH", 0xFF, marker, len(body) + 2) + body


class Bits:
    def __init__(self):
        self.out, self.acc, self.n = bytearray(), 0, 0

    def put(self, v, n):
        for i in range(n - 1, -1, -1):
            self.acc = (self.acc << 1) | ((v >> i) & 1)
            self.n += 1
            if self.n == 8:
                self.out.append(self.acc)
                if self.acc == 0xFF:
                    self.out.append(0)  # byte stuffing
                self.acc, self.n = 0, 0

    def done(self):
        while self.n:
            self.put(1, 1)
        return bytes(self.out)


# DC table: categories 0..11, all 4-bit codes 0000..1011; AC table: EOB
# ("0") and one unused symbol ("10")
DC_BITS = [0, 0, 0, 12] + [0] * 12
DC_VALS = list(range(12))
AC_BITS = [1, 1] + [0] * 14
AC_VALS = [0x00, 0x01]


def ycc(rgb):
    r, g, b = (rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255
    y = 0.299 * r + 0.587 * g + 0.114 * b
    cb = 128 - 0.168736 * r - 0.331264 * g + 0.5 * b
    cr = 128 + 0.5 * r - 0.418688 * g - 0.081312 * b
    return [max(0, min(255, round(v))) for v in (y, cb, cr)]


def jpeg(w, h, colour_at, comps=3, samp=1, sof=0xC0, ncomp_field=None):
    """colour_at(bx, by): the RGB of MCU (bx, by); samp 1 (4:4:4) or 2
    (4:2:0: MCUs of 16 x 16)."""
    mcu = 8 * samp
    mx, my = (w + mcu - 1) // mcu, (h + mcu - 1) // mcu
    out = b"\xFF\xD8"
    out += seg(0xDB, b"\x00" + b"\x01" * 64)
    nc = comps if ncomp_field is None else ncomp_field
    body = struct.pack(">BHHB", 8, h, w, nc)
    for c in range(nc):
        sf = (samp << 4 | samp) if c == 0 else 0x11
        body += struct.pack(">BBB", c + 1, sf, 0)
    out += seg(sof, body)
    out += seg(0xC4, b"\x00" + bytes(DC_BITS) + bytes(DC_VALS))
    out += seg(0xC4, b"\x10" + bytes(AC_BITS) + bytes(AC_VALS))
    sos = struct.pack(">B", nc)
    for c in range(nc):
        sos += struct.pack(">BB", c + 1, 0x00)
    sos += b"\x00\x3F\x00" if sof != 0xC2 else b"\x00\x00\x00"
    out += seg(0xDA, sos)
    bits, prev = Bits(), [0] * nc
    for by in range(my):
        for bx in range(mx):
            y, cb, cr = ycc(colour_at(bx, by))
            levels = [y, cb, cr][:comps] if comps <= 3 else [y, cb, cr, 128]
            for c in range(nc):
                for _ in range(samp * samp if c == 0 else 1):
                    dc = 8 * (levels[c] - 128)
                    d = dc - prev[c]
                    prev[c] = dc
                    cat = abs(d).bit_length()
                    bits.put(cat, 4)
                    if cat:
                        bits.put(d if d > 0 else d + (1 << cat) - 1, cat)
                    bits.put(0, 1)  # EOB
    return out + bits.done() + b"\xFF\xD9"


# colours >= 20 levels from RGB121's thresholds (R, B at 128; G at 64,
# 128, 192), so the decoder's rounding cannot matter
PALETTE = [0x141414, 0xEB1414, 0x14EB14, 0x1414EB, 0xEBEB14, 0x14EBEB, 0xEB14EB,
           0xEBEBEB, 0x146014, 0x14A014, 0xEB60EB, 0xEBA014]


def pattern(seed):
    return lambda bx, by: PALETTE[(bx * 5 + by * 7 + seed) % len(PALETTE)]


def grey_pattern(bx, by):
    return [0x141414, 0xEBEBEB, 0x505050, 0xB0B0B0][(bx + 2 * by) % 4]


def image(w, h, mcu, colour_at):
    return [[colour_at(x // mcu, y // mcu) for x in range(w)] for y in range(h)]


def model(sw, sh, img, x0, y0, xo=0, yo=0, scale=1):
    s = fwdraw.Screen(sw, sh)
    s.rect(0, 0, sw - 1, sh - 1, BG)
    h, w = len(img), len(img[0])
    nout = min((w - xo) // scale, sw - x0)
    for iy in range(0, h, scale):
        if iy < yo:
            continue
        sy = y0 + (iy - yo) // scale
        if sy >= sh:
            break
        for k in range(nout):
            sx = xo + k * scale
            px = [img[iy + dy][sx + dx] for dy in range(scale) if iy + dy < h
                  for dx in range(scale) if sx + dx < w]
            c = 0
            for sh_ in (16, 8, 0):
                tot = sum((p >> sh_) & 255 for p in px)
                c |= ((tot + len(px) // 2) // len(px)) << sh_
            s.pixel(x0 + k, sy, c)
    return s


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
        files = {
            "a": (37, 21, 8, pattern(0), {}),
            "g": (30, 17, 8, grey_pattern, {"comps": 1}),
            "s": (50, 40, 16, pattern(3), {"samp": 2}),
            "big": (400, 300, 8, pattern(5), {}),
        }
        imgs = {}
        for name, (w, h, mcu, fn, kw) in files.items():
            with open(os.path.join(tmp, name + ".jpg"), "wb") as f:
                f.write(jpeg(w, h, fn, **kw))
            imgs[name] = image(w, h, mcu, fn)
        cases = [  # (load line, image, x, y, xoff, yoff, scale)
            ('LOAD JPG "a"', "a", 0, 0, 0, 0, 1),
            ('LOAD JPG "a.jpg", 100, 50', "a", 100, 50, 0, 0, 1),
            ('LOAD JPG "a", 300, 230', "a", 300, 230, 0, 0, 1),
            ('LOAD JPG "g", 5, 6', "g", 5, 6, 0, 0, 1),
            ('LOAD JPG "s", 200, 3', "s", 200, 3, 0, 0, 1),
            ('LOAD JPG "big"', "big", 0, 0, 0, 0, 1),
            ('LOAD JPG "big", 10, 20, , 33, 41', "big", 10, 20, 33, 41, 1),
            ('LOAD JPG "big", 0, 0, -1, 0, 0, 2', "big", 0, 0, 0, 0, 2),
            ('LOAD JPG "big", 7, 9, , 5, 3, 4', "big", 7, 9, 5, 3, 4),
            ('LOAD JPG "s", 100, 100, , 1, 2, 8', "s", 100, 100, 1, 2, 8),
            ('LOAD JPG "a", 1, 1, , 36, 20', "a", 1, 1, 36, 20, 1),
        ]
        # dithering (greyscale files: R = G = B = Y exactly, so the
        # diffusion starts from known colours): every image row dithered
        # whole, top first, before cropping and binning
        from load_bmp import dither
        for mode in (0, 1, 2, 4, 5, 6):
            key = "g%d" % mode
            imgs[key] = dither(imgs["g"], mode)
            cases.append(('LOAD JPG "g", 5, 6, %d' % mode, key, 5, 6, 0, 0, 1))
        imgs["gd"] = dither(imgs["g"], 4)
        cases.append(('LOAD JPG "g", 0, 0, 4, 3, 2, 2', "gd", 0, 0, 3, 2, 2))
        for load, name, x0, y0, xo, yo, sc in cases:
            shot = os.path.join(tmp, "shot.png")
            r = run(exe, ["MODE 2", "CLS &H%06X" % BG, load], tmp, shot)
            if r.returncode != 0:
                bad += 1
                print("%s: exit %d %s" % (load, r.returncode, r.stdout + r.stderr))
                continue
            want = model(320, 240, imgs[name], x0, y0, xo, yo, sc)
            gw, gh, got = decode_png(shot)
            diff = [(x, y, got[y][x], want.px[y][x]) for y in range(240) for x in range(320)
                    if got[y][x] != want.px[y][x]]
            if diff:
                bad += 1
                print("%s: %d pixels differ; first %s" % (load, len(diff), ", ".join(
                    "(%d,%d) got %d want %d" % d for d in diff[:5])))
        # refusals: the firmware's texts (picojpeg's statuses)
        def put(name, data):
            with open(os.path.join(tmp, name), "wb") as f:
                f.write(data)
        whole = jpeg(37, 21, pattern(0))
        put("junk.jpg", bytes(range(256)) * 4)
        put("prog.jpg", jpeg(16, 16, pattern(1), sof=0xC2))
        put("arith.jpg", jpeg(16, 16, pattern(1), sof=0xC9))
        put("cmyk.jpg", jpeg(16, 16, pattern(1), comps=4))
        put("two.jpg", jpeg(16, 16, pattern(1), comps=2))
        put("head.jpg", whole[:30])
        put("wide.jpg", jpeg(8, 8, pattern(1)).replace(struct.pack(">HH", 8, 8), struct.pack(">HH", 8, 20000), 1))
        put("cut.jpg", whole[:len(whole) - 40])
        for line, msg in [
                ('LOAD JPG "junk"', "pjpeg_decode_init() failed with status 19"),
                ('LOAD JPG "prog"', "Progressive JPEG files are not supported"),
                ('LOAD JPG "arith"', "pjpeg_decode_init() failed with status 17"),
                ('LOAD JPG "cmyk"', "pjpeg_decode_init() failed with status 10"),
                ('LOAD JPG "two"', "pjpeg_decode_init() failed with status 26"),
                ('LOAD JPG "head"', "pjpeg_decode_init() failed with status 28"),
                ('LOAD JPG "wide"', "pjpeg_decode_init() failed with status 9"),
                ('LOAD JPG "a", 320', "320 is invalid (valid is 0 to 319)"),
                ('LOAD JPG "a", 0, -1', "-1 is invalid (valid is 0 to 239)"),
                ('LOAD JPG "a", 0, 0, 3', "RGB565 dithering not yet supported"),
                ('LOAD JPG "a", 0, 0, 8', "8 is invalid (valid is -1 to 7)"),
                ('LOAD JPG "a", 0, 0, , 37', "37 is invalid (valid is 0 to 36)"),
                ('LOAD JPG "a", 0, 0, , 0, 21', "21 is invalid (valid is 0 to 20)"),
                ('LOAD JPG "a", 0, 0, , 0, 0, 3', "Scale must be 1, 2, 4 or 8"),
                ('LOAD JPG "a", 0, 0, , 0, 0, 9', "9 is invalid (valid is 1 to 8)"),
                ('LOAD JPG "a", 0, 0, 0, 0, 0, 1, 1', "Argument count"),
                ('LOAD JPG "nosuch"', "Could not find the file")]:
            r = run(exe, ["MODE 2", line], tmp)
            if "Error : " + msg not in r.stdout + r.stderr:
                bad += 1
                print("%s: want %r, got %r" % (line, msg, r.stdout + r.stderr))
        # a file cut short decodes what is there and ends without a crash
        r = run(exe, ["MODE 2", 'LOAD JPG "cut"', 'PRINT "ok"'], tmp)
        if "ok" not in r.stdout:
            bad += 1
            print("cut file: %r" % (r.stdout + r.stderr))
    print("load_jpg: %d problem(s)" % bad)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
