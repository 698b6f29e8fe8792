"""Independent models of FILL, LINE AA, BEZIER and MANDELBROT of the
PicoMite firmware 6.03 (graphics/DrawFill.c and graphics/Draw.c, read for
their rules), drawing on a fwdraw.Screen (MODE 2: RGB121 indexes).

- FILL: the 4-connected region, found here by a breadth-first search of
  single pixels (raymite's C code uses a scan-line fill with a span
  stack), pixels compared by the 24-bit value PIXEL() reads (the nominal
  palette colour of their index).
- LINE AA: Wu's algorithm step by step with the firmware's order of
  pixel writes, its truncations, its byte-wise blend over the colour read
  back, and its bounding-box test of the truncated end points.
- BEZIER: the 8.24 fixed-point Bernstein sum with powers built by
  repeated multiplication (floor shifts), 10..2000 steps from the
  bounding box's diagonal, straight runs merged into width-1 LINEs.
- MANDELBROT: z = z^2 + c in 8.24 fixed point with 32-bit wrap-around.
"""
import math
from collections import deque

NOMINAL = [0x000000, 0x0000FF, 0x004000, 0x0040FF, 0x008000, 0x0080FF,
           0x00FF00, 0x00FFFF, 0xFF0000, 0xFF00FF, 0xFF4000, 0xFF40FF,
           0xFF8000, 0xFF80FF, 0xFFFF00, 0xFFFFFF]


def read(s, x, y):
    return NOMINAL[s.px[y][x]]


# -- FILL ---------------------------------------------------------------
def fill(s, x, y, c, b=-1):
    start = read(s, x, y)
    if (b >= 0 and start == b) or (b < 0 and start == c):
        return
    ok = (lambda v: v != b) if b >= 0 else (lambda v: v == start)
    region, todo = {(x, y)}, deque([(x, y)])
    while todo:
        px, py = todo.popleft()
        for qx, qy in ((px + 1, py), (px - 1, py), (px, py + 1), (px, py - 1)):
            if 0 <= qx < s.w and 0 <= qy < s.h and (qx, qy) not in region \
                    and ok(read(s, qx, qy)):
                region.add((qx, qy))
                todo.append((qx, qy))
    for px, py in region:
        s.pixel(px, py, c)


# -- LINE AA ------------------------------------------------------------
def _trunc(v):
    return int(v)  # toward zero, as C's conversion


def _cround(v):  # C round(): halves away from zero
    return math.floor(v + 0.5) if v >= 0 else -math.floor(-v + 0.5)


def line_aa(s, x0, y0, x1, y1, w=1, c=0xFFFFFF):
    if x0 == x1 or y0 == y1:
        s.line(_trunc(x0), _trunc(y0), _trunc(x1), _trunc(y1), w, c)
        return
    bx0, bx1 = sorted((_trunc(x0), _trunc(x1)))
    by0, by1 = sorted((_trunc(y0), _trunc(y1)))

    def plot(px, py, a):
        px, py = _trunc(px), _trunc(py)
        if not (bx0 <= px <= bx1 and by0 <= py <= by1):
            return
        if not (0 <= px < s.w and 0 <= py < s.h):
            return
        bg = read(s, px, py)
        out = 0
        for sh in (0, 8, 16):
            f, g = (c >> sh) & 255, (bg >> sh) & 255
            out |= ((int(f * a) & 255) + (int(g * (1.0 - a)) & 255) & 255) << sh
        s.pixel(px, py, out)

    steep = abs(_trunc(y1 - y0)) >= abs(_trunc(x1 - x0))
    if steep:
        x0, y0, x1, y1 = y0, x0, y1, x1
    if x0 > x1:
        x0, x1, y0, y1 = x1, x0, y1, y0
    dx, dy = x1 - x0, y1 - y0
    g = 1 if dx <= 0.0 else dy / dx
    w = int(w * math.sqrt(1 + g * g))
    put = (lambda u, v, a: plot(v, u, a)) if steep else (lambda u, v, a: plot(u, v, a))
    ends = []
    for ex, ey in ((x0, y0), (x1, y1)):
        xe = _cround(ex)
        ye = ey - (w - 1) * 0.5 + g * (xe - ex)
        gap = 1 - (ex + 0.5 - xe)
        yp = math.floor(ye)
        fp = ye - yp
        put(xe, yp, (1.0 - fp) * gap)
        for i in range(1, w + 1):
            put(xe, yp + i, 1)
        put(xe, yp + w, fp * gap)
        ends.append((xe, ye))
    inter = ends[0][1] + g
    x = int(ends[0][0] + 1)
    while x <= ends[1][0]:
        fl = math.floor(inter)
        fp = inter - fl
        put(x, fl, 1 - fp)
        for i in range(1, w):
            put(x, fl + i, 1)
        put(x, fl + w, fp)
        inter += g
        x += 1


# -- BEZIER -------------------------------------------------------------
def _isqrt(n):
    return math.isqrt(n) if n > 0 else 0


def bezier(s, xs, ys, n=None, c=0xFFFFFF):
    n = len(xs) if n is None else n
    xs, ys = xs[:n], ys[:n]
    diag = _isqrt((max(xs) - min(xs)) ** 2 + (max(ys) - min(ys)) ** 2)
    steps = min(2000, max(10, 3 * diag))
    one = 1 << 24
    coef = [math.comb(n - 1, i) for i in range(n)]
    px, py = xs[0], ys[0]
    s.pixel(px, py, c)
    run = {"sx": px, "sy": py, "d": None, "len": 0}

    def flush():
        if run["len"] > 1:
            s.line(run["sx"], run["sy"], px, py, 1, c)
        elif run["len"] == 1:
            s.pixel(px, py, c)

    for k in range(1, steps + 1):
        t = (k << 24) // steps
        u = one - t
        tp, up = [one], [one]
        for i in range(1, n):
            tp.append((tp[-1] * t) >> 24)
            up.append((up[-1] * u) >> 24)
        sx = sy = 0
        for i in range(n):
            b = ((up[n - 1 - i] * tp[i]) >> 24) * coef[i]
            sx += b * xs[i]
            sy += b * ys[i]
        cx, cy = (sx + (one >> 1)) >> 24, (sy + (one >> 1)) >> 24
        if (cx, cy) == (px, py):
            continue
        d = (cx - px, cy - py)
        if abs(d[0]) > 1 or abs(d[1]) > 1:
            flush()
            s.line(px, py, cx, cy, 1, c)
            run["len"] = 0
        elif run["len"] > 0 and d == run["d"]:
            run["len"] += 1
        else:
            flush()
            run.update(sx=px, sy=py, d=d, len=1)
        px, py = cx, cy
    flush()


# -- MANDELBROT ---------------------------------------------------------
CYCLE = [0x0000FF, 0x0040FF, 0x0080FF, 0x00FFFF, 0x008000, 0x00FF00, 0x004000,
         0xFFFF00, 0xFF8000, 0xFF4000, 0xFF0000, 0xFF00FF, 0xFF40FF, 0xFF80FF,
         0xFFFFFF, 0x0000FF]


def i32(v):
    v &= 0xFFFFFFFF
    return v - (1 << 32) if v & 0x80000000 else v


class Mandel:
    def __init__(self, w, h):
        self.w, self.h = w, h
        self.reset()

    def reset(self):
        self.cr = int(-0.5 * (1 << 24))
        self.ci = 0
        self.scale = max(1, int(max(3.5 / self.w, 3.0 / self.h) * (1 << 24)))
        self.maxiter = 64

    def centre(self, px, py):
        r0 = i32(self.cr - i32(self.scale * (self.w >> 1)))
        i0 = i32(self.ci - i32(self.scale * (self.h >> 1)))
        self.cr = i32(r0 + i32(self.scale * px))
        self.ci = i32(i0 + i32(self.scale * py))

    def zoom(self, f):
        v = self.scale / f
        self.scale = max(1, int(max(v, 1.0)))

    def pan(self, dx, dy):
        self.cr = i32(self.cr + i32(self.scale * dx))
        self.ci = i32(self.ci + i32(self.scale * dy))

    def draw(self, s):
        four = 4 << 24
        r0 = i32(self.cr - i32(self.scale * (self.w >> 1)))
        i0 = i32(self.ci - i32(self.scale * (self.h >> 1)))
        for py in range(self.h):
            ci = i32(i0 + i32(self.scale * py))
            cr = r0
            for px in range(self.w):
                zr = zi = n = 0
                while n < self.maxiter:
                    zr2, zi2 = i32((zr * zr) >> 24), i32((zi * zi) >> 24)
                    if i32(zr2 + zi2) > four:
                        break
                    nzi = i32(i32((zr * zi) >> 23) + ci)
                    zr = i32(i32(zr2 - zi2) + cr)
                    zi = nzi
                    n += 1
                s.pixel(px, py, 0 if n >= self.maxiter else CYCLE[n & 15])
                cr = i32(cr + self.scale)
