/* cmd_framebuffer_lcd.c - FRAMEBUFFER on the LCD editions (picocalc, lcd),
 * as the firmware's non-VGA build has it (the manual's "NOT HDMI AND VGA
 * VERSIONS"): CREATE, LAYER, WRITE, CLOSE, COPY [, B], WAIT, MERGE [col]
 * [, B | R [, rate] | A] and SYNC, with that build's messages. F and L are
 * RGB121 buffers (src/gfx/fb_lcd.c); the panel N shows neither until a
 * COPY or MERGE puts them there. The second CPU's background work (COPY
 * ..., B and MERGE ..., B) is done at once here; MERGE ..., R repeats the
 * merge at polls, at its rate or every 1/60 s. */
#include "bind_int.h"

#include <string.h>

#define MERGE_RATE_MAX (60 * 10 * 1000) /* ms, the firmware's limit */
#define SYNC_TIMEOUT_MS 100.0           /* SYNC waits at most this */

static double now_ms(bind_ctx *b)
{
    return b->plat ? plat_now_ms(b->plat) : 0.0;
}

/* One merge onto the panel, the frame shown. */
static void merge_now(bind_ctx *b, int colour)
{
    gfx_lcd_merge(&b->gfx, colour);
    bind_presented(b);
}

void bind_merge_poll(bind_ctx *b)
{
    if (!b->merge_on || now_ms(b) < b->merge_due_ms)
        return;
    if (!b->gfx.buf[GFX_BUF_F] || !b->gfx.buf[GFX_BUF_L]) {
        b->merge_on = false;
        return;
    }
    gfx_lcd_merge(&b->gfx, b->merge_colour);
    if (b->plat)
        plat_copy_to_n(b->plat);
    double step = b->merge_rate_ms > 1000.0 / 60.0 ? b->merge_rate_ms : 1000.0 / 60.0;
    b->merge_due_ms = now_ms(b) + step;
}

/* Argument i is exactly the one letter c (the firmware's checkstring). */
static bool letter(bas_args *a, int i, char c)
{
    size_t len = 0;
    const char *t = bas_arg_text(a, i, &len);
    return t && bas_arg_is_word(a, i) && len == 1 && (t[0] & ~0x20) == c;
}

/* N, L or F as a bare letter of argument i; else "Invalid syntax". */
static gfx_buf buffer_letter(bas_vm *vm, bas_args *a, int i)
{
    if (letter(a, i, 'N'))
        return GFX_BUF_N;
    if (letter(a, i, 'L'))
        return GFX_BUF_L;
    if (letter(a, i, 'F'))
        return GFX_BUF_F;
    bas_error(vm, "Invalid syntax");
}

static void lcd_write(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_buf w;
    if (bas_arg_count(a) == 1 && bas_arg_is_word(a, 0) &&
        (letter(a, 0, 'N') || letter(a, 0, 'L') || letter(a, 0, 'F'))) {
        w = buffer_letter(vm, a, 0);
    } else {
        if (bas_arg_count(a) != 1)
            bas_error(vm, "Invalid syntax");
        size_t len = 0;
        const char *s = bas_arg_str(a, 0, &len);
        char c = len == 1 ? (char)(s[0] & ~0x20) : 0;
        if (c == 'N')
            w = GFX_BUF_N;
        else if (c == 'L')
            w = GFX_BUF_L;
        else if (c == 'F')
            w = GFX_BUF_F;
        else
            bas_error(vm, "Invalid syntax");
    }
    if (w == GFX_BUF_N) {
        if (b->merge_on)
            bas_error(vm, "Display in use for merged operation");
    } else if (!b->gfx.buf[w]) {
        bas_error(vm, w == GFX_BUF_L ? "Layer buffer not created" : "Frame buffer not created");
    }
    bind_gfx_check(vm, gfx_fb_write(&b->gfx, w));
}

/* CLOSE F | L | anything else (all): a running merge stops first. */
static void lcd_close(bas_args *a, bind_ctx *b)
{
    b->merge_on = false;
    gfx_state *gs = &b->gfx;
    if (bas_arg_count(a) >= 1 && letter(a, 0, 'F')) {
        if (gs->target != GFX_BUF_L)
            gfx_fb_write(gs, GFX_BUF_N);
        gfx_fb_close(gs, GFX_BUF_F);
    } else if (bas_arg_count(a) >= 1 && letter(a, 0, 'L')) {
        if (gs->target != GFX_BUF_F)
            gfx_fb_write(gs, GFX_BUF_N);
        gfx_fb_close(gs, GFX_BUF_L);
    } else {
        gfx_fb_close_all(gs);
    }
}

static void lcd_copy(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = bas_arg_count(a);
    if (n != 2 && n != 3)
        bas_error(vm, "Invalid syntax");
    if (n == 3 && !letter(a, 2, 'B'))
        bas_error(vm, "Invalid syntax");
    gfx_buf from = buffer_letter(vm, a, 0), to = buffer_letter(vm, a, 1);
    gfx_state *gs = &b->gfx;
    /* the firmware's checks: a destination N overrides the source's
     * N, so N to N finds no source buffer */
    if (to == GFX_BUF_N || from != GFX_BUF_N) {
        if (from == GFX_BUF_N || !gs->buf[from])
            bas_error(vm, "Source buffer not created");
    }
    if (to != GFX_BUF_N && !gs->buf[to])
        bas_error(vm, "Destination buffer not created");
    if (from == to)
        return;
    gfx_lcd_copy(gs, from, to);
    if (to == GFX_BUF_N)
        bind_presented(b);
}

static void lcd_merge(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_state *gs = &b->gfx;
    if (!gs->buf[GFX_BUF_L])
        bas_error(vm, "Layer not created");
    if (!gs->buf[GFX_BUF_F])
        bas_error(vm, "Framebuffer not created");
    int n = bas_arg_count(a);
    if (n > 3)
        bas_error(vm, "Invalid syntax");
    int colour = n >= 1 && bas_arg_present(a, 0) ? (int)bas_arg_int(a, 0, 0, 15) : 0;
    char mode = 0;
    if (n >= 2 && bas_arg_present(a, 1)) {
        if (letter(a, 1, 'B'))
            mode = 'B';
        else if (letter(a, 1, 'R'))
            mode = 'R';
        else if (letter(a, 1, 'A'))
            mode = 'A';
        else
            bas_error(vm, "Invalid syntax");
    }
    if (mode == 'R') {
        double rate = n == 3 ? (double)bas_arg_int(a, 2, 0, MERGE_RATE_MAX) : 0.0;
        if (gs->target == GFX_BUF_N)
            gfx_fb_write(gs, GFX_BUF_F);
        b->merge_on = true;
        b->merge_colour = colour;
        b->merge_rate_ms = rate;
        b->merge_due_ms = now_ms(b);
        bind_merge_poll(b);
    } else if (mode == 'A') {
        b->merge_on = false;
    } else {
        merge_now(b, colour);
    }
}

/* SYNC: until the second CPU's next merge is done, at most 100 ms. */
static void lcd_sync(bind_ctx *b)
{
    if (b->merge_on) {
        b->merge_due_ms = now_ms(b);
        bind_merge_poll(b);
        return;
    }
    if (b->plat) {
        plat_pause(b->plat, SYNC_TIMEOUT_MS);
        bind_check_break(b);
    }
}

void bind_framebuffer_lcd(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_state *gs = &b->gfx;
    if (bas_arg_word(a, "CREATE")) {
        /* the LCD build reads nothing after CREATE (CREATE 2 is F too) */
        if (gs->buf[GFX_BUF_F])
            bas_error(vm, "Framebuffer already exists");
        bind_gfx_check(vm, gfx_fb_create(gs, GFX_BUF_F));
    } else if (bas_arg_word(a, "WRITE")) {
        lcd_write(vm, a, b);
    } else if (bas_arg_word(a, "SYNC")) {
        lcd_sync(b);
    } else if (bas_arg_word(a, "MERGE")) {
        lcd_merge(vm, a, b);
    } else if (bas_arg_word(a, "LAYER")) {
        if (gs->buf[GFX_BUF_L])
            bas_error(vm, "Layer already exists");
        bind_gfx_check(vm, gfx_fb_layer(gs, false, 0));
    } else if (bas_arg_word(a, "WAIT")) {
        if (b->plat) {
            plat_frame_wait(b->plat);
            bind_check_break(b);
        }
    } else if (bas_arg_word(a, "CLOSE")) {
        lcd_close(a, b);
    } else if (bas_arg_word(a, "COPY")) {
        lcd_copy(vm, a, b);
    } else {
        bas_error(vm, "Invalid syntax");
    }
}
