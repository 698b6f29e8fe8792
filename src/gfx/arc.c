/* ARC and POLYGON as the firmware draws them (graphics/Draw.c cmd_arc,
 * graphics/DrawFill.c polygon / fill_end_fill, studied for which pixels
 * light): ARC tests every pixel of the ring's rows against the sector by a
 * float atan2 in whole degrees; POLYGON fills by float scan lines (or as
 * triangles for three and four corners) and outlines with width-1 lines.
 * Fills go through the clamping rectangle, as there. */
#include "internal.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>

/* ---- ARC ------------------------------------------------------------------ */
typedef struct arc_ctx {
    long long x, y, r1, r2;
    int start, end; /* 0..359, end > start (end may exceed 359) */
    gfx_ink v;
} arc_ctx;

/* The whole-degree angle of (dx, dy), clockwise from straight up. */
static int degrees(long long dx, long long dy)
{
    float a = atan2f((float)dx, (float)-dy) * 57.29577951f;
    if (a < 0)
        a += 360.0f;
    return (int)a;
}

static bool deg_in(const arc_ctx *c, int d)
{
    if (d < c->start)
        d += 360;
    return d >= c->start && d <= c->end;
}

static bool in_sector(const arc_ctx *c, long long px, long long py)
{
    long long dx = px - c->x, dy = py - c->y;
    if (dx == 0 && dy == 0)
        return true;
    return deg_in(c, degrees(dx, dy));
}

/* Columns of the part of a row beyond the screen walked one by one; past
 * them a pixel's angle moves by under 1/16 degree a column, so every
 * whole degree between the ends is some pixel's. */
#define ARC_NEAR 1024

/* Whether any pixel of row py, columns a..b (all off the screen on one
 * side of it, `near_end` the column next to the screen), is in the
 * sector. */
static bool any_in(const arc_ctx *c, long long py, long long a, long long b,
                   bool near_is_b)
{
    long long n = b - a + 1;
    long long walk = n < ARC_NEAR ? n : ARC_NEAR;
    for (long long k = 0; k < walk; k++) {
        long long px = near_is_b ? b - k : a + k;
        if (in_sector(c, px, py))
            return true;
    }
    if (n <= walk)
        return false;
    long long fa = near_is_b ? a : a + walk, fb = near_is_b ? b - walk : b;
    if (in_sector(c, fa, py) || in_sector(c, fb, py))
        return true;
    if (fb - fa < 2)
        return false;
    /* the interior holds no centre column, so its angle is monotone */
    int d0 = degrees(fa + 1 - c->x, py - c->y);
    int d1 = degrees(fb - 1 - c->x, py - c->y);
    for (int d = d0 < d1 ? d0 : d1; d <= (d0 < d1 ? d1 : d0); d++)
        if (deg_in(c, d))
            return true;
    return false;
}

/* One side of one row, columns xs..xe scanned left to right in runs. */
static void arc_span(const gfx_surf *s, const arc_ctx *c, long long py,
                     long long xs, long long xe)
{
    if (xs > xe)
        return;
    if (xs < 0 && any_in(c, py, xs, xe < -1 ? xe : -1, true))
        gfx_fw_rect(s, -1, py, -1, py, c->v); /* clamps onto column 0 */
    if (xe >= s->w && any_in(c, py, xs > s->w ? xs : s->w, xe, false))
        gfx_fw_rect(s, s->w, py, s->w, py, c->v);
    long long a = xs < 0 ? 0 : xs, b = xe >= s->w ? s->w - 1 : xe;
    long long run = -1;
    for (long long px = a; px <= b; px++) {
        if (in_sector(c, px, py)) {
            if (run < 0)
                run = px;
        } else if (run >= 0) {
            gfx_fw_rect(s, run, py, px - 1, py, c->v);
            run = -1;
        }
    }
    if (run >= 0)
        gfx_fw_rect(s, run, py, b, py, c->v);
}

static void arc_row(const gfx_surf *s, const arc_ctx *c, long long py)
{
    long long dy = py - c->y, dy2 = dy * dy;
    long long dxo = (long long)sqrtf((float)(c->r2 * c->r2 - dy2));
    long long dxi = c->r1 * c->r1 > dy2
                        ? (long long)sqrtf((float)(c->r1 * c->r1 - dy2))
                        : 0;
    arc_span(s, c, py, c->x - dxo, c->x - dxi);
    arc_span(s, c, py, c->x + dxi, c->x + dxo);
}

/* Rows beyond the top and bottom edges visited nearest first, at most
 * this many a side: [compat] an arc further off than that can differ on
 * the edge row it clamps onto. */
#define ARC_OFF 1024

gfx_status gfx_arc(gfx_state *gs, int x, int y, int r1, int r2, int a1,
                   int a2, int32_t colour)
{
    if (r2 < r1 || a1 < 0 || a1 > 359 || a2 < 0 || a2 > 359 || a1 == a2)
        return GFX_ERR_RANGE;
    gfx_surf s = gfx_surf_target(gs);
    arc_ctx c = {x, y, r1, r2, a1, a2 < a1 ? a2 + 360 : a2,
                 gfx_surf_colour(&s, colour)};
    if (c.r2 > (1 << 30)) /* [compat] as CIRCLE */
        c.r2 = 1 << 30;
    if (c.r1 > c.r2)
        c.r1 = c.r2;
    long long top = c.y - c.r2, bot = c.y + c.r2;
    for (long long py = top < 0 ? 0 : top; py <= bot && py < s.h; py++)
        arc_row(&s, &c, py);
    long long n = 0;
    for (long long py = (bot < -1 ? bot : -1); py >= top && n < ARC_OFF; py--, n++)
        arc_row(&s, &c, py);
    n = 0;
    for (long long py = (top > s.h ? top : s.h); py <= bot && n < ARC_OFF; py++, n++)
        arc_row(&s, &c, py);
    return GFX_OK;
}

/* ---- POLYGON -------------------------------------------------------------- */
/* The firmware's scan-line fill of a closed vertex list (the last vertex
 * repeats the first): rows ymin .. ymax - 1, each edge crossing a row
 * where one end is above it and the other on or below, the crossing's x
 * in floats, spans from (int)(x + 1) to (int)x' between pairs. */
static gfx_status scan_fill(gfx_state *gs, const gfx_surf *s, const float *px,
                            const float *py, int nv, long long ymin,
                            long long ymax, gfx_ink vf)
{
    float *node = gs->mem.alloc(gs->mem.ctx, (size_t)nv * sizeof(float));
    if (!node)
        return GFX_ERR_NO_MEMORY;
    /* rows on the screen, then those beyond each edge nearest first (they
     * clamp onto the edge row), at most ARC_OFF of them */
    long long lo = ymin < 0 ? 0 : ymin, hi = ymax - 1 >= s->h ? s->h - 1 : ymax - 1;
    for (int pass = 0; pass < 3; pass++) {
        long long a, b, step;
        if (pass == 0) {
            a = lo;
            b = hi;
            step = 1;
        } else if (pass == 1) {
            a = ymax - 1 < -1 ? ymax - 1 : -1;
            b = ymin;
            step = -1;
        } else {
            a = ymin > s->h ? ymin : s->h;
            b = ymax - 1;
            step = 1;
        }
        long long count = 0;
        for (long long y = a; step > 0 ? y <= b : y >= b; y += step) {
            if (pass && ++count > ARC_OFF)
                break;
            float yf = (float)y;
            int nodes = 0;
            for (int i = 0; i < nv; i++) {
                int j = (i + 1) % nv;
                float y0 = py[i], y1 = py[j];
                if (y1 - y0 == 0.0f)
                    continue;
                if ((y0 < yf && y1 >= yf) || (y1 < yf && y0 >= yf))
                    node[nodes++] = px[i] + (yf - y0) * (px[j] - px[i]) / (y1 - y0);
            }
            for (int i = 1; i < nodes; i++) { /* insertion sort */
                float t = node[i];
                int j = i;
                while (j > 0 && node[j - 1] > t) {
                    node[j] = node[j - 1];
                    j--;
                }
                node[j] = t;
            }
            for (int i = 0; i + 1 < nodes; i += 2) {
                double xs = (double)node[i] + 1.0, xe = (double)node[i + 1];
                /* (int) conversions, held within the long long range */
                long long ia = xs > 4e18 ? (long long)4e18 : xs < -4e18 ? (long long)-4e18 : (long long)(float)xs;
                long long ib = xe > 4e18 ? (long long)4e18 : xe < -4e18 ? (long long)-4e18 : (long long)xe;
                if (ia <= ib)
                    gfx_fw_rect(s, ia, y, ib, y, vf);
            }
        }
    }
    gs->mem.release(gs->mem.ctx, node);
    return GFX_OK;
}

/* (int) of a float coordinate, held within +-10^9. */
static int coord_of(float f)
{
    if (!(f == f))
        return 0;
    if (f > 1e9f)
        return 1000000000;
    if (f < -1e9f)
        return -1000000000;
    return (int)f;
}

gfx_status gfx_polygon_fill(gfx_state *gs, const float *x, const float *y,
                            int n, int32_t c, int32_t f)
{
    if (n < 1)
        return GFX_OK;
    gfx_surf s = gfx_surf_target(gs);
    size_t bytes = ((size_t)n + 1) * sizeof(float);
    float *px = gs->mem.alloc(gs->mem.ctx, 2 * bytes);
    if (!px)
        return GFX_ERR_NO_MEMORY;
    float *py = px + n + 1;
    /* the y range in whole pixels: truncated, and starting from 0 for the
     * bottom (the firmware's running maximum starts at 0) */
    long long ymin = 1000000, ymax = 0;
    int nv = 0;
    for (int i = 0; i < n; i++) {
        px[nv] = x[i];
        py[nv] = y[i];
        long long yi = coord_of(y[i]);
        if (yi > ymax)
            ymax = yi;
        if (yi < ymin)
            ymin = yi;
        nv++;
    }
    if (py[nv - 1] != py[0] || px[nv - 1] != px[0]) { /* close it */
        px[nv] = px[0];
        py[nv] = py[0];
        nv++;
    }
    gfx_status st = GFX_OK;
    gfx_ink vc = gfx_surf_colour(&s, c);
    if (nv > 5) {
        st = scan_fill(gs, &s, px, py, nv, ymin, ymax, gfx_surf_colour(&s, f));
        if (st == GFX_OK)
            for (int i = 0; i < nv; i++) {
                int j = (i + 1) % nv;
                gfx_fw_drawline1(&s, coord_of(px[i] + 0.5f), coord_of(py[i] + 0.5f),
                                 coord_of(px[j] + 0.5f), coord_of(py[j] + 0.5f), vc);
            }
    } else if (nv == 5) { /* four corners: two triangles, then the sides */
        int q[10];
        for (int i = 0; i < 5; i++) {
            q[2 * i] = coord_of(px[i]);
            q[2 * i + 1] = coord_of(py[i]);
        }
        st = gfx_triangle(gs, q[0], q[1], q[2], q[3], q[4], q[5], f, f);
        if (st == GFX_OK)
            st = gfx_triangle(gs, q[0], q[1], q[4], q[5], q[6], q[7], f, f);
        if (st == GFX_OK && f != c)
            for (int i = 0; i < 4; i++)
                gfx_fw_drawline1(&s, q[2 * i], q[2 * i + 1], q[2 * i + 2],
                                 q[2 * i + 3], vc);
    } else if (nv >= 3) {
        st = gfx_triangle(gs, coord_of(px[0]), coord_of(py[0]), coord_of(px[1]),
                          coord_of(py[1]), coord_of(px[2]), coord_of(py[2]), c, f);
    }
    gs->mem.release(gs->mem.ctx, px);
    return st;
}
