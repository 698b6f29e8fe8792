/* PNG output of 4bpp RGB121 images; see png_out.h. */
#define _POSIX_C_SOURCE 200809L
#include "png_out.h"

#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

const uint8_t plat_palette_manual[16][3] = {
    {0x00, 0x00, 0x00}, {0x00, 0x00, 0xFF}, {0x00, 0x40, 0x00},
    {0x00, 0x40, 0xFF}, {0x00, 0x80, 0x00}, {0x00, 0x80, 0xFF},
    {0x00, 0xFF, 0x00}, {0x00, 0xFF, 0xFF}, {0xFF, 0x00, 0x00},
    {0xFF, 0x00, 0xFF}, {0xFF, 0x40, 0x00}, {0xFF, 0x40, 0xFF},
    {0xFF, 0x80, 0x00}, {0xFF, 0x80, 0xFF}, {0xFF, 0xFF, 0x00},
    {0xFF, 0xFF, 0xFF},
};

const uint8_t plat_palette_display[16][3] = {
    {0x00, 0x00, 0x00}, {0x00, 0x00, 0xFF}, {0x00, 0x55, 0x00},
    {0x00, 0x55, 0xFF}, {0x00, 0xAA, 0x00}, {0x00, 0xAA, 0xFF},
    {0x00, 0xFF, 0x00}, {0x00, 0xFF, 0xFF}, {0xFF, 0x00, 0x00},
    {0xFF, 0x00, 0xFF}, {0xFF, 0x55, 0x00}, {0xFF, 0x55, 0xFF},
    {0xFF, 0xAA, 0x00}, {0xFF, 0xAA, 0xFF}, {0xFF, 0xFF, 0x00},
    {0xFF, 0xFF, 0xFF},
};

static void say(char *err, size_t err_len, const char *what, const char *path,
                const char *why)
{
    if (err && err_len)
        snprintf(err, err_len, "%s %s: %s", what, path, why);
}

/* Everything libpng touches lives here so setjmp cannot clobber locals. */
typedef struct png_job {
    FILE *file;
    const uint8_t *pixels;
    int w, h, stride, scale;
    const uint8_t (*palette)[3];
    uint8_t *row;
} png_job;

static int encode(png_job *job)
{
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    if (!png)
        return -1;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : NULL);
        return -1;
    }
    png_init_io(png, job->file);
    int out_w = job->w * job->scale, out_h = job->h * job->scale;
    png_set_IHDR(png, info, (png_uint_32)out_w, (png_uint_32)out_h, 8,
                 PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_color pal[16];
    for (int i = 0; i < 16; i++) {
        pal[i].red = job->palette[i][0];
        pal[i].green = job->palette[i][1];
        pal[i].blue = job->palette[i][2];
    }
    png_set_PLTE(png, info, pal, 16);
    png_write_info(png, info);
    for (int y = 0; y < out_h; y++) {
        const uint8_t *src = job->pixels + (size_t)(y / job->scale) * job->stride;
        for (int x = 0; x < out_w; x++) {
            int sx = x / job->scale;
            uint8_t b = src[sx >> 1];
            job->row[x] = (sx & 1) ? (uint8_t)(b >> 4) : (uint8_t)(b & 15);
        }
        png_write_row(png, job->row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int plat_png_write_4bpp(const char *path, const uint8_t *pixels, int w, int h,
                        int stride, const uint8_t palette[16][3], int scale,
                        char *err, size_t err_len)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        say(err, err_len, "cannot write", path, "it is a directory");
        return -1;
    }
    if (w < 1 || h < 1 || scale < 1 || stride < (w + 1) / 2 ||
        (long)w * scale > 65536 || (long)h * scale > 65536) {
        say(err, err_len, "cannot write", path, "bad image size");
        return -1;
    }
    size_t tmp_len = strlen(path) + 16;
    char *tmp = malloc(tmp_len);
    png_job job = {0};
    job.row = malloc((size_t)w * (size_t)scale);
    if (!tmp || !job.row) {
        free(tmp);
        free(job.row);
        say(err, err_len, "cannot write", path, "out of memory");
        return -1;
    }
    snprintf(tmp, tmp_len, "%s.tmpXXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        say(err, err_len, "cannot write", path, strerror(errno));
        free(tmp);
        free(job.row);
        return -1;
    }
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask); /* mkstemp makes 0600; give the usual mode */
    job.file = fdopen(fd, "wb");
    job.pixels = pixels;
    job.w = w;
    job.h = h;
    job.stride = stride;
    job.scale = scale;
    job.palette = palette;
    int rc = job.file ? encode(&job) : -1;
    int saved = errno;
    if (job.file) {
        if (fflush(job.file) != 0 || ferror(job.file))
            rc = -1, saved = errno;
        if (fclose(job.file) != 0 && rc == 0)
            rc = -1, saved = errno;
    } else {
        close(fd);
    }
    if (rc == 0 && rename(tmp, path) != 0) {
        rc = -1;
        saved = errno;
    }
    if (rc != 0) {
        unlink(tmp);
        say(err, err_len, "cannot write", path,
            saved ? strerror(saved) : "PNG encoding failed");
    }
    free(tmp);
    free(job.row);
    return rc;
}
