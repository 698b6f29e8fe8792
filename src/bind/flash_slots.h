/* flash_slots.h - the firmware's three flash slots (FLASH SAVE / LOAD
 * IMAGE / RUN ... on the device) as byte blocks held by the bind context
 * for the life of the process: what a slot holds is exactly the bytes the
 * device would have there, so a program slot and an image slot are one
 * store. An erased slot is NULL (the device reads &HFFFFFFFF there).
 * FLASH LOAD IMAGE (cmd_flash.c) fills a slot with the firmware's image
 * layout: width and height as 32-bit little-endian words, then the
 * RGB121 pixels, rows (width + 1) / 2 bytes, even x in the low nibble;
 * TILEMAP reads its tile sets from there (cmd_tilemap.c). */
#ifndef RAYMITE_FLASH_SLOTS_H
#define RAYMITE_FLASH_SLOTS_H

#include <stddef.h>
#include <stdint.h>

#include "bind.h"

#define BIND_FLASH_SLOTS 3
/* MAX_PROG_SIZE of the RP2350 VGA edition: HEAP_MEMORY_SIZE, 168 KB */
#define BIND_FLASH_SLOT_BYTES (168 * 1024)
#define BIND_FLASH_IMAGE_HEADER 8

/* Slot n (1..3): its bytes and their count, or NULL when erased. */
const uint8_t *bind_flash_slot(const bind_ctx *b, int n, size_t *len);
/* Slot n takes `bytes` (malloc'd, len <= BIND_FLASH_SLOT_BYTES; owned
 * from now on; NULL erases the slot). */
void bind_flash_slot_set(bind_ctx *b, int n, uint8_t *bytes, size_t len);
/* Every slot erased (bind_free). */
void bind_flash_slots_free(bind_ctx *b);

/* Slot n read as an image (the header's width 1..3840 and height
 * 1..2160, the pixels all there): 1 and *w, *h, *pixels; else 0 (the
 * firmware's "Invalid flash image in slot n"). */
int bind_flash_image(const bind_ctx *b, int n, int *w, int *h, const uint8_t **pixels);

#endif
