/* gui_slider.c - the SLIDER's look (GUI_LISTBOX_SLIDER_User_Manual.md): a
 * groove in the dimmed colour, the part below the value in the colour, a
 * square thumb with rounded corners; drawn after clearing the control's box
 * so the old thumb goes. Sizes and radii as the firmware's DrawSlider. */
#include "gui.h"

void gui_draw_slider(gfx_state *gs, gui_ctrl *c);

/* the clearing box: DrawBox with no border, corners included */
static void clear(gfx_state *gs, const gui_ctrl *c, int32_t bc)
{
    int32_t col = bc;
    if (c->state & GUI_HIDDEN)
        col = gs->bg;
    else if ((c->state & (GUI_DISABLED | GUI_DISABLED2)) && col != gs->bg)
        col = gui_bright(col, GUI_DIM);
    gfx_box(gs, c->x1, c->y1, c->x2 - c->x1 + 1, c->y2 - c->y1 + 1, 0, col, col);
}

void gui_draw_slider(gfx_state *gs, gui_ctrl *c)
{
    int x1 = c->x1, y1 = c->y1, x2 = c->x2, y2 = c->y2;
    int w = x2 - x1, h = y2 - y1;
    int32_t bc = c->bc >= 0 ? c->bc : gs->bg, fc = c->fc;
    int32_t groove = gui_bright(fc, GUI_DIM);
    double span = (double)c->max - c->min;
    double frac = span != 0 ? (c->value - c->min) / span : 0;
    frac = !(frac >= 0) ? 0 : frac > 1 ? 1 : frac; /* NaN (infinite ranges): 0 */
    clear(gs, c, bc);
    if (w >= h) { /* horizontal: the minimum at the left */
        int tw = h, t1 = x1 + tw / 2, t2 = x2 - tw / 2;
        if (t2 <= t1)
            t2 = t1 + 1;
        int cx = t1 + (int)(frac * (t2 - t1) + 0.5);
        int k1 = y1 + h / 2 - h / 8, k2 = y1 + h / 2 + h / 8;
        gui_rbox(gs, t1 - tw / 4, k1, t2 + tw / 4, k2, (k2 - k1) / 2, groove, groove, c->state);
        if (cx > t1 - tw / 4)
            gui_rbox(gs, t1 - tw / 4, k1, cx, k2, (k2 - k1) / 2, fc, fc, c->state);
        gui_rbox(gs, cx - tw / 2, y1, cx + tw / 2, y2, tw / 3, gui_bright(fc, -20), fc, c->state);
    } else { /* vertical: the minimum at the bottom */
        int tw = w, t1 = y1 + tw / 2, t2 = y2 - tw / 2;
        if (t2 <= t1)
            t2 = t1 + 1;
        int cy = t2 - (int)(frac * (t2 - t1) + 0.5);
        int k1 = x1 + w / 2 - w / 8, k2 = x1 + w / 2 + w / 8;
        gui_rbox(gs, k1, t1 - tw / 4, k2, t2 + tw / 4, (k2 - k1) / 2, groove, groove, c->state);
        if (cy < t2 + tw / 4)
            gui_rbox(gs, k1, cy, k2, t2 + tw / 4, (k2 - k1) / 2, fc, fc, c->state);
        gui_rbox(gs, x1, cy - tw / 2, x2, cy + tw / 2, tw / 3, gui_bright(fc, -20), fc, c->state);
    }
}
