/* FILL: the flood fill. The firmware's scan-line fill (DrawFill.c) paints
 * the 4-connected region of pixels that pass its test, read back as
 * PIXEL() reads them; this is an independent scan-line fill of the same
 * region. It tests every pixel against its value before the fill (a
 * painted pixel is marked visited and never tested again), which is what
 * makes the region independent of the fill colour. */
#include "gfx_paint.h"
#include "internal.h"

#include <string.h>

typedef struct seed {
    uint16_t x, y;
} seed;

typedef struct fill_job {
    gfx_state *gs;
    gfx_surf s;
    uint8_t *seen; /* one bit a pixel: painted (or being painted) */
    seed *stack;
    size_t n, cap;
    bool boundary;  /* the boundary form */
    uint32_t match; /* the start's value, or the boundary colour */
    gfx_ink ink;
    bool oom;
} fill_job;

/* The 24-bit value PIXEL(x, y) reads (MODE 1: the tile's colour). */
static uint32_t read_px(const fill_job *j, int x, int y)
{
    gfx_ink v = gfx_surf_get(&j->s, x, y);
    if (j->s.bpp == 1) {
        const gfx_state *gs = j->gs;
        size_t t = (size_t)(y / gs->tile_h) * (size_t)gs->tiles_x + (size_t)(x / 8);
        return gfx_palette_nominal[v ? gs->tile_fg[t] : gs->tile_bg[t]];
    }
    return gfx_fmt_read(j->s.fmt, v);
}

static bool seen(const fill_job *j, int x, int y)
{
    size_t i = (size_t)y * (size_t)j->s.w + (size_t)x;
    return (j->seen[i >> 3] >> (i & 7)) & 1;
}

/* Whether (x, y) belongs to the region: not painted yet, and its value
 * (untouched, since only painted pixels change) passes the test. */
static bool inside(const fill_job *j, int x, int y)
{
    if (seen(j, x, y))
        return false;
    uint32_t v = read_px(j, x, y);
    return j->boundary ? v != j->match : v == j->match;
}

static void push(fill_job *j, int x, int y)
{
    if (j->oom)
        return;
    if (j->n == j->cap) {
        size_t cap = j->cap ? j->cap * 2 : 1024;
        seed *bigger = j->gs->mem.alloc(j->gs->mem.ctx, cap * sizeof(seed));
        if (!bigger) {
            j->oom = true;
            return;
        }
        if (j->n)
            memcpy(bigger, j->stack, j->n * sizeof(seed));
        if (j->stack)
            j->gs->mem.release(j->gs->mem.ctx, j->stack);
        j->stack = bigger;
        j->cap = cap;
    }
    j->stack[j->n++] = (seed){(uint16_t)x, (uint16_t)y};
}

/* Pushes the first pixel of every run of region pixels in row y between
 * x1 and x2. */
static void seed_row(fill_job *j, int x1, int x2, int y)
{
    if (y < 0 || y >= j->s.h)
        return;
    bool in_run = false;
    for (int x = x1; x <= x2; x++) {
        bool in = inside(j, x, y);
        if (in && !in_run)
            push(j, x, y);
        in_run = in;
    }
}

gfx_status gfx_fill(gfx_state *gs, int x, int y, int32_t c, int32_t boundary)
{
    if (c < 0)
        return GFX_OK;
    fill_job j = {.gs = gs, .s = gfx_surf_of(gs, gs->target)};
    if (x < 0 || y < 0 || x >= j.s.w || y >= j.s.h)
        return GFX_ERR_RANGE;
    uint32_t start = read_px(&j, x, y);
    j.boundary = boundary >= 0;
    j.match = j.boundary ? (uint32_t)boundary : start;
    /* the firmware's two early exits: nothing to replace, or a start on
     * the boundary itself */
    if (j.boundary ? start == (uint32_t)boundary : start == (uint32_t)c)
        return GFX_OK;
    size_t bits = ((size_t)j.s.w * (size_t)j.s.h + 7) / 8;
    j.seen = gs->mem.alloc(gs->mem.ctx, bits);
    if (!j.seen)
        return GFX_ERR_NO_MEMORY;
    memset(j.seen, 0, bits);
    j.s = gfx_surf_target(gs); /* about to draw: marks N drawn */
    j.ink = gfx_surf_colour(&j.s, c);
    push(&j, x, y);
    while (j.n && !j.oom) {
        seed sd = j.stack[--j.n];
        int sy = sd.y, x1 = sd.x, x2 = sd.x;
        if (!inside(&j, x1, sy))
            continue;
        while (x1 > 0 && inside(&j, x1 - 1, sy))
            x1--;
        while (x2 < j.s.w - 1 && inside(&j, x2 + 1, sy))
            x2++;
        for (int k = x1; k <= x2; k++) {
            size_t i = (size_t)sy * (size_t)j.s.w + (size_t)k;
            j.seen[i >> 3] |= (uint8_t)(1u << (i & 7));
            gfx_surf_put(&j.s, k, sy, j.ink);
        }
        seed_row(&j, x1, x2, sy - 1);
        seed_row(&j, x1, x2, sy + 1);
    }
    if (j.stack)
        gs->mem.release(gs->mem.ctx, j.stack);
    gs->mem.release(gs->mem.ctx, j.seen);
    return j.oom ? GFX_ERR_NO_MEMORY : GFX_OK;
}
