/* fb_lcd.c - the LCD editions' framebuffers: whole-buffer copies between
 * RGB121 nibbles and the RGB565 panel, and FRAMEBUFFER MERGE. */
#include "internal.h"

#include <string.h>

void gfx_lcd_copy(gfx_state *gs, gfx_buf from, gfx_buf to)
{
    gfx_surf s = gfx_surf_of(gs, from), d = gfx_surf_of(gs, to);
    if (s.fmt == d.fmt) {
        memcpy(d.p, s.p, gfx_buf_bytes(gs, to));
    } else {
        for (int y = 0; y < s.h; y++)
            for (int x = 0; x < s.w; x++)
                gfx_surf_put(&d, x, y, gfx_surf_colour(
                    &d, (int32_t)gfx_fmt_read(s.fmt, gfx_surf_get(&s, x, y))));
    }
    if (to == GFX_BUF_N) {
        gs->n_drawn = true;
        gs->copies_to_n++;
    }
}

void gfx_lcd_merge(gfx_state *gs, int colour)
{
    gfx_surf f = gfx_surf_of(gs, GFX_BUF_F), l = gfx_surf_of(gs, GFX_BUF_L);
    gfx_surf n = gfx_surf_of(gs, GFX_BUF_N);
    gfx_ink panel[16];
    for (int i = 0; i < 16; i++)
        panel[i] = gfx_surf_colour(&n, (int32_t)gfx_palette_nominal[i]);
    for (int y = 0; y < n.h; y++)
        for (int x = 0; x < n.w; x++) {
            gfx_ink v = gfx_surf_get(&l, x, y);
            if ((int)v == colour)
                v = gfx_surf_get(&f, x, y);
            gfx_surf_put(&n, x, y, panel[v & 15]);
        }
    gs->n_drawn = true;
    gs->copies_to_n++;
}
