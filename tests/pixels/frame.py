#!/usr/bin/env python3
"""FRAME against an independent model of docs/FRAME_User_Manual.md.

Each scenario is a list of FRAME operations. The model below applies them
as the manual describes (grid division with the remainder to the first
columns, panels numbered row by row, PRINT's clip / WRAP / scroll, overlays
composited by z-order, vbuf viewports, the 16-bit cell layout, the ANSI
table) plus the firmware's documented serial protocol (VT100 positioning,
hide the cursor before the first changed cell, colour codes only when they
change). The scenario runs through `raymite --headless`; its stdout (the
serial console) must equal the model's byte stream, FRAME() queries the
model's values, and the screenshot the model's cells drawn with font 1's
bitmaps (read from src/gfx/font_data.c: data, not the code under test) in
the RGB121 palette. Run: frame.py RAYMITE  (exit 1 with a report).
"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from run_pixels import decode_png_rgb  # noqa: E402

PALETTE = [0x000000, 0x0000FF, 0x004000, 0x0040FF, 0x008000, 0x0080FF,
           0x00FF00, 0x00FFFF, 0xFF0000, 0xFF00FF, 0xFF4000, 0xFF40FF,
           0xFF8000, 0xFF80FF, 0xFFFF00, 0xFFFFFF]
ANSI = [30, 34, 32, 36, 32, 94, 92, 96, 31, 35, 33, 95, 93, 95, 93, 97]
W, H = 80, 40          # 640 x 480 in font 1 (8 x 12)
FW, FH = 8, 12
GLYPH = None          # font 1's glyph of a code (main() reads it)
WHITE = 15

# the manual's box-drawing table
S = dict(tl=218, tr=191, bl=192, br=217, h=196, v=179, x=197, td=194, tu=193,
         lt=195, rt=180)
D = dict(tl=201, tr=187, bl=200, br=188, h=205, v=186, x=206, td=203, tu=202,
         lt=204, rt=185)
SV_DH_R, SV_DH_L, DV_SH_R, DV_SH_L = 198, 181, 199, 182


def cell(ch, fc, bc):
    return ch | fc << 8 | bc << 12


class Panel:
    def __init__(self, x1, y1, x2, y2, fc, ov=None):
        self.x1, self.y1, self.x2, self.y2 = x1, y1, x2, y2
        self.cx = self.cy = 0
        self.fc, self.bc = fc, 0
        self.ov = ov          # the overlay's cell grid, or None (main)
        self.vb = None        # vbuf rows
        self.vw = self.vh = self.sx = self.sy = 0


class Overlay:
    def __init__(self, pid, w, h):
        self.id, self.w, self.h = pid, w, h
        self.cells = [[0] * w for _ in range(h)]
        self.x = self.y = 0
        self.visible, self.z = False, 0


class Model:
    def __init__(self):
        self.main = [[0] * W for _ in range(H)]
        self.shadow = [[None] * W for _ in range(H)]
        self.panels = {}
        self.npanels = 0
        self.ovs = []
        self.z = 0
        self.fg = WHITE          # COLOUR's foreground (white at boot)
        self.bg = 0
        self.cursor = False
        self.last = 0
        self.out = "\033[8;%d;%dt\0337\033[2J\033[H" % (H, W + 1)
        self.con = (0, 0)        # the screen console's cursor cell
        self.inv = None          # the inverted cursor cell on screen
        # the screen (MODE 3: 640 x 480, 16 colours), painted cell by cell
        # as the cells are sent: a glyph of font 1, or for a code outside
        # the font the firmware's blank, a rectangle one pixel wider and
        # taller than the cell in the background colour
        self.px = [[0] * (W * FW) for _ in range(H * FH)]
        self.keys, self.var, self.result = "", None, None

    def paint(self, x, y, c, swap=False):
        f, b = c >> 8 & 15, c >> 12 & 15
        if swap:
            if f == b:
                f = 0 if b == 15 else 15
            f, b = b, f
        g = GLYPH(c & 255 or 32)
        x0, y0 = x * FW, y * FH
        if g is None:
            for yy in range(y0, min(y0 + FH + 1, H * FH)):
                for xx in range(x0, min(x0 + FW + 1, W * FW)):
                    self.px[yy][xx] = PALETTE[b]
            return
        for r in range(FH):
            for k in range(FW):
                self.px[y0 + r][x0 + k] = PALETTE[f if g[r][k] else b]

    # -- where a panel writes ------------------------------------------------
    def grid(self, p):
        return p.ov.cells if p.ov else self.main

    def area(self, p):
        """(rows, x0, y0, w, h) PRINT writes into"""
        if p.vb is not None:
            return p.vb, 0, 0, p.vw, p.vh
        return self.grid(p), p.x1, p.y1, p.x2 - p.x1 + 1, p.y2 - p.y1 + 1

    def put(self, x, y, c):
        if 0 <= x < W and 0 <= y < H:
            self.main[y][x] = c

    # -- commands --------------------------------------------------------------
    def box(self, x, y, w, h, cols=1, rows=1, fc=None, dbl=False):
        fc = self.fg if fc is None else fc
        t = D if dbl else S

        def lines(span, n):
            inner, extra = divmod(span - n, n)
            pos = [0]
            for i in range(n):
                pos.append(pos[-1] + inner + (1 if i < extra else 0) + 1)
            return pos
        cp, rp = lines(w, cols), lines(h, rows)
        for r, yy in enumerate(rp):
            for c, xx in enumerate(cp):
                top, bot = r == 0, r == rows
                left, right = c == 0, c == cols
                key = ("tl" if left else "tr" if right else "td") if top else \
                      ("bl" if left else "br" if right else "tu") if bot else \
                      ("lt" if left else "rt" if right else "x")
                self.put(x + xx, y + yy, cell(t[key], fc, 0))
            for xx in range(w + 1):
                if xx not in cp:
                    self.put(x + xx, y + yy, cell(t["h"], fc, 0))
        for r in range(rows):
            for yy in range(rp[r] + 1, rp[r + 1]):
                for xx in cp:
                    self.put(x + xx, y + yy, cell(t["v"], fc, 0))
        for r in range(rows):
            for c in range(cols):
                self.npanels += 1
                self.panels[self.npanels] = Panel(
                    x + cp[c] + 1, y + rp[r] + 1, x + cp[c + 1] - 1,
                    y + rp[r + 1] - 1, self.fg)

    def panel(self, pid, x, y, w, h):
        self.panels[pid] = Panel(x, y, x + w - 1, y + h - 1, self.fg)
        self.npanels = max(self.npanels, pid)

    def overlay(self, pid, w, h, fc=None, dbl=False):
        fc = self.fg if fc is None else fc
        t = D if dbl else S
        o = Overlay(pid, w, h)
        for yy in range(h):
            for xx in range(w):
                edge_x, edge_y = xx in (0, w - 1), yy in (0, h - 1)
                if edge_x and edge_y:
                    k = ("tl" if xx == 0 else "tr") if yy == 0 else \
                        ("bl" if xx == 0 else "br")
                    o.cells[yy][xx] = cell(t[k], fc, 0)
                elif edge_y:
                    o.cells[yy][xx] = cell(t["h"], fc, 0)
                elif edge_x:
                    o.cells[yy][xx] = cell(t["v"], fc, 0)
                else:
                    o.cells[yy][xx] = ord(" ")   # opaque, colours 0
        self.ovs.append(o)
        self.panels[pid] = Panel(1, 1, w - 2, h - 2, self.fg, o)
        self.npanels = max(self.npanels, pid)

    def ov_of(self, pid):
        return next((o for o in self.ovs if o.id == pid), None)

    def show(self, pid, x, y):
        o = self.ov_of(pid)
        o.x, o.y, o.visible = x, y, True
        self.z += 1
        o.z = self.z
        self.last = pid

    def hide(self, pid):
        self.ov_of(pid).visible = False
        if self.last == pid:
            self.last = 0
            if self.inv:
                # the cursor's cell put back, the console colours re-sent
                self.out += "\033[%dm\033[%dm" % (ANSI[self.fg], ANSI[self.bg] + 10)
            self.restore()

    def restore(self):
        """the cursor's cell redrawn: the console cursor ends after it"""
        if self.inv:
            x, y = self.inv
            self.paint(x, y, self.shadow[y][x])
            self.con = (x + 1, y)
            self.inv = None

    def destroy(self, pid):
        o = self.ov_of(pid)
        self.ovs.remove(o)
        del self.panels[pid]

    def colour(self, pid, fc, bc=0):
        p = self.panels[pid]
        p.fc, p.bc = fc, bc

    def scroll_up(self, p, rows, x0, y0, w, h, fill):
        for yy in range(1, h):
            rows[y0 + yy - 1][x0:x0 + w] = rows[y0 + yy][x0:x0 + w]
        rows[y0 + h - 1][x0:x0 + w] = [fill] * w
        p.cy = h - 1

    def print_(self, pid, text, fc=None, wrap=False):
        p = self.panels[pid]
        self.last = pid
        fc = p.fc if fc is None else fc
        rows, x0, y0, w, h = self.area(p)
        fill = cell(32, fc, p.bc)
        for ch in text:
            if p.cy >= h:
                if not wrap:
                    break           # the bottom: the rest is discarded
                self.scroll_up(p, rows, x0, y0, w, h, fill)
                p.cx = 0
            if ch == "\n":
                p.cx, p.cy = 0, p.cy + 1
                continue
            if ch == "\r":
                p.cx = 0
                continue
            if p.cx >= w:
                if not wrap:
                    continue        # clipped at the right edge
                p.cx, p.cy = 0, p.cy + 1
                if p.cy >= h:
                    self.scroll_up(p, rows, x0, y0, w, h, fill)
            rows[y0 + p.cy][x0 + p.cx] = cell(ord(ch), fc, p.bc)
            p.cx += 1

    def cls(self, pid=None):
        if pid is None:
            self.main = [[0] * W for _ in range(H)]
            for p in self.panels.values():
                p.cx = p.cy = 0
                if p.vb is not None:
                    p.vb = [[cell(32, p.fc, p.bc)] * p.vw for _ in range(p.vh)]
            return
        p = self.panels[pid]
        fill = cell(32, p.fc, p.bc)
        if p.vb is not None:
            p.vb = [[fill] * p.vw for _ in range(p.vh)]
        else:
            g = self.grid(p)
            for yy in range(p.y1, p.y2 + 1):
                for xx in range(p.x1, p.x2 + 1):
                    g[yy][xx] = fill
        p.cx = p.cy = 0

    def clear(self):
        self.main = [[0] * W for _ in range(H)]
        self.panels, self.npanels, self.ovs, self.z = {}, 0, [], 0

    def text(self, x, y, s, fc=None, bc=0):
        fc = self.fg if fc is None else fc
        for ch in s:
            if x == W:
                x, y = 0, y + 1
            if y == H:
                return
            self.put(x, y, cell(ord(ch), fc, bc))
            x += 1

    def title(self, pid, s, fc=None):
        p = self.panels[pid]
        fc = p.fc if fc is None else fc
        g = self.grid(p)
        pw = p.x2 - p.x1 + 1
        s = s[:pw - 2]
        start = (pw - len(s)) // 2
        by = p.y1 - 1
        dbl = g[by][p.x1 - 1] & 255 == D["tl"]
        if p.x1 + start - 1 >= p.x1:
            g[by][p.x1 + start - 1] = cell(SV_DH_L if dbl else S["rt"], fc, p.bc)
        for i, ch in enumerate(s):
            g[by][p.x1 + start + i] = cell(ord(ch), fc, p.bc)
        if p.x1 + start + len(s) <= p.x2:
            g[by][p.x1 + start + len(s)] = cell(SV_DH_R if dbl else S["lt"], fc, p.bc)

    def hline(self, pid, row, fc=None, dbl=False):
        p = self.panels[pid]
        fc = self.fg if fc is None else fc
        g = self.grid(p)
        bd = g[p.y1 - 1][p.x1 - 1] & 255 == D["tl"]
        if bd:
            left, right = (D["lt"], D["rt"]) if dbl else (DV_SH_R, DV_SH_L)
        else:
            left, right = (SV_DH_R, SV_DH_L) if dbl else (S["lt"], S["rt"])
        y = p.y1 + row
        g[y][p.x1 - 1] = cell(left, fc, p.bc)
        g[y][p.x2 + 1] = cell(right, fc, p.bc)
        for xx in range(p.x1, p.x2 + 1):
            g[y][xx] = cell((D if dbl else S)["h"], fc, p.bc)

    def cursor_pos(self, pid, x, y):
        p = self.panels[pid]
        p.cx, p.cy = x, y

    def vbuf(self, pid, vw, vh):
        p = self.panels[pid]
        p.vw, p.vh, p.sx, p.sy = vw, vh, 0, 0
        p.vb = [[cell(32, p.fc, p.bc)] * vw for _ in range(vh)]
        p.cx = p.cy = 0

    def scroll(self, pid, sx, sy):
        p = self.panels[pid]
        p.sx, p.sy = sx, sy

    # -- FRAME WRITE ----------------------------------------------------------------
    def screen_cell(self, x, y):
        c, best = self.main[y][x], -1
        for o in self.ovs:
            if o.visible and o.x <= x < o.x + o.w and o.y <= y < o.y + o.h \
                    and o.z > best:
                best, c = o.z, o.cells[y - o.y][x - o.x]
        return c

    def screen_pos(self, pid):
        p = self.panels[pid]
        x = p.x1 + p.cx - (p.sx if p.vb is not None else 0)
        y = p.y1 + p.cy - (p.sy if p.vb is not None else 0)
        o = self.ov_of(pid)
        if o and o.visible:
            x, y = x + o.x, y + o.y
        return x, y, o

    def write(self):
        sx, sy = self.con
        self.restore()
        changed = self.render()
        s = ""
        cur = None
        if self.cursor and self.last in self.panels:
            x, y, o = self.screen_pos(self.last)
            if o and o.visible:
                hidden = any(q is not o and q.visible and q.z > o.z and
                             q.x <= x < q.x + q.w and q.y <= y < q.y + q.h
                             for q in self.ovs)
                if hidden:
                    s += "\033[?25l"
                else:
                    s += "\033[%d;%dH\033[?25h" % (y + 1, x + 1)
                    cur = (x, y)
            elif not o:
                s += "\033[%d;%dH\033[?25h" % (y + 1, x + 1)
                cur = (x, y)
        elif changed:
            s += "\033[%d;%dH" % (sy + 1, sx + 1)
            self.con = (sx, sy)
            if self.cursor:
                s += "\033[?25h"
        if cur:
            self.invert(*cur)
        s += "\033[%dm\033[%dm" % (ANSI[self.fg], ANSI[self.bg] + 10)
        self.out += s

    def invert(self, x, y):
        self.inv = (x, y)
        self.paint(x, y, self.shadow[y][x] or 32, True)
        self.con = (x + 1, y)

    # -- FRAME INPUT ---------------------------------------------------------------
    def input_show(self, p):
        self.restore()
        changed = self.render()
        x, y, _ = self.screen_pos(p)
        self.out += "\033[%d;%dH" % (y + 1, x + 1)
        self.con = (x, y)
        if changed:
            self.out += "\033[?25h"
        if self.cursor:
            self.invert(x, y)

    def input(self, pid, prompt, fc, keys):
        """the manual's FRAME INPUT: the prompt, then each key echoed
        (backspace deletes, wraps at the edge, scrolls at the bottom); the
        frame rendered before every key; the text typed is returned"""
        p = self.panels[pid]
        fc = p.fc if fc is None else fc
        rows, x0, y0, w, h = self.area(p)
        fill = cell(32, fc, p.bc)
        for ch in prompt or "":
            if ch == "\n":
                p.cx, p.cy = 0, p.cy + 1
                continue
            if ch == "\r":
                p.cx = 0
                continue
            if p.cx >= w:
                p.cx, p.cy = 0, p.cy + 1
            if p.cy >= h:
                self.scroll_up(p, rows, x0, y0, w, h, fill)
                p.cx = 0
            rows[y0 + p.cy][x0 + p.cx] = cell(ord(ch), fc, p.bc)
            p.cx += 1
        typed = ""
        for k in keys:
            self.input_show(pid)
            self.restore()
            if self.cursor:
                self.out += "\033[?25l"
            if k in "\r\n":
                break
            if k in "\b\x7f":
                if typed:
                    typed = typed[:-1]
                    if p.cx > 0:
                        p.cx -= 1
                    elif p.cy > 0:
                        p.cy, p.cx = p.cy - 1, w - 1
                    if p.cy < h:
                        rows[y0 + p.cy][x0 + p.cx] = cell(32, fc, p.bc)
                continue
            if not " " <= k <= "~" or len(typed) >= 255:
                continue
            if p.cy >= h:
                self.scroll_up(p, rows, x0, y0, w, h, fill)
                p.cx = 0
            typed += k
            rows[y0 + p.cy][x0 + p.cx] = cell(ord(k), fc, p.bc)
            p.cx += 1
            if p.cx >= w:
                p.cx, p.cy = 0, p.cy + 1
        p.cx, p.cy = 0, p.cy + 1
        self.input_show(pid)
        return typed

    def render(self):
        for p in self.panels.values():
            if p.vb is not None:
                g = self.grid(p)
                for yy in range(p.y2 - p.y1 + 1):
                    for xx in range(p.x2 - p.x1 + 1):
                        g[p.y1 + yy][p.x1 + xx] = p.vb[p.sy + yy][p.sx + xx]
        s, nxt, fcode, bcode, changed = "", None, None, None, False
        for y in range(H):
            for x in range(W):
                c = self.screen_cell(x, y)
                if c == self.shadow[y][x]:
                    continue
                self.shadow[y][x] = c
                if not changed:
                    s += "\033[?25l"
                    changed = True
                if nxt != (x, y):
                    s += "\033[%d;%dH" % (y + 1, x + 1)
                nxt = (x + 1, y)
                f, b = c >> 8 & 15, c >> 12 & 15
                if f != fcode:
                    s += "\033[%dm" % ANSI[f]
                    fcode = f
                if b != bcode:
                    s += "\033[%dm" % (ANSI[b] + 10)
                    bcode = b
                s += chr((c & 255) or 32)
                self.paint(x, y, c)
                self.con = (x + 1, y)
        if changed:
            # the foreground goes back to COLOUR's, the background stays
            # the last cell's (the firmware's SColour left it there)
            self.bg = bcode
            s += "\033[%dm\033[%dm" % (ANSI[self.fg], ANSI[self.bg] + 10)
        self.out += s
        return changed


# ---- BASIC text of an operation -------------------------------------------------
def basic_str(s):
    parts, run = [], ""
    for ch in s:
        if ch in "\n\r":
            if run:
                parts.append('"%s"' % run)
                run = ""
            parts.append("CHR$(%d)" % ord(ch))
        else:
            run += ch
    if run or not parts:
        parts.append('"%s"' % run)
    return " + ".join(parts)


def arg(v):
    if v is None:
        return ""
    if isinstance(v, str):
        return basic_str(v)
    if isinstance(v, bool):
        return "DOUBLE" if v else ""
    return str(v)


def col(i):
    """a palette index as the program writes it: its RGB888 value"""
    return None if i is None else "&H%06X" % PALETTE[i]


def run_ops(m, ops, lines):
    for op in ops:
        name, a = op[0], list(op[1:])
        if name == "box":
            x, y, w, h, cols, rows, fc, dbl = a + [1, 1, None, False][len(a) - 4:]
            m.box(x, y, w, h, cols, rows, fc, dbl)
            lines.append("FRAME BOX %d, %d, %d, %d, %d, %d%s%s" % (
                x, y, w, h, cols, rows,
                ", " + col(fc) if fc is not None or dbl else "",
                ", DOUBLE" if dbl else ""))
        elif name == "print":
            pid, text = a[0], a[1]
            fc = a[2] if len(a) > 2 else None
            wrap = a[3] if len(a) > 3 else False
            m.print_(pid, text, fc, wrap)
            tail = ""
            if fc is not None or wrap:
                tail = ", " + (col(fc) or "")
            if wrap:
                tail += ", WRAP"
            lines.append("FRAME PRINT %d, %s%s" % (pid, basic_str(text), tail))
        elif name == "colour":
            m.colour(*a)
            lines.append("FRAME COLOUR %d, %s, %s" % (a[0], col(a[1]), col(a[2])))
        elif name == "cls":
            m.cls(*a)
            lines.append("FRAME CLS" + (" %d" % a[0] if a else ""))
        elif name == "clear":
            m.clear()
            lines.append("FRAME CLEAR")
        elif name == "write":
            m.write()
            lines.append("FRAME WRITE")
        elif name == "panel":
            m.panel(*a)
            lines.append("FRAME PANEL %d, %d, %d, %d, %d" % tuple(a))
        elif name == "overlay":
            pid, w, h = a[:3]
            fc = a[3] if len(a) > 3 else None
            dbl = a[4] if len(a) > 4 else False
            m.overlay(pid, w, h, fc, dbl)
            lines.append("FRAME OVERLAY %d, %d, %d%s%s" % (
                pid, w, h, ", " + col(fc) if fc is not None else "",
                ", DOUBLE" if dbl else ""))
        elif name == "show":
            m.show(*a)
            lines.append("FRAME SHOW %d, %d, %d" % tuple(a))
        elif name == "hide":
            m.hide(*a)
            lines.append("FRAME HIDE %d" % a[0])
        elif name == "destroy":
            m.destroy(*a)
            lines.append("FRAME DESTROY %d" % a[0])
        elif name == "text":
            x, y, s = a[:3]
            fc = a[3] if len(a) > 3 else None
            bc = a[4] if len(a) > 4 else None
            m.text(x, y, s, fc, 0 if bc is None else bc)
            lines.append("FRAME %d, %d, %s%s%s" % (
                x, y, basic_str(s), ", " + col(fc) if fc is not None else "",
                ", " + col(bc) if bc is not None else ""))
        elif name == "title":
            m.title(*a)
            lines.append("FRAME TITLE %d, %s%s" % (
                a[0], basic_str(a[1]), ", " + col(a[2]) if len(a) > 2 else ""))
        elif name == "hline":
            pid, row = a[:2]
            fc = a[2] if len(a) > 2 else None
            dbl = a[3] if len(a) > 3 else False
            m.hline(pid, row, fc, dbl)
            lines.append("FRAME HLINE %d, %d%s%s" % (
                pid, row, ", " + col(fc) if fc is not None else "",
                ", DOUBLE" if dbl else ""))
        elif name == "cursor":
            if a[0] == "ON":
                m.cursor = True
                lines.append("FRAME CURSOR ON")
            else:
                m.cursor_pos(*a)
                lines.append("FRAME CURSOR %d, %d, %d" % tuple(a))
        elif name == "input":
            pid, var, prompt, fc, keys = a
            m.keys += keys
            typed = m.input(pid, prompt, fc, keys)
            if var.endswith("%"):
                mt = re.match(r"\s*[-+]?\d+", typed)
                m.result = str(int(mt.group(0)) if mt else 0)
            else:
                m.result = typed
            lines.append("FRAME INPUT %d, %s%s%s" % (
                pid, var, ", " + basic_str(prompt) if prompt is not None else "",
                ", " + col(fc) if fc is not None else ""))
            m.var = var
        elif name == "vbuf":
            m.vbuf(*a)
            lines.append("FRAME VBUF %d, %d, %d" % tuple(a))
        elif name == "scroll":
            m.scroll(*a)
            lines.append("FRAME SCROLL %d, %d, %d" % tuple(a))
        else:
            raise ValueError(name)


RED, GREEN, BLUE, YELLOW, CYAN = 8, 6, 1, 14, 7
SCENARIOS = {
    "grid_2x2_text": [
        ("box", 0, 0, 60, 20, 2, 2),
        ("print", 1, "Panel 1 (TL)"), ("print", 2, "Panel 2 (TR)"),
        ("print", 3, "Panel 3 (BL)", RED), ("print", 4, "Panel 4 (BR)"),
        ("write",)],
    "grid_uneven_double": [
        ("box", 3, 2, 47, 17, 3, 3, YELLOW, True),
        ("print", 5, "centre"), ("title", 2, "T2", CYAN), ("write",)],
    "clip_wrap_scroll": [
        ("box", 2, 1, 20, 5),
        ("print", 1, "ABCDEFGHIJKLMNOPQRSTUVWXYZ abcdefghijklmnopqrstuvwxyz 0123456789 THE END", None, True),
        ("box", 30, 1, 12, 4),
        ("print", 2, "This is far too long\nRow 2\nRow 3\nRow 4"),
        ("write",),
        ("print", 1, "\nmore", GREEN, True), ("write",)],
    "colours_cls": [
        ("box", 0, 0, 40, 10),
        ("colour", 1, 15, 1), ("cls", 1), ("print", 1, " Normal item 1\n"),
        ("colour", 1, 0, 14), ("print", 1, " >> Selected <<  "),
        ("colour", 1, 15, 1), ("print", 1, "\n Normal item 3"),
        ("write",), ("cls", 1), ("print", 1, "after"), ("write",)],
    "overlays": [
        ("box", 0, 0, 78, 24), ("print", 1, "Background panel " * 8, None, True),
        ("overlay", 20, 22, 6, YELLOW), ("print", 20, "Overlay A (ID 20)\nFirst shown"),
        ("overlay", 21, 22, 6, CYAN, True), ("print", 21, "Overlay B (ID 21)\nLast shown=on top"),
        ("show", 20, 5, 5), ("show", 21, 15, 7), ("write",),
        ("show", 20, 5, 5), ("write",),
        ("hide", 20), ("write",), ("destroy", 21), ("write",)],
    "overlay_title_colour": [
        ("box", 0, 0, 60, 20), ("print", 1, "Main content visible around overlay"),
        ("overlay", 11, 30, 8, 15), ("colour", 11, 15, 8), ("cls", 11),
        ("title", 11, "Alert!", 15), ("print", 11, "Red background overlay"),
        ("print", 11, "\nwith coloured bg"), ("show", 11, 12, 5), ("write",)],
    "hline_text_panel": [
        ("box", 0, 0, 40, 12), ("print", 1, "Header text"), ("hline", 1, 1),
        ("cursor", 1, 0, 2), ("print", 1, "Body below divider"),
        ("box", 42, 0, 30, 12, 1, 1, 15, True), ("hline", 2, 3, 15, True),
        ("hline", 2, 6, 15),
        ("text", 0, 20, "+--------+", YELLOW), ("text", 0, 21, "|        |", YELLOW),
        ("text", 0, 22, "+--------+", YELLOW), ("panel", 3, 1, 21, 8, 1),
        ("print", 3, "Manual!", CYAN),
        ("text", 75, 30, "wraps at the right edge", GREEN, BLUE),
        ("write",)],
    "cursor_on": [
        ("box", 0, 0, 40, 10), ("print", 1, "Cursor test"),
        ("cursor", 1, 5, 2), ("print", 1, "HERE"), ("cursor", "ON"), ("write",),
        ("overlay", 30, 19, 5), ("print", 30, "Moving"), ("show", 30, 3, 1),
        ("write",), ("hide", 30), ("write",)],
    "input_string": [
        ("box", 0, 0, 40, 10), ("colour", 1, 15, 1), ("cls", 1),
        ("print", 1, "FRAME INPUT Test", YELLOW), ("print", 1, "\n"), ("write",),
        ("input", 1, "n$", "Enter your name: ", CYAN, "Bobx\b\bby\x01\r")],
    "input_number_wrap_scroll": [
        ("box", 2, 2, 14, 5), ("print", 1, "1\n2\n3"), ("cursor", "ON"),
        ("write",), ("input", 1, "v%", "Number: ", None, "1234567890123\b\b99\n")],
    "input_overlay_cursor": [
        ("box", 0, 0, 60, 20), ("print", 1, "Background content here..."),
        ("overlay", 15, 40, 6, 15), ("colour", 15, 15, 8), ("cls", 15),
        ("title", 15, "Dialog", 15), ("show", 15, 10, 5), ("cursor", "ON"),
        ("write",), ("input", 15, "r$", "Response: ", YELLOW, "yes\r")],
    "vbuf_scroll": [
        ("box", 1, 1, 30, 10), ("vbuf", 1, 60, 30),
        ] + [("print", 1, "Line %d: %s\n" % (i, chr(65 + i % 26) * 40)) for i in range(30)] + [
        ("write",), ("scroll", 1, 0, 10), ("write",), ("scroll", 1, 15, 10),
        ("write",), ("cls", 1), ("scroll", 1, 0, 0), ("write",)],
}


def font1():
    src = open(os.path.join(HERE, "..", "..", "src", "gfx", "font_data.c")).read()
    body = re.search(r"font1_data\[\d+\] = \{(.*?)\};", src, re.S).group(1)
    data = [int(v, 16) for v in re.findall(r"0x[0-9A-Fa-f]+", body)]
    w, h, first, count = data[:4]
    bits = data[4:]

    def glyph(c):
        if not first <= c < first + count:
            return None
        k = (c - first) * w * h
        return [[bits[(k + r * w + x) // 8] >> (7 - (k + r * w + x) % 8) & 1
                 for x in range(w)] for r in range(h)]
    return glyph


def main():
    raymite = sys.argv[1]
    global GLYPH
    GLYPH = font1()
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, ops in SCENARIOS.items():
            m = Model()
            lines = ["MODE 3", "FRAME CREATE"]
            run_ops(m, ops, lines)
            # queries of the model's state, printed after a marker
            q = []
            for pid in sorted(m.panels):
                p = m.panels[pid]
                q.append(("PW", pid, p.x2 - p.x1 + 1))
                q.append(("PH", pid, p.y2 - p.y1 + 1))
                q.append(("PX", pid, p.cx))
                q.append(("PY", pid, p.cy))
                q.append(("FC", pid, p.fc))
                q.append(("BC", pid, p.bc))
                q.append(("VW", pid, p.vw if p.vb is not None else 0))
            prog = "\n".join(lines) + "\nOPTION CONSOLE SERIAL\n"
            if m.var:
                prog += "PRINT \"[\" + STR$(%s) + \"]\"\n" % m.var if m.var.endswith("%") \
                    else "PRINT \"[\" + %s + \"]\"\n" % m.var
            prog += "PRINT \"@@\";FRAME(PANELS);FRAME(OVERLAYS)\n"
            for k, pid, _ in q:
                prog += "PRINT FRAME(%s %d);\n" % (k, pid)
            prog += "PRINT\n"
            bas = os.path.join(tmp, name + ".bas")
            png = os.path.join(tmp, name + ".png")
            open(bas, "w", encoding="latin-1").write(prog)
            r = subprocess.run([raymite, "--headless", "--screenshot", png, bas],
                               input=m.keys.encode("latin-1"),
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=60)
            out = r.stdout.decode("latin-1")
            want = m.out
            if m.var:
                want += "[%s]\n" % m.result
            want += "@@ %d %d\n" % (len(m.panels), len(m.ovs))
            want += "".join(" %d" % v for _, _, v in q) + "\n"
            if r.returncode != 0 or out != want:
                failures += 1
                print("FAIL %s: stdout differs (rc %d) %s" % (name, r.returncode,
                                                            r.stderr.decode()))
                for i, (a, b) in enumerate(zip(out, want)):
                    if a != b:
                        print("  first difference at byte %d:\n  got  %r\n  want %r"
                              % (i, out[max(0, i - 40):i + 60], want[max(0, i - 40):i + 60]))
                        break
                else:
                    print("  lengths %d vs %d" % (len(out), len(want)))
                continue
            w, h, got = decode_png_rgb(png)
            exp = m.px
            bad = [(x, y) for y in range(h) for x in range(w) if got[y][x] != exp[y][x]]
            if bad:
                failures += 1
                x, y = bad[0]
                print("FAIL %s: %d pixels differ, first (%d, %d) got %06X want %06X"
                      % (name, len(bad), x, y, got[y][x], exp[y][x]))
                continue
            print("ok   %s" % name)
    if failures:
        print("%d scenario(s) failed" % failures)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
