/* JPEG input (LOAD JPG): the only code that reads JPEG files, over
 * libjpeg-turbo. Not in the browser build (no libjpeg there). */
#ifndef RAYMITE_JPG_IN_H
#define RAYMITE_JPG_IN_H

#include <stddef.h>
#include <stdint.h>

typedef struct plat_jpg plat_jpg;

/* Opens the JPEG in d (n bytes, which must outlive the decoder) for
 * reading row by row. Returns 0 with *out, *w, *h set, or the status the
 * firmware's decoder (picojpeg) gives for what it refuses, so that the
 * binder can raise the same `pjpeg_decode_init() failed with status N`:
 * 19 no JPEG, 7 not 8-bit, 8 / 9 a height / width of 0 or past 16384, 10 more than three
 * components, 26 two components, 27 sampling other than 1x1, 2x1, 1x2,
 * 2x2 of the luma with 1x1 chroma, 17 arithmetic coding, 37 progressive
 * (`Progressive JPEG files are not supported`), 28 any other damage the
 * header shows, 34 no memory. */
int plat_jpg_open(const uint8_t *d, size_t n, plat_jpg **out, int *w, int *h);

/* The next row as R, G, B bytes (w * 3 into rgb). 0, or 28 when the data
 * is damaged (the firmware's `pjpeg_decode_mcu() failed with status`);
 * a file that ends early gives grey rows, as libjpeg pads it. */
int plat_jpg_row(plat_jpg *j, uint8_t *rgb);

/* Frees the decoder. NULL is safe. */
void plat_jpg_close(plat_jpg *j);

#endif
