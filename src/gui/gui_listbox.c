/* gui_listbox.c - LISTBOX (GUI_LISTBOX_SLIDER_User_Manual.md): the
 * collapsed box with the selected item and a down marker, and the modal
 * pop-up list below the control (above it when there is more room there)
 * with scroll arrows when the items do not fit; rows as tall as the
 * control (at least a font height + 2), the selection drawn inverted.
 * Sizes and the row arithmetic as the firmware's DrawListBox /
 * DrawListBoxPopup. The items come from the embedder (gui_state.lb_item). */
#include "gui.h"

#include <string.h>

void gui_draw_listbox(gui_state *g, gfx_state *gs, int r);
void gui_listbox_down(gui_state *g, gfx_state *gs, int x, int y);
void gui_listbox_up(gui_state *g, gfx_state *gs);

static int count(gui_state *g, int r)
{
    return g->lb_count ? g->lb_count(g->lb_ctx, r) : 0;
}

static void item(gui_state *g, int r, int idx, char *buf, size_t cap)
{
    buf[0] = 0;
    if (g->lb_item && idx >= 0 && idx < count(g, r))
        g->lb_item(g->lb_ctx, r, idx, buf, cap);
}

static int32_t dim(const gfx_state *gs, int state, int32_t c, bool fill)
{
    if (state & GUI_HIDDEN)
        return gs->bg;
    if ((state & (GUI_DISABLED | GUI_DISABLED2)) && !(fill && c == gs->bg))
        return gui_bright(c, GUI_DIM);
    return c;
}

/* DrawBox with inclusive corners, width w, in the state's colours */
static void box(gfx_state *gs, int state, int x1, int y1, int x2, int y2, int w, int32_t c,
                int32_t fill)
{
    c = dim(gs, state, c, false);
    fill = fill < 0 ? fill : dim(gs, state, fill, true);
    gui_order(&x1, &y1, &x2, &y2);
    gfx_box(gs, x1, y1, x2 - x1 + 1, y2 - y1 + 1, w, c, fill);
}

static void triangle(gfx_state *gs, int state, int x0, int y0, int x1, int y1, int x2,
                     int y2, int32_t c, int32_t fill)
{
    c = dim(gs, state, c, false);
    fill = dim(gs, state, fill, true);
    gfx_triangle(gs, x0, y0, x1, y1, x2, y2, c, fill);
    gfx_triangle(gs, x0, y0, x1, y1, x2, y2, c, -1);
}

static int row_h(const gfx_state *gs, const gui_ctrl *c)
{
    int h = c->y2 - c->y1, fh = gfx_font_height(gs);
    return h < fh + 2 ? fh + 2 : h;
}

void gui_draw_listbox(gui_state *g, gfx_state *gs, int r)
{
    gui_ctrl *c = &g->ctrl[r];
    int x1 = c->x1, y1 = c->y1, x2 = c->x2, y2 = c->y2;
    int h = y2 - y1, z = h / 4, cx = x2 - h / 2, fw = gfx_font_width(gs);
    int sel = (int)c->value;
    gui_rbox(gs, x1, y1, x2, y2, 10, c->fc, c->bc, c->state);
    triangle(gs, c->state, cx, y2 - z, x2 - h + z, y1 + z, x2 - z, y1 + z, c->fc, c->bc);
    if (sel >= 0 && sel < count(g, r)) {
        char buf[GUI_STR];
        item(g, r, sel, buf, sizeof buf);
        int avail = (x2 - h) - (x1 + fw / 2);
        if (avail > 0 && fw > 0 && (int)strlen(buf) > avail / fw)
            buf[avail / fw] = 0; /* cut to the room left of the marker */
        gui_print(gs, x1 + fw / 2, y1 + h / 2, 'L', 'M', 'N', c->fc, c->bc, buf, c->state);
    }
}

static void clamp_top(gui_ctrl *c, int n)
{
    int maxtop = n - c->lb_rows;
    if (maxtop < 0)
        maxtop = 0;
    if (c->lb_top > maxtop)
        c->lb_top = maxtop;
    if (c->lb_top < 0)
        c->lb_top = 0;
}

static void draw_popup(gui_state *g, gfx_state *gs, int r)
{
    gui_ctrl *c = &g->ctrl[r];
    int rh = row_h(gs, c), fw = gfx_font_width(gs), n = count(g, r);
    int top = c->pop_y1 + (c->lb_arrows ? rh : 0);
    int hl = c->lb_pend >= 0 ? c->lb_pend : (int)c->value;
    box(gs, c->state, c->pop_x1, c->pop_y1, c->pop_x2, c->pop_y2, 1, c->fc, gs->bg);
    for (int i = 0; i < c->lb_rows; i++) {
        int idx = c->lb_top + i, ry = top + i * rh;
        bool inv = idx == hl && idx < n;
        int32_t fc = inv ? c->bc : c->fc, bc = inv ? c->fc : c->bc;
        box(gs, c->state, c->pop_x1 + 1, ry, c->pop_x2 - 1, ry + rh, 0, bc, bc);
        if (idx < n) {
            char buf[GUI_STR];
            item(g, r, idx, buf, sizeof buf);
            int avail = (c->pop_x2 - c->pop_x1) - fw;
            if (avail > 0 && fw > 0 && (int)strlen(buf) > avail / fw)
                buf[avail / fw] = 0;
            gui_print(gs, c->pop_x1 + fw / 2, ry + rh / 2, 'L', 'M', 'N', fc, bc, buf, c->state);
        }
    }
    if (c->lb_arrows) {
        int cx = (c->pop_x1 + c->pop_x2) / 2, z = rh / 4, aw = rh / 3;
        int32_t fc = c->lb_top > 0 ? c->fc : gui_bright(c->fc, GUI_DIM);
        box(gs, c->state, c->pop_x1 + 1, c->pop_y1 + 1, c->pop_x2 - 1, c->pop_y1 + rh, 0, c->bc, c->bc);
        triangle(gs, c->state, cx, c->pop_y1 + z, cx - aw, c->pop_y1 + rh - z, cx + aw,
                 c->pop_y1 + rh - z, fc, c->bc);
        fc = c->lb_top < n - c->lb_rows ? c->fc : gui_bright(c->fc, GUI_DIM);
        box(gs, c->state, c->pop_x1 + 1, c->pop_y2 - rh, c->pop_x2 - 1, c->pop_y2 - 1, 0, c->bc, c->bc);
        triangle(gs, c->state, cx, c->pop_y2 - z, cx - aw, c->pop_y2 - rh + z, cx + aw,
                 c->pop_y2 - rh + z, fc, c->bc);
    }
}

void gui_listbox_open(gui_state *g, gfx_state *gs, int r)
{
    gui_ctrl *c = &g->ctrl[r];
    int n = count(g, r), rh = row_h(gs, c);
    gui_popup_dim(g, gs, r, true); /* the others grey while it is open */
    g->popup = r;
    int data = n;
    if (c->lb_maxrows && data > c->lb_maxrows)
        data = c->lb_maxrows;
    if (data < 1)
        data = 1;
    int below = (gs->vres - c->y2) / rh, above = c->y1 / rh;
    int fit = below >= above ? below : above;
    if (fit < 1)
        fit = 1;
    if (data > fit)
        data = fit;
    c->lb_arrows = n > data;
    if (c->lb_arrows && data + 2 > fit) {
        data = fit - 2;
        if (data < 1) { /* no room for arrows: what fits, no scrolling */
            data = fit;
            c->lb_arrows = false;
        }
    }
    c->lb_rows = data;
    int total = data + (c->lb_arrows ? 2 : 0);
    c->pop_x1 = c->x1;
    c->pop_x2 = c->x2;
    if (below >= above) {
        c->pop_y1 = c->y2;
        c->pop_y2 = c->pop_y1 + total * rh;
    } else {
        c->pop_y2 = c->y1;
        c->pop_y1 = c->pop_y2 - total * rh;
    }
    if (c->pop_y1 < 0)
        c->pop_y1 = 0;
    if (c->pop_y2 > gs->vres)
        c->pop_y2 = gs->vres;
    int sel = (int)c->value;
    if (sel < 0)
        sel = 0;
    if (sel < c->lb_top)
        c->lb_top = sel;
    if (sel >= c->lb_top + c->lb_rows)
        c->lb_top = sel - c->lb_rows + 1;
    clamp_top(c, n);
    c->lb_pend = -2; /* the opening tap */
    draw_popup(g, gs, r);
}

void gui_listbox_close(gui_state *g, gfx_state *gs)
{
    int r = g->popup;
    if (!r)
        return;
    gui_ctrl *c = &g->ctrl[r];
    gfx_box(gs, c->pop_x1, c->pop_y1, c->pop_x2 - c->pop_x1 + 1, c->pop_y2 - c->pop_y1 + 1, 0,
            0, gs->bg);
    c->lb_pend = -1;
    g->arrow_held = false;
    g->popup = 0;
    g->last_ref = r;
    gui_popup_dim(g, gs, 0, false); /* everything back and redrawn */
}

/* where (x, y) falls in the open pop-up: an item, or one of these */
#define HIT_OUT (-1)
#define HIT_UP (-2)
#define HIT_DOWN (-3)

static int hit(gui_state *g, gfx_state *gs, int r, int x, int y)
{
    gui_ctrl *c = &g->ctrl[r];
    int rh = row_h(gs, c);
    if (x < c->pop_x1 || x > c->pop_x2 || y < c->pop_y1 || y > c->pop_y2)
        return HIT_OUT;
    if (c->lb_arrows) {
        if (y < c->pop_y1 + rh)
            return HIT_UP;
        if (y >= c->pop_y2 - rh)
            return HIT_DOWN;
    }
    int row = (y - (c->pop_y1 + (c->lb_arrows ? rh : 0))) / rh;
    if (row < 0)
        row = 0;
    if (row >= c->lb_rows)
        row = c->lb_rows - 1;
    int idx = c->lb_top + row;
    return idx >= count(g, r) ? HIT_OUT : idx;
}

void gui_listbox_down(gui_state *g, gfx_state *gs, int x, int y)
{
    int r = g->popup;
    gui_ctrl *c = &g->ctrl[r];
    g->arrow_held = false;
    int h = hit(g, gs, r, x, y), n = count(g, r);
    if (h == HIT_OUT) {
        gui_listbox_close(g, gs); /* a tap away keeps the selection */
        return;
    }
    if (h == HIT_UP || h == HIT_DOWN) {
        c->lb_pend = -3;
        if (h == HIT_UP ? c->lb_top > 0 : c->lb_top < n - c->lb_rows) {
            c->lb_top += h == HIT_UP ? -1 : 1;
            g->arrow_held = true;
            draw_popup(g, gs, r);
        }
        return;
    }
    c->lb_pend = h; /* highlighted now, chosen at the release */
    draw_popup(g, gs, r);
}

void gui_listbox_up(gui_state *g, gfx_state *gs)
{
    int r = g->popup;
    gui_ctrl *c = &g->ctrl[r];
    g->arrow_held = false;
    if (c->lb_pend >= 0) {
        c->value = (float)c->lb_pend;
        gui_listbox_close(g, gs);
    } else { /* the opening tap's or an arrow's release: it stays open */
        c->lb_pend = -1;
        draw_popup(g, gs, r);
    }
}
