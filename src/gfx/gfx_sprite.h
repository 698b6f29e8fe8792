/* raymite gfx: sprite buffers 1-64 (spec 10) — SPRITE LOADARRAY, SPRITE
 * LOAD of .spr files, SET TRANSPARENT, CLOSE — and the ray_sprite_src the
 * engine reads them through. All state in a gfx_sprites the caller owns. */
#ifndef RAYMITE_GFX_SPRITE_H
#define RAYMITE_GFX_SPRITE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "gfx.h"
#include "raymite/ray.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GFX_SPRITES 64           /* buffers 1..64 */
#define GFX_SPR_MAX_BYTES (16u << 20) /* largest .spr file read */

/* One buffer: w x h pixels, pixel i = y * w + x is nibble i of `pixels`
 * (even i in the low nibble), packed with no padding at row ends — the
 * firmware's layout and what ray_image promises. pixels == NULL: empty.
 * The rest is the sprite engine's (sprite_engine.c, docs/sprites.md). */
#define GFX_SPR_LAYERS 5      /* layers 0..4 */
#define GFX_SPR_STATICS 64    /* static objects 1..64 */
#define GFX_SPR_MAXCOLL 4     /* coll[0] = count, then up to 3 reports */
#define GFX_SPR_INACTIVE 10000 /* SPRITE(X) / (Y) of a sprite not shown */
typedef struct gfx_sprite_buf {
    int w, h;
    uint8_t *pixels; /* (w * h + 1) / 2 bytes; a copy shares its master's */
    bool defined;    /* the buffer was ever loaded since CLOSE ALL (the
                        firmware keeps the slot after SPRITE CLOSE n) */
    uint8_t *store;  /* the background under the sprite, same layout as
                        pixels, owned; NULL until first shown */
    int master;      /* > 0: a SPRITE COPY of that buffer */
    int copies;      /* open copies of this buffer */
    int x, y, next_x, next_y, layer, rotation;
    bool active;     /* shown (and not hidden by HIDE ALL) */
    int edges;       /* SPRITE(E): bits 1 left, 2 top, 4 right, 8 bottom */
    uint64_t lastcoll; /* SPRITE(T): bit k-1 = touching sprite k */
    uint8_t coll[GFX_SPR_MAXCOLL]; /* SPRITE(C): [0] count, then codes */
    int bgc[8];      /* SPRITE(B, n, side) after SPRITE(B, n) */
} gfx_sprite_buf;

typedef struct gfx_spr_static {
    int x, y, w, h;
    bool active;
} gfx_spr_static;

typedef struct gfx_sprites {
    ray_alloc mem;
    gfx_sprite_buf buf[GFX_SPRITES + 1]; /* [0] unused */
    int transparent;                     /* SPRITE SET TRANSPARENT, 0..15 */
    /* the engine: display order, last shown on top; layer 0 separately
     * (drawn first, scrolls with the background) */
    uint8_t order[GFX_SPRITES], zorder[GFX_SPRITES];
    int norder, nzorder;
    int in_use, layer_use[GFX_SPR_LAYERS];
    bool hidden_all;              /* SPRITE HIDE ALL until RESTORE */
    bool any_defined;             /* some buffer loaded since CLOSE ALL */
    uint8_t coll0[GFX_SPR_MAXCOLL]; /* SPRITE(C, #0): the sprites that hit
                                       something when everything moved */
    bool coll_found;              /* SPRITE INTERRUPT is due */
    int which_collided;           /* SPRITE(S); -1 none */
    gfx_spr_static st[GFX_SPR_STATICS + 1]; /* [0] unused */
    bool st_found;                /* SPRITE STINTERRUPT is due */
    int st_sprite, st_object;     /* SPRITE(ST, COLLISION) / (ST, OBJECT) */
    /* GFX_ERR_SPRITE_MSG: the firmware's text (fwfmt: % = err_n) */
    const char *err;
    int err_n;
} gfx_sprites;

/* Where a .spr file was rejected. */
typedef struct gfx_spr_error {
    int line;       /* 1-based line of the file */
    long long value; /* GFX_ERR_SPR_SIZE / GFX_ERR_SPRITE_MAX: the bad value */
    long long lo, hi; /* its allowed range */
} gfx_spr_error;

/* Empty buffers, transparent 0, allocation hooks `mem` (NULL: malloc). */
void gfx_sprites_init(gfx_sprites *sp, const ray_alloc *mem);

/* Program start/end: frees every buffer and resets the transparent index
 * to 0. SPRITE CLOSE ALL is gfx_sprite_close_all (keeps the index). */
void gfx_sprites_reset(gfx_sprites *sp);
void gfx_sprite_close_all(gfx_sprites *sp);

/* SPRITE CLOSE n: n 1..64 (else GFX_ERR_RANGE); empty:
 * GFX_ERR_SPRITE_NOT_IN_USE. */
gfx_status gfx_sprite_close(gfx_sprites *sp, int n);

/* SPRITE SET TRANSPARENT c: c 0..15 (else GFX_ERR_RANGE). */
gfx_status gfx_sprite_set_transparent(gfx_sprites *sp, int c);

/* SPRITE LOADARRAY n, w, h, values: n 1..64, w 1..max_w, h 1..max_h (the
 * caller passes MM.HRES and MM.VRES; limits above RAY_SCREEN_MAX count as
 * RAY_SCREEN_MAX, here and in the .spr loader; else GFX_ERR_RANGE); the
 * buffer must
 * be empty (GFX_ERR_SPRITE_IN_USE). The caller checks that the array holds
 * w * h elements. Each value is truncated to its low 32 bits and reduced
 * with gfx_rgb121 (so -1 gives 15). The float form truncates toward zero
 * first; NaN gives 0 and values beyond the int64 range saturate. */
gfx_status gfx_sprite_loadarray(gfx_sprites *sp, int n, int w, int h,
                                int max_w, int max_h, const int64_t *values);
gfx_status gfx_sprite_loadarray_f(gfx_sprites *sp, int n, int w, int h,
                                  int max_w, int max_h, const double *values);

/* SPRITE LOAD from memory: `text` (len bytes, need not end in NUL) in the
 * .spr format of spec 10.2 — lines starting with ' are comments anywhere;
 * the header `w, count [, h]` with any mix of commas and blanks between
 * decimal numbers (h defaults to w); then `count` images of h lines each,
 * of which the first w characters count and shorter lines are padded with
 * blanks. mode 0 maps the characters by the Colour Maximite order, mode 1
 * takes the hex digit as the index; other characters are 0. Images go to
 * buffers start .. start + count - 1, which must not pass 64
 * (GFX_ERR_SPRITE_MAX); a loaded buffer is freed and reallocated. start
 * 1..64, mode 0..1 (else GFX_ERR_RANGE). Sizes: w 1..max_w, h 1..max_h,
 * count >= 1 (GFX_ERR_SPR_SIZE). A header that is not numbers:
 * GFX_ERR_SPR_SYNTAX; too few image lines: GFX_ERR_SPR_SHORT. `err` (may
 * be NULL) gets the line. Nothing changes unless the whole file is good. */
gfx_status gfx_sprite_load_spr(gfx_sprites *sp, const char *text, size_t len,
                               int start, int mode, int max_w, int max_h,
                               gfx_spr_error *err);

/* SPRITE LOAD file$: reads `path` (".spr" appended when its last component
 * has no extension) and calls gfx_sprite_load_spr. GFX_ERR_FILE_NOT_FOUND,
 * GFX_ERR_FILE_READ (a directory, a read error, over GFX_SPR_MAX_BYTES),
 * GFX_ERR_NO_MEMORY, or the parser's status. */
gfx_status gfx_sprite_load_file(gfx_sprites *sp, const char *path, int start,
                                int mode, int max_w, int max_h,
                                gfx_spr_error *err);

/* The image in buffer n (1..64): true and *img filled when loaded. */
bool gfx_sprite_get(const gfx_sprites *sp, int n, ray_image *img);

/* A ray_sprite_src reading these buffers with the current transparent
 * index. It points at sp: rebuild it after SET TRANSPARENT. */
ray_sprite_src gfx_sprite_source(const gfx_sprites *sp);


/* ---- the sprite engine (sprite_engine.c) --------------------------------
 * Sprites draw into the write target of gs and save what they cover, so a
 * hide puts the background back byte for byte. Statuses: GFX_OK, or
 * GFX_ERR_SPRITE_MSG with sp->err / err_n (the firmware's message; the
 * caller range-checks numbers first), or GFX_ERR_NO_MEMORY. Collision
 * results go to the buffers' coll[], coll0[], coll_found and st_found. */

/* SPRITE SHOW n, x, y, layer [, rot] (safe = SHOW SAFE, renew = its
 * sixth argument). rot 0..7 (4..7: opaque). */
gfx_status gfx_spr_show(gfx_sprites *sp, gfx_state *gs, int n, int x, int y,
                        int layer, int rot, bool safe, bool renew);
/* SPRITE CLOSE n: a shown sprite is hidden first (gs may be NULL: no
 * display, nothing restored). "Sprites are hidden", "Copies still open",
 * GFX_ERR_SPRITE_NOT_IN_USE. */
gfx_status gfx_spr_close(gfx_sprites *sp, gfx_state *gs, int n);
/* SPRITE HIDE n / HIDE SAFE n / HIDE ALL / RESTORE / MOVE. */
gfx_status gfx_spr_hide(gfx_sprites *sp, gfx_state *gs, int n, bool safe);
gfx_status gfx_spr_hide_all(gfx_sprites *sp, gfx_state *gs);
gfx_status gfx_spr_restore(gfx_sprites *sp, gfx_state *gs);
gfx_status gfx_spr_move(gfx_sprites *sp, gfx_state *gs);
/* SPRITE NEXT n, x, y (the caller checked x, y against the buffer size). */
gfx_status gfx_spr_next(gfx_sprites *sp, int n, int x, int y);
/* SPRITE SWAP n, m [, rot]. */
gfx_status gfx_spr_swap(gfx_sprites *sp, gfx_state *gs, int n, int m, int rot);
/* SPRITE WRITE n, x, y [, rot] (rot default 4: 4..7 transparent). */
gfx_status gfx_spr_write(gfx_sprites *sp, gfx_state *gs, int n, int x, int y,
                         int rot);
/* SPRITE READ n, x, y, w, h: w or h < 1 does nothing. */
gfx_status gfx_spr_read(gfx_sprites *sp, gfx_state *gs, int n, int x, int y,
                        int w, int h);
/* SPRITE COPY n, first, count. */
gfx_status gfx_spr_copy(gfx_sprites *sp, int n, int first, int count);
/* SPRITE SCROLL x, y [, fill]: fill an RGB888 colour, -1 none, -2 wrap. */
gfx_status gfx_spr_scroll(gfx_sprites *sp, gfx_state *gs, int x, int y,
                          int32_t fill);
/* SPRITE STATIC n, x, y, w, h / STATIC n, OFF (on = false) / STATIC
 * CLEAR (gfx_spr_static_clear). */
void gfx_spr_static_set(gfx_sprites *sp, int n, bool on, int x, int y, int w,
                        int h);
void gfx_spr_static_clear(gfx_sprites *sp);
/* A w x h image (pixels from sp's allocator, ownership passes) into empty
 * buffer n, as LOADBMP / LOADPNG install it. */
void gfx_spr_install(gfx_sprites *sp, int n, int w, int h, uint8_t *p);
/* SPRITE(B, n): 0, 1 or 2, and bgc[] filled (sprite shown, else 0).
 * GFX_ERR_NO_MEMORY for its bounds tables (-1 returned). */
int gfx_spr_background(gfx_sprites *sp, int n);

#ifdef __cplusplus
}
#endif
#endif
