/* gui_keypad.c - the pop-up keypads of NUMBERBOX (12 keys: digits, Alt
 * for . + - E Del CE Can) and TEXTBOX (33 keys: QWERTY, &12 for symbols,
 * the shift triangle, [ ] for a space, Ent, Can, Del), as the Advanced
 * Graphics manual describes them; sizes, positions (away from the box that
 * called them), fonts and the key rules as the firmware's DrawKeyboard /
 * GetSingleKeyCoord (read for behaviour). A key shows pressed (its colours
 * swapped) while held; Ent keeps the entry, Can restores the old one. */
#include "gui.h"

#include <stdlib.h>
#include <string.h>

void gui_keypad_draw(gui_state *g, gfx_state *gs, int mode);

/* the labels: the number pad's [key][alt], the keyboard's [key][mode]
 * (upper, symbols, lower, more symbols); key 0 is bottom left */
static const char *const pad_caps[12][2] = {
    {"Alt", "123"}, {"0", "Can"}, {"Ent", "Ent"}, {"1", "."}, {"2", ""}, {"3", ""},
    {"4", "+"},     {"5", "-"},   {"6", "E"},     {"7", "Del"}, {"8", "CE"}, {"9", ""}};
static const char *const kbd_caps[33][4] = {
    {"&12", "ABC", "&12", "ABC"}, {"Z", "+", "z", "["}, {"X", "-", "x", "]"},
    {"C", "=", "c", "{"},         {"V", "?", "v", "}"}, {"B", ":", "b", "|"},
    {"N", "/", "n", "\\"},        {"M", ",", "m", ","}, {".", ".", ".", "."},
    {"[ ]", "[ ]", "[ ]", "[ ]"}, {"Ent", "Ent", "Ent", "Ent"},
    {"Can", "Can", "Can", "Can"}, {"A", "!", "a", "_"}, {"S", "@", "s", "/"},
    {"D", "#", "d", "<"},         {"F", "$", "f", ">"}, {"G", "%", "g", ":"},
    {"H", "&", "h", ";"},         {"J", "*", "j", "^"}, {"K", "(", "k", "'"},
    {"L", ")", "l", "-"},         {" ", " ", " ", " "},
    {"Q", "1", "q", "1"},         {"W", "2", "w", "2"}, {"E", "3", "e", "3"},
    {"R", "4", "r", "4"},         {"T", "5", "t", "5"}, {"Y", "6", "y", "6"},
    {"U", "7", "u", "7"},         {"I", "8", "i", "8"}, {"O", "9", "o", "9"},
    {"P", "0", "p", "0"},         {"Del", "Del", "Del", "Del"}};

#define PAD_ENTER 2
#define KBD_ENTER 10
#define KBD_CANCEL 11
#define KBD_SHIFT 21
#define KBD_SPACE 9
#define KBD_DEL 32

static const char *caption(int k, bool alpha, int alt)
{
    return alpha ? kbd_caps[k][alt & 3] : pad_caps[k][alt & 1];
}

void gui_key_box(const gui_state *g, const gfx_state *gs, int k, bool alpha, int *x1,
                 int *y1, int *x2, int *y2)
{
    const gui_ctrl *c = &g->ctrl[g->invoking];
    int across, w, h, gap, bx, by, H = gs->hres, V = gs->vres;
    if (alpha) {
        across = 11;
        if (H == 800)
            w = 69, h = 77, gap = 4;
        else if (H == 480)
            w = 40, h = 41, gap = 4;
        else
            gap = 2, w = (H - gap * 10) / 11, h = (V / 2 - gap * 2) / 3;
        /* the half of the screen the box is not in */
        by = c->y2 > V / 2 ? h * 3 + gap * 3 : V + gap;
        bx = H + gap / 2;
    } else {
        across = 3;
        gap = 5;
        int m = V < H ? V : H;
        w = h = (m - gap * 3) / 4 < 80 ? (m - gap * 3) / 4 : 80;
        by = c->y1 + h / 2 > V / 2 ? w * 4 + gap * 4 : V + gap;
        bx = c->x1 + w / 2 > H / 2 ? w * 3 + gap * 3 : H + gap;
    }
    *x1 = bx - (across - k % across) * (w + gap);
    *y1 = by - (k / across + 1) * (h + gap);
    *x2 = *x1 + w;
    *y2 = *y1 + h;
}

void gui_keypad_erase(gui_state *g, gfx_state *gs, bool alpha)
{
    int x1, y1, x2, y2, j1, j2;
    gui_key_box(g, gs, alpha ? 22 : 9, alpha, &x1, &y1, &j1, &j2);
    gui_key_box(g, gs, alpha ? 10 : 2, alpha, &j1, &j2, &x2, &y2);
    gfx_box(gs, x1, y1, x2 - x1 + 1, y2 - y1 + 1, 0, 0, gs->bg);
    g->key_down = -1;
}

void gui_draw_key(gfx_state *gs, bool alpha, int x1, int y1, int x2, int y2, const char *s,
                  int32_t fc, int32_t bc)
{
    int font = gs->font, scale = gs->font_scale;
    /* a readable font for the screen: font 4, 2 or 1 */
    int f = alpha ? (gs->hres > 400 ? 4 : 1) : (gs->vres > 240 ? 4 : gs->vres > 160 ? 2 : 1);
    if (gfx_font(gs, f, 1) != GFX_OK)
        gfx_font(gs, 1, 1);
    gui_rbox(gs, x1, y1, x2, y2, 10, fc, bc, 0);
    gui_print(gs, x1 + (x2 - x1) / 2, y1 + (y2 - y1) / 2, 'C', 'M', 'N', fc, bc, s, 0);
    if (alpha && *s == ' ') /* the shift key's triangle */
        for (int i = 0; i < (x2 - x1) / 3; i++)
            gfx_line(gs, x1 + (x2 - x1) / 2 - i / 2, y1 + i + (y2 - y1) / 3,
                     x1 + (x2 - x1) / 2 + i / 2, y1 + i + (y2 - y1) / 3, 1, fc);
    gfx_font(gs, font, scale);
}

/* Enter (or Cancel after restoring): the number read back and shown with
 * the decimals typed, the keypad gone, every control back */
static void finish(gui_state *g, gfx_state *gs, bool alpha)
{
    gui_ctrl *c = &g->ctrl[g->invoking];
    if (!alpha) {
        int t = GUI_FMT_FLOAT;
        const char *dot = strchr(c->s, '.');
        if (!strchr(c->s, 'e') && !strchr(c->s, 'E') && dot) {
            t = (int)strlen(dot + 1);
            if (t < 1 || t > 16)
                t = GUI_FMT_FLOAT;
        }
        c->value = gui_float(atof(c->s));
        gui_fmt(c->value, t, c->s, sizeof c->s);
    }
    gui_keypad_erase(g, gs, alpha);
    c->state &= ~GUI_SELECTED;
    gui_popup_dim(g, gs, 0, false);
    g->last_ref = g->invoking;
    g->invoking = 0;
}

void gui_keypad_draw(gui_state *g, gfx_state *gs, int mode)
{
    if (!g->invoking)
        return;
    gui_ctrl *c = &g->ctrl[g->invoking];
    bool alpha = c->type == GUI_TEXTBOX;
    int nkeys = alpha ? 33 : 12, x1, y1, x2, y2;
    if (mode == GUI_KEY_OPEN) {
        gui_keypad_erase(g, gs, alpha);
        mode = GUI_KEY_ALL;
    }
    /* the number pad goes back to digits after a symbol (not after Del
     * while something is left) */
    if (mode == GUI_KEY_UP && !alpha && g->alt && g->key_down > 0 &&
        (g->key_down != 9 || c->s[0] == 0)) {
        g->alt = 0;
        mode = GUI_KEY_ALL;
    }
    if (mode == GUI_KEY_ALL) {
        for (int k = 0; k < nkeys; k++) {
            gui_key_box(g, gs, k, alpha, &x1, &y1, &x2, &y2);
            gui_draw_key(gs, alpha, x1, y1, x2, y2, caption(k, alpha, g->alt), c->fc, c->bc);
        }
        g->key_down = -1;
        return;
    }
    if (mode == GUI_KEY_UP) {
        if (g->key_down >= 0) {
            gui_key_box(g, gs, g->key_down, alpha, &x1, &y1, &x2, &y2);
            gui_draw_key(gs, alpha, x1, y1, x2, y2, caption(g->key_down, alpha, g->alt), c->fc,
                     c->bc);
        }
        g->key_down = -1;
        return;
    }
    if (mode != GUI_KEY_CANCEL) {
        int tx = g->touch_x, ty = g->touch_y;
        for (int k = 0; k < nkeys; k++) {
            gui_key_box(g, gs, k, alpha, &x1, &y1, &x2, &y2);
            if (!(tx > x1 && tx < x2 && ty > y1 && ty < y2))
                continue;
            if (!alpha && g->alt) { /* keys that do nothing in Alt */
                if (k == 4 || k == 5 || k == 11)
                    return;
                if (k == 3 && c->s[0] && strchr(c->s, '.'))
                    return;
                if (k == 8 && c->s[0] && strchr(c->s, 'E'))
                    return;
                if ((k == 9 || k == 10) && !c->s[0])
                    return;
            }
            g->key_down = k;
            gui_draw_key(gs, alpha, x1, y1, x2, y2, caption(k, alpha, g->alt), c->bc, c->fc);
        }
        if (g->key_down == -1)
            return;
        if (g->key_down == 0) { /* Alt / &12: also drops the shift */
            g->alt = !(g->alt & 1);
            gui_keypad_draw(g, gs, GUI_KEY_ALL);
            return;
        }
        if (alpha && g->key_down == KBD_SHIFT) {
            g->alt = (!(g->alt & 2) << 1) | (g->alt & 1);
            gui_keypad_draw(g, gs, GUI_KEY_ALL);
            return;
        }
    }
    if (mode == GUI_KEY_CANCEL || (alpha && g->key_down == KBD_CANCEL) ||
        (!alpha && g->alt && g->key_down == 1)) {
        strcpy(c->s, g->cancel); /* the entry before */
        g->key_down = alpha ? KBD_ENTER : PAD_ENTER;
    }
    if (g->key_down == (alpha ? KBD_ENTER : PAD_ENTER)) {
        finish(g, gs, alpha);
        return;
    }
    size_t n = strlen(c->s);
    const char *cap = caption(g->key_down, alpha, g->alt);
    char add = 0;
    if (!alpha && g->alt) {
        switch (g->key_down) {
        case 3:
            add = '.';
            break;
        case 6:
            add = '+';
            break;
        case 7:
            add = '-';
            break;
        case 8:
            add = 'E';
            break;
        case 9: /* Del */
            if (n)
                c->s[--n] = 0;
            break;
        case 10: /* CE */
            c->s[0] = 0;
            break;
        default:
            return;
        }
    } else if (alpha && g->key_down == KBD_DEL) {
        if (n)
            c->s[--n] = 0;
    } else if (alpha && g->key_down == KBD_SPACE) {
        add = ' ';
    } else {
        add = cap[0];
    }
    if (add && n < GUI_STR - 1) {
        c->s[n] = add;
        c->s[n + 1] = 0;
    }
    gui_draw(g, gs, g->invoking);
}

void gui_keypad_open(gui_state *g, gfx_state *gs, int r)
{
    gui_ctrl *c = &g->ctrl[r];
    if (c->type == GUI_NUMBERBOX)
        gui_fmt(c->value, GUI_FMT_AUTO, c->s, sizeof c->s);
    strcpy(g->cancel, c->s);
    c->s[0] = 0;
    c->state |= GUI_SELECTED;
    gui_popup_dim(g, gs, r, true);
    g->current_ref = g->invoking = r;
    g->key_down = -1;
    g->alt = 0;
    gui_draw(g, gs, r);
    gui_keypad_draw(g, gs, GUI_KEY_OPEN);
}
