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
 * firmware's layout and what ray_image promises. pixels == NULL: empty. */
typedef struct gfx_sprite_buf {
    int w, h;
    uint8_t *pixels; /* (w * h + 1) / 2 bytes */
} gfx_sprite_buf;

typedef struct gfx_sprites {
    ray_alloc mem;
    gfx_sprite_buf buf[GFX_SPRITES + 1]; /* [0] unused */
    int transparent;                     /* SPRITE SET TRANSPARENT, 0..15 */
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

#ifdef __cplusplus
}
#endif
#endif
