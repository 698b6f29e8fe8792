/* cmd_sprite.c - SPRITE LOADARRAY / LOAD / SET TRANSPARENT (and the short
 * TRANSPARENT) / CLOSE (spec 10): the buffers 1-64 RAY SPRITE draws from.
 * File names are resolved on the drives A: and B: (bind_files.h). */
#include "bind_files.h"
#include "bind_int.h"

#include <stdlib.h>
#include <string.h>

#include "fwfmt.h"
#include "raymite/ray_messages.h"

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* SPRITE LOADARRAY [#]n, w, h, a() */
static void sprite_loadarray(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 4, 4);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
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
    bind_gfx_check(vm, s);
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
     * it has no extension, as the firmware's loadsprite does. */
    char *path = bind_file_path(b, name, len, 0, ".spr");
    gfx_spr_error err = {0};
    gfx_status s = gfx_sprite_load_file(&b->sprites, path, start, mode, b->gfx.hres,
                                        b->gfx.vres, &err);
    free(path); /* before any error: bas_error does not return */
    if (s == GFX_ERR_SPR_SIZE)
        bind_fail(vm, RAY_MSG_RANGE, (int)err.value, (int)err.lo, (int)err.hi);
    if (s == GFX_ERR_SPR_SHORT)
        bind_fail(vm, "Sprite file too short at line %", err.line);
    bind_gfx_check(vm, s);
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
        return;
    }
    bas_arg_check(a, 1, 1);
    int n = (int)bas_arg_int(a, 0, 1, GFX_SPRITES);
    bind_gfx_check(vm, gfx_sprite_close(&b->sprites, n));
}

static void cmd_sprite(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (bas_arg_word(a, "LOADARRAY"))
        sprite_loadarray(vm, a, b);
    else if (bas_arg_word(a, "LOAD"))
        sprite_load(vm, a, b);
    else if (bas_arg_word(a, "SET")) {
        if (!bas_arg_word(a, "TRANSPARENT"))
            bas_error(vm, "Invalid syntax");
        sprite_transparent(vm, a, b);
    } else if (bas_arg_word(a, "TRANSPARENT"))
        /* [compat] the raycaster manual's spelling, accepted as an alias;
         * the firmware knows only SET TRANSPARENT (spec 10.3) */
        sprite_transparent(vm, a, b);
    else if (bas_arg_word(a, "CLOSE"))
        sprite_close(vm, a, b);
    else
        bas_error(vm, "Invalid syntax");
}

int bind_sprite_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "SPRITE", cmd_sprite, b);
}
