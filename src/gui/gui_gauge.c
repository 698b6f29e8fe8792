/* gui_gauge.c - GAUGE (a 270-degree dial of triangles in 3-degree steps
 * with the value and units in the middle) and BARGAUGE (a bar of up to
 * four colour bands in a 1-pixel outline), as the Advanced Graphics manual
 * describes them and the firmware's DrawGauge / DrawBarGauge lay them out:
 * the dial runs from -225 to 45 degrees, its ring is the outer quarter of
 * the radius, the part above the value is erased in the background colour
 * (or, with colour bands, their colour 70 % darker); a GAUGE redraws only
 * the degrees between the old and the new value. */
#include "gui.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void gui_draw_gauge(gfx_state *gs, gui_ctrl *c);
void gui_draw_bargauge(gfx_state *gs, gui_ctrl *c);

static int32_t dimmed(const gfx_state *gs, int state, int32_t c)
{
    if (state & GUI_HIDDEN)
        return gs->bg;
    if (state & (GUI_DISABLED | GUI_DISABLED2))
        return gui_bright(c, GUI_DIM);
    return c;
}

/* a filled triangle in one colour, outline and fill (SpecialDrawTriangle
 * with c = fill: a fill that is not the background is dimmed too) */
static void tri(gfx_state *gs, int state, int x0, int y0, int x1, int y1, int x2, int y2,
                int32_t col)
{
    if (col < 0 && !(state & GUI_HIDDEN))
        return; /* a transparent background (-1) draws nothing */
    int32_t cc = dimmed(gs, state, col), ff = col;
    if (state & GUI_HIDDEN)
        ff = gs->bg;
    else if ((state & (GUI_DISABLED | GUI_DISABLED2)) && ff != gs->bg)
        ff = gui_bright(ff, GUI_DIM);
    gfx_triangle(gs, x0, y0, x1, y1, x2, y2, cc, ff);
    gfx_triangle(gs, x0, y0, x1, y1, x2, y2, cc, -1);
}

static void line(gfx_state *gs, int state, int x1, int y1, int x2, int y2, int32_t col)
{
    gfx_line(gs, x1, y1, x2, y2, 1, dimmed(gs, state, col));
}

/* a double as the firmware's (int) takes it; out of range saturates */
static int toint(double v)
{
    if (!(v == v))
        return 0;
    return v >= 2147483647.0 ? 2147483647 : v <= -2147483648.0 ? (-2147483647 - 1) : (int)v;
}

/* a value scaled into lo..hi over min..max, as the firmware's int */
static int scale(double v, double min, double max, double span, double lo)
{
    return toint((v - min) / (max - min) * span + lo);
}

#define GSTART (-225)
#define GEND 45
#define GSTEP 3

static float rad(int deg)
{
    return (float)(deg / 57.2957795130823229);
}

void gui_draw_gauge(gfx_state *gs, gui_ctrl *c)
{
    int x = c->x1, y = c->y1, st = c->state;
    double radius = c->x2, inner = radius * (1 - 0.25);
    int v = scale(c->value, c->min, c->max, GEND - GSTART, GSTART);
    int ta = scale(c->ta, c->min, c->max, GEND - GSTART, GSTART);
    int tb = scale(c->tb, c->min, c->max, GEND - GSTART, GSTART);
    int tc = scale(c->tc, c->min, c->max, GEND - GSTART, GSTART);
    v = v < GSTART ? GSTART : v > GEND ? GEND : v;
    if (ta <= GSTART)
        ta = GSTART + 1;
    if (tb <= ta + 1)
        tb = ta + 2;
    if (tc <= tb + 1)
        tc = tb + 2;
    ta = ta > GEND ? GEND : ta;
    tb = tb > GEND ? GEND : tb;
    tc = tc > GEND ? GEND : tc;
    int v1 = v > c->cval ? c->cval : v, v2 = v > c->cval ? v : c->cval;
    if (c->y2 != c->state || c->fc != c->lastfc || c->bc != c->lastbc) {
        /* drawn in another state or colours: the whole dial again */
        v1 = GSTART;
        v2 = GEND;
        c->laststrlen = GUI_UNITS;
        c->y2 = c->state;
        c->cval = GEND + 1;
        c->lastfc = c->fc;
        c->lastbc = c->bc;
    }
    if (v != c->cval) {
        for (int i = v1; i <= v2; i += GSTEP) {
            float ca = cosf(rad(i)), sa = sinf(rad(i));
            float cb = cosf(rad(i + GSTEP)), sb = sinf(rad(i + GSTEP));
            int xo1 = toint(x + ca * radius), yo1 = toint(y + sa * radius);
            int xo2 = toint(x + cb * radius), yo2 = toint(y + sb * radius);
            int xi1 = toint(x + ca * inner), yi1 = toint(y + sa * inner);
            int xi2 = toint(x + cb * inner), yi2 = toint(y + sb * inner);
            int32_t col = c->fc;
            if (c->c1 >= 0)
                col = c->c1;
            if (i > ta)
                col = c->c2;
            if (i > tb)
                col = c->c3;
            if (i > tc)
                col = c->c4;
            if (!(v > i || v == GEND)) { /* above the value: erased */
                col = gui_bright(col, -70);
                if (c->c1 < 0 || ta >= GEND)
                    col = c->bc;
            }
            tri(gs, st, xo1, yo1, xo2, yo2, xi1, yi1, col);
            tri(gs, st, xo2, yo2, xi1, yi1, xi2, yi2, col);
            line(gs, st, xo1, yo1, xo2, yo2, c->fc);
            line(gs, st, xi1, yi1, xi2, yi2, c->fc);
            if (i == GSTART)
                line(gs, st, xi1, yi1, xo1, yo1, c->fc);
            if (i == GEND)
                line(gs, st, xi2, yi2, xo2, yo2, c->fc);
        }
    }
    char buf[GUI_UNITS * 2 + 400];
    int dec = c->inc == c->inc && c->inc >= 0 && c->inc <= 300 ? (int)c->inc : 0;
    gui_fmt(c->value, dec, buf, sizeof buf - GUI_UNITS - 2);
    if ((int)strlen(buf) < c->laststrlen) { /* a shorter value: the old one erased */
        int32_t b = dimmed(gs, st, c->bc);
        if (c->bc >= 0 || (st & GUI_HIDDEN))
            gfx_circle(gs, x, y, toint(radius * 0.75 - 2), 0, 1.0, b, b);
    }
    c->laststrlen = (int)strlen(buf);
    int32_t tcol = c->fc;
    if (c->c1 >= 0)
        tcol = c->c1;
    if (v > ta)
        tcol = c->c2;
    if (v > tb)
        tcol = c->c3;
    if (v > tc)
        tcol = c->c4;
    if (c->s[0]) {
        strcat(buf, "~");
        strcat(buf, c->s);
    }
    gui_print(gs, x, y, 'C', 'M', 'N', tcol, c->bc, buf, st);
    c->cval = v;
}

/* a filled box with inclusive corners in one colour */
static void bar(gfx_state *gs, int st, int x1, int y1, int x2, int y2, int32_t col)
{
    int32_t f = col;
    if (st & GUI_HIDDEN)
        f = gs->bg;
    else if ((st & (GUI_DISABLED | GUI_DISABLED2)) && f != gs->bg)
        f = gui_bright(f, GUI_DIM);
    if (f < 0)
        return;
    gui_order(&x1, &y1, &x2, &y2);
    gfx_box(gs, x1, y1, x2 - x1 + 1, y2 - y1 + 1, 0, f, f);
}

void gui_draw_bargauge(gfx_state *gs, gui_ctrl *c)
{
    /* x2, y2 are the width and height here */
    int st = c->state, w = c->x2, h = c->y2;
    bool vert = w < h;
    int x = c->x1 + 1, y, x2 = 0, y2 = 0, len;
    if (vert) { /* (x, y) is the bottom left inside the outline */
        y = c->y1 + h - 1;
        x2 = w + x - 2;
        len = h - 2;
    } else {
        y = c->y1 + 1;
        y2 = h + y - 2;
        len = w - 2;
    }
    int v = scale(c->value, c->min, c->max, len, 0);
    int ta = scale(c->ta, c->min, c->max, len, 0);
    int tb = scale(c->tb, c->min, c->max, len, 0);
    int tc = scale(c->tc, c->min, c->max, len, 0);
    v = v < 0 ? 0 : v > len ? len : v;
    if (ta <= 0)
        ta = 1;
    if (tb <= ta + 1)
        tb = ta + 2;
    if (tc <= tb + 1)
        tc = tb + 2;
    ta = ta > len ? len : ta;
    tb = tb > len ? len : tb;
    tc = tc > len ? len : tc;
    int X1 = c->x1, Y1 = c->y1;
    line(gs, st, X1, Y1, X1 + w, Y1, c->fc);
    line(gs, st, X1, Y1, X1, Y1 + h, c->fc);
    line(gs, st, X1, Y1 + h, X1 + w, Y1 + h, c->fc);
    line(gs, st, X1 + w, Y1, X1 + w, Y1 + h, c->fc);
    if (c->c1 < 0)
        c->c1 = c->fc;
    int32_t band[4] = {c->c1, c->c2, c->c3, c->c4};
    int lim[3] = {ta, tb, tc};
    /* band k runs from start to end (pixels from the bar's start) */
    int end = v > ta ? ta : v, start;
    if (end > 0) {
        if (vert)
            bar(gs, st, x, y, x2, y - end, band[0]);
        else
            bar(gs, st, x, y, x + end, y2, band[0]);
        for (int k = 1; k < 4; k++) {
            start = end + 1;
            if (k < 3)
                end = v > lim[k] ? lim[k] : v;
            else if (v > tc)
                end = v; /* else end stays: no fourth band */
            if (!(end > start))
                break;
            if (vert)
                bar(gs, st, x, y - start, x2, y - end, band[k]);
            else
                bar(gs, st, x + start, y, x + end, y2, band[k]);
        }
    }
    if (end < len) { /* the rest in the background colour */
        if (vert)
            bar(gs, st, x, y - end, x2, y - len, c->bc);
        else
            bar(gs, st, x + end, y, x + len, y2, c->bc);
    }
}
