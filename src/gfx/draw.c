/* The drawing primitives of spec 8.5-8.9 and 8.11: CLS, PIXEL, LINE, BOX,
 * CIRCLE, COLOUR. Every pixel goes through surface.c, which clips. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>

void gfx_colour(gfx_state *gs, int32_t fg, bool has_bg, int32_t bg)
{
    gs->fg = fg;
    if (has_bg)
        gs->bg = bg;
}

void gfx_cls(gfx_state *gs, int32_t c)
{
    gfx_surf s = gfx_surf_target(gs);
    uint8_t v;
    if (c >= 0)
        v = gfx_surf_colour(&s, c);
    else if (gs->bpp == 4 &&
             (gs->target == GFX_BUF_L || gs->target == GFX_BUF_T))
        v = gs->transparent[gs->target];
    else
        v = gfx_surf_colour(&s, gs->bg);
    gfx_surf_rect(&s, 0, 0, s.w - 1, s.h - 1, v);
    gs->cursor_x = gs->cursor_y = 0;
}

void gfx_pixel(gfx_state *gs, int x, int y, int32_t c)
{
    if (c >= 0) {
        gfx_surf s = gfx_surf_target(gs);
        gfx_surf_put(&s, x, y, gfx_surf_colour(&s, c));
    }
    gs->last_x = x;
    gs->last_y = y;
}

gfx_status gfx_pixel_get(const gfx_state *gs, int x, int y, uint32_t *rgb)
{
    gfx_surf s = gfx_surf_of(gs, gs->target);
    if (x < 0 || y < 0 || x >= s.w || y >= s.h)
        return GFX_ERR_RANGE;
    uint8_t v = gfx_surf_get(&s, x, y);
    *rgb = s.bpp == 1 ? (v ? 0xFFFFFFu : 0u) : gfx_palette_nominal[v];
    return GFX_OK;
}

static int clamp_int(long long v)
{
    return v < INT32_MIN ? INT32_MIN : v > INT32_MAX ? INT32_MAX : (int)v;
}

static void rect_ll(const gfx_surf *s, long long x0, long long y0,
                    long long x1, long long y1, uint8_t v)
{
    if (x0 > x1 || y0 > y1)
        return;
    gfx_surf_rect(s, clamp_int(x0), clamp_int(y0), clamp_int(x1),
                  clamp_int(y1), v);
}

/* round(i * dm / d) with halves rounded up, exactly, for 0 <= i, dm <= d
 * < 2^33, without a 128-bit type: a floating estimate, then the remainder
 * computed modulo 2^64 (exact because it is small) corrects it. */
static long long muldiv_round(long long i, long long dm, long long d)
{
    unsigned long long num = 2ull * (unsigned long long)i *
                                 (unsigned long long)dm +
                             (unsigned long long)d; /* mod 2^64 */
    unsigned long long den = 2ull * (unsigned long long)d;
    long long q = (long long)floor(((double)i * (double)dm * 2.0 + (double)d) /
                                   (double)den);
    long long r = (long long)(num - (unsigned long long)q * den);
    long long den_s = (long long)den;
    q += r >= 0 ? r / den_s : -((-r + den_s - 1) / den_s);
    return q;
}

/* A line from (x1, y1) to (x2, y2), both ends included: at major-axis step
 * i the minor coordinate is round(i * |d minor| / |d major|) (the
 * Bresenham line). Each point draws a run of n pixels across the minor
 * axis starting `off` pixels from it. Only the steps whose major
 * coordinate is on the surface are visited, so any ints are cheap. */
static void thick_line(const gfx_surf *s, long long x1, long long y1,
                       long long x2, long long y2, int off, int n, uint8_t v)
{
    bool steep = llabs(y2 - y1) > llabs(x2 - x1); /* runs go along x */
    long long maj0 = steep ? y1 : x1, min0 = steep ? x1 : y1;
    long long maj1 = steep ? y2 : x2, min1 = steep ? x2 : y2;
    if (maj1 < maj0) { /* walk up the major axis: both directions agree */
        long long t = maj0;
        maj0 = maj1;
        maj1 = t;
        t = min0;
        min0 = min1;
        min1 = t;
    }
    long long d = maj1 - maj0, dm = llabs(min1 - min0);
    int smin = min1 < min0 ? -1 : 1;
    long long size = steep ? s->h : s->w, across = steep ? s->w : s->h;
    long long lo = -maj0 > 0 ? -maj0 : 0;           /* maj0 + i >= 0 */
    long long hi = size - 1 - maj0 < d ? size - 1 - maj0 : d;
    for (long long i = lo; i <= hi; i++) {
        long long maj = maj0 + i;
        long long mn = min0 + smin * (d ? muldiv_round(i, dm, d) : 0);
        long long a = mn + off, b = mn + off + n - 1;
        if (b < 0 || a >= across)
            continue;
        int ca = (int)(a < 0 ? 0 : a), cb = (int)(b >= across ? across - 1 : b);
        if (steep)
            gfx_surf_rect(s, ca, (int)maj, cb, (int)maj, v);
        else
            gfx_surf_rect(s, (int)maj, ca, (int)maj, cb, v);
    }
}

gfx_status gfx_line(gfx_state *gs, int x1, int y1, int x2, int y2, int lw,
                    int32_t c)
{
    if (lw < -100 || lw > 100)
        return GFX_ERR_RANGE;
    gs->last_x = x2;
    gs->last_y = y2;
    if (lw == 0)
        return GFX_OK;
    gfx_surf s = gfx_surf_target(gs);
    uint8_t v = gfx_surf_colour(&s, c);
    if (y1 == y2 && lw > 0) {
        rect_ll(&s, x1 < x2 ? x1 : x2, y1, x1 < x2 ? x2 : x1,
                (long long)y1 + lw - 1, v);
        return GFX_OK;
    }
    if (x1 == x2 && lw > 0) {
        rect_ll(&s, x1, y1 < y2 ? y1 : y2, (long long)x1 + lw - 1,
                y1 < y2 ? y2 : y1, v);
        return GFX_OK;
    }
    int n = abs(lw);
    int off = lw > 0 ? 0 : -(n / 2);
    thick_line(&s, x1, y1, x2, y2, off, n, v);
    return GFX_OK;
}

/* The inclusive span covered by a BOX side: start p, signed length len. */
static void box_span(int p, int len, long long *lo, long long *hi)
{
    if (len > 0) {
        *lo = p;
        *hi = (long long)p + len - 1;
    } else {
        *lo = (long long)p + len + 1;
        *hi = p;
    }
}

gfx_status gfx_box(gfx_state *gs, int x, int y, int w, int h, int lw,
                   int32_t c, int32_t fill)
{
    if (lw < 0 || lw > 100)
        return GFX_ERR_RANGE;
    if (w == 0 || h == 0)
        return GFX_OK;
    gfx_surf s = gfx_surf_target(gs);
    long long x0, x1, y0, y1;
    box_span(x, w, &x0, &x1);
    box_span(y, h, &y0, &y1);
    long long bw = x1 - x0 + 1, bh = y1 - y0 + 1;
    long long t = lw;
    if (t > bw - 1)
        t = bw - 1;
    if (t > bh - 1)
        t = bh - 1;
    if (fill >= 0)
        rect_ll(&s, x0 + t, y0 + t, x1 - t, y1 - t, gfx_surf_colour(&s, fill));
    if (t > 0) {
        uint8_t v = gfx_surf_colour(&s, c);
        rect_ll(&s, x0, y0, x1, y0 + t - 1, v);     /* top */
        rect_ll(&s, x0, y1 - t + 1, x1, y1, v);     /* bottom */
        rect_ll(&s, x0, y0, x0 + t - 1, y1, v);     /* left */
        rect_ll(&s, x1 - t + 1, y0, x1, y1, v);     /* right */
    }
    return GFX_OK;
}

/* Half-width of the ellipse row dy for radii (a, b), or -1 when the row is
 * outside: the largest dx with (dx/(a+.5))^2 + (dy/(b+.5))^2 <= 1. */
static long long half_width(double a, double b, long long dy)
{
    if (a < 0 || b < 0)
        return -1;
    double q = (double)dy / (b + 0.5);
    double r = 1.0 - q * q;
    if (r < 0)
        return -1;
    double w = floor((a + 0.5) * sqrt(r) + 1e-9);
    /* a huge aspect makes a huge radius: no row is wider than this on any
     * surface, and a larger value would not convert to long long */
    return w > 1e15 ? 1000000000000000LL : (long long)w;
}

gfx_status gfx_circle(gfx_state *gs, int x, int y, int r, int lw,
                      double aspect, int32_t c, int32_t fill)
{
    if (lw < 0 || lw > 100 || !isfinite(aspect) || aspect < 0)
        return GFX_ERR_RANGE;
    if (r < 0)
        return GFX_OK;
    gfx_surf s = gfx_surf_target(gs);
    double ry = r, rx = floor((double)r * aspect + 0.5);
    double iry = ry - lw, irx = rx - lw;
    uint8_t v = gfx_surf_colour(&s, c);
    /* Only the rows that are on the surface are visited. */
    long long top = (long long)y - r, bot = (long long)y + r;
    if (top < 0)
        top = 0;
    if (bot > s.h - 1)
        bot = s.h - 1;
    for (long long py = top; py <= bot; py++) {
        long long dy = py - y;
        long long ho = half_width(rx, ry, dy);
        if (ho < 0)
            continue;
        long long hi = lw > 0 ? half_width(irx, iry, dy) : ho;
        if (fill >= 0 && hi >= 0)
            rect_ll(&s, x - hi, py, x + hi, py, gfx_surf_colour(&s, fill));
        if (lw == 0)
            continue;
        if (hi < 0) {
            rect_ll(&s, x - ho, py, x + ho, py, v);
        } else {
            rect_ll(&s, x - ho, py, x - hi - 1, py, v);
            rect_ll(&s, x + hi + 1, py, x + ho, py, v);
        }
    }
    return GFX_OK;
}
