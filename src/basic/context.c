/* context.c - SAVE CONTEXT / LOAD CONTEXT's view of the variable space:
 * the global variables and constants serialised into a self-checking
 * buffer and restored from one (bas.h). The buffer is this machine's own
 * (numbers in its byte order), as the firmware's A:/.vars is its RAM.
 *
 * Layout: "RMCTX1\0\0", OPTION BASE (1 byte), the count (4 bytes), then
 * per variable: name length, name (upper case, no suffix), type (T_*),
 * flags (V_CONST | V_ARRAY | V_SUFFIX), string capacity, dimensions
 * count, each dimension's elements (4 bytes), then the values: 8 bytes a
 * number, capacity + 1 bytes a string (length byte first). */
#include "bas_int.h"

#include <stdlib.h>
#include <string.h>

static const char magic[8] = "RMCTX1";

typedef struct wbuf {
    char *p;
    size_t n, cap;
    int bad;
} wbuf;

static void put(wbuf *w, const void *d, size_t n)
{
    if (w->bad)
        return;
    if (w->n + n > w->cap) {
        size_t cap = w->cap ? w->cap : 4096;
        while (cap < w->n + n)
            cap *= 2;
        char *q = realloc(w->p, cap);
        if (!q) {
            w->bad = 1;
            return;
        }
        w->p = q;
        w->cap = cap;
    }
    memcpy(w->p + w->n, d, n);
    w->n += n;
}

static void put_u8(wbuf *w, unsigned v)
{
    uint8_t b = (uint8_t)v;
    put(w, &b, 1);
}

static void put_i32(wbuf *w, int32_t v)
{
    put(w, &v, 4);
}

/* Bytes of v's values. */
static size_t value_bytes(const var *v)
{
    size_t es = v->type == T_STR ? (size_t)v->cap + 1 : 8;
    return es * (size_t)((v->flags & V_ARRAY) ? v->count : 1);
}

char *bas_context_save(bas_vm *vm, size_t *len)
{
    wbuf w = {0};
    put(&w, magic, sizeof magic);
    put_u8(&w, vm->opt_base);
    int32_t count = 0;
    for (const var *v = vm->globals; v; v = v->gnext)
        count++;
    put_i32(&w, count);
    for (const var *v = vm->globals; v; v = v->gnext) {
        const sym *s = &vm->syms[v->sym];
        put_u8(&w, s->len);
        put(&w, s->name, s->len);
        put_u8(&w, v->type);
        put_u8(&w, v->flags & (V_CONST | V_ARRAY | V_SUFFIX));
        put_u8(&w, v->type == T_STR ? v->cap : 0);
        int nd = (v->flags & V_ARRAY) ? v->ndim : 0;
        put_u8(&w, (unsigned)nd);
        for (int d = 0; d < nd; d++)
            put_i32(&w, v->dim[d]);
        put(&w, v->data, value_bytes(v));
    }
    if (w.bad) {
        free(w.p);
        return NULL;
    }
    *len = w.n;
    return w.p;
}

typedef struct rbuf {
    const uint8_t *p;
    size_t n, at;
} rbuf;

static int get(rbuf *r, void *d, size_t n)
{
    if (r->n - r->at < n)
        return -1;
    if (d)
        memcpy(d, r->p + r->at, n);
    r->at += n;
    return 0;
}

/* One variable's header; -1 when it is not a well-formed one. */
typedef struct hdr {
    char name[MAXNAME + 1];
    uint8_t nlen, type, flags, cap, ndim;
    int32_t dim[MAXDIM];
    int64_t count;
    const uint8_t *values;
    size_t nvalues;
} hdr;

static int get_hdr(rbuf *r, hdr *h)
{
    memset(h, 0, sizeof *h);
    if (get(r, &h->nlen, 1) || h->nlen < 1 || h->nlen > MAXNAME || get(r, h->name, h->nlen) ||
        get(r, &h->type, 1) || get(r, &h->flags, 1) || get(r, &h->cap, 1) ||
        get(r, &h->ndim, 1))
        return -1;
    if (h->type != T_INT && h->type != T_FLT && h->type != T_STR)
        return -1;
    if (h->flags & ~(V_CONST | V_ARRAY | V_SUFFIX))
        return -1;
    if (h->type == T_STR ? h->cap < 1 : h->cap != 0)
        return -1;
    if (((h->flags & V_ARRAY) != 0) != (h->ndim > 0) || h->ndim > MAXDIM)
        return -1;
    h->count = 1;
    for (int d = 0; d < h->ndim; d++) {
        if (get(r, &h->dim[d], 4) || h->dim[d] < 1 || h->dim[d] > INT32_MAX / h->count)
            return -1;
        h->count *= h->dim[d];
    }
    for (int i = 0; i < h->nlen; i++) { /* a name as the lexer makes them */
        unsigned char c = (unsigned char)h->name[i];
        if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.'))
            return -1;
    }
    size_t es = h->type == T_STR ? (size_t)h->cap + 1 : 8;
    if ((uint64_t)h->count > (uint64_t)MAXVARMEM / es)
        return -1;
    h->nvalues = es * (size_t)h->count;
    h->values = r->p + r->at;
    if (get(r, NULL, h->nvalues))
        return -1;
    if (h->type == T_STR) /* every length byte within the capacity */
        for (int64_t k = 0; k < h->count; k++)
            if (h->values[(size_t)k * es] > h->cap)
                return -1;
    return 0;
}

void bas_clear_vars(bas_vm *vm)
{
    while (vm->globals) /* loops over them are dropped, addresses forgotten */
        bas_erase_global(vm, vm->globals);
}

int bas_in_sub(const bas_vm *vm)
{
    return vm->level > 0;
}

uint8_t *bas_mem_span(bas_vm *vm, int64_t addr, size_t n)
{
    return bas_mem_host(vm, (uint32_t)addr, n);
}

int bas_context_load(bas_vm *vm, const char *buf, size_t len)
{
    rbuf r = {(const uint8_t *)buf, len, 0};
    char m[sizeof magic];
    uint8_t base;
    int32_t count;
    if (get(&r, m, sizeof m) || memcmp(m, magic, sizeof m) || get(&r, &base, 1) || base > 1 ||
        get(&r, &count, 4) || count < 0)
        return -1;
    /* the whole buffer is checked before anything changes */
    hdr h;
    for (int32_t i = 0; i < count; i++)
        if (get_hdr(&r, &h))
            return -1;
    if (r.at != r.n)
        return -1;
    bas_clear_vars(vm);
    vm->opt_base = base;
    r.at = sizeof magic + 5;
    for (int32_t i = 0; i < count; i++) {
        get_hdr(&r, &h);
        int s = bas_intern(vm, h.name, h.nlen);
        if (s < 0)
            bas_raise(vm, "Not enough memory");
        if (vm->syms[s].global)
            continue; /* a name twice: the first one stays */
        var *v = bas_new_global(vm, s, h.type, h.flags & V_SUFFIX);
        v->flags = h.flags;
        v->ndim = h.ndim;
        memcpy(v->dim, h.dim, sizeof v->dim);
        v->count = (int32_t)h.count;
        bas_var_storage(vm, v, h.type == T_STR ? h.cap : 0);
        memcpy(v->data, h.values, h.nvalues);
    }
    return 0;
}
