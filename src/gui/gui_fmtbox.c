/* gui_fmtbox.c - FORMATBOX (Advanced Graphics manual): a number pad whose
 * keys follow a format (DATE1 ... ANGLE1, or the program's own), so only
 * digits that can come next are enabled, separators are typed for the
 * user and a dimmed guide shows what is still to come. A format is pairs
 * "xc" (x: the highest digit allowed, or M D H L for a month / day / hour /
 * degree digit limited by the one before, + A N E for a sign, AM/PM, N/S,
 * E/W; c: the guide character) and separators in brackets, e.g. "(/)"; the
 * rules and the key layout as the firmware's DrawFmtBox / DrawFmtKeypad
 * (read for behaviour). The display string carries a 0xFF byte before the
 * guide: the character after it is drawn inverted, as a cursor. */
#include "gui.h"

#include <string.h>
#include <strings.h>

void gui_fmtbox_open(gui_state *g, gfx_state *gs, int r);
void gui_fmtbox_key(gui_state *g, gfx_state *gs, int mode);

static const struct {
    const char *name, *fmt;
} formats[] = {
    {"DATE1", "3dDd(/)1mMm(/)9y9y"},
    {"DATE2", "1mMm(/)3dDd(/)9y9y"},
    {"DATE3", "9y9y9y9y(/)1mMm(/)3dDd"},
    {"TIME1", "2hHh(:)5m9m"},
    {"TIME2", "2hHh(:)5m9m(:)5s9s"},
    {"TIME3", "1hMh(:)5m9m( )A"},
    {"TIME4", "1hMh(:)5m9m(:)5s9s( )A"},
    {"DATETIME1", "3dDd(/)1mMm(/)9y9y( )1hMh(:)5m9m( )A"},
    {"DATETIME2", "3dDd(/)1mMm(/)9y9y( )2hHh(:)5m9m"},
    {"DATETIME3", "1mMm(/)3dDd(/)9y9y( )1hMh(:)5m9m( )A"},
    {"DATETIME4", "1mMm(/)3dDd(/)9y9y( )2hHh(:)5m9m"},
    {"LAT1", "8d9d(` )5m9m(' )5s9s(\" )N"},
    {"LAT2", "8d9d(` )5m9m(' )5s9s(.)9s(\" )N"},
    {"LONG1", "1dLd9d(` )5m9m(' )5s9s(\" )E"},
    {"LONG2", "1dLd9d(` )5m9m(' )5s9s(.)9s(\" )E"},
    {"ANGLE1", "9d9d9d(` )5m9m(')"},
};

const char *gui_fmt_named(const char *name, size_t len)
{
    for (size_t k = 0; k < sizeof formats / sizeof formats[0]; k++)
        if (strlen(formats[k].name) == len && strncasecmp(formats[k].name, name, len) == 0)
            return formats[k].fmt;
    return NULL;
}

/* the keys: 0 "<<<" (back), 1 "0", 2 Can, 3.. 11 "1".."9"; 7 and 10 also
 * serve as - / + , PM / AM, S / N, W / E */
static void key_setup(gui_state *g, char x, char prev)
{
    static const char *const base[12] = {"<<<", "0", "Can", "1", "2", "3",
                                         "4",   "5", "6",   "7", "8", "9"};
    for (int i = 0; i < 12; i++) {
        g->fkey_cap[i] = base[i];
        g->fkey_on[i] = false;
    }
    g->fkey_on[0] = g->fkey_on[2] = true;
    int top = x; /* the highest digit key, or 0 for the two-way keys */
    if (x >= '0' && x <= '9') {
        g->fkey_on[1] = true;
    } else {
        switch (x) {
        case '+':
            g->fkey_cap[10] = "+", g->fkey_cap[7] = "-", top = 0;
            break;
        case 'A':
            g->fkey_cap[10] = "AM", g->fkey_cap[7] = "PM", top = 0;
            break;
        case 'N':
            g->fkey_cap[10] = "N", g->fkey_cap[7] = "S", top = 0;
            break;
        case 'E':
            g->fkey_cap[10] = "E", g->fkey_cap[7] = "W", top = 0;
            break;
        case 'M': /* a month's second digit */
            if (prev == '0')
                top = '9';
            else
                top = '2', g->fkey_on[1] = true;
            break;
        case 'D': /* a day's */
            if (prev == '0') {
                top = '9';
            } else {
                g->fkey_on[1] = true;
                top = prev == '3' ? '1' : '9';
            }
            break;
        case 'H': /* an hour's */
            g->fkey_on[1] = true;
            top = prev == '0' || prev == '1' ? '9' : '3';
            break;
        case 'L': /* a longitude's degrees */
            g->fkey_on[1] = true;
            top = prev == '0' ? '9' : '7';
            break;
        default:
            top = '0'; /* nothing but back and Can */
            break;
        }
    }
    if (top == 0)
        g->fkey_on[10] = g->fkey_on[7] = true;
    else
        for (int i = 3; i < top - '0' + 3 && i < 12; i++)
            g->fkey_on[i] = true;
}

static void draw_keys(gui_state *g, gfx_state *gs, int down)
{
    gui_ctrl *c = &g->ctrl[g->invoking];
    int32_t dimfc = gui_bright(c->fc, GUI_DIM);
    for (int i = 0; i < 12; i++) {
        int x1, y1, x2, y2;
        gui_key_box(g, gs, i, false, &x1, &y1, &x2, &y2);
        if (i == down)
            gui_draw_key(gs, false, x1, y1, x2, y2, g->fkey_cap[i], c->bc, c->fc);
        else
            gui_draw_key(gs, false, x1, y1, x2, y2, g->fkey_cap[i],
                         g->fkey_on[i] ? c->fc : dimfc, c->bc);
    }
}

static char fmt_at(const gui_ctrl *c, int i)
{
    return i >= 0 && i < (int)sizeof c->fmt ? c->fmt[i] : 0;
}

static char prev_char(const gui_state *g, const gui_ctrl *c)
{
    return g->fmt_p > 0 ? c->s[g->fmt_p - 1] : 0;
}

/* the typed part, then 0xFF and the guide for the rest of the format */
static void show(gui_state *g, gfx_state *gs)
{
    gui_ctrl *c = &g->ctrl[g->invoking];
    size_t n = strlen(c->s);
    int f = g->fmt_i;
    if (fmt_at(c, f) && n < GUI_STR - 1)
        c->s[n++] = (char)0xFF;
    while (fmt_at(c, f) && n < GUI_STR - 1) {
        if (fmt_at(c, f) == '(') {
            f++;
            while (fmt_at(c, f) && fmt_at(c, f) != ')' && n < GUI_STR - 1)
                c->s[n++] = fmt_at(c, f++);
            if (fmt_at(c, f))
                f++;
        } else if (fmt_at(c, f + 1) == 0) {
            c->s[n++] = fmt_at(c, f++);
        } else {
            c->s[n++] = fmt_at(c, f + 1);
            f += 2;
        }
    }
    c->s[n] = 0;
    gui_draw(g, gs, g->invoking);
}

static void finish(gui_state *g, gfx_state *gs, bool cancel)
{
    gui_ctrl *c = &g->ctrl[g->invoking];
    if (cancel)
        strcpy(c->s, g->cancel);
    gui_keypad_erase(g, gs, false);
    gui_draw(g, gs, g->invoking);
    c->state &= ~GUI_SELECTED;
    gui_popup_dim(g, gs, 0, false);
    g->last_ref = g->invoking;
    g->invoking = 0;
}

void gui_fmtbox_open(gui_state *g, gfx_state *gs, int r)
{
    gui_ctrl *c = &g->ctrl[r];
    strcpy(g->cancel, c->s);
    c->s[0] = 0;
    c->state |= GUI_SELECTED;
    gui_popup_dim(g, gs, r, true);
    g->current_ref = g->invoking = r;
    g->key_down = -1;
    gui_keypad_erase(g, gs, false);
    g->fmt_i = g->fmt_p = 0;
    key_setup(g, fmt_at(c, 0), 0);
    draw_keys(g, gs, 99);
    show(g, gs);
    g->key_down = -1;
}

void gui_fmtbox_key(gui_state *g, gfx_state *gs, int mode)
{
    if (!g->invoking)
        return;
    gui_ctrl *c = &g->ctrl[g->invoking];
    if (mode == GUI_KEY_UP) {
        if (g->key_down < 0)
            return;
        key_setup(g, fmt_at(c, g->fmt_i), prev_char(g, c));
        draw_keys(g, gs, 99);
        return;
    }
    if (mode == GUI_KEY_CANCEL) {
        finish(g, gs, true);
        return;
    }
    for (int i = 0; i < 12; i++) {
        int x1, y1, x2, y2;
        gui_key_box(g, gs, i, false, &x1, &y1, &x2, &y2);
        if (!(g->touch_x > x1 && g->touch_x < x2 && g->touch_y > y1 && g->touch_y < y2))
            continue;
        if (!g->fkey_on[i] || (i == 0 && g->fmt_i == 0))
            return; /* a disabled key */
        draw_keys(g, gs, i);
        if (i == 0) { /* back: one digit, and the separator before it */
            if (fmt_at(c, g->fmt_i - 1) == ')') {
                g->fmt_i -= 2;
                while (g->fmt_i > 0 && fmt_at(c, g->fmt_i) != '(') {
                    g->fmt_i--;
                    if (g->fmt_p > 0)
                        g->fmt_p--;
                }
                g->fmt_i -= 2;
                if (g->fmt_p > 0)
                    g->fmt_p--;
            } else {
                g->fmt_i -= 2;
                if (g->fmt_p > 0)
                    g->fmt_p--;
            }
            if (g->fmt_i < 0)
                g->fmt_i = 0;
            c->s[g->fmt_p] = 0;
        } else if (i == 2) {
            finish(g, gs, true);
            return;
        } else { /* a digit (or sign, AM/PM, ...) and the separator after it */
            const char *k = g->fkey_cap[i];
            size_t kl = strlen(k);
            if (g->fmt_p + kl < GUI_STR - 1) {
                memcpy(c->s + g->fmt_p, k, kl + 1);
                g->fmt_p += (int)kl;
            }
            g->fmt_i++;
            if (fmt_at(c, g->fmt_i))
                g->fmt_i++;
            if (fmt_at(c, g->fmt_i) == '(') {
                g->fmt_i++;
                while (fmt_at(c, g->fmt_i) && fmt_at(c, g->fmt_i) != ')' &&
                       g->fmt_p < GUI_STR - 1)
                    c->s[g->fmt_p++] = fmt_at(c, g->fmt_i++);
                c->s[g->fmt_p] = 0;
                if (fmt_at(c, g->fmt_i))
                    g->fmt_i++;
            }
            if (!fmt_at(c, g->fmt_i)) { /* the format is complete */
                finish(g, gs, false);
                return;
            }
        }
        g->key_down = i; /* the keys change at the release */
        show(g, gs);
        return;
    }
}
