/* bmp_rle.c - the RLE8 / RLE4 pixel data of LOAD BMP, decoded to one
 * palette index a pixel as the firmware's BmpDecoder.c reads it: first a
 * scan that finds where each line starts (a file that ends before every
 * line or the end-of-bitmap code is found is refused whole), then each
 * line decoded from its start until its end-of-line or end-of-bitmap
 * code; a delta moves right by dx only. */
#include "gfx_bmp.h"

#include <string.h>

typedef struct rd {
    const uint8_t *d;
    size_t n, at;
} rd;

static bool get(rd *r, uint8_t *v)
{
    if (r->at >= r->n)
        return false;
    *v = r->d[r->at++];
    return true;
}

static bool skip(rd *r, size_t k)
{
    if (r->n - r->at < k || r->at > r->n)
        return false;
    r->at += k;
    return true;
}

/* Bytes an absolute run of k pixels occupies, with its word padding. */
static size_t abs_bytes(unsigned k, bool rle4)
{
    size_t b = rle4 ? (k + 1) / 2 : k;
    return b + (b & 1);
}

/* The line-start scan: start[i] for each file line i that has one (0 =
 * none: skipped by a delta or past the end-of-bitmap code). */
static bool scan(rd *r, int h, bool rle4, size_t *start)
{
    int line = 0;
    while (line < h) {
        start[line] = r->at;
        for (;;) {
            uint8_t c, v, dx, dy;
            if (!get(r, &c) || !get(r, &v))
                return false;
            if (c)
                continue; /* a run: count and value */
            if (v == 0) {
                line++;
                break;
            }
            if (v == 1)
                return true;
            if (v == 2) {
                if (!get(r, &dx) || !get(r, &dy))
                    return false;
                if (dy) {
                    line += dy;
                    break;
                }
                continue;
            }
            if (!skip(r, abs_bytes(v, rle4)))
                return false;
        }
    }
    return true;
}

/* One line from its start into row[0..w-1] (zeroed first). */
static bool line(rd *r, int w, bool rle4, uint8_t *row)
{
    memset(row, 0, (size_t)w);
    int x = 0;
    for (;;) {
        uint8_t c, v, b;
        if (!get(r, &c) || !get(r, &v))
            return false;
        if (c) { /* c pixels of v (RLE4: its two nibbles in turn) */
            for (int i = 0; i < c && x < w; i++)
                row[x++] = rle4 ? (uint8_t)(i & 1 ? v & 15 : v >> 4) : v;
            continue;
        }
        if (v == 0 || v == 1)
            return true;
        if (v == 2) {
            uint8_t dx, dy;
            if (!get(r, &dx) || !get(r, &dy))
                return false;
            x += dx;
            continue;
        }
        if (!rle4) { /* v literal pixels; reading stops at the right edge */
            for (int i = 0; i < v && x < w; i++, x++)
                if (!get(r, &row[x]))
                    return false;
            if (v & 1)
                get(r, &b);
            continue;
        }
        int left = v;
        for (int i = 0; i < (v + 1) / 2; i++) {
            if (!get(r, &b))
                return false;
            if (x < w)
                row[x++] = b >> 4;
            if (left > 1 && x < w)
                row[x++] = b & 15;
            left -= 2;
        }
        if (((v + 1) / 2) & 1)
            get(r, &b);
    }
}

const char *gfx_bmp_rle(const uint8_t *d, size_t n, size_t off, int w, int h, bool rle4,
                        size_t *starts, uint8_t *idx)
{
    rd r = {d, n, off};
    memset(starts, 0, (size_t)h * sizeof *starts);
    if (off > n || !scan(&r, h, rle4, starts))
        return "Failed to build line start table";
    for (int i = 0; i < h; i++) {
        uint8_t *row = idx + (size_t)i * (size_t)w;
        if (!starts[i]) {
            /* [compat] the firmware decodes such a line from the file's
             * first byte (its table entry is 0); here it is index 0 */
            memset(row, 0, (size_t)w);
            continue;
        }
        rd lr = {d, n, starts[i]};
        if (!line(&lr, w, rle4, row))
            return "Failed to decode RLE line";
    }
    return NULL;
}
