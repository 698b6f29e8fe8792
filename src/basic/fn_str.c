/* fn_str.c - string built-in functions (LEN ... TAB). Results are at most
 * 255 bytes and live in the statement arena. */
#include "bas_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int64_t iarg(bas_vm *vm, const val *v, int64_t lo, int64_t hi)
{
    int64_t i = bas_toint(vm, v);
    if (i < lo || i > hi)
        bas_range(vm, i, lo, hi);
    return i;
}

static const val *sarg(bas_vm *vm, const val *v)
{
    if (v->t != T_STR)
        bas_raise(vm, "Expected a string");
    return v;
}

static void sres(bas_vm *vm, val *out, const void *s, int n)
{
    *out = bas_mkstr(vm, s, n);
}

static void ires(val *out, int64_t i)
{
    out->t = T_INT;
    out->i = i;
}

/* VAL: the longest leading number; INTEGER when the integer reading is
 * at least as long as the float reading. [compat] no inf/nan/0x forms,
 * which the firmware's strtod would take (spec 15.2 #25). */
static void fn_val(const val *s, val *out)
{
    const uint8_t *p = s->s;
    int n = s->n, i = 0;
    while (i < n && p[i] == ' ')
        i++;
    if (i + 1 < n && p[i] == '&') {
        int c = p[i + 1] & ~0x20, sh = c == 'H' ? 4 : c == 'O' ? 3 : c == 'B' ? 1 : 0;
        uint64_t u = 0;
        if (sh) {
            for (int j = i + 2; j < n; j++) {
                int d = p[j], v = d >= '0' && d <= '9' ? d - '0'
                              : (d | 0x20) >= 'a' && (d | 0x20) <= 'f' ? (d | 0x20) - 'a' + 10 : 99;
                if (v >= (1 << sh))
                    break;
                u = (u << sh) | (uint64_t)v;
            }
            ires(out, (int64_t)u);
            return;
        }
    }
    int j = i;
    if (j < n && (p[j] == '+' || p[j] == '-'))
        j++;
    int d0 = j;
    while (j < n && p[j] >= '0' && p[j] <= '9')
        j++;
    int int_end = j > d0 ? j : i;
    int k = j, fdig = j - d0;
    if (k < n && p[k] == '.') {
        k++;
        while (k < n && p[k] >= '0' && p[k] <= '9') {
            k++;
            fdig++;
        }
    }
    int flt_end = fdig ? k : i;
    if (fdig && k < n && (p[k] == 'e' || p[k] == 'E')) {
        int e = k + 1;
        if (e < n && (p[e] == '+' || p[e] == '-'))
            e++;
        if (e < n && p[e] >= '0' && p[e] <= '9') {
            while (e < n && p[e] >= '0' && p[e] <= '9')
                e++;
            flt_end = e;
        }
    }
    char buf[300];
    if (flt_end > int_end) {
        memcpy(buf, p + i, (size_t)(flt_end - i));
        buf[flt_end - i] = 0;
        out->t = T_FLT;
        out->f = strtod(buf, NULL);
        return;
    }
    if (int_end == i) {
        ires(out, 0);
        return;
    }
    uint64_t u = 0;
    int big = 0;
    for (int q = d0; q < int_end; q++) {
        if (u > (UINT64_MAX - 9) / 10)
            big = 1;
        u = u * 10 + (uint64_t)(p[q] - '0');
    }
    int neg = p[i] == '-';
    if (big || u > (uint64_t)INT64_MAX + (uint64_t)neg) {
        memcpy(buf, p + i, (size_t)(int_end - i));
        buf[int_end - i] = 0;
        out->t = T_FLT;
        out->f = strtod(buf, NULL);
        return;
    }
    ires(out, neg ? (int64_t)(0 - u) : (int64_t)u);
}

static void radix(bas_vm *vm, const val *a, int n, int sh, val *out)
{
    uint64_t u = (uint64_t)bas_toint(vm, &a[0]);
    int64_t w = n > 1 ? iarg(vm, &a[1], 0, 255) : 1;
    char buf[320];
    int k = 0;
    do {
        buf[k++] = "0123456789ABCDEF"[u & ((1u << sh) - 1)];
        u >>= sh;
    } while (u);
    while (k < w)
        buf[k++] = '0';
    if (k > MAXSTR)
        bas_raise(vm, "String too long");
    char r[320];
    for (int i = 0; i < k; i++)
        r[i] = buf[k - 1 - i];
    sres(vm, out, r, k);
}

static void fn_instr(bas_vm *vm, const val *a, int n, val *out)
{
    int64_t start = 1;
    const val *s, *f;
    if (n == 3) {
        if (a[0].t == T_STR)
            bas_raise(vm, "Expected a number");
        start = iarg(vm, &a[0], 0, 255);
        s = sarg(vm, &a[1]);
        f = sarg(vm, &a[2]);
    } else {
        s = sarg(vm, &a[0]);
        f = sarg(vm, &a[1]);
    }
    if (start < 1)
        start = 1;
    ires(out, 0);
    if (f->n == 0)
        return;
    for (int64_t i = start - 1; i + f->n <= s->n; i++)
        if (memcmp(s->s + i, f->s, (size_t)f->n) == 0) {
            ires(out, i + 1);
            return;
        }
}

/* The token after argument [p, ...): the ',' or ')' that ends it. */
static int arg_end(bas_vm *vm, int p)
{
    int depth = 0;
    for (;; p++) {
        const tok *t = &vm->toks[p];
        if (t->k <= TK_COLON)
            bas_raise(vm, "No closing bracket");
        if (depth == 0 && (t->k == TK_COMMA || t->k == TK_RP))
            return p;
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
}

/* INSTR([start,] text$, search$ [, size]): with the size variable the
 * search string is a regular expression and size gets the match's
 * length. Whether the first argument is start decides what the third is,
 * as the firmware tells them apart by its type. */
static void instr_call(bas_vm *vm, int *pc, val *a, val *out)
{
    int n = 0;
    for (;;) {
        if (vm->toks[*pc].k == TK_RP)
            break;
        int regex = n == 3 || (n == 2 && a[0].t == T_STR);
        if (regex) {
            int e = arg_end(vm, *pc);
            const val *s = sarg(vm, &a[n - 2]);
            const val *f = sarg(vm, &a[n - 1]);
            int64_t start = n == 3 ? iarg(vm, &a[0], 0, 255) : 1;
            if (start < 1)
                start = 1;
            int64_t len = 0, at = -1;
            if (start <= s->n)
                at = bas_regex_find(vm, s->s + start - 1, (size_t)(s->n - start + 1),
                                    f->s, (size_t)f->n, &len);
            bas_regex_size(vm, *pc, e, len);
            *pc = e;
            if (vm->toks[*pc].k != TK_RP)
                bas_raise(vm, "Argument count");
            bas_expect_rp(vm, pc);
            ires(out, at < 0 ? 0 : at + start);
            return;
        }
        bas_eval(vm, pc, &a[n++]);
        if (vm->toks[*pc].k != TK_COMMA)
            break;
        (*pc)++;
    }
    bas_expect_rp(vm, pc);
    if (n < 2)
        bas_raise(vm, "Argument count");
    fn_instr(vm, a, n, out);
}

static void fn_tab(bas_vm *vm, const val *a, val *out)
{
    int64_t col = iarg(vm, &a[0], 1, 255) - 1;
    bas_flush(vm);
    int cur = vm->host.column ? vm->host.column(vm->host.ctx) : -1;
    if (cur < 0)
        cur = vm->col;
    char buf[300];
    int k = 0;
    if (cur > col) {
        buf[k++] = '\n';
        cur = 0;
    }
    while (cur < col) {
        buf[k++] = ' ';
        cur++;
    }
    sres(vm, out, buf, k);
}

void bas_fn_str(bas_vm *vm, int fn, int *pc, val *out)
{
    val a[4];
    int n;
    char buf[512];
    switch (fn) {
    case FN_LEN:
        bas_fn_args(vm, pc, a, 1, 1, &n);
        ires(out, sarg(vm, &a[0])->n);
        return;
    case FN_LEFT:
    case FN_RIGHT: {
        bas_fn_args(vm, pc, a, 2, 2, &n);
        const val *s = sarg(vm, &a[0]);
        int64_t k = iarg(vm, &a[1], 0, 255);
        if (k > s->n)
            k = s->n;
        *out = *s;
        if (fn == FN_RIGHT)
            out->s += s->n - k;
        out->n = (int)k;
        return;
    }
    case FN_MID: {
        bas_fn_args(vm, pc, a, 2, 3, &n);
        const val *s = sarg(vm, &a[0]);
        int64_t st = iarg(vm, &a[1], 1, 255);
        int64_t k = n > 2 ? iarg(vm, &a[2], 0, 255) : 255;
        *out = *s;
        if (st > s->n) {
            out->n = 0;
            return;
        }
        if (k > s->n - st + 1)
            k = s->n - st + 1;
        out->s += st - 1;
        out->n = (int)k;
        return;
    }
    case FN_INSTR:
        instr_call(vm, pc, a, out);
        return;
    case FN_UCASE:
    case FN_LCASE: {
        bas_fn_args(vm, pc, a, 1, 1, &n);
        const val *s = sarg(vm, &a[0]);
        for (int i = 0; i < s->n; i++) {
            int c = s->s[i];
            if (fn == FN_UCASE && c >= 'a' && c <= 'z')
                c -= 32;
            else if (fn == FN_LCASE && c >= 'A' && c <= 'Z')
                c += 32;
            buf[i] = (char)c;
        }
        sres(vm, out, buf, s->n);
        return;
    }
    case FN_VAL:
        bas_fn_args(vm, pc, a, 1, 1, &n);
        fn_val(sarg(vm, &a[0]), out);
        return;
    case FN_STR: {
        bas_fn_args(vm, pc, a, 1, 4, &n);
        if (a[0].t == T_STR)
            bas_raise(vm, "Expected a number");
        int m = n > 1 ? (int)iarg(vm, &a[1], -128, 128) : 0;
        int d = n > 2 ? (int)iarg(vm, &a[2], -20, 20) : 0;
        int pad = ' ';
        if (n > 3) {
            const val *c = sarg(vm, &a[3]);
            if (c->n == 0)
                bas_raise(vm, "Zero length argument");
            pad = c->s[0];
        }
        int k = bas_fmt_str(vm, &a[0], m, d, pad, n > 2, buf);
        sres(vm, out, buf, k);
        return;
    }
    case FN_CHR: {
        bas_fn_args(vm, pc, a, 1, 1, &n);
        buf[0] = (char)iarg(vm, &a[0], 0, 255);
        sres(vm, out, buf, 1);
        return;
    }
    case FN_ASC: {
        bas_fn_args(vm, pc, a, 1, 1, &n);
        const val *s = sarg(vm, &a[0]);
        ires(out, s->n ? s->s[0] : 0);
        return;
    }
    case FN_HEX:
    case FN_OCT:
    case FN_BIN:
        bas_fn_args(vm, pc, a, 1, 2, &n);
        radix(vm, a, n, fn == FN_HEX ? 4 : fn == FN_OCT ? 3 : 1, out);
        return;
    case FN_SPACE: {
        bas_fn_args(vm, pc, a, 1, 1, &n);
        int64_t k = iarg(vm, &a[0], 0, 255);
        memset(buf, ' ', (size_t)k);
        sres(vm, out, buf, (int)k);
        return;
    }
    case FN_STRING: {
        bas_fn_args(vm, pc, a, 2, 2, &n);
        int64_t k = iarg(vm, &a[0], 0, 255);
        int c;
        if (a[1].t == T_STR) {
            if (a[1].n == 0)
                bas_raise(vm, "Argument value: empty string");
            c = a[1].s[0];
        } else {
            int64_t v = bas_toint(vm, &a[1]);
            if (v < 0 || v > 255)
                bas_raisef(vm, "Argument value: %lld", (long long)v);
            c = (int)v;
        }
        memset(buf, c, (size_t)k);
        sres(vm, out, buf, (int)k);
        return;
    }
    case FN_FORMAT: {
        bas_fn_args(vm, pc, a, 1, 2, &n);
        double x = bas_tonum(vm, &a[0]);
        const uint8_t *f = (const uint8_t *)"%g";
        int fl = 2;
        if (n > 1) {
            f = sarg(vm, &a[1])->s;
            fl = a[1].n;
        }
        int k = bas_fmt_format(vm, x, f, fl, buf);
        sres(vm, out, buf, k);
        return;
    }
    case FN_TAB:
        bas_fn_args(vm, pc, a, 1, 1, &n);
        fn_tab(vm, a, out);
        return;
    default:
        bas_raise(vm, "Syntax error");
    }
}
