/* console_host.h - the bas_host of a console run: PRINT to stdout, errors to
 * stderr, a virtual clock (starts at 0, +5 us per statement, PAUSE advances
 * it instantly), a calendar from 01-01-2024 00:00:00 on that clock, and a
 * wall-clock timeout checked from the poll callback. */
#ifndef RAYMITE_CLI_CONSOLE_HOST_H
#define RAYMITE_CLI_CONSOLE_HOST_H

#include "bas.h"

typedef struct console_host {
    bas_vm *vm;           /* set after bas_new */
    double paused_ms;     /* virtual time added by PAUSE */
    double timeout_s;     /* 0 = no limit */
    double start_wall_s;
    int timed_out;
    int have_seed;
    uint64_t seed;
} console_host;

/* Fill *h for ch (ctx = ch); ch must outlive the VM. */
void console_host_init(console_host *ch, bas_host *h);

/* Virtual milliseconds since the run started. */
double console_now_ms(const console_host *ch);

/* Wall-clock seconds on a monotonic clock. */
double console_wall_s(void);

#endif
