/* RAY RENDER: per-frame setup and the order of the phases (cast, floor and
 * ceiling, walls, sprites); the per-column memory and its queries. */
#include "internal.h"

_Static_assert(RAY_COLUMN_BYTES == sizeof(float) + 3 * sizeof(int16_t) + 2,
               "column record layout");

ray_columns ray_columns_view(const ray_state *st)
{
    size_t cap = (size_t)st->columns_cap;
    uint8_t *base = st->columns;
    ray_columns c;
    c.scratch = base;
    base += RAY_FRAME_SCRATCH;
    c.dist = (float *)(void *)base;
    int16_t *shorts = (int16_t *)(void *)(base + cap * sizeof(float));
    c.top = shorts;
    c.stack_x = shorts + cap;
    c.stack_h = shorts + 2 * cap;
    c.wall = (uint8_t *)(shorts + 3 * cap);
    c.tex = c.wall + cap;
    return c;
}

ray_status ray_reserve_columns(ray_state *st, int width)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    if (width < 1 || width > RAY_SCREEN_MAX)
        return RAY_ERR_FB_SIZE;
    if (width <= st->columns_cap)
        return RAY_OK;
    if (!st->mem.alloc)
        return RAY_ERR_NO_MEMORY;
    uint8_t *block = st->mem.alloc(
        st->mem.ctx, RAY_FRAME_SCRATCH + (size_t)width * RAY_COLUMN_BYTES);
    if (!block)
        return RAY_ERR_NO_MEMORY;
    if (st->columns && st->mem.release)
        st->mem.release(st->mem.ctx, st->columns);
    st->columns = block;
    st->columns_cap = width;
    st->columns_used = 0; /* the old record is gone */
    return RAY_OK;
}

ray_status ray_check_drawing(const ray_state *st, const ray_fb *fb)
{
    const ray_status s = ray_need_map(st);
    if (s != RAY_OK)
        return s;
    if (!fb || !fb->pixels)
        return RAY_ERR_NO_FRAMEBUFFER;
    if (fb->width < 1 || fb->width > RAY_SCREEN_MAX || fb->height < 1 ||
        fb->height > RAY_SCREEN_MAX || fb->stride < (fb->width + 1) / 2)
        return RAY_ERR_FB_SIZE;
    return RAY_OK;
}

ray_status ray_render(ray_state *st, const ray_fb *fb,
                      const ray_sprite_src *src)
{
    const ray_status s = ray_check_drawing(st, fb);
    if (s != RAY_OK)
        return s;
    if (fb->width > st->columns_cap)
        return RAY_ERR_FB_SIZE;

    ray_view v;
    v.fb = fb;
    v.cols = ray_columns_view(st);
    v.pos_x = st->cam_x;
    v.pos_y = st->cam_y;
    ray_sincos_deg(st->cam_angle, &v.dir_y, &v.dir_x);
    float half_s, half_c;
    ray_sincos_deg(st->fov * 0.5f, &half_s, &half_c);
    float plane_len = half_s / half_c; /* tan(fov / 2), fov <= 170 */
    v.plane_x = -v.dir_y * plane_len;
    v.plane_y = v.dir_x * plane_len;
    v.half_h = (float)fb->height * 0.5f;

    ray_phase_cast(st, &v);
    st->columns_used = fb->width;
    ray_phase_floor(st, &v);
    ray_phase_walls(st, &v);
    if (src)
        ray_phase_sprites(st, &v, src);
    return RAY_OK;
}

ray_status ray_column_get(const ray_state *st, int col, float *dist, int *wall)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    if (col < 0 || col >= st->columns_used)
        return RAY_ERR_COLUMN;
    ray_columns c = ray_columns_view(st);
    if (dist)
        *dist = c.dist[col];
    if (wall)
        *wall = c.wall[col];
    return RAY_OK;
}

int ray_column_count(const ray_state *st)
{
    return st->open ? st->columns_used : 0;
}
