/* Shared fixtures for the engine tests; see helpers.h. */
#include "helpers.h"

#include <stdlib.h>
#include <string.h>

#define GUARD 64
#define GUARD_BYTE 0xA5

static void *mem_alloc(void *ctx, size_t n)
{
    test_mem *m = ctx;
    if (m->fail_after >= 0 && m->allocs >= m->fail_after)
        return NULL;
    void *p = malloc(n);
    if (p) {
        m->live++;
        m->allocs++;
    }
    return p;
}

static void mem_release(void *ctx, void *p)
{
    test_mem *m = ctx;
    assert_non_null(p);
    m->live--;
    free(p);
}

ray_alloc test_alloc(test_mem *m)
{
    m->live = 0;
    m->allocs = 0;
    m->fail_after = -1;
    return (ray_alloc){mem_alloc, mem_release, m};
}

test_fb test_fb_new(int w, int h, uint8_t fill)
{
    test_fb t;
    int stride = (w + 1) / 2;
    t.size = (size_t)stride * h;
    t.block = malloc(t.size + 2 * GUARD);
    assert_non_null(t.block);
    memset(t.block, GUARD_BYTE, GUARD);
    memset(t.block + GUARD, fill, t.size);
    memset(t.block + GUARD + t.size, GUARD_BYTE, GUARD);
    t.fb = (ray_fb){t.block + GUARD, w, h, stride};
    return t;
}

void test_fb_free(test_fb *t)
{
    free(t->block);
}

void test_fb_check_guards(const test_fb *t)
{
    for (int i = 0; i < GUARD; i++) {
        assert_int_equal(t->block[i], GUARD_BYTE);
        assert_int_equal(t->block[GUARD + t->size + i], GUARD_BYTE);
    }
}

int test_px(const ray_fb *fb, int x, int y)
{
    uint8_t b = fb->pixels[(size_t)y * fb->stride + (x >> 1)];
    return (x & 1) ? b >> 4 : b & 15;
}

typedef struct rows_ctx {
    const char *const *rows;
} rows_ctx;

static int get_row(void *ctx, int r, const char **chars)
{
    const rows_ctx *c = ctx;
    *chars = c->rows[r];
    return (int)strlen(c->rows[r]);
}

void test_map(ray_state *st, int w, int h, const char *const *rows)
{
    rows_ctx c = {rows};
    assert_int_equal(ray_map_rows(st, w, h, h, get_row, &c, NULL), RAY_OK);
}

static int hex(char c)
{
    return c <= '9' ? c - '0' : (c | 32) - 'a' + 10;
}

void test_image_set(test_images *t, int n, int w, int h, const char *pixels)
{
    assert_true((size_t)w * h <= 2 * sizeof t->data[n]);
    assert_int_equal(strlen(pixels), (size_t)w * h);
    memset(t->data[n], 0, sizeof t->data[n]);
    for (long i = 0; i < (long)w * h; i++)
        t->data[n][i >> 1] |= (uint8_t)(hex(pixels[i]) << ((i & 1) * 4));
    t->img[n] = (ray_image){w, h, t->data[n]};
}

static bool get_image(void *ctx, int n, ray_image *out)
{
    test_images *t = ctx;
    if (n < 1 || n > RAY_MAX_BUFFERS || !t->img[n].pixels)
        return false;
    *out = t->img[n];
    return true;
}

ray_sprite_src test_sprite_src(test_images *t, int transparent)
{
    return (ray_sprite_src){get_image, t, transparent};
}

void test_snap(const ray_state *st, test_snapshot *out)
{
    memcpy(&out->st, st, sizeof *st);
    out->cells_len = st->cells ? (size_t)(st->map_w + 2) * (st->map_h + 2) : 0;
    if (out->cells_len)
        memcpy(out->cells, st->cells, out->cells_len);
}

void test_assert_unchanged(const ray_state *st, const test_snapshot *before)
{
    assert_memory_equal(st, &before->st, sizeof *st);
    if (before->cells_len)
        assert_memory_equal(st->cells, before->cells, before->cells_len);
}
