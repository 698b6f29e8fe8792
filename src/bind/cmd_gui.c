/* cmd_gui.c - the GUI command of the VGA GUICONTROLS firmware (Advanced
 * Graphics Functions.pdf, GUI_LISTBOX_SLIDER_User_Manual.md): the controls'
 * argument forms, defaults ("the value of the previous command") and error
 * texts as the firmware's GetCtrlParams and cmd_gui check them, in its
 * order; the controls themselves are src/gui. The touch panel is the
 * mouse's left button (the window's pointer, headless the key script's
 * MOUSE items), as the VGA builds take a USB mouse.
 *
 * [compat] the device needs OPTION GUI CONTROLS n first ("No memory
 * allocated for GUI controls" until then); raymite always has the
 * firmware's maximum, refs 1 to 200. */
#include "bind_int.h"

#include "gui.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* A LISTBOX's array: read live by its name while it is a global string
 * array of one dimension (the manual's "no copy is made"); an array the
 * global table does not hold (a STATIC or LOCAL one) is copied when the
 * control is made, since its storage may go while the control lives. */
struct bind_gui_list {
    char name[64];
    unsigned char *copy; /* NULL: live */
    size_t count, stride;
};

static void list_free(bind_ctx *b, int r)
{
    if (b->gui_lists) {
        free(b->gui_lists[r].copy);
        memset(&b->gui_lists[r], 0, sizeof b->gui_lists[r]);
    }
}

/* the items now: the live array, or the copy */
static bool list_items(bind_ctx *b, int r, const unsigned char **data, size_t *n, size_t *stride)
{
    struct bind_gui_list *l = b->gui_lists ? &b->gui_lists[r] : NULL;
    if (!l || !l->name[0])
        return false;
    if (l->copy) {
        *data = l->copy;
        *n = l->count;
        *stride = l->stride;
        return true;
    }
    bas_var v;
    if (!b->vm || !bas_global_var(b->vm, l->name, strlen(l->name), &v) || v.type != 's' ||
        v.ndim != 1)
        return false; /* gone: an empty list, never a stale pointer */
    *data = v.data;
    *n = v.count;
    *stride = (size_t)v.cap + 1;
    return true;
}

static int list_count(void *ctx, int r)
{
    const unsigned char *d;
    size_t n, st;
    return list_items(ctx, r, &d, &n, &st) ? (int)(n > 100000 ? 100000 : n) : 0;
}

static void list_item(void *ctx, int r, int idx, char *buf, size_t cap)
{
    const unsigned char *d;
    size_t n, st;
    buf[0] = 0;
    if (!list_items(ctx, r, &d, &n, &st) || idx < 0 || (size_t)idx >= n)
        return;
    const unsigned char *e = d + (size_t)idx * st;
    size_t len = e[0] < st ? e[0] : st - 1;
    if (len > cap - 1)
        len = cap - 1;
    memcpy(buf, e + 1, len);
    buf[len] = 0;
}

void bind_gui_start(bind_ctx *b)
{
    if (!b->gui) {
        b->gui = malloc(sizeof *b->gui);
        if (!b->gui)
            return; /* GUI commands then say "Not enough memory" */
    }
    gui_reset(b->gui, &b->gfx);
    b->gui->lb_count = list_count;
    b->gui->lb_item = list_item;
    b->gui->lb_ctx = b;
    for (int r = 0; r <= GUI_MAX_CTRLS + 1; r++)
        list_free(b, r);
    b->gui_irq_down = b->gui_irq_up = 0;
    b->gui_used = false;
    b->gui_modal = false;
    b->gui_click = false;
    b->gui_cx = b->gfx.hres / 2;
    b->gui_cy = b->gfx.vres / 2;
}

void bind_gui_free(bind_ctx *b)
{
    for (int r = 0; r <= GUI_MAX_CTRLS + 1; r++)
        list_free(b, r);
    free(b->gui_lists);
    b->gui_lists = NULL;
    free(b->gui);
    b->gui = NULL;
}

/* GUI LISTBOX's second argument: a one-dimensional string array NAME() */
static void list_bind(bas_vm *vm, bas_args *a, bind_ctx *b, int i, int r)
{
    bas_array arr;
    if (!bas_arg_array(a, i, &arr) || arr.type != BAS_STRING)
        bind_fail(vm, "Argument % must be a string array", i + 1);
    if (arr.ndim != 1)
        bind_fail(vm, "Argument % must be a 1D string array", i + 1);
    if (!b->gui_lists) {
        b->gui_lists = calloc(GUI_MAX_CTRLS + 2, sizeof *b->gui_lists);
        if (!b->gui_lists)
            bas_error(vm, "Not enough memory");
    }
    list_free(b, r);
    struct bind_gui_list *l = &b->gui_lists[r];
    snprintf(l->name, sizeof l->name, "%s", arr.name);
    bas_var v;
    if (bas_global_var(vm, arr.name, strlen(arr.name), &v) && v.type == 's' && v.ndim == 1 &&
        v.data == (void *)arr.strings)
        return; /* live */
    l->copy = malloc(arr.count * arr.stride + 1);
    if (!l->copy) {
        l->name[0] = 0;
        bas_error(vm, "Not enough memory");
    }
    memcpy(l->copy, arr.strings, arr.count * arr.stride);
    l->count = arr.count;
    l->stride = arr.stride;
}

void bind_gui_cls(bind_ctx *b)
{
    if (b->gui && b->gui_used)
        gui_hide_all(b->gui, &b->gfx);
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

void bind_gui_poll(bind_ctx *b)
{
    if (!b->gui || !b->gui_used || !b->plat || !b->vm || b->gui_modal)
        return;
    gui_state *g = b->gui;
    gfx_state *gs = &b->gfx;
    double now = plat_now_ms(b->plat);
    gui_tick(g, gs, now);
    plat_mouse pm;
    plat_mouse_get(b->plat, &pm);
    if (b->gui_click && b->gui_click_until > 0 && now >= b->gui_click_until)
        b->gui_click = false; /* GUI CLICK x, y lets go after 50 ms */
    bool btn = pm.connected && (pm.buttons & 1);
    int x = pm.x < 0 ? 0 : pm.x >= gs->hres ? gs->hres - 1 : pm.x;
    int y = pm.y < 0 ? 0 : pm.y >= gs->vres ? gs->vres - 1 : pm.y;
    if (b->gui_click && !btn) { /* the program's click, where it put it */
        btn = true;
        x = b->gui_cx;
        y = b->gui_cy;
    }
    bool posted_down = false;
    if (btn && !g->down) {
        g->down = true;
        gui_touch_down(g, gs, x, y, now);
    } else if (!btn && g->down) {
        g->down = false;
        gui_touch_up(g, gs);
    } else if (btn) {
        gui_touch_held(g, gs, x, y, now);
    }
    if (g->int_down && b->gui_irq_down) {
        g->int_down = false;
        bas_post_interrupt(b->vm, b->gui_irq_down - 1, 0.0);
        posted_down = true;
    }
    /* the up routine after the down one has had its turn (the same routine
     * posted twice before it runs would run once) */
    if (g->int_up && b->gui_irq_up && !posted_down) {
        g->int_up = false;
        bas_post_interrupt(b->vm, b->gui_irq_up - 1, 0.0);
    }
}

/* ---- creating controls ----------------------------------------------------- */

static int ref_arg(bas_args *a, int i, int hi)
{
    return (int)bas_arg_int(a, i, 1, hi);
}

static bool more(bas_args *a, int i)
{
    return i < bas_arg_count(a);
}

static bool given(bas_args *a, int i)
{
    return bas_arg_present(a, i);
}

static void copy_str(bas_args *a, int i, char *out)
{
    size_t n = 0;
    const char *s = bas_arg_str(a, i, &n);
    if (n > GUI_STR - 1)
        n = GUI_STR - 1;
    memcpy(out, s, n);
    out[n] = 0; /* a zero byte inside ends it, as the firmware's C string */
}

/* CAPTION's alignment: a bare word (LT, CMN) or a string expression */
static int justify(bas_vm *vm, bas_args *a, int i)
{
    gfx_text_style st = {'L', 'T', 'N', 1, 1, 0, 0};
    size_t n = 0;
    const char *t = bas_arg_is_word(a, i) ? bas_arg_text(a, i, &n) : NULL;
    if (!t || gfx_text_justify(&st, t, n) != GFX_OK) {
        st.h = 'L', st.v = 'T', st.o = 'N';
        t = bas_arg_str(a, i, &n);
        if (gfx_text_justify(&st, t, n) != GFX_OK)
            bas_error(vm, "Justification");
    }
    int h = st.h == 'C' ? 1 : st.h == 'R' ? 2 : 0;
    int v = st.v == 'M' ? 1 : st.v == 'B' ? 2 : 0;
    int o = (int)(strchr("NVIUD", st.o) - "NVIUD");
    return h | v << 2 | o << 4;
}

/* The firmware's GetCtrlParams: the arguments every control shares, in its
 * order and with its defaults. Returns the new control's ref. */
static int ctrl_params(bas_vm *vm, bas_args *a, bind_ctx *b, gui_type type)
{
    gui_state *g = gui_of(vm, b);
    gfx_state *gs = &b->gfx;
    int n = bas_arg_count(a);
    if (n > 20)
        bas_error(vm, "Argument count");
    int r = ref_arg(a, 0, GUI_MAX_CTRLS);
    gui_ctrl *c = &g->ctrl[r];
    if (c->type)
        bind_fail(vm, "GUI reference number #% is in use", r);
    if (n < 3)
        bas_error(vm, "Argument count");
    gui_ctrl t;
    memset(&t, 0, sizeof t);
    t.x2 = g->last.x2;
    t.y2 = g->last.y2;
    if (type == GUI_CAPTION) {
        t.fc = gs->fg;
        t.bc = gs->bg;
    } else {
        t.fc = g->last.fc;
        t.bc = g->last.bc;
    }
    t.inc = g->last.inc;
    t.min = g->last.min;
    t.max = g->last.max;
    t.font = gs->font;
    t.scale = gs->font_scale;
    int fw = gfx_font_width(gs);
    int i = 0;
    switch (type) {
    case GUI_CAPTION:
    case GUI_BUTTON:
    case GUI_LED:
    case GUI_SWITCH:
    case GUI_FRAME:
    case GUI_RADIO:
    case GUI_CHECKBOX:
        copy_str(a, ++i, t.s);
        break;
    default:
        break;
    }
    if (type == GUI_LISTBOX)
        ++i; /* the array: bound below, once the arguments are good */
    if (type == GUI_FORMATBOX) { /* DATE1 ... ANGLE1, or a format of its own */
        size_t fl = 0;
        const char *ft = bas_arg_text(a, ++i, &fl);
        const char *named = ft && bas_arg_is_word(a, i) ? gui_fmt_named(ft, fl) : NULL;
        if (named)
            snprintf(t.fmt, sizeof t.fmt, "%s", named);
        else if (ft && fl && ft[0] == '"')
            copy_str(a, i, t.fmt);
        else
            bas_error(vm, "Invalid syntax");
    }
    int list_arg = i;
    t.x1 = (int)bas_arg_int(a, ++i, 0, gs->hres);
    t.y1 = (int)bas_arg_int(a, ++i, 0, gs->vres);
    gui_last *L = &g->last;
    if (type == GUI_CAPTION) {
        i++;
        t.x2 = given(a, i) ? justify(vm, a, i) : 0;
    } else {
        if (more(a, i + 1) && given(a, ++i))
            L->x2 = t.x2 = (int)bas_arg_int(a, i, GUI_SIDE_WIDTH, gs->hres);
        switch (type) {
        case GUI_NUMBERBOX:
        case GUI_BUTTON:
        case GUI_SWITCH:
        case GUI_FRAME:
        case GUI_TEXTBOX:
        case GUI_FORMATBOX:
        case GUI_DISPLAYBOX:
        case GUI_SPINBOX:
        case GUI_AREA:
        case GUI_LISTBOX:
        case GUI_SLIDER:
        case GUI_BARGAUGE:
            if (more(a, i + 1) && given(a, ++i))
                L->y2 = t.y2 = (int)bas_arg_int(a, i, GUI_SIDE_WIDTH, gs->vres);
            if (type != GUI_BARGAUGE) {
                t.x2 += t.x1;
                t.y2 += t.y1;
            }
            break;
        case GUI_CHECKBOX: /* the touch area takes in the caption */
            t.inc = (float)t.x2;
            t.y2 = t.y1 + t.x2;
            t.x2 = t.x1 + t.x2 + fw * ((int)strlen(t.s) + 1);
            break;
        case GUI_LED:
        case GUI_RADIO: /* given the centre; the radius is kept in max */
            t.max = (float)t.x2;
            t.x2 = t.x1 + t.x2 + fw * ((int)strlen(t.s) + 1);
            t.x1 -= (int)t.max;
            t.y2 = t.y1 + (int)t.max;
            t.y1 -= (int)t.max;
            break;
        default:
            break;
        }
    }
    if (type != GUI_AREA && more(a, i + 1) && given(a, ++i))
        L->fc = t.fc = (int32_t)bas_arg_int(a, i, 0, 0xFFFFFF);
    switch (type) {
    case GUI_SPINBOX:
    case GUI_BUTTON:
    case GUI_SWITCH:
    case GUI_TEXTBOX:
    case GUI_FORMATBOX:
    case GUI_NUMBERBOX:
    case GUI_DISPLAYBOX:
    case GUI_LISTBOX:
    case GUI_SLIDER:
        if (more(a, i + 1) && given(a, ++i))
            L->bc = t.bc = (int32_t)bas_arg_int(a, i, 0, 0xFFFFFF);
        break;
    case GUI_CAPTION:
    case GUI_GAUGE:
    case GUI_BARGAUGE:
        if (more(a, i + 1) && given(a, ++i))
            L->bc = t.bc = (int32_t)bas_arg_int(a, i, -1, 0xFFFFFF);
        break;
    default:
        break;
    }
    if (type == GUI_SPINBOX) {
        if (more(a, i + 1) && given(a, ++i))
            L->inc = t.inc = gui_float(bas_arg_float(a, i));
        if (more(a, i + 1) && given(a, ++i))
            L->min = t.min = gui_float(bas_arg_float(a, i));
        if (more(a, i + 1))
            L->max = t.max = gui_float(bas_arg_float(a, ++i));
    }
    if (type == GUI_LISTBOX && more(a, i + 1) && given(a, ++i))
        t.lb_maxrows = (int)bas_arg_int(a, i, 1, 100);
    if (type == GUI_SLIDER) {
        t.min = 0;
        t.max = 100;
        t.inc = 0;
        if (more(a, i + 1) && given(a, ++i))
            t.min = gui_float(bas_arg_float(a, i));
        if (more(a, i + 1) && given(a, ++i))
            t.max = gui_float(bas_arg_float(a, i));
        if (more(a, i + 1) && given(a, ++i))
            t.inc = gui_float(bas_arg_float(a, i));
    }
    if (type == GUI_GAUGE || type == GUI_BARGAUGE) {
        if (more(a, i + 1) && given(a, ++i))
            L->min = t.min = gui_float(bas_arg_float(a, i));
        if (more(a, i + 1) && given(a, ++i))
            L->max = t.max = gui_float(bas_arg_float(a, i));
        if (type == GUI_GAUGE && more(a, i + 1) && given(a, ++i))
            L->inc = t.inc = gui_float(bas_arg_float(a, i)); /* the decimals shown */
        strcpy(t.s, L->units);
        if (type == GUI_GAUGE && more(a, i + 1)) {
            if (given(a, ++i)) {
                copy_str(a, i, t.s);
                t.s[GUI_UNITS - 1] = 0;
                strcpy(L->units, t.s);
            } else {
                L->units[0] = t.s[0] = 0;
            }
        }
        t.c1 = -1;
        t.c2 = t.c3 = t.c4 = gs->fg;
        t.ta = t.tb = t.tc = t.max;
        int32_t *cs[4] = {&t.c1, &t.c2, &t.c3, &t.c4};
        float *ts[3] = {&t.ta, &t.tb, &t.tc};
        for (int k = 0; k < 7; k++) { /* c1, ta, c2, tb, c3, tc, c4 */
            if (!(more(a, i + 1) && given(a, ++i)))
                continue;
            if (k % 2 == 0)
                *cs[k / 2] = (int32_t)bas_arg_int(a, i, 0, 0xFFFFFF);
            else
                *ts[k / 2] = gui_float(bas_arg_float(a, i));
        }
        if (type == GUI_GAUGE)
            t.y2 = -1; /* the first draw is the whole dial */
    }
    if (more(a, i + 1))
        bas_error(vm, "Argument count");
    t.type = type;
    t.value = type == GUI_SLIDER || type == GUI_GAUGE || type == GUI_BARGAUGE ? t.min : 0;
    t.page = g->setup_page;
    t.fcc = gs->fg;
    if (type == GUI_NUMBERBOX)
        strcpy(t.s, "0");
    if (type == GUI_LISTBOX) {
        list_bind(vm, a, b, list_arg, r);
        t.value = g->lb_count(g->lb_ctx, r) > 0 ? 0 : -1;
    }
    *c = t;
    gui_update(g, gs, r);
    return r;
}

/* ---- the lists of refs (DELETE, HIDE, ...) ------------------------------------ */

typedef enum { L_DELETE, L_DISABLE, L_HIDE, L_ENABLE, L_SHOW, L_RESTORE, L_REDRAW } list_op;

/* DISABLE, HIDE, ENABLE, SHOW or RESTORE of control r */
static void set_state(gui_state *g, gfx_state *gs, int r, list_op op)
{
    gui_ctrl *c = &g->ctrl[r];
    if (op == L_DISABLE) {
        gui_set_state(g, gs, r, GUI_DISABLED);
    } else if (op == L_HIDE) {
        gui_set_state(g, gs, r, GUI_HIDDEN);
    } else {
        c->state &= ~(op == L_ENABLE ? GUI_DISABLED | GUI_DISABLED2
                               : op == L_SHOW ? GUI_HIDDEN
                                              : GUI_DISABLED | GUI_DISABLED2 | GUI_HIDDEN);
        gui_set_state(g, gs, r, 0);
    }
}

static void ref_list(bas_vm *vm, bas_args *a, bind_ctx *b, list_op op)
{
    gui_state *g = gui_of(vm, b);
    gfx_state *gs = &b->gfx;
    int n = bas_arg_count(a);
    if (n == 0)
        bas_error(vm, "Argument count");
    if (bas_arg_is_word(a, 0)) {
        size_t len = 0;
        const char *w = bas_arg_text(a, 0, &len);
        if (len == 3 && strncasecmp(w, "ALL", 3) == 0) {
            if (op == L_REDRAW)
                gfx_cls(gs, -1); /* REDRAW ALL clears the screen first */
            for (int r = 1; r <= GUI_MAX_CTRLS; r++) {
                gui_ctrl *c = &g->ctrl[r];
                if (!c->type)
                    continue;
                if (op == L_DELETE) {
                    gui_delete(g, gs, r);
                    list_free(b, r);
                    continue;
                }
                if (!(g->pages & 1u << c->page))
                    continue; /* ALL is the pages shown */
                if (op == L_REDRAW) {
                    if (c->type == GUI_GAUGE)
                        c->y2 = -1; /* the whole dial */
                    gui_update(g, gs, r);
                } else {
                    set_state(g, gs, r, op);
                }
            }
            return;
        }
    }
    for (int i = 0; i < n; i++) {
        int r = ref_arg(a, i, GUI_MAX_CTRLS);
        gui_ctrl *c = &g->ctrl[r];
        if (op == L_REDRAW) {
            if (c->type == GUI_GAUGE)
                c->y2 = -1;
            gui_update(g, gs, r);
            continue;
        }
        if (!c->type)
            bind_fail(vm, "Control #% does not exist", r);
        if (op == L_DELETE) {
            gui_delete(g, gs, r);
            list_free(b, r);
        } else {
            set_state(g, gs, r, op);
        }
    }
}

static void colours(bas_vm *vm, bas_args *a, bind_ctx *b, bool fore)
{
    gui_state *g = gui_of(vm, b);
    int n = bas_arg_count(a);
    if (n < 2)
        bas_error(vm, "Argument count");
    int32_t col = (int32_t)bas_arg_int(a, 0, 0, 0xFFFFFF);
    for (int i = 1; i < n; i++) {
        int r = ref_arg(a, i, GUI_MAX_CTRLS);
        if (!g->ctrl[r].type)
            bind_fail(vm, "Control #% does not exist", r);
        if (fore)
            g->ctrl[r].fc = col;
        else
            g->ctrl[r].bc = col;
        gui_update(g, &b->gfx, r);
    }
}

static void page(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gui_state *g = gui_of(vm, b);
    int n = bas_arg_count(a);
    if (n == 0)
        bas_error(vm, "Argument count");
    uint32_t pages = 0;
    for (int i = 0; i < n; i++)
        pages |= 1u << (bas_arg_int(a, i, 1, GUI_MAX_PAGES) - 1);
    gui_page(g, &b->gfx, pages);
}

static void interrupt(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gui_state *g = gui_of(vm, b);
    int n = bas_arg_count(a);
    if (n < 1 || n > 2)
        bas_error(vm, "Argument count");
    size_t len = 0;
    const char *t = bas_arg_text(a, 0, &len);
    if (len == 1 && t[0] == '0') {
        b->gui_irq_down = b->gui_irq_up = 0;
    } else {
        b->gui_irq_down = bas_arg_interrupt(a, 0) + 1;
        b->gui_irq_up = n == 2 ? bas_arg_interrupt(a, 1) + 1 : 0;
    }
    g->int_down = g->int_up = false;
}

/* What the VGA firmware's GUI has that raymite has not built: a clear
 * error instead of accepting it (the messages are kept under the
 * firmware's 64-character limit). */
static const char *const not_built[] = {
    "CURSOR",
    "TEST", /* the device's interactive panel tests */
};

/* GUI BITMAP x, y, bits [, width] [, height] [, scale] [, c] [, bc]: the
 * bits of an integer (its bytes from the lowest, as the RP2350 stores it)
 * or a string, bit 7 of the first byte first, row after row (the main
 * manual). [compat] the manual's order is followed where the firmware's
 * differs (sizes whose bit count is not a multiple of 8), and scale
 * defaults to FONT's scale as the manual says (the firmware's to 1). */
static void bitmap(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_state *gs = &b->gfx;
    int n = bas_arg_count(a);
    if (n < 3 || n > 8)
        bas_error(vm, "Argument count");
    int x = bind_arg_coord(a, 0), y = bind_arg_coord(a, 1);
    bas_value v = bas_arg_value(a, 2);
    unsigned char bits[256];
    size_t nbytes = 8;
    if (v.type == BAS_FLOAT)
        bas_error(vm, "Invalid syntax");
    if (v.type == BAS_INTEGER) {
        for (int k = 0; k < 8; k++)
            bits[k] = (unsigned char)((uint64_t)v.i >> (8 * k));
    } else {
        nbytes = v.len > sizeof bits ? sizeof bits : v.len;
        memcpy(bits, v.s, nbytes);
    }
    int w = n > 3 && bas_arg_present(a, 3) ? (int)bas_arg_int(a, 3, 1, gs->hres) : 8;
    int h = n > 4 && bas_arg_present(a, 4) ? (int)bas_arg_int(a, 4, 1, gs->vres) : 8;
    int sc = n > 5 && bas_arg_present(a, 5) ? (int)bas_arg_int(a, 5, 1, 15) : gs->font_scale;
    int32_t fc = n > 6 && bas_arg_present(a, 6) ? (int32_t)bas_arg_int(a, 6, 0, 0xFFFFFF) : gs->fg;
    int32_t bc = n > 7 && bas_arg_present(a, 7) ? (int32_t)bas_arg_int(a, 7, -1, 0xFFFFFF) : gs->bg;
    if ((int64_t)w * h > (int64_t)nbytes * 8)
        bas_error(vm, "Not enough data");
    int lx = gs->last_x, ly = gs->last_y; /* a bitmap is not a graphics position */
    for (int i = 0; i < h; i++)
        for (int k = 0; k < w; k++) {
            int idx = i * w + k;
            bool on = bits[idx / 8] >> (7 - idx % 8) & 1;
            int32_t c = on ? fc : bc;
            if (c < 0)
                continue;
            int64_t px = (int64_t)x + (int64_t)k * sc, py = (int64_t)y + (int64_t)i * sc;
            for (int j = 0; j < sc; j++)
                for (int m = 0; m < sc; m++) {
                    int64_t X = px + m, Y = py + j;
                    if (X >= 0 && X < gs->hres && Y >= 0 && Y < gs->vres)
                        gfx_pixel(gs, (int)X, (int)Y, c);
                }
        }
    gs->last_x = lx;
    gs->last_y = ly;
}

/* GUI CLICK [x, y] / DOWN / UP: a click made by the program (the
 * firmware's synthetic click): x, y move the GUI's pointer position there
 * first; the bare form presses for 50 ms, DOWN holds until UP. The press
 * is taken at once. [compat] the command does not wait out the 50 ms; GUI
 * CLICK PIN needs a pin. */
static void click(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gui_of(vm, b);
    if (bas_arg_word(a, "PIN"))
        bas_error(vm, "GUI CLICK PIN needs PicoMite hardware");
    bool down = bas_arg_word(a, "DOWN"), up = !down && bas_arg_word(a, "UP");
    if (down || up) {
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid syntax");
        b->gui_click = down;
        b->gui_click_until = 0;
    } else {
        int n = bas_arg_count(a);
        if (n != 0 && n != 2)
            bas_error(vm, "Invalid syntax");
        if (n == 2) {
            b->gui_cx = (int)bas_arg_int(a, 0, 0, b->gfx.hres - 1);
            b->gui_cy = (int)bas_arg_int(a, 1, 0, b->gfx.vres - 1);
        }
        b->gui_click = true;
        b->gui_click_until = (b->plat ? plat_now_ms(b->plat) : 0) + 50;
    }
    bind_gui_poll(b);
}

static void cmd_gui(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    static const struct {
        const char *word;
        gui_type type;
    } made[] = {
        {"BUTTON", GUI_BUTTON},     {"SWITCH", GUI_SWITCH},   {"CHECKBOX", GUI_CHECKBOX},
        {"RADIO", GUI_RADIO},       {"LED", GUI_LED},         {"FRAME", GUI_FRAME},
        {"SPINBOX", GUI_SPINBOX},   {"DISPLAYBOX", GUI_DISPLAYBOX},
        {"CAPTION", GUI_CAPTION},   {"AREA", GUI_AREA},       {"SLIDER", GUI_SLIDER},
        {"NUMBERBOX", GUI_NUMBERBOX}, {"TEXTBOX", GUI_TEXTBOX}, {"FORMATBOX", GUI_FORMATBOX},
        {"GAUGE", GUI_GAUGE},       {"BARGAUGE", GUI_BARGAUGE},   {"LISTBOX", GUI_LISTBOX},
    };
    if (bas_arg_word(a, "PAGE")) {
        page(vm, a, b);
        return;
    }
    if (bas_arg_words(a, "NUMBERBOX CANCEL") || bas_arg_words(a, "TEXTBOX CANCEL")) {
        gui_state *g = gui_of(vm, b);
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid syntax");
        if (g->invoking && g->ctrl[g->invoking].type != GUI_FORMATBOX)
            gui_keypad_draw(g, &b->gfx, GUI_KEY_CANCEL); /* no up routine */
        return;
    }
    if (bas_arg_words(a, "FORMATBOX CANCEL")) {
        gui_state *g = gui_of(vm, b);
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid syntax");
        if (g->invoking && g->ctrl[g->invoking].type == GUI_FORMATBOX)
            gui_fmtbox_key(g, &b->gfx, GUI_KEY_CANCEL);
        return;
    }
    if (bas_arg_words(a, "LISTBOX CANCEL")) {
        gui_state *g = gui_of(vm, b);
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid syntax");
        gui_listbox_close(g, &b->gfx); /* no up routine */
        return;
    }
    for (size_t k = 0; k < sizeof made / sizeof made[0]; k++) {
        if (!bas_arg_word(a, made[k].word))
            continue;
        int r = ctrl_params(vm, a, b, made[k].type);
        gui_ctrl *c = &b->gui->ctrl[r];
        if (c->type == GUI_LED)
            c->inc = 0;
        if (c->type == GUI_SPINBOX) {
            c->value = 0;
            if (c->value < c->min)
                c->value = c->min;
            if (c->value > c->max)
                c->value = c->max;
            gui_update(b->gui, &b->gfx, r);
        }
        return;
    }
    static const struct {
        const char *word;
        list_op op;
    } lists[] = {
        {"DELETE", L_DELETE}, {"DISABLE", L_DISABLE}, {"HIDE", L_HIDE},
        {"ENABLE", L_ENABLE}, {"SHOW", L_SHOW},       {"RESTORE", L_RESTORE},
        {"REDRAW", L_REDRAW},
    };
    for (size_t k = 0; k < sizeof lists / sizeof lists[0]; k++)
        if (bas_arg_word(a, lists[k].word)) {
            ref_list(vm, a, b, lists[k].op);
            return;
        }
    if (bas_arg_word(a, "FCOLOUR") || bas_arg_word(a, "FCOLOR")) {
        colours(vm, a, b, true);
        return;
    }
    if (bas_arg_word(a, "BCOLOUR") || bas_arg_word(a, "BCOLOR")) {
        colours(vm, a, b, false);
        return;
    }
    if (bas_arg_word(a, "CLICK")) {
        click(vm, a, b);
        return;
    }
    if (bas_arg_word(a, "BITMAP")) {
        bitmap(vm, a, b);
        return;
    }
    if (bas_arg_word(a, "INTERRUPT")) {
        interrupt(vm, a, b);
        return;
    }
    if (bas_arg_word(a, "SETUP")) {
        gui_state *g = gui_of(vm, b);
        bas_arg_check(a, 1, 1);
        g->setup_page = (int)bas_arg_int(a, 0, 1, GUI_MAX_PAGES) - 1;
        return;
    }
    for (size_t k = 0; k < sizeof not_built / sizeof not_built[0]; k++)
        if (bas_arg_word(a, not_built[k]))
            bas_error(vm, "GUI %s is not supported yet", not_built[k]);
    /* BEEP, CALIBRATE and RESET LCDPANEL are not in the VGA build */
    bas_error(vm, "Unknown command");
}

int bind_gui_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "GUI", cmd_gui, b) ? -1 : 0;
}
