/* gfx_tilemap.h - the TILEMAP engine (the firmware's docs/TILEMAP_User_Manual.md):
 * up to 4 tile maps of 16-bit cells over a tile set image (a flash slot's
 * RGB121 picture), drawn into a 4-bit buffer with sub-tile scrolling, a
 * per-tile attribute table for collision queries, and 64 light sprites
 * that show tiles of a map's tile set. Pure C: no errors raised, no
 * printing; every call returns a gfx_status or a value, and the binder
 * (src/bind/cmd_tilemap.c) range-checks the arguments and raises the
 * firmware's texts. Ids here are 0-based (map 0..3, sprite 0..63). */
#ifndef RAYMITE_GFX_TILEMAP_H
#define RAYMITE_GFX_TILEMAP_H

#include <stdbool.h>
#include <stdint.h>

#include "gfx.h"

#define GFX_TILEMAPS 4
#define GFX_TM_SPRITES 64

/* A tile set picture: w x h pixels, rows (w + 1) / 2 bytes apart, even x
 * in the low nibble (the layout FLASH LOAD IMAGE leaves in a slot after
 * its 8-byte header). */
typedef struct gfx_tileset {
    int w, h;
    const uint8_t *pixels;
} gfx_tileset;

typedef struct gfx_tilemap {
    bool active;
    int slot;                /* flash slot 1..3 of the tile set */
    int tile_w, tile_h;      /* 1..256 */
    int tiles_per_row;       /* 1..1024: tile t is at column (t-1) % tpr */
    int cols, rows;          /* 1..10000 */
    uint16_t *cells;         /* cols * rows, row by row; 0 = empty */
    uint16_t *attrs;         /* attrs[t - 1] = tile t's flags, or NULL */
    int nattrs;
    int view_x, view_y;      /* the stored viewport (DRAW, SCROLL, VIEW) */
} gfx_tilemap;

typedef struct gfx_tm_sprite {
    bool active;
    int16_t x, y;            /* the firmware keeps 16 bits (values wrap) */
    uint16_t tile;
    uint8_t map;             /* 0..3: whose tile set and tile size */
} gfx_tm_sprite;

typedef struct gfx_tilemaps {
    ray_alloc mem;
    gfx_tilemap map[GFX_TILEMAPS];
    gfx_tm_sprite spr[GFX_TM_SPRITES];
} gfx_tilemaps;

/* Empty maps and sprites using the allocation hooks mem (NULL: malloc). */
void gfx_tilemaps_init(gfx_tilemaps *t, const ray_alloc *mem);
/* TILEMAP CLOSE (and program end): every map and sprite gone. Safe twice. */
void gfx_tilemaps_close(gfx_tilemaps *t);

/* TILEMAP CREATE: map id becomes cols x rows cells from cells[] (each
 * value taken modulo 65536, as the firmware's uint16_t cast does) over
 * flash slot `slot`, viewport (0, 0), no attributes. Whatever map id held
 * before is freed first. GFX_ERR_NO_MEMORY leaves map id empty. */
gfx_status gfx_tilemap_create(gfx_tilemaps *t, int id, int slot, int tile_w, int tile_h,
                              int tiles_per_row, int cols, int rows, const int64_t *cells);
/* TILEMAP ATTR: n attribute words (modulo 65536) replace map id's table. */
gfx_status gfx_tilemap_attr(gfx_tilemaps *t, int id, const int64_t *vals, int n);
/* TILEMAP DESTROY id: frees the map (no error when it was empty). */
void gfx_tilemap_destroy(gfx_tilemaps *t, int id);

/* TILEMAP DRAW: the cells under the world rectangle (vx, vy, vw, vh) are
 * drawn into buffer `dest` with world (vx, vy) at (sx, sy), each tile
 * copied pixel for pixel from the tile set (a pixel whose index is
 * `transparent`, 0..15, is skipped; -1: none). Cells of 0, cells off the
 * map and tile pixels outside the tile set picture are not drawn. Clipped
 * to the viewport rectangle (sx, sy, vw, vh) and to the buffer (see
 * docs/tilemap.md for the firmware's clipping). Stores (vx, vy) as the
 * viewport. Any int arguments are safe. */
void gfx_tilemap_draw(gfx_state *gs, gfx_tilemaps *t, int id, gfx_buf dest,
                      const gfx_tileset *ts, int vx, int vy, int sx, int sy, int vw, int vh,
                      int transparent);
/* TILEMAP SCROLL: viewport += (dx, dy), then clamped to 0 and to the map's
 * pixel size minus the screen's (hres, vres) when that is positive. */
void gfx_tilemap_scroll(gfx_tilemaps *t, int id, int dx, int dy, int hres, int vres);

/* TILEMAP(TILE id, px, py): the cell under world pixel (px, py), 0 off the
 * map. TILEMAP(COLLISION ...): the first cell (row by row) of the world
 * rectangle x, y, w, h that is not 0 and, when mask != 0, whose attribute
 * ANDed with mask is not 0 (tiles beyond the table never match); 0 when
 * none. Cells are found by floor division, so a point left of or above
 * the map is off it, as the manual says ([compat] the firmware's
 * truncating division maps -tile_w < px < 0 onto column 0;
 * docs/tilemap.md). w or h < 1: 0. */
int gfx_tilemap_tile(const gfx_tilemaps *t, int id, int px, int py);
int gfx_tilemap_collision(const gfx_tilemaps *t, int id, int x, int y, int w, int h,
                          int64_t mask);
/* TILEMAP(ATTR id, tile): tile's attribute, 0 beyond the table or without one. */
int gfx_tilemap_attr_of(const gfx_tilemaps *t, int id, int tile);

/* TILEMAP SPRITE DRAW: every active sprite whose tile is not 0 and whose
 * map is active, in slot order, its tile copied whole at (x, y) into dest,
 * clipped to the buffer, `transparent` as for DRAW. ts_of(ctx, slot)
 * gives a slot's tile set (NULL: nothing drawn). */
void gfx_tm_sprites_draw(gfx_state *gs, gfx_tilemaps *t, gfx_buf dest,
                         const gfx_tileset *(*ts_of)(void *ctx, int slot), void *ctx,
                         int transparent);
/* TILEMAP(SPRITE HIT a, b): 1 when the boxes of sprites a and b (their
 * position and their maps' tile size) overlap. */
int gfx_tm_sprite_hit(const gfx_tilemaps *t, int a, int b);

#endif
