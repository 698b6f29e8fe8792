/* Per-phase SysTick totals of the target runner (phases.c). */
#ifndef RAYMITE_ARM_PHASES_H
#define RAYMITE_ARM_PHASES_H

#include <stdint.h>

#include "internal.h" /* the engine's phase functions */

typedef struct phase_ticks {
    uint64_t cast, floor, walls, sprites;
} phase_ticks;

/* Ticks spent in each phase since the last reset (zero it yourself). */
extern phase_ticks phase_totals;

#endif
