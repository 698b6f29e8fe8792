/* Extensions registered into the BASIC fuzzer's VM. Each entry sets itself
 * up on a fresh VM, may hook each RUN and the program's output, and tears
 * down after the runs; the list ends with NULL. fuzz_basic_ext.c always
 * contributes FZ (the extension API itself); fuzz_basic_bind.c adds the
 * RAY/graphics bindings when src/bind is built (see docs/fuzzing.md). */
#ifndef RAYMITE_FUZZ_BASIC_EXT_H
#define RAYMITE_FUZZ_BASIC_EXT_H

#include <stddef.h>
#include <stdint.h>

#include "bas.h"

typedef struct fuzz_basic_ext {
    const char *name;
    /* Registers the extension's commands and functions on vm; returns its
     * context (may be NULL) or sets *failed when out of memory. */
    void *(*setup)(bas_vm *vm, int *failed);
    /* After the last run on that vm, before bas_free; ctx from setup. */
    void (*teardown)(void *ctx);
    /* Optional (NULL: none): before and after each bas_run, and the
     * program's PRINT output and PRINT @ as the host receives them. Each
     * RUN must start from the same state (the harness compares the two
     * RUNs' output); before_run returns nonzero when it could not (out of
     * memory), and that RUN is skipped. */
    int (*before_run)(void *ctx);
    void (*after_run)(void *ctx);
    void (*out)(void *ctx, const char *text, size_t len);
    void (*print_at)(void *ctx, int x_px, int y_px);
    /* Optional: the program's text once it loaded (valid until teardown),
     * what a host keeps as "the program in memory" for a bare RUN. */
    void (*program)(void *ctx, const char *text, size_t len);
    /* Statements a RUN may take with this extension (0: the harness's own
     * budget); an extension whose statements are costly (a RAY RENDER is a
     * whole frame) lowers it so one input stays fast. */
    uint64_t budget;
} fuzz_basic_ext;

extern const fuzz_basic_ext *const fuzz_basic_exts[];

#endif
