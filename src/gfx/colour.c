/* Colours: the RGB888 -> RGB121 bit extraction, the nominal palette and the
 * RGB(name) table (spec 6.6, 8.4). The only place colour words live. */
#include "gfx.h"

#include <ctype.h>
#include <string.h>

uint8_t gfx_rgb121(uint32_t rgb)
{
    /* Not "nearest colour": the firmware keeps the top bit of red, the top
     * two of green and the top bit of blue, so &H7F7F7F is MYRTLE (2). */
    return (uint8_t)(((rgb >> 20) & 8) | ((rgb >> 13) & 6) | ((rgb >> 7) & 1));
}

const uint32_t gfx_palette_nominal[16] = {
    0x000000, 0x0000FF, 0x004000, 0x0040FF, 0x008000, 0x0080FF,
    0x00FF00, 0x00FFFF, 0xFF0000, 0xFF00FF, 0xFF4000, 0xFF40FF,
    0xFF8000, 0xFF80FF, 0xFFFF00, 0xFFFFFF,
};

const gfx_colour_name gfx_colour_names[] = {
    {"BLACK", 0x000000},    {"BLUE", 0x0000FF},      {"MYRTLE", 0x004000},
    {"COBALT", 0x0040FF},   {"MIDGREEN", 0x008000},  {"CERULEAN", 0x0080FF},
    {"GREEN", 0x00FF00},    {"CYAN", 0x00FFFF},      {"RED", 0xFF0000},
    {"MAGENTA", 0xFF00FF},  {"RUST", 0xFF4000},      {"FUCHSIA", 0xFF40FF},
    {"BROWN", 0xFF8000},    {"LILAC", 0xFF80FF},     {"YELLOW", 0xFFFF00},
    {"WHITE", 0xFFFFFF},    {"GRAY", 0x808080},      {"GREY", 0x808080},
    {"LIGHTGRAY", 0xD2D2D2}, {"LIGHTGREY", 0xD2D2D2}, {"ORANGE", 0xFFA500},
    {"PINK", 0xFFA0AB},     {"GOLD", 0xFFD700},      {"SALMON", 0xFA8072},
    {"BEIGE", 0xF5F5DC},
};
const size_t gfx_colour_name_count =
    sizeof gfx_colour_names / sizeof gfx_colour_names[0];

bool gfx_colour_by_name(const char *name, size_t len, uint32_t *rgb)
{
    for (size_t i = 0; i < gfx_colour_name_count; i++) {
        const char *n = gfx_colour_names[i].name;
        if (strlen(n) != len)
            continue;
        size_t k = 0;
        while (k < len && toupper((unsigned char)name[k]) == n[k])
            k++;
        if (k == len) {
            *rgb = gfx_colour_names[i].rgb;
            return true;
        }
    }
    return false;
}

/* ---- the 8- and 16-bit formats (HDMI MODE 4 / 5, LCD panels) ------------ */
#include "internal.h"

gfx_ink gfx_fmt_colour(gfx_fmt fmt, uint32_t c)
{
    switch (fmt) {
    case GFX_FMT_MONO:
        return c != 0;
    case GFX_FMT_332: /* the top 3 bits of red and green, 2 of blue */
        return (c >> 16 & 0xE0) | (c >> 11 & 0x1C) | (c >> 6 & 0x03);
    case GFX_FMT_555: /* blue in bits 0-4, green 5-9, red 10-14 */
        return (c & 0xF8) >> 3 | (c & 0xF800) >> 6 | (c & 0xF80000) >> 9;
    case GFX_FMT_565: /* red in bits 11-15, green 5-10, blue 0-4 */
        return (c >> 8 & 0xF800) | (c >> 5 & 0x07E0) | (c >> 3 & 0x001F);
    case GFX_FMT_121:
    default:
        return gfx_rgb121(c);
    }
}

uint32_t gfx_fmt_read(gfx_fmt fmt, gfx_ink t)
{
    switch (fmt) {
    case GFX_FMT_332:
        return ((t >> 5) & 7) << 21 | ((t >> 2) & 7) << 13 | (t & 3) << 6;
    case GFX_FMT_555:
        return ((t >> 10) & 31) << 19 | ((t >> 5) & 31) << 11 | (t & 31) << 3;
    case GFX_FMT_565: /* the ST7796S read-back: red & F8, green & FC, blue & F8 */
        return ((t >> 11) & 31) << 19 | ((t >> 5) & 63) << 10 | (t & 31) << 3;
    case GFX_FMT_MONO:
        return t ? 0xFFFFFF : 0;
    case GFX_FMT_121:
    default:
        return gfx_palette_nominal[t & 15];
    }
}

/* k of `bits` bits widened to 8 by repeating its top bits */
static uint32_t widen(uint32_t k, int bits)
{
    uint32_t v = k << (8 - bits);
    return v | v >> bits | (bits < 3 ? v >> (2 * bits) | v >> (3 * bits) : 0);
}

uint32_t gfx_fmt_show(gfx_fmt fmt, gfx_ink t, const uint8_t pal16[16][3])
{
    switch (fmt) {
    case GFX_FMT_332: { /* MAP256DEF: levels round(k * 255 / 7), k * 0x55 */
        uint32_t r = ((t >> 5) & 7) * 255, g = ((t >> 2) & 7) * 255;
        return (r + 3) / 7 << 16 | (g + 3) / 7 << 8 | (t & 3) * 0x55;
    }
    case GFX_FMT_555:
        return widen((t >> 10) & 31, 5) << 16 | widen((t >> 5) & 31, 5) << 8 |
               widen(t & 31, 5);
    case GFX_FMT_565:
        return widen((t >> 11) & 31, 5) << 16 | widen((t >> 5) & 63, 6) << 8 |
               widen(t & 31, 5);
    case GFX_FMT_MONO:
        return t ? 0xFFFFFF : 0;
    case GFX_FMT_121:
    default: {
        const uint8_t *c = pal16[t & 15];
        return (uint32_t)c[0] << 16 | (uint32_t)c[1] << 8 | c[2];
    }
    }
}
