/* CIRCLE as the firmware draws it (graphics/Draw.c DrawCircle and the
 * line-by-line ring, studied for which pixels light): the integer
 * midpoint circle with the aspect as a 10-bit fixed-point factor on x,
 * outlines through DrawPixel (clipped), fills and rings through
 * DrawRectangle (clamped onto the surface). The midpoint walk is used in
 * closed form so that only rows near the surface cost anything. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>

/* One midpoint circle: radius r > 0 and the fixed-point aspect asp
 * (aspect * 1024 truncated, as the firmware's int conversion). The walk
 * visits (a, b(a)) for a = 0 .. amax with b(0) = r and, for a >= 1, b(a)
 * the largest b with (2b - 1)^2 < 4 (r^2 - a^2): the midpoint test is
 * exact in integers, so this is the same sequence the loop produces. */
typedef struct mcircle {
    long long r, asp, amax;
} mcircle;

static long long b_of(long long r, long long a)
{
    if (a == 0)
        return r;
    unsigned long long d = 4ull * (unsigned long long)(r * r - a * a);
    unsigned long long s = gfx_isqrt(d);
    unsigned long long m = s * s == d ? s - 1 : s;
    return (long long)((m + 1) / 2);
}

static mcircle mcircle_make(long long r, long long asp)
{
    mcircle c = {r, asp, 0};
    long long lo = 0, hi = r; /* largest a with a <= b(a) */
    while (lo < hi) {
        long long mid = lo + (hi - lo + 1) / 2;
        if (mid <= b_of(r, mid))
            lo = mid;
        else
            hi = mid - 1;
    }
    c.amax = lo;
    return c;
}

/* (v * asp) >> 10 as the firmware computes it (an arithmetic shift). */
static long long scale(long long v, long long asp)
{
    long long p = v * asp;
    return p >= 0 ? p / 1024 : -((-p + 1023) / 1024);
}

/* The steps a in [0, amax] whose b(a) is t: [*lo, *hi], empty if lo > hi.
 * b is non-increasing in a, so two binary searches find it. */
static void steps_on_row(const mcircle *c, long long t, long long *lo,
                         long long *hi)
{
    long long l = 0, h = c->amax; /* first a with b(a) <= t */
    if (b_of(c->r, c->amax) > t) {
        *lo = 1;
        *hi = 0;
        return;
    }
    while (l < h) {
        long long mid = l + (h - l) / 2;
        if (b_of(c->r, mid) <= t)
            h = mid;
        else
            l = mid + 1;
    }
    *lo = l;
    l = *lo;
    h = c->amax; /* last a with b(a) >= t */
    if (b_of(c->r, l) < t) {
        *hi = *lo - 1;
        return;
    }
    while (l < h) {
        long long mid = l + (h - l + 1) / 2;
        if (b_of(c->r, mid) >= t)
            l = mid;
        else
            h = mid - 1;
    }
    *hi = l;
}

/* Half-width of the fill of row offset t (>= 0): the widest of the spans
 * the walk draws on that row, -1 when none. `swapped`: a span drawn
 * right to left still fills (DrawRectangle swaps its corners); the ring's
 * line buffer ignores such spans, and passes false. */
static long long fill_half(const mcircle *c, long long t, bool swapped)
{
    long long h = -1;
    long long lo, hi;
    if (c->r <= 0) { /* one step (0, r) of a ring's inner circle */
        if (t == -c->r)
            h = 0;
        if (t == 0) {
            long long bb = scale(c->r, c->asp);
            if (bb >= 0 || swapped)
                h = llabs(bb) > h ? llabs(bb) : h;
        }
        return h;
    }
    steps_on_row(c, t, &lo, &hi);
    if (lo <= hi) {
        long long aa = scale(hi, c->asp), a0 = scale(lo, c->asp);
        if (swapped)
            h = llabs(aa) > llabs(a0) ? llabs(aa) : llabs(a0);
        else if (aa >= 0)
            h = aa;
        else if (a0 >= 0)
            h = a0;
    }
    if (t <= c->amax) {
        long long bb = scale(b_of(c->r, t), c->asp);
        if (bb >= 0 || swapped) {
            bb = llabs(bb);
            if (bb > h)
                h = bb;
        }
    }
    return h;
}

/* Outline pixels of row offset t at screen row py: DrawPixel at x +- A for
 * the steps on this row and at x +- B for the step a = t. */
static void outline_row(const gfx_surf *s, const mcircle *c, long long x,
                        long long py, long long t, gfx_ink v)
{
    long long lo, hi;
    steps_on_row(c, t, &lo, &hi);
    if (lo <= hi) {
        if (llabs(c->asp) <= 1024) {
            /* |A| grows by at most 1 a step: a solid run */
            long long p = llabs(scale(lo, c->asp)), q = llabs(scale(hi, c->asp));
            long long u = p < q ? p : q, w = p < q ? q : p;
            for (int side = -1; side <= 1; side += 2) {
                long long xa = x + side * u, xb = x + side * w;
                long long l = xa < xb ? xa : xb, r = xa < xb ? xb : xa;
                if (r >= 0 && l < s->w && py >= 0 && py < s->h)
                    gfx_surf_rect(s, (int)(l < 0 ? 0 : l), (int)py,
                                  (int)(r >= s->w ? s->w - 1 : r), (int)py, v);
            }
        } else {
            /* gaps between the pixels: one pixel per step (a circle of
             * radius 10^9 walks about 10^6 steps over 480 rows) */
            for (long long a = lo; a <= hi; a++) {
                long long aa = llabs(scale(a, c->asp));
                if (x + aa >= s->w && x - aa < 0)
                    break; /* both sides off, and moving further */
                gfx_fw_pixel(s, x + aa, py, v);
                gfx_fw_pixel(s, x - aa, py, v);
            }
        }
    }
    if (t <= c->amax) {
        long long bb = llabs(scale(b_of(c->r, t), c->asp));
        gfx_fw_pixel(s, x + bb, py, v);
        gfx_fw_pixel(s, x - bb, py, v);
    }
}

/* Rows of a shape centred on row y with row offsets -r..r: those on the
 * surface, plus up to `off` of those beyond each edge, from the one
 * nearest the centre outwards,
 * which DrawRectangle clamps onto the top and bottom rows. A fill's rows
 * narrow away from the centre, so the nearest one covers the others
 * (off = 1 is exact); a ring's need not: [compat] rings merge RING_OFF
 * rows, so a ring more than that many rows beyond an edge can differ on
 * the edge row. */
#define RING_OFF 4096

typedef void (*row_fn)(const gfx_surf *s, long long py, long long t,
                       void *ctx);

static void each_row(const gfx_surf *s, long long y, long long r,
                     long long off, row_fn fn, void *ctx)
{
    long long top = y - r, bot = y + r;
    long long a = top < 0 ? 0 : top, b = bot > s->h - 1 ? s->h - 1 : bot;
    for (long long py = a; py <= b; py++)
        fn(s, py, py - y, ctx);
    /* rows beyond each edge, from the one nearest the centre outwards */
    long long sides[2][2] = {{top, bot < -1 ? bot : -1},
                             {top > s->h ? top : s->h, bot}};
    for (int k = 0; k < 2; k++) {
        long long lo = sides[k][0], hi = sides[k][1];
        if (lo > hi || off <= 0)
            continue;
        long long c0 = y < lo ? lo : y > hi ? hi : y;
        fn(s, c0, c0 - y, ctx);
        long long n = 1;
        for (long long d = 1; n < off && (c0 - d >= lo || c0 + d <= hi); d++) {
            if (c0 - d >= lo) {
                fn(s, c0 - d, c0 - d - y, ctx);
                n++;
            }
            if (c0 + d <= hi && n < off) {
                fn(s, c0 + d, c0 + d - y, ctx);
                n++;
            }
        }
    }
}

typedef struct fill_ctx {
    mcircle c[2];
    int n;
    long long x;
    gfx_ink v;
} fill_ctx;

static void fill_row(const gfx_surf *s, long long py, long long t, void *vp)
{
    fill_ctx *f = vp;
    long long h = -1;
    for (int i = 0; i < f->n; i++) {
        long long hh = fill_half(&f->c[i], llabs(t), true);
        if (hh > h)
            h = hh;
    }
    if (h >= 0)
        gfx_fw_rect(s, f->x - h, py, f->x + h, py, f->v);
}

typedef struct ring_ctx {
    mcircle outer, inner;
    long long x;
    gfx_ink v;
} ring_ctx;

static void ring_row(const gfx_surf *s, long long py, long long t, void *vp)
{
    ring_ctx *g = vp;
    long long ho = fill_half(&g->outer, llabs(t), false);
    if (ho < 0)
        return;
    long long hi = fill_half(&g->inner, llabs(t), false);
    if (hi < 0) {
        gfx_fw_rect(s, g->x - ho, py, g->x + ho, py, g->v);
    } else if (hi < ho) {
        gfx_fw_rect(s, g->x - ho, py, g->x - hi - 1, py, g->v);
        gfx_fw_rect(s, g->x + hi + 1, py, g->x + ho, py, g->v);
    }
}

typedef struct outline_ctx {
    mcircle c;
    long long x;
    gfx_ink v;
} outline_ctx;

static void outline_fn(const gfx_surf *s, long long py, long long t, void *vp)
{
    outline_ctx *o = vp;
    outline_row(s, &o->c, o->x, py, llabs(t), o->v);
}

/* The firmware converts aspect * 1024 to an int; values that would not
 * fit are held at the int range. */
static long long fixed_aspect(double aspect)
{
    double f = aspect * 1024.0;
    if (f >= 2147483647.0)
        return 2147483647LL;
    if (f <= -2147483648.0)
        return -2147483647LL - 1;
    return (long long)f;
}

/* A filled circle of radius r (> 0 drawn, else nothing) and, for
 * `two`, the one of radius r - 1 merged in (the firmware's fill loop runs
 * once per unit of width, and CIRCLE's default width 1 gives two). */
static void filled(const gfx_surf *s, long long x, long long y, long long r,
                   int runs, double aspect, gfx_ink v)
{
    fill_ctx f;
    f.n = 0;
    f.x = x;
    f.v = v;
    long long asp = fixed_aspect(aspect);
    for (int i = 0; i < runs && r - i > 0; i++)
        f.c[f.n++] = mcircle_make(r - i, asp);
    if (f.n)
        each_row(s, y, r, 1, fill_row, &f);
}

gfx_status gfx_circle(gfx_state *gs, int x, int y, int r, int lw,
                      double aspect, int32_t c, int32_t fill)
{
    if (lw < 0 || lw > 100 || !isfinite(aspect))
        return GFX_ERR_RANGE;
    /* [compat] radii beyond 2^30 (far past any screen) are drawn as 2^30,
     * which keeps the walk's squares inside 64 bits */
    if (r > (1 << 30))
        r = 1 << 30;
    gfx_surf s = gfx_surf_target(gs);
    gfx_ink vc = gfx_surf_colour(&s, c);
    if (lw > 1) {
        if (fill >= 0) {
            /* a disc in the outline colour, then one of the fill colour
             * inside, its aspect chosen to keep the border lw wide */
            filled(&s, x, y, r, 1, aspect, vc);
            if ((long long)r - lw > 0) {
                double a2 = (aspect * r - lw) / (double)(r - lw);
                filled(&s, x, y, (long long)r - lw, 1, a2,
                       gfx_surf_colour(&s, fill));
            }
            return GFX_OK;
        }
        /* the ring: the outer disc's spans minus the inner disc's, row by
         * row; a zero inner radius divides by zero on the device (the
         * fixed-point aspect saturates), which only matters for the one
         * centre pixel the inner step (0, 0) clears either way */
        long long r2 = r, r1 = (long long)r - lw;
        if (r2 < 0)
            return GFX_OK;
        ring_ctx g;
        g.x = x;
        g.v = vc;
        double a2 = r1 != 0 ? (aspect * (double)r2 - lw) / (double)r1
                            : (aspect * (double)r2 - lw >= 0 ? INFINITY : -INFINITY);
        g.outer = (mcircle){r2, fixed_aspect(aspect), 0};
        g.outer = r2 > 0 ? mcircle_make(r2, g.outer.asp) : g.outer;
        g.inner = (mcircle){r1, fixed_aspect(a2), 0};
        if (r1 > 0)
            g.inner = mcircle_make(r1, g.inner.asp);
        each_row(&s, y, r2, RING_OFF, ring_row, &g);
        return GFX_OK;
    }
    if (fill >= 0)
        filled(&s, x, y, r, lw + 1, aspect, gfx_surf_colour(&s, fill));
    if (c != fill && lw == 1 && r > 0) {
        outline_ctx o = {mcircle_make(r, fixed_aspect(aspect)), x, vc};
        each_row(&s, y, r, 0, outline_fn, &o);
    }
    return GFX_OK;
}
