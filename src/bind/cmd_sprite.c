/* cmd_sprite.c - the SPRITE command (docs/sprites.md): the buffers 1-64
 * RAY SPRITE draws from (LOADARRAY, LOAD, LOADBMP, READ, COPY, CLOSE,
 * SET TRANSPARENT) and the sprite engine over them (SHOW, HIDE, MOVE,
 * SCROLL, SWAP, WRITE, STATIC, the collision interrupts). Arguments are
 * checked in the firmware's order, so the first error is its error. File
 * names are resolved on the drives A: and B: (bind_files.h). */
#include "bind_files.h"
#include "bind_int.h"
#include "bind_sprite.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "fwfmt.h"
#include "raymite/ray_messages.h"

static bind_ctx *ctx(void *ud)
{
    return ud;
}

void bind_sprite_check(bas_vm *vm, bind_ctx *b, gfx_status s)
{
    if (s == GFX_ERR_SPRITE_MSG)
        bind_fail(vm, b->sprites.err ? b->sprites.err : "Invalid syntax",
                  b->sprites.err_n);
    bind_gfx_check(vm, s);
}

void bind_sprite_post(bind_ctx *b)
{
    gfx_sprites *sp = &b->sprites;
    /* as the firmware: a collision stays due until a routine is set */
    if (sp->coll_found && b->spr_irq) {
        sp->coll_found = false;
        bas_post_interrupt(b->vm, b->spr_irq - 1, 0.0);
    }
    if (sp->st_found && b->spr_st_irq) {
        sp->st_found = false;
        bas_post_interrupt(b->vm, b->spr_st_irq - 1, 0.0);
    }
}

/* The firmware's argument count rule: more than `max` is `Argument
 * count`, a count not in the mask (bit k = k arguments) `Invalid syntax`. */
static int counts(bas_vm *vm, bas_args *a, int max, unsigned ok)
{
    int n = bas_arg_count(a);
    if (n > max)
        bas_error(vm, "Argument count");
    if (!(ok & (1u << n)))
        bas_error(vm, "Invalid syntax");
    return n;
}

static gfx_sprite_buf *buf(bind_ctx *b, int n)
{
    return &b->sprites.buf[n];
}

static void need_loaded(bas_vm *vm, bind_ctx *b, int n)
{
    if (!buf(b, n)->pixels)
        bas_error(vm, "Buffer not in use");
}

static void need_shown_ok(bas_vm *vm, bind_ctx *b)
{
    if (b->sprites.hidden_all)
        bas_error(vm, "Sprites are hidden");
}

/* SPRITE LOADARRAY [#]n, w, h, a() */
static void sprite_loadarray(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 4, 4);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    if (buf(b, n)->pixels)
        bas_error(vm, "Buffer already in use");
    int w = (int)bas_arg_int(a, 1, 1, b->gfx.hres);
    int h = (int)bas_arg_int(a, 2, 1, b->gfx.vres);
    bas_array arr;
    if (!bas_arg_array(a, 3, &arr) || arr.ndim != 1 || arr.type == BAS_STRING)
        bas_error(vm, "Argument 4 must be a 1D numerical array");
    if (arr.count < (size_t)w * (size_t)h)
        bas_error(vm, "Array Dimensions");
    gfx_status s;
    if (arr.type == BAS_INTEGER)
        s = gfx_sprite_loadarray(&b->sprites, n, w, h, b->gfx.hres, b->gfx.vres, arr.ints);
    else
        s = gfx_sprite_loadarray_f(&b->sprites, n, w, h, b->gfx.hres, b->gfx.vres,
                                   arr.floats);
    bind_sprite_check(vm, b, s);
}

/* SPRITE LOAD file$ [, start [, mode]] */
static void sprite_load(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 1, 3);
    size_t len = 0;
    const char *name = bas_arg_str(a, 0, &len);
    int start = (int)bind_arg_int_or(a, 1, 1, GFX_SPRITES, 1);
    int mode = (int)bind_arg_int_or(a, 2, 0, 1, 0);
    if (len == 0 || memchr(name, 0, len))
        bas_error(vm, "File not found");
    /* The name is resolved on the drives (the sandbox), ".spr" appended when
     * it has no extension, as the firmware's loadsprite does. A shown
     * sprite that is reloaded leaves the display order; its pixels stay on
     * the screen, as on the device. */
    char *path = bind_file_path(b, name, len, 0, ".spr");
    gfx_spr_error err = {0};
    gfx_status s = gfx_sprite_load_file(&b->sprites, path, start, mode, b->gfx.hres,
                                        b->gfx.vres, &err);
    free(path); /* before any error: bas_error does not return */
    if (s == GFX_ERR_SPR_SIZE)
        bind_fail(vm, RAY_MSG_RANGE, (int)err.value, (int)err.lo, (int)err.hi);
    if (s == GFX_ERR_SPR_SHORT)
        bind_fail(vm, "Sprite file too short at line %", err.line);
    bind_sprite_check(vm, b, s);
}

/* SPRITE [SET] TRANSPARENT c (palette index 0..15) */
static void sprite_transparent(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 1, 1);
    int c = (int)bas_arg_int(a, 0, 0, 15);
    bind_gfx_check(vm, gfx_sprite_set_transparent(&b->sprites, c));
}

/* SPRITE CLOSE [#]n | ALL */
static void sprite_close(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    if (bas_arg_word(a, "ALL")) {
        bas_arg_check(a, 0, 0);
        gfx_sprite_close_all(&b->sprites);
        b->spr_st_irq = 0; /* the firmware's CLOSE ALL drops STINTERRUPT */
        return;
    }
    bas_arg_check(a, 1, 1);
    need_shown_ok(vm, b);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    if (!buf(b, n)->defined)
        bas_error(vm, "Buffer not in use");
    bind_sprite_check(vm, b, gfx_spr_close(&b->sprites, &b->gfx, n));
}

/* SPRITE SHOW [SAFE] [#]n, x, y, layer [, rot [, renew]] */
static void sprite_show(bas_vm *vm, bas_args *a, bind_ctx *b, bool safe)
{
    int na = safe ? counts(vm, a, 6, 1u << 4 | 1u << 5 | 1u << 6)
                  : counts(vm, a, 5, 1u << 4 | 1u << 5);
    need_shown_ok(vm, b);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    need_loaded(vm, b, n);
    gfx_sprite_buf *s = buf(b, n);
    int x = (int)bas_arg_int(a, 1, -s->w + 1, b->gfx.hres - 1);
    int y = (int)bas_arg_int(a, 2, -s->h + 1, b->gfx.vres - 1);
    int layer = (int)bas_arg_int(a, 3, 0, GFX_SPR_LAYERS - 1);
    int rot = na >= 5 ? (int)bind_arg_int_or(a, 4, 0, 7, 0) : 0;
    bool renew = na == 6 && bind_arg_int_or(a, 5, 0, 1, 0);
    bind_sprite_check(vm, b, gfx_spr_show(&b->sprites, &b->gfx, n, x, y, layer, rot,
                                          safe, renew));
    bind_sprite_post(b);
}

/* SPRITE HIDE [SAFE] [#]n */
static void sprite_hide(bas_vm *vm, bas_args *a, bind_ctx *b, bool safe)
{
    counts(vm, a, 1, 1u << 1);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    if (safe)
        need_shown_ok(vm, b);
    bind_sprite_check(vm, b, gfx_spr_hide(&b->sprites, &b->gfx, n, safe));
}

/* SPRITE SWAP [#]n, [#]m [, rot] */
static void sprite_swap(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 3, 1u << 2 | 1u << 3);
    need_shown_ok(vm, b);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    int m = (int)bas_arg_int(a, 1, 1, GFX_SPRITES);
    gfx_sprites *sp = &b->sprites;
    /* the checks come before the rotation is read, as on the device */
    if (!sp->buf[n].pixels || !sp->buf[n].active)
        bas_error(vm, "Original buffer not displayed");
    if (!sp->buf[m].defined || !sp->buf[m].pixels)
        bas_error(vm, "New buffer not defined");
    if (sp->buf[m].active)
        bas_error(vm, "New buffer already displayed");
    if (sp->buf[m].w != sp->buf[n].w || sp->buf[m].h != sp->buf[n].h)
        bas_error(vm, "Size mismatch");
    int rot = na == 3 ? (int)bas_arg_int(a, 2, 0, 7) : 0;
    bind_sprite_check(vm, b, gfx_spr_swap(sp, &b->gfx, n, m, rot));
}

/* SPRITE READ [#]n, x, y, w, h */
static void sprite_read(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    counts(vm, a, 5, 1u << 5);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    int x = bind_arg_coord(a, 1), y = bind_arg_coord(a, 2);
    int w = bind_arg_coord(a, 3), h = bind_arg_coord(a, 4);
    bind_sprite_check(vm, b, gfx_spr_read(&b->sprites, &b->gfx, n, x, y, w, h));
}

/* SPRITE COPY [#]n, [#]first, count */
static void sprite_copy(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    counts(vm, a, 3, 1u << 3);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    need_loaded(vm, b, n);
    int first = (int)bas_arg_int(a, 1, 1, GFX_SPRITES);
    int count = (int)bas_arg_int(a, 2, 1, GFX_SPRITES - 1);
    bind_sprite_check(vm, b, gfx_spr_copy(&b->sprites, n, first, count));
}

/* SPRITE NEXT [#]n, x, y */
static void sprite_next(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    counts(vm, a, 3, 1u << 3);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    if (!buf(b, n)->defined)
        bas_error(vm, "Buffer not in use");
    gfx_sprite_buf *s = buf(b, n);
    int x = (int)bas_arg_int(a, 1, -s->w + 1, b->gfx.hres - 1);
    int y = (int)bas_arg_int(a, 2, -s->h + 1, b->gfx.vres - 1);
    bind_sprite_check(vm, b, gfx_spr_next(&b->sprites, n, x, y));
}

/* SPRITE WRITE [#]n, x, y [, rot] */
static void sprite_write(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 4, 1u << 3 | 1u << 4);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    need_loaded(vm, b, n);
    gfx_sprite_buf *s = buf(b, n);
    int x = (int)bas_arg_int(a, 1, -s->w + 1, b->gfx.hres);
    int y = (int)bas_arg_int(a, 2, -s->h + 1, b->gfx.vres);
    int rot = na == 4 ? (int)bas_arg_int(a, 3, 0, 7) : 4;
    bind_sprite_check(vm, b, gfx_spr_write(&b->sprites, &b->gfx, n, x, y, rot));
}

/* SPRITE SCROLL x, y [, fill]: fill a colour, -1 none, -2 (default) wrap */
static void sprite_scroll(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int na = counts(vm, a, 3, 1u << 2 | 1u << 3);
    need_shown_ok(vm, b);
    int W = b->gfx.hres, H = b->gfx.vres;
    int x = (int)bas_arg_int(a, 0, -W / 2 - 1, W);
    int y = (int)bas_arg_int(a, 1, -H / 2 - 1, H);
    int32_t fill = na == 3 ? bind_arg_colour(a, 2, -2, 0xFFFFFF, -2) : -2;
    bind_sprite_check(vm, b, gfx_spr_scroll(&b->sprites, &b->gfx, x, y, fill));
    bind_sprite_post(b);
}

/* SPRITE STATIC [#]n, x, y, w, h | STATIC [#]n, OFF | STATIC CLEAR */
static void sprite_static(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    if (bas_arg_word(a, "CLEAR")) {
        gfx_spr_static_clear(&b->sprites);
        b->spr_st_irq = 0; /* the firmware drops STINTERRUPT too */
        return;
    }
    int na = counts(vm, a, 5, ~0u);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPR_STATICS);
    size_t len = 0;
    const char *t = na == 2 ? bas_arg_text(a, 1, &len) : NULL;
    if (na == 2 && bas_arg_is_word(a, 1) && len == 3 && strncasecmp(t, "OFF", 3) == 0) {
        gfx_spr_static_set(&b->sprites, n, false, 0, 0, 0, 0);
        return;
    }
    if (na != 5)
        bas_error(vm, "Invalid syntax");
    int x = (int)bas_arg_int(a, 1, -32768, 32767);
    int y = (int)bas_arg_int(a, 2, -32768, 32767);
    int w = (int)bas_arg_int(a, 3, 1, 32767);
    int h = (int)bas_arg_int(a, 4, 1, 32767);
    gfx_spr_static_set(&b->sprites, n, true, x, y, w, h);
}

/* SPRITE INTERRUPT routine / STINTERRUPT routine */
static void sprite_interrupt(bas_vm *vm, bas_args *a, bind_ctx *b, int *slot)
{
    (void)vm;
    bas_arg_check(a, 1, 1);
    *slot = bas_arg_interrupt(a, 0) + 1;
    bind_sprite_post(b); /* a collision found before now fires at once */
}

static void cmd_sprite(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    gfx_sprites *sp = &b->sprites;
    if (bas_arg_words(a, "SHOW SAFE"))
        sprite_show(vm, a, b, true);
    else if (bas_arg_word(a, "SHOW"))
        sprite_show(vm, a, b, false);
    else if (bas_arg_words(a, "HIDE ALL")) {
        bas_arg_check(a, 0, 0);
        bind_sprite_check(vm, b, gfx_spr_hide_all(sp, &b->gfx));
    } else if (bas_arg_word(a, "RESTORE")) {
        bas_arg_check(a, 0, 0);
        bind_sprite_check(vm, b, gfx_spr_restore(sp, &b->gfx));
        bind_sprite_post(b);
    } else if (bas_arg_words(a, "HIDE SAFE"))
        sprite_hide(vm, a, b, true);
    else if (bas_arg_word(a, "HIDE"))
        sprite_hide(vm, a, b, false);
    else if (bas_arg_word(a, "SWAP"))
        sprite_swap(vm, a, b);
    else if (bas_arg_word(a, "READ"))
        sprite_read(vm, a, b);
    else if (bas_arg_word(a, "COPY"))
        sprite_copy(vm, a, b);
    else if (bas_arg_word(a, "LOADARRAY"))
        sprite_loadarray(vm, a, b);
    else if (bas_arg_word(a, "LOADBMP"))
        bind_sprite_loadbmp(vm, a, b);
    else if (bas_arg_word(a, "LOADPNG"))
        bind_sprite_loadpng(vm, a, b);
    else if (bas_arg_word(a, "LOAD"))
        sprite_load(vm, a, b);
    else if (bas_arg_word(a, "STATIC"))
        sprite_static(vm, a, b);
    else if (bas_arg_word(a, "STINTERRUPT"))
        sprite_interrupt(vm, a, b, &b->spr_st_irq);
    else if (bas_arg_word(a, "NOSTINTERRUPT")) {
        bas_arg_check(a, 0, 0);
        b->spr_st_irq = 0;
    } else if (bas_arg_word(a, "INTERRUPT"))
        sprite_interrupt(vm, a, b, &b->spr_irq);
    else if (bas_arg_word(a, "NOINTERRUPT")) {
        bas_arg_check(a, 0, 0);
        b->spr_irq = 0;
    } else if (bas_arg_word(a, "CLOSE"))
        sprite_close(vm, a, b);
    else if (bas_arg_word(a, "NEXT"))
        sprite_next(vm, a, b);
    else if (bas_arg_word(a, "WRITE"))
        sprite_write(vm, a, b);
    else if (bas_arg_word(a, "MOVE")) {
        bas_arg_check(a, 0, 0);
        bind_sprite_check(vm, b, gfx_spr_move(sp, &b->gfx));
        bind_sprite_post(b);
    } else if (bas_arg_word(a, "SCROLL"))
        sprite_scroll(vm, a, b);
    else if (bas_arg_word(a, "SET")) {
        if (!bas_arg_word(a, "TRANSPARENT"))
            bas_error(vm, "Invalid syntax");
        sprite_transparent(vm, a, b);
    } else if (bas_arg_word(a, "TRANSPARENT"))
        /* [compat] the raycaster manual's spelling, accepted as an alias;
         * the firmware knows only SET TRANSPARENT (spec 10.3) */
        sprite_transparent(vm, a, b);
    else
        bas_error(vm, "Invalid syntax");
}

int bind_sprite_register(bind_ctx *b, bas_vm *vm)
{
    if (bas_add_command(vm, "SPRITE", cmd_sprite, b))
        return -1;
    return bind_sprite_fun_register(b, vm);
}
