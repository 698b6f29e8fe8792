/* host.c - defaults for the host callbacks a embedder leaves NULL: the real
 * monotonic clock, sleeping in short slices (so a break is noticed), local
 * calendar time and a clock-derived seed. The core's only POSIX calls. */
#define _POSIX_C_SOURCE 200809L
#include "bas_int.h"

#include <time.h>

double bas_default_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1000.0 + (double)ts.tv_nsec / 1e6;
}

void bas_default_pause(bas_vm *vm, double ms)
{
    double end = bas_default_now_ms() + ms;
    for (;;) {
        double left = end - bas_default_now_ms();
        if (left <= 0 || vm->brk)
            return;
        if (left > 10)
            left = 10;
        struct timespec ts;
        ts.tv_sec = 0;
        ts.tv_nsec = (long)(left * 1e6);
        nanosleep(&ts, NULL);
    }
}

void bas_default_calendar(bas_datetime *now)
{
    time_t t = time(NULL);
    struct tm tm;
    localtime_r(&t, &tm);
    now->year = tm.tm_year + 1900;
    now->month = tm.tm_mon + 1;
    now->day = tm.tm_mday;
    now->hour = tm.tm_hour;
    now->minute = tm.tm_min;
    now->second = tm.tm_sec;
}

uint64_t bas_default_seed(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (uint64_t)ts.tv_sec * 1000000007ull ^ (uint64_t)ts.tv_nsec;
}
