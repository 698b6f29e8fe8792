/* PNG output of 4bpp RGB121 images; see png_out.h. */
#define _POSIX_C_SOURCE 200809L
#include "png_out.h"
#include "out_file.h"

#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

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
    const uint32_t *rgb; /* set: a 0xRRGGBB image, w a row, written as RGB */
    uint8_t *row;
    int write_errno; /* errno of the first failed write, 0 if none */
} png_job;

/* Our own output and error functions: libpng's defaults print "libpng
 * error: Write Error" on stderr and lose errno, and the caller reports a
 * failure in one line of its own. */
static void write_data(png_structp png, png_bytep data, size_t len)
{
    png_job *job = png_get_io_ptr(png);
    errno = 0;
    if (fwrite(data, 1, len, job->file) != len) {
        job->write_errno = errno ? errno : EIO;
        png_error(png, "write failed");
    }
}

static void flush_data(png_structp png)
{
    png_job *job = png_get_io_ptr(png);
    errno = 0;
    if (fflush(job->file) != 0) {
        job->write_errno = errno ? errno : EIO;
        png_error(png, "write failed");
    }
}

static void on_error(png_structp png, png_const_charp msg)
{
    (void)msg;
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static int encode(png_job *job)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL,
                                              on_error, on_warning);
    if (!png)
        return -1;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : NULL);
        return -1;
    }
    png_set_write_fn(png, job, write_data, flush_data);
    int out_w = job->w * job->scale, out_h = job->h * job->scale;
    if (job->rgb) {
        png_set_IHDR(png, info, (png_uint_32)out_w, (png_uint_32)out_h, 8,
                     PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        for (int y = 0; y < out_h; y++) {
            const uint32_t *src = job->rgb + (size_t)(y / job->scale) * (size_t)job->w;
            for (int x = 0; x < out_w; x++) {
                uint32_t c = src[x / job->scale];
                job->row[3 * x] = (uint8_t)(c >> 16);
                job->row[3 * x + 1] = (uint8_t)(c >> 8);
                job->row[3 * x + 2] = (uint8_t)c;
            }
            png_write_row(png, job->row);
        }
        png_write_end(png, info);
        png_destroy_write_struct(&png, &info);
        return 0;
    }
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

static int write_job(const char *path, png_job *jobp, char *err, size_t err_len);

int plat_png_write_rgb(const char *path, const uint32_t *rgb, int w, int h,
                       int scale, char *err, size_t err_len)
{
    if (w < 1 || h < 1 || scale < 1 || (long)w * scale > 65536 ||
        (long)h * scale > 65536) {
        say(err, err_len, "cannot write", path, "bad image size");
        return -1;
    }
    png_job job = {0};
    job.rgb = rgb;
    job.w = w;
    job.h = h;
    job.scale = scale;
    job.row = malloc((size_t)w * (size_t)scale * 3);
    if (!job.row) {
        say(err, err_len, "cannot write", path, "out of memory");
        return -1;
    }
    return write_job(path, &job, err, err_len);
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
    png_job job = {0};
    job.row = malloc((size_t)w * (size_t)scale);
    if (!job.row) {
        say(err, err_len, "cannot write", path, "out of memory");
        return -1;
    }
    job.pixels = pixels;
    job.w = w;
    job.h = h;
    job.stride = stride;
    job.scale = scale;
    job.palette = palette;
    return write_job(path, &job, err, err_len);
}

/* Writes the prepared job to path (atomically); frees job->row. */
static int write_job(const char *path, png_job *jobp, char *err, size_t err_len)
{
    png_job job = *jobp;
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        say(err, err_len, "cannot write", path, "it is a directory");
        free(job.row);
        return -1;
    }
    plat_out out;
    if (plat_out_open(&out, path, err, err_len) != 0) {
        free(job.row);
        return -1;
    }
    job.file = out.f;
    int encoded = encode(&job) == 0;
    int e = plat_out_commit(&out, encoded);
    int rc = 0;
    if (!encoded) {
        say(err, err_len, "cannot write", path,
            job.write_errno ? strerror(job.write_errno) : "PNG encoding failed");
        rc = -1;
    } else if (e) {
        say(err, err_len, "cannot write", path, strerror(e));
        rc = -1;
    }
    free(job.row);
    return rc;
}
