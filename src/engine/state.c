/* Engine lifecycle (init, open with defaults, close), status texts and the
 * small numeric helpers every other engine file uses. */
#include "internal.h"

#include <float.h>
#include <string.h>

_Static_assert(sizeof(ray_state) < 1024, "ray_state must stay under 1 KB");

/* The texts in status order (RAY_OK first), each ended by its NUL, and an
 * empty one after the last: one string, not a table of pointers (112
 * bytes on the firmware). */
static const char status_texts[] =
    "ok" "\0" /* RAY_OK */
    "raycaster not initialised" "\0" /* RAY_ERR_NOT_INITIALISED */
    "no map defined" "\0" /* RAY_ERR_NO_MAP */
    "not enough memory" "\0" /* RAY_ERR_NO_MEMORY */
    "number is not finite" "\0" /* RAY_ERR_NOT_FINITE */
    "map size outside 1..256" "\0" /* RAY_ERR_MAP_SIZE */
    "map array too small" "\0" /* RAY_ERR_MAP_TOO_SMALL */
    "map value outside 0..31" "\0" /* RAY_ERR_MAP_VALUE */
    "too few map rows" "\0" /* RAY_ERR_MAP_ROWS */
    "map row too short" "\0" /* RAY_ERR_MAP_ROW_SHORT */
    "invalid map character" "\0" /* RAY_ERR_MAP_CHAR */
    "cell x outside the map" "\0" /* RAY_ERR_CELL_X */
    "cell y outside the map" "\0" /* RAY_ERR_CELL_Y */
    "cell value outside 0..31" "\0" /* RAY_ERR_CELL_VALUE */
    "wall type outside 1..31" "\0" /* RAY_ERR_WALL_TYPE */
    "colour outside 0..15" "\0" /* RAY_ERR_COLOUR */
    "pattern outside 0..31" "\0" /* RAY_ERR_PATTERN */
    "door flag not 0 or 1" "\0" /* RAY_ERR_DOOR_FLAG */
    "definition field outside 0..3" "\0" /* RAY_ERR_DEFINE_FIELD */
    "cell is not a door" "\0" /* RAY_ERR_NOT_A_DOOR */
    "too many active doors" "\0" /* RAY_ERR_TOO_MANY_DOORS */
    "sprite id outside 0..31" "\0" /* RAY_ERR_SPRITE_ID */
    "sprite buffer outside 1..64" "\0" /* RAY_ERR_SPRITE_BUFFER */
    "sprite buffer not loaded" "\0" /* RAY_ERR_SPRITE_NOT_LOADED */
    "no framebuffer" "\0" /* RAY_ERR_NO_FRAMEBUFFER */
    "framebuffer size invalid" "\0" /* RAY_ERR_FB_SIZE */
    "minimap size outside 4..256" "\0" /* RAY_ERR_MINIMAP_SIZE */
    "column outside the last render" "\0" /* RAY_ERR_COLUMN */
    "";

const char *ray_status_text(ray_status status)
{
    const char *t = status_texts;
    for (unsigned i = 0; i < (unsigned)status && *t; i++)
        t += strlen(t) + 1;
    return *t && (unsigned)status < RAY_STATUS_COUNT ? t : "unknown status";
}

void ray_init(ray_state *st, const ray_alloc *mem)
{
    memset(st, 0, sizeof *st);
    if (mem)
        st->mem = *mem;
}

void ray_default_walls(ray_state *st)
{
    for (int t = 1; t <= RAY_WALL_TYPES; t++) {
        bool door = t >= 16;
        st->walls[t].fg = door ? 14 : 6;
        st->walls[t].bg = door ? 12 : 4;
        st->walls[t].pattern = (uint8_t)(t - 1);
        st->walls[t].door = door;
    }
}

/* Everything zero but the allocation hooks. */
static void wipe(ray_state *st)
{
    ray_alloc mem = st->mem;
    memset(st, 0, sizeof *st);
    st->mem = mem;
}

void ray_open_defaults(ray_state *st)
{
    wipe(st);
    st->open = true;
    st->fov = RAY_FOV_DEFAULT;
    st->floor_fg = st->floor_bg = 0; /* solid BLACK */
    st->ceil_fg = st->ceil_bg = 7;   /* solid CYAN */
    ray_default_walls(st);
}

void ray_shutdown(ray_state *st)
{
    if (st->cells && st->mem.release)
        st->mem.release(st->mem.ctx, st->cells);
    if (st->columns && st->mem.release)
        st->mem.release(st->mem.ctx, st->columns);
    wipe(st);
}

bool ray_is_open(const ray_state *st)
{
    return st->open;
}

uint8_t ray_dim_colour(uint8_t colour)
{
    return dim_colour(colour);
}

float ray_to_float(double v)
{
    if (v > FLT_MAX)
        return FLT_MAX;
    if (v < -FLT_MAX)
        return -FLT_MAX;
    return (float)v;
}

float ray_wrap_degrees(double deg)
{
    double d = fmod(deg, 360.0);
    if (d < 0)
        d += 360.0;
    float f = (float)d;
    /* a value just below 360 can round up to 360.0f */
    return f >= 360.0f ? 0.0f : f;
}

const ray_door_slot *ray_find_door(const ray_state *st, int x, int y)
{
    for (int i = 0; i < RAY_MAX_DOORS; i++) {
        const ray_door_slot *d = &st->doors[i];
        if (d->active && d->x == x && d->y == y)
            return d;
    }
    return NULL;
}

bool ray_cell_blocks(const ray_state *st, int x, int y)
{
    if (!cell_in_map(st, x, y))
        return true;
    int t = *map_at(st, x, y);
    if (t == 0)
        return false;
    if (!st->walls[t].door)
        return true;
    const ray_door_slot *d = ray_find_door(st, x, y);
    return !(d && d->offset >= 1.0f);
}
