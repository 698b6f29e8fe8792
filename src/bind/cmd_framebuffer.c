/* cmd_framebuffer.c - FRAMEBUFFER CREATE / LAYER / WRITE / COPY / CLOSE /
 * WAIT (spec 9); BLIT is cmd_blit.c: parsing, the firmware's messages, and
 * telling the platform when N was presented or a refresh is waited for. */
#include "bind_int.h"

#define RGB_MAX 0xFFFFFF

static bind_ctx *ctx(void *ud)
{
    return ud;
}

static void frame_wait(bind_ctx *b)
{
    if (b->plat) {
        plat_frame_wait(b->plat);
        bind_check_break(b);
    }
}

/* FRAMEBUFFER CREATE [2] */
static void fb_create(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_buf which = GFX_BUF_F;
    if (bas_arg_check(a, 0, 1) == 1) {
        size_t len = 0;
        const char *t = bas_arg_text(a, 0, &len);
        if (len != 1 || t[0] != '2')
            bas_error(vm, "Invalid syntax");
        which = GFX_BUF_2;
    }
    bind_gfx_check(vm, gfx_fb_create(&b->gfx, which));
}

/* FRAMEBUFFER LAYER [TOP] [colour]: the transparent palette index 0..15 */
static void fb_layer(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bool top = bas_arg_word(a, "TOP") != 0;
    bas_arg_check(a, 0, 1);
    int c = (int)bind_arg_int_or(a, 0, 0, b->gfx.bpp == 8 ? 255 : 15, 0);
    bind_gfx_check(vm, gfx_fb_layer(&b->gfx, top, c));
}

/* FRAMEBUFFER WRITE N | F | L | T | 2 | string */
static void fb_write(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 1, 1);
    bool from_string = false;
    gfx_buf which = bind_arg_buffer(vm, a, 0, &from_string);
    gfx_status s = gfx_fb_write(&b->gfx, which);
    if (s == GFX_ERR_NO_T && from_string)
        bas_error(vm, "Layer Top not created");
    bind_gfx_check(vm, s);
}

/* FRAMEBUFFER COPY from, to [, B] */
static void fb_copy(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = bas_arg_check(a, 2, 3);
    gfx_buf from = bind_arg_buffer(vm, a, 0, NULL);
    gfx_buf to = bind_arg_buffer(vm, a, 1, NULL);
    if (n == 3) {
        size_t len = 0;
        const char *t = bas_arg_text(a, 2, &len);
        if (!bas_arg_is_word(a, 2) || len != 1 || (t[0] != 'B' && t[0] != 'b'))
            bas_error(vm, "Invalid syntax");
        frame_wait(b);
    }
    bool to_n = false;
    bind_gfx_check(vm, gfx_fb_copy(&b->gfx, from, to, &to_n));
    if (to_n)
        bind_presented(b);
}

/* FRAMEBUFFER CLOSE [F | L | T | 2] */
static void fb_close(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    if (bas_arg_check(a, 0, 1) == 0) {
        gfx_fb_close_all(&b->gfx);
        return;
    }
    bind_gfx_check(vm, gfx_fb_close(&b->gfx, bind_arg_buffer(vm, a, 0, NULL)));
}

static void cmd_framebuffer(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (b->gfx.edition == GFX_ED_LCD) { /* 4-bit buffers over an RGB565 panel */
        bind_framebuffer_lcd(vm, a, b);
        return;
    }
    if (bas_arg_word(a, "CREATE"))
        fb_create(vm, a, b);
    else if (bas_arg_word(a, "LAYER"))
        fb_layer(vm, a, b);
    else if (bas_arg_word(a, "WRITE"))
        fb_write(vm, a, b);
    else if (bas_arg_word(a, "COPY"))
        fb_copy(vm, a, b);
    else if (bas_arg_word(a, "CLOSE"))
        fb_close(vm, a, b);
    else if (bas_arg_word(a, "WAIT")) {
        bas_arg_check(a, 0, 0);
        frame_wait(b);
    } else
        bas_error(vm, "Invalid syntax");
}

int bind_framebuffer_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "FRAMEBUFFER", cmd_framebuffer, b) ? -1 : 0;
}
