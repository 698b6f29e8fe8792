/* Arm semihosting (see semihost.h): the only code that issues BKPT 0xAB. */
#include "semihost.h"

#include <stdint.h>
#include <string.h>

enum {
    SYS_OPEN = 0x01,
    SYS_CLOSE = 0x02,
    SYS_WRITE0 = 0x04,
    SYS_WRITE = 0x05,
    SYS_EXIT_EXTENDED = 0x20,
    OPEN_WB = 5,                     /* fopen mode "wb" */
    ADP_STOPPED_APP_EXIT = 0x20026,  /* "application exited" */
};

uint32_t sh_call(uint32_t op, const void *arg);

/* r0 = operation, r1 = argument block; the result comes back in r0, which
 * is exactly the AAPCS call of sh_call(op, arg). */
__asm__(".text\n"
        ".thumb\n"
        ".global sh_call\n"
        ".type sh_call, %function\n"
        ".thumb_func\n"
        "sh_call:\n"
        "    bkpt 0xab\n"
        "    bx lr\n");

void sh_write0(const char *s)
{
    sh_call(SYS_WRITE0, s);
}

int sh_open_write(const char *path)
{
    uint32_t block[3] = {(uint32_t)(uintptr_t)path, OPEN_WB,
                         (uint32_t)strlen(path)};
    return (int)sh_call(SYS_OPEN, block);
}

int sh_write(int handle, const void *bytes, size_t n)
{
    uint32_t block[3] = {(uint32_t)handle, (uint32_t)(uintptr_t)bytes,
                         (uint32_t)n};
    /* SYS_WRITE returns the number of bytes NOT written. */
    return sh_call(SYS_WRITE, block) == 0 ? 0 : -1;
}

int sh_close(int handle)
{
    uint32_t block[1] = {(uint32_t)handle};
    return (int)sh_call(SYS_CLOSE, block);
}

_Noreturn void sh_exit(int code)
{
    uint32_t block[2] = {ADP_STOPPED_APP_EXIT, (uint32_t)code};
    sh_call(SYS_EXIT_EXTENDED, block);
    for (;;)
        ;
}
