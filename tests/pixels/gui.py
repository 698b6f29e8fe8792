"""GUI controls against an independent model (run: gui.py RAYMITE).

Each case is a MODE 2 program that makes GUI controls with empty captions
(so no glyphs are needed) and the screen is compared pixel for pixel with
this model. How the expected pixels were established: the Advanced
Graphics manual gives each control's arguments and behaviour; the
firmware's graphics/GUI.c (read for behaviour, not translated) gives the
geometry and colours: a 4-pixel raised border (top/left 25 % darker when
up, 50 % when pressed, bottom/right always 50 % darker) round a filled
face; disabled controls 55 % darker; hidden ones drawn in the background
colour; a check box of size s is a 4-wide box of s + 1 pixels in the
colour 30 % darker with a 3-line cross; a radio button a 4-wide ring with
a disc of radius r - 6; a LED a grey (160,160,160) disc with a disc of
radius r - 2 in its colour (65 % darker when off); frames and display
boxes round boxes of radius 10; the slider's groove, filled part and thumb.
The shapes themselves come from fwdraw.py's model of the firmware's
primitives; the brightness arithmetic is done here.
"""
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402
from run_pixels import decode_png  # noqa: E402

BLUE, RED, GREEN, WHITE, YELLOW = 0x0000FF, 0xFF0000, 0x00FF00, 0xFFFFFF, 0xFFFF00


def bright(c, pct):
    """each channel raised by pct percent of itself, C int division"""
    if pct == 0 or c <= 0:
        return c
    out = 0
    for sh in (16, 8, 0):
        v = (c >> sh) & 255
        v += int(v * pct / 100)  # truncates towards zero, as C's /
        out |= max(0, min(255, v)) << sh
    return out


def col(c, state):
    """the colour a control state draws with"""
    if state == "hidden":
        return 0
    if state == "disabled":
        return bright(c, -55)
    return c


def fill_col(c, state, bg=0):
    if state == "hidden":
        return 0
    if state == "disabled" and c != bg:
        return bright(c, -55)
    return c


def ibox(s, x1, y1, x2, y2, w, c, fill):
    """DrawBox with inclusive corners"""
    s.box(x1, y1, x2 - x1 + 1, y2 - y1 + 1, w, c, fill)


def irbox(s, x1, y1, x2, y2, r, c, fill):
    s._drawrbox(x1, y1, x2, y2, r, c, fill)


def basic_button(s, x1, y1, x2, y2, up, c, state=""):
    for i in range(4):
        tc = col(bright(c, -25 if up else -50), state)
        bc = col(bright(c, -50), state)
        s.line(x1 + i, y1 + i, x2 - i, y1 + i, 1, tc)
        s.line(x1 + i, y1 + i, x1 + i, y2 - i, 1, tc)
        s.line(x1 + i, y2 - i, x2 - i, y2 - i, 1, bc)
        s.line(x2 - i, y1 + i, x2 - i, y2 - i, 1, bc)
    ibox(s, x1 + 4, y1 + 4, x2 - 4, y2 - 4, 0, 0, fill_col(c, state))


def checkbox(s, x, y, size, fc, on):
    ibox(s, x, y, x + size, y + size, 4, bright(fc, -30), 0)
    if on:
        t = size // 28 + 1
        for i in range(-t, t + 1):
            s.line(x + i + 8, y + 8, x + size + i - 8, y + size - 8, 1, fc)
            s.line(x + i + 8, y + size - 8, x + size + i - 8, y + 8, 1, fc)


def radio(s, x, y, r, fc, on):
    s.circle(x, y, r, 4, 1.0, bright(fc, -30), 0)
    if on:
        s.circle(x, y, r - 6, 0, 1.0, 0, fc)


def led(s, x, y, r, fc, on):
    s.circle(x, y, r, 0, 1.0, 0, 0xA0A0A0)
    s.circle(x, y, r - 2, 0, 1.0, 0, fc if on else bright(fc, -65))


def slider(s, x1, y1, x2, y2, lo, hi, v, fc, bc):
    w, h = x2 - x1, y2 - y1
    groove = bright(fc, -55)
    frac = min(1, max(0, (v - lo) / (hi - lo)))
    ibox(s, x1, y1, x2, y2, 0, bc, bc)
    if w >= h:
        tw, t1, t2 = h, x1 + h // 2, x2 - h // 2
        cx = t1 + int(frac * (t2 - t1) + 0.5)
        k1, k2 = y1 + h // 2 - h // 8, y1 + h // 2 + h // 8
        irbox(s, t1 - tw // 4, k1, t2 + tw // 4, k2, (k2 - k1) // 2, groove, groove)
        if cx > t1 - tw // 4:
            irbox(s, t1 - tw // 4, k1, cx, k2, (k2 - k1) // 2, fc, fc)
        irbox(s, cx - tw // 2, y1, cx + tw // 2, y2, tw // 3, bright(fc, -20), fc)
    else:
        tw, t1, t2 = w, y1 + w // 2, y2 - w // 2
        cy = t2 - int(frac * (t2 - t1) + 0.5)
        k1, k2 = x1 + w // 2 - w // 8, x1 + w // 2 + w // 8
        irbox(s, k1, t1 - tw // 4, k2, t2 + tw // 4, (k2 - k1) // 2, groove, groove)
        if cy < t2 + tw // 4:
            irbox(s, k1, cy, k2, t2 + tw // 4, (k2 - k1) // 2, fc, fc)
        irbox(s, x1, cy - tw // 2, x2, cy + tw // 2, tw // 3, bright(fc, -20), fc)


def toint(v):
    return int(v)  # C's (int): towards zero


def gauge(s, x, y, radius, fc, bc, lo, hi, v, c1=-1, ta=None, c2=None, tb=None, c3=None,
          tc=None, c4=None):
    """the dial drawn whole at value v (the ring only; the text in the middle
    is masked out of the comparison)"""
    ta = hi if ta is None else ta
    tb = hi if tb is None else tb
    tc = hi if tc is None else tc
    c2 = WHITE if c2 is None else c2
    c3 = WHITE if c3 is None else c3
    c4 = WHITE if c4 is None else c4
    gs, ge = -225, 45
    sc = lambda t: toint((t - lo) / (hi - lo) * (ge - gs) + gs)
    vv, a, b, c = sc(v), sc(ta), sc(tb), sc(tc)
    vv = min(max(vv, gs), ge)
    if a <= gs:
        a = gs + 1
    if b <= a + 1:
        b = a + 2
    if c <= b + 1:
        c = b + 2
    a, b, c = min(a, ge), min(b, ge), min(c, ge)
    inner = radius * 0.75
    f = fwdraw.f32
    for i in range(gs, ge + 1, 3):
        r1, r2 = f(i / 57.2957795130823229), f((i + 3) / 57.2957795130823229)
        ca, sa, cb, sb = f(math.cos(r1)), f(math.sin(r1)), f(math.cos(r2)), f(math.sin(r2))
        xo1, yo1 = toint(x + ca * radius), toint(y + sa * radius)
        xo2, yo2 = toint(x + cb * radius), toint(y + sb * radius)
        xi1, yi1 = toint(x + ca * inner), toint(y + sa * inner)
        xi2, yi2 = toint(x + cb * inner), toint(y + sb * inner)
        col = c1 if c1 >= 0 else fc
        if i > a:
            col = c2
        if i > b:
            col = c3
        if i > c:
            col = c4
        if not (vv > i or vv == ge):
            col = bright(col, -70)
            if c1 < 0 or a >= ge:
                col = bc
        if col >= 0:
            for t in ((xo1, yo1, xo2, yo2, xi1, yi1), (xo2, yo2, xi1, yi1, xi2, yi2)):
                s.triangle(*t, col, col)
                s.triangle(*t, col, -1)
        s.line(xo1, yo1, xo2, yo2, 1, fc)
        s.line(xi1, yi1, xi2, yi2, 1, fc)
        if i == gs:
            s.line(xi1, yi1, xo1, yo1, 1, fc)
        if i == ge:
            s.line(xi2, yi2, xo2, yo2, 1, fc)


def bargauge(s, x1, y1, w, h, fc, bc, lo, hi, v, bands=None, ts=None):
    """bands: up to four colours, ts the thresholds between them"""
    bands = (bands or [fc]) + [WHITE] * 4
    ts = (ts or []) + [hi] * 3
    vert = w < h
    x = x1 + 1
    if vert:
        y, x2, n = y1 + h - 1, w + x - 2, h - 2
    else:
        y, y2, n = y1 + 1, h + y1 + 1 - 2, w - 2
    sc = lambda t: toint((t - lo) / (hi - lo) * n)
    vv = min(max(sc(v), 0), n)
    a, b, c = sc(ts[0]), sc(ts[1]), sc(ts[2])
    if a <= 0:
        a = 1
    if b <= a + 1:
        b = a + 2
    if c <= b + 1:
        c = b + 2
    a, b, c = min(a, n), min(b, n), min(c, n)
    for p in ((x1, y1, x1 + w, y1), (x1, y1, x1, y1 + h), (x1, y1 + h, x1 + w, y1 + h),
              (x1 + w, y1, x1 + w, y1 + h)):
        s.line(*p, 1, fc)

    def seg(p, q, col):
        if col < 0:
            return
        if vert:
            ibox(s, x, min(y - p, y - q), x2, max(y - p, y - q), 0, col, col)
        else:
            ibox(s, x + min(p, q), y, x + max(p, q), y2, 0, col, col)
    end = min(vv, a)
    if end > 0:
        seg(0, end, bands[0])
        for k, lim in ((1, b), (2, c), (3, None)):
            start = end + 1
            if lim is not None:
                end = min(vv, lim) if vv <= lim else lim
            elif vv > c:
                end = vv
            if not end > start:
                break
            seg(start, end, bands[k])
    if end < n:
        seg(end, n, bc)


def listbox(s, x1, y1, x2, y2, fc, bc):
    h = y2 - y1
    z, cx = h // 4, x2 - h // 2
    irbox(s, x1, y1, x2, y2, 10, fc, bc)
    s.triangle(cx, y2 - z, x2 - h + z, y1 + z, x2 - z, y1 + z, fc, bc)
    s.triangle(cx, y2 - z, x2 - h + z, y1 + z, x2 - z, y1 + z, fc, -1)


def listbox_popup(s, x1, y1, x2, y2, n, sel, fc, bc):
    """n empty items, no arrows: the rows below the control"""
    rh = y2 - y1
    py1, py2 = y2, y2 + n * rh
    ibox(s, x1, py1, x2, py2, 1, fc, 0)
    for i in range(n):
        ry = py1 + i * rh
        b = fc if i == sel else bc
        ibox(s, x1 + 1, ry, x2 - 1, ry + rh, 0, b, b)


def bitmap(s, x, y, data, w, h, sc, fc, bc):
    """the main manual's order: bit 7 of the first byte first, row by row"""
    for i in range(h):
        for k in range(w):
            idx = i * w + k
            on = data[idx // 8] >> (7 - idx % 8) & 1
            c = fc if on else bc
            if c < 0:
                continue
            for j in range(sc):
                for m in range(sc):
                    s.pixel(x + k * sc + m, y + i * sc + j, c)


def cases():
    out = []

    def add(name, lines, fn, keys=None, mask=None):
        """mask (x, y, r): pixels nearer than r to (x, y) are not compared
        (a gauge's value text)"""
        out.append((name, lines, fn, keys, mask))

    btn = 'GUI BUTTON #1, "", 20, 20, 60, 30, RGB(WHITE), RGB(BLUE)'
    add("button_up", [btn], lambda s: basic_button(s, 20, 20, 80, 50, True, BLUE))
    add("button_down", [btn, "CTRLVAL(#1) = 1"],
        lambda s: basic_button(s, 20, 20, 80, 50, False, BLUE))
    add("button_disabled", [btn, "GUI DISABLE #1"],
        lambda s: basic_button(s, 20, 20, 80, 50, True, BLUE, "disabled"))
    add("button_hidden", [btn, "GUI HIDE ALL"], lambda s: None)
    add("button_cls_show", [btn, "CLS", "GUI SHOW #1"],
        lambda s: basic_button(s, 20, 20, 80, 50, True, BLUE))
    # the colours default to the previous control's
    add("button_defaults", [btn, 'GUI BUTTON #2, "", 100, 100'],
        lambda s: (basic_button(s, 20, 20, 80, 50, True, BLUE),
                   basic_button(s, 100, 100, 160, 130, True, BLUE)))
    # a mouse press holds a button down; the frame is shot while it is held
    add("button_held", [btn, "DO : LOOP UNTIL TIMER > 400"],
        lambda s: basic_button(s, 20, 20, 80, 50, False, BLUE),
        "0:MOUSE.X=50 0:MOUSE.Y=30 10:MOUSE.L*100")
    add("bcolour", [btn, "GUI BCOLOUR RGB(RED), #1"],
        lambda s: basic_button(s, 20, 20, 80, 50, True, RED))
    # a two-part switch: the left half raised in its colour, the right half
    # pressed in the colour 25 % darker; CTRLVAL = 1 swaps them
    sw = 'GUI SWITCH #1, "|", 20, 20, 100, 30, RGB(WHITE), RGB(YELLOW)'
    add("switch_off", [sw],
        lambda s: (basic_button(s, 20, 20, 70, 50, True, YELLOW),
                   basic_button(s, 70, 20, 120, 50, False, bright(YELLOW, -25))))
    add("switch_on", [sw, "CTRLVAL(#1) = 1"],
        lambda s: (basic_button(s, 20, 20, 70, 50, False, bright(YELLOW, -25)),
                   basic_button(s, 70, 20, 120, 50, True, YELLOW)))
    for size in (12, 20, 40):
        add("checkbox_%d" % size, ['GUI CHECKBOX #2, "", 100, 20, %d, RGB(RED)' % size],
            lambda s, z=size: checkbox(s, 100, 20, z, RED, False))
        add("checkbox_on_%d" % size,
            ['GUI CHECKBOX #2, "", 100, 20, %d, RGB(RED)' % size, "CTRLVAL(#2) = 5"],
            lambda s, z=size: checkbox(s, 100, 20, z, RED, True))
    add("checkbox_click", ['GUI CHECKBOX #2, "", 100, 20, 20, RGB(RED)',
                           "DO : LOOP UNTIL TIMER > 600"],
        lambda s: checkbox(s, 100, 20, 20, RED, True), "10:MOUSE.X=110 10:MOUSE.Y=30 20:MOUSE.L")
    for r in (8, 15, 30):
        add("radio_%d" % r, ['GUI RADIO #3, "", 160, 100, %d, RGB(GREEN)' % r, "CTRLVAL(#3) = 1"],
            lambda s, r=r: radio(s, 160, 100, r, GREEN, True))
    # the second radio button switched on switches the first off
    add("radio_group", ['GUI RADIO #3, "", 60, 100, 10, RGB(GREEN)',
                        'GUI RADIO #4, "", 160, 100, 10', "CTRLVAL(#3) = 1", "CTRLVAL(#4) = 1"],
        lambda s: (radio(s, 60, 100, 10, GREEN, False), radio(s, 160, 100, 10, GREEN, True)))
    add("led_off", ['GUI LED #5, "", 100, 100, 12, RGB(RED)'],
        lambda s: led(s, 100, 100, 12, RED, False))
    add("led_on", ['GUI LED #5, "", 100, 100, 12, RGB(RED)', "CTRLVAL(#5) = 1"],
        lambda s: led(s, 100, 100, 12, RED, True))
    # a flash of 100 ms is over at 300 ms
    add("led_flash", ['GUI LED #5, "", 100, 100, 12, RGB(GREEN)', "CTRLVAL(#5) = 100",
                      "PAUSE 300", "PAUSE 20"],  # the second shows the frame
        lambda s: led(s, 100, 100, 12, GREEN, False))
    add("frame", ['GUI FRAME #6, "", 10, 10, 200, 150, RGB(YELLOW)'],
        lambda s: irbox(s, 10, 10, 210, 160, 10, YELLOW, -1))
    add("displaybox", ['GUI DISPLAYBOX #7, 30, 40, 120, 30, RGB(WHITE), RGB(BLUE)'],
        lambda s: irbox(s, 30, 40, 150, 70, 10, WHITE, BLUE))
    for v in (0, 30, 100):
        add("slider_h_%d" % v, ['GUI SLIDER #8, 20, 100, 200, 24, RGB(GREEN), RGB(BLUE)',
                                "CTRLVAL(#8) = %d" % v],
            lambda s, v=v: slider(s, 20, 100, 220, 124, 0, 100, v, GREEN, BLUE))
    add("slider_v", ['GUI SLIDER #8, 100, 20, 20, 180, RGB(RED), RGB(BLUE), -5, 5',
                     "CTRLVAL(#8) = 2"],
        lambda s: slider(s, 100, 20, 120, 200, -5, 5, 2, RED, BLUE))
    # clicking the track at x moves the thumb: (x - t1) / (t2 - t1) of the range
    add("slider_click", ['GUI SLIDER #8, 20, 100, 200, 24, RGB(GREEN), RGB(BLUE), 0, 10, 1',
                         "DO : LOOP UNTIL TIMER > 600"],
        lambda s: slider(s, 20, 100, 220, 124, 0, 10, round((120 - 32) / (208 - 32) * 10),
                         GREEN, BLUE),
        "10:MOUSE.X=120 10:MOUSE.Y=110 20:MOUSE.L")
    add("page", [btn, "GUI SETUP 2", 'GUI DISPLAYBOX #7, 30, 80, 120, 30, RGB(WHITE), RGB(BLUE)',
                 "GUI PAGE 2"],
        lambda s: irbox(s, 30, 80, 150, 110, 10, WHITE, BLUE))
    add("delete", [btn, "GUI DELETE #1", 'GUI BUTTON #1, "", 100, 100, 40, 40'],
        lambda s: basic_button(s, 100, 100, 140, 140, True, BLUE))
    add("bargauge_h", ['GUI BARGAUGE #2, 20, 100, 200, 20, RGB(WHITE), RGB(BLUE), 0, 100',
                       "CTRLVAL(#2) = 37"],
        lambda s: bargauge(s, 20, 100, 200, 20, WHITE, BLUE, 0, 100, 37))
    for v in (0, 20, 60, 85, 100):
        add("bargauge_v_%d" % v,
            ['GUI BARGAUGE #2, 100, 20, 20, 150, RGB(WHITE), RGB(BLUE), 0, 100, RGB(GREEN), 50,'
             ' RGB(YELLOW), 80, RGB(RED)', "CTRLVAL(#2) = %d" % v],
            lambda s, v=v: bargauge(s, 100, 20, 20, 150, WHITE, BLUE, 0, 100, v,
                                    [GREEN, YELLOW, RED], [50, 80]))
    for v in (0, 33, 100):
        add("gauge_%d" % v, ['GUI GAUGE #1, 120, 110, 70, RGB(WHITE), RGB(BLUE), 0, 100, 0, ""',
                             "CTRLVAL(#1) = %d" % v],
            lambda s, v=v: gauge(s, 120, 110, 70, WHITE, BLUE, 0, 100, v), None, (120, 110, 53))
    add("gauge_bands", ['GUI GAUGE #1, 120, 110, 70, RGB(WHITE), RGB(BLACK), 0, 100, 1, "V",'
                        ' RGB(GREEN), 50, RGB(YELLOW), 80, RGB(RED)', "CTRLVAL(#1) = 65.5"],
        lambda s: gauge(s, 120, 110, 70, WHITE, 0, 0, 100, 65.5, GREEN, 50, YELLOW, 80, RED),
        None, (120, 110, 53))
    lb = ["DIM e$(2)", "GUI LISTBOX #1, e$(), 40, 30, 200, 26, RGB(WHITE), RGB(BLUE)"]
    add("listbox", lb, lambda s: listbox(s, 40, 30, 240, 56, WHITE, BLUE))
    add("listbox_open", lb + ["CTRLVAL(#1) = 1", "DO : LOOP UNTIL TIMER > 600"],
        lambda s: (listbox(s, 40, 30, 240, 56, WHITE, BLUE),
                   listbox_popup(s, 40, 30, 240, 56, 3, 1, WHITE, BLUE)),
        "10:MOUSE.X=100 10:MOUSE.Y=40 20:MOUSE.L")
    bits = 0x8142241818244281
    le = [(bits >> (8 * k)) & 255 for k in range(8)]  # an integer's bytes, lowest first
    add("bitmap_int", ["GUI BITMAP 10, 10, &H%X, , , , RGB(RED), RGB(BLUE)" % bits],
        lambda s: bitmap(s, 10, 10, le, 8, 8, 1, RED, BLUE))
    add("bitmap_scale", ["GUI BITMAP 30, 20, &H%X, 8, 8, 3, RGB(GREEN), -1" % bits],
        lambda s: bitmap(s, 30, 20, le, 8, 8, 3, GREEN, -1))
    add("bitmap_string", ['GUI BITMAP 100, 50, "AZ" + CHR$(255) + CHR$(1), 16, 2, 2, RGB(WHITE), 0'],
        lambda s: bitmap(s, 100, 50, [65, 90, 255, 1], 16, 2, 2, WHITE, 0))
    add("bitmap_odd", ['GUI BITMAP 5, 100, CHR$(&HB5) + CHR$(&HC3), 3, 5, 4, RGB(YELLOW), RGB(BLUE)'],
        lambda s: bitmap(s, 5, 100, [0xB5, 0xC3], 3, 5, 4, YELLOW, BLUE))
    add("bitmap_clipped", ["GUI BITMAP -10, 230, &H%X, 8, 8, 4, RGB(RED), RGB(BLUE)" % bits],
        lambda s: bitmap(s, -10, 230, le, 8, 8, 4, RED, BLUE))
    return out


def main():
    exe = sys.argv[1]
    failed = total = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, lines, fn, keys, mask in cases():
            total += 1
            bas = os.path.join(tmp, name + ".bas")
            png = os.path.join(tmp, name + ".png")
            with open(bas, "w") as f:
                f.write("MODE 2\n" + "\n".join(lines) + "\n")
            cmd = [exe, "--headless", "--screenshot", png]
            if keys:
                cmd += ["--keys", keys]
            r = subprocess.run(cmd + [bas], capture_output=True, text=True, timeout=60)
            if r.returncode != 0:
                print("%s: raymite exit %d: %s" % (name, r.returncode, r.stdout + r.stderr))
                failed += 1
                continue
            w, h, got = decode_png(png)
            s = fwdraw.Screen(w, h)
            fn(s)
            keep = (lambda x, y: True) if not mask else \
                (lambda x, y: (x - mask[0]) ** 2 + (y - mask[1]) ** 2 >= mask[2] ** 2)
            diff = [(x, y, got[y][x], s.px[y][x]) for y in range(h) for x in range(w)
                    if got[y][x] != s.px[y][x] and keep(x, y)]
            if diff:
                failed += 1
                print("%s: %d pixels differ; first: %s" %
                      (name, len(diff), ", ".join("(%d,%d) got %d want %d" % d for d in diff[:8])))
    print("%d of %d GUI cases match the model" % (total - failed, total))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
