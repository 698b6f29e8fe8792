/* The byte encoding the engine fuzzer reads and engine_seeds.c writes: a
 * sequence of operations, each one opcode byte (taken modulo OP_COUNT)
 * followed by its arguments. Missing bytes read as 0, so every input is a
 * valid sequence. */
#ifndef RAYMITE_FUZZ_ENGINE_OPS_H
#define RAYMITE_FUZZ_ENGINE_OPS_H

/* Integer argument: one selector byte s.
 *   s < 0xA0          s - 8              (-8..151: cells, ids, colours)
 *   0xA0 <= s < 0xF0  fuzz_int_table[s - 0xA0] (limits and their
 *                     neighbours: 255, 256, 4096, INT_MAX, INT_MIN, ...)
 *   s >= 0xF0         the next 4 bytes, little-endian int32
 * Double argument: one selector byte s.
 *   s < 0x80          (s - 0x20) / 4.0   (-8..23.75 in quarter cells)
 *   0x80 <= s < 0xC0  (s - 0xA0) + next byte / 256 (fine positions)
 *   0xC0 <= s < 0xF0  fuzz_double_table[s - 0xC0] (NaN, +-Inf, 1e30,
 *                     -1e300, DBL_MAX, -0.0, 359.99999, ...)
 *   s >= 0xF0         the next 8 bytes, an IEEE double, little-endian */
#define ARG_INT_SMALL_END 0xA0
#define ARG_INT_TABLE_END 0xF0
#define ARG_DBL_QUARTER_END 0x80
#define ARG_DBL_FINE_END 0xC0
#define ARG_DBL_TABLE_END 0xF0

enum engine_op {
    OP_SHUTDOWN,      /* ray_shutdown */
    OP_MAP_CELLS,     /* w, h, count, fill byte, [cells]: ray_map_cells */
    OP_MAP_ROWS,      /* w, h, rows, fill byte, [chars]: ray_map_rows */
    OP_CELL_SET,      /* x, y, value */
    OP_CELL_GET,      /* x, y */
    OP_MAP_SIZE,
    OP_CAMERA,        /* x, y, angle (doubles), fov flag byte, fov */
    OP_TURN,          /* degrees */
    OP_MOVE,          /* forward, strafe */
    OP_CAMERA_GET,
    OP_COLOUR,        /* floor, ceiling */
    OP_COLOUR_PATTERN, /* 6 ints */
    OP_DEFINE,        /* type, fg, bg, pattern, door */
    OP_DEFINE_GET,    /* type, field */
    OP_DOOR_SET,      /* x, y, offset (double) */
    OP_DOOR_CLOSE,    /* x, y */
    OP_DOOR_CLEAR,
    OP_DOOR_GET,      /* x, y */
    OP_SPRITE_SET,    /* id, buffer, x, y (doubles), flag byte (1: no src) */
    OP_SPRITE_REMOVE, /* id */
    OP_SPRITE_CLEAR,
    OP_SPRITE_COUNT,
    OP_SPRITE_GET,    /* id */
    OP_CAST,          /* angle (double) */
    OP_RESERVE,       /* width */
    OP_RENDER,        /* w, h, stride extra byte, flags byte */
    OP_COLUMN_GET,    /* col */
    OP_MINIMAP,       /* w, h, stride extra byte, flags byte, x, y, size */
    OP_IMAGE,         /* buffer, w, h, fill byte: load (w or h < 1: empty) */
    OP_ALLOC_FAIL,    /* byte: bit 0 set = every allocation fails */
    OP_TRANSPARENT,   /* byte: the sprite source's transparent index & 15 */
    OP_STATUS_TEXT,   /* int: ray_status_text of any value */
    OP_COUNT
};

/* Fill byte of OP_MAP_CELLS / OP_MAP_ROWS: bits 0-1 pick how cells are
 * made. 0: one input byte a cell (cells: v % 40 - 4, so some are out of
 * range; rows: the byte as a character); 1: a border of wall type
 * (fill >> 2) % 32 around empty cells; 2: a pseudo-random maze from
 * seed fill >> 2 with walls 1..31 and some door types; 3: all empty. */
#define FILL_BYTES 0
#define FILL_BORDER 1
#define FILL_MAZE 2
#define FILL_EMPTY 3

/* Flags byte of OP_RENDER / OP_MINIMAP. */
#define FB_NULL 1          /* pass fb == NULL */
#define FB_NULL_PIXELS 2   /* pass fb->pixels == NULL */
#define FB_SHORT_STRIDE 4  /* stride one byte too short */
#define FB_NO_SPRITES 8    /* render with src == NULL */

#endif
