/* SysTick as an instruction counter (see systick.h): the only code that
 * touches the SysTick registers. */
#include "systick.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

enum {
    CSR_ENABLE = 1u << 0,
    CSR_CLKSOURCE_CPU = 1u << 2,
    CSR_COUNTFLAG = 1u << 16,
    MAX24 = 0x00FFFFFFu,
};

void systick_start(void)
{
    SYST_CSR = 0;
    SYST_RVR = MAX24;
    SYST_CVR = 0; /* any write clears the counter; it reloads on the next tick */
    SYST_CSR = CSR_ENABLE | CSR_CLKSOURCE_CPU;
}

uint32_t systick_begin(void)
{
    SYST_CVR = 0;
    /* Wait for the reload so the span starts at the top, then drop the
     * COUNTFLAG that the reload itself may have raised. */
    while (SYST_CVR == 0)
        ;
    (void)SYST_CSR;
    return SYST_CVR;
}

uint32_t systick_now(void)
{
    return SYST_CVR;
}

uint32_t systick_elapsed(uint32_t begin, bool *wrapped)
{
    uint32_t now = SYST_CVR;
    *wrapped = (SYST_CSR & CSR_COUNTFLAG) != 0;
    return (begin - now) & MAX24;
}

/* r0 = n; two instructions an iteration, n >= 1. */
__asm__(".text\n"
        ".thumb\n"
        ".global systick_spin\n"
        ".type systick_spin, %function\n"
        ".thumb_func\n"
        "systick_spin:\n"
        "1:  subs r0, r0, #1\n"
        "    bne 1b\n"
        "    bx lr\n");
