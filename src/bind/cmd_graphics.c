/* cmd_graphics.c - MODE, CLS, PIXEL, LINE, BOX, CIRCLE, TEXT, COLOUR, FONT
 * and the functions RGB(), PIXEL(), MM.HRES, MM.VRES, MM.INFO(): argument
 * parsing and range checks (spec 8), drawing left to gfx. */
#include "bind_int.h"

#include <math.h>
#include <string.h>

#define RGB_MAX 0xFFFFFF
#define COLOUR_MAX 0xFFFFFFF /* COLOUR accepts 28 bits (spec 8.11) */

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* CLS [colour] */
static void cmd_cls(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    bas_arg_check(a, 0, 1);
    int32_t c = bind_arg_colour(a, 0, 0, RGB_MAX, -1);
    bind_gui_cls(ctx(ud)); /* the firmware's CLS hides every GUI control first */
    gfx_cls(&ctx(ud)->gfx, c);
}

/* PIXEL(x, y): the nominal 24-bit colour of a pixel of the write target.
 * Off the screen the firmware's ReadBuffer clamps the coordinates onto
 * it, so PIXEL(-5, 10) reads (0, 10). */
static bas_value fun_pixel(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    bas_arg_check(a, 2, 2);
    int64_t x = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
    int64_t y = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    x = x < 0 ? 0 : x >= gs->hres ? gs->hres - 1 : x;
    y = y < 0 ? 0 : y >= gs->vres ? gs->vres - 1 : y;
    uint32_t rgb = 0;
    bind_gfx_check(vm, gfx_pixel_get(gs, (int)x, (int)y, &rgb));
    return bas_int(rgb);
}

/* Moves the ends of the segment (x1, y1)-(x2, y2) that lie beyond
 * +-BIND_COORD_MAX along the segment onto the edge of that square
 * (Liang-Barsky), so that saturating them cannot change the slope of what
 * is drawn on screen. False when the segment misses the square (it is far
 * off-screen). The moved ends are rounded, which shifts the line on screen
 * by well under a pixel. */
static bool clip_far(int64_t *x1, int64_t *y1, int64_t *x2, int64_t *y2)
{
    const double m = BIND_COORD_MAX;
    double ax = (double)*x1, ay = (double)*y1, dx = (double)*x2 - ax,
           dy = (double)*y2 - ay;
    double t0 = 0, t1 = 1;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {ax + m, m - ax, ay + m, m - ay};
    for (int k = 0; k < 4; k++) {
        if (p[k] == 0) {
            if (q[k] < 0)
                return false;
            continue;
        }
        double r = q[k] / p[k];
        if (p[k] < 0 && r > t0)
            t0 = r;
        else if (p[k] > 0 && r < t1)
            t1 = r;
    }
    if (t0 > t1)
        return false;
    if (t1 < 1) {
        *x2 = llround(ax + t1 * dx);
        *y2 = llround(ay + t1 * dy);
    }
    if (t0 > 0) {
        *x1 = llround(ax + t0 * dx);
        *y1 = llround(ay + t0 * dy);
    }
    return true;
}

/* LINE x1, y1, x2, y2 [, lw [, c]]; empty x2/y2 take the last position */
static void cmd_line(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    if (bind_line_plot(vm, a, ud) || bind_line_aa(vm, a, ud) ||
        bind_line_graph(vm, a, ud) || bind_line_arrays(vm, a, ud))
        return;
    bas_arg_check(a, 2, 6);
    int64_t x1 = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
    int64_t y1 = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    int64_t x2 = bas_arg_present(a, 2) ? bas_arg_int(a, 2, INT64_MIN, INT64_MAX) : gs->last_x;
    int64_t y2 = bas_arg_present(a, 3) ? bas_arg_int(a, 3, INT64_MIN, INT64_MAX) : gs->last_y;
    int lw = (int)bind_arg_int_or(a, 4, -100, 100, 1);
    int32_t c = bind_arg_colour(a, 5, 0, RGB_MAX, gs->fg);
    int end_x = bind_coord_clip(x2), end_y = bind_coord_clip(y2);
    if (clip_far(&x1, &y1, &x2, &y2))
        bind_gfx_check(vm, gfx_line(gs, (int)x1, (int)y1, (int)x2, (int)y2, lw, c));
    /* the graphics position is the line's own end, not where it was cut:
     * a zero-width line draws nothing and only moves it */
    bind_gfx_check(vm, gfx_line(gs, end_x, end_y, end_x, end_y, 0, c));
}

/* BOX x, y, w, h [, lw [, c [, fill]]] */
static void cmd_box(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    if (bind_box_arrays(vm, a, ud))
        return;
    bas_arg_check(a, 4, 7);
    int x = bind_arg_coord(a, 0);
    int y = bind_arg_coord(a, 1);
    int w = bind_arg_coord(a, 2);
    int h = bind_arg_coord(a, 3);
    int lw = (int)bind_arg_int_or(a, 4, 0, 100, 1);
    int32_t c = bind_arg_colour(a, 5, 0, RGB_MAX, gs->fg);
    int32_t fill = bind_arg_colour(a, 6, -1, RGB_MAX, -1);
    bind_gfx_check(vm, gfx_box(gs, x, y, w, h, lw, c, fill));
}

/* CIRCLE x, y, r [, lw [, aspect [, c [, fill]]]] */
static void cmd_circle(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    if (bind_circle_arrays(vm, a, ud))
        return;
    bas_arg_check(a, 3, 7);
    int x = bind_arg_coord(a, 0);
    int y = bind_arg_coord(a, 1);
    int r = bind_arg_coord(a, 2);
    int lw = (int)bind_arg_int_or(a, 3, 0, 100, 1);
    double aspect = bas_arg_present(a, 4) ? bas_arg_float(a, 4) : 1.0;
    if (!isfinite(aspect)) /* any finite aspect draws, as on the device */
        bas_error(vm, "Number out of bounds");
    int32_t c = bind_arg_colour(a, 5, 0, RGB_MAX, gs->fg);
    int32_t fill = bind_arg_colour(a, 6, -1, RGB_MAX, -1);
    bind_gfx_check(vm, gfx_circle(gs, x, y, r, lw, aspect, c, fill));
}

/* The justification of TEXT: bare letters (TEXT 10, 10, "Hi", CM) or a
 * string expression. A bare word ending in '$' is a string variable. */
static void text_justify(bas_vm *vm, bas_args *a, gfx_text_style *st)
{
    if (!bas_arg_present(a, 3))
        return;
    size_t len = 0;
    const char *j = bas_arg_text(a, 3, &len);
    if (!bas_arg_is_word(a, 3) || j[len - 1] == '$')
        j = bas_arg_str(a, 3, &len);
    bind_gfx_check(vm, gfx_text_justify(st, j, len));
}

/* TEXT x, y, s$ [, just [, font [, scale [, fc [, bc]]]]] */
static void cmd_text(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    bas_arg_check(a, 3, 8);
    int x = bind_arg_coord(a, 0);
    int y = bind_arg_coord(a, 1);
    size_t len = 0;
    const char *s = bas_arg_str(a, 2, &len);
    gfx_text_style st;
    gfx_text_style_default(gs, &st);
    text_justify(vm, a, &st);
    if (bas_arg_present(a, 4)) {
        st.font = (int)bas_arg_int(a, 4, 1, GFX_FONT_SLOTS);
        int cw, ch;
        if (!gfx_font_cell(gs, st.font, &cw, &ch))
            bas_error(vm, "Invalid font #%d", st.font);
    }
    st.scale = (int)bind_arg_int_or(a, 5, 1, GFX_SCALE_MAX, st.scale);
    st.fc = bind_arg_colour(a, 6, 0, RGB_MAX, st.fc);
    st.bc = bind_arg_colour(a, 7, -1, RGB_MAX, st.bc);
    bind_gfx_check(vm, gfx_text(gs, x, y, s, len, &st));
}

/* COLOUR fg [, bg] (also COLOR) */
/* COLOR fg [, bg]: only the COLOUR spelling has the MAP form (the
 * firmware's token is "Colour Map"), so `Color Map(1), 0` sets the colour
 * to the value of the MAP() function (Testfiles/demo.bas does this). */
static void cmd_color(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    bas_arg_check(a, 1, 2);
    int32_t fg = (int32_t)bas_arg_int(a, 0, 0, COLOUR_MAX);
    bool has_bg = bas_arg_present(a, 1);
    int32_t bg = has_bg ? (int32_t)bas_arg_int(a, 1, 0, COLOUR_MAX) : 0;
    gfx_colour(&ctx(ud)->gfx, fg, has_bg, bg);
}

static void cmd_colour(bas_vm *vm, bas_args *a, void *ud)
{
    if (bas_arg_word(a, "MAP")) {
        bind_colour_map(vm, a);
        return;
    }
    cmd_color(vm, a, ud);
}

/* FONT [#]n [, scale] */
static void cmd_font(bas_vm *vm, bas_args *a, void *ud)
{
    bas_arg_check(a, 1, 2);
    int n = (int)bas_arg_int(a, 0, 1, GFX_FONT_SLOTS);
    int scale = (int)bind_arg_int_or(a, 1, 1, GFX_SCALE_MAX, 1);
    gfx_status s = gfx_font(&ctx(ud)->gfx, n, scale);
    if (s == GFX_ERR_NO_FONT)
        bas_error(vm, "Invalid font number #%d", n);
    bind_gfx_check(vm, s);
}

/* TILE x, y [, fc [, bc [, w [, h]]]] | TILE RESET | TILE HEIGHT h (MODE 1) */
static void cmd_tile(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    if (!gs->tile_fg)
        bas_error(vm, "Invalid for this screen mode");
    if (bas_arg_word(a, "RESET")) {
        bind_gfx_check(vm, gfx_tile_reset(gs));
        return;
    }
    if (bas_arg_word(a, "HEIGHT")) {
        if (gs->target != GFX_BUF_N)
            bas_error(vm, "Not available when write is set to a buffer");
        bas_arg_check(a, 1, 1);
        bind_gfx_check(vm, gfx_tile_height(gs, (int)bas_arg_int(a, 0, 12, gs->vres)));
        return;
    }
    if (bas_arg_count(a) < 3)
        bas_error(vm, "Syntax error");
    bas_arg_check(a, 3, 6);
    int x = (int)bas_arg_int(a, 0, 0, gs->tiles_x);
    int y = (int)bas_arg_int(a, 1, 0, gs->tiles_y);
    int32_t fc = bind_arg_colour(a, 2, 0, COLOUR_MAX, -1);
    int32_t bc = bind_arg_colour(a, 3, 0, COLOUR_MAX, -1);
    int w = (int)bind_arg_int_or(a, 4, 1, gs->tiles_x - x, 1);
    int h = (int)bind_arg_int_or(a, 5, 1, gs->tiles_y - y, 1);
    bind_gfx_check(vm, gfx_tile(gs, x, y, fc, bc, w, h));
}

/* RGB(r, g, b) or RGB(name) */
static bas_value fun_rgb(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n == 1) {
        size_t len = 0;
        const char *t = bas_arg_text(a, 0, &len);
        uint32_t rgb = 0;
        if (!bas_arg_is_word(a, 0) || !gfx_colour_by_name(t, len, &rgb))
            bas_error(vm, "Invalid colour: %.*s", (int)len, t ? t : "");
        return bas_int(rgb);
    }
    if (n != 3) /* the firmware's argument split: Invalid syntax */
        bas_error(vm, "Invalid syntax");
    int64_t r = bas_arg_int(a, 0, 0, 255);
    int64_t g = bas_arg_int(a, 1, 0, 255);
    int64_t bl = bas_arg_int(a, 2, 0, 255);
    return bas_int(r * 65536 + g * 256 + bl);
}

static bas_value fun_hres(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(ctx(ud)->gfx.hres);
}

static bas_value fun_vres(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(ctx(ud)->gfx.vres);
}

static bas_value fun_fontwidth(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(gfx_font_width(&ctx(ud)->gfx));
}

static bas_value fun_fontheight(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(gfx_font_height(&ctx(ud)->gfx));
}

/* MM.INFO(HPOS | VPOS | FCOLOUR | BCOLOUR) (FONTWIDTH and FONTHEIGHT are
 * the MM.FONT* functions above), properties of the core's MM.INFO */
static bas_value info_hpos(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(ctx(ud)->gfx.cursor_x);
}

static bas_value info_vpos(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(ctx(ud)->gfx.cursor_y);
}

static bas_value info_fcolour(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(ctx(ud)->gfx.fg);
}

static bas_value info_bcolour(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(ctx(ud)->gfx.bg);
}

int bind_graphics_register(bind_ctx *b, bas_vm *vm)
{
    static const struct {
        const char *name;
        bas_cmd_fn fn;
    } cmds[] = {
        {"CLS", cmd_cls},       {"PIXEL", bind_cmd_pixel},
        {"LINE", cmd_line},     {"BOX", cmd_box},       {"CIRCLE", cmd_circle},
        {"TEXT", cmd_text},     {"COLOUR", cmd_colour}, {"COLOR", cmd_color},
        {"FONT", cmd_font},     {"TILE", cmd_tile},
    };
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
        if (bas_add_command(vm, cmds[i].name, cmds[i].fn, b))
            return -1;
    if (bas_add_function(vm, "PIXEL", fun_pixel, b, BAS_FN_BRACKETS) ||
        bas_add_function(vm, "RGB", fun_rgb, b, BAS_FN_BRACKETS) ||
        bas_add_info(vm, "FONTWIDTH", fun_fontwidth, b) ||
        bas_add_info(vm, "FONTHEIGHT", fun_fontheight, b) ||
        bas_add_info(vm, "HPOS", info_hpos, b) || bas_add_info(vm, "VPOS", info_vpos, b) ||
        bas_add_info(vm, "FCOLOUR", info_fcolour, b) || bas_add_info(vm, "FCOLOR", info_fcolour, b) ||
        bas_add_info(vm, "BCOLOUR", info_bcolour, b) || bas_add_info(vm, "BCOLOR", info_bcolour, b) ||
        bas_add_function(vm, "MM.HRES", fun_hres, b, BAS_FN_BARE) ||
        bas_add_function(vm, "MM.VRES", fun_vres, b, BAS_FN_BARE) ||
        bas_add_function(vm, "MM.FONTWIDTH", fun_fontwidth, b, BAS_FN_BARE) ||
        bas_add_function(vm, "MM.FONTHEIGHT", fun_fontheight, b, BAS_FN_BARE))
        return -1;
    return 0;
}
