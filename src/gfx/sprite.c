/* Sprite buffers 1-64: allocation, LOADARRAY, CLOSE, SET TRANSPARENT and
 * the engine's ray_sprite_src. The only code that packs sprite nibbles. */
#include "internal.h"
#include "sprite_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void gfx_sprites_init(gfx_sprites *sp, const ray_alloc *mem)
{
    memset(sp, 0, sizeof *sp);
    sp->mem = gfx_mem_hooks(mem);
    sp->which_collided = -1;
    gfx_spr_static_clear(sp);
}

void gfx_sprite_close_all(gfx_sprites *sp)
{
    /* [compat] as the firmware's CLOSE ALL: the sprites are not taken off
     * the screen, their memory and every static object go */
    for (int n = 1; n <= GFX_SPRITES; n++) {
        gfx_sprite_buf *b = &sp->buf[n];
        if (b->pixels && !b->master)
            sp->mem.release(sp->mem.ctx, b->pixels);
        if (b->store)
            sp->mem.release(sp->mem.ctx, b->store);
        memset(b, 0, sizeof *b);
    }
    sp->norder = sp->nzorder = sp->in_use = 0;
    memset(sp->layer_use, 0, sizeof sp->layer_use);
    memset(sp->coll0, 0, sizeof sp->coll0);
    sp->hidden_all = false;
    sp->any_defined = false;
    sp->coll_found = false;
    sp->which_collided = -1;
    gfx_spr_static_clear(sp);
}

void gfx_sprites_reset(gfx_sprites *sp)
{
    gfx_sprite_close_all(sp);
    sp->transparent = 0;
}

gfx_status gfx_sprite_close(gfx_sprites *sp, int n)
{
    return gfx_spr_close(sp, NULL, n);
}

gfx_status gfx_spr_close(gfx_sprites *sp, gfx_state *gs, int n)
{
    if (n < 1 || n > GFX_SPRITES)
        return GFX_ERR_RANGE;
    gfx_sprite_buf *b = &sp->buf[n];
    if (sp->hidden_all) {
        sp->err = "Sprites are hidden";
        return GFX_ERR_SPRITE_MSG;
    }
    if (b->copies) {
        sp->err = "Copies still open";
        return GFX_ERR_SPRITE_MSG;
    }
    if (!b->pixels)
        return GFX_ERR_SPRITE_NOT_IN_USE;
    gfx_sprite_release(sp, gs, n);
    return GFX_OK;
}

void gfx_sprite_release(gfx_sprites *sp, gfx_state *gs, int n)
{
    gfx_sprite_buf *b = &sp->buf[n];
    if (b->active && gs) {
        gfx_spr_hide(sp, gs, n, false);
    } else if (b->layer >= 0) {
        /* shown, but no display to restore on (or hidden by HIDE ALL) */
        sp->layer_use[b->layer]--;
        sp->in_use--;
        int j = 0, *cnt = b->layer == 0 ? &sp->nzorder : &sp->norder;
        uint8_t *l = b->layer == 0 ? sp->zorder : sp->order;
        for (int i = 0; i < *cnt; i++)
            if (l[i] != n)
                l[j++] = l[i];
        *cnt = j;
    }
    if (b->master)
        sp->buf[b->master].copies--;
    else if (b->pixels)
        sp->mem.release(sp->mem.ctx, b->pixels);
    if (b->store)
        sp->mem.release(sp->mem.ctx, b->store);
    memset(b, 0, sizeof *b);
    b->defined = true; /* the firmware keeps the slot */
    b->layer = -1;
    b->x = b->y = b->next_x = b->next_y = GFX_SPR_INACTIVE;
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
    gfx_spr_install(sp, n, w, h, p);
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
    if (sp->buf[n].pixels || sp->buf[n].store)
        gfx_sprite_release(sp, NULL, n);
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
