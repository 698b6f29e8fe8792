/* Sprite buffers 1-64: allocation, LOADARRAY, CLOSE, SET TRANSPARENT and
 * the engine's ray_sprite_src. The only code that packs sprite nibbles. */
#include "internal.h"
#include "sprite_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void *std_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    return malloc(bytes);
}

static void std_release(void *ctx, void *block)
{
    (void)ctx;
    free(block);
}

void gfx_sprites_init(gfx_sprites *sp, const ray_alloc *mem)
{
    memset(sp, 0, sizeof *sp);
    if (mem && mem->alloc && mem->release) {
        sp->mem = *mem;
    } else {
        sp->mem.alloc = std_alloc;
        sp->mem.release = std_release;
    }
}

void gfx_sprite_close_all(gfx_sprites *sp)
{
    for (int n = 1; n <= GFX_SPRITES; n++)
        if (sp->buf[n].pixels)
            gfx_sprite_close(sp, n);
}

void gfx_sprites_reset(gfx_sprites *sp)
{
    gfx_sprite_close_all(sp);
    sp->transparent = 0;
}

gfx_status gfx_sprite_close(gfx_sprites *sp, int n)
{
    if (n < 1 || n > GFX_SPRITES)
        return GFX_ERR_RANGE;
    if (!sp->buf[n].pixels)
        return GFX_ERR_SPRITE_NOT_IN_USE;
    sp->mem.release(sp->mem.ctx, sp->buf[n].pixels);
    sp->buf[n].pixels = NULL;
    sp->buf[n].w = sp->buf[n].h = 0;
    return GFX_OK;
}

gfx_status gfx_sprite_set_transparent(gfx_sprites *sp, int c)
{
    if (c < 0 || c > 15)
        return GFX_ERR_RANGE;
    sp->transparent = c;
    return GFX_OK;
}

uint8_t *gfx_sprite_alloc(gfx_sprites *sp, int w, int h)
{
    /* w and h are range-checked (<= 640 x 480) before this, so w * h fits. */
    size_t bytes = ((size_t)w * (size_t)h + 1) / 2;
    uint8_t *p = sp->mem.alloc(sp->mem.ctx, bytes);
    if (p)
        memset(p, 0, bytes);
    return p;
}

void gfx_sprite_set_pixel(uint8_t *pixels, long i, uint8_t v)
{
    uint8_t *b = pixels + (i >> 1);
    if (i & 1)
        *b = (uint8_t)((*b & 0x0F) | (v << 4));
    else
        *b = (uint8_t)((*b & 0xF0) | (v & 15));
}

static gfx_status check(const gfx_sprites *sp, int n, int w, int h, int max_w,
                        int max_h)
{
    if (max_w > RAY_SCREEN_MAX)
        max_w = RAY_SCREEN_MAX;
    if (max_h > RAY_SCREEN_MAX)
        max_h = RAY_SCREEN_MAX;
    if (n < 1 || n > GFX_SPRITES || w < 1 || w > max_w || h < 1 || h > max_h)
        return GFX_ERR_RANGE;
    if (sp->buf[n].pixels)
        return GFX_ERR_SPRITE_IN_USE;
    return GFX_OK;
}

static void install(gfx_sprites *sp, int n, int w, int h, uint8_t *p)
{
    sp->buf[n].w = w;
    sp->buf[n].h = h;
    sp->buf[n].pixels = p;
}

gfx_status gfx_sprite_loadarray(gfx_sprites *sp, int n, int w, int h,
                                int max_w, int max_h, const int64_t *values)
{
    gfx_status st = check(sp, n, w, h, max_w, max_h);
    if (st != GFX_OK)
        return st;
    uint8_t *p = gfx_sprite_alloc(sp, w, h);
    if (!p)
        return GFX_ERR_NO_MEMORY;
    long count = (long)w * h;
    for (long i = 0; i < count; i++)
        gfx_sprite_set_pixel(p, i, gfx_rgb121((uint32_t)(uint64_t)values[i]));
    install(sp, n, w, h, p);
    return GFX_OK;
}

/* The firmware's float-to-integer conversion, made total: truncation
 * toward zero, NaN 0, out-of-range values saturated (C leaves those
 * undefined). */
static int64_t to_int64(double v)
{
    if (isnan(v))
        return 0;
    if (v >= 9223372036854775807.0)
        return INT64_MAX;
    if (v <= -9223372036854775808.0)
        return INT64_MIN;
    return (int64_t)v;
}

gfx_status gfx_sprite_loadarray_f(gfx_sprites *sp, int n, int w, int h,
                                  int max_w, int max_h, const double *values)
{
    gfx_status st = check(sp, n, w, h, max_w, max_h);
    if (st != GFX_OK)
        return st;
    uint8_t *p = gfx_sprite_alloc(sp, w, h);
    if (!p)
        return GFX_ERR_NO_MEMORY;
    long count = (long)w * h;
    for (long i = 0; i < count; i++)
        gfx_sprite_set_pixel(
            p, i, gfx_rgb121((uint32_t)(uint64_t)to_int64(values[i])));
    install(sp, n, w, h, p);
    return GFX_OK;
}

void gfx_sprite_replace(gfx_sprites *sp, int n, int w, int h, uint8_t *p)
{
    if (sp->buf[n].pixels)
        gfx_sprite_close(sp, n);
    install(sp, n, w, h, p);
}

bool gfx_sprite_get(const gfx_sprites *sp, int n, ray_image *img)
{
    if (n < 1 || n > GFX_SPRITES || !sp->buf[n].pixels)
        return false;
    img->w = sp->buf[n].w;
    img->h = sp->buf[n].h;
    img->pixels = sp->buf[n].pixels;
    return true;
}

static bool source_get(void *ctx, int buffer, ray_image *img)
{
    return gfx_sprite_get((const gfx_sprites *)ctx, buffer, img);
}

ray_sprite_src gfx_sprite_source(const gfx_sprites *sp)
{
    ray_sprite_src src;
    src.get = source_get;
    /* The engine's ctx is non-const but get only reads through it. */
    src.ctx = (void *)(uintptr_t)sp;
    src.transparent = sp->transparent;
    return src;
}
