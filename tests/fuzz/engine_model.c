/* The engine fuzzer's model (engine_model.h): state transitions and the
 * independent collision-box test. */
#include "engine_model.h"

#include <float.h>
#include <math.h>
#include <string.h>

void model_close(model *m)
{
    memset(m, 0, sizeof *m);
}

static void default_walls(model *m)
{
    /* ray.h, RAY MAP: 1-15 fg 6 / bg 4 / pattern t-1, 16-31 fg 14 / bg 12
     * / pattern t-1 / door */
    for (int t = 1; t <= RAY_WALL_TYPES; t++) {
        bool door = t >= 16;
        m->walls[t] = (ray_wall_def){(uint8_t)(door ? 14 : 6),
                                     (uint8_t)(door ? 12 : 4),
                                     (uint8_t)(t - 1), (uint8_t)door};
    }
}

void model_open_defaults(model *m)
{
    model_close(m);
    m->open = true;
    m->fov = RAY_FOV_DEFAULT;
    default_walls(m);
}

void model_install_map(model *m, int w, int h)
{
    if (!m->open)
        model_open_defaults(m);
    m->has_map = true;
    m->w = w;
    m->h = h;
    default_walls(m);
    memset(m->doors, 0, sizeof m->doors);
}

bool model_colour_ok(long c)
{
    return c >= 0 && c < RAY_COLOURS;
}

bool model_pattern_ok(long p)
{
    return p >= 0 && p < RAY_PATTERNS;
}

int model_cell(const model *m, int x, int y)
{
    return m->cells[y * m->w + x];
}

int model_door_slot(const model *m, int x, int y)
{
    for (int i = 0; i < RAY_MAX_DOORS; i++)
        if (m->doors[i].active && m->doors[i].x == x && m->doors[i].y == y)
            return i;
    return -1;
}

bool model_blocks(const model *m, int x, int y)
{
    if (x < 0 || y < 0 || x >= m->w || y >= m->h)
        return true;
    int t = model_cell(m, x, y);
    if (t == 0)
        return false;
    if (!m->walls[t].door)
        return true;
    int d = model_door_slot(m, x, y);
    return !(d >= 0 && m->doors[d].offset >= 1.0f);
}

bool model_box_hits(const model *m, double x, double y)
{
    double x0 = x - RAY_BOX_HALF, x1 = x + RAY_BOX_HALF;
    double y0 = y - RAY_BOX_HALF, y1 = y + RAY_BOX_HALF;
    /* poking out of the map overlaps the solid outside */
    if (!(x0 >= 0 && y0 >= 0 && x1 <= m->w && y1 <= m->h))
        return true;
    /* cell c overlaps the open interval (x0, x1) when c < x1 and c + 1 > x0 */
    for (int cy = (int)floor(y0); cy < y1; cy++)
        for (int cx = (int)floor(x0); cx < x1; cx++)
            if (cx + 1 > x0 && cy + 1 > y0 && model_blocks(m, cx, cy))
                return true;
    return false;
}

bool model_camera_in_map(const model *m)
{
    return m->cam_x >= 0 && m->cam_y >= 0 && m->cam_x < (float)m->w &&
           m->cam_y < (float)m->h;
}

ray_status model_need_open(const model *m)
{
    return m->open ? RAY_OK : RAY_ERR_NOT_INITIALISED;
}

ray_status model_need_map(const model *m)
{
    if (!m->open)
        return RAY_ERR_NOT_INITIALISED;
    return m->has_map ? RAY_OK : RAY_ERR_NO_MAP;
}

ray_status model_check_cell(const model *m, long x, long y)
{
    ray_status s = model_need_map(m);
    if (s != RAY_OK)
        return s;
    if (x < 0 || x >= m->w)
        return RAY_ERR_CELL_X;
    if (y < 0 || y >= m->h)
        return RAY_ERR_CELL_Y;
    return RAY_OK;
}

float model_to_float(double v)
{
    if (v > FLT_MAX)
        return FLT_MAX;
    if (v < -FLT_MAX)
        return -FLT_MAX;
    return (float)v;
}

double model_wrap_degrees(double deg)
{
    double d = fmod(deg, 360.0);
    return d < 0 ? d + 360.0 : d;
}
