/* The world grid (RAY MAP, RAY CELL) and the appearance tables (RAY COLOUR,
 * RAY DEFINE). Every call validates everything before it changes anything. */
#include "internal.h"

#include <string.h>

/* Not inlined: its five callers would each copy the record in place. */
RAY_NOINLINE static void set_err(ray_map_error *err, ray_map_error value)
{
    if (err)
        *err = value;
}

/* Allocates the bordered grid and fills the border; cells stay zero. */
static uint8_t *new_grid(ray_state *st, int w, int h)
{
    if (!st->mem.alloc)
        return NULL;
    size_t stride = (size_t)w + 2, bytes = stride * ((size_t)h + 2);
    uint8_t *g = st->mem.alloc(st->mem.ctx, bytes);
    if (!g)
        return NULL;
    memset(g, RAY_CELL_OUTSIDE, bytes);
    for (int y = 0; y < h; y++)
        memset(g + (y + 1) * stride + 1, 0, (size_t)w);
    return g;
}

/* Installs a filled grid: opens the state if needed, replaces the map,
 * resets the wall definitions and releases the doors. */
static void install(ray_state *st, uint8_t *grid, int w, int h)
{
    if (!st->open)
        ray_open_defaults(st);
    if (st->cells && st->mem.release)
        st->mem.release(st->mem.ctx, st->cells);
    st->cells = grid;
    st->map_w = w;
    st->map_h = h;
    ray_default_walls(st);
    memset(st->doors, 0, sizeof st->doors);
}

static bool size_ok(int w, int h)
{
    return w >= 1 && w <= RAY_MAP_MAX && h >= 1 && h <= RAY_MAP_MAX;
}

ray_status ray_map_cells(ray_state *st, int w, int h, const int64_t *cells,
                         long count, ray_map_error *err)
{
    if (!size_ok(w, h))
        return RAY_ERR_MAP_SIZE;
    long need = (long)w * h;
    if (!cells || count < need) {
        set_err(err, (ray_map_error){.need = need});
        return RAY_ERR_MAP_TOO_SMALL;
    }
    /* [compat] the firmware clamps values >= 32 to 32 and then reads past
     * its 32-entry wall table; any value outside 0..31 is an error here. */
    for (long i = 0; i < need; i++) {
        if (cells[i] < 0 || cells[i] > RAY_WALL_TYPES) {
            long v = cells[i] > 2147483647 ? 2147483647
                     : cells[i] < -2147483647 ? -2147483647
                                              : (long)cells[i];
            set_err(err, (ray_map_error){.index = i, .value = v});
            return RAY_ERR_MAP_VALUE;
        }
    }
    uint8_t *grid = new_grid(st, w, h);
    if (!grid)
        return RAY_ERR_NO_MEMORY;
    size_t stride = (size_t)w + 2;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            grid[(y + 1) * stride + x + 1] = (uint8_t)cells[(long)y * w + x];
    install(st, grid, w, h);
    return RAY_OK;
}

int ray_map_char_value(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'V')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'v')
        return c - 'a' + 10;
    return -1;
}

ray_status ray_map_rows(ray_state *st, int w, int h, int rows,
                        ray_row_fn get_row, void *ctx, ray_map_error *err)
{
    if (!size_ok(w, h))
        return RAY_ERR_MAP_SIZE;
    if (!get_row || rows < h) {
        set_err(err, (ray_map_error){.need = h});
        return RAY_ERR_MAP_ROWS;
    }
    /* [compat] the firmware reads W-Z as 32-35 and clamps them to 31. */
    for (int y = 0; y < h; y++) {
        const char *chars = NULL;
        int len = get_row(ctx, y, &chars);
        if (len < w || !chars) {
            set_err(err, (ray_map_error){.row = y, .need = w});
            return RAY_ERR_MAP_ROW_SHORT;
        }
        for (int x = 0; x < w; x++) {
            if (ray_map_char_value(chars[x]) < 0) {
                set_err(err,
                        (ray_map_error){.row = y, .col = x, .ch = chars[x]});
                return RAY_ERR_MAP_CHAR;
            }
        }
    }
    uint8_t *grid = new_grid(st, w, h);
    if (!grid)
        return RAY_ERR_NO_MEMORY;
    size_t stride = (size_t)w + 2;
    for (int y = 0; y < h; y++) {
        const char *chars = NULL;
        get_row(ctx, y, &chars);
        for (int x = 0; x < w; x++)
            grid[(y + 1) * stride + x + 1] = (uint8_t)ray_map_char_value(chars[x]);
    }
    install(st, grid, w, h);
    return RAY_OK;
}

ray_status ray_need_map(const ray_state *st)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    if (!st->cells)
        return RAY_ERR_NO_MAP;
    return RAY_OK;
}

ray_status ray_check_cell(const ray_state *st, int x, int y)
{
    ray_status s = ray_need_map(st);
    if (s != RAY_OK)
        return s;
    if (x < 0 || x >= st->map_w)
        return RAY_ERR_CELL_X;
    if (y < 0 || y >= st->map_h)
        return RAY_ERR_CELL_Y;
    return RAY_OK;
}

ray_status ray_cell_set(ray_state *st, int x, int y, int value)
{
    ray_status s = ray_check_cell(st, x, y);
    if (s != RAY_OK)
        return s;
    if (value < 0 || value > RAY_WALL_TYPES)
        return RAY_ERR_CELL_VALUE;
    *map_at(st, x, y) = (uint8_t)value;
    return RAY_OK;
}

ray_status ray_cell_get(const ray_state *st, int x, int y, int *value)
{
    ray_status s = ray_check_cell(st, x, y);
    if (s == RAY_OK && value)
        *value = *map_at(st, x, y);
    return s;
}

ray_status ray_map_size(const ray_state *st, int *w, int *h)
{
    ray_status s = ray_need_map(st);
    if (s == RAY_OK) {
        if (w)
            *w = st->map_w;
        if (h)
            *h = st->map_h;
    }
    return s;
}

static bool colour_ok(int c)
{
    return c >= 0 && c < RAY_COLOURS;
}

static bool pattern_ok(int p)
{
    return p >= 0 && p < RAY_PATTERNS;
}

ray_status ray_colour(ray_state *st, int floor_fg, int ceil_fg)
{
    /* solid = pattern 0, all bits foreground */
    return ray_colour_pattern(st, floor_fg, ceil_fg, floor_fg, ceil_fg, 0, 0);
}

ray_status ray_colour_pattern(ray_state *st, int floor_fg, int ceil_fg,
                              int floor_bg, int ceil_bg, int floor_pat,
                              int ceil_pat)
{
    if (!colour_ok(floor_fg) || !colour_ok(ceil_fg) || !colour_ok(floor_bg) ||
        !colour_ok(ceil_bg))
        return RAY_ERR_COLOUR;
    if (!pattern_ok(floor_pat) || !pattern_ok(ceil_pat))
        return RAY_ERR_PATTERN;
    if (!st->open)
        ray_open_defaults(st);
    st->floor_fg = (uint8_t)floor_fg;
    st->floor_bg = (uint8_t)floor_bg;
    st->floor_pat = (uint8_t)floor_pat;
    st->ceil_fg = (uint8_t)ceil_fg;
    st->ceil_bg = (uint8_t)ceil_bg;
    st->ceil_pat = (uint8_t)ceil_pat;
    return RAY_OK;
}

ray_status ray_define(ray_state *st, int type, int fg, int bg, int pattern,
                      int door)
{
    if (type < 1 || type > RAY_WALL_TYPES)
        return RAY_ERR_WALL_TYPE;
    if (!colour_ok(fg) || !colour_ok(bg))
        return RAY_ERR_COLOUR;
    if (!pattern_ok(pattern))
        return RAY_ERR_PATTERN;
    if (door != 0 && door != 1)
        return RAY_ERR_DOOR_FLAG;
    if (!st->open)
        ray_open_defaults(st);
    st->walls[type] = (ray_wall_def){(uint8_t)fg, (uint8_t)bg,
                                     (uint8_t)pattern, (uint8_t)door};
    return RAY_OK;
}

ray_status ray_define_get(const ray_state *st, int type, int field,
                          int *value)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    if (type < 1 || type > RAY_WALL_TYPES)
        return RAY_ERR_WALL_TYPE;
    if (field < 0 || field > 3)
        return RAY_ERR_DEFINE_FIELD;
    const ray_wall_def *d = &st->walls[type];
    const uint8_t fields[4] = {d->fg, d->bg, d->pattern, d->door};
    if (value)
        *value = fields[field];
    return RAY_OK;
}
