/* Reset and exception vectors of the bare-metal runner (mps2-an505): the
 * only code that runs before main. Enables the FPU (the firmware flags use
 * hardware single-precision floats), initialises .data and .bss, calls
 * main and reports its status to the host through semihosting. */
#include <stdint.h>

#include "semihost.h"

int main(void);

extern uint32_t __data_start[], __data_end[], __data_load[];
extern uint32_t __bss_start[], __bss_end[], __stack_top[];

#define CPACR (*(volatile uint32_t *)0xE000ED88u)

void reset_handler(void);

void reset_handler(void)
{
    /* CP10 and CP11 (the FPU) full access, before any float instruction. */
    CPACR |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    for (uint32_t *s = __data_load, *d = __data_start; d < __data_end;)
        *d++ = *s++;
    for (uint32_t *d = __bss_start; d < __bss_end;)
        *d++ = 0;
    sh_exit(main());
}

/* Any fault or stray exception: say so and stop the emulator with an
 * error, rather than hang. */
static void fault_handler(void)
{
    sh_write0("runner: unexpected exception (fault)\n");
    sh_exit(70);
}

typedef void (*vector)(void);

/* Initial stack pointer, then reset and the 14 system exceptions (NMI,
 * HardFault, MemManage, BusFault, UsageFault, SecureFault, 4 reserved,
 * SVCall, DebugMonitor, reserved, PendSV, SysTick). No device interrupts are
 * enabled, so none have entries. */
__attribute__((section(".vectors"), used))
static const vector vectors[16] = {
    (vector)(uintptr_t)__stack_top, reset_handler,
    fault_handler, fault_handler, fault_handler, fault_handler,
    fault_handler, fault_handler, 0, 0, 0,
    fault_handler, fault_handler, 0, fault_handler, fault_handler,
};
