/* flash_int.h - the flash slot store (flash.c) as cmd_flash.c uses it:
 * the slots' files in the per-user folder and their in-memory images. */
#ifndef RAYMITE_FLASH_INT_H
#define RAYMITE_FLASH_INT_H

#include "bind_flash.h"

/* What a slot holds. */
enum { SLOT_EMPTY = 0, SLOT_PROGRAM, SLOT_BINARY,
       SLOT_LIBRARY /* slot 3 only: LIBRARY's code, as text (cmd_library.c) */ };

typedef struct bind_flash {
    bind_progmem pm;
    int has_pm;
    uint8_t *img[BIND_FLASH_SLOTS + 1]; /* bind_flash_slot's copies; [0] unused */
    char text[256];                      /* a message until it is raised */
    int loaded_from;                     /* MM.INFO(FLASH): FLASH RUN / CHAIN's slot */
} bind_flash;

/* The store's state (allocated on first use; "Not enough memory"). */
bind_flash *flash_of(bind_ctx *b);
/* Lists program text t (len bytes, malloc'ed; freed here, also when an
 * error is raised) on the console as LIST shows it, without page breaks:
 * FLASH LIST n and LIBRARY LIST. */
void flash_list_text(bind_ctx *b, char *t, size_t len);

/* What slot n holds. */
int flash_kind(int n);

/* Slot n's contents (malloc'd, *len bytes, NUL after them), kind in *kind;
 * NULL when empty, out of memory or unreadable. */
char *flash_read(int n, int *kind, size_t *len);

/* Writes slot n (replacing what it held) through a temporary and a
 * rename; NULL, or the message to raise. */
const char *flash_write(bind_ctx *b, int n, int kind, const void *data, size_t len);

/* Erases slot n; NULL or the message. */
const char *flash_erase(bind_ctx *b, int n);

#endif
