/* cmd_blit.c - the BLIT command in the forms BLIT_User_Manual.md lists for
 * a VGA edition: BLIT x1, y1, x2, y2, w, h (within the write target),
 * READ / WRITE / CLOSE / LOAD (LOADBMP) of the blit buffers 1-64, RESIZE,
 * FRAMEBUFFER, FLASH (the FLASH LOAD IMAGE slots), COMPRESSED and MEMORY
 * (images at an address of the memory model); MERGE and MEMORY332 are not
 * in this edition (docs/sprites.md). Checks in the firmware's order. */
#include "bind_flash.h"
#include "bind_sprite.h"

#include <stdlib.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* A buffer letter as BLIT's firmware code reads it: a bare L, F, N, T or
 * 2 (RESIZE only); anything else `Invalid syntax`. */
static gfx_buf letter(bas_vm *vm, bas_args *a, int i, bool two)
{
    size_t len = 0;
    const char *t = bas_arg_text(a, i, &len);
    gfx_buf which = GFX_BUF_N;
    if (!t || len != 1 || !(bas_arg_is_word(a, i) || t[0] == '2') ||
        gfx_buf_from_char(t[0], &which) != GFX_OK || (which == GFX_BUF_2 && !two))
        bas_error(vm, "Invalid syntax");
    return which;
}

static int counts(bas_vm *vm, bas_args *a, int max, unsigned ok)
{
    int n = bas_arg_count(a);
    if (n > max)
        bas_error(vm, "Argument count");
    if (!(ok & (1u << n)))
        bas_error(vm, "Invalid syntax");
    return n;
}

/* BLIT FRAMEBUFFER from, to, x1, y1, x2, y2, w, h [, skip]: skip is a
 * palette index -1..15, as BLIT_User_Manual.md says (RGB121 colour). */
static void blit_framebuffer(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 9, 1u << 8 | 1u << 9);
    gfx_buf from = letter(vm, a, 0, false), to = letter(vm, a, 1, false);
    gfx_state *gs = &b->gfx;
    /* the firmware compares the buffers' pointers: two that were not
     * created are the same (none); one not created reads or writes the
     * display, as everywhere in raymite */
    if (from == to || (!gs->buf[from] && !gs->buf[to]))
        bas_error(vm, "Same framebuffer");
    int v[6];
    for (int i = 0; i < 6; i++)
        v[i] = bind_arg_coord(a, 2 + i);
    int skip = na == 9 ? (int)bas_arg_int(a, 8, -1, 15) : -1;
    if (gs->bpp != 4)
        bas_error(vm, "Not available in mode 1");
    bind_gfx_check(vm, gfx_blit(gs, from, to, v[0], v[1], v[2], v[3], v[4], v[5], skip));
}

/* BLIT RESIZE from, to, sx, sy, sw, sh, dx, dy, dw, dh [, skip] */
static void blit_resize(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 11, 1u << 10 | 1u << 11);
    gfx_buf from = letter(vm, a, 0, true), to = letter(vm, a, 1, true);
    gfx_state *gs = &b->gfx;
    if ((from == GFX_BUF_N || to == GFX_BUF_N) && gs->bpp != 4)
        bas_error(vm, "N buffer requires RGB121 mode (MODE 2/3)");
    if (!gs->buf[from])
        bas_error(vm, "Source buffer not created");
    if (!gs->buf[to])
        bas_error(vm, "Destination buffer not created");
    int v[8];
    for (int i = 0; i < 8; i++)
        v[i] = bind_arg_coord(a, 2 + i);
    int skip = na == 11 ? (int)bas_arg_int(a, 10, -1, 15) : -1;
    gfx_status s = gfx_blit_resize(gs, from, to, v[0], v[1], v[2], v[3], v[4], v[5],
                                   v[6], v[7], skip);
    if (s == GFX_ERR_RANGE)
        bas_error(vm, "Number out of bounds");
    if (s == GFX_ERR_MONO)
        bas_error(vm, "N buffer requires RGB121 mode (MODE 2/3)");
    bind_gfx_check(vm, s);
}

/* BLIT READ [#]n, x, y, w, h */
static void blit_read(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    counts(vm, a, 5, 1u << 5);
    int n = (int)bas_arg_int(a, 0, 1, GFX_BLITS);
    int v[4];
    for (int i = 0; i < 4; i++)
        v[i] = bind_arg_coord(a, 1 + i);
    gfx_status s = gfx_blit_read(&b->blits, &b->gfx, n, v[0], v[1], v[2], v[3]);
    if (s == GFX_ERR_SPRITE_IN_USE)
        bas_error(vm, "Buffer in use");
    bind_gfx_check(vm, s);
}

/* BLIT WRITE [#]n, x, y [, mode] */
static void blit_write(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 4, 1u << 3 | 1u << 4);
    int n = (int)bas_arg_int(a, 0, 1, GFX_BLITS);
    const gfx_blit_buf *bb = &b->blits.b[n];
    if (!bb->p)
        bas_error(vm, "Buffer not in use");
    int x = (int)bas_arg_int(a, 1, -bb->w + 1, b->gfx.hres);
    int y = (int)bas_arg_int(a, 2, -bb->h + 1, b->gfx.vres);
    int mode = na == 4 ? (int)bas_arg_int(a, 3, 0, 7) : 0;
    bind_gfx_check(vm, gfx_blit_write(&b->blits, &b->gfx, n, x, y, mode));
}

/* BLIT CLOSE [#]n */
static void blit_close(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 1, 1);
    int n = (int)bas_arg_int(a, 0, 1, GFX_BLITS);
    bind_gfx_check(vm, gfx_blit_close(&b->blits, n));
}

/* BLIT LOAD[BMP] [#]n, file$ [, x, y [, w, h]] */
static void blit_load(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 2, 6);
    int n = (int)bas_arg_int(a, 0, 1, GFX_BLITS);
    if (b->blits.b[n].p)
        /* [compat] the firmware's message names the buffer one lower */
        bind_fail(vm, "Buffer % in use", n - 1);
    int w = 0, h = 0;
    uint8_t *p = bind_bmp_area(vm, b, a, 1, &w, &h);
    gfx_blit_install(&b->blits, n, w, h, p);
}

/* BLIT x1, y1, x2, y2, w, h: a copy within the write target, overlap and
 * clipping as BLIT FRAMEBUFFER's */
static void blit_self(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    counts(vm, a, 6, 1u << 6);
    int v[6];
    for (int i = 0; i < 6; i++)
        v[i] = bind_arg_coord(a, i);
    gfx_state *gs = &b->gfx;
    bind_gfx_check(vm, gfx_blit(gs, gs->target, gs->target, v[0], v[1], v[2], v[3],
                                v[4], v[5], -1));
}

/* The 4-byte header of an image in the memory model: two little-endian
 * 16-bit words, width then height. */
static void header(bas_vm *vm, int64_t addr, unsigned *w, unsigned *h)
{
    const uint8_t *p = bas_mem_read(vm, (uint32_t)addr, 4);
    *w = (unsigned)p[0] | (unsigned)p[1] << 8;
    *h = (unsigned)p[2] | (unsigned)p[3] << 8;
}

/* Run-length pixels from addr + 4: every byte the w x h image needs must
 * be memory (else the model's error for the first one that is not),
 * checked before anything is drawn. */
static void draw_rle(bas_vm *vm, bind_ctx *b, int64_t addr, int x, int y, unsigned w,
                     unsigned h, int skip)
{
    if (w == 0 || h == 0)
        return;
    size_t avail = 0;
    const uint8_t *p = bas_mem_block_read(vm, addr + 4, &avail);
    if (gfx_rle_bytes(p, avail, (long long)w * h) < 0)
        bas_mem_read(vm, (uint32_t)(addr + 4), avail + 1); /* raises, naming its end */
    gfx_blit_rle(&b->gfx, p, avail, x, y, (int)w, (int)h, skip);
}

/* BLIT MEMORY address, x, y [, skip] (its own token on the firmware): a
 * header, then packed nibbles, or run-length data when bit 15 of either
 * size is set (the low 15 bits are the size). No size limit, as on the
 * device; only the part on the screen is drawn. */
static void cmd_blit_memory(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    int na = counts(vm, a, 4, 1u << 3 | 1u << 4);
    int64_t addr = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
    int x = bind_arg_coord(a, 1), y = bind_arg_coord(a, 2);
    unsigned w, h;
    header(vm, addr, &w, &h);
    int skip = na == 4 ? (int)bas_arg_int(a, 3, -1, 15) : -1;
    bool rle = (w | h) & 0x8000;
    w &= 0x7FFF;
    h &= 0x7FFF;
    if (rle) {
        draw_rle(vm, b, addr, x, y, w, h, skip);
        return;
    }
    size_t bytes = ((size_t)w * h + 1) / 2;
    const uint8_t *p = bytes ? bas_mem_read(vm, (uint32_t)(addr + 4), bytes) : NULL;
    gfx_blit_packed(&b->gfx, p, x, y, (int)w, (int)h, skip);
}

/* BLIT COMPRESSED address, x, y [, skip]: always run-length data, its
 * size (all 16 bits) at most the screen's. */
static void blit_compressed(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 4, 1u << 3 | 1u << 4);
    int64_t addr = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
    int x = bind_arg_coord(a, 1), y = bind_arg_coord(a, 2);
    unsigned w, h;
    header(vm, addr, &w, &h);
    if ((int)w > b->gfx.hres || (int)h > b->gfx.vres)
        bind_fail(vm, "Invalid dimensions, w=%, h=%", (int)w, (int)h);
    int skip = na == 4 ? (int)bas_arg_int(a, 3, -1, 15) : -1;
    draw_rle(vm, b, addr, x, y, w, h, skip);
}

/* BLIT MEMORY332 address, x, y [, skip]: run-length RGB332 data (a
 * header as BLIT MEMORY's, sizes' low 15 bits) on an RGB332 display, the
 * HDMI edition's MODE 5; skip is an RGB332 value 0..255. */
static void blit_memory332(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 4, 1u << 3 | 1u << 4);
    if (b->gfx.fmt != GFX_FMT_332)
        bas_error(vm, "Only available with an RGB332 display");
    int64_t addr = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
    int x = bind_arg_coord(a, 1), y = bind_arg_coord(a, 2);
    unsigned w, h;
    header(vm, addr, &w, &h);
    w &= 0x7FFF;
    h &= 0x7FFF;
    if ((int)w > b->gfx.hres || (int)h > b->gfx.vres)
        bind_fail(vm, "Invalid dimensions, w=%, h=%", (int)w, (int)h);
    int skip = na == 4 ? (int)bas_arg_int(a, 3, 0, 255) : -1;
    if (w == 0 || h == 0)
        return;
    size_t avail = 0;
    const uint8_t *p = bas_mem_block_read(vm, addr + 4, &avail);
    if (gfx_rle332_bytes(p, avail, (long long)w * h) < 0)
        bas_mem_read(vm, (uint32_t)(addr + 4), avail + 1); /* raises, naming its end */
    gfx_blit_rle332(&b->gfx, p, avail, x, y, (int)w, (int)h, skip);
}

/* BLIT FLASH slot, to, x1, y1, x2, y2, w, h [, skip]: an area of the
 * FLASH LOAD IMAGE image in a slot onto buffer L, F, N or T. */
static void blit_flash(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 9, 1u << 8 | 1u << 9);
    int slot = (int)bas_arg_int(a, 0, 1, BIND_FLASH_SLOTS);
    const uint8_t *d = bind_flash_slot(b, slot);
    if (!d)
        bas_error(vm, "Not enough memory");
    /* the header read as the firmware's signed ints: erased is -1 */
    int32_t iw = (int32_t)((uint32_t)d[0] | (uint32_t)d[1] << 8 | (uint32_t)d[2] << 16 |
                           (uint32_t)d[3] << 24);
    int32_t ih = (int32_t)((uint32_t)d[4] | (uint32_t)d[5] << 8 | (uint32_t)d[6] << 16 |
                           (uint32_t)d[7] << 24);
    if (iw < 0 || iw > 3840 || ih < 0 || ih > 2160)
        bas_error(vm, "Invalid Image");
    gfx_buf to = letter(vm, a, 1, false);
    int v[6];
    for (int i = 0; i < 6; i++)
        v[i] = bind_arg_coord(a, 2 + i);
    if (v[0] < 0 || v[1] < 0 || (long long)v[0] + v[4] > iw || (long long)v[1] + v[5] > ih)
        bas_error(vm, "Number out of bounds");
    int skip = na == 9 ? (int)bas_arg_int(a, 8, -1, 15) : -1;
    gfx_blit_image(&b->gfx, to, d + 8, BIND_FLASH_SLOT_BYTES - 8, iw, v[0], v[1], v[4],
                   v[5], v[2], v[3], skip);
}

static void cmd_blit(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (bas_arg_word(a, "LOADBMP") || bas_arg_word(a, "LOAD"))
        blit_load(vm, a, b);
    else if (bas_arg_word(a, "RESIZE"))
        blit_resize(vm, a, b);
    else if (bas_arg_word(a, "READ"))
        blit_read(vm, a, b);
    else if (bas_arg_word(a, "WRITE"))
        blit_write(vm, a, b);
    else if (bas_arg_word(a, "CLOSE"))
        blit_close(vm, a, b);
    else if (bas_arg_word(a, "FRAMEBUFFER"))
        blit_framebuffer(vm, a, b);
    else if (bas_arg_word(a, "MEMORY"))
        cmd_blit_memory(vm, a, b);
    else if (bas_arg_word(a, "MEMORY332"))
        blit_memory332(vm, a, b);
    else if (bas_arg_word(a, "FLASH"))
        blit_flash(vm, a, b);
    else if (bas_arg_word(a, "COMPRESSED"))
        blit_compressed(vm, a, b);
    else
        /* MERGE is an LCD-only form: on a VGA edition it is read as the
         * bare BLIT, whose six numbers it does not have */
        blit_self(vm, a, b);
}

int bind_blit_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "BLIT", cmd_blit, b) ? -1 : 0;
}
