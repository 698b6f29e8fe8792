/* bmp_load.c - LOAD BMP's drawing (gfx_bmp.h): uncompressed 1, 4, 8 and
 * 24-bit BMP files drawn as the firmware draws them, each colour through
 * the mode's rule. */
#include "gfx_bmp.h"
#include "gfx_dither.h"
#include "internal.h"

#include <string.h>

static uint32_t rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
           (uint32_t)p[3] << 24;
}

static unsigned rd16(const uint8_t *p)
{
    return (unsigned)p[0] | (unsigned)p[1] << 8;
}

/* The stored value a 24-bit colour becomes: RGB121 in the 4-bit modes;
 * in MODE 1 set when any of its bytes is &H40 or more. */
static gfx_ink ink(const gfx_surf *s, uint32_t rgb)
{
    if (s->bpp == 1)
        return (rgb & 0xC0C0C0u) != 0;
    return gfx_fmt_colour(s->fmt, rgb);
}

/* A BMP file's header as the decoder needs it. */
typedef struct bmp_hdr {
    const uint8_t *d;
    size_t n;
    uint32_t off;
    int32_t w, hs;
    long long h;
    unsigned bpp;
    uint32_t comp; /* 0, or 1 RLE8 / 2 RLE4 (rle holds the indexes) */
    size_t row;
    uint32_t pal[256];
    const uint8_t *rle; /* RLE: w x h palette indexes, file line order */
    /* 16 bits: each field's mask, shift and largest value (max 1 for an
     * empty mask, whose field is then 0) */
    uint32_t mask[3];
    int shift[3];
    uint32_t max[3];
} bmp_hdr;

/* The firmware's checks of the header, in its order; NULL or its text. */
static const char *bmp_parse(const uint8_t *d, size_t n, bmp_hdr *b)
{
    if (n < 54 || d[0] != 'B' || d[1] != 'M')
        return "BMP: Invalid file signature (not a BMP file)";
    uint32_t off = rd32(d + 10), isz = rd32(d + 14);
    int32_t w = (int32_t)rd32(d + 18), hs = (int32_t)rd32(d + 22);
    unsigned bpp = rd16(d + 28);
    uint32_t comp = rd32(d + 30), used = rd32(d + 46);
    long long h = hs < 0 ? -(long long)hs : hs;
    if (w == 0 || h == 0)
        return "BMP: Invalid file signature (not a BMP file)";
    if (w < 0 || w > 3840 || h > 2160)
        return "BMP: Image dimensions invalid or exceed 3840x2160";
    if (isz != 40 && isz != 108 && isz != 124)
        return "Unsupported BMP header format";
    if (comp == 1 && bpp != 8)
        return "RLE8 compression requires 8-bit color";
    if (comp == 2 && bpp != 4)
        return "RLE4 compression requires 4-bit color";
    if (comp == 3 && bpp != 16)
        return "BI_BITFIELDS only supported with 16-bit color";
    if (comp > 3)
        return "Unsupported compression format";
    if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24)
        return "Unsupported bit depth";
    if (bpp == 16) {
        /* RGB555 unless BI_BITFIELDS masks follow the info header before
         * the pixels (the firmware reads them there even after a V4 or
         * V5 header, which holds masks of its own) */
        static const uint32_t dflt[3] = {0x7C00, 0x03E0, 0x001F};
        size_t at = 14 + (size_t)isz;
        for (int i = 0; i < 3; i++)
            b->mask[i] = dflt[i];
        if (comp == 3 && at + 12 <= off) {
            if (at + 12 > n)
                return "Failed to read bitfield masks";
            for (int i = 0; i < 3; i++)
                b->mask[i] = rd32(d + at + 4 * (size_t)i);
        }
        for (int i = 0; i < 3; i++) { /* the lowest run of set bits */
            uint32_t m = b->mask[i];
            int sh = 0, bits = 0;
            while (m && !(m & 1)) {
                m >>= 1;
                sh++;
            }
            while (m & 1) {
                m >>= 1;
                bits++;
            }
            b->shift[i] = sh;
            b->max[i] = bits ? (1u << bits) - 1 : 1;
        }
    }
    b->d = d;
    b->n = n;
    b->off = off;
    b->w = w;
    b->hs = hs;
    b->h = h;
    b->bpp = bpp;
    b->comp = comp == 3 ? 0 : comp; /* BI_BITFIELDS rows are plain */
    b->rle = NULL;
    memset(b->pal, 0, sizeof b->pal);
    if (bpp <= 8) {
        uint32_t np = 1u << bpp;
        if (used && used < np)
            np = used;
        size_t po = 14 + (size_t)isz;
        for (uint32_t i = 0; i < np && po + 4 * i + 3 < n; i++)
            b->pal[i] = (uint32_t)d[po + 4 * i + 2] << 16 | (uint32_t)d[po + 4 * i + 1] << 8 |
                        d[po + 4 * i];
    }
    b->row = ((size_t)bpp * (size_t)w + 31) / 32 * 4;
    return NULL;
}

/* The bytes of image row iy (0 = top), NULL when the file is cut short
 * before it. */
static const uint8_t *bmp_row(const bmp_hdr *b, long long iy)
{
    long long r = b->hs < 0 ? iy : b->h - 1 - iy; /* the file's row */
    if (b->comp)
        return b->rle ? b->rle + (size_t)r * (size_t)b->w : NULL;
    size_t at = (size_t)b->off + (size_t)r * b->row;
    if (b->off > b->n || at + b->row > b->n)
        return NULL;
    return b->d + at;
}

/* The RGB888 colour of pixel ix of a row. */
static uint32_t bmp_pixel(const bmp_hdr *b, const uint8_t *p, int32_t ix)
{
    if (b->comp) /* decoded RLE: one index a byte */
        return b->pal[p[ix]];
    if (b->bpp == 24)
        return (uint32_t)p[ix * 3 + 2] << 16 | (uint32_t)p[ix * 3 + 1] << 8 | p[ix * 3];
    if (b->bpp == 8)
        return b->pal[p[ix]];
    if (b->bpp == 16) { /* each field scaled to 0..255, kept to 8 bits */
        uint32_t v = (uint32_t)p[ix * 2] | (uint32_t)p[ix * 2 + 1] << 8, rgb = 0;
        for (int i = 0; i < 3; i++)
            rgb = rgb << 8 | (uint8_t)(((v & b->mask[i]) >> b->shift[i]) * 255u / b->max[i]);
        return rgb;
    }
    if (b->bpp == 4)
        return b->pal[(p[ix / 2] >> (ix & 1 ? 0 : 4)) & 15];
    return b->pal[(p[ix / 8] >> (7 - ix % 8)) & 1];
}

const char *gfx_bmp_load(gfx_state *gs, const uint8_t *d, size_t n, int x, int y,
                         int xr, int yr)
{
    return gfx_bmp_load_dither(gs, d, n, x, y, -1, xr, yr);
}

const char *gfx_bmp_load_dither(gfx_state *gs, const uint8_t *d, size_t n, int x, int y,
                                int dither, int xr, int yr)
{
    bmp_hdr b;
    const char *msg = bmp_parse(d, n, &b);
    if (msg)
        return msg;
    uint8_t *idx = NULL;
    if (b.comp) { /* decoded whole first: a damaged file draws nothing */
        size_t px = (size_t)b.w * (size_t)b.h;
        idx = gs->mem.alloc(gs->mem.ctx, px);
        size_t *starts = gs->mem.alloc(gs->mem.ctx, (size_t)b.h * sizeof *starts);
        msg = idx && starts ? gfx_bmp_rle(d, n, b.off, b.w, (int)b.h, b.comp == 2, starts, idx)
                            : "Not enough memory";
        if (starts)
            gs->mem.release(gs->mem.ctx, starts);
        if (msg) {
            if (idx)
                gs->mem.release(gs->mem.ctx, idx);
            return msg;
        }
        b.rle = idx;
    }
    gfx_dither dt;
    uint32_t *line = NULL;
    if (dither >= 0) {
        line = gs->mem.alloc(gs->mem.ctx, (size_t)b.w * sizeof *line);
        if (!line || gfx_dither_init(&dt, &gs->mem, dither, b.w)) {
            if (line)
                gs->mem.release(gs->mem.ctx, line);
            if (idx)
                gs->mem.release(gs->mem.ctx, idx);
            return "BMP: Failed to allocate error buffers";
        }
    }
    gfx_surf s = gfx_surf_target(gs);
    for (long long iy = 0; iy < b.h; iy++) {
        const uint8_t *p = bmp_row(&b, iy);
        if (!p)
            continue; /* [compat] a short file: the rows that are there */
        long long sy = iy - yr + y;
        if (iy < yr || sy < 0 || sy >= s.h)
            continue;
        if (line) { /* the whole row is dithered, cropped or not */
            for (int32_t ix = 0; ix < b.w; ix++)
                line[ix] = bmp_pixel(&b, p, ix);
            gfx_dither_row(&dt, line);
            for (int32_t ix = xr; ix < b.w; ix++) {
                long long sx = (long long)ix - xr + x;
                if (sx >= 0 && sx < s.w)
                    gfx_surf_put(&s, (int)sx, (int)sy, ink(&s, line[ix]));
            }
            continue;
        }
        for (int32_t ix = xr; ix < b.w; ix++) {
            long long sx = (long long)ix - xr + x;
            if (sx < 0 || sx >= s.w)
                continue;
            gfx_surf_put(&s, (int)sx, (int)sy, ink(&s, bmp_pixel(&b, p, ix)));
        }
    }
    if (line) {
        gfx_dither_free(&dt);
        gs->mem.release(gs->mem.ctx, line);
    }
    if (idx)
        gs->mem.release(gs->mem.ctx, idx);
    return NULL;
}

const char *gfx_bmp_size(const uint8_t *d, size_t n, int *w, int *h)
{
    bmp_hdr b;
    const char *msg = bmp_parse(d, n, &b);
    if (!msg && b.comp)
        msg = "RLE-compressed BMP files are not supported here yet";
    if (!msg) {
        *w = b.w;
        *h = (int)b.h;
    }
    return msg;
}

const char *gfx_bmp_rgb121(const uint8_t *d, size_t n, uint8_t *out, size_t cap)
{
    bmp_hdr b;
    const char *msg = bmp_parse(d, n, &b);
    if (!msg && b.comp)
        msg = "RLE-compressed BMP files are not supported here yet";
    if (msg)
        return msg;
    size_t rowb = (size_t)b.w / 2;
    for (long long iy = 0; iy < b.h; iy++) {
        const uint8_t *p = bmp_row(&b, iy);
        uint8_t *o = out + (size_t)iy * rowb;
        if ((size_t)(iy + 1) * rowb > cap)
            break;
        for (size_t k = 0; k < rowb; k++) {
            uint8_t lo = p ? gfx_rgb121(bmp_pixel(&b, p, (int32_t)(2 * k))) : 0;
            uint8_t hi = p ? gfx_rgb121(bmp_pixel(&b, p, (int32_t)(2 * k + 1))) : 0;
            o[k] = (uint8_t)(lo | hi << 4);
        }
    }
    return NULL;
}

void gfx_image_draw(gfx_state *gs, int x, int y, int w, int h, const uint32_t *px)
{
    gfx_surf s = gfx_surf_target(gs);
    for (int r = 0; r < h; r++) {
        long long sy = (long long)y + r;
        if (sy < 0 || sy >= s.h)
            continue;
        for (int c = 0; c < w; c++) {
            long long sx = (long long)x + c;
            uint32_t v = px[(size_t)r * (size_t)w + (size_t)c];
            if (sx >= 0 && sx < s.w && !(v & GFX_IMG_SKIP))
                gfx_surf_put(&s, (int)sx, (int)sy, ink(&s, v));
        }
    }
}
