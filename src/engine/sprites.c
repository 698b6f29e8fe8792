/* Raycaster sprite slots (RAY SPRITE, REMOVE, CLEAR and their queries). */
#include "internal.h"


ray_status ray_sprite_set(ray_state *st, int id, int buffer, double x,
                          double y, const ray_sprite_src *src)
{
    if (id < 0 || id >= RAY_MAX_SPRITES)
        return RAY_ERR_SPRITE_ID;
    if (buffer < 1 || buffer > RAY_MAX_BUFFERS)
        return RAY_ERR_SPRITE_BUFFER;
    ray_image img;
    if (!src || !src->get || !src->get(src->ctx, buffer, &img))
        return RAY_ERR_SPRITE_NOT_LOADED;
    if (!isfinite(x) || !isfinite(y))
        return RAY_ERR_NOT_FINITE;
    if (!st->open)
        ray_open_defaults(st);
    st->sprites[id] = (ray_sprite_slot){ray_to_float(x), ray_to_float(y), 1,
                                        (uint8_t)buffer};
    return RAY_OK;
}

static ray_status check_id(const ray_state *st, int id)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    if (id < 0 || id >= RAY_MAX_SPRITES)
        return RAY_ERR_SPRITE_ID;
    return RAY_OK;
}

ray_status ray_sprite_remove(ray_state *st, int id)
{
    ray_status s = check_id(st, id);
    if (s == RAY_OK)
        st->sprites[id].active = 0;
    return s;
}

ray_status ray_sprite_clear(ray_state *st)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    for (int i = 0; i < RAY_MAX_SPRITES; i++)
        st->sprites[i].active = 0;
    return RAY_OK;
}

ray_status ray_sprite_count(const ray_state *st, int *count)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    int n = 0;
    for (int i = 0; i < RAY_MAX_SPRITES; i++)
        n += st->sprites[i].active;
    if (count)
        *count = n;
    return RAY_OK;
}

ray_status ray_sprite_get(const ray_state *st, int id, float *x, float *y,
                          bool *active)
{
    ray_status s = check_id(st, id);
    if (s != RAY_OK)
        return s;
    const ray_sprite_slot *sp = &st->sprites[id];
    if (x)
        *x = sp->x;
    if (y)
        *y = sp->y;
    if (active)
        *active = sp->active;
    return RAY_OK;
}
