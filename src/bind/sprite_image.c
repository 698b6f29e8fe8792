/* sprite_image.c - sprites from image files: SPRITE LOADBMP (and the
 * BMP decode BLIT LOAD shares). The BMP is drawn by LOAD BMP's own
 * decoder (gfx_bmp_load) into a scratch surface the size of the wanted
 * area, so both commands read every BMP the same way. */
#include "bind_files.h"
#include "bind_sprite.h"

#include <stdlib.h>
#include <string.h>

#include "gfx_bmp.h"
#ifndef __EMSCRIPTEN__
#include "png_in.h"
#endif

static int32_t rd32(const uint8_t *p)
{
    return (int32_t)((uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
                     (uint32_t)p[3] << 24);
}

uint8_t *bind_bmp_area(bas_vm *vm, bind_ctx *b, bas_args *a, int first, int *out_w,
                       int *out_h)
{
    size_t len = 0;
    const char *name = bas_arg_str(a, first, &len);
    int na = bas_arg_count(a);
    long long xo = na > first + 1 && bas_arg_present(a, first + 1)
                       ? bas_arg_int(a, first + 1, INT32_MIN, INT32_MAX) : 0;
    long long yo = na > first + 2 && bas_arg_present(a, first + 2)
                       ? bas_arg_int(a, first + 2, INT32_MIN, INT32_MAX) : 0;
    if (xo < 0 || yo < 0)
        bas_error(vm, "Coordinates");
    long long w = na > first + 3 && bas_arg_present(a, first + 3)
                      ? bas_arg_int(a, first + 3, INT32_MIN, INT32_MAX) : -1;
    long long h = na > first + 4 && bas_arg_present(a, first + 4)
                      ? bas_arg_int(a, first + 4, INT32_MIN, INT32_MAX) : -1;
    size_t n = 0;
    uint8_t *d = (uint8_t *)bind_file_read_all(b, name, len, ".bmp", &n);
    if (n < 54 || d[0] != 'B' || d[1] != 'M') {
        free(d);
        bas_error(vm, "BMP: Invalid file signature (not a BMP file)");
    }
    long long iw = rd32(d + 18), ih = rd32(d + 22);
    if (ih < 0)
        ih = -ih;
    if (w == -1)
        w = iw - xo;
    if (h == -1)
        h = ih - yo;
    if (w < 1 || h < 1 || w + xo > iw || h + yo > ih || w > 4096 || h > 4096) {
        free(d);
        bas_error(vm, "Coordinates");
    }
    /* a scratch 4-bit surface of w x h: LOAD BMP's decoder draws into it */
    gfx_state tmp = b->gfx;
    int stride = (int)((w + 1) / 2);
    uint8_t *scr = calloc((size_t)stride * (size_t)h, 1);
    if (!scr) {
        free(d);
        bas_error(vm, "Not enough memory");
    }
    for (int i = 0; i < GFX_BUF_COUNT; i++)
        tmp.buf[i] = NULL;
    tmp.buf[GFX_BUF_F] = scr;
    tmp.target = GFX_BUF_F;
    tmp.hres = (int)w;
    tmp.vres = (int)h;
    tmp.stride = stride;
    tmp.bytes = (size_t)stride * (size_t)h;
    tmp.bpp = 4;
    tmp.tile_fg = tmp.tile_bg = NULL;
    const char *msg = gfx_bmp_load(&tmp, d, n, 0, 0, (int)xo, (int)yo);
    free(d);
    if (msg) {
        free(scr);
        bas_error(vm, "%s", msg);
    }
    *out_w = (int)w;
    *out_h = (int)h;
    /* rows padded to whole bytes -> one packed run of w * h nibbles */
    uint8_t *p = calloc(((size_t)w * (size_t)h + 1) / 2, 1);
    if (!p) {
        free(scr);
        bas_error(vm, "Not enough memory");
    }
    long i = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++, i++) {
            uint8_t v = scr[(size_t)y * stride + x / 2];
            v = (x & 1) ? (uint8_t)(v >> 4) : (uint8_t)(v & 15);
            p[i >> 1] |= (uint8_t)((i & 1) ? v << 4 : v);
        }
    free(scr);
    return p;
}

/* SPRITE LOADBMP [#]n, file$ [, x, y [, w, h]] */
void bind_sprite_loadbmp(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 2, 6);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    if (b->sprites.buf[n].pixels)
        bind_fail(vm, "Buffer % in use", n);
    int w = 0, h = 0;
    uint8_t *img = bind_bmp_area(vm, b, a, 1, &w, &h);
    /* into the sprite allocator's memory (the engine frees it there) */
    size_t bytes = ((size_t)w * (size_t)h + 1) / 2;
    uint8_t *p = b->sprites.mem.alloc(b->sprites.mem.ctx, bytes);
    if (!p) {
        free(img);
        bas_error(vm, "Not enough memory");
    }
    memcpy(p, img, bytes);
    free(img);
    gfx_spr_install(&b->sprites, n, w, h, p);
}

/* SPRITE LOADPNG [#]n, file$ [, transparent [, cutoff]] (RP2350 builds):
 * the PNG must fit the screen (`Image too large`) and be 8-bit RGBA or
 * indexed (`Invalid format, must be RGBA8888 or indexed PNG`, also for a
 * file that is no PNG). A pixel whose alpha is above cutoff (1..254,
 * default 30) keeps its colour, reduced to RGB121 by the top bits (MODE 1:
 * white when R + G + B >= 384); the others take colour code `transparent`
 * (0..15, default 0). A negative transparent -c (-15..-1) keeps 0 for the
 * see-through pixels and draws opaque black ones in colour c instead, so
 * black survives SPRITE's transparency. [compat] as the firmware's loader,
 * the transparent code's colour is reduced with red and blue exchanged
 * (code 1, blue, gives 8, red), the same swap LOAD PNG has. */
void bind_sprite_loadpng(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = bas_arg_check(a, 2, 4);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    if (b->sprites.buf[n].pixels)
        bind_fail(vm, "Buffer % in use", n);
    size_t len = 0;
    const char *name = bas_arg_str(a, 1, &len);
    int tr = 0, remap = -1;
    if (na >= 3 && bas_arg_present(a, 2)) {
        int t = (int)bas_arg_int(a, 2, -15, 15);
        if (t < 0)
            remap = -t;
        else
            tr = t;
    }
    int cut = na == 4 ? (int)bas_arg_int(a, 3, 1, 254) : 30;
#ifdef __EMSCRIPTEN__
    (void)name, (void)len, (void)tr, (void)remap, (void)cut;
    bas_error(vm, "SPRITE LOADPNG is not in the browser build (no libpng)");
#else
    size_t nb = 0;
    uint8_t *d = (uint8_t *)bind_file_read_all(b, name, len, ".png", &nb);
    int w = 0, h = 0;
    bool ok = false;
    if (plat_png_read_header(d, nb, &w, &h, &ok) != 0)
        w = h = 0, ok = false;
    if (w > b->gfx.hres || h > b->gfx.vres) {
        free(d);
        bas_error(vm, "Image too large");
    }
    uint8_t *px = ok && w > 0 && h > 0 ? plat_png_read_rgba(d, nb, w, h) : NULL;
    free(d);
    if (!px)
        bas_error(vm, "Invalid format, must be RGBA8888 or indexed PNG");
    size_t bytes = ((size_t)w * (size_t)h + 1) / 2;
    uint8_t *p = b->sprites.mem.alloc(b->sprites.mem.ctx, bytes);
    if (!p) {
        free(px);
        bas_error(vm, "Not enough memory");
    }
    memset(p, 0, bytes);
    bool mono = b->gfx.bpp == 1;
    /* the see-through colour: nominal RGB with red and blue exchanged */
    uint32_t c = gfx_palette_nominal[tr];
    uint8_t tr_rgb[3] = {(uint8_t)c, (uint8_t)(c >> 8), (uint8_t)(c >> 16)};
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
        const uint8_t *q = px + 4 * i;
        bool opaque = q[3] > cut;
        const uint8_t *rgb = opaque ? q : tr_rgb;
        uint8_t v;
        if (mono)
            v = rgb[0] + rgb[1] + rgb[2] < 0x180 ? 0 : 15;
        else
            v = (uint8_t)((rgb[0] & 0x80) >> 4 | (rgb[1] & 0xC0) >> 5 | (rgb[2] & 0x80) >> 7);
        if (remap >= 0 && v == 0 && opaque)
            v = (uint8_t)remap;
        p[i >> 1] |= (uint8_t)((i & 1) ? v << 4 : v);
    }
    free(px);
    gfx_spr_install(&b->sprites, n, w, h, p);
#endif
}
