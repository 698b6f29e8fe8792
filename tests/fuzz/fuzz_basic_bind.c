/* The RAY/graphics bindings (src/bind) as a BASIC fuzzer extension: a
 * bind_ctx without a platform (INKEY$ empty, KEYDOWN 0, waits return at
 * once), so no window opens and no file is written; PRINT also reaches the
 * screen console. SPRITE LOAD's relative names point into a folder that
 * does not exist. Every RUN gets a fresh bind_ctx: the display mode and
 * font outlive a program, as on the device, and the harness wants two
 * RUNs of one program to print the same. */
#include <stdbool.h>
#include <stdlib.h>

#include "bind.h"
#include "fuzz_basic_ext.h"

typedef struct fuzz_bind {
    bind_ctx b;
    bas_vm *vm;
    bool live; /* b holds a bind_init'ed context */
} fuzz_bind;

/* A fresh context registered on fb->vm; false when out of memory (the
 * handlers then point at a context that is freed: no RUN may follow). */
static bool fresh(fuzz_bind *fb)
{
    if (fb->live)
        bind_free(&fb->b);
    fb->live = bind_init(&fb->b) == 0;
    if (!fb->live) {
        bind_free(&fb->b);
        return false;
    }
    return bind_set_program_path(&fb->b, "/nonexistent-raymite-fuzz/fuzz.bas") == 0 &&
           bind_register(&fb->b, fb->vm) == 0;
}

static void *bind_setup(bas_vm *vm, int *failed)
{
    fuzz_bind *fb = calloc(1, sizeof *fb);
    if (!fb) {
        *failed = 1;
        return NULL;
    }
    fb->vm = vm;
    if (!fresh(fb))
        *failed = 1;
    return fb;
}

static void bind_teardown(void *ctx)
{
    fuzz_bind *fb = ctx;
    if (!fb)
        return;
    if (fb->live)
        bind_free(&fb->b);
    free(fb);
}

static int bind_before(void *ctx)
{
    fuzz_bind *fb = ctx;
    if (!fb || !fresh(fb))
        return 1;
    bind_program_start(&fb->b);
    return 0;
}

static void bind_after(void *ctx)
{
    fuzz_bind *fb = ctx;
    if (fb && fb->live)
        bind_program_end(&fb->b);
}

static void bind_out(void *ctx, const char *text, size_t len)
{
    fuzz_bind *fb = ctx;
    if (fb && fb->live)
        bind_print(&fb->b, text, len);
}

static void bind_at(void *ctx, int x_px, int y_px)
{
    fuzz_bind *fb = ctx;
    if (fb && fb->live)
        bind_print_at(&fb->b, x_px, y_px);
}

/* A RAY RENDER or a full-screen BLIT is a frame's work: 3000 statements
 * keep one input well under a second under ASan. */
const fuzz_basic_ext fuzz_basic_ext_bind = {
    .name = "bind",
    .setup = bind_setup,
    .teardown = bind_teardown,
    .before_run = bind_before,
    .after_run = bind_after,
    .out = bind_out,
    .print_at = bind_at,
    .budget = 3000,
};
