/* The heap byte cap behind fuzz_alloc_cap.h: --wrap'ed malloc, calloc,
 * realloc and free. Sizes come from malloc_usable_size, so the wrappers add
 * no header and ASan still sees every block at its exact size. */
#define _GNU_SOURCE
#include "fuzz_alloc_cap.h"

#include <malloc.h>
#include <stdbool.h>
#include <stdint.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t k, size_t n);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t k, size_t n);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);

static bool counting;
static size_t cap, live;
static unsigned long refused;

void fuzz_cap_begin(size_t cap_bytes)
{
    cap = cap_bytes;
    live = 0;
    refused = 0;
    counting = true;
}

size_t fuzz_cap_end(void)
{
    counting = false;
    return live;
}

unsigned long fuzz_cap_refused(void)
{
    return refused;
}

/* Whether `more` bytes fit under the cap; counts the refusal if not. */
static bool fits(size_t more)
{
    if (more <= cap && live <= cap - more)
        return true;
    refused++;
    return false;
}

static void forget(void *p)
{
    size_t n = malloc_usable_size(p);
    /* a block from before fuzz_cap_begin can be freed while counting */
    live = n <= live ? live - n : 0;
}

void *__wrap_malloc(size_t n)
{
    if (!counting)
        return __real_malloc(n);
    if (!fits(n))
        return NULL;
    void *p = __real_malloc(n);
    if (p)
        live += malloc_usable_size(p);
    return p;
}

void *__wrap_calloc(size_t k, size_t n)
{
    if (!counting)
        return __real_calloc(k, n);
    if (n && k > SIZE_MAX / n) {
        refused++;
        return NULL;
    }
    if (!fits(k * n))
        return NULL;
    void *p = __real_calloc(k, n);
    if (p)
        live += malloc_usable_size(p);
    return p;
}

void *__wrap_realloc(void *p, size_t n)
{
    if (!counting)
        return __real_realloc(p, n);
    size_t old = p ? malloc_usable_size(p) : 0;
    if (n > old && !fits(n - old))
        return NULL;
    void *q = __real_realloc(p, n);
    if (!q)
        return NULL;
    live = old <= live ? live - old : 0;
    live += malloc_usable_size(q);
    return q;
}

void __wrap_free(void *p)
{
    if (counting && p)
        forget(p);
    __real_free(p);
}
