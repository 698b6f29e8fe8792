/* gui.c - the GUI control table: pages, states, deletion, and what a touch
 * (here the mouse's left button) does to each control, in the firmware's
 * order (controls are searched from #1 up, the first hit takes the touch). */
#include "gui.h"

void gui_listbox_down(gui_state *g, gfx_state *gs, int x, int y); /* gui_listbox.c */
void gui_listbox_up(gui_state *g, gfx_state *gs);

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CERULEAN 0x0080FF
#define WHITE 0xFFFFFF

void gui_reset(gui_state *g, const gfx_state *gs)
{
    memset(g, 0, sizeof *g);
    g->last_x = g->last_y = -1;
    g->last.x2 = g->last.y2 = 100;
    g->last.fc = gs->fg;
    g->last.bc = gs->bg;
    /* the VGA build's choice: a black face would have black borders too */
    if (gs->edition != GFX_ED_LCD) {
        if (g->last.bc == 0)
            g->last.bc = CERULEAN;
        if (g->last.fc == g->last.bc)
            g->last.fc = WHITE;
    }
    g->last.inc = 1;
    g->last.min = -FLT_MAX;
    g->last.max = FLT_MAX;
    g->pages = 1;
}

bool gui_visible(const gui_state *g, int r)
{
    const gui_ctrl *c = &g->ctrl[r];
    return c->type && (g->pages & 1u << c->page) && !(c->state & GUI_HIDDEN);
}

void gui_update(gui_state *g, gfx_state *gs, int r)
{
    if (gui_visible(g, r))
        gui_draw(g, gs, r);
}

/* a control that is being touched lets go first (SetCtrlState) */
static void release(gui_state *g, gfx_state *gs, int r)
{
    gui_ctrl *c = &g->ctrl[r];
    if (r != g->current_ref)
        return;
    if (c->type == GUI_BUTTON) {
        c->value = 0;
        gui_update(g, gs, r);
    }
    if (c->type == GUI_SPINBOX) {
        c->state &= ~(GUI_SPINUP | GUI_SPINDOWN);
        gui_update(g, gs, r);
    }
    g->last_ref = g->current_ref = 0;
    g->int_down = g->int_up = false;
    g->repeat = 0;
}

void gui_set_state(gui_state *g, gfx_state *gs, int r, int state)
{
    gui_ctrl *c = &g->ctrl[r];
    if (!c->type)
        return;
    release(g, gs, r);
    c->state |= state;
    if (state & GUI_HIDDEN)
        gui_draw(g, gs, r); /* drawn in the background colour */
    else
        gui_update(g, gs, r);
}

void gui_hide_all(gui_state *g, gfx_state *gs)
{
    for (int r = 1; r <= GUI_MAX_CTRLS; r++)
        if (g->ctrl[r].type && (g->pages & 1u << g->ctrl[r].page) &&
            !(g->ctrl[r].state & GUI_HIDDEN))
            gui_set_state(g, gs, r, GUI_HIDDEN);
}

void gui_page(gui_state *g, gfx_state *gs, uint32_t pages)
{
    uint32_t old = g->pages;
    g->pages = pages;
    for (int r = 1; r <= GUI_MAX_CTRLS; r++) {
        gui_ctrl *c = &g->ctrl[r];
        uint32_t bit = 1u << c->page;
        if (c->type && !(pages & bit) && (old & bit) && !(c->state & GUI_HIDDEN)) {
            c->state |= GUI_HIDDEN;
            if (r == g->current_ref) {
                if (c->type == GUI_BUTTON)
                    c->value = 0;
                if (c->type == GUI_SPINBOX)
                    c->state &= ~(GUI_SPINUP | GUI_SPINDOWN);
                g->last_ref = g->current_ref = 0;
                g->int_down = g->int_up = false;
            }
            gui_draw(g, gs, r);
            c->state &= ~GUI_HIDDEN;
        }
    }
    for (int r = 1; r <= GUI_MAX_CTRLS; r++) {
        gui_ctrl *c = &g->ctrl[r];
        uint32_t bit = 1u << c->page;
        if (c->type && !(old & bit) && (pages & bit) && !(c->state & GUI_HIDDEN))
            gui_draw(g, gs, r);
    }
}

void gui_delete(gui_state *g, gfx_state *gs, int r)
{
    if (r == g->invoking) { /* its keypad goes first */
        if (g->ctrl[r].type == GUI_FORMATBOX)
            gui_fmtbox_key(g, gs, GUI_KEY_CANCEL);
        else
            gui_keypad_draw(g, gs, GUI_KEY_CANCEL);
    }
    if (r == g->popup)
        gui_listbox_close(g, gs); /* its pop-up goes first */
    gui_set_state(g, gs, r, GUI_HIDDEN);
    memset(&g->ctrl[r], 0, sizeof g->ctrl[r]);
}

void gui_popup_dim(gui_state *g, gfx_state *gs, int r, bool on)
{
    for (int i = 1; i <= GUI_MAX_CTRLS; i++) {
        if (!g->ctrl[i].type || i == r)
            continue;
        if (on)
            g->ctrl[i].state |= GUI_DISABLED2;
        else
            g->ctrl[i].state &= ~GUI_DISABLED2;
        gui_update(g, gs, i);
    }
}

static bool inside(const gui_ctrl *f, int x, int y)
{
    return x > f->x1 && x < f->x2 && y > f->y1 && y < f->y2;
}

void gui_radio_group(gui_state *g, gfx_state *gs, int r)
{
    gui_ctrl *c = &g->ctrl[r];
    int rad = (int)c->max, xc = c->x1 + rad, yc = c->y1 + rad;
    int frame;
    for (frame = 1; frame <= GUI_MAX_CTRLS; frame++)
        if (g->ctrl[frame].type == GUI_FRAME && g->ctrl[frame].page == c->page &&
            inside(&g->ctrl[frame], xc, yc))
            break;
    for (int i = 1; i <= GUI_MAX_CTRLS; i++) {
        gui_ctrl *o = &g->ctrl[i];
        if (o->type != GUI_RADIO || o->page != c->page || i == r || o->value == 0)
            continue;
        /* outside every frame, the whole page is the group */
        int m = (int)o->max;
        if (frame > GUI_MAX_CTRLS || inside(&g->ctrl[frame], o->x1 + m, o->y1 + m)) {
            o->value = 0;
            gui_update(g, gs, i);
        }
    }
}

void gui_tick(gui_state *g, gfx_state *gs, double now_ms)
{
    for (int r = 1; r <= GUI_MAX_CTRLS; r++) {
        gui_ctrl *c = &g->ctrl[r];
        if (c->type == GUI_LED && c->led_off_ms > 0 && now_ms >= c->led_off_ms) {
            c->led_off_ms = 0;
            c->value = 0;
            gui_update(g, gs, r);
        }
    }
}

float gui_float(double v)
{
    if (v > FLT_MAX)
        return INFINITY;
    if (v < -FLT_MAX)
        return -INFINITY;
    return (float)v;
}

double gui_float_value(float v)
{
    char t[32];
    snprintf(t, sizeof t, "%.7g", (double)v);
    return strtod(t, NULL);
}

/* SLIDER: the value under the pointer, along the track between the thumb's
 * half-widths; snapped to the step when one is set */
static float slider_at(const gui_ctrl *c, int x, int y)
{
    int sw = c->x2 - c->x1, sh = c->y2 - c->y1;
    double frac;
    if (sw >= sh) {
        int t1 = c->x1 + sh / 2, t2 = c->x2 - sh / 2;
        if (t2 <= t1)
            t2 = t1 + 1;
        frac = (double)(x - t1) / (t2 - t1);
    } else {
        int t1 = c->y1 + sw / 2, t2 = c->y2 - sw / 2;
        if (t2 <= t1)
            t2 = t1 + 1;
        frac = (double)(t2 - y) / (t2 - t1); /* the top is the maximum */
    }
    frac = frac < 0 ? 0 : frac > 1 ? 1 : frac;
    double v = c->min + frac * ((double)c->max - c->min);
    double steps = c->inc > 0 ? (v - c->min) / c->inc + 0.5 : 0;
    if (c->inc > 0 && steps > -9e18 && steps < 9e18) /* NaN and huge: no snap */
        v = c->min + (double)(long long)steps * c->inc;
    if (v < c->min)
        v = c->min;
    if (v > c->max)
        v = c->max;
    return gui_float(v);
}

void gui_touch_down(gui_state *g, gfx_state *gs, int x, int y, double now_ms)
{
    g->touch_x = x;
    g->touch_y = y;
    g->last_ref = g->current_ref = 0;
    if (g->invoking) { /* the keypad takes the touch, no down routine */
        if (g->ctrl[g->invoking].type == GUI_FORMATBOX)
            gui_fmtbox_key(g, gs, GUI_KEY_DOWN);
        else
            gui_keypad_draw(g, gs, GUI_KEY_DOWN);
        g->int_down = false;
        return;
    }
    if (g->popup) { /* the open LISTBOX takes the touch, no down routine */
        gui_listbox_down(g, gs, x, y);
        if (g->arrow_held) { /* a held arrow scrolls on: 500 ms, then 100 */
            g->repeat = g->repeat == 0 ? 500 : 100;
            g->repeat_due = now_ms + g->repeat;
        } else {
            g->repeat = 0;
        }
        g->int_down = false;
        return;
    }
    g->int_down = true; /* a touch anywhere calls the down routine */
    for (int r = 1; r <= GUI_MAX_CTRLS; r++) {
        gui_ctrl *c = &g->ctrl[r];
        if (!c->type || x < c->x1 || y < c->y1 || x > c->x2 || y > c->y2)
            continue;
        if (!(g->pages & 1u << c->page))
            continue;
        if (c->state & (GUI_DISABLED | GUI_DISABLED2 | GUI_HIDDEN))
            continue;
        switch (c->type) {
        case GUI_SWITCH:
            if (!(x >= c->min && x <= c->max))
                return; /* the pressed half of a toggle does nothing */
            c->value = !c->value;
            break;
        case GUI_BUTTON:
        case GUI_RADIO:
        case GUI_AREA:
            c->value = 1;
            break;
        case GUI_FRAME:
        case GUI_CAPTION:
            continue; /* they do not take a touch; what lies under them may */
        case GUI_DISPLAYBOX:
        case GUI_LED:
        case GUI_GAUGE:
        case GUI_BARGAUGE:
            /* not animated; TOUCH(REF) names them */
            if (c->type == GUI_DISPLAYBOX || c->type == GUI_LED) {
                g->current_ref = r;
                return;
            }
            c->value = !c->value; /* the firmware's default case */
            break;
        case GUI_SPINBOX: {
            bool up;
            int h = c->y2 - c->y1;
            if (x < c->x1 + h)
                up = false;
            else if (x > c->x2 - h)
                up = true;
            else
                return;
            if (up ? (c->state & GUI_SPINDOWN) : (c->state & GUI_SPINUP))
                return;
            if (up ? c->value + c->inc > c->max : c->value - c->inc < c->min) {
                g->repeat = 0;
                break;
            }
            c->state |= up ? GUI_SPINUP : GUI_SPINDOWN;
            c->value += up ? c->inc : -c->inc;
            if (c->value < c->inc && c->value > -c->inc)
                c->value = 0;
            g->repeat = g->repeat == 0 ? 500 : 100;
            g->repeat_due = now_ms + g->repeat;
            break;
        }
        case GUI_NUMBERBOX:
        case GUI_TEXTBOX:
            gui_keypad_open(g, gs, r); /* the down routine still runs */
            return;
        case GUI_FORMATBOX:
            gui_fmtbox_open(g, gs, r);
            return;
        case GUI_LISTBOX:
            if (!g->lb_count || g->lb_count(g->lb_ctx, r) <= 0)
                return; /* nothing to choose from */
            g->current_ref = r;
            gui_listbox_open(g, gs, r);
            return;
        case GUI_SLIDER: {
            float v = slider_at(c, x, y);
            g->repeat = 50;
            g->repeat_due = now_ms + g->repeat;
            g->current_ref = r;
            if (c->value != v) {
                c->value = v;
                gui_draw(g, gs, r);
            }
            return;
        }
        default: /* CHECKBOX */
            c->value = !c->value;
            break;
        }
        g->current_ref = r;
        gui_draw(g, gs, r);
        return;
    }
}

void gui_touch_held(gui_state *g, gfx_state *gs, int x, int y, double now_ms)
{
    if (!g->down || !g->repeat || now_ms < g->repeat_due)
        return;
    int r = g->current_ref;
    if (g->popup && !g->arrow_held)
        return;
    if (r && g->ctrl[r].type == GUI_SLIDER)
        gui_touch_down(g, gs, x, y, now_ms); /* the thumb follows the pointer */
    else
        gui_touch_down(g, gs, g->touch_x, g->touch_y, now_ms);
}

void gui_touch_up(gui_state *g, gfx_state *gs)
{
    g->repeat = 0;
    g->last_x = g->touch_x;
    g->last_y = g->touch_y;
    if (g->invoking) {
        if (g->ctrl[g->invoking].type == GUI_FORMATBOX)
            gui_fmtbox_key(g, gs, GUI_KEY_UP);
        else
            gui_keypad_draw(g, gs, GUI_KEY_UP);
        g->int_down = false;
        return;
    }
    if (g->popup) {
        gui_listbox_up(g, gs);
        if (!g->popup)
            g->int_up = true; /* an item was chosen: the up routine */
        else
            g->int_down = false;
        return;
    }
    g->int_up = true;
    int r = g->current_ref;
    if (r && g->ctrl[r].type && (g->pages & 1u << g->ctrl[r].page) &&
        !(g->ctrl[r].state & (GUI_DISABLED | GUI_DISABLED2 | GUI_HIDDEN))) {
        g->last_ref = r;
        gui_ctrl *c = &g->ctrl[r];
        if (c->type == GUI_AREA || c->type == GUI_BUTTON) {
            c->value = 0;
            gui_draw(g, gs, r);
        } else if (c->type == GUI_SPINBOX) {
            c->state &= ~(GUI_SPINUP | GUI_SPINDOWN);
            gui_draw(g, gs, r);
        }
    }
    g->current_ref = 0;
}

