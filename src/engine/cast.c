/* The DDA grid walk shared by RAY CAST and the renderer, and RAY CAST itself.
 * The stored map has a solid border, so the walk needs no bounds checks and
 * ends within (w + 2) + (h + 2) steps. */
#include "internal.h"

bool ray_camera_in_map(const ray_state *st)
{
    return st->cam_x >= 0.0f && st->cam_y >= 0.0f &&
           st->cam_x < (float)st->map_w && st->cam_y < (float)st->map_h;
}

/* A door cell lets the ray through when its slot is fully open, or when the
 * hit point along the face lies in the open part [0, offset). */
static bool passes_door(const ray_state *st, int x, int y, float wall_x)
{
    const ray_door_slot *d = ray_find_door(st, x, y);
    if (!d || d->offset <= 0.0f)
        return false;
    return d->offset >= 1.0f || wall_x < d->offset;
}

void ray_dda(const ray_state *st, float rdx, float rdy, ray_hit *hit)
{
    const float px = st->cam_x, py = st->cam_y;
    int mx = (int)px, my = (int)py; /* inside the map: truncation = floor */
    const float ddx = rdx == 0.0f ? 1e30f : fabsf(1.0f / rdx);
    const float ddy = rdy == 0.0f ? 1e30f : fabsf(1.0f / rdy);
    const int row = map_stride(st);
    int sx, sy, side = 0;
    float sdx, sdy;
    if (rdx < 0.0f) {
        sx = -1;
        sdx = (px - (float)mx) * ddx;
    } else {
        sx = 1;
        sdx = ((float)mx + 1.0f - px) * ddx;
    }
    if (rdy < 0.0f) {
        sy = -1;
        sdy = (py - (float)my) * ddy;
    } else {
        sy = 1;
        sdy = ((float)my + 1.0f - py) * ddy;
    }
    const uint8_t *cell = map_at(st, mx, my);
    for (;;) {
        if (sdx < sdy) {
            sdx += ddx;
            mx += sx;
            cell += sx;
            side = 0;
        } else {
            sdy += ddy;
            my += sy;
            cell += sy * row;
            side = 1;
        }
        uint8_t c = *cell;
        if (!c)
            continue;
        float perp = side == 0 ? sdx - ddx : sdy - ddy;
        float wx = side == 0 ? py + perp * rdy : px + perp * rdx;
        wx -= floorf(wx);
        if (c != RAY_CELL_OUTSIDE && st->walls[c].door &&
            passes_door(st, mx, my, wx))
            continue;
        hit->perp = perp;
        hit->wall_x = wx;
        hit->wall = cell_type(c);
        hit->side = side;
        hit->cell_x = mx;
        hit->cell_y = my;
        return;
    }
}

static int clamp_cell(float v, int n)
{
    if (!(v >= 0.0f))
        return -1;
    if (v >= (float)n)
        return n;
    return (int)v;
}

ray_status ray_cast(ray_state *st, double angle_deg)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    if (!st->cells)
        return RAY_ERR_NO_MAP;
    if (!isfinite(angle_deg))
        return RAY_ERR_NOT_FINITE;
    if (!ray_camera_in_map(st)) {
        /* the camera is inside the boundary wall */
        st->cast = (ray_cast_result){0.0f, 1, 0,
                                     clamp_cell(st->cam_x, st->map_w),
                                     clamp_cell(st->cam_y, st->map_h)};
        return RAY_OK;
    }
    float a = ray_wrap_degrees(angle_deg) * (3.14159265358979f / 180.0f);
    ray_hit hit;
    ray_dda(st, cosf(a), sinf(a), &hit);
    /* the direction is a unit vector, so the DDA's distance is Euclidean */
    st->cast = (ray_cast_result){hit.perp, hit.wall, hit.side, hit.cell_x,
                                 hit.cell_y};
    return RAY_OK;
}

ray_status ray_cast_get(const ray_state *st, ray_cast_result *out)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    if (out)
        *out = st->cast;
    return RAY_OK;
}
