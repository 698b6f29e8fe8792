/* The RAY/graphics bindings (src/bind) as a BASIC fuzzer extension: a
 * bind_ctx without a platform (INKEY$ empty, KEYDOWN 0, waits return at
 * once), so no window opens; PRINT also reaches the screen console. The
 * file commands run on drives A: and B: in a temporary folder of this
 * process (the sandbox keeps them there), emptied before every RUN so that
 * two RUNs of a program see the same files. SPRITE LOAD's relative names
 * point into a folder that does not exist; a bare RUN runs the input again
 * (the program in memory). Every RUN gets a fresh bind_ctx: the display mode and
 * font outlive a program, as on the device, and the harness wants two
 * RUNs of one program to print the same. */
#define _POSIX_C_SOURCE 200809L
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bind.h"
#include "bind_files.h"
#include "fuzz_basic_ext.h"

typedef struct fuzz_bind {
    bind_ctx b;
    bas_vm *vm;
    bool live; /* b holds a bind_init'ed context */
    char root[200], dir[2][220]; /* the drives' temporary folders */
    const char *prog;            /* the program in memory: a bare RUN runs it */
    size_t prog_len;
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
    if (bind_set_program_path(&fb->b, "/nonexistent-raymite-fuzz/fuzz.bas") != 0 ||
        bind_files_set_drives(&fb->b, NULL, fb->dir[0], fb->dir[1]) != 0 ||
        bind_register(&fb->b, fb->vm) != 0 ||
        (fb->prog && bind_set_program_text(&fb->b, fb->prog, fb->prog_len, "") != 0))
        return false;
    fs_format(&fb->b.fs, 0); /* what the last RUN left */
    fs_format(&fb->b.fs, 1);
    fb->b.fs.cur = 1;
    return true;
}

static void *bind_setup(bas_vm *vm, int *failed)
{
    fuzz_bind *fb = calloc(1, sizeof *fb);
    if (!fb) {
        *failed = 1;
        return NULL;
    }
    fb->vm = vm;
    const char *t = getenv("TMPDIR");
    snprintf(fb->root, sizeof fb->root, "%s/rmfuzzXXXXXX", t && *t && strlen(t) < 150 ? t : "/tmp");
    if (!mkdtemp(fb->root)) {
        free(fb);
        *failed = 1;
        return NULL;
    }
    for (int d = 0; d < 2; d++) {
        snprintf(fb->dir[d], sizeof fb->dir[d], "%s/%c", fb->root, 'A' + d);
        mkdir(fb->dir[d], 0700);
    }
    if (!fresh(fb))
        *failed = 1;
    return fb;
}

static void bind_teardown(void *ctx)
{
    fuzz_bind *fb = ctx;
    if (!fb)
        return;
    if (fb->live) {
        fs_format(&fb->b.fs, 0);
        fs_format(&fb->b.fs, 1);
        bind_free(&fb->b);
    }
    rmdir(fb->dir[0]);
    rmdir(fb->dir[1]);
    rmdir(fb->root);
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

static void bind_program(void *ctx, const char *text, size_t len)
{
    fuzz_bind *fb = ctx;
    if (fb) {
        fb->prog = text;
        fb->prog_len = len;
    }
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
    .program = bind_program,
    .budget = 3000,
};
