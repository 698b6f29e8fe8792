/* gfx_dither.h - LOAD BMP's dither modes 0-2 and 4-6 (dither.c): bit 2
 * the method (0 Floyd-Steinberg, 1 Atkinson), bits 0-1 the colours
 * (0 RGB121, 1 RGB222, 2 RGB332; 3, RGB565, is refused by the caller). */
#ifndef RAYMITE_GFX_DITHER_H
#define RAYMITE_GFX_DITHER_H

#include <stdint.h>

#include "gfx.h"

typedef struct gfx_dither {
    int method, format, w;
    ray_alloc mem;
    int *buf, *cur, *nxt, *nx2; /* error rows of w RGB triples */
} gfx_dither;

/* For rows of w pixels; -1 when out of memory. */
int gfx_dither_init(gfx_dither *d, const ray_alloc *mem, int mode, int w);
/* One row (w RGB888 colours, replaced by the dithered ones); rows go
 * top first, only the rows that are drawn. */
void gfx_dither_row(gfx_dither *d, uint32_t *rgb);
void gfx_dither_free(gfx_dither *d);

#endif
