/* Frame files of the scene tool (see frames.h): the only code in bench/ that
 * writes or reads per-pose output files. */
#include "frames.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "png_out.h"

static void path_of(char *buf, size_t len, const char *dir, int pose,
                    const char *ext)
{
    snprintf(buf, len, "%s/pose%02d.%s", dir, pose, ext);
}

static int write_file(const char *path, const void *bytes, size_t n,
                      char *err, size_t err_len)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        snprintf(err, err_len, "cannot create %s: %s", path, strerror(errno));
        return -1;
    }
    size_t put = fwrite(bytes, 1, n, f);
    if (fclose(f) != 0 || put != n) {
        snprintf(err, err_len, "cannot write %s", path);
        return -1;
    }
    return 0;
}

/* Reads exactly n bytes of `path` into buf; the file must be n bytes. */
static int read_file(const char *path, void *buf, size_t n, char *err,
                     size_t err_len)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, err_len, "cannot open %s: %s", path, strerror(errno));
        return -1;
    }
    size_t got = fread(buf, 1, n, f);
    int more = fgetc(f);
    fclose(f);
    if (got != n || more != EOF) {
        snprintf(err, err_len, "%s is not %zu bytes long", path, n);
        return -1;
    }
    return 0;
}

static void put_le32(uint8_t *out, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        out[i] = (uint8_t)(v >> (8 * i));
}

static uint32_t get_le32(const uint8_t *in)
{
    return (uint32_t)in[0] | (uint32_t)in[1] << 8 | (uint32_t)in[2] << 16 |
           (uint32_t)in[3] << 24;
}

static uint32_t float_bits(float v)
{
    uint32_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}

static size_t frame_bytes(const frame *f)
{
    return (size_t)(f->width + 1) / 2 * (size_t)f->height;
}

int frames_dump(const char *dir, const frame *f, char *err, size_t err_len)
{
    char path[4096];
    path_of(path, sizeof path, dir, f->pose, "fb");
    if (write_file(path, f->pixels, frame_bytes(f), err, err_len))
        return -1;
    uint8_t *dist = malloc((size_t)f->width * 4);
    if (!dist) {
        snprintf(err, err_len, "out of memory");
        return -1;
    }
    for (int c = 0; c < f->width; c++)
        put_le32(dist + 4 * c, float_bits(f->dist[c]));
    path_of(path, sizeof path, dir, f->pose, "dist");
    int bad = write_file(path, dist, (size_t)f->width * 4, err, err_len);
    free(dist);
    if (bad)
        return -1;
    path_of(path, sizeof path, dir, f->pose, "wall");
    return write_file(path, f->wall, (size_t)f->width, err, err_len);
}

int frames_png(const char *dir, const frame *f, char *err, size_t err_len)
{
    char path[4096];
    path_of(path, sizeof path, dir, f->pose, "png");
    return plat_png_write_4bpp(path, f->pixels, f->width, f->height,
                               (f->width + 1) / 2, plat_palette_manual, 1,
                               err, err_len);
}

static int pixel(const uint8_t *px, int stride, int x, int y)
{
    uint8_t b = px[(size_t)y * (size_t)stride + (size_t)x / 2];
    return x % 2 ? b >> 4 : b & 15;
}

/* Distance in units in the last place between two floats' bit patterns
 * (sign-magnitude mapped onto one ordered line). */
static uint32_t ulps(uint32_t a, uint32_t b)
{
    int64_t ia = (a & 0x80000000u) ? -(int64_t)(a & 0x7fffffffu) : (int64_t)a;
    int64_t ib = (b & 0x80000000u) ? -(int64_t)(b & 0x7fffffffu) : (int64_t)b;
    int64_t d = ia > ib ? ia - ib : ib - ia;
    return d > 0xffffffff ? 0xffffffffu : (uint32_t)d;
}

int frames_compare(const char *dir, const frame *f, frame_diff *d, char *err,
                   size_t err_len)
{
    memset(d, 0, sizeof *d);
    d->col_lo = -1;
    d->col_hi = -1;
    size_t n = frame_bytes(f);
    size_t w = (size_t)f->width;
    uint8_t *other = malloc(n + 5 * w);
    char *col_flag = calloc(w, 1);
    int rc = -1;
    if (!other || !col_flag) {
        snprintf(err, err_len, "out of memory");
        goto done;
    }
    uint8_t *odist = other + n, *owall = other + n + 4 * w;
    char path[4096];
    path_of(path, sizeof path, dir, f->pose, "fb");
    if (read_file(path, other, n, err, err_len))
        goto done;
    path_of(path, sizeof path, dir, f->pose, "dist");
    if (read_file(path, odist, 4 * w, err, err_len))
        goto done;
    path_of(path, sizeof path, dir, f->pose, "wall");
    if (read_file(path, owall, w, err, err_len))
        goto done;
    int stride = (f->width + 1) / 2;
    for (int y = 0; y < f->height; y++)
        for (int x = 0; x < f->width; x++) {
            if (pixel(f->pixels, stride, x, y) == pixel(other, stride, x, y))
                continue;
            if (d->pixels++ == 0) {
                d->first_x = x;
                d->first_y = y;
            }
            col_flag[x] = 1;
        }
    for (int c = 0; c < f->width; c++) {
        uint32_t a = float_bits(f->dist[c]), b = get_le32(odist + 4 * c);
        if (a != b) {
            d->dist_cols++;
            uint32_t u = ulps(a, b);
            if (u > d->dist_max_ulps)
                d->dist_max_ulps = u;
        }
        if (f->wall[c] != owall[c])
            d->wall_cols++;
        if (col_flag[c]) {
            if (d->col_lo < 0)
                d->col_lo = c;
            d->col_hi = c;
            d->pixel_cols++;
            if (a == b)
                d->pixel_cols_same_dist++;
        }
    }
    rc = 0;
done:
    free(other);
    free(col_flag);
    return rc;
}
