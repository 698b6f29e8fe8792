/* PNG input (LOAD PNG): the only code that reads PNG files. Not in the
 * browser build (no libpng there). */
#ifndef RAYMITE_PNG_IN_H
#define RAYMITE_PNG_IN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The size of the PNG in d (n bytes), and whether it is what the
 * firmware's LOAD PNG takes: 8-bit RGBA or indexed (false also when only
 * the IHDR's size could be read, e.g. past libpng's size limits). 0, or
 * -1 when d is not a PNG. */
int plat_png_read_header(const uint8_t *d, size_t n, int *w, int *h,
                         bool *rgba_or_indexed);

/* Its pixels as R, G, B, A bytes (w x h, malloc'ed; the caller frees), or
 * NULL when it cannot be decoded (a damaged or cut file) or its size is
 * not w x h. */
uint8_t *plat_png_read_rgba(const uint8_t *d, size_t n, int w, int h);

#endif
