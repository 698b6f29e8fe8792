/* cmd_flash.c - FLASH LOAD IMAGE n, f$ [, O|OVERWRITE]: a BMP file into
 * flash slot n as the firmware stores it (flash_slots.h), for TILEMAP's
 * tile sets and the other readers of flash images. The rest of FLASH
 * (SAVE, LOAD, RUN, CHAIN, LIST, ERASE, ...) is the files family's and
 * says so until it is there. */
#include "bind_files.h"
#include "bind_int.h"
#include "flash_slots.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "gfx_bmp.h"

static uint32_t rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
           (uint32_t)p[3] << 24;
}

static void put32(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (uint8_t)(v >> (8 * i));
}

/* The BMP's pixels as RGB121 rows of (w + 1) / 2 bytes after the 8-byte
 * header, drawn by LOAD BMP's decoder into a display of the image's own
 * size. NULL with *msg set (the decoder's text) or *msg NULL (no memory). */
static uint8_t *bmp_to_slot(const uint8_t *d, size_t n, size_t *out_len, const char **msg)
{
    *msg = NULL;
    int32_t w = 1, h = 1;
    if (n >= 54 && d[0] == 'B' && d[1] == 'M') {
        w = (int32_t)rd32(d + 18);
        h = (int32_t)rd32(d + 22);
        h = h < 0 ? -h : h;
        if (w < 1 || w > 3840 || h < 1 || h > 2160)
            w = h = 1; /* the decoder gives the text */
    }
    size_t stride = ((size_t)w + 1) / 2, bytes = stride * (size_t)h;
    uint8_t *slot = calloc(1, BIND_FLASH_IMAGE_HEADER + bytes);
    if (!slot)
        return NULL;
    gfx_state tmp;
    memset(&tmp, 0, sizeof tmp);
    tmp.mode = 2;
    tmp.bpp = 4;
    tmp.hres = w;
    tmp.vres = h;
    tmp.stride = (int)stride;
    tmp.bytes = bytes;
    tmp.buf[GFX_BUF_N] = slot + BIND_FLASH_IMAGE_HEADER;
    tmp.target = GFX_BUF_N;
    *msg = gfx_bmp_load(&tmp, d, n, 0, 0, 0, 0);
    if (*msg) {
        free(slot);
        return NULL;
    }
    put32(slot, (uint32_t)w);
    put32(slot + 4, (uint32_t)h);
    *out_len = BIND_FLASH_IMAGE_HEADER + bytes;
    return slot;
}

static void flash_load_image(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int argc = bas_arg_count(a);
    if (argc != 2 && argc != 3)
        bas_error(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 0, 1, BIND_FLASH_SLOTS);
    int overwrite = 0;
    if (argc == 3) {
        size_t wl;
        const char *w = bas_arg_is_word(a, 2) ? bas_arg_text(a, 2, &wl) : NULL;
        if (w && ((wl == 1 && (*w == 'O' || *w == 'o')) ||
                  (wl == 9 && strncasecmp(w, "OVERWRITE", 9) == 0)))
            overwrite = 1;
        else
            bas_error(vm, "Invalid syntax");
    }
    size_t have;
    if (bind_flash_slot(b, n, &have) && !overwrite)
        bas_error(vm, "Already programmed");
    size_t len = 0;
    const char *name = bas_arg_str(a, 1, &len);
    size_t fl = 0;
    char *file = bind_file_read_all(b, name, len, ".bmp", &fl);
    const char *msg;
    size_t sl = 0;
    uint8_t *slot = bmp_to_slot((const uint8_t *)file, fl, &sl, &msg);
    free(file);
    if (!slot && msg)
        bas_error(vm, "%s", msg);
    if (!slot)
        bas_error(vm, "Not enough memory");
    /* the slot is erased before it is written, as on the device */
    bind_flash_slot_set(b, n, NULL, 0);
    uint32_t w = rd32(slot), h = rd32(slot + 4);
    if ((uint64_t)w * h / 2 > BIND_FLASH_SLOT_BYTES - 4) {
        /* the firmware prints this and leaves the slot erased, no error */
        free(slot);
        static const char big[] = "Error: Image too large for flash region\r\n";
        bas_channel_write(vm, 0, big, sizeof big - 1);
        return;
    }
    bind_flash_slot_set(b, n, slot, sl);
}

static void cmd_flash(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ud;
    if (bas_arg_words(a, "LOAD IMAGE") == 2)
        flash_load_image(vm, a, b);
    else
        bas_error(vm, "Only FLASH LOAD IMAGE is implemented yet (the rest of FLASH is to come)");
}

int bind_flash_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "FLASH", cmd_flash, b);
}
