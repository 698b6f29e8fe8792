/* Stand-in of the PicoMite firmware's Turtle.h as the raycaster uses it
 * (firmware-api.md): the fill-pattern table. Host builds only. */
#ifndef TURTLE_H
#define TURTLE_H

#include <stdint.h>

/* 32 patterns of 8 row bytes, row 0 first, bit 7 the leftmost pixel: the
 * patterns of data/fill-patterns.txt. */
#define NUM_PATTERNS 32
extern const uint8_t fill_patterns[][8];

#endif
