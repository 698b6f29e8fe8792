/* Fuzz target 1: whole BASIC programs through the lexer, the loader and
 * execution, under a statement budget, a heap cap and a virtual clock, with
 * the registered extensions (fuzz_basic_ext.h). Checks the host-facing
 * promises of bas.h and traps when one is broken. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bas.h"
#include "fuzz_alloc_cap.h"
#include "fuzz_basic_ext.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Enough for the project's own programs to get well into their main loops;
 * small enough that one input takes milliseconds. */
#define STATEMENT_BUDGET 30000u
/* The heap the interpreter may hold at once (the firmware has ~300 KB; the
 * core caps one array at 256 MB, so DIM a(1e7) must meet this first). */
#define HEAP_CAP (32u << 20)
#define MAX_EXTS 8

typedef struct host_ctx {
    void *ext_ctx[MAX_EXTS]; /* from each extension's setup */
    int n_ext;
    double paused_ms;  /* PAUSE time, all runs */
    double earlier_ms; /* statement time of the finished runs */
    bas_vm *vm;
    uint64_t out_hash; /* FNV-1a of everything PRINTed */
    size_t out_bytes;
    int err_calls;     /* host->err calls in the current phase */
    int err_bad;       /* a report that was not two "\n"-ended lines */
    uint64_t last_count;
    int clock_reads;   /* now_ms / calendar calls during the runs */
} host_ctx;

/* FUZZ_BASIC_ECHO=1 copies the program's output and errors to stderr, for
 * looking at what a kept input does. */
static int echo;

static void on_out(void *ctx, const char *text, size_t len)
{
    host_ctx *h = ctx;
    if (echo)
        fwrite(text, 1, len, stderr);
    if (len && !text)
        __builtin_trap();
    for (int i = 0; i < h->n_ext; i++)
        if (fuzz_basic_exts[i]->out)
            fuzz_basic_exts[i]->out(h->ext_ctx[i], text, len);
    for (size_t i = 0; i < len; i++)
        h->out_hash = (h->out_hash ^ (uint8_t)text[i]) * 1099511628211ull;
    h->out_bytes += len;
}

static void on_err(void *ctx, const char *text, size_t len)
{
    host_ctx *h = ctx;
    if (echo)
        fwrite(text, 1, len, stderr);
    h->err_calls++;
    size_t lines = 0;
    for (size_t i = 0; i < len; i++)
        lines += text[i] == '\n';
    if (lines != 2 || len == 0 || text[len - 1] != '\n')
        h->err_bad = 1;
}

/* A monotonic virtual clock: 5 us a statement (the headless CLI's pace)
 * plus PAUSEs, carried across RUNs as a real clock would be. */
static double on_now(void *ctx)
{
    host_ctx *h = ctx;
    /* bas_new reads the clock before it returns the VM */
    double now = h->earlier_ms + h->paused_ms;
    if (!h->vm)
        return now;
    h->clock_reads++;
    return now + (double)bas_statements(h->vm) * 0.005;
}

static void on_pause(void *ctx, double ms)
{
    host_ctx *h = ctx;
    if (!(ms >= 0)) /* bas.h: PAUSE hands in ms >= 0 */
        __builtin_trap();
    h->paused_ms += ms;
}

static void on_calendar(void *ctx, bas_datetime *now)
{
    host_ctx *h = ctx;
    h->clock_reads++;
    *now = (bas_datetime){2024, 2, 29, 23, 59, 58};
}

static uint64_t on_seed(void *ctx)
{
    (void)ctx;
    return 12345;
}

/* The statement counter only grows within a run, and the budget holds. */
static void on_poll(void *ctx)
{
    host_ctx *h = ctx;
    uint64_t n = bas_statements(h->vm);
    if (n < h->last_count || n > STATEMENT_BUDGET + 1)
        __builtin_trap();
    h->last_count = n;
}

static int on_column(void *ctx)
{
    (void)ctx;
    return -1;
}

static void print_at(void *ctx, int x_px, int y_px)
{
    host_ctx *h = ctx;
    for (int i = 0; i < h->n_ext; i++)
        if (fuzz_basic_exts[i]->print_at)
            fuzz_basic_exts[i]->print_at(h->ext_ctx[i], x_px, y_px);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    echo = getenv("FUZZ_BASIC_ECHO") != NULL;
    return 0;
}

/* The promises of one bas_load / bas_run result. */
static void check_result(const host_ctx *h, bas_vm *vm, bas_status st,
                         int lines)
{
    if (st != BAS_OK && st != BAS_ERROR && st != BAS_BREAK &&
        st != BAS_BUDGET && st != BAS_NOMEM && st != BAS_NOINPUT)
        __builtin_trap();
    if (st == BAS_BREAK) /* nothing here calls bas_break */
        __builtin_trap();
    if (st == BAS_ERROR && (h->err_calls != 1 || h->err_bad))
        __builtin_trap();
    if ((st == BAS_OK || st == BAS_BUDGET || st == BAS_NOINPUT) && h->err_calls != 0)
        __builtin_trap();
    const char *msg = bas_error_message(vm);
    if (!msg || strlen(msg) > 200)
        __builtin_trap();
    int line = bas_error_line(vm);
    if (line < 0 || line > lines + 1)
        __builtin_trap();
}

/* A program's text decides its own switches, so every input is a plain
 * .bas file: a first line "'FZ C" turns on continuation lines, "'FZ S"
 * strict mode, "'FZ CS" both. */
static void options_from(bas_vm *vm, const uint8_t *data, size_t size)
{
    if (size < 4 || memcmp(data, "'FZ ", 4) != 0)
        return;
    for (size_t i = 4; i < size && data[i] != '\n'; i++) {
        if (data[i] == 'C')
            bas_set_option(vm, BAS_OPT_CONTINUATION, 1);
        if (data[i] == 'S')
            bas_set_option(vm, BAS_OPT_STRICT, 1);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int lines = 1;
    for (size_t i = 0; i < size; i++)
        lines += data[i] == '\n';

    fuzz_cap_begin(HEAP_CAP);
    host_ctx h;
    memset(&h, 0, sizeof h);
    bas_host host = {
        .ctx = &h,
        .out = on_out,
        .err = on_err,
        .print_at = print_at,
        .column = on_column,
        .now_ms = on_now,
        .pause_ms = on_pause,
        .calendar = on_calendar,
        .seed = on_seed,
        .poll = on_poll,
    };
    bas_vm *vm = bas_new(&host);
    if (!vm) {
        if (fuzz_cap_end() != 0)
            __builtin_trap();
        return 0;
    }
    h.vm = vm;
    options_from(vm, data, size);

    int failed = 0;
    uint64_t budget = STATEMENT_BUDGET;
    for (; h.n_ext < MAX_EXTS && fuzz_basic_exts[h.n_ext]; h.n_ext++) {
        const fuzz_basic_ext *e = fuzz_basic_exts[h.n_ext];
        h.ext_ctx[h.n_ext] = e->setup(vm, &failed);
        if (e->budget && e->budget < budget)
            budget = e->budget;
    }
    bas_set_budget(vm, budget);

    if (!failed) {
        bas_status st = bas_load(vm, (const char *)data, size, "fuzz.bas");
        check_result(&h, vm, st, lines);
        if (st == BAS_OK)
            for (int i = 0; i < h.n_ext; i++)
                if (fuzz_basic_exts[i]->program)
                    fuzz_basic_exts[i]->program(h.ext_ctx[i], (const char *)data, size);
        if (st == BAS_OK) {
            /* RUN twice: the second starts from RUN's fresh state, so it
             * must print exactly what the first did, unless a run read
             * the clock (it runs on across RUNs, and DATE$ / TIME$ keep a
             * setting as the firmware's RTC does) or the heap cap refused
             * memory (which can differ between runs). Whether the clock was
             * read is what the runs did, counted at the host's clock and
             * calendar callbacks, not a search of the source: the lexer
             * drops control bytes, so PRINT T<0x18>IMER reads it unseen. */
            uint64_t hash[2];
            size_t bytes[2];
            bas_status rs[2];
            int ran = 2;
            h.clock_reads = 0;
            for (int r = 0; r < 2; r++) {
                h.err_calls = h.err_bad = 0;
                h.out_hash = 1469598103934665603ull;
                h.out_bytes = 0;
                h.last_count = 0;
                int unready = 0;
                for (int i = 0; i < h.n_ext; i++)
                    if (fuzz_basic_exts[i]->before_run)
                        unready |= fuzz_basic_exts[i]->before_run(h.ext_ctx[i]);
                if (unready) {
                    ran = r;
                    break;
                }
                rs[r] = bas_run(vm);
                for (int i = 0; i < h.n_ext; i++)
                    if (fuzz_basic_exts[i]->after_run)
                        fuzz_basic_exts[i]->after_run(h.ext_ctx[i]);
                check_result(&h, vm, rs[r], lines);
                hash[r] = h.out_hash;
                bytes[r] = h.out_bytes;
                if (bas_statements(vm) > budget + 1)
                    __builtin_trap();
                h.earlier_ms += (double)bas_statements(vm) * 0.005;
            }
            if (ran == 2 && fuzz_cap_refused() == 0 && h.clock_reads == 0 &&
                (rs[0] != rs[1] || hash[0] != hash[1] || bytes[0] != bytes[1]))
                __builtin_trap();
        }
    }
    for (int i = h.n_ext - 1; i >= 0; i--)
        fuzz_basic_exts[i]->teardown(h.ext_ctx[i]);
    bas_free(vm);
    if (fuzz_cap_end() != 0) /* the VM returned every byte it took */
        __builtin_trap();
    return 0;
}
