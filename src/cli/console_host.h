/* console_host.h - the bas_host of a raymite run: PRINT to stdout and to
 * the screen console (bind), errors to stderr, TIMER and PAUSE on the
 * platform's clock (real time in the window, the virtual clock headless),
 * a calendar from 01-01-2024 00:00:00 on that clock, the platform polled
 * for frames, keys and stop requests, a wall-clock timeout, and console
 * input: the platform's keys (window keyboard, headless key script), then
 * standard input when it is not a terminal. */
#ifndef RAYMITE_CLI_CONSOLE_HOST_H
#define RAYMITE_CLI_CONSOLE_HOST_H

#include "bas.h"
#include "bind.h"
#include "plat.h"

typedef struct console_host {
    bas_vm *vm;           /* set after bas_new */
    bind_ctx *bind;       /* the screen side of PRINT; required */
    plat *plat;           /* the clock; required */
    double timeout_s;     /* 0 = no limit */
    double start_wall_s;
    int timed_out;
    int have_seed;
    uint64_t seed;
    int stdin_input;      /* stdin is a pipe or file: it feeds the console */
    int stdin_done;       /* it reached its end (or failed) */
    int console_off;      /* OPTION CONSOLE: 1 stdout off, 2 screen off */
    /* The prompt (src/console): errors go where PRINT goes, on a line of
     * their own, as the firmware prints them on its console. */
    int errors_to_console;
    int col;              /* 0-based column of the console output */
    int mute_errors;      /* errors are dropped (a silent load) */
} console_host;

/* Console output outside the interpreter (the prompt, LIST): stdout and
 * the screen console, with the column tracked. */
void console_host_print(console_host *ch, const char *text, size_t len);

/* The serial console (bind_ctx.serial): stdout, whatever OPTION CONSOLE
 * says, as the firmware's serial port gets FRAME's bytes. */
void console_host_serial(void *ctx, const char *s, size_t n);

/* Fill *h for ch (ctx = ch); ch must outlive the VM. */
void console_host_init(console_host *ch, bas_host *h);

/* Wall-clock seconds on a monotonic clock. */
double console_wall_s(void);

#endif
