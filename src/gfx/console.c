/* The screen console (spec 7.1): PRINT text drawn at the cursor in the
 * current font and colours, wrapping, scrolling the write target, 2-column
 * TAB stops. Only draws; stdout is the caller's. */
#include "internal.h"

#define TAB_COLUMNS 2 /* OPTION TAB default */

void gfx_print_at(gfx_state *gs, int x, int y)
{
    gs->cursor_x = x;
    gs->cursor_y = y;
}

void gfx_print_mode(gfx_state *gs, int m)
{
    gs->print_mode = m < 0 ? 0 : m;
    gs->at_nowrap = m >= 0;
}

int gfx_console_column(const gfx_state *gs)
{
    int w = gfx_font_width(gs);
    return w > 0 && gs->cursor_x > 0 ? gs->cursor_x / w : 0;
}

/* Moves to the start of the next line, scrolling the target when that line
 * would not fit above the bottom edge. */
static void newline(gfx_state *gs, const gfx_surf *s, int ch, gfx_ink bg)
{
    gs->cursor_x = 0;
    long long y = (long long)gs->cursor_y + ch;
    if (y + ch > s->h) {
        long long over = y + ch - s->h;
        gfx_surf_scroll_up(s, over > s->h ? s->h : (int)over, bg);
        y -= over;
        if (y < 0)
            y = 0;
    }
    gs->cursor_y = (int)y;
}

static void put_cell(gfx_state *gs, const gfx_surf *s, const gfx_font_info *f,
                     int c, int cw, int ch, gfx_ink fg, gfx_ink bg)
{
    if ((long long)gs->cursor_x + cw > s->w && gs->cursor_x > 0 && !gs->at_nowrap)
        newline(gs, s, ch, bg);
    (void)fg;
    int32_t fc = gs->fg, bc = gs->bg; /* the firmware's GUIPrintChar modes */
    if (gs->print_mode == 1) {
        bc = -1;
    } else if (gs->print_mode == 2) {
        fc = gs->bg;
        bc = gs->fg;
    } else if (gs->print_mode == 5) {
        fc = gs->bg;
        bc = -1;
    }
    gfx_font_info gf;
    int gscale;
    if (!gfx_glyph_font(gs, gs->font, c, gs->font_scale, &gf, &gscale)) {
        gf = *f;
        gscale = gs->font_scale;
    }
    gfx_draw_glyph(s, &gf, c, gs->cursor_x, gs->cursor_y, gscale, 'N', fc,
                   bc); /* a code not in the font: a blank */
    gs->cursor_x += cw;
}

void gfx_print(gfx_state *gs, const char *str, size_t len)
{
    gfx_font_info f;
    if (!gfx_font_info_get(gs, gs->font, &f) || len == 0)
        return;
    gfx_surf s = gfx_surf_target(gs);
    int cw = f.w * gs->font_scale, ch = f.h * gs->font_scale;
    gfx_ink fg = gfx_surf_colour(&s, gs->fg), bg = gfx_surf_colour(&s, gs->bg);
    /* A cursor placed far off the target (PRINT @) is clamped so the
     * arithmetic below stays within int. */
    if (gs->cursor_x < -GFX_MAX_W || gs->cursor_x > GFX_MAX_W * 2)
        gs->cursor_x = gs->cursor_x < 0 ? -GFX_MAX_W : GFX_MAX_W * 2;
    if (gs->cursor_y < -GFX_MAX_H || gs->cursor_y > GFX_MAX_H * 2)
        gs->cursor_y = gs->cursor_y < 0 ? -GFX_MAX_H : GFX_MAX_H * 2;
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)str[i];
        switch (c) {
        case '\r':
            gs->cursor_x = 0;
            break;
        case '\n':
            newline(gs, &s, ch, bg);
            break;
        case '\b':
            gs->cursor_x = gs->cursor_x >= cw ? gs->cursor_x - cw : 0;
            break;
        case '\t': {
            int stop = TAB_COLUMNS * cw;
            int col = gs->cursor_x < 0 ? 0 : gs->cursor_x;
            int next = (col / stop + 1) * stop;
            if (next > s.w) { /* past the last stop: the next line */
                newline(gs, &s, ch, bg);
                break;
            }
            while (gs->cursor_x < next)
                put_cell(gs, &s, &f, ' ', cw, ch, fg, bg);
            break;
        }
        default:
            put_cell(gs, &s, &f, c, cw, ch, fg, bg);
            break;
        }
    }
}
