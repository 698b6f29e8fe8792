/* Shared helpers of the gfx tests: read pixels back by index, count them,
 * and an allocator that can be told to fail. */
#ifndef RAYMITE_TEST_GFX_HELPERS_H
#define RAYMITE_TEST_GFX_HELPERS_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <cmocka.h>

#include "gfx.h"

/* The index (0..15, or 0/1 in MODE 1) of pixel (x, y) of buffer b. */
static inline int buf_px(const gfx_state *gs, gfx_buf b, int x, int y)
{
    const uint8_t *row = gs->buf[b] + (size_t)y * (size_t)gs->stride;
    if (gs->bpp == 1)
        return (row[x >> 3] >> (x & 7)) & 1;
    return (x & 1) ? row[x >> 1] >> 4 : row[x >> 1] & 15;
}

static inline int px(const gfx_state *gs, int x, int y)
{
    return buf_px(gs, gs->target, x, y);
}

/* Number of pixels of the write target with index v. */
static inline long count_px(const gfx_state *gs, int v)
{
    long n = 0;
    for (int y = 0; y < gs->vres; y++)
        for (int x = 0; x < gs->hres; x++)
            n += px(gs, x, y) == v;
    return n;
}

/* Allocator failing once `left` reaches 0 (left < 0: never fails). */
typedef struct fail_alloc {
    int left;
    long live;
} fail_alloc;

static inline void *fa_alloc(void *ctx, size_t n)
{
    fail_alloc *fa = ctx;
    if (fa->left == 0)
        return NULL;
    if (fa->left > 0)
        fa->left--;
    void *p = malloc(n);
    if (p)
        fa->live++;
    return p;
}

static inline void fa_release(void *ctx, void *p)
{
    fail_alloc *fa = ctx;
    fa->live--;
    free(p);
}

/* MODE 2 (320 x 240, 4 bpp) state, the raycaster's mode. */
static inline void mode2(gfx_state *gs)
{
    assert_int_equal(gfx_init(gs, NULL), GFX_OK);
    assert_int_equal(gfx_mode(gs, 2), GFX_OK);
}

#endif
