/* Extensions registered into the BASIC fuzzer's VM. Each entry sets itself
 * up on a fresh VM and tears down after the runs; the list ends with
 * NULL. fuzz_basic_ext.c always contributes FZ (the extension API itself);
 * the RAY/graphics bindings join as one more entry (see docs/fuzzing.md). */
#ifndef RAYMITE_FUZZ_BASIC_EXT_H
#define RAYMITE_FUZZ_BASIC_EXT_H

#include "bas.h"

typedef struct fuzz_basic_ext {
    const char *name;
    /* Registers the extension's commands and functions on vm; returns its
     * context (may be NULL) or sets *failed when out of memory. */
    void *(*setup)(bas_vm *vm, int *failed);
    /* After the last run on that vm, before bas_free; ctx from setup. */
    void (*teardown)(void *ctx);
} fuzz_basic_ext;

extern const fuzz_basic_ext *const fuzz_basic_exts[];

#endif
