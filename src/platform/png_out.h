/* PNG output of 4bpp RGB121 images (screenshots, scene tool). The only code
 * that calls libpng. Files appear atomically: written to a temporary in the
 * same folder, then renamed, so a failed write never leaves a partial file
 * under the final name. */
#ifndef RAYMITE_PNG_OUT_H
#define RAYMITE_PNG_OUT_H

#include <stddef.h>
#include <stdint.h>

/* RGB888 of each RGB121 index as the Raycaster manual lists it (the
 * firmware's nominal colour constants: MYRTLE = 004000, ...). */
extern const uint8_t plat_palette_manual[16][3];
/* RGB888 of each index as a screen shows it: green levels 00/55/AA/FF (the
 * HDMI defaults; VGA's resistor DAC gives about the same). */
extern const uint8_t plat_palette_display[16][3];

/* Writes a w x h image, 4 bits a pixel (even x in the low nibble, rows
 * `stride` bytes apart), as an 8-bit indexed PNG whose palette index is the
 * RGB121 index, each pixel repeated scale x scale (scale >= 1). Returns 0,
 * or -1 with a one-line reason in err (which may be NULL). Refuses a path
 * that is a directory. */
int plat_png_write_4bpp(const char *path, const uint8_t *pixels, int w, int h,
                        int stride, const uint8_t palette[16][3], int scale,
                        char *err, size_t err_len);

/* The same for a w x h image of 0x00RRGGBB pixels (rows w apart): an
 * 8-bit RGB PNG (the 8- and 16-bit display modes). */
int plat_png_write_rgb(const char *path, const uint32_t *rgb, int w, int h,
                       int scale, char *err, size_t err_len);

#endif
