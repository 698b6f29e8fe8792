/* Render phase 1: one DDA ray per screen column through the column's pixel
 * centre, filling the column record (distance, wall, texel column, side,
 * first wall row). */
#include "internal.h"

/* First row of a wall of projected height h: the wall covers the rows whose
 * centres lie strictly within h / 2 of the horizon, which is symmetric, so
 * it spans [top, H - top). */
static int16_t wall_top(float half_h, float perp)
{
    float h = 2.0f * half_h / (perp > RAY_MIN_DIST ? perp : RAY_MIN_DIST);
    float top = half_h - 0.5f * h - 0.5f;
    if (top < 0.0f)
        return 0;
    return (int16_t)((int)top + 1);
}

void ray_phase_cast(const ray_state *st, const ray_view *v)
{
    const int w = v->fb->width;
    const ray_columns c = v->cols;
    if (!ray_camera_in_map(st)) {
        /* the camera is inside the boundary wall: wall 1 everywhere */
        for (int x = 0; x < w; x++) {
            c.dist[x] = 0.0f;
            c.wall[x] = 1;
            c.tex[x] = 0;
            c.top[x] = 0;
        }
        return;
    }
    const float inv_w = 1.0f / (float)w;
    for (int x = 0; x < w; x++) {
        float cam = (float)(2 * x + 1 - w) * inv_w;
        ray_hit hit;
        ray_dda(st, v->dir_x + v->plane_x * cam, v->dir_y + v->plane_y * cam,
                &hit);
        c.dist[x] = hit.perp;
        c.wall[x] = (uint8_t)hit.wall;
        c.tex[x] = (uint8_t)(((int)(hit.wall_x * 16.0f) & 7) | hit.side << 3);
        c.top[x] = wall_top(v->half_h, hit.perp);
    }
}
