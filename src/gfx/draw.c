/* The drawing primitives of spec 8.5-8.9 and 8.11: CLS, PIXEL, LINE, BOX,
 * CIRCLE, COLOUR. Every pixel goes through surface.c, which clips. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void gfx_colour(gfx_state *gs, int32_t fg, bool has_bg, int32_t bg)
{
    gs->fg = fg;
    if (has_bg)
        gs->bg = bg;
}

void gfx_cls(gfx_state *gs, int32_t c)
{
    gfx_surf s = gfx_surf_target(gs);
    if (gs->tile_fg && gs->target == GFX_BUF_N) {
        /* MODE 1's display: every pixel clear, every tile the current
         * foreground on the clearing colour */
        memset(s.p, 0, gs->bytes);
        size_t n = gs->tiles_cap;
        memset(gs->tile_fg, gfx_rgb121((uint32_t)gs->fg), n);
        memset(gs->tile_bg, gfx_rgb121((uint32_t)(c >= 0 ? c : gs->bg)), n);
        gs->cursor_x = gs->cursor_y = 0;
        return;
    }
    gfx_ink v;
    if (c >= 0)
        v = gfx_surf_colour(&s, c);
    else if (gs->bpp >= 4 &&
             (gs->target == GFX_BUF_L || gs->target == GFX_BUF_T))
        v = gs->transparent[gs->target];
    else
        v = gfx_surf_colour(&s, gs->bg);
    gfx_surf_rect(&s, 0, 0, s.w - 1, s.h - 1, v);
    gs->cursor_x = gs->cursor_y = 0;
}

void gfx_pixel(gfx_state *gs, int x, int y, int32_t c)
{
    if (c >= 0) {
        gfx_surf s = gfx_surf_target(gs);
        gfx_surf_put(&s, x, y, gfx_surf_colour(&s, c));
    }
    gs->last_x = x;
    gs->last_y = y;
}

gfx_status gfx_pixel_get(const gfx_state *gs, int x, int y, uint32_t *rgb)
{
    gfx_surf s = gfx_surf_of(gs, gs->target);
    if (x < 0 || y < 0 || x >= s.w || y >= s.h)
        return GFX_ERR_RANGE;
    gfx_ink v = gfx_surf_get(&s, x, y);
    if (s.bpp == 1) { /* the colour its tile shows, whichever buffer */
        size_t t = (size_t)(y / gs->tile_h) * (size_t)gs->tiles_x + (size_t)(x / 8);
        *rgb = gfx_palette_nominal[v ? gs->tile_fg[t] : gs->tile_bg[t]];
        return GFX_OK;
    }
    *rgb = gfx_fmt_read(s.fmt, v);
    return GFX_OK;
}

gfx_status gfx_line(gfx_state *gs, int x1, int y1, int x2, int y2, int lw,
                    int32_t c)
{
    if (lw < -100 || lw > 100)
        return GFX_ERR_RANGE;
    gs->last_x = x2;
    gs->last_y = y2;
    if (lw == 0)
        return GFX_OK;
    gfx_surf s = gfx_surf_target(gs);
    gfx_ink v = gfx_surf_colour(&s, c);
    if (y1 == y2 && lw > 0) /* DrawRectangle: clamped onto the surface */
        gfx_fw_rect(&s, x1, y1, x2, (long long)y2 + lw - 1, v);
    else if (x1 == x2 && lw > 0)
        gfx_fw_rect(&s, x1, y1, (long long)x2 + lw - 1, y2, v);
    else if (lw == 1 || lw == -1)
        gfx_fw_line1(&s, x1, y1, x2, y2, v);
    else
        gfx_fw_line_thick(&s, x1, y1, x2, y2, lw, v);
    return GFX_OK;
}

gfx_status gfx_box(gfx_state *gs, int x, int y, int w, int h, int lw,
                   int32_t c, int32_t fill)
{
    if (lw < 0 || lw > 100)
        return GFX_ERR_RANGE;
    if (w == 0 || h == 0)
        return GFX_OK;
    gfx_surf s = gfx_surf_target(gs);
    /* BOX x, y, w, h is the firmware's DrawBox from (x, y) to
     * (x + w - 1, y + h - 1) (x + w + 1 for a negative w) */
    long long x0 = x, y0 = y;
    long long x1 = (long long)x + w + (w > 0 ? -1 : 1);
    long long y1 = (long long)y + h + (h > 0 ? -1 : 1);
    if (x1 < x0) {
        long long t = x0;
        x0 = x1;
        x1 = t;
    }
    if (y1 < y0) {
        long long t = y0;
        y0 = y1;
        y1 = t;
    }
    long long t = lw;
    if (t > x1 - x0)
        t = x1 - x0;
    if (t > y1 - y0)
        t = y1 - y0;
    if (t > 0) {
        gfx_ink v = gfx_surf_colour(&s, c);
        gfx_fw_rect(&s, x0, y0, x1, y0 + t - 1, v);     /* top */
        gfx_fw_rect(&s, x0, y1 - t + 1, x1, y1, v);     /* bottom */
        gfx_fw_rect(&s, x0, y0, x0 + t - 1, y1, v);     /* left */
        gfx_fw_rect(&s, x1 - t + 1, y0, x1, y1, v);     /* right */
    }
    /* drawn after the sides; when the sides meet in the middle the
     * corners cross and DrawRectangle swaps them, so the fill then
     * covers the middle of the sides, as on the device */
    if (fill >= 0)
        gfx_fw_rect(&s, x0 + t, y0 + t, x1 - t, y1 - t, gfx_surf_colour(&s, fill));
    return GFX_OK;
}
