/* lib_struct.c - the STRUCT command (COPY, SORT, EXTRACT, INSERT, CLEAR,
 * SWAP, PRINT, SAVE, LOAD) and the STRUCT() function (FIND, OFFSET, SIZEOF,
 * TYPE) of docs/MMBasic_Structures_Manual.md, with the firmware's checks in
 * its order and its texts. Structures themselves are struct.c's. */
#include "lib.h"
#include "lib_struct.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int is_sub(const bas_vm *vm, const tok *t, const char *w)
{
    if (t->k == TK_KW)
        return strcmp(bas_kw_names[t->x], w) == 0;
    return t->k == TK_NAME && t->sub == 0 && strcmp(vm->syms[t->x].name, w) == 0;
}

/* A structure argument at *p; raises notmsg when none is written there. */
static void need_ref(bas_vm *vm, int *p, sref *r, const char *notmsg)
{
    const tok *t = &vm->toks[*p];
    if (bas_struct_ref(vm, p, r))
        return;
    if (t->k == TK_NAME && !bas_find_var(vm, t->x) && !(t[1].k == TK_LP && t[2].k == TK_RP))
        bas_raise_name(vm, t->x, " is not declared");
    bas_raise(vm, notmsg);
}

static void expect_end(bas_vm *vm, int p, int end)
{
    if (p != end)
        bas_raise(vm, "Unexpected text");
}

/* ---- SORT ------------------------------------------------------------------ */

static int cmp_member(const sref *r, const uint8_t *a, const uint8_t *b, int flags)
{
    int c = 0;
    if (r->lv.type == T_INT) {
        int64_t x, y;
        memcpy(&x, a, 8);
        memcpy(&y, b, 8);
        c = x < y ? -1 : x > y;
    } else if (r->lv.type == T_FLT) {
        double x, y;
        memcpy(&x, a, 8);
        memcpy(&y, b, 8);
        c = x < y ? -1 : x > y;
    } else {
        int la = a[0], lb = b[0];
        if ((flags & 4) && (la == 0 || lb == 0)) {
            c = la == lb ? 0 : la == 0 ? 1 : -1; /* empty strings after the rest */
        } else {
            int n = la < lb ? la : lb;
            for (int k = 1; k <= n && !c; k++) {
                int x = a[k], y = b[k];
                if (flags & 2) {
                    x = toupper(x);
                    y = toupper(y);
                }
                c = x < y ? -1 : x > y;
            }
            if (!c)
                c = la < lb ? -1 : la > lb;
        }
    }
    return (flags & 1) ? -c : c;
}

static void st_sort(bas_vm *vm, int p, int end)
{
    sref r;
    need_ref(vm, &p, &r, "Expected a structure array");
    if (!r.whole)
        bas_raise(vm, "Expected a structure array");
    if (!r.member)
        bas_raise(vm, "Expected structarray().membername syntax");
    if (r.lv.type == T_STRUCT)
        bas_raise(vm, "Cannot sort by nested structure member");
    int flags = 0;
    if (p < end) {
        if (vm->toks[p].k != TK_COMMA)
            bas_raise(vm, "Unexpected text");
        p++;
        int64_t f = bas_eval_int(vm, &p);
        if (f < 0 || f > 7)
            bas_range(vm, f, 0, 7);
        flags = (int)f;
        expect_end(vm, p, end);
    }
    /* the firmware's shell sort (halving gaps): equal keys end up where
     * its passes put them, so the order of ties is the device's */
    uint8_t *base = r.v->data;
    size_t sz = r.stride;
    uint8_t *tmp = bas_alloc(vm, sz);
    int n = r.count;
    for (int gap = n / 2; gap > 0; gap /= 2)
        for (int i = gap; i < n; i++) {
            memcpy(tmp, base + (size_t)i * sz, sz);
            int j = i;
            for (; j >= gap; j -= gap) {
                uint8_t *prev = base + (size_t)(j - gap) * sz;
                if (cmp_member(&r, prev + r.off, tmp + r.off, flags) <= 0)
                    break;
                memcpy(base + (size_t)j * sz, prev, sz);
            }
            memcpy(base + (size_t)j * sz, tmp, sz);
        }
}

/* ---- EXTRACT / INSERT -------------------------------------------------------- */

/* The simple 1-D array NAME() at *p (for EXTRACT's destination and
 * INSERT's source). */
static var *simple_array(bas_vm *vm, int *p, const char *notarr, const char *isstruct,
                         const char *onedim)
{
    const tok *t = &vm->toks[*p];
    if (!(t->k == TK_NAME && t[1].k == TK_LP && t[2].k == TK_RP))
        bas_raise(vm, notarr);
    var *v = bas_lookup(vm, t, 0);
    if (v->type == T_STRUCT)
        bas_raise(vm, isstruct);
    if (!(v->flags & V_ARRAY))
        bas_raise(vm, notarr);
    if (v->ndim != 1)
        bas_raise(vm, onedim);
    *p += 3;
    return v;
}

static void member_array_checks(bas_vm *vm, const sref *r, const char *nested)
{
    if (!r->whole || !r->member)
        bas_raise(vm, "Expected a structure array, not a single structure");
    if (r->v->ndim != 1)
        bas_raise(vm, "Only 1-dimensional structure arrays are supported");
    if (r->lv.type == T_STRUCT)
        bas_raise(vm, nested);
}

static void st_extract(bas_vm *vm, int p, int end)
{
    sref r;
    need_ref(vm, &p, &r, "Expected a structure array, not a single structure");
    member_array_checks(vm, &r, "Cannot extract nested structure member");
    if (vm->toks[p].k != TK_COMMA)
        bas_raise(vm, "Expected comma and destination array");
    p++;
    var *d = simple_array(vm, &p, "Destination must be an array",
                          "Destination must be a simple array, not a structure",
                          "Destination must be a 1-dimensional array");
    expect_end(vm, p, end);
    if (d->count != r.count)
        bas_raisef(vm, "Arrays must have the same size (source=%d, dest=%d)", (int)r.count,
                   (int)d->count);
    if (d->type != r.lv.type)
        bas_raise(vm, "Type mismatch: structure member and destination array must have same type");
    if (d->type == T_STR && d->cap != r.lv.cap)
        bas_raisef(vm, "String length mismatch: member length=%d, array length=%d", r.lv.cap, d->cap);
    size_t es = bas_var_esize(vm, d);
    for (int i = 0; i < r.count; i++)
        memcpy((uint8_t *)d->data + (size_t)i * es, (uint8_t *)r.v->data + (size_t)i * r.stride + r.off, es);
}

static void st_insert(bas_vm *vm, int p, int end)
{
    var *s = simple_array(vm, &p, "Source must be an array",
                          "Source must be a simple array, not a structure",
                          "Source must be a 1-dimensional array");
    if (vm->toks[p].k != TK_COMMA)
        bas_raise(vm, "Expected comma after source array");
    p++;
    sref r;
    need_ref(vm, &p, &r, "Expected a structure array, not a single structure");
    member_array_checks(vm, &r, "Cannot insert into nested structure member");
    expect_end(vm, p, end);
    if (s->count != r.count)
        bas_raisef(vm, "Arrays must have the same size (source=%d, dest=%d)", (int)s->count,
                   (int)r.count);
    if (s->type != r.lv.type)
        bas_raise(vm, "Type mismatch: source array and structure member must have same type");
    if (s->type == T_STR && s->cap != r.lv.cap)
        bas_raisef(vm, "String length mismatch: array length=%d, member length=%d", s->cap, r.lv.cap);
    size_t es = bas_var_esize(vm, s);
    for (int i = 0; i < r.count; i++)
        memcpy((uint8_t *)r.v->data + (size_t)i * r.stride + r.off, (uint8_t *)s->data + (size_t)i * es, es);
}

/* ---- PRINT ------------------------------------------------------------------- */

/* Lines end in "\n" as PRINT's do on the console ([compat] the firmware sends
 * "\r\n"). */
static void out(bas_vm *vm, const char *s)
{
    bas_output(vm, s, strlen(s));
}

static void print_scalar(bas_vm *vm, int type, const uint8_t *p)
{
    char buf[300];
    if (type == T_INT) {
        int64_t v;
        memcpy(&v, p, 8);
        snprintf(buf, sizeof buf, "%lld", (long long)v);
        out(vm, buf);
    } else if (type == T_FLT) {
        double v;
        memcpy(&v, p, 8);
        buf[bas_fmt_float(v, buf)] = 0;
        out(vm, buf);
    } else if (type == T_STR) {
        out(vm, "\"");
        bas_output(vm, (const char *)p + 1, p[0]);
        out(vm, "\"");
    } else {
        out(vm, "(nested struct - use deeper access)");
    }
}

/* The firmware's member count: (ub + 1 - OPTION BASE) per dimension. */
static int64_t live_count(const bas_vm *vm, const smember *m)
{
    int64_t n = 1;
    for (int d = 0; d < m->ndim; d++)
        n *= m->ub[d] + 1 - vm->opt_base;
    return n;
}

static void print_struct(bas_vm *vm, const stype *sd, const uint8_t *e)
{
    char buf[100];
    for (int i = 0; i < sd->nmem; i++) {
        const smember *m = &sd->m[i];
        const uint8_t *mp = e + m->off;
        int64_t n = live_count(vm, m);
        if (m->type == T_STRUCT) {
            const stype *nd = &vm->types[m->stype];
            snprintf(buf, sizeof buf, "  .%s = %s:\n", m->name, nd->name);
            out(vm, buf);
            for (int k = 0; k < nd->nmem; k++) {
                snprintf(buf, sizeof buf, "    .%s = ", nd->m[k].name);
                out(vm, buf);
                print_scalar(vm, nd->m[k].type, mp + nd->m[k].off);
                out(vm, "\n");
            }
        } else if (n == 1) {
            snprintf(buf, sizeof buf, "  .%s = ", m->name);
            out(vm, buf);
            print_scalar(vm, m->type, mp);
            out(vm, "\n");
        } else {
            snprintf(buf, sizeof buf, "  .%s() = ", m->name);
            out(vm, buf);
            for (int64_t k = 0; k < n; k++) {
                if (k)
                    out(vm, ", ");
                print_scalar(vm, m->type, mp + (size_t)k * (size_t)m->esize);
            }
            out(vm, "\n");
        }
    }
}

static void st_print(bas_vm *vm, int p, int end)
{
    sref r;
    need_ref(vm, &p, &r, "Expected a structure variable");
    if (r.member)
        bas_raise(vm, "Cannot print a structure member, use whole structure");
    expect_end(vm, p, end);
    const stype *sd = &vm->types[r.lv.stype];
    char buf[100];
    out(vm, sd->name);
    if (r.whole) {
        snprintf(buf, sizeof buf, " array (%d elements):\n", (int)r.count);
        out(vm, buf);
    } else {
        out(vm, ":\n");
    }
    for (int i = 0; i < r.count; i++) {
        if (r.whole) {
            snprintf(buf, sizeof buf, "[%d]:\n", i + vm->opt_base);
            out(vm, buf);
        }
        print_struct(vm, sd, (const uint8_t *)r.lv.p + (size_t)i * r.stride);
    }
}

/* ---- COPY / CLEAR / SWAP ------------------------------------------------------ */

static void st_copy(bas_vm *vm, int p, int end)
{
    sref s, d;
    need_ref(vm, &p, &s, "Source must be a structure variable");
    if (s.member)
        bas_raise(vm, "Cannot copy structure member, use whole structure");
    if (!bas_is_kw(&vm->toks[p], KW_TO))
        bas_raise(vm, "Expected TO");
    p++;
    need_ref(vm, &p, &d, "Destination must be a structure variable");
    if (d.member)
        bas_raise(vm, "Cannot copy to structure member, use whole structure");
    expect_end(vm, p, end);
    if (s.lv.stype != d.lv.stype)
        bas_raise(vm, "Structure types must match");
    if (s.whole != d.whole)
        bas_raise(vm, "Both source and destination must be arrays or both must be single structs");
    if (s.whole && d.count < s.count)
        bas_raise(vm, "Destination array too small");
    memmove(d.lv.p, s.lv.p, s.stride * (size_t)s.count);
}

static void st_clear(bas_vm *vm, int p, int end)
{
    sref r;
    need_ref(vm, &p, &r, "Expected a structure variable");
    if (r.member)
        bas_raise(vm, "Cannot clear a structure member, use whole structure");
    expect_end(vm, p, end);
    memset(r.lv.p, 0, r.stride * (size_t)r.count);
}

static void st_swap(bas_vm *vm, int p, int end)
{
    sref a, b;
    need_ref(vm, &p, &a, "First argument must be a structure variable");
    if (a.member)
        bas_raise(vm, "Cannot swap structure member, use whole structure");
    if (a.whole)
        bas_raise(vm, "First argument must be a structure variable");
    if (vm->toks[p].k != TK_COMMA)
        bas_raise(vm, "Expected comma");
    p++;
    need_ref(vm, &p, &b, "Second argument must be a structure variable");
    if (b.member)
        bas_raise(vm, "Cannot swap structure member, use whole structure");
    if (b.whole)
        bas_raise(vm, "Second argument must be a structure variable");
    expect_end(vm, p, end);
    if (a.lv.stype != b.lv.stype)
        bas_raise(vm, "Structure types must match");
    size_t n = a.stride;
    uint8_t *t = bas_alloc(vm, n);
    memcpy(t, a.lv.p, n);
    memmove(a.lv.p, b.lv.p, n);
    memcpy(b.lv.p, t, n);
}

/* ---- SAVE / LOAD ------------------------------------------------------------- */

static void st_file(bas_vm *vm, int p, int end, int save)
{
    if (vm->toks[p].k != TK_HASH)
        bas_raise(vm, "Expected #filenumber");
    p++;
    int64_t fn = bas_eval_int(vm, &p);
    if (fn < 1 || fn > BAS_MAX_CHANNEL)
        bas_raise(vm, "Invalid file number");
    if (vm->toks[p].k != TK_COMMA)
        bas_raise(vm, "Expected comma");
    p++;
    const tok *t = &vm->toks[p];
    if (t->k == TK_NAME && !(t->flags & TF_PAREN)) {
        var *v = bas_find_var(vm, t->x);
        if (v && v->type == T_STRUCT && (v->flags & V_ARRAY))
            bas_raise(vm, "Array variable requires () or (index)");
    }
    sref r;
    need_ref(vm, &p, &r, "Expected a structure variable");
    if (r.member)
        bas_raise(vm, save ? "Cannot save a structure member, use whole structure"
                           : "Cannot load into a structure member, use whole structure");
    expect_end(vm, p, end);
    size_t n = r.stride * (size_t)r.count;
    uint8_t *d = r.lv.p;
    if (save) {
        bas_channel_write(vm, (int)fn, (const char *)d, n);
        return;
    }
    /* the firmware reads what is there: a short file leaves the rest */
    for (size_t i = 0; i < n; i++) {
        int c = bas_channel_getc(vm, (int)fn);
        if (c < 0)
            break;
        d[i] = (uint8_t)c;
    }
}

static void cmd_struct(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int p, end;
    bas_args_range(a, &p, &end);
    const tok *t = &vm->toks[p];
    p++;
    if (is_sub(vm, t, "COPY"))
        st_copy(vm, p, end);
    else if (is_sub(vm, t, "SORT"))
        st_sort(vm, p, end);
    else if (is_sub(vm, t, "CLEAR"))
        st_clear(vm, p, end);
    else if (is_sub(vm, t, "SWAP"))
        st_swap(vm, p, end);
    else if (is_sub(vm, t, "SAVE"))
        st_file(vm, p, end, 1);
    else if (is_sub(vm, t, "LOAD"))
        st_file(vm, p, end, 0);
    else if (is_sub(vm, t, "PRINT"))
        st_print(vm, p, end);
    else if (is_sub(vm, t, "EXTRACT"))
        st_extract(vm, p, end);
    else if (is_sub(vm, t, "INSERT"))
        st_insert(vm, p, end);
    else
        bas_raise(vm, "Unknown STRUCT subcommand");
}

/* ---- STRUCT() ------------------------------------------------------------------ */

static int type_arg(bas_vm *vm, bas_args *a, int i)
{
    size_t n;
    const char *s = bas_arg_str(a, i, &n);
    char up[MAXNAME + 1];
    if (n > MAXNAME)
        n = MAXNAME;
    for (size_t k = 0; k < n; k++)
        up[k] = (char)toupper((unsigned char)s[k]);
    int ty = bas_find_type(vm, up, (int)n);
    if (ty < 0)
        bas_raise(vm, "Structure type not found");
    return ty;
}

static const smember *member_arg(bas_vm *vm, bas_args *a, int ty, int i)
{
    size_t n;
    const char *s = bas_arg_str(a, i, &n);
    const stype *sd = &vm->types[ty];
    for (int k = 0; k < sd->nmem; k++)
        if (strlen(sd->m[k].name) == n) {
            size_t j = 0;
            while (j < n && toupper((unsigned char)s[j]) == sd->m[k].name[j])
                j++;
            if (j == n)
                return &sd->m[k];
        }
    bas_raise(vm, "Member not found in structure");
}

static bas_value fn_find(bas_vm *vm, bas_args *a)
{
    int n = bas_arg_count(a);
    if (n != 2 && n != 3 && n != 4)
        bas_raise(vm, "Syntax: STRUCT(FIND array().member, value [, start] [, size])");
    int pc, end;
    bas_args_range(a, &pc, &end);
    (void)end;
    sref r;
    need_ref(vm, &pc, &r, "Expected a structure array");
    if (!r.whole)
        bas_raise(vm, "Expected an array of structures");
    if (!r.member)
        bas_raise(vm, "Must specify a member (e.g., array().membername)");
    if (r.lv.type == T_STRUCT)
        bas_raise(vm, "Cannot search array members");
    bas_value want = bas_arg_value(a, 1);
    int start = 0;
    if (n >= 3 && bas_arg_present(a, 2)) {
        start = (int)(bas_arg_int(a, 2, vm->opt_base, vm->opt_base + r.count) - vm->opt_base);
        if (start >= r.count)
            return bas_int(-1);
    }
    lval len_lv;
    int regex = n == 4;
    if (regex) {
        if (r.lv.type != T_STR)
            bas_raise(vm, "Regex search only works with string members");
        if (want.type != BAS_STRING)
            bas_raise(vm, "Regex pattern must be a string");
        int q, qe;
        bas_arg_span(a, 3, &q, &qe);
        bas_lvalue(vm, &q, &len_lv);
        if (len_lv.type != T_INT && len_lv.type != T_FLT)
            bas_raise(vm, "Size variable must be numeric");
    }
    const uint8_t *base = (const uint8_t *)r.v->data + r.off;
    for (int i = start; i < r.count; i++) {
        const uint8_t *m = base + (size_t)i * r.stride;
        if (r.lv.type == T_INT) {
            int64_t x, w;
            memcpy(&x, m, 8);
            if (want.type == BAS_INTEGER)
                w = want.i;
            else if (want.type == BAS_FLOAT)
                w = (int64_t)want.f; /* the firmware truncates here */
            else
                bas_raise(vm, "Type mismatch: expected numeric value");
            if (x == w)
                return bas_int(i + vm->opt_base);
        } else if (r.lv.type == T_FLT) {
            double x, w;
            memcpy(&x, m, 8);
            if (want.type == BAS_FLOAT)
                w = want.f;
            else if (want.type == BAS_INTEGER)
                w = (double)want.i;
            else
                bas_raise(vm, "Type mismatch: expected numeric value");
            if (x == w)
                return bas_int(i + vm->opt_base);
        } else if (regex) {
            int ml = 0;
            if (bas_regex_match(want.s, want.len, (const char *)m + 1, m[0], &ml) >= 0) {
                val lv = {T_INT, ml, 0, NULL, 0};
                bas_store(vm, &len_lv, &lv);
                return bas_int(i + vm->opt_base);
            }
        } else {
            if (want.type != BAS_STRING)
                bas_raise(vm, "Type mismatch: expected string value");
            if (m[0] == want.len && memcmp(m + 1, want.s, want.len) == 0)
                return bas_int(i + vm->opt_base);
        }
    }
    if (regex) {
        val z = {T_INT, 0, 0, NULL, 0};
        bas_store(vm, &len_lv, &z);
    }
    return bas_int(-1);
}

static bas_value fun_struct(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int p, end;
    bas_args_range(a, &p, &end);
    const tok *t = &vm->toks[p];
    if (is_sub(vm, t, "FIND")) {
        bas_arg_word(a, "FIND");
        return fn_find(vm, a);
    }
    if (is_sub(vm, t, "OFFSET")) {
        bas_arg_word(a, "OFFSET");
        if (bas_arg_count(a) != 2)
            bas_raise(vm, "Syntax: STRUCT(OFFSET typename$, element$)");
        int ty = type_arg(vm, a, 0);
        return bas_int(member_arg(vm, a, ty, 1)->off);
    }
    if (is_sub(vm, t, "SIZEOF")) {
        bas_arg_word(a, "SIZEOF");
        if (bas_arg_count(a) != 1)
            bas_raise(vm, "Syntax: STRUCT(SIZEOF typename$)");
        return bas_int(vm->types[type_arg(vm, a, 0)].size);
    }
    if (is_sub(vm, t, "TYPE")) {
        bas_arg_word(a, "TYPE");
        if (bas_arg_count(a) != 2)
            bas_raise(vm, "Syntax: STRUCT(TYPE typename$, element$)");
        int ty = type_arg(vm, a, 0);
        const smember *m = member_arg(vm, a, ty, 1);
        /* the firmware's type codes: T_NBR 1, T_STR 2, T_INT 4, T_STRUCT 0x80 */
        return bas_int(m->type == T_FLT ? 1 : m->type == T_STR ? 2 : m->type == T_INT ? 4 : 0x80);
    }
    bas_raise(vm, "Unknown STRUCT subfunction");
}

int bas_lib_struct_register(bas_vm *vm)
{
    if (bas_add_command(vm, "STRUCT", cmd_struct, NULL) ||
        bas_add_function(vm, "STRUCT", fun_struct, NULL, BAS_FN_BRACKETS))
        return -1;
    return 0;
}

/* LIST TYPE [name]: the TYPE definitions as the firmware lists them, each
 * member with its dimensions, type and offset, then the size. */
void bas_list_types(bas_vm *vm, const char *name, size_t n)
{
    int want = -1;
    if (n) {
        char up[MAXNAME + 1];
        size_t k = 0;
        while (k < n && k < MAXNAME && (isalnum((unsigned char)name[k]) || name[k] == '_' ||
                                        name[k] == '.'))
            up[k] = (char)toupper((unsigned char)name[k]), k++;
        up[k] = 0;
        for (int i = 0; i < vm->ntypes; i++)
            if (!strcmp(vm->types[i].name, up))
                want = i;
        if (want < 0)
            bas_raise(vm, "TYPE not found");
    }
    if (vm->ntypes == 0) {
        bas_output(vm, "No structure types defined\n", 27);
        return;
    }
    char buf[160];
    for (int i = 0; i < vm->ntypes; i++) {
        if (want >= 0 && i != want)
            continue;
        const stype *t = &vm->types[i];
        int len = snprintf(buf, sizeof buf, "TYPE %s\n", t->name);
        bas_output(vm, buf, (size_t)len);
        for (int j = 0; j < t->nmem; j++) {
            const smember *m = &t->m[j];
            char dims[80] = "", ty[MAXNAME + 24];
            size_t dl = 0;
            for (int d = 0; d < m->ndim && dl + 14 < sizeof dims; d++)
                dl += (size_t)snprintf(dims + dl, sizeof dims - dl, "%s%d", d ? "," : "(",
                                       (int)m->ub[d]);
            if (m->ndim)
                snprintf(dims + dl, sizeof dims - dl, ")");
            if (m->type == T_INT)
                snprintf(ty, sizeof ty, "INTEGER");
            else if (m->type == T_FLT)
                snprintf(ty, sizeof ty, "FLOAT");
            else if (m->type == T_STR)
                snprintf(ty, sizeof ty, "STRING LENGTH %d", (int)m->cap);
            else
                snprintf(ty, sizeof ty, "%s", vm->types[m->stype].name);
            len = snprintf(buf, sizeof buf, "    %s%s AS %s  ' offset=%d\n", m->name, dims, ty,
                           (int)m->off);
            bas_output(vm, buf, (size_t)(len < (int)sizeof buf ? len : (int)sizeof buf - 1));
        }
        len = snprintf(buf, sizeof buf, "END TYPE  ' size=%d bytes\n\n", (int)t->size);
        bas_output(vm, buf, (size_t)len);
    }
}
