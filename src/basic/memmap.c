/* memmap.c - the simulated 32-bit address space of PEEK, POKE, VARADDR and
 * MEMORY: the storage blocks of variables (a numeric scalar's 8 bytes, a
 * string's length byte and characters, an array's elements) get addresses
 * in the RP2350's SRAM range when a program first asks for one, and keep
 * them until the block is freed. Every access is translated through this
 * table and must lie inside one block: the host's memory is never reached
 * through a number a program made up. */
#include "bas_int.h"

#include <stdlib.h>
#include <string.h>

/* [compat] the device's SRAM starts at 0x20000000; its heap is a few
 * hundred KB, our variables may take MAXVARMEM, so the range is larger
 * than the chip's (still below the peripherals at 0x40000000) */
#define MEM_BASE 0x20000000u
/* the top 64 KB of that range hold the variable headers of PEEK(VARHEADER):
 * 1024 entries of the RP2350 build's 64-byte struct s_vartbl */
#define VH_SLOTS 1024
#define VH_SIZE 64
#define VH_BASE ((uint32_t)(MEM_BASE + MAXVARMEM) - VH_SLOTS * VH_SIZE)
#define MEM_LIMIT VH_BASE

static size_t round8(size_t n)
{
    return (n + 7) & ~(size_t)7;
}

/* Index of the block holding host pointer p, or -1. */
static int find_host(const bas_vm *vm, const uint8_t *p)
{
    for (int i = 0; i < vm->nmem; i++) {
        const struct memblk *b = &vm->mem[i];
        if (p >= b->host && p < b->host + b->size)
            return i;
    }
    return -1;
}

/* The storage block of variable v: [*lo, *lo + *n). */
static void var_block(var *v, uint8_t **lo, size_t *n)
{
    *lo = v->data;
    *n = v->data == (void *)&v->inl ? sizeof v->inl : v->bytes;
}

static int in_var(var *v, const uint8_t *p, uint8_t **lo, size_t *n)
{
    if (v->flags & V_REF)
        return 0;
    var_block(v, lo, n);
    return p >= *lo && p < *lo + *n;
}

/* The block of any live variable that holds p (a by-reference parameter
 * points into its caller's variable). */
static int owner_block(bas_vm *vm, const uint8_t *p, uint8_t **lo, size_t *n)
{
    for (var *v = vm->globals; v; v = v->gnext)
        if (in_var(v, p, lo, n))
            return 1;
    for (var *v = vm->statics; v; v = v->gnext)
        if (in_var(v, p, lo, n))
            return 1;
    for (int i = 0; i < vm->nlocals; i++)
        if (in_var(&vm->locals[i], p, lo, n))
            return 1;
    return 0;
}

uint32_t bas_mem_addr(bas_vm *vm, const void *host)
{
    const uint8_t *p = host;
    int i = find_host(vm, p);
    if (i >= 0)
        return vm->mem[i].base + (uint32_t)(p - vm->mem[i].host);
    uint8_t *lo;
    size_t n;
    if (!owner_block(vm, p, &lo, &n))
        bas_raise(vm, "Invalid variable");
    /* first fit between the blocks already placed (sorted by base), so
     * the addresses of freed variables are used again as on a heap */
    size_t need = round8(n ? n : 1);
    uint32_t at = MEM_BASE;
    int k = 0;
    for (; k < vm->nmem; k++) {
        if ((size_t)(vm->mem[k].base - at) >= need)
            break;
        at = vm->mem[k].base + (uint32_t)round8(vm->mem[k].size);
    }
    if ((size_t)(MEM_LIMIT - at) < need)
        bas_raise(vm, "Not enough memory");
    if (vm->nmem == vm->capmem) {
        int cap = vm->capmem ? vm->capmem * 2 : 16;
        struct memblk *nb = realloc(vm->mem, (size_t)cap * sizeof *nb);
        if (!nb)
            bas_raise(vm, "Not enough memory");
        vm->mem = nb;
        vm->capmem = cap;
    }
    memmove(&vm->mem[k + 1], &vm->mem[k], (size_t)(vm->nmem - k) * sizeof *vm->mem);
    vm->mem[k].base = at;
    vm->mem[k].size = (uint32_t)n;
    vm->mem[k].host = lo;
    vm->nmem++;
    return at + (uint32_t)(p - lo);
}

/* RP2350 ranges: boot ROM, flash (XIP), peripherals, SIO and the
 * Cortex-M33's private bus */
_Noreturn void bas_mem_bad(bas_vm *vm, uint32_t a)
{
    if ((a >= 0x40000000u && a < 0x60000000u) || (a >= 0xD0000000u && a < 0xE0100000u))
        bas_raisef(vm, "Address &H%08X is hardware: needs a PicoMite", a);
    if (a >= 0x10000000u && a < 0x20000000u)
        bas_raisef(vm, "Address &H%08X is flash: not simulated", a);
    if (a < 0x00008000u)
        bas_raisef(vm, "Address &H%08X is the boot ROM: not simulated", a);
    bas_raisef(vm, "Address &H%08X is not in a variable", a);
}

/* The variables' blocks never reach the embedder's range */
_Static_assert(MEM_LIMIT <= BAS_MEM_EXT_BASE, "variables overlap the embedder's range");

void bas_set_mem_ext(bas_vm *vm, bas_mem_ext_fn fn, void *ctx)
{
    vm->mem_ext = fn;
    vm->mem_ext_ctx = fn ? ctx : NULL;
}

/* The block holding a: its host byte and the bytes left in it, or NULL. */
static uint8_t *lookup(bas_vm *vm, uint32_t a, size_t *avail)
{
    if (a >= BAS_MEM_EXT_BASE && a < BAS_MEM_EXT_END) {
        uint8_t *p = vm->mem_ext ? vm->mem_ext(vm->mem_ext_ctx, a, avail) : NULL;
        return p && *avail ? p : NULL;
    }
    int lo = 0, hi = vm->nmem - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        const struct memblk *b = &vm->mem[mid];
        if (a < b->base) {
            hi = mid - 1;
        } else if (a - b->base >= b->size) {
            lo = mid + 1;
        } else {
            uint32_t off = a - b->base;
            *avail = b->size - off;
            return b->host + off;
        }
    }
    return NULL;
}

static const uint8_t *lookup_ro(bas_vm *vm, uint32_t a, size_t *avail);

uint8_t *bas_mem_host(bas_vm *vm, uint32_t a, size_t n)
{
    size_t avail = 0;
    uint8_t *p = lookup(vm, a, &avail);
    if (!p && lookup_ro(vm, a, &avail))
        bas_raisef(vm, "Address &H%08X is %s: read-only", a,
                   a < BAS_MEM_FLASH_END ? "flash" : "the variable table");
    if (!p)
        bas_mem_bad(vm, a);
    if (n > avail)
        bas_mem_bad(vm, (uint32_t)(a + avail));
    return p;
}

uint8_t *bas_mem_block(bas_vm *vm, int64_t addr, size_t *avail)
{
    /* 32-bit addresses, as PEEK takes them */
    uint8_t *p = lookup(vm, (uint32_t)addr, avail);
    if (!p)
        bas_mem_bad(vm, (uint32_t)addr);
    return p;
}

void bas_set_mem_flash(bas_vm *vm, bas_mem_flash_fn fn, void *ctx)
{
    vm->mem_flash = fn;
    vm->mem_flash_ctx = fn ? ctx : NULL;
}

static void put32(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (uint8_t)(v >> (8 * i));
}

/* v's entry as the firmware's table holds it: name[32] (upper case, as
 * the tokeniser keeps names), type (1 float, 2 string, 4 integer, | 0x10
 * no suffix, 0x20 CONST, 0x80 structure), level, size (a string's
 * LENGTH), namelen, dims[5] (upper bounds; 0 unused) and at 56 the value
 * of a numeric scalar or the address of the data. */
static void fill_header(bas_vm *vm, var *v, uint8_t *h)
{
    memset(h, 0, VH_SIZE);
    const sym *s = &vm->syms[v->sym];
    size_t n = s->len < 32 ? s->len : 32;
    memcpy(h, s->name, n);
    int t = v->type == T_FLT ? 1 : v->type == T_STR ? 2 : v->type == T_INT ? 4 : 0x80;
    if (!(v->flags & V_SUFFIX))
        t |= 0x10;
    if (v->flags & V_CONST)
        t |= 0x20;
    h[32] = (uint8_t)t;
    h[33] = (uint8_t)(v->level > 255 ? 255 : v->level);
    h[34] = v->type == T_STR ? v->cap : 0;
    h[35] = (uint8_t)n;
    if (v->flags & V_ARRAY)
        for (int d = 0; d < v->ndim && d < 5; d++)
            put32(h + 36 + 4 * d, (uint32_t)(vm->opt_base + v->dim[d] - 1));
    if (!(v->flags & V_ARRAY) && v->type != T_STR && v->type != T_STRUCT)
        memcpy(h + 56, &v->inl, 8);
    else
        put32(h + 56, bas_mem_addr(vm, v->data));
}

uint32_t bas_mem_var_header(bas_vm *vm, var *v)
{
    int k = -1;
    for (int i = 0; i < VH_SLOTS; i++)
        if (vm->vh_data[i] == v->data)
            k = i;
    if (k < 0) { /* a new entry, the oldest reused after 1024 */
        k = vm->vh_next;
        vm->vh_next = (vm->vh_next + 1) % VH_SLOTS;
        vm->vh_data[k] = v->data;
    }
    return VH_BASE + (uint32_t)k * VH_SIZE;
}

/* A header byte at a, made afresh from its variable, or NULL. */
static const uint8_t *lookup_header(bas_vm *vm, uint32_t a, size_t *avail)
{
    if (a < VH_BASE || a >= VH_BASE + VH_SLOTS * VH_SIZE)
        return NULL;
    uint32_t k = (a - VH_BASE) / VH_SIZE;
    var *v = vm->vh_data[k] ? bas_data_owner(vm, vm->vh_data[k]) : NULL;
    if (!v)
        return NULL;
    fill_header(vm, v, vm->vh_buf);
    uint32_t off = (a - VH_BASE) % VH_SIZE;
    *avail = VH_SIZE - off;
    return vm->vh_buf + off;
}

/* A read-only byte at a (a variable header, the flash hook's), or NULL. */
static const uint8_t *lookup_ro(bas_vm *vm, uint32_t a, size_t *avail)
{
    const uint8_t *h = lookup_header(vm, a, avail);
    if (h)
        return h;
    if (a < BAS_MEM_FLASH_BASE || a >= BAS_MEM_FLASH_END || !vm->mem_flash)
        return NULL;
    const uint8_t *p = vm->mem_flash(vm->mem_flash_ctx, a, avail);
    return p && *avail ? p : NULL;
}

const uint8_t *bas_mem_read(bas_vm *vm, uint32_t a, size_t n)
{
    size_t avail = 0;
    const uint8_t *p = lookup_ro(vm, a, &avail);
    if (!p)
        return bas_mem_host(vm, a, n);
    if (n > avail)
        bas_mem_bad(vm, (uint32_t)(a + avail));
    return p;
}

const uint8_t *bas_mem_block_read(bas_vm *vm, int64_t addr, size_t *avail)
{
    const uint8_t *p = lookup_ro(vm, (uint32_t)addr, avail);
    return p ? p : bas_mem_block(vm, addr, avail);
}

void bas_mem_forget(bas_vm *vm, const void *host, size_t n)
{
    const uint8_t *p = host;
    int k = 0;
    for (int i = 0; i < vm->nmem; i++)
        if (!(vm->mem[i].host >= p && vm->mem[i].host < p + n))
            vm->mem[k++] = vm->mem[i];
    vm->nmem = k;
}

void bas_mem_free(bas_vm *vm)
{
    free(vm->mem);
    vm->mem = NULL;
    vm->nmem = vm->capmem = 0;
}
