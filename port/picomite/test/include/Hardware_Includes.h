/* Stand-in of the PicoMite firmware's hardware declarations a command module
 * uses (firmware-api.md): the current write framebuffer. Host builds only. */
#ifndef HARDWARE_INCLUDES_H
#define HARDWARE_INCLUDES_H

/* The current write framebuffer, NULL when there is none. In MODE 2:
 * HRes * VRes / 2 bytes, 4 bits a pixel, even x in the low nibble. */
extern unsigned char *WriteBuf;

#endif
