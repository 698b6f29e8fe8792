/* gfx_bmp.h - BMP files of the display: SAVE IMAGE's bytes (bmp_save.c). */
#ifndef RAYMITE_GFX_BMP_H
#define RAYMITE_GFX_BMP_H

#include <stddef.h>
#include <stdint.h>

#include "gfx.h"

#define GFX_BMP_HEADER 118 /* file + info header + 16-colour palette */

/* Bytes gfx_bmp_save writes for a w x h area. */
size_t gfx_bmp_save_bytes(int w, int h);

/* SAVE IMAGE: the 4-bit BMP the VGA firmware writes in MODE 1-3 (the
 * 8- and 16-bit modes: the firmware's 24-bit BMP of the read-back
 * colours, 54-byte header), of
 * the area x, y, w, h (w, h >= 1, inside the display) of the write target
 * (with layer L over N as the firmware reads back; MODE 1 pixels in their
 * tiles' colours) into out (gfx_bmp_save_bytes(w, h)). Returns the bytes
 * written. [compat] as the firmware: rows are w / 2 bytes, so an odd
 * width drops its last column, and the header's sizes use w * h / 2. */
size_t gfx_bmp_save(const gfx_state *gs, int x, int y, int w, int h, uint8_t *out);

/* LOAD BMP: draws the BMP file d (n bytes) into the write target with
 * the image's top-left (xr, yr) at (x, y); off-screen pixels are skipped.
 * 1, 4, 8 and 24-bit uncompressed files and RLE8 / RLE4 ones (decoded
 * whole first through gs's allocation hooks: w * h + 8 * h bytes); each
 * colour through RGB121 (MODE 1: set when a byte is &H40 or more).
 * Returns NULL, or the firmware's error text for a file it refuses (or a
 * "not supported yet" text for 16-bit files). [compat] an uncompressed
 * file cut short draws the rows it has. */
const char *gfx_bmp_load(gfx_state *gs, const uint8_t *d, size_t n, int x, int y,
                         int xr, int yr);
/* The same with LOAD BMP's dither mode: -1 none, 0-2 / 4-6 (gfx_dither.h;
 * the caller refuses 3 and 7): each row drawn is dithered whole, top row
 * first (rows cropped or off the screen are not, as the firmware's). */
const char *gfx_bmp_load_dither(gfx_state *gs, const uint8_t *d, size_t n, int x, int y,
                                int dither, int xr, int yr);

/* The RLE8 (rle4 false) or RLE4 pixel data of a BMP file d (n bytes, the
 * data from offset off) as w x h palette indexes into idx, file line 0
 * (the image's bottom) first, w bytes a line, as the firmware decodes it
 * (bmp_rle.c); starts is scratch of h entries. NULL, or the firmware's
 * `Failed to build line start table` / `Failed to decode RLE line`. */
const char *gfx_bmp_rle(const uint8_t *d, size_t n, size_t off, int w, int h, bool rle4,
                        size_t *starts, uint8_t *idx);

/* The width and height of BMP file d, or the text LOAD BMP gives for a
 * file it refuses. */
const char *gfx_bmp_size(const uint8_t *d, size_t n, int *w, int *h);

/* FLASH LOAD IMAGE's pixels: the image of BMP file d, top row first, each
 * colour through RGB121, two pixels a byte (the even one in the low
 * nibble), w / 2 bytes a row (an odd width drops its last column, as the
 * firmware packs it), at most cap bytes written. Rows a short file lacks
 * are 0. NULL, or the text of gfx_bmp_size. */
const char *gfx_bmp_rgb121(const uint8_t *d, size_t n, uint8_t *out, size_t cap);

/* LOAD PNG / JPG's drawing: w x h pixels px (0x00RRGGBB, rows w apart;
 * GFX_IMG_SKIP leaves the pixel as it is) with the top-left at (x, y) in
 * the write target, each colour as LOAD BMP converts it; pixels off the
 * target are skipped. Any ints are safe. */
#define GFX_IMG_SKIP 0x80000000u
void gfx_image_draw(gfx_state *gs, int x, int y, int w, int h, const uint32_t *px);

#endif
