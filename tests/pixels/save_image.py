#!/usr/bin/env python3
"""SAVE IMAGE against an independent model of the firmware's 4-bit BMP:
a few filled BOXes of known colours are drawn (MODE 2, and MODE 1's white
on black), saved whole and in parts (odd widths, rows that need padding),
and each file is compared byte for byte with the bytes built here from the
BMP format and the firmware's layout (118-byte header, 16-entry BGR0
palette numbered blue bit 3, green bits 2-1, red bit 0; rows bottom-up of
w // 2 bytes, first pixel in the high nibble, padded to 4; sizes from
w * h // 2). Also: a name outside the drives is refused and nothing is
written there.

usage: save_image.py RAYMITE
"""
import os
import struct
import subprocess
import sys
import tempfile

SIZE = {1: (640, 480), 2: (320, 240)}
BOXES = [  # x, y, w, h, colour (inside both modes: the firmware clamps an
    # off-screen box onto the edge)
    (10, 20, 100, 50, 0xFF0000),
    (60, 40, 80, 90, 0x00FF00),
    (0, 200, 640, 30, 0x0000FF),
    (200, 100, 33, 17, 0x004000),
    (270, 190, 50, 50, 0xFFFF00),
    (301, 150, 7, 80, 0x808080),
]
PARTS = [(5, 15, 37, 9), (0, 0, 1, 1), (199, 99, 36, 20), (280, 200, 40, 40),
         (301, 229, 10, 3), (0, 0, 320, 3)]


def file_index(rgb):
    """The palette number of a colour as the saved file numbers it."""
    r, g, b = rgb >> 16 & 255, rgb >> 8 & 255, rgb & 255
    return (8 if b >= 128 else 0) | ((g >> 6) & 3) << 1 | (1 if r >= 128 else 0)


def palette():
    out = b""
    for i in range(16):
        g = [0, 64, 128, 255][(i >> 1) & 3]
        out += bytes([255 if i & 8 else 0, g, 255 if i & 1 else 0, 0])
    return out


def expected(screen, x, y, w, h):
    half = w * h // 2
    hdr = b"BM" + struct.pack("<IHHI", 118 + half, 0, 0, 118)
    info = struct.pack("<IiiHHIIiiII", 40, w, h, 1, 4, 0, half, 2835, 2835, 16, 16)
    rows = b""
    for row in range(y + h - 1, y - 1, -1):
        line = bytearray()
        for k in range(0, w - 1, 2):
            a = file_index(screen[row][x + k])
            b = file_index(screen[row][x + k + 1])
            line.append(a << 4 | b)
        while len(line) % 4:
            line.append(0)
        rows += bytes(line)
    return hdr + info + palette() + rows


def model(mono, W, H):
    screen = [[0] * W for _ in range(H)]
    for bx, by, bw, bh, c in BOXES:
        if mono:  # MODE 1: any colour but black sets the pixel: white tile ink
            c = 0xFFFFFF if c else 0
        for yy in range(by, min(by + bh, H)):
            for xx in range(bx, min(bx + bw, W)):
                screen[yy][xx] = c
    return screen


def run(exe, folder, lines):
    bas = os.path.join(folder, "prog.bas")
    with open(bas, "w") as f:
        f.write("\n".join(lines) + "\n")
    return subprocess.run([exe, "--headless", bas], capture_output=True, text=True,
                          timeout=60, cwd=folder)


def main():
    exe = sys.argv[1]
    bad = 0
    for mode in (2, 1):
        W, H = SIZE[mode]
        with tempfile.TemporaryDirectory() as d:
            lines = ["MODE %d" % mode, "CLS"]
            for bx, by, bw, bh, c in BOXES:
                lines.append("BOX %d, %d, %d, %d, 1, &H%06X, &H%06X" % (bx, by, bw, bh, c, c))
            lines.append('SAVE IMAGE "whole"')
            for i, (x, y, w, h) in enumerate(PARTS):
                lines.append('SAVE IMAGE "part%d.bmp", %d, %d, %d, %d' % (i, x, y, w, h))
            r = run(exe, d, lines)
            if r.returncode != 0:
                print("MODE %d run failed: %s %s" % (mode, r.stdout, r.stderr))
                return 1
            screen = model(mode == 1, W, H)
            cases = [("whole.bmp", (0, 0, W, H))] + [
                ("part%d.bmp" % i, p) for i, p in enumerate(PARTS)]
            for name, (x, y, w, h) in cases:
                path = os.path.join(d, name)
                if not os.path.exists(path):
                    print("MODE %d: %s not written (%s)" % (mode, name, os.listdir(d)))
                    bad += 1
                    continue
                got = open(path, "rb").read()
                want = expected(screen, x, y, w, h)
                if got != want:
                    k = next((i for i in range(min(len(got), len(want)))
                              if got[i] != want[i]), min(len(got), len(want)))
                    print("MODE %d %s: differs at byte %d (got %d bytes, want %d)"
                          % (mode, name, k, len(got), len(want)))
                    bad += 1
    # at the prompt SAVE is the prompt's command, which hands SAVE IMAGE over;
    # a program RUN there (its MODE 2 clears what the prompt printed) saves
    # onto A:, current at the prompt
    with tempfile.TemporaryDirectory() as d:
        drive_a = os.path.join(d, "data", "raymite", "A")
        os.makedirs(drive_a)
        prog = ["MODE 2", "CLS"] + [
            "BOX %d, %d, %d, %d, 1, &H%06X, &H%06X" % (b[:4] + (b[4], b[4])) for b in BOXES]
        prog += ['SAVE IMAGE "prompt", 3, 4, 101, 77']
        with open(os.path.join(drive_a, "draw.bas"), "w") as f:
            f.write("\n".join(prog) + "\n")
        lines = ['RUN "draw"', 'SAVE "prog"']
        env = dict(os.environ, XDG_DATA_HOME=os.path.join(d, "data"),
                   XDG_STATE_HOME=os.path.join(d, "state"),
                   XDG_CONFIG_HOME=os.path.join(d, "config"))
        r = subprocess.run([exe, "--headless"], input="\n".join(lines) + "\n",
                           capture_output=True, text=True, timeout=60, cwd=d, env=env)
        path = os.path.join(d, "data", "raymite", "A", "prompt.bmp")
        if not os.path.exists(path):
            print("prompt: prompt.bmp not written: %r %r" % (r.stdout, r.stderr))
            bad += 1
        elif open(path, "rb").read() != expected(model(False, 320, 240), 3, 4, 101, 77):
            print("prompt: prompt.bmp differs")
            bad += 1
        if not os.path.exists(os.path.join(d, "data", "raymite", "A", "prog.bas")):
            print("prompt: SAVE f$ no longer saves the program")
            bad += 1
    # a name outside the drives is refused and writes nothing there
    with tempfile.TemporaryDirectory() as outside:
        with tempfile.TemporaryDirectory() as d:
            rel = os.path.relpath(os.path.join(outside, "escape"), d)
            for name in (os.path.join(outside, "escape"), rel):
                r = run(exe, d, ['SAVE IMAGE "%s"' % name])
                if "Error : Could not find the path" not in r.stdout + r.stderr:
                    print("escape %r: no path error: %r %r" % (name, r.stdout, r.stderr))
                    bad += 1
            left = os.listdir(outside) + [f for f in os.listdir(os.path.dirname(d))
                                          if f.startswith("escape")]
            if left:
                print("escape: written outside the drives:", left)
                bad += 1
    print("save_image: %s" % ("FAIL" if bad else "ok"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
