#!/usr/bin/env python3
"""tests/pixels: each case is one drawing command at one size and position
(many clipped at a screen edge or wholly off it). The case is run as a
BASIC program in MODE 2 through `raymite --headless --screenshot`, and the
PNG is compared pixel for pixel with fwdraw.py's model of the firmware.

usage: run_pixels.py RAYMITE [FAMILY ...]   (exit 1 and a report on a
mismatch; the failing frames are written beside as NAME.got.png is not
needed: the report lists the first differing pixels)
"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402

RED, GREEN, BLUE, WHITE = 0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF
YELLOW, CYAN = 0xFFFF00, 0x00FFFF


def decode_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    i, idat, plte = 8, b"", None
    while i < len(data):
        (n,) = struct.unpack(">I", data[i:i + 4])
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        elif kind == b"PLTE":
            plte = [body[k:k + 3] for k in range(0, n, 3)]
        elif kind == b"IDAT":
            idat += body
        i += 12 + n
    assert depth == 8 and ctype in (2, 3), (depth, ctype)
    bpp = 1 if ctype == 3 else 3
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev, p = [], bytearray(stride), 0
    for _ in range(h):
        f = raw[p]
        line = bytearray(raw[p + 1:p + 1 + stride])
        p += 1 + stride
        for k in range(stride):
            a = line[k - bpp] if k >= bpp else 0
            b = prev[k]
            c = prev[k - bpp] if k >= bpp else 0
            if f == 1:
                line[k] = (line[k] + a) & 255
            elif f == 2:
                line[k] = (line[k] + b) & 255
            elif f == 3:
                line[k] = (line[k] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[k] = (line[k] + pr) & 255
        rows.append(line)
        prev = line
    out = []
    for line in rows:
        if ctype == 3:
            rgb = [plte[v] for v in line]
        else:
            rgb = [bytes(line[k:k + 3]) for k in range(0, stride, 3)]
        out.append([fwdraw.rgb121((t[0] << 16) | (t[1] << 8) | t[2])
                    for t in rgb])
    return w, h, out


def cases():
    """(family, name, basic lines, model function)."""
    out = []

    def add(fam, name, lines, fn):
        out.append((fam, name, lines, fn))

    # LINE, width 1 and -1: every octant, both directions (the halves
    # round away from the first end), and runs off each edge (a run of 2+
    # pixels wholly off the screen clamps onto the edge).
    ends = [(10, 10, 40, 17), (40, 17, 10, 10), (10, 10, 17, 40),
            (17, 40, 10, 10), (50, 5, 20, 12), (5, 50, 12, 20),
            (100, 100, 104, 102), (104, 102, 100, 100), (60, 60, 90, 90),
            (-30, 20, 50, 30), (50, 30, -30, 20), (300, 100, 400, 130),
            (100, -40, 110, 60), (20, 200, 80, 300), (-50, -20, -10, -5),
            (330, 250, 400, 260), (-100, 120, -20, 123), (10, -100, 12, -10),
            (-2000, 5, 2000, 37), (160, 120, 160, 120)]
    for k, (a, b, c, d) in enumerate(ends):
        for w in (1, -1):
            add("line", "line1_%d_%d" % (k, w),
                ["LINE %d,%d,%d,%d,%d,RGB(RED)" % (a, b, c, d, w)],
                lambda s, a=a, b=b, c=c, d=d, w=w: s.line(a, b, c, d, w, RED))
    # LINE, thick: both signs, shallow and steep, and horizontal/vertical
    # (rectangles, clamped) including off-screen ones.
    thick = [(10, 10, 60, 30, 3), (10, 10, 60, 30, -3), (20, 20, 30, 80, 5),
             (20, 20, 30, 80, -6), (200, 50, 150, 60, 2), (100, 100, 140, 100, -4),
             (100, 100, 100, 140, -5), (10, 5, 50, 5, 3), (-20, 30, -5, 30, 4),
             (50, -10, 50, -3, 2), (300, 200, 350, 230, 7), (5, 5, 6, 60, 10),
             (0, 0, 319, 239, -9)]
    for k, (a, b, c, d, w) in enumerate(thick):
        add("line", "linew_%d" % k, ["LINE %d,%d,%d,%d,%d,RGB(GREEN)" % (a, b, c, d, w)],
            lambda s, a=a, b=b, c=c, d=d, w=w: s.line(a, b, c, d, w, GREEN))
    # CIRCLE: outlines, fills, thick rings, aspects, clipped at every edge.
    circ = [(50, 50, 1, 1, 1.0, -1), (50, 50, 2, 1, 1.0, -1), (60, 60, 7, 1, 1.0, -1),
            (100, 100, 30, 1, 1.0, -1), (100, 100, 30, 1, 1.0, BLUE),
            (100, 100, 30, 0, 1.0, BLUE), (80, 80, 20, 1, 2.0, -1),
            (80, 80, 20, 1, 0.5, YELLOW), (120, 100, 25, 4, 1.0, -1),
            (120, 100, 25, 4, 1.0, CYAN), (120, 100, 25, 4, 1.7, -1),
            (120, 100, 25, 4, 0.6, CYAN), (100, 100, 5, 5, 1.0, -1),
            (100, 100, 5, 7, 1.0, -1), (100, 100, 0, 3, 1.0, -1),
            (100, 100, 0, 1, 1.0, BLUE), (5, 120, 20, 1, 1.0, BLUE),
            (315, 120, 20, 1, 1.0, BLUE), (160, 3, 20, 1, 1.0, BLUE),
            (160, 236, 20, 1, 1.0, BLUE), (-30, 120, 20, 1, 1.0, BLUE),
            (160, 260, 15, 1, 1.0, BLUE), (-10, -10, 25, 3, 1.0, -1),
            (330, 250, 25, 3, 1.0, -1), (160, 120, 100, 1, 1.0, -1),
            (160, 120, 150, 2, 1.0, -1), (40, 40, 12, 1, 3.0, BLUE),
            (40, 40, 12, 2, 3.0, -1)]
    for k, (x, y, r, w, asp, f) in enumerate(circ):
        fill = "" if f < 0 else ",%d" % f
        add("circle", "circle_%d" % k,
            ["CIRCLE %d,%d,%d,%d,%r,RGB(RED)%s" % (x, y, r, w, asp, fill)],
            lambda s, x=x, y=y, r=r, w=w, asp=asp, f=f: s.circle(x, y, r, w, asp, RED, f))
    # BOX: outlines and fills at the edges and off them, widths past half.
    boxes = [(10, 10, 30, 20, 1, -1), (10, 10, 30, 20, 3, BLUE), (40, 40, -15, -10, 2, -1),
             (300, 220, 40, 40, 2, BLUE), (-20, -20, 10, 10, 1, BLUE),
             (100, 100, 1, 5, 1, -1), (100, 100, 6, 6, 5, BLUE), (330, 10, 5, 5, 1, -1)]
    for k, (x, y, w, h, lw, f) in enumerate(boxes):
        fill = "" if f < 0 else ",%d" % f
        add("box", "box_%d" % k, ["BOX %d,%d,%d,%d,%d,RGB(WHITE)%s" % (x, y, w, h, lw, fill)],
            lambda s, x=x, y=y, w=w, h=h, lw=lw, f=f: s.box(x, y, w, h, lw, WHITE, f))
    return out


def main():
    exe = sys.argv[1]
    fams = set(sys.argv[2:])
    failed = 0
    total = 0
    with tempfile.TemporaryDirectory() as tmp:
        for fam, name, lines, fn in cases():
            if fams and fam not in fams:
                continue
            total += 1
            bas = os.path.join(tmp, name + ".bas")
            png = os.path.join(tmp, name + ".png")
            with open(bas, "w") as f:
                f.write("MODE 2\n" + "\n".join(lines) + "\n")
            r = subprocess.run([exe, "--headless", "--screenshot", png, bas],
                               capture_output=True, text=True, timeout=60)
            if r.returncode != 0:
                print("%s: raymite exit %d: %s" % (name, r.returncode, r.stdout + r.stderr))
                failed += 1
                continue
            w, h, got = decode_png(png)
            s = fwdraw.Screen(w, h)
            fn(s)
            diff = [(x, y, got[y][x], s.px[y][x]) for y in range(h) for x in range(w)
                    if got[y][x] != s.px[y][x]]
            if diff:
                failed += 1
                print("%s: %d pixels differ (%s); first: %s" %
                      (name, len(diff), "; ".join(lines),
                       ", ".join("(%d,%d) got %d want %d" % d for d in diff[:8])))
    print("%d of %d pixel cases match the model" % (total - failed, total))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
