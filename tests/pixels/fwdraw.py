"""An independent model of how the PicoMite firmware 6.03 (VGA edition,
MODE 2, RGB121) lights pixels, written from reading graphics/Draw.c and
graphics/RGB121.c for their algorithms (not a translation of them):

- DrawRectangle clamps both corners onto the screen, then fills between
  them (so a rectangle wholly off one edge lights the nearest edge pixels);
  DrawPixel clips.
- LINE width 1: the classic error-term Bresenham loop from the first end,
  whose pixels are collected (DrawBuffered) into runs of up to 6 pixels of
  one row or column, a run of 2+ drawn as a rectangle, a single pixel as a
  pixel. Horizontal / vertical lines with a positive width are rectangles.
  Other widths: single-precision stepping along the line, quarter-pixel
  steps across it, each position rounded.
- CIRCLE: the integer midpoint circle with x scaled by int(aspect*1024)>>10;
  outlines as pixels, fills as rectangles per step, thick outlines as the
  outer disc's spans minus the inner disc's per row through a bit buffer.
- BOX: the four sides as rectangles, then the fill rectangle.

The model runs the loops literally, step by step, on a small grid; it is
slow but simple, which is the point: the C code uses closed forms instead.
"""
import math
import struct


def f32(v):
    return struct.unpack("f", struct.pack("f", v))[0]


def roundf(v):
    return math.floor(v + 0.5) if v >= 0 else -math.floor(-v + 0.5)


def rgb121(c):
    c &= 0xFFFFFFFF
    return ((c >> 20) & 8) | ((c >> 13) & 6) | ((c >> 7) & 1)


class Screen:
    """conv turns a drawing colour into the stored value (RGB121 by
    default; editions.py passes the 8- and 16-bit formats' conversions)."""

    def __init__(self, w=320, h=240, conv=rgb121):
        self.w, self.h = w, h
        self.conv = conv
        self.px = [[0] * w for _ in range(h)]

    # -- the two primitives -------------------------------------------------
    def pixel(self, x, y, c):
        if 0 <= x < self.w and 0 <= y < self.h:
            self.px[y][x] = self.conv(c)

    def rect(self, x1, y1, x2, y2, c):
        cl = lambda v, n: 0 if v < 0 else (n - 1 if v >= n else v)
        x1, x2 = cl(x1, self.w), cl(x2, self.w)
        y1, y2 = cl(y1, self.h), cl(y2, self.h)
        if x2 < x1:
            x1, x2 = x2, x1
        if y2 < y1:
            y1, y2 = y2, y1
        v = self.conv(c)
        for y in range(y1, y2 + 1):
            row = self.px[y]
            for x in range(x1, x2 + 1):
                row[x] = v

    # -- LINE -------------------------------------------------------------
    def line(self, x1, y1, x2, y2, w, c):
        if y1 == y2 and w > 0:
            self.rect(x1, y1, x2, y2 + w - 1, c)
            return
        if x1 == x2 and w > 0:
            self.rect(x1, y1, x2 + w - 1, y2, c)
            return
        if w in (1, -1):
            self._bresenham(x1, y1, x2, y2, c)
            return
        if w < 0:
            w = -w
            start, end = f32(-(w / 2.0)), f32(w / 2.0)
        else:
            start, end = 0.0, float(w)
        dx, dy = f32(x2 - x1), f32(y2 - y1)
        length = f32(math.sqrt(f32(f32(dx * dx) + f32(dy * dy))))
        if length == 0:
            return  # NaN on the device: not modelled
        nx, ny = f32(dx / length), f32(dy / length)
        px, py = -ny, nx
        i = 0
        while i <= length:
            lx = f32(f32(x1) + f32(f32(i) * nx))
            ly = f32(f32(y1) + f32(f32(i) * ny))
            j = start
            while j <= end:
                X = f32(lx + f32(j * px))
                Y = f32(ly + f32(j * py))
                self.pixel(int(roundf(X)), int(roundf(Y)), c)
                j = f32(j + 0.25)
            i += 1

    def _bresenham(self, x1, y1, x2, y2, c):
        runs = []  # the DrawBuffered collector: list of points of one run

        def flush():
            if len(runs) == 1:
                self.pixel(runs[0][0], runs[0][1], c)
            else:  # an axis-aligned line of width 1: a rectangle
                self.rect(runs[0][0], runs[0][1], runs[-1][0], runs[-1][1], c)

        def put(x, y):
            if not runs:
                runs.append((x, y))
                return
            x0, y0 = runs[0]
            xl, yl = runs[-1]
            vert = x == x0 and abs(y - yl) == 1
            horiz = y == y0 and abs(x - xl) == 1
            if (vert or horiz) and len(runs) < 6:
                runs.append((x, y))
            else:
                flush()
                runs[:] = [(x, y)]

        dx = abs(x2 - x1)
        sx = 1 if x1 < x2 else -1
        dy = -abs(y2 - y1)
        sy = 1 if y1 < y2 else -1
        err = dx + dy
        while True:
            put(x1, y1)
            e2 = 2 * err
            if e2 >= dy:
                if x1 == x2:
                    break
                err += dy
                x1 += sx
            if e2 <= dx:
                if y1 == y2:
                    break
                err += dx
                y1 += sy
        flush()

    # -- BOX --------------------------------------------------------------
    def box(self, x, y, width, height, w=1, c=0xFFFFFF, fill=-1):
        if width == 0 or height == 0:
            return
        x1, y1 = x, y
        x2 = x + width + (-1 if width > 0 else 1)
        y2 = y + height + (-1 if height > 0 else 1)
        if x2 <= x1:
            x1, x2 = x2, x1
        if y2 <= y1:
            y1, y2 = y2, y1
        w = min(w, x2 - x1, y2 - y1)
        if w > 0:
            self.rect(x1, y1, x2, y1 + w - 1, c)
            self.rect(x1, y2 - w + 1, x2, y2, c)
            self.rect(x1, y1, x1 + w - 1, y2, c)
            self.rect(x2 - w + 1, y1, x2, y2, c)
        if fill >= 0:
            self.rect(x1 + w, y1 + w, x2 - w, y2 - w, fill)

    # -- CIRCLE -----------------------------------------------------------
    @staticmethod
    def _steps(r):
        """The midpoint walk: the (a, b) pairs in order."""
        a, b, p = 0, r, 1 - r
        while True:
            yield a, b
            if p < 0:
                p += 3 + 2 * a
                a += 1
            else:
                p += 5 + 2 * (a - b)
                a += 1
                b -= 1
            if not a <= b:
                return

    @staticmethod
    def _fix(aspect):
        return int(aspect * 1024.0)  # C truncation

    def circle(self, x, y, r, w=1, aspect=1.0, c=0xFFFFFF, fill=-1):
        if w > 1:
            if fill >= 0:
                self.circle(x, y, r, 0, aspect, c, c)
                if r - w != 0:
                    a2 = (aspect * r - w) / (r - w)
                    self.circle(x, y, r - w, 0, a2, fill, fill)
            else:
                r1, r2 = r - w, r
                a2 = (aspect * r2 - w) / r1 if r1 else math.inf
                self._ring(x, y, r1, r2, c, aspect, a2)
            return
        w1, r1 = w, r
        if fill >= 0:
            asp = self._fix(aspect)
            while w >= 0 and r > 0:
                for a, b in self._steps(r):
                    A, B = (a * asp) >> 10, (b * asp) >> 10
                    self.rect(x - A, y + b, x + A, y + b, fill)
                    self.rect(x - A, y - b, x + A, y - b, fill)
                    self.rect(x - B, y + a, x + B, y + a, fill)
                    self.rect(x - B, y - a, x + B, y - a, fill)
                w -= 1
                r -= 1
        if c != fill:
            w, r = w1, r1
            asp = self._fix(aspect)
            while w >= 0 and r > 0:
                for a, b in self._steps(r):
                    A, B = (a * asp) >> 10, (b * asp) >> 10
                    if w:
                        for px, py in ((A, b), (B, a), (-A, b), (-B, a),
                                       (B, -a), (A, -b), (-A, -b), (-B, -a)):
                            self.pixel(x + px, y + py, c)
                w -= 1
                r -= 1

    def _ring(self, x, y, r1, r2, c, aspect, aspect2):
        ll = int(r2 * aspect) if aspect > 1.0 else r2
        nbits = ((2 * ll + 1 + 31) // 32) * 32
        cxo = int(r2 * aspect)
        xb, yb = x - cxo, y - r2
        ao = self._fix(aspect)
        ai = 2147483647 if math.isinf(aspect2) else self._fix(aspect2)

        def spans(r, asp, scan, buf, val):
            for a, b in self._steps_any(r):
                A, B = (a * asp) >> 10, (b * asp) >> 10
                for yy, h in ((r2 + b, A), (r2 - b, A), (r2 + a, B), (r2 - a, B)):
                    if yy == scan:
                        lo, hi = cxo - h, cxo + h
                        if hi < lo:
                            continue
                        lo = max(lo, 0)
                        if hi < 0 or lo > nbits - 1:
                            continue
                        hi = min(hi, nbits - 1)
                        for k in range(lo, hi + 1):
                            buf[k] = val

        for scan in range(0, 2 * r2 + 1):
            buf = [0] * nbits
            spans(r2, ao, scan, buf, 1)
            spans(r1, ai, scan, buf, 0)
            k = 0
            while k < nbits:
                if buf[k]:
                    s = k
                    while k < nbits and buf[k]:
                        k += 1
                    self.rect(xb + s, yb + scan, xb + k - 1, yb + scan, c)
                else:
                    k += 1

    @staticmethod
    def _steps_any(r):
        """The walk for any r (a ring's inner radius can be 0 or less)."""
        a, b, p = 0, r, 1 - r
        while True:
            yield a, b
            if p < 0:
                p += 3 + 2 * a
                a += 1
            else:
                p += 5 + 2 * (a - b)
                a += 1
                b -= 1
            if not a <= b:
                return

    # -- RBOX -------------------------------------------------------------
    def rbox(self, x, y, width, height, r=10, c=0xFFFFFF, fill=-1):
        if width == 0 or height == 0:
            return
        self._drawrbox(x, y, x + width + (-1 if width > 0 else 1),
                       y + height + (-1 if height > 0 else 1), r, c, fill)

    def _drawrbox(self, x1, y1, x2, y2, radius, c, fill):
        if x2 < x1:
            x1, x2 = x2, x1
        if y2 < y1:
            y1, y2 = y2, y1
        radius = max(radius, 0)
        # C division truncates towards zero; the sides are >= 0 here
        maxr = min((x2 - x1) // 2, (y2 - y1) // 2)
        radius = min(radius, maxr)
        if radius < 1:
            if fill >= 0:
                self.rect(x1 + 1, y1 + 1, x2 - 1, y2 - 1, fill)
            self.rect(x1, y1, x2, y1, c)
            self.rect(x1, y2, x2, y2, c)
            self.rect(x1, y1, x1, y2, c)
            self.rect(x2, y1, x2, y2, c)
            return
        r = radius
        f, ddx, ddy, xx, yy = 1 - r, 1, -2 * r, 0, r
        while xx < yy:
            if f >= 0:
                yy -= 1
                ddy += 2
                f += ddy
            xx += 1
            ddx += 2
            f += ddx
            if fill >= 0:
                self.rect(x2 + xx - r - 1, y2 + yy - r, x1 - xx + r + 1, y2 + yy - r, fill)
                self.rect(x2 + yy - r - 1, y2 + xx - r, x1 - yy + r + 1, y2 + xx - r, fill)
                self.rect(x2 + xx - r - 1, y1 - yy + r, x1 - xx + r + 1, y1 - yy + r, fill)
                self.rect(x2 + yy - r - 1, y1 - xx + r, x1 - yy + r + 1, y1 - xx + r, fill)
            else:
                for px, py in ((x2 + xx - r, y2 + yy - r), (x2 + yy - r, y2 + xx - r),
                               (x1 - xx + r, y2 + yy - r), (x1 - yy + r, y2 + xx - r),
                               (x2 + xx - r, y1 - yy + r), (x2 + yy - r, y1 - xx + r),
                               (x1 - xx + r, y1 - yy + r), (x1 - yy + r, y1 - xx + r)):
                    self.pixel(px, py, c)
        if fill >= 0:
            self.rect(x1 + 1, y1 + r, x2 - 1, y2 - r, fill)
            self._drawrbox(x1, y1, x2, y2, radius, c, -1)
        else:
            self.rect(x1 + r - 1, y1, x2 - r + 1, y1, c)
            self.rect(x1 + r - 1, y2, x2 - r + 1, y2, c)
            self.rect(x1, y1 + r, x1, y2 - r, c)
            self.rect(x2, y1 + r, x2, y2 - r, c)

    # -- TRIANGLE -----------------------------------------------------------
    def triangle(self, x0, y0, x1, y1, x2, y2, c=0xFFFFFF, f=-1):
        if x0 * (y1 - y2) + x1 * (y2 - y0) + x2 * (y0 - y1) == 0:
            pts = sorted([(y0, x0), (y1, x1), (y2, x2)], key=lambda p: p[0])
            # the firmware's sorting network; a stable sort by y gives the
            # same extremes for the line drawn
            (y0, x0), _, (y2, x2) = self._sortnet((x0, y0), (x1, y1), (x2, y2))
            self.line(x0, y0, x2, y2, 1, c)
            return
        if f == -1:
            self.line(x0, y0, x1, y1, 1, c)
            self.line(x1, y1, x2, y2, 1, c)
            self.line(x2, y2, x0, y0, 1, c)
            return
        (a0, b0), (a1, b1), (a2, b2) = [(p[1], p[0]) for p in
                                        self._sortnet((x0, y0), (x1, y1), (x2, y2))]
        ymin = max(b0, 0)
        ymax = min(b2, self.h - 1)
        if not (ymin >= self.h or ymax < 0):
            rng = ymax - ymin + 1
            xmin = [32767] * rng
            xmax = [-32768] * rng
            self._calcline(a0, b0, a1, b1, xmin, xmax, ymin)
            self._calcline(a1, b1, a2, b2, xmin, xmax, ymin)
            self._calcline(a2, b2, a0, b0, xmin, xmax, ymin)
            for y in range(ymin, ymax + 1):
                i = y - ymin
                if xmax[i] >= xmin[i]:
                    self.rect(xmin[i], y, xmax[i], y, f)
        self.line(x0, y0, x1, y1, 1, c)
        self.line(x1, y1, x2, y2, 1, c)
        self.line(x2, y2, x0, y0, 1, c)

    @staticmethod
    def _sortnet(p0, p1, p2):
        """The sorting network by y; returns [(y, x)] in order."""
        (x0, y0), (x1, y1), (x2, y2) = p0, p1, p2
        if y0 > y2:
            x0, y0, x2, y2 = x2, y2, x0, y0
        if y0 > y1:
            x0, y0, x1, y1 = x1, y1, x0, y0
        if y1 > y2:
            x1, y1, x2, y2 = x2, y2, x1, y1
        return [(y0, x0), (y1, x1), (y2, x2)]

    def _calcline(self, x1, y1, x2, y2, xmin, xmax, yoff):
        H = self.h

        def upd(x, y):
            i = y - yoff
            if 0 <= i < len(xmin):
                xmin[i] = min(xmin[i], x)
                xmax[i] = max(xmax[i], x)

        if y1 == y2:
            if y1 < 0 or y1 >= H:
                return
            upd(min(x1, x2), y1)
            upd(max(x1, x2), y1)
            return
        if x1 == x2:
            if y2 < y1:
                y1, y2 = y2, y1
            cl = lambda v: 0 if v < 0 else (H - 1 if v >= H else v)
            for y in range(cl(y1), cl(y2) + 1):
                upd(x1, y)
            return
        if y1 > y2:
            x1, y1, x2, y2 = x2, y2, x1, y1
        ax, ay = abs(x1 - x2), abs(y1 - y2)
        ox = 1 if x2 < x1 else -1
        oy = 1 if y2 < y1 else -1
        x, y = x2, y2
        if 0 <= y < H:
            upd(x, y)
        if ax > ay:
            err = ax >> 1
            while x != x1:
                err -= ay
                if err < 0:
                    y += oy
                    err += ax
                x += ox
                if 0 <= y < H:
                    upd(x, y)
        else:
            err = ay >> 1
            while y != y1:
                err -= ax
                if err < 0:
                    x += ox
                    err += ay
                y += oy
                if 0 <= y < H:
                    upd(x, y)

    # -- DrawLine(..., 1, c) as called by shapes --------------------------
    # (self.line already is DrawLine)

    # -- ARC --------------------------------------------------------------
    def arc(self, x, y, r1, r2, a1, a2, c):
        """r2 None: the firmware's default (r2 = r1, r1 = r1 - 1)."""
        if r2 is None:
            r2, r1 = r1, r1 - 1
        a1 = int(a1) % 360 if int(a1) >= 0 else -((-int(a1)) % 360)
        a2 = int(a2) % 360 if int(a2) >= 0 else -((-int(a2)) % 360)
        a1 = a1 + 360 if a1 < 0 else a1
        a2 = a2 + 360 if a2 < 0 else a2
        if a2 < a1:
            a2 += 360

        def inarc(px, py):
            dx, dy = px - x, py - y
            if dx == 0 and dy == 0:
                return True
            ang = f32(f32(math.atan2(f32(dx), f32(-dy))) * f32(57.29577951))
            if ang < 0:
                ang = f32(ang + 360.0)
            d = int(ang)
            s, e = a1, a2
            if e < s:
                e += 360
            if d < s:
                d += 360
            return s <= d <= e

        for sy in range(y - r2, y + r2 + 1):
            dy = sy - y
            dy2 = dy * dy
            dxo = int(f32(math.sqrt(f32(r2 * r2 - dy2))))
            dxi = int(f32(math.sqrt(f32(r1 * r1 - dy2)))) if r1 * r1 > dy2 else 0
            for xs, xe in ((x - dxo, x - dxi), (x + dxi, x + dxo)):
                start = -1
                end = -1
                for sx in range(xs, xe + 1):
                    if inarc(sx, sy):
                        if start == -1:
                            start = sx
                        end = sx
                    elif start != -1:
                        self.rect(start, sy, end, sy, c)
                        start = -1
                if start != -1:
                    self.rect(start, sy, end, sy, c)

    # -- POLYGON ----------------------------------------------------------
    def polygon(self, xs, ys, c, f=None, count=None):
        n = count or len(xs)
        if f is None:
            for i in range(n - 1):
                self.line(int(xs[i]), int(ys[i]), int(xs[i + 1]), int(ys[i + 1]), 1, c)
            self.line(int(xs[n - 1]), int(ys[n - 1]), int(xs[0]), int(ys[0]), 1, c)
            return
        px = [f32(v) for v in xs[:n]]
        py = [f32(v) for v in ys[:n]]
        ymax, ymin = 0, 1000000
        for v in py:
            if v > ymax:
                ymax = int(v)
            if v < ymin:
                ymin = int(v)
        if py[-1] != py[0] or px[-1] != px[0]:
            px.append(px[0])
            py.append(py[0])
        nv = len(px)
        T = lambda v: int(v)  # C float -> int
        if nv > 5:
            for y in range(ymin, ymax):
                yf = f32(y)
                nodes = []
                for i in range(nv):
                    j = (i + 1) % nv
                    x0, y0, x1, y1 = px[i], py[i], px[j], py[j]
                    dy = f32(y1 - y0)
                    dx = f32(x1 - x0)
                    if dy == 0:
                        continue
                    if (y0 < yf and y1 >= yf) or (y1 < yf and y0 >= yf):
                        nodes.append(f32(x0 + f32(f32(f32(yf - y0) * dx) / dy)))
                nodes.sort()
                for i in range(0, len(nodes) - 1, 2):
                    a = T(f32(nodes[i] + 1.0))
                    b = T(nodes[i + 1])
                    if a <= b:
                        self.rect(a, y, b, y, f)
            for i in range(nv):
                j = (i + 1) % nv
                self.line(T(f32(px[i] + 0.5)), T(f32(py[i] + 0.5)),
                          T(f32(px[j] + 0.5)), T(f32(py[j] + 0.5)), 1, c)
        elif nv == 5:
            q = [(T(px[i]), T(py[i])) for i in range(5)]
            self.triangle(*q[0], *q[1], *q[2], f, f)
            self.triangle(*q[0], *q[2], *q[3], f, f)
            if f != c:
                for i in range(4):
                    self.line(*q[i], *q[i + 1], 1, c)
        else:
            self.triangle(T(px[0]), T(py[0]), T(px[1]), T(py[1]), T(px[2]), T(py[2]), c, f)
