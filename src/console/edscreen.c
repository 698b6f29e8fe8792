/* edscreen.c - the full-screen editor's screen: a grid of character cells,
 * each with a colour class (colour.c) and marks (marked text, the rule,
 * a message). The editor fills the grid for every key; ed_screen_show
 * draws what changed since the last show on the VT100 terminal (the rows
 * that changed) and on the window's screen console (the cells that
 * changed, in the current font, the rule a line above the status row, the
 * cursor a line under its cell), as the firmware draws both consoles. */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

/* The firmware editor's colours: RGB on the screen, SGR on the terminal. */
static const int32_t rgb_of[] = {
    [CC_NORMAL] = 0xFFFFFF, [CC_COMMENT] = 0xFFFF00, [CC_KEYWORD] = 0x00FFFF,
    [CC_QUOTE] = 0xFF00FF, [CC_NUMBER] = 0x00FF00, [CC_STATUS] = 0xFFFFFF,
    [CC_ERROR] = 0xFF0000, [CC_LINE] = 0xFF00FF,
    [CC_FM_TITLE] = 0x00FFFF, [CC_FM_ACTIVE] = 0x000000, [CC_FM_INACTIVE] = 0x000000,
    [CC_FM_STATUS] = 0xFFFF00,
};
/* FM's backgrounds: the selection and the active header on cyan, the
 * inactive ones on white (the firmware's fm_draw_ui) */
static const int32_t fm_bg_of[] = {
    [CC_FM_ACTIVE] = 0x00FFFF, [CC_FM_INACTIVE] = 0xFFFFFF,
};
static const char *const fm_sgr_of[] = {
    [CC_NORMAL] = "37;40", [CC_FM_TITLE] = "36;40", [CC_FM_ACTIVE] = "30;46",
    [CC_FM_INACTIVE] = "30;47", [CC_FM_STATUS] = "33;40",
};
static const int sgr_of[] = {
    [CC_NORMAL] = 37, [CC_COMMENT] = 33, [CC_KEYWORD] = 36, [CC_QUOTE] = 35,
    [CC_NUMBER] = 32, [CC_STATUS] = 37, [CC_ERROR] = 31, [CC_LINE] = 35,
    [CC_FM_TITLE] = 36, [CC_FM_ACTIVE] = 30, [CC_FM_INACTIVE] = 30, [CC_FM_STATUS] = 33,
};
#define RGB_BLACK 0x000000
#define RGB_WHITE 0xFFFFFF
#define RGB_BLUE 0x0000FF
#define RGB_RED 0xFF0000

static int window_of(const console *c)
{
    return c->cfg.plat && plat_kind_of(c->cfg.plat) == PLAT_WINDOW;
}

int ed_screen_open(ed_screen *s, console *c)
{
    memset(s, 0, sizeof *s);
    s->c = c;
    s->term = c->tty || !window_of(c); /* a pipe gets the VT100 output too */
    s->win = window_of(c);
    s->colour = c->opt.colourcode;
    s->rows = 24;
    s->cols = 80;
    if (s->win) {
        gfx_state *gs = &c->cfg.bind->gfx;
        /* the firmware's editor needs 64 columns: fewer (MODE 2, a big
         * font) and it edits in MODE 1 with the mode's font; in MODE 1
         * with colour coding a font not 8 pixels wide becomes font 1 (the
         * colour tiles are 8 wide); both are undone on leaving */
        s->save_mode = gs->mode;
        s->save_font = gs->font;
        s->save_scale = gs->font_scale;
        if (gs->edition != GFX_ED_LCD && gs->hres / gfx_font_width(gs) < 64 &&
            gfx_mode(gs, 1) == GFX_OK)
            s->switched = 1;
        else if (s->colour && gs->edition != GFX_ED_LCD && gs->mode == 1 &&
                 gfx_font_width(gs) % 8 != 0 && gfx_font(gs, 1, 1) == GFX_OK)
            s->switched = 1;
        s->fw = gfx_font_width(gs);
        s->fh = gfx_font_height(gs);
        s->rows = gs->vres / s->fh;
        s->cols = gs->hres / s->fw;
        s->save_fg = gs->fg;
        s->save_bg = gs->bg;
        /* colour coding draws white on black, as the firmware does */
        s->fg = s->colour ? RGB_WHITE : gs->fg;
        s->bg = s->colour ? RGB_BLACK : gs->bg;
    } else {
        struct winsize ws;
        if (ioctl(1, TIOCGWINSZ, &ws) == 0 && ws.ws_row >= 5 && ws.ws_col >= 20) {
            s->rows = ws.ws_row;
            s->cols = ws.ws_col;
        }
    }
    if (s->rows < 5)
        s->rows = 5;
    if (s->cols < 20)
        s->cols = 20;
    size_t n = (size_t)s->rows * (size_t)s->cols;
    s->cell = calloc(n, sizeof *s->cell);
    s->shown = calloc(n, sizeof *s->shown);
    if (!s->cell || !s->shown) {
        free(s->cell);
        free(s->shown);
        return -1;
    }
    for (size_t i = 0; i < n; i++)
        s->cell[i].ch = ' ';
    s->old_cx = s->old_cy = -1;
    if (s->term)
        fputs("\033[2J", stdout);
    if (s->win) {
        gfx_state *gs = &c->cfg.bind->gfx;
        gs->fg = s->fg;
        gs->bg = s->bg;
        gfx_cls(gs, s->bg);
    }
    return 0;
}

void ed_screen_clear(ed_screen *s)
{
    size_t n = (size_t)s->rows * (size_t)s->cols;
    for (size_t i = 0; i < n; i++)
        s->cell[i] = (ed_cell){' ', CC_NORMAL, 0};
}

void ed_screen_put(ed_screen *s, int row, int col, const char *t, size_t n,
                   const unsigned char *cls, int one_cls, int attr)
{
    if (row < 0 || row >= s->rows)
        return;
    for (size_t i = 0; i < n && col < s->cols; i++, col++) {
        if (col < 0)
            continue;
        unsigned char ch = (unsigned char)t[i];
        ed_cell *e = &s->cell[row * s->cols + col];
        e->ch = ch >= 32 && ch < 127 ? (char)ch : '?';
        e->cls = cls ? cls[i] : (unsigned char)one_cls;
        e->attr = (unsigned char)attr;
    }
}

void ed_screen_attr(ed_screen *s, int row, int col, int n, int cls, int attr)
{
    if (row < 0 || row >= s->rows)
        return;
    for (int i = 0; i < n && col + i < s->cols; i++) {
        ed_cell *e = &s->cell[row * s->cols + col + i];
        e->attr = (unsigned char)attr;
        if (cls >= 0)
            e->cls = (unsigned char)cls;
    }
}

/* ---- the terminal ------------------------------------------------------- */

static void sgr(const ed_screen *s, const ed_cell *e)
{
    fputs("\033[0m", stdout);
    if (s->fm) {
        const char *q = e->cls < sizeof fm_sgr_of / sizeof fm_sgr_of[0] ? fm_sgr_of[e->cls] : NULL;
        printf("\033[%sm", q ? q : "37;40");
        return;
    }
    if (e->attr & ED_RULE) {
        if (s->colour)
            printf("\033[%dm", sgr_of[CC_LINE]);
        fputs("\033[4m", stdout);
        return;
    }
    if (s->colour)
        printf("\033[%dm", sgr_of[e->cls]);
    if (e->attr & ED_MSG)
        fputs("\033[7m", stdout);
    else if (e->attr & ED_MARK)
        fputs(s->colour ? "\033[44m" : "\033[7m", stdout);
}

static int same(const ed_cell *a, const ed_cell *b)
{
    return a->ch == b->ch && a->cls == b->cls && a->attr == b->attr;
}

static void term_show(ed_screen *s)
{
    fputs("\033[?25l", stdout);
    for (int r = 0; r < s->rows; r++) {
        ed_cell *row = s->cell + r * s->cols, *old = s->shown + r * s->cols;
        int changed = !s->drawn;
        for (int i = 0; !changed && i < s->cols; i++)
            changed = !same(&row[i], &old[i]);
        if (!changed)
            continue;
        /* (a VT100 defers the wrap after the last column, so the last
         * cell of the last row does not scroll) */
        int w = s->cols;
        printf("\033[%d;1H", r + 1);
        const ed_cell *prev = NULL;
        for (int i = 0; i < w; i++) {
            if (!prev || prev->cls != row[i].cls || prev->attr != row[i].attr)
                sgr(s, &row[i]);
            prev = &row[i];
            fputc(row[i].ch, stdout);
        }
        fputs("\033[0m", stdout);
    }
    printf("\033[%d;%dH\033[?25h", s->cy + 1, s->cx + 1);
    fflush(stdout);
}

/* ---- the window --------------------------------------------------------- */

static void win_cell(ed_screen *s, int r, int col)
{
    gfx_state *gs = &s->c->cfg.bind->gfx;
    const ed_cell *e = &s->cell[r * s->cols + col];
    gfx_text_style st;
    gfx_text_style_default(gs, &st);
    int32_t fc = s->colour || s->fm ? rgb_of[e->cls] : s->fg, bc = s->bg;
    if (s->fm) {
        bc = RGB_BLACK;
        if (e->cls < sizeof fm_bg_of / sizeof fm_bg_of[0] && fm_bg_of[e->cls])
            bc = fm_bg_of[e->cls];
        st.fc = fc;
        st.bc = bc;
        gfx_text(gs, col * s->fw, r * s->fh, &e->ch, 1, &st);
        return;
    }
    if (e->attr & ED_RULE)
        fc = s->colour ? rgb_of[CC_LINE] : s->fg;
    if (e->attr & ED_MSG) { /* messages: black on red, as the firmware shows them */
        fc = RGB_BLACK;
        bc = RGB_RED;
    } else if (e->attr & ED_MARK) {
        if (s->colour) {
            bc = RGB_BLUE;
        } else {
            fc = RGB_BLACK;
            bc = RGB_WHITE;
        }
    }
    st.fc = fc;
    st.bc = bc;
    gfx_text(gs, col * s->fw, r * s->fh, &e->ch, 1, &st);
}

static void win_show(ed_screen *s)
{
    gfx_state *gs = &s->c->cfg.bind->gfx;
    int rule_drawn = 0;
    for (int r = 0; r < s->rows; r++)
        for (int i = 0; i < s->cols; i++) {
            size_t k = (size_t)r * (size_t)s->cols + (size_t)i;
            int at_cursor = (r == s->cy && i == s->cx) || (r == s->old_cy && i == s->old_cx);
            if (s->drawn && same(&s->cell[k], &s->shown[k]) && !at_cursor)
                continue;
            win_cell(s, r, i);
            if (s->cell[k].attr & ED_RULE)
                rule_drawn = 1;
        }
    if (rule_drawn) { /* the rule: a line 6 pixels above the status row */
        int y = (s->rows - 1) * s->fh - 6;
        gfx_line(gs, 0, y, gs->hres - 1, y, 1, s->colour ? rgb_of[CC_LINE] : s->fg);
    }
    /* the cursor: a line under its cell (two rows in fonts over 12 high) */
    int th = s->fh <= 12 ? 1 : 2;
    int y = s->cy * s->fh + s->fh - th;
    int32_t cc = s->colour ? rgb_of[s->cell[s->cy * s->cols + s->cx].cls] : s->fg;
    gfx_box(gs, s->cx * s->fw, y, s->fw, th, 1, cc, cc);
    s->old_cx = s->cx;
    s->old_cy = s->cy;
}

void ed_screen_show(ed_screen *s)
{
    if (s->cx >= s->cols)
        s->cx = s->cols - 1;
    if (s->cy >= s->rows)
        s->cy = s->rows - 1;
    if (s->term)
        term_show(s);
    if (s->win)
        win_show(s);
    memcpy(s->shown, s->cell, (size_t)s->rows * (size_t)s->cols * sizeof *s->cell);
    s->drawn = 1;
}

void ed_screen_close(ed_screen *s)
{
    if (s->term) {
        fputs("\033[0m\033[2J\033[H", stdout);
        fflush(stdout);
    }
    if (s->win) { /* the prompt comes back at the top of a clear screen */
        gfx_state *gs = &s->c->cfg.bind->gfx;
        if (s->switched && gs->mode != s->save_mode)
            gfx_mode(gs, s->save_mode);
        if (s->switched)
            gfx_font(gs, s->save_font, s->save_scale);
        gs->fg = s->save_fg;
        gs->bg = s->save_bg;
        gfx_cls(gs, gs->bg);
    }
    free(s->cell);
    free(s->shown);
    s->cell = s->shown = NULL;
}
