/* Instruction counting on the emulated Cortex-M33 with SysTick clocked from
 * the CPU. Under QEMU's -icount shift=0 every guest instruction advances
 * virtual time by 1 ns, so a tick of mps2-an505's 20 MHz clock is 50
 * instructions; systick_calibrate measures the ratio rather than assume it. */
#ifndef RAYMITE_ARM_SYSTICK_H
#define RAYMITE_ARM_SYSTICK_H

#include <stdbool.h>
#include <stdint.h>

/* Starts SysTick free-running from its 24-bit maximum, CPU clock, no
 * interrupt. */
void systick_start(void);

/* Restarts the count from the top; returns the counter value to pass to
 * systick_elapsed. Clears the wrap flag. */
uint32_t systick_begin(void);

/* Ticks since `begin`; *wrapped is set when the 24-bit counter went past
 * zero, which makes the figure meaningless (a span over 2^24 ticks). */
/* The counter as it stands (counting down), without resetting it, for
 * spans nested inside a systick_begin span. */
uint32_t systick_now(void);

uint32_t systick_elapsed(uint32_t begin, bool *wrapped);

/* Runs a loop of exactly 2 * n instructions (subs + bne per iteration). */
void systick_spin(uint32_t n);

#endif
