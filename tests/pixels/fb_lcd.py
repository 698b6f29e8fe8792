#!/usr/bin/env python3
"""FRAMEBUFFER on the LCD editions against a model of the manual's
"NOT HDMI AND VGA VERSIONS" entry: F and L are RGB121 buffers the panel
does not show; COPY F/L, N puts a buffer on the panel as its RGB121
colours; COPY N, F reads the panel back into RGB121; MERGE [col] puts F
on the panel with every L pixel that is not col on top; MERGE col, R keeps
doing so until A (or WRITE N is refused); SYNC without a running merge
waits 100 ms. The panel is RGB565: a colour shows as its 5/6/5 fields with
the top bits repeated (the PNG is exact). Filled BOXes cover x..x+w-1,
y..y+h-1 (the manual). Run: fb_lcd.py RAYMITE (exit 1 with a report).
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from run_pixels import decode_png_rgb  # noqa: E402

PALETTE = [0x000000, 0x0000FF, 0x004000, 0x0040FF, 0x008000, 0x0080FF,
           0x00FF00, 0x00FFFF, 0xFF0000, 0xFF00FF, 0xFF4000, 0xFF40FF,
           0xFF8000, 0xFF80FF, 0xFFFF00, 0xFFFFFF]
W = H = 320


def idx(rgb):
    """RGB121 of an RGB888 colour: bit 23, bits 15-14, bit 7"""
    return (rgb >> 23 & 1) << 3 | (rgb >> 14 & 3) << 1 | (rgb >> 7 & 1)


def shown565(rgb):
    r, g, b = rgb >> 19 & 31, rgb >> 10 & 63, rgb >> 3 & 31
    return ((r << 3 | r >> 2) << 16) | ((g << 2 | g >> 4) << 8) | (b << 3 | b >> 2)


def read565(rgb):
    """what the panel reads back: the fields at the top of each byte"""
    r, g, b = rgb >> 19 & 31, rgb >> 10 & 63, rgb >> 3 & 31
    return r << 19 | g << 10 | b << 3


class Buf:
    def __init__(self, v=0):
        self.px = [[v] * W for _ in range(H)]

    def box(self, x, y, w, h, v):
        for yy in range(max(y, 0), min(y + h, H)):
            for xx in range(max(x, 0), min(x + w, W)):
                self.px[yy][xx] = v


def scenario(name):
    """(program lines, the panel's expected 24-bit pixels)"""
    n = Buf(0)              # the panel, as RGB888 stored colours
    f, l = Buf(0), Buf(0)   # RGB121 indexes
    p = ["FRAMEBUFFER CREATE", "FRAMEBUFFER LAYER", "FRAMEBUFFER WRITE F",
         "CLS &H0000FF", "BOX 10, 10, 100, 50, 1, &HFF0000, &HFF0000",
         "BOX 200, 250, 17, 9, 1, &H004000, &H004000",
         "FRAMEBUFFER WRITE L",
         "BOX 50, 30, 80, 80, 1, &HFFFF00, &HFFFF00",
         "BOX 0, 300, 320, 20, 1, &H00FFFF, &H00FFFF"]
    f.box(0, 0, W, H, 1)
    f.box(10, 10, 100, 50, 8)
    f.box(200, 250, 17, 9, 2)
    l.box(50, 30, 80, 80, 14)
    l.box(0, 300, 320, 20, 7)

    def merge(col):
        for y in range(H):
            for x in range(W):
                v = l.px[y][x]
                n.px[y][x] = PALETTE[f.px[y][x] if v == col else v]
    if name == "merge_black":
        p += ["FRAMEBUFFER MERGE"]
        merge(0)
    elif name == "merge_cyan_b":
        # transparent cyan: the cyan strip lets F through, black L shows
        p += ["FRAMEBUFFER MERGE 7, B"]
        merge(7)
    elif name == "copy_l_then_f_region":
        p += ["FRAMEBUFFER COPY L, N", "FRAMEBUFFER WRITE N",
              "BOX 0, 0, 40, 40, 1, &HFF8000, &HFF8000",
              "FRAMEBUFFER COPY N, F", "FRAMEBUFFER COPY F, N, B"]
        for y in range(H):
            for x in range(W):
                n.px[y][x] = PALETTE[l.px[y][x]]
        n.box(0, 0, 40, 40, 0xFF8000)
        # N read back into F: each pixel's RGB121 of the read-back colour
        for y in range(H):
            for x in range(W):
                f.px[y][x] = idx(read565(n.px[y][x]))
                n.px[y][x] = PALETTE[f.px[y][x]]
    elif name == "merge_running":
        # R merges continuously: a box drawn into F after it shows up
        p += ["FRAMEBUFFER MERGE 0, R", "FRAMEBUFFER WRITE F",
              "BOX 150, 150, 30, 30, 1, &HFF00FF, &HFF00FF", "PAUSE 50",
              "FRAMEBUFFER SYNC", "FRAMEBUFFER MERGE 0, A",
              "BOX 250, 10, 30, 30, 1, &HFFFFFF, &HFFFFFF", "PAUSE 50"]
        f.box(150, 150, 30, 30, 9)
        merge(0)
        f.box(250, 10, 30, 30, 15)   # after A: not on the panel
    else:
        raise ValueError(name)
    return p, [[shown565(c) for c in row] for row in n.px]


def main():
    raymite = sys.argv[1]
    bad_total = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name in ("merge_black", "merge_cyan_b", "copy_l_then_f_region",
                     "merge_running"):
            lines, want = scenario(name)
            bas, png = os.path.join(tmp, name + ".bas"), os.path.join(tmp, name + ".png")
            open(bas, "w").write("\n".join(lines) + "\n")
            r = subprocess.run([raymite, "--headless", "--edition", "lcd",
                                "--screenshot", png, bas], capture_output=True,
                               timeout=60)
            if r.returncode != 0:
                print("FAIL %s: rc %d %s" % (name, r.returncode, r.stderr.decode()))
                bad_total += 1
                continue
            w, h, got = decode_png_rgb(png)
            bad = [(x, y) for y in range(h) for x in range(w) if got[y][x] != want[y][x]]
            if (w, h) != (W, H) or bad:
                x, y = bad[0] if bad else (0, 0)
                print("FAIL %s: %d pixels differ, first (%d, %d) got %06X want %06X"
                      % (name, len(bad), x, y, got[y][x], want[y][x]))
                bad_total += 1
            else:
                print("ok   %s" % name)
        # SYNC without a running merge waits its 100 ms timeout
        bas = os.path.join(tmp, "sync.bas")
        open(bas, "w").write("t = TIMER\nFRAMEBUFFER SYNC\nPRINT INT(TIMER - t)\n")
        r = subprocess.run([raymite, "--headless", "--edition", "lcd", bas],
                           capture_output=True, timeout=60)
        if r.stdout.decode().strip() != "100":
            print("FAIL sync: %r" % r.stdout)
            bad_total += 1
        else:
            print("ok   sync")
    return 1 if bad_total else 0


if __name__ == "__main__":
    sys.exit(main())
