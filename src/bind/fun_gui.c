/* fun_gui.c - CTRLVAL() and CTRLVAL(#ref) = v, TOUCH(), CLICK(), MSGBOX()
 * and TOPBOTTOM() of the VGA GUICONTROLS firmware (Advanced Graphics
 * Functions.pdf; error texts and conversions as its fun_ctrlval,
 * cmd_ctrlval, fun_touch, fun_click, fun_msgbox, fun_max_min). */
#include "bind_int.h"

#include "gui.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

static gui_state *gui_of(bas_vm *vm, bind_ctx *b)
{
    if (!b->gui)
        bind_gui_start(b);
    if (!b->gui)
        bas_error(vm, "Not enough memory");
    b->gui_used = true;
    return b->gui;
}

/* the firmware reads refs up to its table size (one more than the last
 * usable ref), which then does not exist */
static gui_ctrl *existing(bas_vm *vm, bas_args *a, gui_state *g, int *r)
{
    *r = (int)bas_arg_int(a, 0, 1, GUI_MAX_CTRLS + 1);
    gui_ctrl *c = &g->ctrl[*r];
    if (!c->type)
        bind_fail(vm, "Control #% does not exist", *r);
    return c;
}

static bas_value fun_ctrlval(bas_vm *vm, bas_args *a, void *ud)
{
    gui_state *g = gui_of(vm, ctx(ud));
    bas_arg_check(a, 1, 1);
    int r;
    gui_ctrl *c = existing(vm, a, g, &r);
    if (c->type == GUI_NUMBERBOX) /* while its keypad is up: the old value */
        return bas_float(r == g->invoking ? atof(g->cancel) : gui_float_value(c->value));
    if (c->type == GUI_TEXTBOX || c->type == GUI_FORMATBOX) {
        const char *s = r == g->invoking ? g->cancel : c->s;
        if (c->s[0] == '#' && c->s[1] == '#')
            s = ""; /* ghost text reads as nothing */
        return bas_string(s, strlen(s));
    }
    if (c->type == GUI_DISPLAYBOX || c->type == GUI_CAPTION)
        return bas_string(c->s, strlen(c->s));
    return bas_float(gui_float_value(c->value));
}

static void cmd_ctrlval(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    gui_state *g = gui_of(vm, b);
    gfx_state *gs = &b->gfx;
    if (bas_arg_split_at(a, "=") != 1 || bas_arg_count(a) != 2 || !bas_arg_present(a, 1))
        bas_error(vm, "Invalid syntax");
    int r;
    gui_ctrl *c = existing(vm, a, g, &r);
    double v;
    switch (c->type) {
    case GUI_BUTTON:
    case GUI_SWITCH:
    case GUI_CHECKBOX:
    case GUI_RADIO:
        v = bas_arg_float(a, 1) != 0;
        if (c->value == gui_float(v))
            return; /* unchanged: not redrawn */
        c->value = gui_float(v);
        break;
    case GUI_LED:
        v = bas_arg_float(a, 1);
        if (v > 1) { /* on for v ms, then off */
            c->inc = gui_float(v);
            c->value = 1;
            c->led_off_ms = (b->plat ? plat_now_ms(b->plat) : 0) + v - 1;
        } else {
            c->inc = 0;
            c->led_off_ms = 0;
            if (c->value == gui_float(v))
                return;
            c->value = gui_float(v);
        }
        break;
    case GUI_SPINBOX:
    case GUI_GAUGE:
    case GUI_BARGAUGE:
    case GUI_SLIDER:
        v = bas_arg_float(a, 1);
        if (v < c->min)
            v = c->min;
        if (v > c->max)
            v = c->max;
        if (c->value == gui_float(v))
            return;
        c->value = gui_float(v);
        break;
    case GUI_LISTBOX: {
        int n = g->lb_count(g->lb_ctx, r);
        v = bas_arg_float(a, 1); /* the item chosen, limited to the list */
        if (!(v == v))
            v = 0;
        if (n <= 0)
            v = -1;
        else
            v = v < 0 ? 0 : v > n - 1 ? n - 1 : v;
        if (c->value == gui_float(v))
            return;
        c->value = gui_float(v);
        break;
    }
    case GUI_FRAME:
    case GUI_CAPTION: {
        size_t n = 0;
        const char *s = bas_arg_str(a, 1, &n); /* a number: Expected a string */
        /* the old text is written over in spaces first */
        memset(c->s, ' ', strlen(c->s));
        gui_update(g, gs, r);
        if (n > GUI_STR - 1)
            n = GUI_STR - 1;
        memcpy(c->s, s, n);
        c->s[n] = 0;
        break;
    }
    case GUI_NUMBERBOX: {
        size_t tn = 0;
        const char *t = bas_arg_text(a, 1, &tn);
        if (tn > 3 && t[0] == '"' && t[1] == '#' && t[2] == '#') { /* "##ghost" */
            size_t n = 0;
            const char *s = bas_arg_str(a, 1, &n);
            if (n > GUI_STR - 1)
                n = GUI_STR - 1;
            memcpy(c->s, s, n);
            c->s[n] = 0;
            c->value = 0;
        } else {
            v = bas_arg_float(a, 1);
            if (r != g->invoking && c->value == gui_float(v))
                return;
            c->value = gui_float(v);
            gui_fmt(v, GUI_FMT_AUTO, c->s, sizeof c->s); /* from the number given */
        }
        break;
    }
    case GUI_TEXTBOX:
    case GUI_FORMATBOX:
    case GUI_DISPLAYBOX: {
        size_t n = 0;
        const char *s = bas_arg_str(a, 1, &n);
        if (n > GUI_STR - 1)
            n = GUI_STR - 1;
        memcpy(c->s, s, n);
        c->s[n] = 0;
        break;
    }
    default: /* AREA: nothing to set */
        break;
    }
    if (!(c->state & GUI_DISABLED2))
        gui_update(g, gs, r);
}

/* ---- TOUCH() and CLICK() ---------------------------------------------------- */

static bool pointer(bind_ctx *b, int *x, int *y)
{
    plat_mouse pm = {0};
    if (b->plat)
        plat_mouse_get(b->plat, &pm);
    gfx_state *gs = &b->gfx;
    *x = pm.x < 0 ? 0 : pm.x >= gs->hres ? gs->hres - 1 : pm.x;
    *y = pm.y < 0 ? 0 : pm.y >= gs->vres ? gs->vres - 1 : pm.y;
    bool btn = pm.connected && (pm.buttons & 1);
    if (!btn && b->gui_click && !b->gui_modal) { /* GUI CLICK's press */
        *x = b->gui_cx;
        *y = b->gui_cy;
        return true;
    }
    return btn;
}

static bool word_is(const char *t, size_t n, const char *w)
{
    return strlen(w) == n && strncasecmp(t, w, n) == 0;
}

/* TOUCH(X | Y | DOWN | UP | REF | LASTREF | LASTX | LASTY | X2 | Y2) and
 * CLICK(the same but X2 / Y2): the left button is the pen; X and Y are
 * -1 while it is up. */
static bas_value touch_like(bas_vm *vm, bas_args *a, bind_ctx *b, bool is_touch)
{
    bas_arg_check(a, 1, 1);
    size_t n = 0;
    const char *t = bas_arg_is_word(a, 0) ? bas_arg_text(a, 0, &n) : NULL;
    if (!t)
        bas_error(vm, "Invalid syntax");
    gui_state *g = gui_of(vm, b);
    bind_gui_poll(b); /* the table as the pointer is now */
    int x, y;
    bool btn = pointer(b, &x, &y);
    if (word_is(t, n, "X"))
        return bas_int(btn ? x : -1);
    if (word_is(t, n, "Y"))
        return bas_int(btn ? y : -1);
    if (word_is(t, n, "DOWN"))
        return bas_int(btn);
    if (word_is(t, n, "UP"))
        return bas_int(!btn);
    if (word_is(t, n, "REF"))
        return bas_int(g->current_ref);
    if (word_is(t, n, "LASTREF"))
        return bas_int(g->last_ref);
    if (word_is(t, n, "LASTX"))
        return bas_int(g->last_x);
    if (word_is(t, n, "LASTY"))
        return bas_int(g->last_y);
    if (is_touch && (word_is(t, n, "X2") || word_is(t, n, "Y2")))
        return bas_int(-1); /* a mouse has no second contact */
    if (is_touch && (word_is(t, n, "XN") || word_is(t, n, "YN") || word_is(t, n, "SWL") ||
                     word_is(t, n, "SWR") || word_is(t, n, "SWU") || word_is(t, n, "SWD")))
        bas_error(vm, "TOUCH(%.*s) is not supported yet (touch gestures)", (int)n, t);
    bas_error(vm, "Invalid syntax");
}

static bas_value fun_touch(bas_vm *vm, bas_args *a, void *ud)
{
    return touch_like(vm, a, ctx(ud), true);
}

static bas_value fun_click(bas_vm *vm, bas_args *a, void *ud)
{
    return touch_like(vm, a, ctx(ud), false);
}

/* ---- MSGBOX(message$, button1$ [, ... button4$]) ----------------------------- */

#define MSG_LINES 10

/* waits a little (the window in real time, headless on the virtual
 * clock); false when the run is being stopped or, headless, no mouse
 * input can come any more */
static bool wait_tick(bas_vm *vm, bind_ctx *b, bool need_press)
{
    plat_pause(b->plat, 10);
    if (plat_stop_reason(b->plat) != PLAT_RUNNING) {
        bas_break(vm);
        return false;
    }
    if (need_press && plat_kind_of(b->plat) == PLAT_HEADLESS && !plat_keys_to_come(b->plat)) {
        int x, y;
        if (!pointer(b, &x, &y))
            bas_error(vm, "MSGBOX: the key script has no more mouse input");
    }
    return true;
}

static bas_value fun_msgbox(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    gui_state *g = gui_of(vm, b);
    gfx_state *gs = &b->gfx;
    int na = bas_arg_count(a);
    if (na > 5)
        bas_error(vm, "Argument count");
    if (na < 2)
        bas_error(vm, "Argument count");
    char msg[MSG_LINES][GUI_STR], btn[4][GUI_STR];
    size_t len = 0;
    const char *m = bas_arg_str(a, 0, &len);
    int nl = 0, k = 0;
    for (size_t i = 0; i < len && m[i]; i++) {
        if (m[i] == '~' && nl + 1 < MSG_LINES) {
            msg[nl++][k] = 0;
            k = 0;
        } else if (k < GUI_STR - 1) {
            msg[nl][k++] = m[i];
        }
    }
    msg[nl++][k] = 0;
    int nb = na - 1;
    for (int i = 0; i < nb; i++) {
        const char *s = bas_arg_str(a, i + 1, &len);
        if (len > GUI_STR - 1)
            len = GUI_STR - 1;
        memcpy(btn[i], s, len);
        btn[i][len] = 0;
    }
    if (!b->plat)
        bas_error(vm, "MSGBOX needs a mouse");
    int fw = gfx_font_width(gs), fh = gfx_font_height(gs);
    int j = 0, bw = 0;
    for (int i = 0; i < nl; i++)
        if ((int)strlen(msg[i]) > j)
            j = (int)strlen(msg[i]);
    j *= fw;
    for (int i = 0; i < nb; i++)
        if ((int)strlen(btn[i]) > bw)
            bw = (int)strlen(btn[i]);
    bw = (bw + 2) * fw;
    int row = bw * nb + (nb - 1) * 2 * fw;
    if (row > j)
        j = row;
    j += 4 * fw;
    int hh = (5 + nl) * fh / 2 + fh / 4;
    int x1 = gs->hres / 2 - j / 2, y1 = gs->vres / 2 - hh;
    int x2 = gs->hres / 2 + j / 2, y2 = gs->vres / 2 + hh;
    b->gui_modal = true;
    int x, y;
    for (int t = 0; t < 1000 && pointer(b, &x, &y); t++) /* a held button is let go first (10 s at most) */
        if (!wait_tick(vm, b, false))
            goto out;
    gui_popup_dim(g, gs, 0, true);
    gui_rbox(gs, x1, y1, x2, y2, 25, gs->fg, gs->bg, 0);
    for (int i = 0; i < nl; i++)
        gui_print(gs, gs->hres / 2, y1 + fh + fh * i, 'C', 'T', 'N', gs->fg, gs->bg, msg[i], 0);
    int by1 = y2 - fh * 3, by2 = y2 - fh, bx1[4], bx2[4];
    for (int i = 0; i < nb; i++) {
        bx1[i] = gs->hres / 2 - row / 2 + bw * i + i * 2 * fw;
        bx2[i] = bx1[i] + bw;
        gui_basic_button(gs, bx1[i], by1, bx2[i], by2, true, gs->fg, 0);
        gui_print(gs, bx1[i] + bw / 2, by1 + fh, 'C', 'M', 'N', gs->bg, gs->fg, btn[i], 0);
    }
    for (;;) {
        int hit = -1;
        if (pointer(b, &x, &y))
            for (int i = 0; i < nb; i++)
                if (x >= bx1[i] && x <= bx2[i] && y >= by1 && y <= by2)
                    hit = i;
        if (hit >= 0) {
            gui_basic_button(gs, bx1[hit], by1, bx2[hit], by2, false, gs->fg, 0);
            gui_print(gs, bx1[hit] + bw / 2 + GUI_CAPTION_SHIFT, by1 + fh + GUI_CAPTION_SHIFT,
                      'C', 'M', 'N', gs->bg, gs->fg, btn[hit], 0);
            while (pointer(b, &x, &y))
                if (!wait_tick(vm, b, false))
                    goto out;
            gui_rbox(gs, x1, y1, x2, y2, 25, gs->bg, gs->bg, 0);
            gui_popup_dim(g, gs, 0, false);
            b->gui_modal = false;
            g->down = false; /* the press was the box's, not a control's */
            return bas_int(hit + 1);
        }
        if (!wait_tick(vm, b, true))
            break;
    }
out:
    b->gui_modal = false;
    return bas_int(0);
}

/* TOPBOTTOM(w, n1 [, n2 ...]): what the firmware's MAX( and MIN( come to:
 * the largest of the numbers when w's text starts with A, else the
 * smallest; with none, -/+ the largest float (FLT_MAX) */
static bas_value fun_topbottom(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n < 1)
        bas_error(vm, "Invalid syntax");
    size_t len = 0;
    const char *w = bas_arg_text(a, 0, &len);
    bool top = len > 0 && w[0] == 'A';
    double best = top ? -FLT_MAX : FLT_MAX;
    for (int i = 1; i < n; i++) {
        double f = bas_arg_float(a, i);
        if (top ? f > best : f < best)
            best = f;
    }
    return bas_float(best);
}

int bind_gui_fun_register(bind_ctx *b, bas_vm *vm)
{
    unsigned B = BAS_FN_BRACKETS;
    return bas_add_function(vm, "CTRLVAL", fun_ctrlval, b, B) ||
                   bas_add_command(vm, "CTRLVAL", cmd_ctrlval, b) ||
                   bas_add_function(vm, "TOUCH", fun_touch, b, B) ||
                   bas_add_function(vm, "CLICK", fun_click, b, B) ||
                   bas_add_function(vm, "MSGBOX", fun_msgbox, b, B) ||
                   bas_add_function(vm, "TOPBOTTOM", fun_topbottom, b, B)
               ? -1
               : 0;
}
