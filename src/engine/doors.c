/* Sliding door slots (RAY DOOR, DOOR CLOSE, DOOR CLEAR, RAY(DOOR x, y)). */
#include "internal.h"

#include <string.h>

ray_status ray_door_set(ray_state *st, int x, int y, double offset)
{
    ray_status s = ray_check_cell(st, x, y);
    if (s != RAY_OK)
        return s;
    if (!isfinite(offset))
        return RAY_ERR_NOT_FINITE;
    if (!st->walls[*map_at(st, x, y)].door)
        return RAY_ERR_NOT_A_DOOR;
    float off = offset < 0.0 ? 0.0f : offset > 1.0 ? 1.0f : (float)offset;
    ray_door_slot *slot = (ray_door_slot *)ray_find_door(st, x, y);
    for (int i = 0; !slot && i < RAY_MAX_DOORS; i++)
        if (!st->doors[i].active)
            slot = &st->doors[i];
    if (!slot)
        return RAY_ERR_TOO_MANY_DOORS;
    *slot = (ray_door_slot){1, (uint8_t)x, (uint8_t)y, off};
    return RAY_OK;
}

ray_status ray_door_close(ray_state *st, int x, int y)
{
    ray_status s = ray_check_cell(st, x, y);
    if (s != RAY_OK)
        return s;
    if (!st->walls[*map_at(st, x, y)].door)
        return RAY_ERR_NOT_A_DOOR;
    ray_door_slot *slot = (ray_door_slot *)ray_find_door(st, x, y);
    if (slot)
        memset(slot, 0, sizeof *slot);
    return RAY_OK;
}

ray_status ray_door_clear(ray_state *st)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    memset(st->doors, 0, sizeof st->doors);
    return RAY_OK;
}

ray_status ray_door_get(const ray_state *st, int x, int y, float *offset)
{
    ray_status s = ray_check_cell(st, x, y);
    if (s != RAY_OK)
        return s;
    const ray_door_slot *slot = ray_find_door(st, x, y);
    if (offset)
        *offset = slot ? slot->offset : -1.0f;
    return RAY_OK;
}
