/* cmd_paint.c - FILL, BEZIER, MANDELBROT and LINE AA: the firmware 6.03's
 * argument forms, ranges and error texts; drawing left to gfx_paint.h. */
#include "bind_int.h"

#include <math.h>

#define COLOUR_MAX 0xFFFFFFF /* getColour's range */

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* FILL x, y, c [, boundary] */
static void cmd_fill(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    int n = bas_arg_count(a);
    if (n != 3 && n != 4)
        bas_error(vm, "Invalid syntax");
    int x = (int)bas_arg_int(a, 0, 0, gs->hres - 1);
    int y = (int)bas_arg_int(a, 1, 0, gs->vres - 1);
    int32_t c = (int32_t)bas_arg_int(a, 2, 0, COLOUR_MAX);
    int32_t b = n == 4 ? (int32_t)bas_arg_int(a, 3, 0, COLOUR_MAX) : -1;
    bind_gfx_check(vm, gfx_fill(gs, x, y, c, b));
}

/* A whole one-dimensional integer array (the firmware's parseintegerarray). */
static const int64_t *int_array(bas_vm *vm, bas_args *a, int i, size_t *count)
{
    bas_array arr;
    if (!bas_arg_array(a, i, &arr) || arr.type != BAS_INTEGER)
        bind_fail(vm, "Argument % must be an integer array", i + 1);
    if (arr.ndim != 1)
        bind_fail(vm, "Argument % must be a 1D integer point array", i + 1);
    *count = arr.count;
    return arr.ints;
}

/* BEZIER x%(), y%() [, n [, colour]] (colour defaults to WHITE, not the
 * foreground, as on the device) */
static void cmd_bezier(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    if (bas_arg_count(a) < 2)
        bas_error(vm, "Invalid syntax");
    bas_arg_check(a, 2, 4);
    size_t nx, ny;
    const int64_t *x = int_array(vm, a, 0, &nx);
    const int64_t *y = int_array(vm, a, 1, &ny);
    if (nx != ny)
        bas_error(vm, "Array size mismatch");
    /* [compat] the firmware's tables hold 16 points and more overrun
     * them; here more is an error */
    int64_t hi = nx < GFX_BEZIER_MAX ? (int64_t)nx : GFX_BEZIER_MAX;
    int64_t n = (int64_t)nx;
    if (bas_arg_present(a, 2))
        n = bas_arg_int(a, 2, 2, hi);
    else if (n > GFX_BEZIER_MAX)
        bas_error(vm, "%lld is invalid (valid is 2 to %d)", (long long)n, GFX_BEZIER_MAX);
    int32_t c = bind_arg_colour(a, 3, 0, COLOUR_MAX, 0xFFFFFF);
    bind_gfx_check(vm, gfx_bezier(gs, x, y, (int)n, c));
}

/* Ctrl-C between MANDELBROT's rows */
static bool mandel_row(void *p)
{
    bind_ctx *b = p;
    return !(b->plat && plat_stop_reason(b->plat) == PLAT_STOP_BREAK);
}

static void mandel_draw(bind_ctx *b)
{
    gfx_mandel_draw(&b->gfx, &b->mandel, mandel_row, b);
    bind_check_break(b);
}

/* MANDELBROT [DRAW] [maxiter] | PAN dx, dy | ZOOM f | CENTRE x, y | RESET */
static void cmd_mandelbrot(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    gfx_state *gs = &b->gfx;
    gfx_mandel *m = &b->mandel;
    if (!m->ready)
        gfx_mandel_reset(m, gs);
    if (bas_arg_word(a, "PAN")) {
        if (bas_arg_count(a) != 2)
            bas_error(vm, "Invalid syntax");
        int64_t dx = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
        int64_t dy = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
        gfx_mandel_pan(m, dx, dy);
    } else if (bas_arg_word(a, "ZOOM")) {
        bas_arg_check(a, 1, 1);
        double f = bas_arg_float(a, 0);
        if (f <= 0.0)
            bas_error(vm, "Zoom factor must be > 0");
        gfx_mandel_zoom(m, f);
    } else if (bas_arg_word(a, "CENTRE") || bas_arg_word(a, "CENTER")) {
        if (bas_arg_count(a) != 2)
            bas_error(vm, "Invalid syntax");
        int px = (int)bas_arg_int(a, 0, 0, gs->hres - 1);
        int py = (int)bas_arg_int(a, 1, 0, gs->vres - 1);
        gfx_mandel_centre(m, gs, px, py);
    } else if (bas_arg_word(a, "RESET")) {
        bas_arg_check(a, 0, 0);
        gfx_mandel_reset(m, gs);
        return;
    } else {
        bas_arg_word(a, "DRAW");
        bas_arg_check(a, 0, 1);
        if (bas_arg_present(a, 0))
            m->maxiter = (int)bas_arg_int(a, 0, 1, 10000);
    }
    mandel_draw(b);
}

bool bind_line_aa(bas_vm *vm, bas_args *a, void *ud)
{
    if (!bas_arg_word(a, "AA"))
        return false;
    gfx_state *gs = &ctx(ud)->gfx;
    bas_arg_check(a, 4, 6);
    double p[4];
    for (int i = 0; i < 4; i++) {
        p[i] = bas_arg_float(a, i);
        if (!isfinite(p[i]))
            bas_error(vm, "Number out of bounds");
    }
    int w = (int)bind_arg_int_or(a, 4, 1, 100, 1);
    int32_t c = bind_arg_colour(a, 5, 0, 0xFFFFFF, gs->fg);
    bind_gfx_check(vm, gfx_line_aa(gs, p[0], p[1], p[2], p[3], w, c));
    return true;
}

int bind_paint_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "FILL", cmd_fill, b) ||
                   bas_add_command(vm, "BEZIER", cmd_bezier, b) ||
                   bas_add_command(vm, "MANDELBROT", cmd_mandelbrot, b)
               ? -1
               : 0;
}
