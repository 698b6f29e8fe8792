/* flash_slots.c - the three flash slots' bytes (flash_slots.h). */
#include "flash_slots.h"

#include <stdlib.h>

const uint8_t *bind_flash_slot(const bind_ctx *b, int n, size_t *len)
{
    if (n < 1 || n > BIND_FLASH_SLOTS || !b->flash[n - 1]) {
        *len = 0;
        return NULL;
    }
    *len = b->flash_len[n - 1];
    return b->flash[n - 1];
}

void bind_flash_slot_set(bind_ctx *b, int n, uint8_t *bytes, size_t len)
{
    free(b->flash[n - 1]);
    b->flash[n - 1] = bytes;
    b->flash_len[n - 1] = bytes ? len : 0;
}

void bind_flash_slots_free(bind_ctx *b)
{
    for (int i = 1; i <= BIND_FLASH_SLOTS; i++)
        bind_flash_slot_set(b, i, NULL, 0);
}

static uint32_t rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
           (uint32_t)p[3] << 24;
}

int bind_flash_image(const bind_ctx *b, int n, int *w, int *h, const uint8_t **pixels)
{
    size_t len;
    const uint8_t *d = bind_flash_slot(b, n, &len);
    if (!d || len < BIND_FLASH_IMAGE_HEADER)
        return 0;
    uint32_t iw = rd32(d), ih = rd32(d + 4);
    if (iw < 1 || iw > 3840 || ih < 1 || ih > 2160)
        return 0;
    if ((len - BIND_FLASH_IMAGE_HEADER) / ((iw + 1) / 2) < ih)
        return 0; /* a program slot whose first words look like sizes */
    *w = (int)iw;
    *h = (int)ih;
    *pixels = d + BIND_FLASH_IMAGE_HEADER;
    return 1;
}
