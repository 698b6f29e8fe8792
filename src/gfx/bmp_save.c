/* bmp_save.c - SAVE IMAGE's bytes: the 4-bit BMP the VGA firmware writes
 * in every mode (gfx_bmp.h). Facts from the firmware's behaviour: a
 * 118-byte header (14 + 40 + a 16-entry palette), 2835 pixels a metre,
 * 16 colours used / important; the palette lists BGR0 entries in the order
 * blue bit -> bit 3, green -> bits 2-1, red -> bit 0 (the reverse of the
 * display's RGB121), so each pixel's index has bits 3 and 0 swapped; rows
 * bottom-up of w / 2 bytes (an odd width loses its last pixel) padded to 4
 * bytes; the size fields use w * h / 2. */
#include <string.h>

#include "gfx_bmp.h"
#include "internal.h"

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

static size_t row_bytes(int w)
{
    size_t n = (size_t)w / 2;
    return n % 4 ? n + 4 - n % 4 : n;
}

static size_t row_bytes24(int w)
{
    size_t n = (size_t)w * 3;
    return n % 4 ? n + 4 - n % 4 : n;
}

size_t gfx_bmp_save_bytes(int w, int h)
{
    size_t a = GFX_BMP_HEADER + row_bytes(w) * (size_t)h;
    size_t b = 54 + row_bytes24(w) * (size_t)h;
    return a > b ? a : b;
}

/* The 8- and 16-bit modes: the firmware's 24-bit form (54-byte header,
 * no resolution fields, rows of the read-back's blue, green, red bytes,
 * padded to 4 with zeros; the size field 54 + 3 * w * h). */
static size_t save24(const gfx_state *gs, int x, int y, int w, int h, uint8_t *out)
{
    memset(out, 0, 54);
    out[0] = 'B';
    out[1] = 'M';
    put32(out + 2, (uint32_t)(54 + 3 * (size_t)w * (size_t)h));
    out[10] = 54;
    uint8_t *ih = out + 14;
    ih[0] = 40;
    put32(ih + 4, (uint32_t)w);
    put32(ih + 8, (uint32_t)h);
    ih[12] = 1;
    ih[14] = 24;
    gfx_surf s = gfx_surf_of(gs, gs->target);
    size_t rb = row_bytes24(w);
    uint8_t *p = out + 54;
    for (int row = y + h - 1; row >= y; row--) {
        memset(p, 0, rb);
        for (int k = 0; k < w; k++) {
            uint32_t c = gfx_fmt_read(s.fmt, gfx_surf_get(&s, x + k, row));
            p[3 * k] = (uint8_t)c;
            p[3 * k + 1] = (uint8_t)(c >> 8);
            p[3 * k + 2] = (uint8_t)(c >> 16);
        }
        p += rb;
    }
    return (size_t)(p - out);
}

/* The display's RGB121 index as the file's palette numbers it. */
static uint8_t file_index(uint8_t v)
{
    return (uint8_t)((v & 6) | ((v & 1) << 3) | ((v >> 3) & 1));
}

/* The RGB121 index the firmware's read-back gives at (x, y): the tile's
 * colour in MODE 1; in the 4-bit modes the write target, with layer L over
 * it where L is not transparent when the target is N. */
static uint8_t read_index(const gfx_state *gs, const gfx_surf *s,
                          const gfx_surf *l, int x, int y)
{
    uint8_t v = (uint8_t)gfx_surf_get(s, x, y);
    if (s->bpp == 1) {
        size_t t = (size_t)(y / gs->tile_h) * (size_t)gs->tiles_x + (size_t)(x / 8);
        return v ? gs->tile_fg[t] : gs->tile_bg[t];
    }
    if (l) {
        uint8_t lv = (uint8_t)gfx_surf_get(l, x, y);
        if (lv != gs->transparent[GFX_BUF_L])
            v = lv;
    }
    return v;
}

size_t gfx_bmp_save(const gfx_state *gs, int x, int y, int w, int h, uint8_t *out)
{
    if (gs->bpp > 4)
        return save24(gs, x, y, w, h, out);
    size_t half = (size_t)w * (size_t)h / 2;
    memset(out, 0, GFX_BMP_HEADER);
    out[0] = 'B';
    out[1] = 'M';
    put32(out + 2, (uint32_t)(GFX_BMP_HEADER + half));
    out[10] = GFX_BMP_HEADER;
    uint8_t *ih = out + 14;
    ih[0] = 40;
    put32(ih + 4, (uint32_t)w);
    put32(ih + 8, (uint32_t)h);
    ih[12] = 1;  /* planes */
    ih[14] = 4;  /* bits a pixel */
    put32(ih + 20, (uint32_t)half);
    put32(ih + 24, 2835);
    put32(ih + 28, 2835);
    ih[32] = 16;
    ih[36] = 16;
    uint8_t *pal = out + 54;
    for (int i = 0; i < 16; i++) {
        /* file index i: bit 3 blue, bits 2-1 green (0, 64, 128, 255), bit 0 red */
        static const uint8_t g[4] = {0, 64, 128, 255};
        pal[i * 4 + 0] = (i & 8) ? 255 : 0;
        pal[i * 4 + 1] = g[(i >> 1) & 3];
        pal[i * 4 + 2] = (i & 1) ? 255 : 0;
        pal[i * 4 + 3] = 0;
    }
    gfx_surf s = gfx_surf_of(gs, gs->target);
    gfx_surf lay, *l = NULL;
    if (s.bpp == 4 && gs->target == GFX_BUF_N && gs->buf[GFX_BUF_L]) {
        lay = gfx_surf_of(gs, GFX_BUF_L);
        l = &lay;
    }
    size_t rb = row_bytes(w);
    uint8_t *p = out + GFX_BMP_HEADER;
    for (int row = y + h - 1; row >= y; row--) {
        memset(p, 0, rb);
        for (int k = 0; k + 1 < w; k += 2) {
            uint8_t a = file_index(read_index(gs, &s, l, x + k, row));
            uint8_t b = file_index(read_index(gs, &s, l, x + k + 1, row));
            p[k / 2] = (uint8_t)(a << 4 | b);
        }
        p += rb;
    }
    return (size_t)(p - out);
}
