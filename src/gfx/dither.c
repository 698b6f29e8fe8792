/* dither.c - LOAD BMP's error diffusion (the firmware's BmpDecoder dither
 * modes): each row of RGB888 colours, top row first, is turned into
 * colours of RGB121, RGB222 or RGB332 with the error spread by
 * Floyd-Steinberg (7, 3, 5, 1 sixteenths) or Atkinson (an eighth each to
 * x+1, x+2, the next row's x-1, x, x+1 and x two rows down) in C's
 * truncating integer division. As in the firmware, the rows two below
 * are cleared before each row, so Atkinson's share two rows down never
 * arrives. */
#include "gfx_dither.h"

#include <string.h>

int gfx_dither_init(gfx_dither *d, const ray_alloc *mem, int mode, int w)
{
    memset(d, 0, sizeof *d);
    d->method = mode >> 2;
    d->format = mode & 3;
    d->w = w;
    d->mem = *mem;
    d->buf = mem->alloc(mem->ctx, (size_t)w * 9 * sizeof(int));
    if (!d->buf)
        return -1;
    memset(d->buf, 0, (size_t)w * 9 * sizeof(int));
    d->cur = d->buf;
    d->nxt = d->buf + (size_t)w * 3;
    d->nx2 = d->buf + (size_t)w * 6;
    return 0;
}

void gfx_dither_free(gfx_dither *d)
{
    if (d->buf)
        d->mem.release(d->mem.ctx, d->buf);
    d->buf = NULL;
}

static int clamp255(int v)
{
    return v < 0 ? 0 : v > 255 ? 255 : v;
}

/* a clamped channel to the format's levels and back to 0..255 */
static int level(int v, int steps)
{
    return (v * steps + 127) / 255 * 255 / steps;
}

static void quantise(int format, const int in[3], int out[3])
{
    switch (format) {
    case 0: /* RGB121: red and blue at 128, green in 4 levels of 85 */
        out[0] = in[0] >= 128 ? 255 : 0;
        out[1] = (in[1] * 3 + 127) / 255 * 85;
        out[2] = in[2] >= 128 ? 255 : 0;
        break;
    case 1: /* RGB222 */
        for (int c = 0; c < 3; c++)
            out[c] = (in[c] * 3 + 127) / 255 * 85;
        break;
    default: /* RGB332 */
        out[0] = level(in[0], 7);
        out[1] = level(in[1], 7);
        out[2] = level(in[2], 3);
        break;
    }
}

static void spread(int *row, int x, int w, const int err[3], int num, int den)
{
    if (x < 0 || x >= w)
        return;
    for (int c = 0; c < 3; c++)
        row[x * 3 + c] += err[c] * num / den;
}

void gfx_dither_row(gfx_dither *d, uint32_t *rgb)
{
    int w = d->w;
    memset(d->nxt, 0, (size_t)w * 3 * sizeof(int));
    if (d->method)
        memset(d->nx2, 0, (size_t)w * 3 * sizeof(int));
    for (int x = 0; x < w; x++) {
        int old[3], now[3], err[3];
        for (int c = 0; c < 3; c++)
            old[c] = clamp255((int)(rgb[x] >> (16 - 8 * c) & 255) + d->cur[x * 3 + c]);
        quantise(d->format, old, now);
        for (int c = 0; c < 3; c++)
            err[c] = old[c] - now[c];
        if (!d->method) {
            spread(d->cur, x + 1, w, err, 7, 16);
            spread(d->nxt, x - 1, w, err, 3, 16);
            spread(d->nxt, x, w, err, 5, 16);
            spread(d->nxt, x + 1, w, err, 1, 16);
        } else {
            spread(d->cur, x + 1, w, err, 1, 8);
            spread(d->cur, x + 2, w, err, 1, 8);
            spread(d->nxt, x - 1, w, err, 1, 8);
            spread(d->nxt, x, w, err, 1, 8);
            spread(d->nxt, x + 1, w, err, 1, 8);
            spread(d->nx2, x, w, err, 1, 8);
        }
        rgb[x] = (uint32_t)now[0] << 16 | (uint32_t)now[1] << 8 | (uint32_t)now[2];
    }
    int *t = d->cur; /* the next row's errors become current */
    d->cur = d->nxt;
    if (d->method) {
        d->nxt = d->nx2;
        d->nx2 = t;
    } else {
        d->nxt = t;
    }
}
