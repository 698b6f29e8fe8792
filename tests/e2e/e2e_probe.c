/* e2e_probe.c - reads what a headless run wrote, for the end-to-end
 * scripts: a PNG's size, one pixel or a hash of all pixels; a GIF's frame
 * count, size, total delay and a hash of one frame. Decodes with libpng
 * and giflib, independent of the writers in src/platform.
 *
 *   e2e_probe png FILE size|hash|pixel X Y
 *   e2e_probe gif FILE info|hash K|png K OUT.png
 * (gif ... png writes frame K as a PNG, to look at a recording.) */
#include <gif_lib.h>
#include <png.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* FNV-1a over the RGB bytes, row by row, after the width and height. */
static uint64_t fnv(uint64_t h, const unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

static uint64_t hash_start(int w, int h)
{
    unsigned char dims[8] = {(unsigned char)w, (unsigned char)(w >> 8),
                             (unsigned char)(w >> 16), (unsigned char)(w >> 24),
                             (unsigned char)h, (unsigned char)(h >> 8),
                             (unsigned char)(h >> 16), (unsigned char)(h >> 24)};
    return fnv(14695981039346656037ull, dims, sizeof dims);
}

static int do_png(int argc, char **argv)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, argv[2])) {
        fprintf(stderr, "e2e_probe: %s: %s\n", argv[2], img.message);
        return 1;
    }
    img.format = PNG_FORMAT_RGB;
    size_t n = PNG_IMAGE_SIZE(img);
    unsigned char *px = malloc(n);
    if (!px || !png_image_finish_read(&img, NULL, px, 0, NULL)) {
        fprintf(stderr, "e2e_probe: %s: cannot decode\n", argv[2]);
        free(px);
        return 1;
    }
    int w = (int)img.width, h = (int)img.height, rc = 0;
    if (strcmp(argv[3], "size") == 0) {
        printf("%d %d\n", w, h);
    } else if (strcmp(argv[3], "hash") == 0) {
        printf("%016llx\n", (unsigned long long)fnv(hash_start(w, h), px, n));
    } else if (strcmp(argv[3], "pixel") == 0 && argc == 6) {
        int x = atoi(argv[4]), y = atoi(argv[5]);
        if (x < 0 || y < 0 || x >= w || y >= h) {
            fprintf(stderr, "e2e_probe: %d,%d is outside %dx%d\n", x, y, w, h);
            rc = 1;
        } else {
            const unsigned char *p = px + ((size_t)y * w + x) * 3;
            printf("%02X%02X%02X\n", p[0], p[1], p[2]);
        }
    } else {
        fprintf(stderr, "e2e_probe: png FILE size|hash|pixel X Y\n");
        rc = 2;
    }
    free(px);
    return rc;
}

/* The delay of frame i in 1/100 s, from its graphics control block. */
static int frame_delay(GifFileType *g, int i)
{
    GraphicsControlBlock gcb;
    if (DGifSavedExtensionToGCB(g, i, &gcb) == GIF_OK)
        return gcb.DelayTime;
    return 0;
}

static int do_gif(int argc, char **argv)
{
    int e = 0;
    GifFileType *g = DGifOpenFileName(argv[2], &e);
    if (!g || DGifSlurp(g) != GIF_OK) {
        fprintf(stderr, "e2e_probe: %s: %s\n", argv[2], GifErrorString(g ? g->Error : e));
        if (g)
            DGifCloseFile(g, &e);
        return 1;
    }
    int rc = 0, w = g->SWidth, h = g->SHeight;
    if (strcmp(argv[3], "info") == 0) {
        long delay = 0;
        for (int i = 0; i < g->ImageCount; i++)
            delay += frame_delay(g, i);
        printf("%d %d %d %ld\n", g->ImageCount, w, h, delay);
    } else if ((strcmp(argv[3], "hash") == 0 && argc == 5) ||
               (strcmp(argv[3], "png") == 0 && argc == 6)) {
        /* composes frames 0..k on a canvas, as a viewer shows frame k */
        int k = atoi(argv[4]);
        unsigned char *rgb = calloc((size_t)w * h, 3);
        if (k < 0 || k >= g->ImageCount || !rgb) {
            fprintf(stderr, "e2e_probe: no frame %d\n", k);
            free(rgb);
            DGifCloseFile(g, &e);
            return 1;
        }
        for (int i = 0; i <= k; i++) {
            const SavedImage *si = &g->SavedImages[i];
            const ColorMapObject *cm = si->ImageDesc.ColorMap ? si->ImageDesc.ColorMap : g->SColorMap;
            GraphicsControlBlock gcb = {0};
            gcb.TransparentColor = NO_TRANSPARENT_COLOR;
            DGifSavedExtensionToGCB(g, i, &gcb);
            const GifImageDesc *d = &si->ImageDesc;
            for (int y = 0; y < d->Height; y++)
                for (int x = 0; x < d->Width; x++) {
                    int c = si->RasterBits[(size_t)y * d->Width + x];
                    int X = d->Left + x, Y = d->Top + y;
                    if (c == gcb.TransparentColor || X >= w || Y >= h || !cm || c >= cm->ColorCount)
                        continue;
                    unsigned char *p = rgb + ((size_t)Y * w + X) * 3;
                    p[0] = cm->Colors[c].Red;
                    p[1] = cm->Colors[c].Green;
                    p[2] = cm->Colors[c].Blue;
                }
        }
        if (argc == 6) {
            png_image out;
            memset(&out, 0, sizeof out);
            out.version = PNG_IMAGE_VERSION;
            out.width = (png_uint_32)w;
            out.height = (png_uint_32)h;
            out.format = PNG_FORMAT_RGB;
            if (!png_image_write_to_file(&out, argv[5], 0, rgb, 0, NULL)) {
                fprintf(stderr, "e2e_probe: %s: %s\n", argv[5], out.message);
                rc = 1;
            }
        } else {
            printf("%016llx\n", (unsigned long long)fnv(hash_start(w, h), rgb, (size_t)w * h * 3));
        }
        free(rgb);
    } else {
        fprintf(stderr, "e2e_probe: gif FILE info|hash K|png K OUT.png\n");
        rc = 2;
    }
    DGifCloseFile(g, &e);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc >= 4 && strcmp(argv[1], "png") == 0)
        return do_png(argc, argv);
    if (argc >= 4 && strcmp(argv[1], "gif") == 0)
        return do_gif(argc, argv);
    fprintf(stderr, "usage: e2e_probe png FILE size|hash|pixel X Y\n"
                    "       e2e_probe gif FILE info|hash K|png K OUT.png\n");
    return 2;
}
