#!/usr/bin/env python3
"""SPRITE SHOW / MOVE / HIDE pixel for pixel at even and odd x, even and
odd widths, every flip, with transparent pixels, on and off the edges, over
a striped background: the screenshot against this file's model (the
background, then each shown sprite's image, flipped as rot says, its
transparent index (0) not drawn; a hidden sprite leaves the background).
The sprites never overlap, so the order of drawing does not matter; MOVE
takes every one down (putting back what it covered) and draws it at its
new place, so old places must show the background again.

usage: sprite_paths.py RAYMITE
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_pixels import decode_png  # noqa: E402

W, H = 320, 240
NOMINAL = [0x000000, 0x0000FF, 0x004000, 0x0040FF, 0x008000, 0x0080FF, 0x00FF00,
           0x00FFFF, 0xFF0000, 0xFF00FF, 0xFF4000, 0xFF40FF, 0xFF8000, 0xFF80FF,
           0xFFFF00, 0xFFFFFF]


def image(n, w, h):
    return [((x * 7 + y * 3 + n * 5) % 16) if (x + y + n) % 5 else 0
            for y in range(h) for x in range(w)]


def main():
    exe = sys.argv[1]
    # (n, w, h, first x, y, rot, then x, y); None: hidden at the end
    sprites = [(1, 16, 8, 10, 10, 0, 11, 12), (2, 16, 8, 41, 10, 1, 40, 11),
               (3, 15, 7, 70, 10, 2, 73, 10), (4, 9, 9, 101, 10, 3, 100, 13),
               (5, 16, 16, 10, 40, 0, -5, 41), (6, 12, 10, 300, 40, 2, 311, 45),
               (7, 16, 6, 150, 233, 1, 151, 236), (8, 7, 5, 200, 100, 0, None, None),
               (9, 20, 12, 240, 150, 0, 241, 150)]
    lines = ["MODE 2"]
    data = ["END"]
    bg = [[(y // 3 + x // 5) % 15 + 1 for x in range(W)] for y in range(H)]
    for y in range(0, H, 3):
        for x0 in range(0, W, 5):
            lines.append("BOX %d, %d, 5, 3, 0, , &H%06X" % (x0, y, NOMINAL[(y // 3 + x0 // 5) % 15 + 1]))
    for n, w, h, x, y, rot, _, _ in sprites:
        img = image(n, w, h)
        lines.append("DIM c%d%%(%d)" % (n, w * h - 1))
        lines.append("RESTORE d%d : FOR i = 0 TO %d : READ c%d%%(i) : NEXT" % (n, w * h - 1, n))
        data.append("d%d:" % n)
        for k in range(0, len(img), 16):
            data.append("DATA " + ", ".join("&H%06X" % NOMINAL[v] for v in img[k:k + 16]))
        lines.append("SPRITE LOADARRAY %d, %d, %d, c%d%%()" % (n, w, h, n))
        lines.append("SPRITE SHOW %d, %d, %d, 1, %d" % (n, x, y, rot))
    for n, w, h, x, y, rot, nx, ny in sprites:
        if nx is None:
            lines.append("SPRITE HIDE %d" % n)
        else:
            lines.append("SPRITE NEXT %d, %d, %d" % (n, nx, ny))
    lines.append("SPRITE MOVE")
    lines.append("PAUSE 20")  # a tick ends: the screenshot is the last frame presented
    lines += data
    want = [row[:] for row in bg]
    for n, w, h, x, y, rot, nx, ny in sprites:
        if nx is None:
            continue
        img = image(n, w, h)
        for r in range(h):
            for c in range(w):
                sx = w - 1 - c if rot & 1 else c
                sy = h - 1 - r if rot & 2 else r
                v = img[sy * w + sx]
                px, py = nx + c, ny + r
                if v and 0 <= px < W and 0 <= py < H:
                    want[py][px] = v
    bad = 0
    with tempfile.TemporaryDirectory() as d:
        bas = os.path.join(d, "t.bas")
        with open(bas, "w") as f:
            f.write("\n".join(lines) + "\n")
        shot = os.path.join(d, "s.png")
        r = subprocess.run([exe, "--headless", "--screenshot", shot, bas], capture_output=True,
                           text=True, timeout=60, cwd=d)
        if r.returncode:
            print("exit %d %s" % (r.returncode, r.stdout + r.stderr))
            return 1
        _, _, got = decode_png(shot)
        diff = [(x, y, got[y][x], want[y][x]) for y in range(H) for x in range(W)
                if got[y][x] != want[y][x]]
        if diff:
            bad = 1
            print("%d pixels differ; first %s" % (len(diff), ", ".join(
                "(%d,%d) got %d want %d" % t for t in diff[:8])))
    print("sprite_paths: %d problem(s)" % bad)
    return bad


if __name__ == "__main__":
    sys.exit(main())
