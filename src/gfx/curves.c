/* LINE AA and BEZIER as the firmware 6.03 draws them (graphics/Draw.c's
 * drawAALine and PlotBezier, studied for their arithmetic: which pixels,
 * in which order, with which rounding). Written afresh here; the
 * independent model is tests/pixels/fwcurves.py. */
#include "gfx_paint.h"
#include "internal.h"

#include <math.h>
#include <stdlib.h>

#define COORD_MAX 1e9

static double hold(double v)
{
    if (!(v == v))
        return 0;
    return v > COORD_MAX ? COORD_MAX : v < -COORD_MAX ? -COORD_MAX : v;
}

/* ---- LINE AA ---------------------------------------------------------- */

typedef struct aa_line {
    gfx_state *gs;
    gfx_surf s;
    uint32_t c;
    long long bx0, bx1, by0, by1; /* the truncated ends' bounding box */
    bool steep;                   /* u is y, v is x */
} aa_line;

/* Blends c over the pixel at major/minor position (u, v) with weight a
 * (0..1): per byte, (byte)(c * a) + (byte)(bg * (1 - a)), the sum kept to
 * 8 bits as the firmware's byte arithmetic keeps it. */
static void aa_plot(aa_line *l, double u, double v, double a)
{
    long long x = (long long)(l->steep ? v : u);
    long long y = (long long)(l->steep ? u : v);
    if (x < l->bx0 || x > l->bx1 || y < l->by0 || y > l->by1)
        return;
    if (x < 0 || y < 0 || x >= l->s.w || y >= l->s.h)
        return;
    uint32_t bg = 0;
    gfx_pixel_get(l->gs, (int)x, (int)y, &bg);
    uint32_t out = 0;
    for (int sh = 0; sh <= 16; sh += 8) {
        unsigned fc = (l->c >> sh) & 255, bc = (bg >> sh) & 255;
        unsigned byte = ((unsigned)(uint8_t)(unsigned)(fc * a) +
                         (unsigned)(uint8_t)(unsigned)(bc * (1.0 - a))) & 255;
        out |= (uint32_t)byte << sh;
    }
    gfx_surf_put(&l->s, (int)x, (int)y, gfx_surf_colour(&l->s, (int32_t)out));
}

/* One end cap: the column at u = round(end) with its partial top and
 * bottom pixels and the w full ones between (the last full one is then
 * blended again by the bottom pixel, as on the device). Returns the u of
 * the column. */
static double aa_end(aa_line *l, double u0, double v0, double grad, int w,
                     double *v_at)
{
    double uend = round(u0);
    double vend = v0 - (w - 1) * 0.5 + grad * (uend - u0);
    double gap = 1 - (u0 + 0.5 - uend);
    double vpx = floor(vend), fp = vend - floor(vend);
    aa_plot(l, uend, vpx, (1.0 - fp) * gap);
    for (int i = 1; i <= w; i++)
        aa_plot(l, uend, vpx + i, 1);
    aa_plot(l, uend, vpx + w, fp * gap);
    *v_at = vend;
    return uend;
}

gfx_status gfx_line_aa(gfx_state *gs, double x1, double y1, double x2,
                       double y2, int lw, int32_t c)
{
    if (lw < 1 || lw > 100)
        return GFX_ERR_RANGE;
    x1 = hold(x1), y1 = hold(y1), x2 = hold(x2), y2 = hold(y2);
    aa_line l = {.gs = gs, .s = gfx_surf_target(gs), .c = (uint32_t)c & 0xFFFFFF};
    if (x1 == x2 || y1 == y2) { /* LINE's rectangle at the truncated ends */
        long long a = (long long)x1, b = (long long)y1, p = (long long)x2,
                  q = (long long)y2;
        gfx_ink v = gfx_surf_colour(&l.s, c);
        if (b == q)
            gfx_fw_rect(&l.s, a, b, p, q + lw - 1, v);
        else if (a == p)
            gfx_fw_rect(&l.s, a, b, p + lw - 1, q, v);
        else if (lw == 1)
            gfx_fw_line1(&l.s, a, b, p, q, v);
        else
            gfx_fw_line_thick(&l.s, a, b, p, q, lw, v);
        return GFX_OK;
    }
    l.bx0 = (long long)x1, l.bx1 = (long long)x2;
    l.by0 = (long long)y1, l.by1 = (long long)y2;
    if (l.bx1 < l.bx0) {
        long long t = l.bx0;
        l.bx0 = l.bx1, l.bx1 = t;
    }
    if (l.by1 < l.by0) {
        long long t = l.by0;
        l.by0 = l.by1, l.by1 = t;
    }
    /* the steepness test compares the truncated differences */
    long long ddx = (long long)(x2 - x1), ddy = (long long)(y2 - y1);
    l.steep = llabs(ddy) >= llabs(ddx);
    double u0 = l.steep ? y1 : x1, v0 = l.steep ? x1 : y1;
    double u1 = l.steep ? y2 : x2, v1 = l.steep ? x2 : y2;
    if (u0 > u1) {
        double t = u0;
        u0 = u1, u1 = t;
        t = v0, v0 = v1, v1 = t;
    }
    double du = u1 - u0;
    double grad = du <= 0.0 ? 1 : (v1 - v0) / du;
    /* the width across the line, truncated to whole pixels */
    int w = (int)(lw * sqrt(1 + grad * grad));
    double vend;
    double ua = aa_end(&l, u0, v0, grad, w, &vend);
    double inter = vend + grad;
    double vend2;
    double ub = aa_end(&l, u1, v1, grad, w, &vend2);
    /* columns strictly between the caps; far off-screen ones are skipped
     * in one step (the device would walk them for minutes) */
    long long lim = l.steep ? l.s.h : l.s.w;
    long long u = (long long)(ua + 1);
    if (u < -65536) {
        inter += grad * (double)(-65536 - u);
        u = -65536;
    }
    for (; (double)u <= ub && u < lim + 65536; u++) {
        double fl = floor(inter), fp = inter - fl;
        aa_plot(&l, (double)u, fl, 1 - fp);
        for (int i = 1; i < w; i++)
            aa_plot(&l, (double)u, fl + i, 1);
        aa_plot(&l, (double)u, fl + w, fp);
        inter += grad;
    }
    return GFX_OK;
}

/* ---- BEZIER ----------------------------------------------------------- */

#define FX 24
#define FX_ONE (1LL << FX)

static long long fx_mul(long long a, long long b)
{
    long long p = a * b;
    return p >= 0 ? p >> FX : -((-p + FX_ONE - 1) >> FX); /* floor */
}

static long long binom(int n, int k)
{
    long long r = 1;
    for (int i = 0; i < k; i++)
        r = r * (n - i) / (i + 1);
    return r;
}

/* The polyline's pen: collects unit steps of one direction into a
 * straight run, drawn as one width-1 LINE when the direction changes. */
typedef struct pen {
    gfx_surf s;
    gfx_ink v;
    long long sx, sy, px, py; /* run start, last point */
    int dx, dy, len;
} pen;

static void pen_flush(pen *p)
{
    if (p->len > 1)
        gfx_fw_drawline1(&p->s, p->sx, p->sy, p->px, p->py, p->v);
    else if (p->len == 1)
        gfx_fw_pixel(&p->s, p->px, p->py, p->v);
}

static void pen_to(pen *p, long long x, long long y)
{
    long long dx = x - p->px, dy = y - p->py;
    if (!dx && !dy)
        return;
    if (dx > 1 || dx < -1 || dy > 1 || dy < -1) {
        pen_flush(p);
        gfx_fw_drawline1(&p->s, p->px, p->py, x, y, p->v);
        p->len = 0;
    } else if (p->len > 0 && dx == p->dx && dy == p->dy) {
        p->len++;
    } else {
        pen_flush(p);
        p->sx = p->px, p->sy = p->py;
        p->dx = (int)dx, p->dy = (int)dy;
        p->len = 1;
    }
    p->px = x, p->py = y;
}

gfx_status gfx_bezier(gfx_state *gs, const int64_t *x, const int64_t *y,
                      int n, int32_t c)
{
    if (n < 1 || n > GFX_BEZIER_MAX)
        return GFX_ERR_RANGE;
    long long px[GFX_BEZIER_MAX], py[GFX_BEZIER_MAX], k[GFX_BEZIER_MAX];
    long long x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    for (int i = 0; i < n; i++) {
        px[i] = (long long)hold((double)x[i]);
        py[i] = (long long)hold((double)y[i]);
        if (!i || px[i] < x0)
            x0 = px[i];
        if (!i || px[i] > x1)
            x1 = px[i];
        if (!i || py[i] < y0)
            y0 = py[i];
        if (!i || py[i] > y1)
            y1 = py[i];
        k[i] = binom(n - 1, i);
    }
    /* three steps a pixel of the bounding box's diagonal, 10..2000 */
    long long bw = x1 - x0, bh = y1 - y0;
    long long steps = 2000;
    if (bw < 1000 && bh < 1000)
        steps = 3 * (long long)gfx_isqrt((unsigned long long)(bw * bw + bh * bh));
    if (steps < 10)
        steps = 10;
    if (steps > 2000)
        steps = 2000;
    pen p = {.s = gfx_surf_target(gs), .px = px[0], .py = py[0]};
    p.v = gfx_surf_colour(&p.s, c);
    gfx_fw_pixel(&p.s, px[0], py[0], p.v);
    p.sx = px[0], p.sy = py[0];
    long long tp[GFX_BEZIER_MAX], up[GFX_BEZIER_MAX];
    for (long long st = 1; st <= steps; st++) {
        long long t = (st << FX) / steps, u = FX_ONE - t;
        tp[0] = up[0] = FX_ONE;
        for (int i = 1; i < n; i++) {
            tp[i] = fx_mul(tp[i - 1], t);
            up[i] = fx_mul(up[i - 1], u);
        }
        long long sx = 0, sy = 0;
        for (int i = 0; i < n; i++) {
            long long b = fx_mul(up[n - 1 - i], tp[i]) * k[i];
            sx += b * px[i];
            sy += b * py[i];
        }
        /* rounded to the nearest pixel (an arithmetic shift: floor) */
        long long h = 1LL << (FX - 1);
        long long cx = (sx + h) >= 0 ? (sx + h) >> FX : -((-(sx + h) + FX_ONE - 1) >> FX);
        long long cy = (sy + h) >= 0 ? (sy + h) >> FX : -((-(sy + h) + FX_ONE - 1) >> FX);
        pen_to(&p, cx, cy);
    }
    pen_flush(&p);
    return GFX_OK;
}
