/* fonts.c - DEFINEFONT: the interpreter's loader reads the program's font
 * blocks (src/basic/defont.c) and reports each font here; a copy goes
 * into gfx's font table, replacing the built-in font of that number
 * until the next program is loaded (the firmware's PrepareProgram and
 * initFonts). */
#include "bind_int.h"

#include <stdlib.h>
#include <string.h>

void bind_fonts_free(bind_ctx *b)
{
    for (int n = 1; n <= GFX_FONT_SLOTS; n++) {
        if (!b->fonts[n])
            continue;
        gfx_font_define(&b->gfx, n, NULL, 0);
        free(b->fonts[n]);
        b->fonts[n] = NULL;
    }
}

static void font_hook(void *ctx, int n, const uint8_t *data, size_t len)
{
    bind_ctx *b = ctx;
    if (n == 0) { /* a new program: the built-in fonts again */
        bind_fonts_free(b);
        return;
    }
    if (n < 1 || n > GFX_FONT_SLOTS)
        return;
    uint8_t *copy = len ? malloc(len) : NULL;
    if (!copy)
        return; /* out of memory: the slot keeps its font */
    memcpy(copy, data, len);
    gfx_font_define(&b->gfx, n, copy, len);
    free(b->fonts[n]);
    b->fonts[n] = copy;
}

int bind_fonts_register(bind_ctx *b, bas_vm *vm)
{
    bas_set_font_hook(vm, font_hook, b);
    return 0;
}
