/* Stand-in of the PicoMite firmware's Draw.h as the raycaster uses it
 * (firmware-api.md): resolution and sprite buffers. Host builds only. */
#ifndef DRAW_H
#define DRAW_H

#include <stdint.h>

/* The current resolution in pixels. */
extern short HRes, VRes;

#define MAXBLITBUF 64

/* A sprite buffer: loaded when spritebuffptr != NULL; its 4bpp pixels are
 * packed continuously across rows (pixel y * w + x is nibble y * w + x, even
 * nibbles low). [stand-in] only the fields the raycaster reads. */
struct spritebuffer {
    char *spritebuffptr;
    short w, h;
};
/* Buffers 1..MAXBLITBUF; [stand-in] an entry may also be NULL (empty). */
extern struct spritebuffer *spritebuff[MAXBLITBUF + 1];

/* The palette index SPRITE SET TRANSPARENT chose (0..15). */
extern uint8_t sprite_transparent;

#endif
