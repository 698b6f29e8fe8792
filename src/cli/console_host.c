/* console_host.c - stdout/stderr output, the deterministic virtual clock
 * and the timeout for console runs of raymite. */
#define _POSIX_C_SOURCE 200809L
#include "console_host.h"

#include <stdio.h>
#include <time.h>

/* The headless clock: 5 microseconds per executed statement. */
#define US_PER_STATEMENT 5.0

double console_wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

double console_now_ms(const console_host *ch)
{
    double st = ch->vm ? (double)bas_statements(ch->vm) : 0.0;
    return st * (US_PER_STATEMENT / 1000.0) + ch->paused_ms;
}

static void out(void *ctx, const char *text, size_t len)
{
    (void)ctx;
    fwrite(text, 1, len, stdout);
}

static void err(void *ctx, const char *text, size_t len)
{
    (void)ctx;
    fflush(stdout);
    fwrite(text, 1, len, stderr);
    fflush(stderr);
}

static double now_ms(void *ctx)
{
    return console_now_ms(ctx);
}

static void pause_ms(void *ctx, double ms)
{
    console_host *ch = ctx;
    ch->paused_ms += ms;
    fflush(stdout);
}

static void calendar(void *ctx, bas_datetime *now)
{
    /* like a PicoMite without a real-time clock: 01-01-2024 at power-up */
    long long s = (long long)(console_now_ms(ctx) / 1000.0);
    long long days = s / 86400, rem = s % 86400;
    int y = 2024, m = 1;
    static const int mdays[12] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    for (;;) {
        int leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
        int yd = leap ? 366 : 365;
        if (days < yd)
            break;
        days -= yd;
        y++;
    }
    int leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    for (m = 0; m < 12; m++) {
        int md = mdays[m] - (m == 1 && !leap);
        if (days < md)
            break;
        days -= md;
    }
    now->year = y;
    now->month = m + 1;
    now->day = (int)days + 1;
    now->hour = (int)(rem / 3600);
    now->minute = (int)(rem / 60 % 60);
    now->second = (int)(rem % 60);
}

static uint64_t seed(void *ctx)
{
    console_host *ch = ctx;
    if (ch->have_seed)
        return ch->seed;
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (uint64_t)ts.tv_sec * 1000000007ull ^ (uint64_t)ts.tv_nsec;
}

static void poll(void *ctx)
{
    console_host *ch = ctx;
    if (ch->timeout_s > 0 && !ch->timed_out &&
        console_wall_s() - ch->start_wall_s > ch->timeout_s) {
        ch->timed_out = 1;
        bas_break(ch->vm);
    }
}

void console_host_init(console_host *ch, bas_host *h)
{
    h->ctx = ch;
    h->out = out;
    h->err = err;
    h->print_at = NULL;
    h->column = NULL;
    h->now_ms = now_ms;
    h->pause_ms = pause_ms;
    h->calendar = calendar;
    h->seed = seed;
    h->poll = poll;
    ch->start_wall_s = console_wall_s();
}
