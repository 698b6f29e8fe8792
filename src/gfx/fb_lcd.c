/* fb_lcd.c - the LCD editions' framebuffers: whole-buffer copies between
 * RGB121 nibbles and the RGB565 panel, and FRAMEBUFFER MERGE. */
#include "internal.h"

#include <string.h>

void gfx_lcd_copy(gfx_state *gs, gfx_buf from, gfx_buf to)
{
    gfx_surf s = gfx_surf_of(gs, from), d = gfx_surf_of(gs, to);
    if (s.fmt == d.fmt) {
        memcpy(d.p, s.p, gfx_buf_bytes(gs, to));
    } else if (s.bpp <= 8) {
        /* a source of at most 256 values: convert each value once (a
         * FRAMEBUFFER COPY F, N per frame is 100k pixels on a PicoCalc) */
        gfx_ink conv[256];
        for (int v = 0; v < 1 << s.bpp; v++)
            conv[v] = gfx_surf_colour(&d, (int32_t)gfx_fmt_read(s.fmt, (gfx_ink)v));
        for (int y = 0; y < s.h; y++) {
            if (s.bpp == 4 && d.bpp == 16 && d.w >= s.w && d.h >= s.h) {
                const uint8_t *in = s.p + (size_t)y * (size_t)s.stride;
                uint8_t *out = d.p + (size_t)y * (size_t)d.stride;
                for (int x = 0; x < s.w; x++) {
                    gfx_ink c = conv[(x & 1) ? in[x >> 1] >> 4 : in[x >> 1] & 15];
                    out[2 * x] = (uint8_t)c;
                    out[2 * x + 1] = (uint8_t)(c >> 8);
                }
            } else {
                for (int x = 0; x < s.w; x++)
                    gfx_surf_put(&d, x, y, conv[gfx_surf_get(&s, x, y)]);
            }
        }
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
