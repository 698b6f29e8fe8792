/* lib_mem.c - the memory commands: PEEK in every form, POKE, MEMORY (the
 * report, SET, COPY, PACK, UNPACK, PRINT, INPUT) and MM.INFO(STACK). Every
 * address goes through memmap.c, so only variables' storage can be read or
 * written; the firmware's checks and texts where it has them. */
#include "lib_marr.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* The RP2350 VGA build (configuration.h): its heap, which is also its
 * largest program, the variable table (MAXVARS entries of 64 bytes) and the
 * flash area of VAR SAVE. */
#define FW_HEAP (168 * 1024)
#define FW_PROG FW_HEAP
#define FW_VARS 736
#define FW_VARSIZE 64
#define FW_SAVED 16384
#define FW_PAGE 256

/* ---- variables as places ------------------------------------------------ */

/* The storage that the variable reference in tokens [pc, end) names: a
 * scalar, an element a(i, j) or a whole array a() (its first element).
 * *vout gets the variable. */
static uint8_t *var_place(bas_vm *vm, int pc, int end, var **vout)
{
    const tok *t = &vm->toks[pc];
    if (pc >= end || t->k != TK_NAME)
        bas_raise(vm, "Invalid variable");
    int p = pc;
    lval lv;
    /* a structure or a member (p, p.x, ps(2).name$): the struct layer's
     * place, inside the structure's one block */
    if (!(vm->toks[pc + 1].k == TK_LP && vm->toks[pc + 2].k == TK_RP) &&
        bas_struct_place(vm, &p, &lv)) {
        if (p != end)
            bas_lib_syntax(vm);
        *vout = lv.v;
        return lv.p;
    }
    var *v = bas_lookup(vm, t, 0);
    p = pc + 1;
    uint8_t *host;
    if (p < end && vm->toks[p].k == TK_LP) {
        if (vm->toks[p + 1].k == TK_RP) {
            if (!(v->flags & V_ARRAY))
                bas_raise(vm, "Array dimensions");
            host = v->data;
            p += 2;
        } else {
            host = bas_element(vm, v, &p);
        }
    } else {
        if (v->flags & V_ARRAY)
            bas_raise(vm, "Array dimensions");
        host = v->data;
    }
    if (p != end)
        bas_lib_syntax(vm);
    *vout = v;
    return host;
}

/* the firmware's addresses are unsigned 32-bit: getinteger() then a cast */
static uint32_t addr_arg(bas_args *a, int i)
{
    return (uint32_t)bas_arg_int(a, i, INT64_MIN, INT64_MAX);
}

static uint64_t rd(const uint8_t *p, int n)
{
    uint64_t v = 0;
    for (int k = n - 1; k >= 0; k--)
        v = v << 8 | p[k];
    return v;
}

static void wr(uint8_t *p, uint64_t v, int n)
{
    for (int k = 0; k < n; k++, v >>= 8)
        p[k] = (uint8_t)v;
}

static double rd_f(const uint8_t *p)
{
    uint64_t u = rd(p, 8);
    double d;
    memcpy(&d, &u, 8);
    return d;
}

static void wr_f(uint8_t *p, double d)
{
    uint64_t u;
    memcpy(&u, &d, 8);
    wr(p, u, 8);
}

/* ---- PEEK --------------------------------------------------------------- */

/* PEEK(BP n%), PEEK(SP n%), PEEK(WP n%): read at n% and step it on. */
static bas_value peek_step(bas_vm *vm, bas_args *a, int size)
{
    if (bas_arg_count(a) != 1)
        bas_lib_syntax(vm);
    int pc, end;
    bas_arg_span(a, 0, &pc, &end);
    var *v;
    uint8_t *p = var_place(vm, pc, end, &v);
    if (v->type != T_INT)
        bas_raise(vm, "Not integer variable");
    int64_t *np = (int64_t *)(void *)p;
    uint32_t at = (uint32_t)*np;
    if (size == 4 && (at & 3))
        bas_raise(vm, "Not on word boundary");
    if (size == 2 && (at & 1))
        bas_raise(vm, "Not on short boundary");
    uint64_t r = rd(bas_mem_read(vm, at, (size_t)size), size);
    *np += size;
    return bas_int((int64_t)r);
}

static bas_value fn_peek(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    static const struct {
        const char *w;
        int size;
    } fixed[] = {{"BYTE", 1}, {"INT8", 1}, {"SHORT", 2}, {"WORD", 4},
                 {"INTEGER", 8}, {"FLOAT", -8}};
    for (size_t k = 0; k < sizeof fixed / sizeof fixed[0]; k++) {
        if (!bas_arg_word(a, fixed[k].w))
            continue;
        if (bas_arg_count(a) != 1)
            bas_lib_syntax(vm);
        int n = fixed[k].size < 0 ? 8 : fixed[k].size;
        /* the firmware rounds the address down to the size */
        uint32_t at = addr_arg(a, 0) & ~(uint32_t)(n - 1);
        const uint8_t *p = bas_mem_read(vm, at, (size_t)n);
        if (fixed[k].size < 0)
            return bas_float(rd_f(p));
        return bas_int((int64_t)rd(p, n));
    }
    if (bas_arg_word(a, "VARADDR")) {
        if (bas_arg_count(a) != 1)
            bas_lib_syntax(vm);
        int pc, end;
        bas_arg_span(a, 0, &pc, &end);
        var *v;
        return bas_int(bas_mem_addr(vm, var_place(vm, pc, end, &v)));
    }
    if (bas_arg_word(a, "BP"))
        return peek_step(vm, a, 1);
    if (bas_arg_word(a, "SP"))
        return peek_step(vm, a, 2);
    if (bas_arg_word(a, "WP"))
        return peek_step(vm, a, 4);
    if (bas_arg_word(a, "VAR")) {
        if (bas_arg_count(a) != 2)
            bas_lib_syntax(vm);
        int pc, end;
        bas_arg_span(a, 0, &pc, &end);
        var *v;
        uint32_t at = bas_mem_addr(vm, var_place(vm, pc, end, &v));
        at += (uint32_t)bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
        return bas_int(*bas_mem_host(vm, at, 1));
    }
    if (bas_arg_word(a, "VARHEADER")) {
        if (bas_arg_count(a) != 1)
            bas_lib_syntax(vm);
        int pc, end;
        bas_arg_span(a, 0, &pc, &end);
        var *v;
        var_place(vm, pc, end, &v);
        return bas_int(bas_mem_var_header(vm, v));
    }
    if (bas_arg_word(a, "CFUNADDR"))
        bas_raise(vm, "PEEK(CFUNADDR) needs a CSUB: CSUB needs PicoMite hardware");
    if (bas_arg_word(a, "STEPPER"))
        bas_raise(vm, "STEPPER needs PicoMite hardware");
    if (bas_arg_count(a) != 2)
        bas_lib_syntax(vm);
    if (bas_arg_is(a, 0, "PROGMEM"))
        bas_raise(vm, "PEEK(PROGMEM) is the firmware's program memory: not simulated");
    if (bas_arg_is(a, 0, "VARTBL"))
        bas_raise(vm, "PEEK(VARTBL) is the firmware's variable table: not simulated");
    /* the old form PEEK(hiword, loword) */
    uint32_t at = ((uint32_t)bas_arg_int(a, 0, INT64_MIN, INT64_MAX) << 16) +
                  (uint32_t)bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    return bas_int(*bas_mem_read(vm, at, 1));
}

/* ---- POKE --------------------------------------------------------------- */

static void cmd_poke(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "DISPLAY"))
        bas_raise(vm, "POKE DISPLAY needs a PicoMite display controller");
    static const struct {
        const char *w;
        int size;
    } fixed[] = {{"BYTE", 1}, {"SHORT", 2}, {"WORD", 4}, {"INTEGER", 8}, {"FLOAT", -8}};
    int n = bas_arg_count(a);
    if (n > 3)
        bas_lib_syntax(vm);
    for (size_t k = 0; k < sizeof fixed / sizeof fixed[0]; k++) {
        if (!bas_arg_word(a, fixed[k].w))
            continue;
        if (bas_arg_count(a) != 2)
            bas_raise(vm, "Argument count");
        int size = fixed[k].size < 0 ? 8 : fixed[k].size;
        uint32_t at = addr_arg(a, 0);
        if (size > 1 && at % (uint32_t)size)
            bas_raisef(vm, "Address not divisible by %d", size);
        if (fixed[k].size < 0) {
            double f = bas_arg_float(a, 1);
            wr_f(bas_mem_host(vm, at, 8), f);
        } else {
            int64_t v = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
            wr(bas_mem_host(vm, at, (size_t)size), (uint64_t)v, size);
        }
        return;
    }
    if (bas_arg_word(a, "VAR")) {
        if (bas_arg_count(a) != 3)
            bas_raise(vm, "Argument count");
        int pc, end;
        bas_arg_span(a, 0, &pc, &end);
        var *v;
        uint8_t *p = var_place(vm, pc, end, &v);
        if (v->flags & V_CONST)
            bas_raise(vm, "Cannot change a constant");
        uint32_t at = bas_mem_addr(vm, p) + (uint32_t)bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
        int64_t b = bas_arg_int(a, 2, INT64_MIN, INT64_MAX);
        *bas_mem_host(vm, at, 1) = (uint8_t)b;
        return;
    }
    if (n != 3)
        bas_raise(vm, "Argument count");
    if (bas_arg_is(a, 0, "VARTBL"))
        bas_raise(vm, "POKE VARTBL is the firmware's variable table: not simulated");
    /* the old form POKE hiword, loword, byte */
    uint32_t at = ((uint32_t)bas_arg_int(a, 0, INT64_MIN, INT64_MAX) << 16) +
                  (uint32_t)bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    int64_t b = bas_arg_int(a, 2, INT64_MIN, INT64_MAX);
    *bas_mem_host(vm, at, 1) = (uint8_t)b;
}

/* ---- MEMORY SET / COPY ---------------------------------------------------- */

/* Host bytes for n items of es bytes, step items apart, from address at:
 * the whole span must lie in one variable. */
static uint8_t *span(bas_vm *vm, uint32_t at, int64_t n, int64_t step, int es)
{
    /* n is at most 2^32 here, step 2^16, es 8: the product cannot wrap */
    if ((uint64_t)n > 0xFFFFFFFFu)
        bas_mem_host(vm, at, SIZE_MAX); /* raises: names the block's end */
    uint64_t bytes = (uint64_t)(n - 1) * (uint64_t)step * (uint64_t)es + (uint64_t)es;
    if (bytes > 0xFFFFFFFFu)
        bas_mem_bad(vm, at);
    return bas_mem_host(vm, at, (size_t)bytes);
}

static int nargs_between(bas_vm *vm, bas_args *a, int lo, int hi)
{
    int n = bas_arg_count(a);
    if (n < lo || n > hi)
        bas_lib_syntax(vm);
    return n;
}

static void mem_set(bas_vm *vm, bas_args *a)
{
    int size = 1, step_ok = 0;
    int isf = 0;
    if (bas_arg_word(a, "BYTE"))
        size = 1;
    else if (bas_arg_word(a, "SHORT"))
        size = 2;
    else if (bas_arg_word(a, "WORD"))
        size = 4;
    else if (bas_arg_word(a, "INTEGER"))
        size = 8, step_ok = 1;
    else if (bas_arg_word(a, "FLOAT"))
        size = 8, step_ok = 1, isf = 1;
    int n = nargs_between(vm, a, 3, step_ok ? 4 : 3);
    uint32_t at = addr_arg(a, 0);
    if (size > 1 && at % (uint32_t)size)
        bas_raisef(vm, "Address not divisible by %d", size);
    int64_t v = 0;
    double f = 0;
    if (isf)
        f = bas_arg_float(a, 1);
    else if (size == 8)
        v = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    else
        v = bas_arg_int(a, 1, 0, size == 1 ? 255 : size == 2 ? 65535 : 0xFFFFFFFFll);
    int64_t count = bas_arg_int(a, 2, INT64_MIN, INT64_MAX);
    int64_t step = n == 4 ? bas_arg_int(a, 3, 0, 0xFFFF) : 1;
    if (count <= 0)
        return;
    uint8_t *p = span(vm, at, count, step, size);
    for (int64_t k = 0; k < count; k++) {
        uint8_t *q = p + (size_t)(k * step * size);
        if (isf)
            wr_f(q, f);
        else
            wr(q, (uint64_t)v, size);
    }
}

static void mem_copy(bas_vm *vm, bas_args *a)
{
    int es = 1;
    if (bas_arg_word(a, "INTEGER") || bas_arg_word(a, "FLOAT"))
        es = 8;
    int n = nargs_between(vm, a, 3, 5);
    uint32_t from = addr_arg(a, 0), to = addr_arg(a, 1);
    int64_t count = bas_arg_int(a, 2, INT64_MIN, INT64_MAX);
    if (es == 8 && count > 0) {
        if (from % 8 || to % 8)
            bas_raise(vm, "Address not divisible by 8");
    }
    int64_t sin = n >= 4 && bas_arg_present(a, 3) ? bas_arg_int(a, 3, 0, 0xFFFF) : 1;
    int64_t sout = n == 5 ? bas_arg_int(a, 4, 0, 0xFFFF) : 1;
    if (count <= 0)
        return;
    uint8_t *s = span(vm, from, count, sin, es);
    uint8_t *d = span(vm, to, count, sout, es);
    if (sin == 1 && sout == 1) {
        memmove(d, s, (size_t)(count * es));
        return;
    }
    /* the firmware walks backwards when the source lies below the
     * destination, so an overlapping copy inside one array goes as there */
    if (from < to) {
        for (int64_t k = count - 1; k >= 0; k--)
            memmove(d + (size_t)(k * sout * es), s + (size_t)(k * sin * es), (size_t)es);
    } else {
        for (int64_t k = 0; k < count; k++)
            memmove(d + (size_t)(k * sout * es), s + (size_t)(k * sin * es), (size_t)es);
    }
}

/* ---- MEMORY PACK / UNPACK / PRINT / INPUT ------------------------------- */

/* Argument i as an integer array a%() (its bytes, *room = their number)
 * or as an address of need bytes. */
static uint8_t *mem_arg(bas_vm *vm, bas_args *a, int i, size_t need, size_t *room,
                        int *is_array)
{
    bas_array arr;
    if (bas_arg_array(a, i, &arr)) {
        if (arr.type != BAS_INTEGER)
            bas_raisef(vm, "Argument %d must be an integer array", i + 1);
        *room = arr.count * 8;
        *is_array = 1;
        return (uint8_t *)arr.ints;
    }
    *is_array = 0;
    *room = need;
    return need ? bas_mem_host(vm, addr_arg(a, i), need) : NULL;
}

static void mem_pack(bas_vm *vm, bas_args *a, int unpack)
{
    if (bas_arg_count(a) != 4)
        bas_lib_syntax(vm);
    int64_t n = bas_arg_int(a, 2, INT64_MIN, INT64_MAX);
    if (n <= 0)
        return;
    int size = (int)bas_arg_int(a, 3, 1, 32);
    if (!(size == 1 || size == 4 || size == 8 || size == 16 || size == 32))
        bas_raise(vm, "Invalid size");
    if (n > 0x10000000)
        bas_raise(vm, "Not enough memory");
    size_t packed = (size_t)(((uint64_t)n * (uint64_t)size + 7) / 8);
    size_t wide = (size_t)n * 8;
    /* the wide side holds n integers, the narrow side n items of size bits */
    size_t need0 = unpack ? packed : wide, need1 = unpack ? wide : packed;
    size_t room;
    int arr0, arr1;
    uint8_t *src = mem_arg(vm, a, 0, 0, &room, &arr0);
    if (arr0 && room < need0)
        bas_raise(vm, "Source array too small");
    uint8_t *dst = mem_arg(vm, a, 1, 0, &room, &arr1);
    if (arr1 && room < need1)
        bas_raise(vm, "Destination array too small");
    uint32_t at0 = arr0 ? 0 : addr_arg(a, 0), at1 = arr1 ? 0 : addr_arg(a, 1);
    uint32_t wide_at = unpack ? at1 : at0, narrow_at = unpack ? at0 : at1;
    if (wide_at % 8)
        bas_raise(vm, "Address not divisible by 8");
    if ((size == 16 && narrow_at % 2) || (size == 32 && narrow_at % 4))
        bas_raisef(vm, "Address not divisible by %d", size / 8);
    if (!arr0)
        src = bas_mem_host(vm, at0, need0);
    if (!arr1)
        dst = bas_mem_host(vm, at1, need1);
    for (int64_t k = 0; k < n; k++) {
        if (!unpack) {
            uint64_t v = rd(src + k * 8, 8);
            if (size == 1) {
                uint8_t *q = dst + k / 8;
                if (k % 8 == 0)
                    *q = 0;
                *q |= (uint8_t)((v & 1) << (k % 8));
            } else if (size == 4) {
                uint8_t *q = dst + k / 2;
                if (k % 2 == 0)
                    *q = (uint8_t)(v & 15);
                else
                    *q |= (uint8_t)((v & 15) << 4);
            } else {
                wr(dst + k * (size / 8), v, size / 8);
            }
        } else {
            uint64_t v;
            if (size == 1)
                v = (src[k / 8] >> (k % 8)) & 1;
            else if (size == 4)
                v = k % 2 ? src[k / 2] >> 4 : src[k / 2] & 15;
            else
                v = rd(src + k * (size / 8), size / 8);
            wr(dst + k * 8, v, 8);
        }
    }
}

static void mem_file(bas_vm *vm, bas_args *a, int input)
{
    if (bas_arg_count(a) != 3)
        bas_lib_syntax(vm);
    int ch = (int)bas_arg_int(a, 0, 1, BAS_MAX_CHANNEL);
    int64_t n = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    size_t room;
    int arr;
    uint8_t *p = mem_arg(vm, a, 2, n > 0 ? (size_t)n : 0, &room, &arr);
    if (n <= 0)
        return;
    if (arr && room < (uint64_t)n)
        bas_raise(vm, "Source array too small");
    if (!input) {
        bas_channel_write(vm, ch, (const char *)p, (size_t)n);
        return;
    }
    if (!vm->chans.read)
        bas_raise(vm, "File number is not open");
    for (int64_t k = 0; k < n; k++) {
        int c = vm->chans.read(vm->chans.ctx, vm, ch);
        if (c < 0)
            bas_raise(vm, "End of file");
        p[k] = (uint8_t)c;
    }
}

/* ---- the MEMORY report ---------------------------------------------------- */

static size_t page_up(size_t n)
{
    return (n + FW_PAGE - 1) & ~(size_t)(FW_PAGE - 1);
}

static void count_var(const bas_vm *vm, const var *v, int *cnt, size_t *heap)
{
    ++*cnt;
    if (v->flags & V_REF)
        return;
    if (v->flags & V_ARRAY)
        *heap += page_up((size_t)v->count * bas_var_esize(vm, v));
    else if (v->type == T_STR)
        *heap += 256;
    else if (v->type == T_STRUCT)
        *heap += page_up(v->bytes);
}

static void line_out(bas_vm *vm, int k, int pct, const char *what)
{
    char buf[96];
    int n = snprintf(buf, sizeof buf, "%4dK (%2d%%) %s\n", k, pct, what);
    bas_output(vm, buf, (size_t)n);
}

static void mem_report(bas_vm *vm)
{
    /* program: raymite's program text and lines (the device counts its
     * tokenised form, a little smaller) */
    size_t prog = 0;
    int lines = 0;
    for (int i = 0; i < vm->nlines; i++) {
        if (vm->lines[i].first >= vm->imm_first)
            break;
        prog += (size_t)vm->lines[i].text_len + 1;
        lines++;
    }
    int psize = (int)((prog + 512) / 1024);
    int ppct = (int)(prog * 100 / FW_PROG);
    if (ppct > 100)
        ppct = 100;
    if (lines && psize == 0)
        psize = ppct = 1;
    char what[64];
    bas_output(vm, "Program:\n", 9);
    snprintf(what, sizeof what, "Program (%d lines)", lines);
    line_out(vm, psize, ppct, what);
    line_out(vm, (FW_PROG + 512) / 1024 - psize, 100 - ppct, "Free");
    bas_output(vm, "\nSaved Variables:\n", 18);
    line_out(vm, (FW_SAVED + 512) / 1024, 100, "Free");
    /* RAM: the variable table's entries and the heap pages of arrays and
     * strings as the firmware counts them; raymite has no other heap
     * users, so General is 0 */
    int cnt = 0;
    size_t heap = 0;
    for (var *v = vm->globals; v; v = v->gnext)
        count_var(vm, v, &cnt, &heap);
    for (var *v = vm->statics; v; v = v->gnext)
        count_var(vm, v, &cnt, &heap);
    for (int i = 0; i < vm->nlocals; i++)
        count_var(vm, &vm->locals[i], &cnt, &heap);
    size_t ram = FW_HEAP + (size_t)FW_VARS * FW_VARSIZE;
    size_t used = (size_t)cnt * FW_VARSIZE + heap;
    int vsize = (int)((used + 512) / 1024);
    int vpct = (int)(used * 100 / ram);
    if (cnt && vsize == 0)
        vsize = vpct = 1;
    int free_k = (int)((ram + 512) / 1024) - vsize;
    int free_pct = 100 - vpct;
    if (free_k < 0)
        free_k = free_pct = 0;
    bas_output(vm, "\nRAM:\n", 6);
    snprintf(what, sizeof what, "%d Variable%s", cnt, cnt == 1 ? "" : "s");
    line_out(vm, vsize, vpct, what);
    line_out(vm, 0, 0, "General");
    line_out(vm, free_k, free_pct, "Free");
}

static void cmd_memory(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "SHARE"))
        bas_raise(vm, "MEMORY SHARE needs PicoMite hardware");
    if (bas_arg_word(a, "PACK"))
        mem_pack(vm, a, 0);
    else if (bas_arg_word(a, "UNPACK"))
        mem_pack(vm, a, 1);
    else if (bas_arg_word(a, "PRINT"))
        mem_file(vm, a, 0);
    else if (bas_arg_word(a, "INPUT"))
        mem_file(vm, a, 1);
    else if (bas_arg_word(a, "COPY"))
        mem_copy(vm, a);
    else if (bas_arg_word(a, "SET"))
        mem_set(vm, a);
    else /* as the firmware: anything else is the report */
        mem_report(vm);
}

/* MM.INFO(STACK): [compat] the device's stack pointer; here a model that
 * starts at the top of SRAM and falls with the call depth */
static bas_value info_stack(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    return bas_int(0x20081F00ll - 128ll * vm->nframes);
}

int bas_lib_mem_register(bas_vm *vm)
{
    return bas_add_function(vm, "PEEK", fn_peek, NULL, BAS_FN_BRACKETS) |
           bas_add_command(vm, "POKE", cmd_poke, NULL) |
           bas_add_command(vm, "MEMORY", cmd_memory, NULL) |
           bas_add_info(vm, "STACK", info_stack, NULL);
}
