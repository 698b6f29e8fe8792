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
