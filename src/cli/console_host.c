/* console_host.c - PRINT to stdout and the screen console, errors to
 * stderr, the platform's clock and polling, and the timeout of a raymite
 * run. */
#define _POSIX_C_SOURCE 200809L
#include "console_host.h"

#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

double console_wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

void console_host_print(console_host *ch, const char *text, size_t len)
{
    fwrite(text, 1, len, stdout);
    bind_print(ch->bind, text, len);
    for (size_t i = 0; i < len; i++)
        ch->col = text[i] == '\n' || text[i] == '\r' ? 0 : ch->col + 1;
}

void console_host_serial(void *ctx, const char *s, size_t n)
{
    (void)ctx;
    fwrite(s, 1, n, stdout);
}

static void out(void *ctx, const char *text, size_t len)
{
    console_host *ch = ctx;
    if (ch->console_off == 0) {
        console_host_print(ctx, text, len);
        return;
    }
    /* OPTION CONSOLE SERIAL / SCREEN / NONE */
    if (!(ch->console_off & 1))
        fwrite(text, 1, len, stdout);
    if (!(ch->console_off & 2))
        bind_print(ch->bind, text, len);
    for (size_t i = 0; i < len; i++)
        ch->col = text[i] == '\n' || text[i] == '\r' ? 0 : ch->col + 1;
}

static void console_where(void *ctx, int where)
{
    console_host *ch = ctx;
    ch->console_off = 3 & ~where;
}

static void print_mode(void *ctx, int mode)
{
    console_host *ch = ctx;
    if (ch->bind)
        bind_print_mode(ch->bind, mode);
}

static void print_at(void *ctx, int x_px, int y_px)
{
    console_host *ch = ctx;
    bind_print_at(ch->bind, x_px, y_px);
}

static void err(void *ctx, const char *text, size_t len)
{
    console_host *ch = ctx;
    if (ch->mute_errors)
        return;
    if (ch->errors_to_console) {
        if (ch->col != 0)
            console_host_print(ch, "\n", 1);
        console_host_print(ch, text, len);
        fflush(stdout);
        return;
    }
    fflush(stdout);
    fwrite(text, 1, len, stderr);
    fflush(stderr);
}

static double now_ms(void *ctx)
{
    console_host *ch = ctx;
    /* bas_new reads the clock before the platform exists */
    return ch->plat ? plat_now_ms(ch->plat) : 0.0;
}

/* Stops the program (once) when the --timeout has passed. */
static void check_timeout(console_host *ch)
{
    if (ch->timeout_s > 0 && !ch->timed_out &&
        console_wall_s() - ch->start_wall_s > ch->timeout_s) {
        ch->timed_out = 1;
        bas_break(ch->vm);
    }
}

static void pause_ms(void *ctx, double ms)
{
    console_host *ch = ctx;
    fflush(stdout);
    if (ch->timeout_s > 0 && plat_kind_of(ch->plat) == PLAT_WINDOW) {
        /* a real-time PAUSE must not outlast --timeout: wait in slices and
         * look at the wall clock between them (a headless PAUSE only moves
         * the virtual clock and returns at once) */
        while (ms > 0 && !ch->timed_out &&
               plat_stop_reason(ch->plat) == PLAT_RUNNING) {
            double slice = ms < 50.0 ? ms : 50.0;
            plat_pause(ch->plat, slice);
            ms -= slice;
            check_timeout(ch);
        }
    } else {
        plat_pause(ch->plat, ms);
    }
    bind_check_stop(ch->bind);
}

static void calendar(void *ctx, bas_datetime *now)
{
    /* like a PicoMite without a real-time clock: 01-01-2024 at power-up */
    long long s = (long long)(now_ms(ctx) / 1000.0);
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

static void host_poll(void *ctx)
{
    console_host *ch = ctx;
    check_timeout(ch);
    plat_poll(ch->plat);
    bind_check_stop(ch->bind);
}

/* One byte of stdin: 0..255, BAS_IN_NONE when none is ready within
 * wait_ms, BAS_IN_EOF at its end. */
static int stdin_byte(console_host *ch, int wait_ms)
{
    if (!ch->stdin_input || ch->stdin_done)
        return BAS_IN_EOF;
    struct pollfd pf = {STDIN_FILENO, POLLIN, 0};
    if (poll(&pf, 1, wait_ms) == 0)
        return BAS_IN_NONE;
    unsigned char c;
    ssize_t r = read(STDIN_FILENO, &c, 1);
    if (r == 1)
        return c;
    if (r < 0 && (errno == EINTR || errno == EAGAIN))
        return BAS_IN_NONE;
    ch->stdin_done = 1;
    return BAS_IN_EOF;
}

/* Console input: a pending key first, then stdin; waiting, the platform
 * moves on a tick at a time (headless: the key script's clock) while stdin
 * is polled between. No input can come any more when the key script is
 * used up and stdin has ended. */
static int in(void *ctx, int wait)
{
    console_host *ch = ctx;
    for (;;) {
        int c = bind_console_in(ch->bind, 0);
        if (c >= 0)
            return c;
        c = stdin_byte(ch, 0);
        if (c >= 0)
            return c;
        if (!wait)
            return BAS_IN_NONE;
        check_timeout(ch);
        if (ch->timed_out || bind_check_stop(ch->bind) != PLAT_RUNNING)
            return BAS_IN_NONE;
        int keys = plat_keys_to_come(ch->plat);
        if (!keys && c == BAS_IN_EOF)
            return BAS_IN_EOF;
        if (!keys) {
            /* only stdin can still bring a byte: wait on it */
            c = stdin_byte(ch, 50);
            if (c != BAS_IN_NONE)
                return c;
            continue;
        }
        plat_pause(ch->plat, 1000.0 / 60.0);
    }
}

void console_host_init(console_host *ch, bas_host *h)
{
    h->in = in;
    h->console = console_where;
    ch->stdin_input = !isatty(STDIN_FILENO);
    h->ctx = ch;
    h->out = out;
    h->err = err;
    h->print_at = print_at;
    h->print_mode = print_mode;
    h->column = NULL; /* the core counts columns as stdout shows them */
    h->now_ms = now_ms;
    h->pause_ms = pause_ms;
    h->calendar = calendar;
    h->seed = seed;
    h->poll = host_poll;
    ch->start_wall_s = console_wall_s();
}
