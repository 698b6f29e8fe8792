/* PNG input for LOAD PNG (png_in.h): libpng's simplified reader over a
 * file already in memory. */
#include "png_in.h"

#include <png.h>
#include <stdlib.h>
#include <string.h>

int plat_png_read_header(const uint8_t *d, size_t n, int *w, int *h,
                         bool *rgba_or_indexed)
{
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&im, d, n)) {
        /* libpng refuses sizes past its limits; the header still says
         * how big the image claims to be (LOAD PNG's size check) */
        static const uint8_t sig[16] = {0x89, 'P', 'N', 'G', 13, 10, 26, 10,
                                        0, 0, 0, 13, 'I', 'H', 'D', 'R'};
        if (n < 24 || memcmp(d, sig, 16) != 0)
            return -1;
        uint32_t pw = (uint32_t)d[16] << 24 | (uint32_t)d[17] << 16 | (uint32_t)d[18] << 8 | d[19];
        uint32_t ph = (uint32_t)d[20] << 24 | (uint32_t)d[21] << 16 | (uint32_t)d[22] << 8 | d[23];
        *w = pw > 0x7FFFFFFF ? 0x7FFFFFFF : (int)pw;
        *h = ph > 0x7FFFFFFF ? 0x7FFFFFFF : (int)ph;
        *rgba_or_indexed = false;
        return 0;
    }
    *w = (int)im.width;
    *h = (int)im.height;
    *rgba_or_indexed = (im.format & PNG_FORMAT_FLAG_COLORMAP) ||
                       im.format == PNG_FORMAT_RGBA;
    png_image_free(&im);
    return 0;
}

uint8_t *plat_png_read_rgba(const uint8_t *d, size_t n, int w, int h)
{
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&im, d, n))
        return NULL;
    if ((int)im.width != w || (int)im.height != h) {
        png_image_free(&im);
        return NULL;
    }
    im.format = PNG_FORMAT_RGBA;
    uint8_t *px = malloc((size_t)w * (size_t)h * 4);
    if (!px || !png_image_finish_read(&im, NULL, px, 0, NULL)) {
        free(px);
        png_image_free(&im);
        return NULL;
    }
    return px;
}
