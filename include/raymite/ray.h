/* raymite engine: the public contract of the RAY raycaster.
 * Pure C11, no I/O, no globals, no allocation while rendering. The caller
 * owns a ray_state, supplies memory through allocation hooks, and hands in
 * the framebuffer and the sprite images for each call that needs them. */
#ifndef RAYMITE_RAY_H
#define RAYMITE_RAY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- limits (all from the PicoMite Raycaster manual) ------------------- */
#define RAY_MAP_MAX 256        /* map width and height: 1..256 cells */
#define RAY_WALL_TYPES 31      /* wall types 1..31; 0 is empty */
#define RAY_COLOURS 16         /* RGB121 palette indexes 0..15 */
#define RAY_PATTERNS 32        /* fill patterns 0..31 */
#define RAY_MAX_SPRITES 32     /* raycaster sprite slots 0..31 */
#define RAY_MAX_BUFFERS 64     /* sprite buffers 1..64 */
#define RAY_MAX_DOORS 8        /* simultaneously active door slots */
#define RAY_FOV_MIN 10.0f      /* degrees; smaller requests are clamped */
#define RAY_FOV_MAX 170.0f     /* degrees; larger requests are clamped */
#define RAY_FOV_DEFAULT 60.0f
#define RAY_BOX_HALF 0.25f     /* collision box half-width, cells */
#define RAY_MOVE_STEP 0.25f    /* longest single collision-checked step */
#define RAY_MINIMAP_MIN 4      /* minimap size in pixels */
#define RAY_MINIMAP_MAX 256
#define RAY_SCREEN_MAX 4096    /* largest framebuffer width or height */

/* Bytes of caller memory per screen column reserved by ray_reserve_columns
 * (3,840 bytes at 320 columns), plus RAY_FRAME_SCRATCH bytes once for the
 * floor's per-frame colour tables. */
#define RAY_COLUMN_BYTES 12
#define RAY_FRAME_SCRATCH 2048

/* ---- status codes ------------------------------------------------------ */
typedef enum ray_status {
    RAY_OK = 0,
    RAY_ERR_NOT_INITIALISED, /* no state: nothing opened it since RAY CLOSE */
    RAY_ERR_NO_MAP,          /* the operation needs RAY MAP first */
    RAY_ERR_NO_MEMORY,       /* the allocation hook returned NULL */
    RAY_ERR_NOT_FINITE,      /* a NaN or infinite coordinate/angle/speed/offset */
    RAY_ERR_MAP_SIZE,        /* width or height outside 1..256 */
    RAY_ERR_MAP_TOO_SMALL,   /* fewer cells than w*h (err->need = w*h) */
    RAY_ERR_MAP_VALUE,       /* a cell outside 0..31 (err->index) */
    RAY_ERR_MAP_ROWS,        /* fewer string rows than h (err->need = h) */
    RAY_ERR_MAP_ROW_SHORT,   /* a row shorter than w (err->row, err->need) */
    RAY_ERR_MAP_CHAR,        /* a row character not 0-9 A-V a-v (err->row/col/ch) */
    RAY_ERR_CELL_X,          /* cell x outside 0..w-1 */
    RAY_ERR_CELL_Y,          /* cell y outside 0..h-1 */
    RAY_ERR_CELL_VALUE,      /* RAY CELL value outside 0..31 */
    RAY_ERR_WALL_TYPE,       /* wall type outside 1..31 */
    RAY_ERR_COLOUR,          /* colour outside 0..15 */
    RAY_ERR_PATTERN,         /* pattern outside 0..31 */
    RAY_ERR_DOOR_FLAG,       /* door flag not 0 or 1 */
    RAY_ERR_DEFINE_FIELD,    /* RAY(DEFINE t, p) field outside 0..3 */
    RAY_ERR_NOT_A_DOOR,      /* the cell's wall type has no door flag */
    RAY_ERR_TOO_MANY_DOORS,  /* all 8 door slots are in use */
    RAY_ERR_SPRITE_ID,       /* sprite slot outside 0..31 */
    RAY_ERR_SPRITE_BUFFER,   /* sprite buffer outside 1..64 */
    RAY_ERR_SPRITE_NOT_LOADED, /* the sprite buffer holds no image */
    RAY_ERR_NO_FRAMEBUFFER,  /* framebuffer pointer is NULL */
    RAY_ERR_FB_SIZE,         /* framebuffer size/stride invalid or too wide
                                for the reserved columns */
    RAY_ERR_MINIMAP_SIZE,    /* minimap size outside 4..256 */
    RAY_ERR_COLUMN,          /* RAY(DIST/WALL col) outside the last render */
    RAY_STATUS_COUNT
} ray_status;

/* A short English description of a status ("no map defined"). Never NULL. */
const char *ray_status_text(ray_status status);

/* ---- memory ------------------------------------------------------------ */
/* The engine's only source of memory. alloc returns NULL on failure (the
 * engine then reports RAY_ERR_NO_MEMORY and leaves its state unchanged); an
 * alloc that never returns (the firmware's GetMemory raising an error) is
 * also safe, because the engine allocates before it changes any state.
 * release(ctx, NULL) is never called. */
typedef struct ray_alloc {
    void *(*alloc)(void *ctx, size_t bytes);
    void (*release)(void *ctx, void *block);
    void *ctx;
} ray_alloc;

/* ---- framebuffer view ---------------------------------------------------- */
/* 4 bits a pixel (RGB121 palette index), two pixels a byte, even x in the
 * low nibble, rows `stride` bytes apart. Pixels at x >= width (the spare
 * nibble of an odd-width row) are never written. The engine writes only
 * inside width x height. */
typedef struct ray_fb {
    uint8_t *pixels;
    int width, height; /* 1..RAY_SCREEN_MAX */
    int stride;        /* bytes per row, >= (width + 1) / 2 */
} ray_fb;

/* ---- sprite images ------------------------------------------------------- */
/* A sprite buffer as the firmware stores it: pixel i = y * w + x is nibble i
 * of `pixels` (even i in the low nibble), packed continuously with no
 * padding at row ends, so an odd-width image continues mid-byte. */
typedef struct ray_image {
    int w, h; /* >= 1 */
    const uint8_t *pixels;
} ray_image;

/* How the engine reads sprite buffers: get(ctx, n, &img) returns true and
 * fills img when buffer n (1..64) holds an image, false when it is empty.
 * Pixels equal to `transparent` (0..15) are not drawn. */
typedef struct ray_sprite_src {
    bool (*get)(void *ctx, int buffer, ray_image *img);
    void *ctx;
    int transparent;
} ray_sprite_src;

/* ---- state --------------------------------------------------------------- */
/* Everything below is private to the engine; read it through the query
 * functions. sizeof(ray_state) is under 1 KB. */
typedef struct ray_wall_def {
    uint8_t fg, bg, pattern, door;
} ray_wall_def;

typedef struct ray_door_slot {
    uint8_t active, x, y;
    float offset; /* 0..1 */
} ray_door_slot;

typedef struct ray_sprite_slot {
    float x, y;
    uint8_t active, buffer;
} ray_sprite_slot;

typedef struct ray_cast_result {
    float dist;   /* distance along the ray (straight line) to the hit */
    int wall;     /* wall type hit, 1..31 (1 when the ray left the map) */
    int side;     /* 0 = X-side (crossed a vertical grid line), 1 = Y-side */
    int cell_x;   /* the cell hit; -1 or w (h) when the ray left the map */
    int cell_y;
} ray_cast_result;

typedef struct ray_state {
    ray_alloc mem;
    bool open;
    /* map: (w + 2) x (h + 2) bytes with a border of RAY_CELL_OUTSIDE */
    uint8_t *cells;
    int map_w, map_h;
    float cam_x, cam_y, cam_angle, fov;
    uint8_t floor_fg, floor_bg, floor_pat, ceil_fg, ceil_bg, ceil_pat;
    ray_wall_def walls[RAY_WALL_TYPES + 1]; /* [0] unused */
    ray_door_slot doors[RAY_MAX_DOORS];
    ray_sprite_slot sprites[RAY_MAX_SPRITES];
    ray_cast_result cast;
    /* per-column memory (RAY_COLUMN_BYTES a column) */
    uint8_t *columns;
    int columns_cap;  /* columns reserved */
    int columns_used; /* width of the last render, 0 before any */
} ray_state;

/* ---- lifecycle ------------------------------------------------------------ */
/* Prepares `st` in the closed state, remembering the allocation hooks
 * (copied). Allocates nothing. */
void ray_init(ray_state *st, const ray_alloc *mem);

/* RAY CLOSE: frees the map and column memory and returns to the closed
 * state. Safe to call when closed, and twice. After it, ray_map_*,
 * ray_camera, ray_colour*, ray_define and ray_sprite_set open a fresh state
 * with the defaults; every other call returns RAY_ERR_NOT_INITIALISED.
 * (Not named ray_close: that is the firmware's own void hook.) */
void ray_shutdown(ray_state *st);

bool ray_is_open(const ray_state *st);

/* ---- map ------------------------------------------------------------------ */
/* Where a map was rejected, for the error message. */
typedef struct ray_map_error {
    long index; /* RAY_ERR_MAP_VALUE: element index; its value in `value` */
    long value;
    long need;  /* RAY_ERR_MAP_TOO_SMALL: w*h; _ROWS: h; _ROW_SHORT: w */
    int row;    /* RAY_ERR_MAP_ROW_SHORT / _CHAR: 0-based row */
    int col;    /* RAY_ERR_MAP_CHAR: 0-based column */
    char ch;    /* RAY_ERR_MAP_CHAR: the character */
} ray_map_error;

/* RAY MAP w, h, map%(): w x h cells, cells[y * w + x] = 0..31; `count` is the
 * number of elements available. Also resets every wall definition to the
 * manual's defaults (1-15 fg 6 / bg 4 / pattern t-1, 16-31 fg 14 / bg 12 /
 * pattern t-1 / door) and releases all door slots. On any error nothing
 * changes; `err` (may be NULL) says where. */
ray_status ray_map_cells(ray_state *st, int w, int h, const int64_t *cells,
                         long count, ray_map_error *err);

/* RAY MAP w, h, m$(): row r (0..h-1) is fetched with get_row(ctx, r, &chars),
 * which returns its length. '0'-'9' = 0-9, 'A'-'V' / 'a'-'v' = 10-31.
 * `rows` is the number of rows available. Same resets as ray_map_cells. */
typedef int (*ray_row_fn)(void *ctx, int row, const char **chars);

/* A map character's value: '0'-'9' = 0-9, 'A'-'V' / 'a'-'v' = 10-31;
 * -1 for any other character. Also the one-character wall type of RAY CELL,
 * RAY DEFINE and RAY(DEFINE ...). */
int ray_map_char_value(char c);
ray_status ray_map_rows(ray_state *st, int w, int h, int rows,
                        ray_row_fn get_row, void *ctx, ray_map_error *err);

/* RAY CELL x, y, value (0..31). */
ray_status ray_cell_set(ray_state *st, int x, int y, int value);
/* RAY(CELL x, y). */
ray_status ray_cell_get(const ray_state *st, int x, int y, int *value);
/* RAY(MAPW), RAY(MAPH). */
ray_status ray_map_size(const ray_state *st, int *w, int *h);

/* ---- camera --------------------------------------------------------------- */
/* RAY CAMERA x, y, angle [, fov]. Position in cells, angle in degrees (0 =
 * east, 90 = south), stored normalised to [0, 360). With fov_given the FOV
 * is clamped to 10..170, otherwise the previous FOV stays. Finite values
 * beyond float range saturate to +-FLT_MAX. */
ray_status ray_camera(ray_state *st, double x, double y, double angle_deg,
                      bool fov_given, double fov_deg);

/* RAY TURN degrees (positive = clockwise); the heading stays in [0, 360)
 * for any finite amount. */
ray_status ray_turn(ray_state *st, double degrees);

/* RAY MOVE forward [, strafe] (strafe positive = right), with collision: the
 * 0.25 half-width box moves fully, else along X only, else along Y only,
 * else stays. A move of length <= 0.25 is one such check; a longer one is
 * clamped to the map's diagonal and split into equal steps of <= 0.25, so
 * no speed passes through a wall. A fully open door (offset >= 1) is
 * passable; a partly open one is not. Outside the map is solid. */
ray_status ray_move(ray_state *st, double forward, double strafe);

/* RAY(CAMX), RAY(CAMY), RAY(CAMA) and the FOV in degrees. */
ray_status ray_camera_get(const ray_state *st, float *x, float *y,
                          float *angle_deg, float *fov_deg);

/* ---- floor, ceiling and walls ------------------------------------------ */
/* RAY COLOUR floor, ceiling: solid colours 0..15. */
ray_status ray_colour(ray_state *st, int floor_fg, int ceil_fg);
/* RAY COLOUR with 6 arguments: patterned floor and ceiling. */
ray_status ray_colour_pattern(ray_state *st, int floor_fg, int ceil_fg,
                              int floor_bg, int ceil_bg, int floor_pat,
                              int ceil_pat);
/* RAY DEFINE type (1..31), fg, bg (0..15), pattern (0..31), door (0/1). */
ray_status ray_define(ray_state *st, int type, int fg, int bg, int pattern,
                      int door);
/* RAY(DEFINE type, field): field 0 = fg, 1 = bg, 2 = pattern, 3 = door. */
ray_status ray_define_get(const ray_state *st, int type, int field,
                          int *value);

/* ---- doors ------------------------------------------------------------------ */
/* RAY DOOR x, y, offset: offset clamped to 0..1 (0 closed, 1 open). The
 * cell's wall type must have the door flag. Reuses the cell's slot or
 * takes a free one (at most 8). */
ray_status ray_door_set(ray_state *st, int x, int y, double offset);
/* RAY DOOR CLOSE x, y: releases the cell's slot (no slot: nothing to do). */
ray_status ray_door_close(ray_state *st, int x, int y);
/* RAY DOOR CLEAR. */
ray_status ray_door_clear(ray_state *st);
/* RAY(DOOR x, y): the slot's offset, or -1 when the cell has no slot. */
ray_status ray_door_get(const ray_state *st, int x, int y, float *offset);

/* ---- sprites ---------------------------------------------------------------- */
/* RAY SPRITE id (0..31), buffer (1..64), x, y: the buffer must hold an
 * image now (src->get). Later renders skip a slot whose buffer is empty. */
ray_status ray_sprite_set(ray_state *st, int id, int buffer, double x,
                          double y, const ray_sprite_src *src);
ray_status ray_sprite_remove(ray_state *st, int id); /* RAY SPRITE REMOVE */
ray_status ray_sprite_clear(ray_state *st);          /* RAY SPRITE CLEAR */
/* RAY(SPRITES). */
ray_status ray_sprite_count(const ray_state *st, int *count);
/* RAY(SPRITEX id), RAY(SPRITEY id): last position set (0, 0 if never). */
ray_status ray_sprite_get(const ray_state *st, int id, float *x, float *y,
                          bool *active);

/* ---- casting ------------------------------------------------------------------ */
/* RAY CAST angle: one ray from the camera at an absolute angle (degrees).
 * The result is kept for ray_cast_get. A camera outside the map hits the
 * boundary (wall 1) at distance 0. */
ray_status ray_cast(ray_state *st, double angle_deg);
/* RAY(CASTDIST), RAY(CASTWALL), RAY(CASTSIDE), RAY(CASTX), RAY(CASTY). */
ray_status ray_cast_get(const ray_state *st, ray_cast_result *out);

/* ---- rendering ---------------------------------------------------------------- */
/* Makes sure `width` columns of per-column memory exist (RAY_COLUMN_BYTES
 * each, plus RAY_FRAME_SCRATCH, through the allocation hook). Call before ray_render when the
 * framebuffer width may have grown; a no-op when enough is reserved. */
ray_status ray_reserve_columns(ray_state *st, int width);

/* RAY RENDER into fb: patterned floor and ceiling, textured walls (Y-side
 * hits dimmed), then billboard sprites from `src` (may be NULL: no sprites).
 * Needs a map and fb->width <= reserved columns. Keeps per-column
 * perpendicular distance and wall type for ray_column_get. */
ray_status ray_render(ray_state *st, const ray_fb *fb,
                      const ray_sprite_src *src);

/* RAY(DIST col), RAY(WALL col) for col 0..(width of the last render - 1). */
ray_status ray_column_get(const ray_state *st, int col, float *dist,
                          int *wall);
/* Width of the last render (0 before any). */
int ray_column_count(const ray_state *st);

/* RAY MINIMAP x, y, size: the whole map scaled so its longer axis is `size`
 * pixels (4..256), aspect kept, top-left at (x, y) and surrounded by a
 * one-pixel MYRTLE (2) border at x-1 .. x+mw and y-1 .. y+mh. Pixel (i, j)
 * of the map area shows cell (i * n / size, j * n / size), n = max(w, h).
 * Walls in their definition's fg; door cells fg when closed, YELLOW (14)
 * partly open, black fully open; empty black; sprites YELLOW dots; the
 * camera a WHITE (15) dot with a 2-pixel heading line. Clipped to fb. */
ray_status ray_minimap(const ray_state *st, const ray_fb *fb, int x, int y,
                       int size);

/* ---- shared tables ---------------------------------------------------------- */
/* The 32 Turtle fill patterns, row 0 first, bit 7 = leftmost texel. */
extern const uint8_t ray_patterns[RAY_PATTERNS][8];
/* The same patterns by column: bit k of ray_pattern_columns[p][u] is the
 * texel in column u, row k (what a wall column draws). */
extern const uint8_t ray_pattern_columns[RAY_PATTERNS][8];

/* Y-side dimming: the RGB121 green field decremented, saturating at 0. */
uint8_t ray_dim_colour(uint8_t colour);

#ifdef __cplusplus
}
#endif
#endif
