/* cmd_frame.c - FRAME and FRAME() (the firmware's docs/FRAME_User_Manual.md):
 * the arguments checked in the firmware's order and ranges, the cell model
 * of src/gfx/frame.c changed, and FRAME WRITE's rendering: each changed
 * cell drawn on the screen in the current font at its cell position and
 * sent to the serial console as the firmware sends it (VT100 positioning,
 * ANSI colours, the raw CP437 byte). */
#include "bind_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WHITE 0xFFFFFF
#define BLINK_MS 500.0

/* The ANSI SGR foreground code of each RGB121 index (the manual's table);
 * the background's is 10 more. */
static const uint8_t ansi_of[16] = {30, 34, 32, 36, 32, 94, 92, 96,
                                    31, 35, 33, 95, 93, 95, 93, 97};

static bind_ctx *ctx(void *ud)
{
    return ud;
}

void bind_serial(bind_ctx *b, const char *s, size_t n)
{
    if (!b->serial)
        return;
    if (b->vm)
        bas_channel_write(b->vm, 0, "", 0); /* PRINT's pending bytes first */
    b->serial(b->serial_ctx, s, n);
}

static void serial_str(bind_ctx *b, const char *s)
{
    bind_serial(b, s, strlen(s));
}

/* The firmware's SMoveCursor: the screen console's cursor to cell (x, y)
 * and the VT100 cursor there. */
static void move_cursor(bind_ctx *b, int x, int y)
{
    gfx_print_at(&b->gfx, x * gfx_font_width(&b->gfx), y * gfx_font_height(&b->gfx));
    char s[32];
    snprintf(s, sizeof s, "\033[%d;%dH", y + 1, x + 1);
    serial_str(b, s);
}

/* The firmware's SColour: the console colour and its ANSI code. */
static void set_colour(bind_ctx *b, int32_t rgb, bool fore)
{
    int code = ansi_of[gfx_rgb121((uint32_t)rgb)] + (fore ? 0 : 10);
    if (fore)
        b->gfx.fg = rgb;
    else
        b->gfx.bg = rgb;
    char s[12];
    snprintf(s, sizeof s, "\033[%dm", code);
    serial_str(b, s);
}

/* One cell on the screen only, at its cell position (the console cursor
 * ends after it, as DisplayPutC leaves it); the colours are put back. */
static void draw_cell(bind_ctx *b, int x, int y, uint16_t cell)
{
    char ch = (char)(cell & 0xFF);
    if (ch == 0)
        ch = ' ';
    int32_t fg = b->gfx.fg, bg = b->gfx.bg;
    gfx_colour(&b->gfx, (int32_t)gfx_palette_nominal[(cell >> 8) & 15], true,
               (int32_t)gfx_palette_nominal[(cell >> 12) & 15]);
    gfx_print_at(&b->gfx, x * gfx_font_width(&b->gfx), y * gfx_font_height(&b->gfx));
    gfx_print(&b->gfx, &ch, 1);
    gfx_colour(&b->gfx, fg, true, bg);
}

/* The cell under the screen cursor drawn as it is again. */
static void restore_cursor(bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    if (!fr->lcd_active)
        return;
    fr->lcd_active = false;
    if (fr->lcd_x < 0 || fr->lcd_x >= fr->w || fr->lcd_y < 0 || fr->lcd_y >= fr->h)
        return;
    draw_cell(b, fr->lcd_x, fr->lcd_y, fr->out[fr->lcd_y * fr->w + fr->lcd_x]);
}

/* The screen cursor: the cell at (x, y) with its colours swapped (white on
 * black or black on white where they are equal). */
static void draw_cursor(bind_ctx *b, int x, int y)
{
    gfx_frame *fr = &b->frame;
    if (x < 0 || x >= fr->w || y < 0 || y >= fr->h)
        return;
    uint16_t c = fr->out[y * fr->w + x];
    int fg = (c >> 8) & 15, bg = (c >> 12) & 15;
    if (fg == bg)
        fg = bg == 15 ? 0 : 15;
    int ch = c & 0xFF;
    draw_cell(b, x, y, gfx_frame_cell(ch ? ch : ' ', bg, fg));
    fr->lcd_x = x;
    fr->lcd_y = y;
    fr->lcd_active = true;
}

static double now_ms(bind_ctx *b)
{
    return b->plat ? plat_now_ms(b->plat) : 0.0;
}

/* The cursor's blink: toggled when 500 ms have passed since the last. */
void bind_frame_blink(bind_ctx *b, int x, int y)
{
    gfx_frame *fr = &b->frame;
    if (!fr->cursor_on)
        return;
    double t = now_ms(b);
    if (t - fr->blink_ms < BLINK_MS)
        return;
    fr->blink_ms = t;
    fr->blink_on = !fr->blink_on;
    if (fr->blink_on) {
        draw_cursor(b, x, y);
        serial_str(b, "\033[?25h");
    } else {
        restore_cursor(b);
        serial_str(b, "\033[?25l");
    }
}

/* frame_render's serial state between cells */
typedef struct render_ctx {
    bind_ctx *b;
    int lastx, lasty;
    int32_t lastc, lastbc;
    bool any;
} render_ctx;

static void render_cell(void *vp, int x, int y, uint16_t c)
{
    render_ctx *r = vp;
    bind_ctx *b = r->b;
    if (!r->any) {
        serial_str(b, "\033[?25l");
        r->any = true;
    }
    if (y != r->lasty || x != r->lastx)
        move_cursor(b, x, y);
    r->lastx = x + 1;
    r->lasty = y;
    int32_t fc = (int32_t)gfx_palette_nominal[(c >> 8) & 15];
    int32_t bc = (int32_t)gfx_palette_nominal[(c >> 12) & 15];
    if (fc != r->lastc) {
        r->lastc = fc;
        set_colour(b, fc, true);
    }
    if (bc != r->lastbc) {
        r->lastbc = bc;
        set_colour(b, bc, false);
    }
    char ch = (char)(c & 0xFF);
    if (ch == 0)
        ch = ' ';
    gfx_print_at(&b->gfx, x * gfx_font_width(&b->gfx), y * gfx_font_height(&b->gfx));
    gfx_print(&b->gfx, &ch, 1);
    bind_serial(b, &ch, 1);
}

/* The firmware's frame_render: changed cells out, then the foreground put
 * back; the background stays the last cell's, as on the device. */
static int render(bind_ctx *b)
{
    int32_t fg = b->gfx.fg;
    render_ctx r = {b, -1, -1, -1, -1, false};
    int n = gfx_frame_render(&b->frame, render_cell, &r);
    if (n) {
        set_colour(b, fg, true);
        set_colour(b, b->gfx.bg, false);
    }
    return n;
}

/* ---- argument helpers ------------------------------------------------------ */

/* getcsargs' count: at least min, at most max arguments, else the
 * firmware's "Invalid syntax". */
static int nargs(bas_vm *vm, bas_args *a, int min, int max)
{
    int n = bas_arg_count(a);
    if (n < min || n > max)
        bas_error(vm, "Invalid syntax");
    return n;
}

/* Argument i is the bare word w (the firmware's checkstring). */
static bool arg_is(bas_args *a, int i, const char *w)
{
    if (!bas_arg_present(a, i) || !bas_arg_is_word(a, i))
        return false;
    size_t len = 0;
    const char *t = bas_arg_text(a, i, &len);
    if (len != strlen(w))
        return false;
    for (size_t k = 0; k < len; k++)
        if ((t[k] & ~0x20) != w[k])
            return false;
    return true;
}

/* A colour argument (0..&HFFFFFF) as RGB121, or dflt when absent/empty. */
static int arg_c121(bas_args *a, int i, int dflt)
{
    if (!bas_arg_present(a, i))
        return dflt;
    return gfx_rgb121((uint32_t)bas_arg_int(a, i, 0, WHITE));
}

/* A panel id in 1..npanels that must be active. */
static gfx_frame_panel *arg_panel(bas_vm *vm, bas_args *a, int i, gfx_frame *fr)
{
    int id = (int)bas_arg_int(a, i, 1, fr->npanels);
    gfx_frame_panel *p = gfx_frame_panel_get(fr, id);
    if (!p->active)
        bas_error(vm, "Panel not active");
    return p;
}

static void check_status(bas_vm *vm, gfx_frame_status s)
{
    if (s == GFX_FRAME_NO_MEMORY)
        bas_error(vm, "Not enough memory");
    if (s == GFX_FRAME_PANEL_IN_USE)
        bas_error(vm, "Panel ID already in use");
    if (s == GFX_FRAME_OVERLAY_EXISTS)
        bas_error(vm, "Overlay already exists");
}

static int fg121(bind_ctx *b)
{
    return gfx_rgb121((uint32_t)b->gfx.fg);
}

/* ---- FRAME sub-commands ------------------------------------------------------ */

static void frame_create(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    (void)a;
    if (b->frame.cells)
        bas_error(vm, "Frame already exists");
    int w = b->gfx.hres / gfx_font_width(&b->gfx);
    int h = b->gfx.vres / gfx_font_height(&b->gfx);
    check_status(vm, gfx_frame_create(&b->frame, w, h));
    char s[40];
    snprintf(s, sizeof s, "\033[8;%d;%dt", h, w + 1);
    serial_str(b, s);
    serial_str(b, "\0337\033[2J\033[H");
    gfx_cls(&b->gfx, b->gfx.bg);
}

static void frame_cursor(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    if (bas_arg_word(a, "ON")) {
        fr->cursor_on = true;
        return;
    }
    if (bas_arg_word(a, "OFF")) {
        fr->cursor_on = false;
        serial_str(b, "\033[?25l");
        if (fr->lcd_active) {
            restore_cursor(b);
            set_colour(b, b->gfx.fg, true);
            set_colour(b, b->gfx.bg, false);
        }
        return;
    }
    if (nargs(vm, a, 3, 3) < 3)
        bas_error(vm, "Invalid syntax");
    gfx_frame_panel *p = arg_panel(vm, a, 0, fr);
    int pw, ph;
    gfx_frame_area(p, &pw, &ph);
    int cx = (int)bas_arg_int(a, 1, 0, pw - 1);
    int cy = (int)bas_arg_int(a, 2, 0, ph - 1);
    p->cx = cx;
    p->cy = cy;
}

static void frame_box(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    int n = nargs(vm, a, 4, 9);
    int x = (int)bas_arg_int(a, 0, 0, fr->w - 1);
    int y = (int)bas_arg_int(a, 1, 0, fr->h - 1);
    int w = (int)bas_arg_int(a, 2, 2, fr->w - 1 - x);
    int h = (int)bas_arg_int(a, 3, 2, fr->h - 1 - y);
    int cols = n > 4 && bas_arg_present(a, 4) ? (int)bas_arg_int(a, 4, 1, fr->w) : 1;
    int rows = n > 5 && bas_arg_present(a, 5) ? (int)bas_arg_int(a, 5, 1, fr->h) : 1;
    int fc = n > 6 ? arg_c121(a, 6, fg121(b)) : fg121(b);
    bool dbl = n > 7 && arg_is(a, 7, "DOUBLE");
    if (w < 2 * cols)
        bas_error(vm, "Box too narrow");
    if (h < 2 * rows)
        bas_error(vm, "Box too short");
    check_status(vm, gfx_frame_box(fr, x, y, w, h, cols, rows, fc, dbl, fg121(b)));
}

static void frame_title(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = nargs(vm, a, 2, 3);
    gfx_frame_panel *p = arg_panel(vm, a, 0, &b->frame);
    size_t len = 0;
    const char *t = bas_arg_str(a, 1, &len);
    int fc = n > 2 ? arg_c121(a, 2, p->fc) : p->fc;
    gfx_frame_title(&b->frame, p, t, len, fc);
}

static void frame_hline(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = nargs(vm, a, 2, 4);
    gfx_frame_panel *p = arg_panel(vm, a, 0, &b->frame);
    int row = (int)bas_arg_int(a, 1, 0, p->y2 - p->y1);
    int fc = n > 2 ? arg_c121(a, 2, fg121(b)) : fg121(b);
    bool dbl = n > 3 && arg_is(a, 3, "DOUBLE");
    gfx_frame_hline(&b->frame, p, row, fc, dbl);
}

static void frame_print(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = nargs(vm, a, 2, 4);
    gfx_frame_panel *p = arg_panel(vm, a, 0, &b->frame);
    b->frame.last_panel = (int)(p - b->frame.panels) + 1;
    size_t len = 0;
    const char *t = bas_arg_str(a, 1, &len);
    int fc = n > 2 ? arg_c121(a, 2, p->fc) : p->fc;
    bool wrap = n > 3 && arg_is(a, 3, "WRAP");
    gfx_frame_print(&b->frame, p, t, len, fc, wrap);
}

/* Where the input cursor shows: the panel's cursor on the screen. */
static void input_at(bind_ctx *b, gfx_frame_panel *p, gfx_frame_overlay *ov,
                     int *x, int *y)
{
    *x = p->x1 + p->cx - (p->vbuf ? p->sx : 0);
    *y = p->y1 + p->cy - (p->vbuf ? p->sy : 0);
    if (ov && ov->visible) {
        *x += ov->ox;
        *y += ov->oy;
    }
    (void)b;
}

/* Renders, puts the cursors at the input position (the screen cursor
 * drawn when FRAME CURSOR ON). */
static void input_show(bind_ctx *b, gfx_frame_panel *p, gfx_frame_overlay *ov)
{
    gfx_frame *fr = &b->frame;
    restore_cursor(b);
    int changed = render(b);
    int x, y;
    input_at(b, p, ov, &x, &y);
    move_cursor(b, x, y);
    if (changed)
        serial_str(b, "\033[?25h");
    if (fr->cursor_on) {
        draw_cursor(b, x, y);
        fr->blink_on = true;
        fr->blink_ms = now_ms(b);
    }
}

static void frame_input(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    int n = nargs(vm, a, 2, 4);
    gfx_frame_panel *p = arg_panel(vm, a, 0, fr);
    int id = (int)(p - fr->panels) + 1;
    int fc = p->fc;
    size_t plen = 0;
    const char *prompt = n > 2 && bas_arg_present(a, 2) ? bas_arg_str(a, 2, &plen) : NULL;
    char ptext[256];
    memcpy(ptext, prompt ? prompt : "", plen);
    if (n > 3)
        fc = arg_c121(a, 3, fc);
    int type = bas_arg_var_type(a, 1);
    if (prompt)
        gfx_frame_input_prompt(fr, p, ptext, plen, fc);
    gfx_frame_overlay *ov = gfx_frame_overlay_get(fr, id);
    char buf[256];
    int k = 0;
    for (;;) {
        input_show(b, p, ov);
        /* [compat] the cursor does not blink while FRAME INPUT waits (it
         * shows steadily); FRAME(INKEY) blinks it */
        int c = bas_console_getc(vm, 1);
        restore_cursor(b);
        if (fr->cursor_on)
            serial_str(b, "\033[?25l");
        if (c == '\r' || c == '\n')
            break;
        if (c == '\b' || c == 127) {
            if (k > 0) {
                k--;
                gfx_frame_input_back(fr, p, fc);
            }
            continue;
        }
        if (c < ' ' || c > 126 || k >= 255)
            continue;
        buf[k++] = (char)c;
        gfx_frame_input_char(fr, p, c, fc);
    }
    p->cx = 0;
    p->cy++;
    input_show(b, p, ov);
    if (type == BAS_STRING) {
        bas_arg_store(a, 1, bas_string(buf, (size_t)k));
    } else {
        buf[k] = 0;
        if (type == BAS_INTEGER)
            bas_arg_store(a, 1, bas_int(strtoll(buf, NULL, 10)));
        else
            bas_arg_store(a, 1, bas_float(atof(buf)));
    }
}

static void frame_cls(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    if (bas_arg_empty(a)) {
        gfx_frame_cls(&b->frame);
        return;
    }
    nargs(vm, a, 1, 1);
    gfx_frame_cls_panel(&b->frame, arg_panel(vm, a, 0, &b->frame));
}

static void frame_colour(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = nargs(vm, a, 2, 3);
    gfx_frame_panel *p = arg_panel(vm, a, 0, &b->frame);
    p->fc = (uint8_t)gfx_rgb121((uint32_t)bas_arg_int(a, 1, 0, WHITE));
    /* [manual] bg defaults to black as the manual says; the firmware's
     * code leaves the panel's background as it was when bg is absent */
    p->bc = (uint8_t)(n > 2 ? arg_c121(a, 2, 0) : 0);
}

static void frame_clear_cmd(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    (void)vm;
    (void)a;
    gfx_frame_clear(&b->frame);
}

static void frame_write(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    (void)vm;
    (void)a;
    gfx_frame *fr = &b->frame;
    int sx = b->gfx.cursor_x / gfx_font_width(&b->gfx);
    int sy = b->gfx.cursor_y / gfx_font_height(&b->gfx);
    restore_cursor(b);
    int changed = render(b);
    int cx = -1, cy = -1;
    gfx_frame_panel *p = gfx_frame_panel_get(fr, fr->last_panel);
    if (fr->cursor_on && p) {
        if (p->active) {
            gfx_frame_overlay *ov;
            int x, y;
            gfx_frame_cursor_at(fr, fr->last_panel, &x, &y, &ov);
            if (ov && ov->visible) {
                if (!gfx_frame_obscured(fr, ov, x, y)) {
                    move_cursor(b, x, y);
                    serial_str(b, "\033[?25h");
                    cx = x;
                    cy = y;
                } else {
                    serial_str(b, "\033[?25l");
                }
            } else if (!ov) {
                move_cursor(b, x, y);
                serial_str(b, "\033[?25h");
                cx = x;
                cy = y;
            }
        } else if (changed) {
            move_cursor(b, sx, sy);
        }
    } else if (changed) {
        move_cursor(b, sx, sy);
        if (fr->cursor_on)
            serial_str(b, "\033[?25h");
    }
    if (fr->cursor_on && cx >= 0) {
        draw_cursor(b, cx, cy);
        fr->blink_on = true;
        fr->blink_ms = now_ms(b);
    }
    set_colour(b, b->gfx.fg, true);
    set_colour(b, b->gfx.bg, false);
}

static void frame_panel(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    nargs(vm, a, 5, 5);
    int id = (int)bas_arg_int(a, 0, 1, (int64_t)fr->w * fr->h);
    int x = (int)bas_arg_int(a, 1, 0, fr->w - 1);
    int y = (int)bas_arg_int(a, 2, 0, fr->h - 1);
    int w = (int)bas_arg_int(a, 3, 1, fr->w - x);
    int h = (int)bas_arg_int(a, 4, 1, fr->h - y);
    check_status(vm, gfx_frame_panel_define(fr, id, x, y, w, h, fg121(b)));
}

static void frame_overlay(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    int n = nargs(vm, a, 3, 5);
    int id = (int)bas_arg_int(a, 0, 1, (int64_t)fr->w * fr->h);
    int w = (int)bas_arg_int(a, 1, 3, fr->w);
    int h = (int)bas_arg_int(a, 2, 3, fr->h);
    int fc = n > 3 ? arg_c121(a, 3, fg121(b)) : fg121(b);
    bool dbl = n > 4 && arg_is(a, 4, "DOUBLE");
    check_status(vm, gfx_frame_overlay_new(fr, id, w, h, fc, dbl, fg121(b)));
}

/* The overlay of panel id (argument 0 in 1..npanels). */
static gfx_frame_overlay *arg_overlay(bas_vm *vm, bas_args *a, gfx_frame *fr)
{
    int id = (int)bas_arg_int(a, 0, 1, fr->npanels);
    gfx_frame_overlay *ov = gfx_frame_overlay_get(fr, id);
    if (!ov)
        bas_error(vm, "Not an overlay panel");
    return ov;
}

static void frame_show(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    nargs(vm, a, 3, 3);
    int id = (int)bas_arg_int(a, 0, 1, fr->npanels);
    int x = (int)bas_arg_int(a, 1, 0, fr->w - 1);
    int y = (int)bas_arg_int(a, 2, 0, fr->h - 1);
    gfx_frame_overlay *ov = gfx_frame_overlay_get(fr, id);
    if (!ov)
        bas_error(vm, "Not an overlay panel");
    gfx_frame_show(fr, ov, x, y);
}

static void frame_hide(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    nargs(vm, a, 1, 1);
    gfx_frame_overlay *ov = arg_overlay(vm, a, fr);
    bool had = fr->last_panel == ov->id;
    gfx_frame_hide(fr, ov);
    if (had && fr->lcd_active) {
        restore_cursor(b);
        set_colour(b, b->gfx.fg, true);
        set_colour(b, b->gfx.bg, false);
    }
}

static void frame_vbuf(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    nargs(vm, a, 3, 3);
    gfx_frame_panel *p = arg_panel(vm, a, 0, &b->frame);
    int vw = (int)bas_arg_int(a, 1, 1, GFX_FRAME_VBUF_MAX);
    int vh = (int)bas_arg_int(a, 2, 1, GFX_FRAME_VBUF_MAX);
    check_status(vm, gfx_frame_vbuf(&b->frame, p, vw, vh));
}

static void frame_scroll(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    nargs(vm, a, 3, 3);
    gfx_frame_panel *p = arg_panel(vm, a, 0, &b->frame);
    if (!p->vbuf)
        bas_error(vm, "Panel has no virtual buffer");
    int sx = (int)bas_arg_int(a, 1, 0, p->vw - (p->x2 - p->x1 + 1));
    int sy = (int)bas_arg_int(a, 2, 0, p->vh - (p->y2 - p->y1 + 1));
    p->sx = sx;
    p->sy = sy;
}

static void frame_destroy(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    nargs(vm, a, 1, 1);
    gfx_frame_destroy(&b->frame, arg_overlay(vm, a, &b->frame));
}

/* FRAME x, y, text$ [, fc [, bc]] */
static void frame_text(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    int n = nargs(vm, a, 3, 5);
    int x = (int)bas_arg_int(a, 0, 0, fr->w - 1);
    int y = (int)bas_arg_int(a, 1, 0, fr->h - 1);
    size_t len = 0;
    const char *t = bas_arg_str(a, 2, &len);
    int fc = n > 3 ? arg_c121(a, 3, fg121(b)) : fg121(b);
    /* the firmware reads bc only when all five are given, empty or not */
    int bc = n == 5 ? gfx_rgb121((uint32_t)bas_arg_int(a, 4, 0, WHITE)) : 0;
    gfx_frame_text(fr, x, y, t, len, fc, bc);
}

static void cmd_frame(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (bas_arg_word(a, "CREATE")) {
        frame_create(vm, a, b);
        return;
    }
    if (bas_arg_word(a, "CLOSE")) {
        /* [manual] the manual's text; the firmware's code says "Frame not
         * created" here, checking that first */
        if (!b->frame.cells)
            bas_error(vm, "Frame does not exist");
        gfx_frame_close(&b->frame);
        return;
    }
    if (!b->frame.cells)
        bas_error(vm, "Frame not created");
    static const struct {
        const char *word;
        void (*fn)(bas_vm *, bas_args *, bind_ctx *);
    } subs[] = {
        {"CURSOR", frame_cursor}, {"BOX", frame_box},       {"TITLE", frame_title},
        {"HLINE", frame_hline},   {"PRINT", frame_print},   {"INPUT", frame_input},
        {"CLS", frame_cls},       {"COLOUR", frame_colour}, {"CLEAR", frame_clear_cmd},
        {"WRITE", frame_write},   {"PANEL", frame_panel},   {"OVERLAY", frame_overlay},
        {"SHOW", frame_show},     {"HIDE", frame_hide},     {"VBUF", frame_vbuf},
        {"SCROLL", frame_scroll}, {"DESTROY", frame_destroy},
    };
    for (size_t i = 0; i < sizeof subs / sizeof subs[0]; i++)
        if (bas_arg_word(a, subs[i].word)) {
            subs[i].fn(vm, a, b);
            return;
        }
    frame_text(vm, a, b);
}

int bind_frame_register(bind_ctx *b, bas_vm *vm)
{
    if (bas_add_command(vm, "FRAME", cmd_frame, b))
        return -1;
    return bind_frame_fun_register(b, vm);
}
