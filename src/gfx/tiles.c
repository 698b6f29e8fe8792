/* MODE 1's colour tiles (the firmware's TILE command, graphics/Draw.c
 * cmd_tile): the grid of 8-pixel-wide cells whose foreground and
 * background colours the 1-bit display is shown in. */
#include "internal.h"

#include <string.h>

gfx_status gfx_tile(gfx_state *gs, int x, int y, int32_t fc, int32_t bc, int w,
                    int h)
{
    if (!gs->tile_fg)
        return GFX_ERR_MODE;
    for (long long ty = y < 0 ? 0 : y; ty < (long long)y + h && ty < gs->tiles_y; ty++)
        for (long long tx = x < 0 ? 0 : x; tx < (long long)x + w && tx < gs->tiles_x; tx++) {
            size_t t = (size_t)ty * (size_t)gs->tiles_x + (size_t)tx;
            if (fc >= 0)
                gs->tile_fg[t] = gfx_rgb121((uint32_t)fc);
            if (bc >= 0)
                gs->tile_bg[t] = gfx_rgb121((uint32_t)bc);
        }
    gs->n_drawn = true;
    return GFX_OK;
}

gfx_status gfx_tile_reset(gfx_state *gs)
{
    if (!gs->tile_fg)
        return GFX_ERR_MODE;
    size_t n = gs->tiles_cap;
    memset(gs->tile_fg, gfx_rgb121((uint32_t)gs->fg), n);
    memset(gs->tile_bg, gfx_rgb121((uint32_t)gs->bg), n);
    gs->n_drawn = true;
    return GFX_OK;
}

gfx_status gfx_tile_height(gfx_state *gs, int h)
{
    if (!gs->tile_fg)
        return GFX_ERR_MODE;
    if (h < 12 || h > gs->vres)
        return GFX_ERR_RANGE;
    gs->tile_h = h;
    gs->tiles_y = (gs->vres + h - 1) / h;
    /* the firmware clears the screen to its default background */
    gfx_buf t = gs->target;
    gs->target = GFX_BUF_N;
    gfx_cls(gs, 0);
    gs->target = t;
    return GFX_OK;
}
