/* blit_mem.c - 4-bit images that are not blit buffers: BLIT MEMORY's
 * packed nibbles, BLIT COMPRESSED's run-length bytes and BLIT FLASH's
 * flash slot images, drawn with the firmware's clipping (graphics/Blit.c
 * and RGB121.c, read for their rules). Only what lands on the buffer is
 * visited, so sizes far off the screen cost nothing. */
#include "gfx_blit.h"
#include "internal.h"

/* A palette index as this surface stores it. [compat] the firmware writes
 * the nibbles straight into the buffer whatever the mode; on the 8- and
 * 16-bit modes raymite draws the index's nominal colour instead. */
static gfx_ink index_ink(const gfx_surf *s, unsigned v)
{
    if (s->bpp >= 8)
        return gfx_surf_colour(s, (int32_t)gfx_palette_nominal[v & 15]);
    return gfx_surf_ink(s, v);
}

static unsigned nib(const uint8_t *p, long long i)
{
    return (i & 1) ? (unsigned)(p[i >> 1] >> 4) : (unsigned)(p[i >> 1] & 15);
}

/* The columns [*c0, *c1) of a w-wide image at x that are on a W-wide
 * surface; false when none. */
static bool clip(long long x, long long w, int W, long long *c0, long long *c1)
{
    *c0 = x < 0 ? -x : 0;
    *c1 = x + w > W ? W - x : w;
    return *c0 < *c1;
}

void gfx_blit_packed(gfx_state *gs, const uint8_t *src, int x, int y, int w, int h,
                     int skip)
{
    if (w < 1 || h < 1)
        return;
    gfx_surf s = gfx_surf_target(gs);
    long long c0, c1, r0, r1;
    if (!clip(x, w, s.w, &c0, &c1) || !clip(y, h, s.h, &r0, &r1))
        return;
    for (long long r = r0; r < r1; r++)
        for (long long c = c0; c < c1; c++) {
            unsigned v = nib(src, r * w + c);
            if ((int)v != skip)
                gfx_surf_put(&s, (int)(x + c), (int)(y + r), index_ink(&s, v));
        }
}

/* The run-length decoder as the firmware's behaves: each byte is a run,
 * colour in the high nibble, count in the low one. The first byte is
 * taken when decoding starts; a run whose count is 0 lasts 256 pixels
 * (the counter wraps), except as the very first byte, which then gives
 * no pixel at all. */
typedef struct rle {
    const uint8_t *p;
    size_t at, n; /* next byte, bytes there are */
} rle;

/* The next run: its colour and length; false when the bytes run out. */
static bool next_run(rle *d, bool first, unsigned *colour, long long *len)
{
    if (d->at >= d->n)
        return false;
    uint8_t b = d->p[d->at++];
    unsigned count = b & 15;
    if (first && count == 0)
        return next_run(d, false, colour, len);
    *colour = b >> 4;
    *len = count ? count : 256;
    return true;
}

long long gfx_rle_bytes(const uint8_t *src, size_t avail, long long pixels)
{
    rle d = {src, 0, avail};
    long long done = 0;
    unsigned c;
    long long len;
    bool first = true;
    while (done < pixels) {
        if (!next_run(&d, first, &c, &len))
            return -1;
        first = false;
        done += len;
    }
    return (long long)d.at;
}

void gfx_blit_rle(gfx_state *gs, const uint8_t *src, size_t avail, int x, int y, int w,
                  int h, int skip)
{
    if (w < 1 || h < 1)
        return;
    gfx_surf s = gfx_surf_target(gs);
    long long c0, c1, r0, r1;
    if (!clip(x, w, s.w, &c0, &c1) || !clip(y, h, s.h, &r0, &r1))
        return;
    rle d = {src, 0, avail};
    long long i = 0, total = (long long)w * h, end = r1 * w;
    unsigned c;
    long long len;
    bool first = true;
    while (i < total && i < end && next_run(&d, first, &c, &len)) {
        first = false;
        long long stop = i + len < total ? i + len : total;
        if ((int)c != skip) {
            gfx_ink v = index_ink(&s, c);
            /* the run row by row, each row's part on the surface */
            for (long long k = i; k < stop;) {
                long long r = k / w, col = k % w;
                long long seg = w - col < stop - k ? w - col : stop - k;
                if (r >= r0) {
                    long long a = col > c0 ? col : c0;
                    long long b = col + seg < c1 ? col + seg : c1;
                    for (long long q = a; q < b; q++)
                        gfx_surf_put(&s, (int)(x + q), (int)(y + r), v);
                } else if (stop > r0 * w) {
                    /* jump to the first visible row */
                    k = r0 * w;
                    continue;
                } else {
                    break;
                }
                k += seg;
            }
        }
        i = stop;
    }
}

void gfx_blit_image(gfx_state *gs, gfx_buf to, const uint8_t *img, size_t bytes, int iw,
                    int sx, int sy, int w, int h, int dx, int dy, int skip)
{
    if (w < 1 || h < 1)
        return;
    gfx_buf db = gfx_fb_resolve(gs, to);
    gfx_surf d = gfx_surf_of(gs, db);
    long long c0, c1, r0, r1;
    if (!clip(dx, w, d.w, &c0, &c1) || !clip(dy, h, d.h, &r0, &r1))
        return;
    if (gfx_buf_shown(db))
        gs->n_drawn = true;
    size_t stride = ((size_t)iw + 1) / 2;
    for (long long r = r0; r < r1; r++) {
        size_t row = (size_t)(sy + r) * stride;
        for (long long c = c0; c < c1; c++) {
            long long px = sx + c;
            size_t at = row + (size_t)(px >> 1);
            /* past the slot's end the flash reads erased, 0xFF */
            uint8_t b = at < bytes ? img[at] : 0xFF;
            unsigned v = (px & 1) ? (unsigned)(b >> 4) : (unsigned)(b & 15);
            if ((int)v != skip)
                gfx_surf_put(&d, (int)(dx + c), (int)(dy + r), index_ink(&d, v));
        }
    }
}

/* ---- BLIT MEMORY332: [count][value] byte pairs of RGB332 values, runs
 * crossing rows; a count of 0 gives no pixel. */
long long gfx_rle332_bytes(const uint8_t *src, size_t avail, long long pixels)
{
    size_t at = 0;
    long long done = 0;
    while (done < pixels) {
        if (avail - at < 2)
            return -1;
        done += src[at];
        at += 2;
    }
    return (long long)at;
}

void gfx_blit_rle332(gfx_state *gs, const uint8_t *src, size_t avail, int x, int y, int w,
                     int h, int skip)
{
    if (w < 1 || h < 1)
        return;
    gfx_surf s = gfx_surf_target(gs);
    long long c0, c1, r0, r1;
    if (!clip(x, w, s.w, &c0, &c1) || !clip(y, h, s.h, &r0, &r1))
        return;
    long long i = 0, total = (long long)w * h, end = r1 * w;
    for (size_t at = 0; i < total && i < end && avail - at >= 2; at += 2) {
        long long stop = i + src[at] < total ? i + src[at] : total;
        unsigned v = src[at + 1];
        if ((int)v != skip)
            for (long long k = i < r0 * w ? r0 * w : i; k < stop; k++) {
                long long col = k % w;
                if (col >= c0 && col < c1)
                    gfx_surf_put(&s, (int)(x + col), (int)(y + k / w), v);
            }
        i = stop;
    }
}
