/* Render phase 3: textured wall columns. The texture is mapped from the
 * full, unclipped wall span, so it stays fixed to the wall however tall the
 * wall is on screen. */
#include "internal.h"

void ray_phase_walls(const ray_state *st, const ray_view *v)
{
    const ray_fb *fb = v->fb;
    const int w = fb->width, h = fb->height;
    const ray_columns c = v->cols;
    for (int x = 0; x < w; x++) {
        int y0 = c.top[x], y1 = h - y0;
        if (y0 >= y1)
            continue;
        const ray_wall_def *def = &st->walls[c.wall[x]];
        int tex_u = c.tex[x] & 7, side = c.tex[x] >> 3;
        uint8_t fg = side ? ray_dim_colour(def->fg) : def->fg;
        uint8_t bg = side ? ray_dim_colour(def->bg) : def->bg;
        float perp = c.dist[x] > RAY_MIN_DIST ? c.dist[x] : RAY_MIN_DIST;
        float span = 2.0f * v->half_h / perp;
        float span_top = v->half_h - 0.5f * span;
        /* [compat] the firmware stretches the pattern over the visible rows
         * only, so close walls swim; this maps from the whole span. */
        for (int y = y0; y < y1; y++) {
            int tex_v = (int)(((float)y + 0.5f - span_top) * 16.0f / span);
            put_px(fb, x, y, pattern_bit(def->pattern, tex_u, tex_v) ? fg : bg);
        }
    }
}
