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
import fwpaint  # noqa: E402

RED, GREEN, BLUE, WHITE = 0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF
YELLOW, CYAN = 0xFFFF00, 0x00FFFF


def decode_png(path):
    w, h, rows = decode_png_rgb(path)
    return w, h, [[fwdraw.rgb121(c) for c in row] for row in rows]


def decode_png_rgb(path):
    """The PNG's pixels as 0xRRGGBB values, rows of w."""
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
        out.append([(t[0] << 16) | (t[1] << 8) | t[2] for t in rgb])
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
    # RBOX: radii limited by the sides, fills, off the edges, negative sizes.
    rb = [(10, 10, 60, 40, 10, -1), (10, 10, 60, 40, 10, BLUE), (50, 50, 30, 30, 100, -1),
          (50, 50, 30, 30, 100, YELLOW), (100, 100, -40, -20, 5, -1), (100, 100, 3, 3, 10, -1),
          (100, 100, 5, 9, 0, BLUE), (300, 220, 50, 50, 12, BLUE), (-20, -20, 50, 40, 8, -1),
          (-60, 100, 40, 20, 6, CYAN), (150, 150, 2, 40, 4, BLUE)]
    for k, (x, y, w, h, r, f) in enumerate(rb):
        fill = "" if f < 0 else ",%d" % f
        add("shapes", "rbox_%d" % k, ["RBOX %d,%d,%d,%d,%d,RGB(RED)%s" % (x, y, w, h, r, fill)],
            lambda s, x=x, y=y, w=w, h=h, r=r, f=f: s.rbox(x, y, w, h, r, RED, f))
    add("shapes", "rbox_default", ["RBOX 20,20,100,50"], lambda s: s.rbox(20, 20, 100, 50))
    # TRIANGLE: outlines, fills in every vertex order, flat tops and
    # bottoms, collinear corners, clipped at each edge and off the screen.
    tri = [(10, 10, 60, 20, 30, 70, -1), (10, 10, 60, 20, 30, 70, BLUE),
           (30, 70, 60, 20, 10, 10, BLUE), (100, 100, 200, 100, 150, 30, CYAN),
           (100, 30, 200, 30, 150, 100, CYAN), (10, 100, 20, 200, 15, 150, BLUE),
           (5, 5, 50, 50, 95, 95, -1), (5, 5, 50, 50, 95, 95, BLUE),
           (-40, 50, 60, 80, 20, 200, YELLOW), (250, -30, 400, 100, 280, 300, YELLOW),
           (-100, -100, -10, -50, -60, -10, BLUE), (160, 120, 161, 121, 159, 140, BLUE),
           (0, 0, 319, 1, 0, 239, CYAN), (100, 200, 100, 260, 130, 230, BLUE)]
    for k, (a, b, c, d, e, f_, fl) in enumerate(tri):
        fill = "" if fl < 0 else ",%d" % fl
        add("shapes", "triangle_%d" % k,
            ["TRIANGLE %d,%d,%d,%d,%d,%d,RGB(RED)%s" % (a, b, c, d, e, f_, fill)],
            lambda s, a=a, b=b, c=c, d=d, e=e, f_=f_, fl=fl: s.triangle(a, b, c, d, e, f_, RED, fl))
    # the array forms: several shapes from arrays, stopping at all -1
    add("shapes", "triangle_array",
        ["DIM x1(2) = (10, 100, -1)", "DIM y1(2) = (10, 20, -1)", "DIM x2(2) = (60, 150, -1)",
         "DIM y2(2) = (30, 90, -1)", "DIM x3(2) = (20, 110, -1)", "DIM y3(2) = (80, 120, -1)",
         "DIM c(2) = (RGB(RED), RGB(GREEN), 0)",
         "TRIANGLE x1(), y1(), x2(), y2(), x3(), y3(), c(), RGB(BLUE)"],
        lambda s: (s.triangle(10, 10, 60, 30, 20, 80, RED, BLUE),
                   s.triangle(100, 20, 150, 90, 110, 120, GREEN, BLUE)))
    add("shapes", "pixel_array",
        ["DIM FLOAT x(3) = (1.9, 5, -3, 319.5)", "DIM y(3) = (2, 7, 4, 239)",
         "DIM c(3) = (RGB(RED), RGB(GREEN), RGB(BLUE), RGB(WHITE))", "PIXEL x(), y(), c()"],
        lambda s: (s.pixel(1, 2, RED), s.pixel(5, 7, GREEN), s.pixel(319, 239, WHITE)))
    add("shapes", "rbox_array",
        ["DIM x(1) = (10, 100)", "DIM y(1) = (10, 50)", "DIM w(1) = (40, 60)",
         "DIM h(1) = (30, 20)", "RBOX x(), y(), w(), h(), , RGB(RED)"],
        lambda s: (s.rbox(10, 10, 40, 30, 1, RED, 0), s.rbox(100, 50, 60, 20, 1, RED, 0)))
    # ARC: sectors across 0 degrees, thin default arcs, off the edges.
    arcs = [(100, 100, 20, 30, 0, 90), (100, 100, 20, 30, 45, 300), (100, 100, 20, 30, 300, 45),
            (160, 120, 50, None, 10, 350), (5, 120, 10, 40, 90, 270), (315, 10, 0, 25, 180, 359),
            (160, 235, 30, 35, -45, 45), (160, 120, 0, 6, 0, 359), (50, -20, 30, 60, 100, 200),
            (100, 100, 30, 30, 0, 180)]
    for k, (x, y, r1, r2, a1, a2) in enumerate(arcs):
        r2s = "" if r2 is None else str(r2)
        add("shapes", "arc_%d" % k, ["ARC %d,%d,%d,%s,%d,%d,RGB(RED)" % (x, y, r1, r2s, a1, a2)],
            lambda s, x=x, y=y, r1=r1, r2=r2, a1=a1, a2=a2: s.arc(x, y, r1, r2, a1, a2, RED))
    # POLYGON: outlines, fills by scan line (5+ corners), as two triangles
    # (4) and one (3), float corners, several polygons from arrays.
    polys = [([10, 60, 80, 40, 5], [10, 5, 50, 90, 40], -1),
             ([10, 60, 80, 40, 5], [10, 5, 50, 90, 40], BLUE),
             ([100, 200, 180, 120], [20, 30, 120, 100], CYAN),
             ([100, 200, 150], [150, 160, 230], YELLOW),
             ([20.5, 90.25, 60.75, 15.1, 40, 3.9], [120.5, 130.2, 200.9, 210, 160.5, 150], BLUE),
             ([-30, 100, 350, 200, -10, 40], [-20, 60, 10, 260, 250, 120], CYAN),
             ([10, 60, 80, 40, 5, 10], [10, 5, 50, 90, 40, 10], BLUE)]
    for k, (xs, ys, f) in enumerate(polys):
        n = len(xs)
        fl = any(isinstance(v, float) for v in xs + ys)
        dim = "DIM FLOAT" if fl else "DIM INTEGER"
        lines = ["%s px(%d) = (%s)" % (dim, n - 1, ", ".join(str(v) for v in xs)),
                 "%s py(%d) = (%s)" % (dim, n - 1, ", ".join(str(v) for v in ys)),
                 "POLYGON %d, px(), py(), RGB(RED)%s" % (n, "" if f < 0 else ", %d" % f)]
        add("shapes", "polygon_%d" % k, lines,
            lambda s, xs=xs, ys=ys, f=f: s.polygon(xs, ys, RED, None if f < 0 else f))
    add("shapes", "polygon_multi",
        ["DIM n(2) = (3, 5, 0)", "DIM x(7) = (10, 60, 30, 100, 150, 170, 130, 110)",
         "DIM y(7) = (10, 20, 70, 100, 90, 150, 190, 160)",
         "DIM c(1) = (RGB(RED), RGB(GREEN))", "DIM f(1) = (RGB(BLUE), RGB(YELLOW))",
         "POLYGON n(), x(), y(), c(), f()"],
        lambda s: (s.polygon([10, 60, 30], [10, 20, 70], RED, BLUE),
                   s.polygon([100, 150, 170, 130, 110], [100, 90, 150, 190, 160], GREEN, YELLOW)))
    # a triangle edge off the screen along a row: DrawLine's rectangle
    add("shapes", "triangle_flat_off", ["TRIANGLE 10,-5,23,-5,15,30,RGB(RED),RGB(BLUE)"],
        lambda s: s.triangle(10, -5, 23, -5, 15, 30, RED, BLUE))
    add("shapes", "circle_array",
        ["DIM x(2) = (50, 120, 200)", "DIM y(2) = (50, 80, 150)", "DIM r(2) = (10, 21, 30)",
         "DIM c(2) = (RGB(RED), RGB(GREEN), RGB(BLUE))", "CIRCLE x(), y(), r(), 2, 1.5, c()"],
        lambda s: (s.circle(50, 50, 9, 2, 1.5, RED), s.circle(120, 80, 20, 2, 1.5, GREEN),
                   s.circle(200, 150, 29, 2, 1.5, BLUE)))
    add("shapes", "line_array",
        ["DIM x1(1) = (10, 200)", "DIM y1(1) = (10, 30)", "DIM x2(1) = (100, 150)",
         "DIM y2(1) = (50, 200)", "DIM w(1) = (1, -4)", "LINE x1(), y1(), x2(), y2(), w(), RGB(RED)"],
        lambda s: (s.line(10, 10, 100, 50, 1, RED), s.line(200, 30, 150, 200, -4, RED)))
    add("shapes", "box_array",
        ["DIM x(1) = (10, 100)", "DIM y(1) = (10, 60)", "DIM w(1) = (50, 30)",
         "DIM h(1) = (20, 40)", "BOX x(), y(), w(), h(), 2, RGB(RED), RGB(BLUE)"],
        lambda s: (s.box(10, 10, 50, 20, 2, RED, BLUE), s.box(100, 60, 30, 40, 2, RED, BLUE)))
    # FILL (fwpaint: a breadth-first search of the 4-connected region):
    # inside and outside outlines, the boundary form over other colours,
    # 45-degree lines that a 4-connected fill must not cross, the screen
    # edges, and the two do-nothing starts.
    def then(*fs):
        return lambda s: [f(s) for f in fs]
    add("paint", "fill_in_circle", ["CIRCLE 100,100,40,1,1,RGB(RED)", "FILL 100,100,RGB(BLUE)"],
        then(lambda s: s.circle(100, 100, 40, 1, 1.0, RED), lambda s: fwpaint.fill(s, 100, 100, BLUE)))
    add("paint", "fill_out_circle", ["CIRCLE 100,100,40,1,1,RGB(RED)", "FILL 0,0,RGB(CYAN)"],
        then(lambda s: s.circle(100, 100, 40, 1, 1.0, RED), lambda s: fwpaint.fill(s, 0, 0, CYAN)))
    add("paint", "fill_diagonal", ["LINE 0,0,239,239", "LINE 319,0,80,239", "FILL 160,2,RGB(GREEN)"],
        then(lambda s: s.line(0, 0, 239, 239, 1, WHITE), lambda s: s.line(319, 0, 80, 239, 1, WHITE),
             lambda s: fwpaint.fill(s, 160, 2, GREEN)))
    add("paint", "fill_boundary",
        ["BOX 20,20,200,150,1,RGB(GREEN)", "CIRCLE 100,90,30,1,1,RGB(RED),RGB(BLUE)",
         "TRIANGLE 150,30,210,60,170,160,RGB(YELLOW)", "FILL 30,30,RGB(MAGENTA),RGB(GREEN)"],
        then(lambda s: s.box(20, 20, 200, 150, 1, GREEN), lambda s: s.circle(100, 90, 30, 1, 1.0, RED, BLUE),
             lambda s: s.triangle(150, 30, 210, 60, 170, 160, YELLOW),
             lambda s: fwpaint.fill(s, 30, 30, 0xFF00FF, GREEN)))
    add("paint", "fill_boundary_leak",
        ["BOX 20,20,100,100,1,RGB(GREEN)", "PIXEL 60,20,RGB(RED)", "FILL 50,50,RGB(YELLOW),RGB(GREEN)"],
        then(lambda s: s.box(20, 20, 100, 100, 1, GREEN), lambda s: s.pixel(60, 20, RED),
             lambda s: fwpaint.fill(s, 50, 50, YELLOW, GREEN)))
    add("paint", "fill_edges",
        ["TRIANGLE -40,-30,200,250,360,-10,RGB(RED),RGB(BLUE)", "FILL 319,239,RGB(YELLOW)",
         "FILL 160,0,RGB(GREEN)"],
        then(lambda s: s.triangle(-40, -30, 200, 250, 360, -10, RED, BLUE),
             lambda s: fwpaint.fill(s, 319, 239, YELLOW), lambda s: fwpaint.fill(s, 160, 0, GREEN)))
    add("paint", "fill_same", ["BOX 10,10,50,50,1,RGB(RED),RGB(RED)", "FILL 20,20,RGB(RED)",
                               "FILL 10,10,RGB(BLUE),RGB(RED)"],
        lambda s: s.box(10, 10, 50, 50, 1, RED, RED))
    add("paint", "fill_default_black", ["CLS RGB(BLUE)", "CIRCLE 50,50,20,1,1,RGB(RED),0", "FILL 50,50,RGB(WHITE)"],
        then(lambda s: s.rect(0, 0, 319, 239, BLUE), lambda s: s.circle(50, 50, 20, 1, 1.0, RED, 0),
             lambda s: fwpaint.fill(s, 50, 50, WHITE)))
    # LINE AA: both steepnesses, all directions, widths, fractional ends,
    # blended over colour, clipped at edges; horizontal / vertical ones
    # are LINE's rectangles.
    aa = [(10, 10, 300, 60, 1), (300, 60, 10, 10, 1), (10, 20, 100, 230, 1), (100, 230, 10, 20, 3),
          (20.6, 30.2, 250.4, 90.9, 1), (50, 200, 250, 20, 2), (160, 10, 140, 230, 5),
          (-40, 100, 200, -30, 2), (300, 200, 400, 260, 4), (0, 0, 319, 239, 1), (10.5, 50, 10.5, 90, 3),
          (30, 120.7, 90, 120.7, 2), (100, 100, 101, 140, 1), (5, 5, 6, 6, 1)]
    for k, (a_, b_, c_, d_, w_) in enumerate(aa):
        add("paint", "line_aa_%d" % k,
            ["CLS RGB(BLUE)", "BOX 100,80,120,80,1,RGB(RED),RGB(RED)",
             "LINE AA %r,%r,%r,%r,%d,RGB(YELLOW)" % (a_, b_, c_, d_, w_)],
            lambda s, a_=a_, b_=b_, c_=c_, d_=d_, w_=w_: (
                s.rect(0, 0, 319, 239, BLUE), s.box(100, 80, 120, 80, 1, RED, RED),
                fwpaint.line_aa(s, a_, b_, c_, d_, w_, YELLOW)))
    add("paint", "line_aa_white", ["LINE AA 10,10,310,100", "LINE AA 20,230,200,5,2,RGB(CYAN)"],
        then(lambda s: fwpaint.line_aa(s, 10, 10, 310, 100, 1, WHITE),
             lambda s: fwpaint.line_aa(s, 20, 230, 200, 5, 2, CYAN)))
    # BEZIER: 2 to 6 control points, loops, a smaller n, off-screen points
    # (a horizontal run off the top clamps onto row 0), the WHITE default.
    bz = [([10, 300], [10, 200]), ([10, 160, 310], [220, 10, 220]),
          ([10, 60, 120, 300], [200, 120, 230, 150]), ([50, 300, 10, 270], [50, 220, 220, 50]),
          ([-50, 100, 200, 400, 160], [120, -200, 400, -100, 120]),
          ([160, 170, 180, 160, 150, 160], [120, 110, 130, 140, 125, 121]),
          ([0, 100, 200, 319], [-5, -5, -5, -5]), ([5, 5], [5, 5])]
    for k, (xs, ys) in enumerate(bz):
        add("paint", "bezier_%d" % k,
            ["DIM x%%(%d)=(%s), y%%(%d)=(%s)" % (len(xs) - 1, ",".join(map(str, xs)),
                                               len(ys) - 1, ",".join(map(str, ys))),
             "BEZIER x%(), y%(), , RGB(GREEN)"],
            lambda s, xs=xs, ys=ys: fwpaint.bezier(s, xs, ys, None, GREEN))
    add("paint", "bezier_n", ["DIM x%(4)=(10,100,200,300,20), y%(4)=(10,200,10,200,100)", "BEZIER x%(), y%(), 3"],
        lambda s: fwpaint.bezier(s, [10, 100, 200, 300, 20], [10, 200, 10, 200, 100], 3, WHITE))
    # LINE GRAPH: the open polyline of POLYGON 0 (no closing segment)
    add("paint", "line_graph",
        ["DIM gx(4)=(150,170,190,210,230), gy(4)=(200,180,220,190,210)", "LINE GRAPH gx(), gy(), RGB(RED)"],
        lambda s: [s.line(a_, b_, c_, d_, 1, RED) for a_, b_, c_, d_ in
                   ((150, 200, 170, 180), (170, 180, 190, 220), (190, 220, 210, 190), (210, 190, 230, 210))])
    # MAP (VGA): code 8 shown as RGB121(BLUE) after MAP SET, not before;
    # MAXIMITE shows code 6 (GREEN) as the Maximite's code 6, YELLOW
    add("paint", "map_set", ["CLS RGB(RED)", "BOX 0,0,10,10,1,RGB(GREEN),RGB(GREEN)",
                             "MAP(8) = RGB(BLUE)", "MAP SET"],
        then(lambda s: s.rect(0, 0, 319, 239, BLUE), lambda s: s.rect(0, 0, 9, 9, GREEN)))
    add("paint", "map_pending", ["CLS RGB(RED)", "MAP(8) = RGB(BLUE)"],
        lambda s: s.rect(0, 0, 319, 239, RED))
    add("paint", "map_maximite", ["CLS RGB(GREEN)", "MAP MAXIMITE"],
        lambda s: s.rect(0, 0, 319, 239, 0xFFFF00))
    add("paint", "map_reset", ["CLS RGB(GREEN)", "MAP MAXIMITE", "MAP RESET"],
        lambda s: s.rect(0, 0, 319, 239, GREEN))
    # MANDELBROT: the default view, then CENTRE, ZOOM and PAN moving it
    def mandel(cmds):
        def draw(s):
            m = fwpaint.Mandel(320, 240)
            for c_ in cmds:
                c_(m)
            m.draw(s)
        return draw
    add("paint", "mandel_default", ["MANDELBROT DRAW 12"],
        mandel([lambda m: setattr(m, "maxiter", 12)]))
    add("paint", "mandel_moved",
        ["MANDELBROT RESET", "MANDELBROT 10", "MANDELBROT CENTRE 80, 100", "MANDELBROT ZOOM 3.5",
         "MANDELBROT PAN -20, 7"],
        mandel([lambda m: setattr(m, "maxiter", 10), lambda m: m.centre(80, 100),
                lambda m: m.zoom(3.5), lambda m: m.pan(-20, 7)]))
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
