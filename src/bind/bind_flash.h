/* bind_flash.h - the firmware's three flash program slots, kept per user
 * outside every drive: $XDG_STATE_HOME/raymite/flash (default
 * ~/.local/state/raymite/flash), one file a slot in use: slotN.bas (a
 * program, as text) or slotN.bin (bytes: a FLASH LOAD IMAGE image or a
 * FLASH DISK LOAD file). FLASH SAVE / LOAD / RUN / CHAIN / LIST / ERASE /
 * OVERWRITE / DISK LOAD / LOAD IMAGE work on them (cmd_flash.c,
 * docs/drives.md); TILEMAP reads its tileset from a slot through
 * bind_flash_slot. */
#ifndef RAYMITE_BIND_FLASH_H
#define RAYMITE_BIND_FLASH_H

#include <stddef.h>
#include <stdint.h>

#include "bind.h"

#define BIND_FLASH_SLOTS 3               /* MAXFLASHSLOTS */
#define BIND_FLASH_SLOT_BYTES (168 * 1024) /* MAX_PROG_SIZE of the RP2350 VGA build */

/* The program in memory, as the prompt keeps it (src/console installs
 * these with bind_set_progmem); without them it is the program running
 * (bind_ctx.prog_text). */
typedef struct bind_progmem {
    void *ctx;
    /* the program text (not copied; valid until it changes) */
    const char *(*get)(void *ctx, size_t *len);
    /* FLASH LOAD: the program becomes text (copied) and the prompt starts
     * afresh after this command (as after LOAD); 0, or -1 when out of
     * memory. Never raises. */
    int (*set)(void *ctx, bas_vm *vm, const char *text, size_t len);
    /* one line (n bytes, no "\n") as LIST shows it into out (2 n + 1
     * bytes); NULL: as written */
    size_t (*list_line)(void *ctx, const char *s, size_t n, char *out);
} bind_progmem;

/* Installs (copied) or removes (NULL) the prompt's program memory. */
void bind_set_progmem(bind_ctx *b, const bind_progmem *pm);

/* Registers FLASH; 0 or -1 (out of memory). */
int bind_flash_register(bind_ctx *b, bas_vm *vm);

/* Registers LIBRARY (cmd_library.c) and hands the interpreter the library
 * kept in slot 3, if any (bas_set_library); 0 or -1 (out of memory). */
int bind_library_register(bind_ctx *b, bas_vm *vm);

/* Slot n (1-3) as the flash holds it: BIND_FLASH_SLOT_BYTES bytes, 0xFF
 * where erased (a FLASH LOAD IMAGE image: its width and height as two
 * little-endian 32-bit words, then w / 2 bytes a row of RGB121 pixel
 * pairs, top row first, the even pixel in the low nibble). Read from the
 * slot's file on first use and kept until the slot changes. NULL when out
 * of memory; never raises. Valid until the slot is written or erased. */
const uint8_t *bind_flash_slot(bind_ctx *b, int n);

/* Does slot n (1-3) hold a program (FLASH SAVE's text)? OPTION AUTORUN n
 * runs it at the start. */
int bind_flash_has_program(int n);

/* bind_free's part. */
void bind_flash_free(bind_ctx *b);

#endif
