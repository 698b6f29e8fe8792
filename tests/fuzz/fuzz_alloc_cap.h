/* A byte cap on the C heap for code that calls malloc directly (the BASIC
 * core has no allocation hook): the fuzz targets link with
 * -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free, so every call
 * from the linked objects reaches fuzz_alloc_cap.c. */
#ifndef RAYMITE_FUZZ_ALLOC_CAP_H
#define RAYMITE_FUZZ_ALLOC_CAP_H

#include <stddef.h>

/* Starts counting: from now on the live bytes of blocks allocated through
 * the wrappers are tracked, and an allocation that would take them past
 * `cap_bytes` fails (returns NULL) as if the heap were full. Blocks
 * allocated before fuzz_cap_begin are passed through uncounted. */
void fuzz_cap_begin(size_t cap_bytes);

/* Stops counting and returns the live bytes still allocated by counted
 * blocks (0 when the code under test freed everything). */
size_t fuzz_cap_end(void);

/* Allocations refused since fuzz_cap_begin. */
unsigned long fuzz_cap_refused(void);

#endif
