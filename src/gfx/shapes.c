/* RBOX and TRIANGLE as the firmware draws them (graphics/Draw.c DrawRBox,
 * DrawTriangle and its scan-line edge walk, studied for which pixels
 * light). Fills go through the clamping rectangle, outlines through
 * DrawPixel or the firmware's width-1 line, as there. */
#include "internal.h"

#include <limits.h>
#include <stdlib.h>

gfx_status gfx_rbox(gfx_state *gs, int x, int y, int w, int h, int radius,
                    int32_t c, int32_t fill)
{
    if (radius < 0 || radius > 100)
        return GFX_ERR_RANGE;
    if (w == 0 || h == 0)
        return GFX_OK;
    gfx_surf s = gfx_surf_target(gs);
    gfx_ink vc = gfx_surf_colour(&s, c);
    long long x1 = x, y1 = y;
    long long x2 = (long long)x + w + (w > 0 ? -1 : 1);
    long long y2 = (long long)y + h + (h > 0 ? -1 : 1);
    if (x2 < x1) {
        long long t = x1;
        x1 = x2;
        x2 = t;
    }
    if (y2 < y1) {
        long long t = y1;
        y1 = y2;
        y2 = t;
    }
    /* the corners' radius is at most half the shorter side */
    long long r = radius, maxr = (x2 - x1) / 2;
    if ((y2 - y1) / 2 < maxr)
        maxr = (y2 - y1) / 2;
    if (r > maxr)
        r = maxr;
    if (r < 1) { /* a plain box: fill one pixel in, then the four sides */
        if (fill >= 0)
            gfx_fw_rect(&s, x1 + 1, y1 + 1, x2 - 1, y2 - 1,
                        gfx_surf_colour(&s, fill));
        gfx_fw_rect(&s, x1, y1, x2, y1, vc);
        gfx_fw_rect(&s, x1, y2, x2, y2, vc);
        gfx_fw_rect(&s, x1, y1, x1, y2, vc);
        gfx_fw_rect(&s, x2, y1, x2, y2, vc);
        return GFX_OK;
    }
    /* The corner arcs: a midpoint walk of the first octant (it steps
     * before it draws, so (0, r) itself is never drawn); with a fill, each
     * step fills four rows across the box instead of eight pixels. */
    for (int pass = fill >= 0 ? 0 : 1; pass < 2; pass++) {
        gfx_ink vf = pass == 0 ? gfx_surf_colour(&s, fill) : vc;
        long long f = 1 - r, ddx = 1, ddy = -2 * r, xx = 0, yy = r;
        while (xx < yy) {
            if (f >= 0) {
                yy--;
                ddy += 2;
                f += ddy;
            }
            xx++;
            ddx += 2;
            f += ddx;
            if (pass == 0) {
                gfx_fw_rect(&s, x2 + xx - r - 1, y2 + yy - r, x1 - xx + r + 1, y2 + yy - r, vf);
                gfx_fw_rect(&s, x2 + yy - r - 1, y2 + xx - r, x1 - yy + r + 1, y2 + xx - r, vf);
                gfx_fw_rect(&s, x2 + xx - r - 1, y1 - yy + r, x1 - xx + r + 1, y1 - yy + r, vf);
                gfx_fw_rect(&s, x2 + yy - r - 1, y1 - xx + r, x1 - yy + r + 1, y1 - xx + r, vf);
            } else {
                gfx_fw_pixel(&s, x2 + xx - r, y2 + yy - r, vf);
                gfx_fw_pixel(&s, x2 + yy - r, y2 + xx - r, vf);
                gfx_fw_pixel(&s, x1 - xx + r, y2 + yy - r, vf);
                gfx_fw_pixel(&s, x1 - yy + r, y2 + xx - r, vf);
                gfx_fw_pixel(&s, x2 + xx - r, y1 - yy + r, vf);
                gfx_fw_pixel(&s, x2 + yy - r, y1 - xx + r, vf);
                gfx_fw_pixel(&s, x1 - xx + r, y1 - yy + r, vf);
                gfx_fw_pixel(&s, x1 - yy + r, y1 - xx + r, vf);
            }
        }
        if (pass == 0) /* the middle band, then the outline over it */
            gfx_fw_rect(&s, x1 + 1, y1 + r, x2 - 1, y2 - r, vf);
    }
    gfx_fw_rect(&s, x1 + r - 1, y1, x2 - r + 1, y1, vc); /* top */
    gfx_fw_rect(&s, x1 + r - 1, y2, x2 - r + 1, y2, vc); /* bottom */
    gfx_fw_rect(&s, x1, y1 + r, x1, y2 - r, vc);         /* left */
    gfx_fw_rect(&s, x2, y1 + r, x2, y2 - r, vc);         /* right */
    return GFX_OK;
}

/* ---- TRIANGLE ----------------------------------------------------------
 * The fill spans come from an edge walk of its own (not the LINE walk):
 * each edge is walked from its lower end (larger y) up to the other with
 * the error term starting at half the major distance, and every point
 * widens its row's [xmin, xmax]. In closed form: on a shallow edge, after
 * k x-steps the walk has climbed m(k) = max(0, ceil((k dy - h) / dx))
 * rows (h = dx / 2, rounded down); on a steep one row j holds the single
 * x-step count max(0, ceil((j dx - h) / dy)), h = dy / 2. */
typedef struct spans {
    long long y0, n; /* rows y0 .. y0 + n - 1 (all on the surface) */
    long long *lo, *hi;
} spans;

static void widen(spans *sp, long long y, long long xa, long long xb)
{
    if (y < sp->y0 || y >= sp->y0 + sp->n)
        return;
    long long i = y - sp->y0;
    long long l = xa < xb ? xa : xb, h = xa < xb ? xb : xa;
    if (l < sp->lo[i])
        sp->lo[i] = l;
    if (h > sp->hi[i])
        sp->hi[i] = h;
}

static void edge(spans *sp, long long x1, long long y1, long long x2,
                 long long y2, long long vres)
{
    if (y1 == y2) {
        if (y1 >= 0 && y1 < vres)
            widen(sp, y1, x1, x2);
        return;
    }
    if (x1 == x2) {
        long long a = y1 < y2 ? y1 : y2, b = y1 < y2 ? y2 : y1;
        for (long long y = a < sp->y0 ? sp->y0 : a;
             y <= b && y < sp->y0 + sp->n; y++)
            widen(sp, y, x1, x1);
        return;
    }
    if (y1 > y2) { /* (x2, y2) is the lower end: the walk starts there */
        long long t = y1;
        y1 = y2;
        y2 = t;
        t = x1;
        x1 = x2;
        x2 = t;
    }
    long long dx = llabs(x1 - x2), dy = y2 - y1;
    int sx = x2 < x1 ? 1 : -1; /* towards (x1, y1) */
    /* rows y2 - j for j = 0 .. dy; only those on the span table matter */
    long long jlo = y2 - (sp->y0 + sp->n - 1), jhi = y2 - sp->y0;
    if (jlo < 0)
        jlo = 0;
    if (jhi > dy)
        jhi = dy;
    if (dx > dy) {
        long long h = dx / 2;
        for (long long j = jlo; j <= jhi; j++) {
            /* steps k with m(k) = j: from first(j) to first(j + 1) - 1 */
            long long ka = j == 0 ? 0 : gfx_floor_muldiv(j - 1, dx, h + dy, dy);
            long long kb = gfx_floor_muldiv(j, dx, h + dy, dy) - 1;
            if (kb > dx)
                kb = dx;
            if (ka > kb)
                continue;
            widen(sp, y2 - j, x2 + sx * ka, x2 + sx * kb);
        }
    } else {
        long long h = dy / 2;
        for (long long j = jlo; j <= jhi; j++) {
            long long m = gfx_floor_muldiv(j, dx, dy - 1 - h, dy);
            widen(sp, y2 - j, x2 + sx * m, x2 + sx * m);
        }
    }
}

int gfx_tri_spans(const ray_alloc *mem, int surf_h, long long a0, long long b0,
                  long long a1, long long b1, long long a2, long long b2,
                  void (*row)(void *ctx, long long y, long long lo, long long hi),
                  void *ctx)
{
#define SWAP_PT(a, b, p, q)                                                    \
    do {                                                                       \
        long long t_ = a;                                                      \
        a = b;                                                                 \
        b = t_;                                                                \
        t_ = p;                                                                \
        p = q;                                                                 \
        q = t_;                                                                \
    } while (0)
    if (b0 > b2)
        SWAP_PT(b0, b2, a0, a2);
    if (b0 > b1)
        SWAP_PT(b0, b1, a0, a1);
    if (b1 > b2)
        SWAP_PT(b1, b2, a1, a2);
#undef SWAP_PT
    long long ymin = b0 < 0 ? 0 : b0, ymax = b2 >= surf_h ? surf_h - 1 : b2;
    if (ymin >= surf_h || ymax < 0)
        return 0;
    spans sp;
    sp.y0 = ymin;
    sp.n = ymax - ymin + 1;
    sp.lo = mem->alloc(mem->ctx, (size_t)sp.n * 2 * sizeof(long long));
    if (!sp.lo)
        return -1;
    sp.hi = sp.lo + sp.n;
    for (long long i = 0; i < sp.n; i++) {
        sp.lo[i] = LLONG_MAX;
        sp.hi[i] = LLONG_MIN;
    }
    edge(&sp, a0, b0, a1, b1, surf_h);
    edge(&sp, a1, b1, a2, b2, surf_h);
    edge(&sp, a2, b2, a0, b0, surf_h);
    for (long long i = 0; i < sp.n; i++)
        if (sp.hi[i] >= sp.lo[i])
            row(ctx, sp.y0 + i, sp.lo[i], sp.hi[i]);
    mem->release(mem->ctx, sp.lo);
    return 0;
}

typedef struct fill_ctx {
    const gfx_surf *s;
    gfx_ink v;
} fill_ctx;

static void fill_row(void *ctx, long long y, long long lo, long long hi)
{
    fill_ctx *f = ctx;
    gfx_fw_rect(f->s, lo, y, hi, y, f->v);
}

static long long lim(int v)
{
    return v > 1000000000 ? 1000000000 : v < -1000000000 ? -1000000000 : v;
}

gfx_status gfx_triangle(gfx_state *gs, int ix0, int iy0, int ix1, int iy1,
                        int ix2, int iy2, int32_t c, int32_t fill)
{
    gfx_surf s = gfx_surf_target(gs);
    gfx_ink vc = gfx_surf_colour(&s, c);
    /* [compat] corners are held within +-10^9 (the binder's coordinate
     * range), which keeps the collinearity products inside 64 bits */
    long long x0 = lim(ix0), y0 = lim(iy0), x1 = lim(ix1), y1 = lim(iy1),
              x2 = lim(ix2), y2 = lim(iy2);
#define SWAP_PT(a, b, p, q)                                                    \
    do {                                                                       \
        long long t_ = a;                                                      \
        a = b;                                                                 \
        b = t_;                                                                \
        t_ = p;                                                                \
        p = q;                                                                 \
        q = t_;                                                                \
    } while (0)
    /* collinear points: one line between the extremes in y */
    if (x0 * (y1 - y2) + x1 * (y2 - y0) + x2 * (y0 - y1) == 0) {
        if (y0 > y2)
            SWAP_PT(y0, y2, x0, x2);
        if (y0 > y1)
            SWAP_PT(y0, y1, x0, x1);
        if (y1 > y2)
            SWAP_PT(y1, y2, x1, x2);
        gfx_fw_drawline1(&s, x0, y0, x2, y2, vc);
        return GFX_OK;
    }
    if (fill >= 0) {
        fill_ctx fc = {&s, gfx_surf_colour(&s, fill)};
        if (gfx_tri_spans(&gs->mem, s.h, x0, y0, x1, y1, x2, y2, fill_row, &fc))
            return GFX_ERR_NO_MEMORY;
    }
#undef SWAP_PT
    gfx_fw_drawline1(&s, x0, y0, x1, y1, vc);
    gfx_fw_drawline1(&s, x1, y1, x2, y2, vc);
    gfx_fw_drawline1(&s, x2, y2, x0, y0, vc);
    return GFX_OK;
}
