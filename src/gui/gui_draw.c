/* gui_draw.c - how each GUI control looks: the firmware's shapes (its
 * DrawBox / DrawRBox / DrawCircle / DrawLine / DrawTriangle with inclusive
 * corners, drawn here with gfx's versions of the same algorithms), its
 * colours and brightness changes, the dimming of disabled controls and the
 * erasing of hidden ones in the background colour. */
#include "gui.h"

#include <string.h>

int32_t gui_bright(int32_t c, int pct)
{
    if (pct == 0 || c <= 0)
        return c;
    int ch[3] = {c >> 16 & 0xff, c >> 8 & 0xff, c & 0xff};
    for (int i = 0; i < 3; i++) {
        ch[i] += ch[i] * pct / 100; /* C division truncates, as the firmware's */
        ch[i] = ch[i] > 255 ? 255 : ch[i] < 0 ? 0 : ch[i];
    }
    return ch[0] << 16 | ch[1] << 8 | ch[2];
}

/* The colours a state draws with (the firmware's Special* helpers):
 * hidden = the background colour everywhere, disabled = dimmed (a fill
 * already in the background colour stays). */
static void state_colours(const gfx_state *gs, int state, int32_t *c, int32_t *fill)
{
    if (state & GUI_HIDDEN) {
        *c = gs->bg;
        if (fill)
            *fill = gs->bg;
    } else if (state & (GUI_DISABLED | GUI_DISABLED2)) {
        *c = gui_bright(*c, GUI_DIM);
        if (fill && *fill != gs->bg)
            *fill = gui_bright(*fill, GUI_DIM);
    }
}

static void line(gfx_state *gs, int x1, int y1, int x2, int y2, int32_t c, int state)
{
    state_colours(gs, state, &c, NULL);
    gfx_line(gs, x1, y1, x2, y2, 1, c);
}

/* DrawBox(x1, y1, x2, y2, w, c, fill): corners included, ordered first */
static void box(gfx_state *gs, int x1, int y1, int x2, int y2, int w, int32_t c,
                int32_t fill, int state)
{
    state_colours(gs, state, &c, &fill);
    gui_order(&x1, &y1, &x2, &y2);
    gfx_box(gs, x1, y1, x2 - x1 + 1, y2 - y1 + 1, w < 0 ? 0 : w > 100 ? 100 : w, c, fill);
}

void gui_rbox(gfx_state *gs, int x1, int y1, int x2, int y2, int radius,
              int32_t c, int32_t fill, int state)
{
    state_colours(gs, state, &c, &fill);
    gui_order(&x1, &y1, &x2, &y2);
    /* gfx limits the radius to half the shorter side, as DrawRBox does,
     * but refuses more than 100 */
    int half = (x2 - x1 < y2 - y1 ? x2 - x1 : y2 - y1) / 2;
    if (radius > half)
        radius = half;
    radius = radius < 0 ? 0 : radius > 100 ? 100 : radius;
    gfx_rbox(gs, x1, y1, x2 - x1 + 1, y2 - y1 + 1, radius, c, fill);
}

static void circle(gfx_state *gs, int x, int y, int r, int w, int32_t c, int32_t fill,
                   int state)
{
    state_colours(gs, state, &c, &fill);
    if (r < 0)
        return;
    gfx_circle(gs, x, y, r, w < 0 ? 0 : w > 100 ? 100 : w, 1.0, c, fill);
}

/* SpecialDrawTriangle: the fill, then the outline again on top */
static void triangle(gfx_state *gs, int x0, int y0, int x1, int y1, int x2, int y2,
                     int32_t c, int32_t fill, int state)
{
    state_colours(gs, state, &c, &fill);
    gfx_triangle(gs, x0, y0, x1, y1, x2, y2, c, fill);
    gfx_triangle(gs, x0, y0, x1, y1, x2, y2, c, -1);
}

static void print1(gfx_state *gs, int x, int y, char h, char v, char o, int32_t fc,
                   int32_t bc, const char *s, size_t n, int state)
{
    if (state & GUI_HIDDEN) {
        fc = bc = gs->bg;
    } else if (state & (GUI_DISABLED | GUI_DISABLED2)) {
        fc = gui_bright(fc, GUI_DIM);
        if (bc != gs->bg)
            bc = gui_bright(bc, GUI_DIM);
    }
    gfx_text_style st;
    gfx_text_style_default(gs, &st);
    st.h = h;
    st.v = v;
    st.o = o;
    st.fc = fc;
    st.bc = bc;
    gfx_text(gs, x, y, s, n, &st);
}

void gui_print(gfx_state *gs, int x, int y, char h, char v, char o,
               int32_t fc, int32_t bc, const char *s, int state)
{
    const char *at[11];
    int lines = 1;
    at[0] = s;
    for (const char *p = s; (p = strchr(p, '~')) != NULL && lines < 10; p++)
        at[lines++] = p;
    at[lines] = s + strlen(s);
    int fh = gfx_font_height(gs);
    int yy = lines > 1 ? y - fh / 2 * (lines - 1) : y;
    for (int i = 0; i < lines; i++) {
        const char *b = at[i] + (i > 0); /* after the '~' */
        print1(gs, x, yy, h, v, o, fc, bc, b, (size_t)(at[i + 1] - b), state);
        yy += fh;
    }
}

/* DrawBorder: w rings, the top and left in tc, the bottom and right in bc */
static void border(gfx_state *gs, int x1, int y1, int x2, int y2, int w, int32_t tc,
                   int32_t bc, int state)
{
    for (int i = 0; i < w; i++) {
        line(gs, x1 + i, y1 + i, x2 - i, y1 + i, tc, state);
        line(gs, x1 + i, y1 + i, x1 + i, y2 - i, tc, state);
        line(gs, x1 + i, y2 - i, x2 - i, y2 - i, bc, state);
        line(gs, x2 - i, y1 + i, x2 - i, y2 - i, bc, state);
    }
}

void gui_basic_button(gfx_state *gs, int x1, int y1, int x2, int y2, bool up,
                      int32_t c, int state)
{
    int w = GUI_SIDE_WIDTH;
    border(gs, x1, y1, x2, y2, w, gui_bright(c, up ? GUI_SIDE_BRIGHT : GUI_SIDE_DULL),
           gui_bright(c, GUI_SIDE_DULL), state);
    box(gs, x1 + w, y1 + w, x2 - w, y2 - w, 0, 0, c, state);
}

/* "UP|DOWN": the part before the bar and the one after (both the whole
 * caption without a bar); returns whether there was a bar */
static bool split_bar(const char *s, char *a, char *b)
{
    const char *bar = strchr(s, '|');
    if (!bar) {
        strcpy(a, s);
        strcpy(b, s);
        return false;
    }
    memcpy(a, s, (size_t)(bar - s));
    a[bar - s] = 0;
    strcpy(b, bar + 1);
    return true;
}

static void draw_button(gfx_state *gs, gui_ctrl *c)
{
    char up[GUI_STR], dn[GUI_STR];
    /* one caption: it moves down-right when pressed; two: no shift */
    int bs = split_bar(c->s, up, dn) ? 0 : GUI_CAPTION_SHIFT;
    bool isup = c->value == 0;
    gui_basic_button(gs, c->x1, c->y1, c->x2, c->y2, isup, c->bc, c->state);
    int x = c->x1 + (c->x2 - c->x1) / 2, y = c->y1 + (c->y2 - c->y1) / 2;
    if (isup)
        gui_print(gs, x, y, 'C', 'M', 'N', c->fc, c->bc, up, c->state);
    else
        gui_print(gs, x + bs, y + bs, 'C', 'M', 'N', c->fc, c->bc, dn, c->state);
}

static void draw_switch(gfx_state *gs, gui_ctrl *c)
{
    char s1[GUI_STR], s2[GUI_STR];
    bool two = split_bar(c->s, s1, s2);
    bool on = c->value == 0; /* the firmware's name: the first half is up */
    int half;
    if (two) {
        half = c->x1 + (c->x2 - c->x1) / 2;
        /* min..max is the half a touch toggles: the raised one */
        c->min = on ? (float)c->x1 : (float)half;
        c->max = on ? (float)half : (float)c->x2;
    } else {
        c->min = (float)c->x1;
        c->max = (float)(half = c->x2);
    }
    gui_basic_button(gs, c->x1, c->y1, half, c->y2, on, gui_bright(c->bc, on ? 0 : -25),
                     c->state);
    if (two)
        gui_basic_button(gs, half, c->y1, c->x2, c->y2, !on,
                         gui_bright(c->bc, on ? -25 : 0), c->state);
    int shift = on ? 0 : GUI_CAPTION_SHIFT;
    int ym = c->y1 + (c->y2 - c->y1) / 2;
    gui_print(gs, c->x1 + (half - c->x1) / 2 + shift, ym + shift, 'C', 'M', 'N',
              gui_bright(c->fc, (on || !two) ? 0 : -25), gui_bright(c->bc, on ? 0 : -25),
              s1, c->state);
    shift = on ? GUI_CAPTION_SHIFT : 0;
    if (two)
        gui_print(gs, half + (c->x2 - half) / 2 + shift, ym + shift, 'C', 'M', 'N',
                  gui_bright(c->fc, on ? -25 : 0), gui_bright(c->bc, on ? -25 : 0), s2,
                  c->state);
}

static void draw_checkbox(gfx_state *gs, gui_ctrl *c)
{
    int sz = (int)c->inc, w = GUI_SIDE_WIDTH;
    box(gs, c->x1, c->y1, c->x1 + sz, c->y1 + sz, w, gui_bright(c->fc, -30), gs->bg,
        c->state);
    gui_print(gs, c->x1 + sz + sz / 2, c->y1 + sz / 2, 'L', 'M', 'N', c->fcc, gs->bg,
              c->s, c->state);
    if (c->value != 0) {
        int tw = sz / 28 + 1; /* the cross grows with the box */
        for (int i = -tw; i <= tw; i++) {
            line(gs, c->x1 + i + w * 2, c->y1 + w * 2, c->x1 + sz + i - w * 2,
                 c->y2 - w * 2, c->fc, c->state);
            line(gs, c->x1 + i + w * 2, c->y2 - w * 2, c->x1 + sz + i - w * 2,
                 c->y1 + w * 2, c->fc, c->state);
        }
    }
}

static void draw_radio(gfx_state *gs, gui_ctrl *c)
{
    int r = (int)c->max, xc = c->x1 + r, yc = c->y1 + r;
    int fw = gfx_font_width(gs);
    circle(gs, xc, yc, r, GUI_SIDE_WIDTH, gui_bright(c->fc, -30), gs->bg, c->state);
    gui_print(gs, xc + r + fw - fw / 4, yc, 'L', 'M', 'N', c->fcc, gs->bg, c->s, c->state);
    if (c->value != 0)
        circle(gs, xc, yc, r - GUI_SIDE_WIDTH * 3 / 2, 0, 0, c->fc, c->state);
}

static void draw_led(gfx_state *gs, gui_ctrl *c)
{
    int r = (int)c->max, xc = c->x1 + r, yc = c->y1 + r;
    int fw = gfx_font_width(gs);
    circle(gs, xc, yc, r, 0, 0, 0xA0A0A0, c->state);
    circle(gs, xc, yc, r - GUI_SIDE_WIDTH / 2, 0, 0,
           gui_bright(c->fc, c->value == 0 ? -65 : 0), c->state);
    gui_print(gs, xc + r + fw - fw / 4, yc, 'L', 'M', 'N', c->fcc, gs->bg, c->s, c->state);
}

static void draw_spinbox(gfx_state *gs, gui_ctrl *c)
{
    int x1 = c->x1, x2 = c->x2, y1 = c->y1, y2 = c->y2;
    int h = y2 - y1, z = h / 6, fw = gfx_font_width(gs);
    gui_rbox(gs, x1 + h, y1, x2 - h, y2, 10, c->fc, c->bc, c->state);
    char t[GUI_STR];
    gui_fmt(c->value, GUI_FMT_AUTO, t, sizeof t);
    int keep = fw > 0 ? (x2 - x1 - h * 2) / fw : 0; /* truncated to the box */
    if (keep >= 0 && keep < (int)strlen(t))
        t[keep] = 0;
    gui_print(gs, x1 + (x2 - x1) / 2, y1 + h / 2, 'C', 'M', 'N', c->fc, c->bc, t, c->state);
    bool up = c->state & GUI_SPINUP, dn = c->state & GUI_SPINDOWN;
    triangle(gs, x2 - h / 2, y1 + z, x2 - z, y1 + h - z, x2 - h + z, y1 + h - z,
             up ? c->bc : c->fc, up ? c->fc : c->bc, c->state);
    triangle(gs, x1 + h / 2, y1 + h - z, x1 + z, y1 + z, x1 + h - z, y1 + z,
             dn ? c->bc : c->fc, dn ? c->fc : c->bc, c->state);
}

static void draw_frame(gfx_state *gs, gui_ctrl *c)
{
    gui_rbox(gs, c->x1, c->y1, c->x2, c->y2, 10, c->fc, -1, c->state);
    gui_print(gs, c->x1 + 15, c->y1, 'L', 'M', 'N', c->fc, gs->bg, c->s, c->state);
}

static void draw_caption(gfx_state *gs, gui_ctrl *c)
{
    static const char hs[] = "LCR", vs[] = "TMB", os[] = "NVIUD";
    int j = c->x2, h = j & 3, v = j >> 2 & 3, o = j >> 4 & 7;
    gui_print(gs, c->x1, c->y1, hs[h < 3 ? h : 0], vs[v < 3 ? v : 0], os[o < 5 ? o : 0],
              c->fc, c->bc, c->s, c->state);
}

/* DISPLAYBOX (and the boxes of NUMBERBOX / TEXTBOX / FORMATBOX): "##text"
 * is ghost text, drawn dimmed */
/* a FORMATBOX being typed into: the text centred with its 0xFF marker
 * counted in the width, the character after the marker inverted */
static bool print_marked(gfx_state *gs, int x, int y, int32_t fc, int32_t bc, const char *s,
                         int state)
{
    const char *m = strchr(s, (char)0xFF);
    if (!m)
        return false;
    int fw = gfx_font_width(gs), fh = gfx_font_height(gs);
    int x0 = x - (int)strlen(s) * fw / 2, y0 = y - fh / 2;
    size_t k = (size_t)(m - s);
    print1(gs, x0, y0, 'L', 'T', 'N', fc, bc, s, k, state);
    if (m[1]) {
        print1(gs, x0 + (int)k * fw, y0, 'L', 'T', 'N', bc, fc, m + 1, 1, state);
        print1(gs, x0 + (int)(k + 1) * fw, y0, 'L', 'T', 'N', fc, bc, m + 2, strlen(m + 2),
               state);
    }
    return true;
}

static void draw_displaybox(gfx_state *gs, gui_ctrl *c, bool marked)
{
    bool sel = c->state & GUI_SELECTED; /* being typed into: inverted */
    int32_t fc = sel ? c->bc : c->fc, bc = sel ? c->fc : c->bc;
    gui_rbox(gs, c->x1, c->y1, c->x2, c->y2, 10, fc, bc, c->state);
    int x = c->x1 + (c->x2 - c->x1) / 2, y = c->y1 + (c->y2 - c->y1) / 2;
    if (marked && print_marked(gs, x, y, fc, bc, c->s, c->state))
        return;
    if (strlen(c->s) > 2 && c->s[0] == '#' && c->s[1] == '#')
        gui_print(gs, x, y, 'C', 'M', 'N', gui_bright(fc, GUI_DIM), bc, c->s + 2, c->state);
    else
        gui_print(gs, x, y, 'C', 'M', 'N', fc, bc, c->s, c->state);
}

void gui_draw_slider(gfx_state *gs, gui_ctrl *c); /* gui_slider.c */
void gui_draw_gauge(gfx_state *gs, gui_ctrl *c); /* gui_gauge.c */
void gui_draw_bargauge(gfx_state *gs, gui_ctrl *c);
void gui_draw_listbox(gui_state *g, gfx_state *gs, int r); /* gui_listbox.c */

void gui_draw(gui_state *g, gfx_state *gs, int r)
{
    gui_ctrl *c = &g->ctrl[r];
    int font = gs->font, scale = gs->font_scale;
    gfx_font(gs, c->font, c->scale); /* drawn in the font it was made with */
    switch (c->type) {
    case GUI_BUTTON:
        draw_button(gs, c);
        break;
    case GUI_SWITCH:
        draw_switch(gs, c);
        break;
    case GUI_CHECKBOX:
        draw_checkbox(gs, c);
        break;
    case GUI_RADIO:
        draw_radio(gs, c);
        if (c->value != 0)
            gui_radio_group(g, gs, r);
        break;
    case GUI_LED:
        draw_led(gs, c);
        break;
    case GUI_SPINBOX:
        draw_spinbox(gs, c);
        break;
    case GUI_FRAME:
        draw_frame(gs, c);
        break;
    case GUI_NUMBERBOX:
    case GUI_TEXTBOX:
    case GUI_FORMATBOX:
    case GUI_DISPLAYBOX:
        draw_displaybox(gs, c, g->invoking && g->ctrl[g->invoking].type == GUI_FORMATBOX);
        break;
    case GUI_CAPTION:
        draw_caption(gs, c);
        break;
    case GUI_GAUGE:
        gui_draw_gauge(gs, c);
        break;
    case GUI_BARGAUGE:
        gui_draw_bargauge(gs, c);
        break;
    case GUI_LISTBOX:
        gui_draw_listbox(g, gs, r);
        break;
    case GUI_SLIDER:
        gui_draw_slider(gs, c);
        break;
    default:
        break;
    }
    gfx_font(gs, font, scale);
}
