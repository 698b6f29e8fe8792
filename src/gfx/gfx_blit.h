/* gfx_blit.h - BLIT's own buffers 1-64 (BLIT READ / WRITE / CLOSE /
 * LOAD) and BLIT RESIZE; BLIT FRAMEBUFFER and the bare BLIT are gfx_blit
 * (gfx.h). The buffers are the firmware's separate blit store, not the
 * sprite buffers (docs/sprites.md). */
#ifndef RAYMITE_GFX_BLIT_H
#define RAYMITE_GFX_BLIT_H

#include "gfx.h"

#define GFX_BLITS 64

/* One buffer: w x h RGB121 indexes, packed two a byte as sprites are
 * (pixel i = y * w + x is nibble i). [compat] the firmware keeps 24-bit
 * colours; every colour a 16-colour screen can hold is one index, so only
 * a BMP's colours that are not palette colours differ (see sprites.md). */
typedef struct gfx_blit_buf {
    int w, h;
    uint8_t *p; /* NULL: not in use */
    bool tri;   /* TRIANGLE SAVE's pixels (w = h = 0: BLIT WRITE draws
                   nothing), tri_save.c's own record */
} gfx_blit_buf;

typedef struct gfx_blits {
    gfx_blit_buf b[GFX_BLITS + 1]; /* [0] unused */
} gfx_blits;

/* Frees every buffer (program start and end). */
void gfx_blits_reset(gfx_blits *bl);

/* BLIT READ n, x, y, w, h: the part of the area on the write target (the
 * firmware trims the area to the screen first, so the buffer may come out
 * smaller); w or h < 1, or nothing on screen, does nothing. In use:
 * GFX_ERR_SPRITE_IN_USE (`Buffer in use`). */
gfx_status gfx_blit_read(gfx_blits *bl, gfx_state *gs, int n, int x, int y, int w,
                         int h);
/* BLIT WRITE n, x, y, mode: bit 0 mirror left-right, bit 1 up-down, bit 2
 * skip black (index 0) pixels. Empty: GFX_ERR_SPRITE_NOT_IN_USE. */
gfx_status gfx_blit_write(gfx_blits *bl, gfx_state *gs, int n, int x, int y,
                          int mode);
/* BLIT CLOSE n. Empty: GFX_ERR_SPRITE_NOT_IN_USE. */
gfx_status gfx_blit_close(gfx_blits *bl, int n);
/* Puts a malloc'd w x h image into empty buffer n (BLIT LOAD). */
void gfx_blit_install(gfx_blits *bl, int n, int w, int h, uint8_t *p);

/* TRIANGLE SAVE n, x1, y1, x2, y2, x3, y3: keeps the stored values of the
 * write target's pixels that TRIANGLE's fill covers (collinear corners:
 * the line between the top and bottom ones), clipped to the target, in
 * buffer n. GFX_ERR_SPRITE_IN_USE when n holds anything, GFX_ERR_RANGE
 * for n outside 1..64. TRIANGLE RESTORE n puts them back on the write
 * target and frees n: GFX_ERR_SPRITE_NOT_IN_USE when empty,
 * GFX_ERR_BAD_BUFFER when n is not a TRIANGLE SAVE buffer. */
gfx_status gfx_triangle_save(gfx_blits *bl, gfx_state *gs, int n, int x1, int y1,
                             int x2, int y2, int x3, int y3);
gfx_status gfx_triangle_restore(gfx_blits *bl, gfx_state *gs, int n);
/* BLIT RESIZE from, to, sx, sy, sw, sh, dx, dy, dw, dh, skip: nearest
 * neighbour in the firmware's 16.16 fixed point (source column of
 * destination x: the running sum of (sw << 16) / dw from
 * ((x0 - dx) * sw << 16) / dw, x0 the first visible column). The source
 * must lie on the buffer (GFX_ERR_RANGE: `Number out of bounds`), the
 * destination is clipped; sizes < 1 draw nothing; skip -1..15 (an index
 * not copied); an overlap in one buffer reads a copy of the source. Both
 * buffers must exist (the caller names the missing one) and be 4-bit
 * (GFX_ERR_MONO). */
gfx_status gfx_blit_resize(gfx_state *gs, gfx_buf from, gfx_buf to, int sx, int sy,
                           int sw, int sh, int dx, int dy, int dw, int dh, int skip);

/* ---- images from memory and flash (blit_mem.c) -------------------------
 * Drawn on the write target (BLIT MEMORY, COMPRESSED) or on buffer `to`
 * (BLIT FLASH; one not created stands for the display, gfx_fb_resolve),
 * clipped to it; a pixel whose index is skip (0..15; -1 none) is not
 * drawn; w or h < 1 draws nothing. Any int coordinates are safe. */

/* w x h nibbles at src, pixel i = nibble i (even i low), rows not padded;
 * the caller checked that src holds (w * h + 1) / 2 bytes. */
void gfx_blit_packed(gfx_state *gs, const uint8_t *src, int x, int y, int w, int h,
                     int skip);
/* Run-length data: a byte per run, the colour index in its high nibble
 * and the count in the low one, runs crossing row ends; a count of 0 is
 * 256 pixels, except in the first byte, which is then skipped (the
 * firmware's decoder). gfx_rle_bytes: how many of the avail bytes at src
 * the first `pixels` pixels take, or -1 when they run out first;
 * gfx_blit_rle draws a w x h image from at most avail bytes. */
long long gfx_rle_bytes(const uint8_t *src, size_t avail, long long pixels);
void gfx_blit_rle(gfx_state *gs, const uint8_t *src, size_t avail, int x, int y, int w,
                  int h, int skip);
/* BLIT MEMORY332 on an 8-bit RGB332 target: byte pairs [count][value]
 * (value an RGB332 byte, count 0..255 pixels), runs crossing rows; skip
 * -1 or an RGB332 value not drawn. gfx_rle332_bytes as gfx_rle_bytes. */
long long gfx_rle332_bytes(const uint8_t *src, size_t avail, long long pixels);
void gfx_blit_rle332(gfx_state *gs, const uint8_t *src, size_t avail, int x, int y, int w,
                     int h, int skip);
/* The area (sx, sy, w, h) of an RGB121 image iw pixels wide, (iw + 1) / 2
 * bytes a row, at (dx, dy) on `to`. The caller checked that the area lies
 * in the image (sx, sy >= 0); bytes past `bytes` read as 0xFF (erased
 * flash). */
void gfx_blit_image(gfx_state *gs, gfx_buf to, const uint8_t *img, size_t bytes, int iw,
                    int sx, int sy, int w, int h, int dx, int dy, int skip);

#endif
