/* tri_save.c - TRIANGLE SAVE / RESTORE: the pixels of a triangle (the
 * firmware's fill spans, or for collinear corners its line between the
 * extremes) kept in a BLIT buffer and put back later. */
#include "gfx_blit.h"
#include "internal.h"

#include <stdlib.h>
#include <string.h>

/* The record in the buffer: the marked box, a bit a pixel of it (row by
 * row), then the stored value of each marked pixel in that order. */
typedef struct tri_rec {
    int x0, y0, w, h;
    size_t n;
} tri_rec;

typedef struct mark_ctx {
    const gfx_surf *m;
} mark_ctx;

static void mark_row(void *ctx, long long y, long long lo, long long hi)
{
    const gfx_surf *m = ((mark_ctx *)ctx)->m;
    if (hi < 0 || lo >= m->w)
        return;
    gfx_surf_rect(m, (int)(lo < 0 ? 0 : lo), (int)y, (int)(hi >= m->w ? m->w - 1 : hi),
                  (int)y, 1);
}

static long long lim(int v)
{
    return v > 1000000000 ? 1000000000 : v < -1000000000 ? -1000000000 : v;
}

gfx_status gfx_triangle_save(gfx_blits *bl, gfx_state *gs, int n, int ix0, int iy0,
                             int ix1, int iy1, int ix2, int iy2)
{
    if (n < 1 || n > GFX_BLITS)
        return GFX_ERR_RANGE;
    if (bl->b[n].p)
        return GFX_ERR_SPRITE_IN_USE;
    gfx_surf s = gfx_surf_of(gs, gs->target);
    /* which pixels: marked on a scratch surface of the target's size */
    gfx_surf m = {.w = s.w, .h = s.h, .stride = s.w, .bpp = 8, .fmt = GFX_FMT_332};
    m.p = calloc((size_t)s.w * (size_t)s.h, 1);
    if (!m.p)
        return GFX_ERR_NO_MEMORY;
    long long x0 = lim(ix0), y0 = lim(iy0), x1 = lim(ix1), y1 = lim(iy1), x2 = lim(ix2),
              y2 = lim(iy2);
    if (x0 * (y1 - y2) + x1 * (y2 - y0) + x2 * (y0 - y1) == 0) {
        /* collinear: the line from the topmost to the bottommost corner */
        long long ax = x0, ay = y0, bx = x0, by = y0;
        long long px[3] = {x0, x1, x2}, py[3] = {y0, y1, y2};
        for (int i = 1; i < 3; i++) {
            if (py[i] < ay) {
                ay = py[i];
                ax = px[i];
            }
            if (py[i] >= by) {
                by = py[i];
                bx = px[i];
            }
        }
        gfx_fw_drawline1(&m, ax, ay, bx, by, 1);
    } else {
        mark_ctx mc = {&m};
        if (gfx_tri_spans(&gs->mem, m.h, x0, y0, x1, y1, x2, y2, mark_row, &mc)) {
            free(m.p);
            return GFX_ERR_NO_MEMORY;
        }
    }
    int bx0 = m.w, by0 = m.h, bx1 = -1, by1 = -1;
    size_t count = 0;
    for (int y = 0; y < m.h; y++)
        for (int x = 0; x < m.w; x++)
            if (m.p[(size_t)y * m.w + x]) {
                count++;
                bx0 = x < bx0 ? x : bx0;
                bx1 = x > bx1 ? x : bx1;
                by0 = y < by0 ? y : by0;
                by1 = y > by1 ? y : by1;
            }
    tri_rec r = {bx0, by0, count ? bx1 - bx0 + 1 : 0, count ? by1 - by0 + 1 : 0, count};
    size_t bits = ((size_t)r.w * r.h + 7) / 8;
    uint8_t *p = calloc(1, sizeof r + bits + count * sizeof(uint32_t));
    if (!p) {
        free(m.p);
        return GFX_ERR_NO_MEMORY;
    }
    memcpy(p, &r, sizeof r);
    uint8_t *mask = p + sizeof r;
    uint8_t *vals = mask + bits;
    size_t k = 0, i = 0;
    for (int y = 0; y < r.h; y++)
        for (int x = 0; x < r.w; x++, i++)
            if (m.p[(size_t)(r.y0 + y) * m.w + r.x0 + x]) {
                mask[i / 8] |= (uint8_t)(1u << (i % 8));
                uint32_t v = gfx_surf_get(&s, r.x0 + x, r.y0 + y);
                memcpy(vals + k++ * sizeof v, &v, sizeof v);
            }
    free(m.p);
    gfx_blit_install(bl, n, 0, 0, p);
    bl->b[n].tri = true;
    return GFX_OK;
}

gfx_status gfx_triangle_restore(gfx_blits *bl, gfx_state *gs, int n)
{
    if (n < 1 || n > GFX_BLITS)
        return GFX_ERR_RANGE;
    if (!bl->b[n].p)
        return GFX_ERR_SPRITE_NOT_IN_USE;
    if (!bl->b[n].tri)
        return GFX_ERR_BAD_BUFFER;
    const uint8_t *p = bl->b[n].p;
    tri_rec r;
    memcpy(&r, p, sizeof r);
    const uint8_t *mask = p + sizeof r;
    const uint8_t *vals = mask + ((size_t)r.w * r.h + 7) / 8;
    gfx_surf s = gfx_surf_target(gs);
    size_t k = 0, i = 0;
    for (int y = 0; y < r.h; y++)
        for (int x = 0; x < r.w; x++, i++)
            if (mask[i / 8] >> (i % 8) & 1) {
                uint32_t v;
                memcpy(&v, vals + k++ * sizeof v, sizeof v);
                gfx_surf_put(&s, r.x0 + x, r.y0 + y, v); /* clipped */
            }
    return gfx_blit_close(bl, n);
}
