/* Engine-private helpers shared by the src/engine files: map addressing,
 * numeric guards, the per-column record and the render phases. Nothing here
 * is part of the public contract. */
#ifndef RAYMITE_ENGINE_INTERNAL_H
#define RAYMITE_ENGINE_INTERNAL_H

#include "raymite/ray.h"

#include <math.h>
#include <stdint.h>

/* The wide paths (64-bit words, more code for fewer instructions) are for
 * 64-bit hosts; the firmware's 32-bit CPU takes the narrow ones, which are
 * smaller. Both draw the same pixels: RAY_FORCE_NARROW builds the narrow
 * paths on a host so that the tests hold them to that (raymite_engine_narrow,
 * the engine-narrow/ tests and bench_golden_narrow_*). */
#if UINTPTR_MAX > 0xFFFFFFFFu && !defined(RAY_FORCE_NARROW)
#define RAY_WIDE_HOST 1
#else
#define RAY_WIDE_HOST 0
#endif

/* Border marker around the stored map: the DDA stops on it without a bounds
 * check, and it renders and collides as wall type 1. */
#define RAY_CELL_OUTSIDE 32

/* Smallest perpendicular distance used for projection, so a camera standing
 * on a wall face gives a finite (screen-filling) wall. */
#define RAY_MIN_DIST 1e-4f

/* Keeps a hot loop in a function of its own (so its registers are not
 * shared with its caller's) and visible to profilers. */
#if defined(__GNUC__)
#define RAY_NOINLINE __attribute__((noinline))
#else
#define RAY_NOINLINE
#endif

/* ---- map addressing --------------------------------------------------- */
static inline int map_stride(const ray_state *st)
{
    return st->map_w + 2;
}

/* Stored byte of cell (x, y); x in -1..w, y in -1..h (the border). */
static inline uint8_t *map_at(const ray_state *st, int x, int y)
{
    return st->cells + (long)(y + 1) * map_stride(st) + (x + 1);
}

static inline bool cell_in_map(const ray_state *st, int x, int y)
{
    return x >= 0 && y >= 0 && x < st->map_w && y < st->map_h;
}

/* ---- numbers ------------------------------------------------------------ */
/* Finite double -> float, saturating instead of overflowing (an out-of-range
 * conversion is undefined behaviour in C). */
float ray_to_float(double v);

/* floorf(v) as an int when it lies in [lo, hi], else lo - 1 (never UB). */
static inline int floor_in(float v, int lo, int hi)
{
    float f = floorf(v);
    if (!(f >= (float)lo && f <= (float)hi))
        return lo - 1;
    return (int)f;
}

/* Degrees folded into [0, 360) for any finite input. */
float ray_wrap_degrees(double deg);

/* sin and cos of an angle in degrees, bit-identical on every platform
 * (no libm), exact at multiples of 90. */
void ray_sincos_deg(float deg, float *s, float *c);

/* ---- state helpers -------------------------------------------------------- */
/* Opens a fresh state with the manual's defaults (keeps the allocation
 * hooks; allocates nothing). */
void ray_open_defaults(ray_state *st);
void ray_default_walls(ray_state *st);

/* Y-side dimming: the RGB121 green field (bits 2..1) minus one, saturating;
 * red and blue kept. */
static inline uint8_t dim_colour(uint8_t c)
{
    unsigned green = (c >> 1) & 3u;
    return (uint8_t)((c & 9u) | (green ? green - 1 : 0) << 1);
}

/* Wall type of a stored cell value (the border reads as type 1). */
static inline int cell_type(uint8_t v)
{
    return v == RAY_CELL_OUTSIDE ? 1 : v;
}

/* RAY_OK when the state is open and has a map, else
 * RAY_ERR_NOT_INITIALISED or RAY_ERR_NO_MAP. */
ray_status ray_need_map(const ray_state *st);

/* ray_need_map, then RAY_ERR_CELL_X / RAY_ERR_CELL_Y when (x, y) is not a
 * cell of the map. */
ray_status ray_check_cell(const ray_state *st, int x, int y);

/* The active door slot of cell (x, y), or NULL. */
const ray_door_slot *ray_find_door(const ray_state *st, int x, int y);

/* Whether a stored cell blocks movement: walls, closed or partly open
 * doors, and everything outside the map. */
bool ray_cell_blocks(const ray_state *st, int x, int y);

/* ---- casting ------------------------------------------------------------------ */
typedef struct ray_hit {
    float perp;    /* distance in units of the ray vector's length */
    float wall_x;  /* fractional hit position along the face, 0..1 */
    int wall;      /* 1..31 */
    int side;      /* 0 = X-side, 1 = Y-side */
    int cell_x, cell_y;
    long cell;     /* index of the hit cell in the stored (bordered) grid */
    bool door;     /* a door cell was met on the way or hit */
} ray_hit;

/* Walks the grid from the camera along (rdx, rdy) (need not be unit
 * length) to the first solid cell, passing through open door portions.
 * Bounded by the map size. The camera must be inside the map. */
void ray_dda(const ray_state *st, float rdx, float rdy, ray_hit *hit);

/* Whether the camera stands on a cell of the map (casting starts there). */
bool ray_camera_in_map(const ray_state *st);

/* ---- per-column record ------------------------------------------------------ */
/* The reserved block: RAY_FRAME_SCRATCH bytes of per-frame tables, then
 * RAY_COLUMN_BYTES a column as separate arrays: dist[cap] floats, then the
 * int16 arrays, then the bytes. */
typedef struct ray_columns {
    void *scratch;    /* RAY_FRAME_SCRATCH bytes, 8-aligned: per-frame tables */
    float *dist;      /* perpendicular distance (RAY(DIST)) */
    int16_t *top;     /* first wall row; the wall spans [top, H - top) */
    int16_t *stack_x; /* floor phase scratch: span starts */
    int16_t *stack_h; /* floor phase scratch: span heights */
    uint8_t *wall;    /* wall type (RAY(WALL)) */
    uint8_t *tex;     /* texel column 0..7 | side << 3 */
} ray_columns;

ray_columns ray_columns_view(const ray_state *st);

/* Everything a render phase needs, computed once per frame. */
typedef struct ray_view {
    const ray_fb *fb;
    ray_columns cols;
    float pos_x, pos_y;
    float dir_x, dir_y;     /* unit heading */
    float plane_x, plane_y; /* camera plane, length tan(fov / 2) */
    float half_h;           /* fb->height / 2 */
} ray_view;

/* The checks RAY RENDER and RAY MINIMAP share, in their order: an open
 * state, a map, a framebuffer, and its size (1..RAY_SCREEN_MAX each way,
 * a stride holding a row). RAY_OK or the first that fails. */
ray_status ray_check_drawing(const ray_state *st, const ray_fb *fb);

/* The four phases of ray_render, one file each so profiles show them. */
void ray_phase_cast(const ray_state *st, const ray_view *v);
void ray_phase_floor(const ray_state *st, const ray_view *v);
void ray_phase_walls(const ray_state *st, const ray_view *v);
void ray_phase_sprites(const ray_state *st, const ray_view *v,
                       const ray_sprite_src *src);

/* ---- pixels ----------------------------------------------------------------------- */
/* The engine's nibble access: even x in the low nibble. */
static inline void put_px(const ray_fb *fb, int x, int y, uint8_t c)
{
    uint8_t *p = fb->pixels + (long)y * fb->stride + (x >> 1);
    if (x & 1)
        *p = (uint8_t)((*p & 0x0F) | (c << 4));
    else
        *p = (uint8_t)((*p & 0xF0) | c);
}

static inline uint8_t image_px_at(const uint8_t *pixels, long i)
{
    return (uint8_t)((pixels[i >> 1] >> ((i & 1) << 2)) & 15);
}

static inline uint8_t image_px(const ray_image *img, long i)
{
    return image_px_at(img->pixels, i);
}

static inline int pattern_bit(int pattern, int u, int v)
{
    return (ray_patterns[pattern][v & 7] >> (7 - (u & 7))) & 1;
}

#endif
