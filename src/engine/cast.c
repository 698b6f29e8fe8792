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
 * hit point along the face lies in the open part [0, offset). Kept out of
 * the walk's loop: doors are rare. */
RAY_NOINLINE static bool passes_door(const ray_state *st, long cell,
                                     float wall_x)
{
    const int row = map_stride(st);
    const ray_door_slot *d =
        ray_find_door(st, (int)(cell % row) - 1, (int)(cell / row) - 1);
    if (!d || d->offset <= 0.0f)
        return false;
    return d->offset >= 1.0f || wall_x < d->offset;
}

/* The hit point's position along the face of the cell it hit, 0..1. */
static inline float face_fraction(float along, int cell_coord)
{
    float f = along - (float)cell_coord;
    return f < 0.0f ? 0.0f : f < 1.0f ? f : 0.99999994f;
}

void ray_dda(const ray_state *st, float rdx, float rdy, ray_hit *hit)
{
    const float px = st->cam_x, py = st->cam_y;
    const int mx = (int)px, my = (int)py; /* inside the map: trunc = floor */
    const float ddx = rdx == 0.0f ? 1e30f : fabsf(1.0f / rdx);
    const float ddy = rdy == 0.0f ? 1e30f : fabsf(1.0f / rdy);
    const int row = map_stride(st);
    const ptrdiff_t step_x = rdx < 0.0f ? -1 : 1;
    const ptrdiff_t step_y = rdy < 0.0f ? -row : row;
    float sdx = (rdx < 0.0f ? px - (float)mx : (float)mx + 1.0f - px) * ddx;
    float sdy = (rdy < 0.0f ? py - (float)my : (float)my + 1.0f - py) * ddy;
    const uint8_t *cell = map_at(st, mx, my);
    bool door = false;
    int side;
    float perp, wx;
    for (;;) {
        unsigned c;
        if (sdx < sdy) {
            sdx += ddx;
            cell += step_x;
            if (!(c = *cell))
                continue;
            side = 0;
        } else {
            sdy += ddy;
            cell += step_y;
            if (!(c = *cell))
                continue;
            side = 1;
        }
        long at = cell - st->cells;
        int cx = (int)(at % row) - 1, cy = (int)(at / row) - 1;
        perp = side == 0 ? sdx - ddx : sdy - ddy;
        wx = side == 0 ? face_fraction(py + perp * rdy, cy)
                       : face_fraction(px + perp * rdx, cx);
        if (c != RAY_CELL_OUTSIDE && st->walls[c].door) {
            door = true;
            if (passes_door(st, at, wx))
                continue;
        }
        hit->perp = perp;
        hit->wall_x = wx;
        hit->wall = cell_type((uint8_t)c);
        hit->side = side;
        hit->cell_x = cx;
        hit->cell_y = cy;
        hit->cell = at;
        hit->door = door;
        return;
    }
}

/* Not inlined: gcc -Os would copy it into both of its calls. */
RAY_NOINLINE static int clamp_cell(float v, int n)
{
    if (!(v >= 0.0f))
        return -1;
    if (v >= (float)n)
        return n;
    return (int)v;
}

ray_status ray_cast(ray_state *st, double angle_deg)
{
    const ray_status status = ray_need_map(st);
    if (status != RAY_OK)
        return status;
    if (!isfinite(angle_deg))
        return RAY_ERR_NOT_FINITE;
    if (!ray_camera_in_map(st)) {
        /* the camera is inside the boundary wall */
        st->cast = (ray_cast_result){0.0f, 1, 0,
                                     clamp_cell(st->cam_x, st->map_w),
                                     clamp_cell(st->cam_y, st->map_h)};
        return RAY_OK;
    }
    float s, c;
    ray_sincos_deg(ray_wrap_degrees(angle_deg), &s, &c);
    ray_hit hit;
    ray_dda(st, c, s, &hit);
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
