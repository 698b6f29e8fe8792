/* Arm semihosting calls used by the bare-metal runner (console output, host
 * files, exit). Each traps to the debugger/emulator with BKPT 0xAB; QEMU
 * must run with -semihosting-config enable=on,target=native. */
#ifndef RAYMITE_ARM_SEMIHOST_H
#define RAYMITE_ARM_SEMIHOST_H

#include <stddef.h>

/* Writes a NUL-terminated string to the host console. */
void sh_write0(const char *s);

/* Opens a host file for binary writing (created or truncated); the path is
 * relative to the emulator's working directory. Returns a handle >= 0 or
 * -1. */
int sh_open_write(const char *path);

/* Writes n bytes; returns 0 when all were written, -1 otherwise. */
int sh_write(int handle, const void *bytes, size_t n);

int sh_close(int handle);

/* Ends the emulation with exit status `code` (0..255). Never returns. */
_Noreturn void sh_exit(int code);

#endif
