/* bmp_load.c - LOAD BMP's drawing (gfx_bmp.h): uncompressed 1, 4, 8 and
 * 24-bit BMP files drawn as the firmware draws them, each colour through
 * the mode's rule. */
#include "gfx_bmp.h"
#include "internal.h"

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

const char *gfx_bmp_load(gfx_state *gs, const uint8_t *d, size_t n, int x, int y,
                         int xr, int yr)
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
    if (comp != 0 || bpp == 16)
        return "LOAD BMP of RLE or 16-bit files is not supported yet";
    uint32_t pal[256] = {0};
    if (bpp <= 8) {
        uint32_t np = 1u << bpp;
        if (used && used < np)
            np = used;
        size_t po = 14 + (size_t)isz;
        for (uint32_t i = 0; i < np && po + 4 * i + 3 < n; i++)
            pal[i] = (uint32_t)d[po + 4 * i + 2] << 16 | (uint32_t)d[po + 4 * i + 1] << 8 |
                     d[po + 4 * i];
    }
    size_t row = ((size_t)bpp * (size_t)w + 31) / 32 * 4;
    gfx_surf s = gfx_surf_target(gs);
    for (long long r = 0; r < h; r++) {
        size_t at = (size_t)off + (size_t)r * row;
        if (off > n || at + row > n)
            break; /* [compat] a short file: the rows that are there */
        const uint8_t *p = d + at;
        long long iy = hs < 0 ? r : h - 1 - r; /* image row, 0 = top */
        long long sy = iy - yr + y;
        if (iy < yr || sy < 0 || sy >= s.h)
            continue;
        for (int32_t ix = xr; ix < w; ix++) {
            long long sx = (long long)ix - xr + x;
            if (sx < 0 || sx >= s.w)
                continue;
            uint32_t c;
            if (bpp == 24)
                c = (uint32_t)p[ix * 3 + 2] << 16 | (uint32_t)p[ix * 3 + 1] << 8 | p[ix * 3];
            else if (bpp == 8)
                c = pal[p[ix]];
            else if (bpp == 4)
                c = pal[(p[ix / 2] >> (ix & 1 ? 0 : 4)) & 15];
            else
                c = pal[(p[ix / 8] >> (7 - ix % 8)) & 1];
            gfx_surf_put(&s, (int)sx, (int)sy, ink(&s, c));
        }
    }
    return NULL;
}
