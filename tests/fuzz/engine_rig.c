/* The engine fuzzer's instruments (engine_rig.h): argument decoding, the
 * tracking allocation hooks, exact-size sprite images and framebuffers
 * wrapped in guard bytes. */
#include "engine_rig.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine_ops.h"

#define GUARD_BYTE 0xA5

/* ---- input -------------------------------------------------------------- */

unsigned rig_u8(reader *r)
{
    return r->p < r->end ? *r->p++ : 0;
}

static const long fuzz_int_table[ARG_INT_TABLE_END - ARG_INT_SMALL_END] = {
    -1, 0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 14, 15, 16, 17, 30, 31, 32, 33, 63,
    64, 65, 127, 128, 170, 255, 256, 257, 319, 320, 321, 511, 512, 640, 1000,
    1023, 1024, 2047, 2048, 4095, 4096, 4097, 8191, 8192, 8193, 16383,
    32767, 32768, 65535, 65536, 65537, 100000, 1 << 20, 1 << 24, 1 << 30,
    INT_MAX - 1, INT_MAX, INT_MIN, INT_MIN + 1, -2, -3, -4, -8, -15, -16,
    -31, -32, -255, -256, -257, -4095, -4096, -4097, -8192, -8193, -65536,
    -1000000, -(1 << 30), 6, 12,
};

int rig_int(reader *r)
{
    unsigned s = rig_u8(r);
    if (s < ARG_INT_SMALL_END)
        return (int)s - 8;
    if (s < ARG_INT_TABLE_END)
        return (int)fuzz_int_table[s - ARG_INT_SMALL_END];
    uint32_t v = 0;
    for (int i = 0; i < 4; i++)
        v |= (uint32_t)rig_u8(r) << (8 * i);
    int out;
    memcpy(&out, &v, sizeof out);
    return out;
}

double rig_double(reader *r)
{
    static const double table[ARG_DBL_TABLE_END - ARG_DBL_FINE_END] = {
        NAN, -NAN, INFINITY, -INFINITY, 1e30, -1e30, -1e300, 1e300,
        DBL_MAX, -DBL_MAX, FLT_MAX, -FLT_MAX, 3.5e38, -3.5e38, DBL_MIN,
        4.9e-324, -0.0, 0.0, 0.25, 0.2500001, 0.2499999, 359.99999,
        360.0, -360.0, 720.5, 1e9, 89.999999, 90.0, 180.0, 270.0, 1e-7,
        0.9999999, 1.0000001, 255.75, 256.0, 256.25, 1e15, -1e15, 9.0e18,
        -9.3e18, 170.0, 170.5, 9.99, 10.0, 0.5, 1.0, -0.25, 1e-300,
    };
    unsigned s = rig_u8(r);
    if (s < ARG_DBL_QUARTER_END)
        return ((double)s - 0x20) / 4.0;
    if (s < ARG_DBL_FINE_END)
        return ((double)s - 0xA0) + (double)rig_u8(r) / 256.0;
    if (s < ARG_DBL_TABLE_END)
        return table[s - ARG_DBL_FINE_END];
    uint64_t v = 0;
    for (int i = 0; i < 8; i++)
        v |= (uint64_t)rig_u8(r) << (8 * i);
    double d;
    memcpy(&d, &v, sizeof d);
    return d;
}

/* ---- allocation hooks ------------------------------------------------------ */

void *rig_alloc(void *ctx, size_t bytes)
{
    fuzz_mem *m = ctx;
    CHECK(bytes > 0 && bytes < (64u << 20));
    if (m->fail)
        return NULL;
    /* the engine holds at most a map, a new map and its columns */
    CHECK(m->live < MAX_BLOCKS);
    void *p = malloc(bytes);
    if (!p)
        return NULL;
    for (int i = 0; i < MAX_BLOCKS; i++) {
        if (!m->blocks[i]) {
            m->blocks[i] = p;
            break;
        }
    }
    m->live++;
    return p;
}

void rig_release(void *ctx, void *block)
{
    fuzz_mem *m = ctx;
    CHECK(block != NULL); /* ray.h: release(ctx, NULL) is never called */
    for (int i = 0; i < MAX_BLOCKS; i++) {
        if (m->blocks[i] == block) {
            m->blocks[i] = NULL;
            m->live--;
            free(block);
            return;
        }
    }
    __builtin_trap(); /* not ours, or released twice */
}

/* ---- sprite images -------------------------------------------------------- */

bool rig_image_get(void *ctx, int buffer, ray_image *img)
{
    images *im = ctx;
    CHECK(buffer >= 1 && buffer <= RAY_MAX_BUFFERS);
    CHECK(img != NULL);
    if (!im->pix[buffer])
        return false;
    *img = (ray_image){im->w[buffer], im->h[buffer], im->pix[buffer]};
    return true;
}

void rig_image_set(images *im, int n, int w, int h, unsigned fill)
{
    if (n < 1 || n > RAY_MAX_BUFFERS)
        return;
    free(im->pix[n]);
    im->pix[n] = NULL;
    if (w < 1 || h < 1)
        return;
    w = w > 320 ? 320 : w;
    h = h > 240 ? 240 : h;
    size_t bytes = ((size_t)w * (size_t)h + 1) / 2;
    uint8_t *p = malloc(bytes);
    if (!p)
        return;
    for (size_t i = 0; i < bytes; i++)
        p[i] = (uint8_t)((i * 37u + fill * 11u) ^ (i >> 3));
    im->pix[n] = p;
    im->w[n] = w;
    im->h[n] = h;
}

void rig_images_free(images *im)
{
    for (int n = 0; n <= RAY_MAX_BUFFERS; n++)
        free(im->pix[n]);
}

/* ---- framebuffers with guards ------------------------------------------------- */

static bool fb_size_ok(const ray_fb *fb)
{
    return fb->width >= 1 && fb->width <= RAY_SCREEN_MAX && fb->height >= 1 &&
           fb->height <= RAY_SCREEN_MAX && fb->stride >= (fb->width + 1) / 2;
}

bool rig_fb_make(guarded_fb *g, int w, int h, unsigned extra, unsigned flags)
{
    memset(g, 0, sizeof *g);
    bool dims = w >= 1 && w <= RAY_SCREEN_MAX && h >= 1 && h <= RAY_SCREEN_MAX;
    size_t body = 64;
    g->fb.width = w;
    g->fb.height = h;
    g->fb.stride = 8;
    if (dims) {
        if ((long)w * h > FB_AREA_MAX)
            g->fb.height = h = FB_AREA_MAX / w > 0 ? FB_AREA_MAX / w : 1;
        g->fb.stride = (w + 1) / 2 + (int)(extra % 4);
        if (flags & FB_SHORT_STRIDE)
            g->fb.stride = (w + 1) / 2 - 1;
        body = (size_t)g->fb.stride * (size_t)h + 1;
    }
    g->valid = fb_size_ok(&g->fb);
    g->total = FB_GUARD + body + FB_GUARD;
    g->mem = malloc(g->total);
    g->before = malloc(g->total);
    if (!g->mem || !g->before)
        return false;
    memset(g->mem, GUARD_BYTE, g->total);
    for (size_t i = FB_GUARD; i < FB_GUARD + body; i++)
        g->mem[i] = (uint8_t)(i * 13u + extra);
    memcpy(g->before, g->mem, g->total);
    g->fb.pixels = (flags & FB_NULL_PIXELS) ? NULL : g->mem + FB_GUARD;
    return true;
}

void rig_fb_free(guarded_fb *g)
{
    free(g->mem);
    free(g->before);
}

static int px_at(const uint8_t *base, const ray_fb *fb, int x, int y)
{
    uint8_t b = base[FB_GUARD + (size_t)y * (size_t)fb->stride + (size_t)x / 2];
    return x & 1 ? b >> 4 : b & 15;
}

/* Every byte the engine may not touch is as it was: the guards, the row
 * padding past (width + 1) / 2, the spare high nibble of an odd-width row,
 * and - for a refused call - everything. Inside the view, pixels outside
 * [x0, x1) x [y0, y1) must be unchanged too. */
void rig_fb_check(const guarded_fb *g, bool drew, int x0, int y0, int x1,
                     int y1)
{
    CHECK(memcmp(g->mem, g->before, FB_GUARD) == 0);
    CHECK(memcmp(g->mem + g->total - FB_GUARD, g->before + g->total - FB_GUARD,
                 FB_GUARD) == 0);
    if (!drew || !g->valid) {
        CHECK(memcmp(g->mem, g->before, g->total) == 0);
        return;
    }
    const ray_fb *fb = &g->fb;
    size_t used = (size_t)(fb->width + 1) / 2;
    for (int y = 0; y < fb->height; y++) {
        size_t row = FB_GUARD + (size_t)y * (size_t)fb->stride;
        CHECK(memcmp(g->mem + row + used, g->before + row + used,
                     (size_t)fb->stride - used) == 0);
        if (fb->width & 1)
            CHECK((g->mem[row + used - 1] >> 4) ==
                  (g->before[row + used - 1] >> 4));
        for (int x = 0; x < fb->width; x++) {
            if (x >= x0 && x < x1 && y >= y0 && y < y1)
                continue;
            CHECK(px_at(g->mem, fb, x, y) == px_at(g->before, fb, x, y));
        }
    }
    /* the byte after the last row, part of the body */
    size_t tail = FB_GUARD + (size_t)fb->stride * (size_t)fb->height;
    CHECK(g->mem[tail] == g->before[tail]);
}
