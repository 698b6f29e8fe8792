/* Render phase 2: patterned floor and ceiling, only where no wall covers
 * them. A floor row and its mirrored ceiling row see the same world points,
 * so one texel walk serves both. */
#include "internal.h"

void ray_phase_floor(const ray_state *st, const ray_view *v)
{
    const ray_fb *fb = v->fb;
    const int w = fb->width, h = fb->height;
    const int16_t *top = v->cols.top;
    const float inv_w = 1.0f / (float)w;
    for (int y = (h + 1) / 2; y < h; y++) {
        /* the floor at row offset p from the horizon lies at distance
         * half_h / p: where a wall of that distance has its foot */
        float d = v->half_h / ((float)y + 0.5f - v->half_h);
        int ceil_y = h - 1 - y;
        for (int x = 0; x < w; x++) {
            if (top[x] < h - y)
                continue; /* a wall covers this floor row and its mirror */
            float cam = (float)(2 * x + 1 - w) * inv_w;
            float wx = v->pos_x + d * (v->dir_x + v->plane_x * cam);
            float wy = v->pos_y + d * (v->dir_y + v->plane_y * cam);
            int u = (int)floorf(wx * 16.0f), t = (int)floorf(wy * 16.0f);
            put_px(fb, x, y,
                   pattern_bit(st->floor_pat, u, t) ? st->floor_fg
                                                    : st->floor_bg);
            put_px(fb, x, ceil_y,
                   pattern_bit(st->ceil_pat, u, t) ? st->ceil_fg
                                                   : st->ceil_bg);
        }
    }
}
