/* lib_long.c - long strings: an integer array whose element 0 holds the
 * length and whose later elements hold the bytes, 8 to an element (the
 * firmware's layout, so programs that PEEK or copy them agree). The
 * LONGSTRING command, LMID( ) = ..., and LLEN, LGETBYTE, LGETSTR$, LINSTR,
 * LCOMPARE, LINPUT (bytes of a file). Every access is checked against the array, also when a
 * program has stored a nonsense length in element 0. */
#include "lib_marr.h"

#include <stdlib.h>
#include <string.h>

typedef struct lstr {
    bas_array arr;
    unsigned char *bytes; /* the data: &ints[1] */
    int64_t cap;          /* bytes the array can hold */
    int64_t len;          /* current length, 0 <= len <= cap */
} lstr;

static void lget(bas_vm *vm, bas_args *a, int i, int argno, lstr *l)
{
    bas_marr(vm, a, i, argno, MA_INT, 1, &l->arr);
    l->bytes = (unsigned char *)(l->arr.ints + 1);
    l->cap = ((int64_t)l->arr.count - 1) * 8;
    l->len = l->arr.ints[0];
    /* [compat] the firmware trusts element 0; a length outside the array
     * would make it read or write past the array's end */
    if (l->len < 0 || l->len > l->cap)
        bas_raisef(vm, "Long string length %lld is invalid", (long long)l->len);
}

static void set_len(lstr *l, int64_t n)
{
    l->len = n;
    l->arr.ints[0] = n;
}

static void argc_is(bas_vm *vm, bas_args *a, int n)
{
    if (bas_arg_count(a) != n)
        bas_raise(vm, "Argument count");
}

static void too_small(bas_vm *vm)
{
    bas_raise(vm, "Destination array too small");
}

static void case_change(bas_vm *vm, bas_args *a, int upper)
{
    argc_is(vm, a, 1);
    lstr d;
    lget(vm, a, 0, 1, &d);
    for (int64_t k = 0; k < d.len; k++) {
        unsigned char c = d.bytes[k];
        if (upper && c >= 'a' && c <= 'z')
            d.bytes[k] = (unsigned char)(c - 32);
        else if (!upper && c >= 'A' && c <= 'Z')
            d.bytes[k] = (unsigned char)(c + 32);
    }
}

/* LEFT / RIGHT / MID: dest() = part of src(). */
static void part(bas_vm *vm, bas_args *a, int which)
{
    int n = bas_arg_count(a);
    if (which == 2 ? (n != 3 && n != 4) : n != 3)
        bas_raise(vm, "Argument count");
    lstr d, s;
    lget(vm, a, 0, 1, &d);
    lget(vm, a, 1, 2, &s);
    int64_t start = 1, nbr;
    if (which == 2) {
        start = bas_arg_int(a, 2, 1, s.len);
        nbr = n == 4 ? bas_arg_int(a, 3, 0, INT64_MAX / 2) : s.len;
        if (nbr + start > s.len)
            nbr = s.len - start + 1;
    } else {
        nbr = bas_arg_int(a, 2, 0, INT64_MAX / 2);
        if (nbr > s.len)
            nbr = s.len;
        start = which == 1 ? s.len - nbr + 1 : 1;
    }
    if (nbr > d.cap)
        too_small(vm);
    memmove(d.bytes, s.bytes + start - 1, (size_t)nbr);
    set_len(&d, nbr);
}

static void b64(bas_vm *vm, bas_args *a)
{
    static const char t[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    int enc = bas_arg_word(a, "ENCODE");
    if (!enc && !bas_arg_word(a, "DECODE"))
        bas_lib_syntax(vm);
    argc_is(vm, a, 2);
    lstr s, d;
    lget(vm, a, 0, 1, &s);
    lget(vm, a, 1, 2, &d);
    int64_t need = enc ? (s.len + 2) / 3 * 4 : s.len / 4 * 3 + 3;
    if (need > d.cap)
        too_small(vm);
    unsigned char *tmp = bas_xmalloc(vm, (size_t)need + 1);
    int64_t o = 0;
    if (enc) {
        for (int64_t i = 0; i < s.len; i += 3) {
            uint32_t v = (uint32_t)s.bytes[i] << 16 |
                         (i + 1 < s.len ? (uint32_t)s.bytes[i + 1] << 8 : 0) |
                         (i + 2 < s.len ? s.bytes[i + 2] : 0);
            tmp[o++] = (unsigned char)t[v >> 18];
            tmp[o++] = (unsigned char)t[(v >> 12) & 63];
            tmp[o++] = (unsigned char)(i + 1 < s.len ? t[(v >> 6) & 63] : '=');
            tmp[o++] = (unsigned char)(i + 2 < s.len ? t[v & 63] : '=');
        }
    } else {
        uint32_t v = 0;
        int bits = 0;
        for (int64_t i = 0; i < s.len && s.bytes[i] != '='; i++) {
            const char *p = memchr(t, s.bytes[i], 64);
            if (!p)
                continue; /* line breaks and other bytes are skipped */
            v = v << 6 | (uint32_t)(p - t);
            bits += 6;
            if (bits >= 8) {
                bits -= 8;
                tmp[o++] = (unsigned char)(v >> bits);
            }
        }
    }
    memcpy(d.bytes, tmp, (size_t)o);
    free(tmp);
    set_len(&d, o);
}

/* LONGSTRING AES128 ENCRYPT|DECRYPT CBC|ECB|CTR key, in%(), out%() [, iv] */
static void aes(bas_vm *vm, bas_args *a)
{
    int encrypt;
    int mode = bas_aes_mode(vm, a, &encrypt);
    if (mode < 0)
        bas_lib_syntax(vm);
    int ivmode = mode != AES_ECB;
    int n = bas_arg_count(a);
    if (n < 3 || n > (ivmode && encrypt ? 4 : 3))
        bas_lib_syntax(vm);
    uint8_t key[16], iv[16];
    bas_aes_block16(vm, a, 0, key, "Key");
    if (ivmode && encrypt && n == 4)
        bas_aes_block16(vm, a, 3, iv, "Initialisation vector");
    lstr s, d;
    lget(vm, a, 1, 2, &s);
    if (s.len % 16)
        bas_raise(vm, "input must be multiple of 16 elements long");
    if (ivmode && !encrypt && s.len < 16)
        bas_raise(vm, "input must be multiple of 16 elements long");
    lget(vm, a, 2, 3, &d);
    int64_t res = s.len + (ivmode ? (encrypt ? 16 : -16) : 0);
    if (d.cap < res)
        bas_raise(vm, "Output array too small");
    if (ivmode && encrypt && n == 3)
        bas_aes_random_iv(vm, iv);
    /* in and out may be the same array: work on a copy */
    uint8_t *buf = bas_alloc(vm, (size_t)s.len + 16);
    memcpy(buf + 16, s.bytes, (size_t)s.len);
    uint8_t *data = buf + 16;
    size_t dn = (size_t)s.len;
    if (ivmode && !encrypt) {
        memcpy(iv, data, 16);
        data += 16;
        dn -= 16;
    }
    bas_aes_crypt(vm, mode, encrypt, key, ivmode ? iv : NULL, data, dn);
    if (ivmode && encrypt) {
        memcpy(buf, iv, 16);
        data = buf;
    }
    memmove(d.bytes, data, (size_t)res);
    set_len(&d, res);
}

static void cmd_longstring(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    lstr d, s;
    if (bas_arg_word(a, "SETBYTE")) {
        argc_is(vm, a, 3);
        lget(vm, a, 0, 1, &d);
        int64_t p = bas_arg_int(a, 1, vm->opt_base, d.cap - 1 - vm->opt_base);
        d.bytes[p - vm->opt_base] = (unsigned char)bas_arg_int(a, 2, 0, 255);
    } else if (bas_arg_word(a, "APPEND")) {
        argc_is(vm, a, 2);
        lget(vm, a, 0, 1, &d);
        size_t n;
        const char *str = bas_arg_str(a, 1, &n);
        if (d.len + (int64_t)n > d.cap)
            bas_raise(vm, "Integer array too small");
        memcpy(d.bytes + d.len, str, n);
        set_len(&d, d.len + (int64_t)n);
    } else if (bas_arg_word(a, "TRIM")) {
        argc_is(vm, a, 2);
        lget(vm, a, 0, 1, &d);
        int64_t t = bas_arg_int(a, 1, 1, d.len);
        memmove(d.bytes, d.bytes + t, (size_t)(d.len - t));
        set_len(&d, d.len - t);
    } else if (bas_arg_word(a, "REPLACE")) {
        argc_is(vm, a, 3);
        lget(vm, a, 0, 1, &d);
        size_t n;
        const char *str = bas_arg_str(a, 1, &n);
        int64_t p = bas_arg_int(a, 2, 1, d.len - (int64_t)n + 1);
        memcpy(d.bytes + p - 1, str, n);
    } else if (bas_arg_word(a, "LOAD")) {
        argc_is(vm, a, 3);
        int64_t nbr = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
        lget(vm, a, 0, 1, &d);
        size_t n;
        const char *str = bas_arg_str(a, 2, &n);
        if (nbr > (int64_t)n)
            nbr = (int64_t)n;
        if (nbr < 0)
            nbr = 0;
        if (nbr > d.cap)
            bas_raise(vm, "Integer array too small");
        memcpy(d.bytes, str, (size_t)nbr);
        set_len(&d, nbr);
    } else if (bas_arg_word(a, "LEFT")) {
        part(vm, a, 0);
    } else if (bas_arg_word(a, "RIGHT")) {
        part(vm, a, 1);
    } else if (bas_arg_word(a, "MID")) {
        part(vm, a, 2);
    } else if (bas_arg_word(a, "CLEAR")) {
        argc_is(vm, a, 1);
        lget(vm, a, 0, 1, &d);
        set_len(&d, 0);
    } else if (bas_arg_word(a, "RESIZE")) {
        argc_is(vm, a, 2);
        bas_array r;
        bas_marr(vm, a, 0, 1, MA_INT, 1, &r);
        r.ints[0] = bas_arg_int(a, 1, 0, ((int64_t)r.count - 1) * 8);
    } else if (bas_arg_word(a, "UCASE")) {
        case_change(vm, a, 1);
    } else if (bas_arg_word(a, "LCASE")) {
        case_change(vm, a, 0);
    } else if (bas_arg_word(a, "PRINT")) {
        /* PRINT [#n,] src() [;] */
        int pc, end;
        bas_args_range(a, &pc, &end);
        int semi = end > pc && vm->toks[end - 1].k == TK_SEMI;
        bas_args *pa = semi ? bas_args_sub(a, pc, end - 1) : a;
        int n = bas_arg_count(pa), li = 0, ch = 0;
        if (n == 2) {
            /* the number's checks are the channel's, made at the first
             * byte written as the firmware's MMfputc does */
            int64_t fn = bas_arg_int(pa, 0, INT64_MIN, INT64_MAX);
            ch = fn < 0 || fn > BAS_MAX_CHANNEL ? -1 : (int)fn;
            li = 1;
        } else if (n != 1) {
            bas_lib_syntax(vm);
        }
        lget(vm, pa, li, li + 1, &s);
        if (ch == 0) {
            bas_output(vm, (const char *)s.bytes, (size_t)s.len);
            if (!semi)
                bas_output(vm, "\n", 1);
        } else {
            /* a file gets the firmware's CR LF line end */
            if (s.len)
                bas_channel_write(vm, ch, (const char *)s.bytes, (size_t)s.len);
            if (!semi)
                bas_channel_write(vm, ch, "\r\n", 2);
        }
    } else if (bas_arg_word(a, "COPY")) {
        argc_is(vm, a, 2);
        lget(vm, a, 0, 1, &d);
        lget(vm, a, 1, 2, &s);
        if (s.len > d.cap)
            too_small(vm);
        memmove(d.bytes, s.bytes, (size_t)s.len);
        set_len(&d, s.len);
    } else if (bas_arg_word(a, "CONCAT")) {
        argc_is(vm, a, 2);
        lget(vm, a, 0, 1, &d);
        lget(vm, a, 1, 2, &s);
        int64_t sl = s.len;
        if (d.len + sl > d.cap)
            too_small(vm);
        memmove(d.bytes + d.len, s.bytes, (size_t)sl);
        set_len(&d, d.len + sl);
    } else if (bas_arg_word(a, "BASE64")) {
        b64(vm, a);
    } else if (bas_arg_word(a, "AES128")) {
        aes(vm, a);
    } else {
        bas_raise(vm, "Invalid option");
    }
}

/* LMID(ls(), start [, n]) = s$: replace n bytes (default LEN(s$)) at start
 * with s$, growing or shrinking the long string. */
static void cmd_lmid(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int pc, end;
    bas_args_range(a, &pc, &end);
    if (pc >= end || vm->toks[pc].k != TK_LP)
        bas_lib_syntax(vm);
    int rp = bas_match_rp(vm, pc);
    if (rp + 1 >= end || !(vm->toks[rp + 1].k == TK_OP && vm->toks[rp + 1].x == OP_EQ))
        bas_lib_syntax(vm);
    /* the bracket's contents are ordinary arguments */
    bas_args *in = bas_args_sub(a, pc + 1, rp);
    int n = bas_arg_count(in);
    if (n != 2 && n != 3)
        bas_raise(vm, "Argument count");
    lstr d;
    lget(vm, in, 0, 1, &d);
    int64_t start = bas_arg_int(in, 1, 1, d.len);
    int64_t num = n == 3 ? bas_arg_int(in, 2, 0, d.len) : -1;
    if (start + (num < 0 ? 0 : num - 1) - 1 > d.len)
        bas_raise(vm, "Selection exceeds length of string");
    int p = rp + 2;
    val v;
    bas_eval_str(vm, &p, &v);
    if (p != end)
        bas_raise(vm, "Expression syntax");
    start--;
    if (num < 0)
        num = v.n;
    if (start + num > d.len)
        num = d.len - start;
    int64_t change = v.n - num;
    if (d.len + change > d.cap)
        bas_raise(vm, "String too long");
    memmove(d.bytes + start + v.n, d.bytes + start + num, (size_t)(d.len - start - num));
    memcpy(d.bytes + start, v.s, (size_t)v.n);
    set_len(&d, d.len + change);
}

static bas_value fn_llen(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    argc_is(vm, a, 1);
    lstr s;
    lget(vm, a, 0, 1, &s);
    return bas_int(s.len);
}

static bas_value fn_lgetbyte(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    argc_is(vm, a, 2);
    lstr s;
    lget(vm, a, 0, 1, &s);
    int64_t p = bas_arg_int(a, 1, vm->opt_base, s.cap - vm->opt_base);
    if (p - vm->opt_base >= s.cap)
        bas_range(vm, p, vm->opt_base, s.cap - 1 + vm->opt_base);
    return bas_int(s.bytes[p - vm->opt_base]);
}

static bas_value fn_lgetstr(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    argc_is(vm, a, 3);
    lstr s;
    lget(vm, a, 0, 1, &s);
    int64_t start = bas_arg_int(a, 1, 1, s.cap);
    int64_t nbr = bas_arg_int(a, 2, INT64_MIN, INT64_MAX);
    if (nbr < 1 || nbr > MAXSTR)
        bas_raise(vm, "Number out of bounds");
    if (start + nbr > s.len)
        nbr = s.len - start + 1;
    if (nbr < 0)
        nbr = 0;
    return bas_lib_string(vm, s.bytes + start - 1, (size_t)nbr);
}

static bas_value fn_linstr(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n < 2 || n > 4)
        bas_raise(vm, "Argument count");
    int64_t start = n >= 3 && bas_arg_present(a, 2) ? bas_arg_int(a, 2, INT64_MIN, INT64_MAX) - 1 : 0;
    lstr s;
    lget(vm, a, 0, 1, &s);
    size_t fl;
    const char *f = bas_arg_str(a, 1, &fl);
    if (n == 4) {
        /* the 4th argument: the regular expression's match length */
        int64_t len = 0, at = -1;
        if (start < 0)
            start = 0;
        if (start <= s.len)
            at = bas_regex_find(vm, s.bytes + start, (size_t)(s.len - start),
                                (const uint8_t *)f, fl, &len);
        int p, e;
        bas_arg_span(a, 3, &p, &e);
        bas_regex_size(vm, p, e, len);
        return bas_int(at < 0 ? 0 : at + 1 + start);
    }
    if (start > s.len || start < 0 || fl == 0 || s.len == 0 || (int64_t)fl > s.len - start)
        return bas_int(0);
    for (int64_t i = start; i + (int64_t)fl <= s.len; i++)
        if (memcmp(s.bytes + i, f, fl) == 0)
            return bas_int(i + 1);
    return bas_int(0);
}

static bas_value fn_lcompare(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    argc_is(vm, a, 2);
    lstr x, y;
    lget(vm, a, 0, 1, &x);
    lget(vm, a, 1, 2, &y);
    int64_t n = x.len < y.len ? x.len : y.len;
    for (int64_t i = 0; i < n; i++)
        if (x.bytes[i] != y.bytes[i])
            return bas_int(x.bytes[i] < y.bytes[i] ? -1 : 1);
    return bas_int(x.len == y.len ? 0 : x.len < y.len ? -1 : 1);
}

/* LINPUT(a%(), [#]fnbr, nbr): up to nbr bytes of open file fnbr into the
 * long string a%() (its old contents replaced); returns how many there
 * were (fewer at the end of the file). The firmware's checks in its order:
 * the array, nbr within what it holds, then the file number. */
static bas_value fn_linput(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_count(a) != 3)
        bas_lib_syntax(vm);
    bas_array arr;
    bas_marr(vm, a, 0, 1, MA_INT, 1, &arr);
    const int64_t cap = ((int64_t)arr.count - 1) * 8;
    int64_t n = bas_arg_int(a, 2, vm->opt_base, cap - vm->opt_base);
    int64_t fn = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    if (fn == 0)
        bas_lib_syntax(vm);
    if (fn < 1 || fn > BAS_MAX_CHANNEL)
        bas_raise(vm, "File number");
    unsigned char *bytes = (unsigned char *)(arr.ints + 1);
    int64_t got = 0;
    while (got < n) {
        int c = bas_channel_getc(vm, (int)fn);
        if (c == BAS_IN_EOF)
            break;
        bytes[got++] = (unsigned char)c;
    }
    arr.ints[0] = got;
    return bas_int(got);
}

int bas_lib_long_register(bas_vm *vm)
{
    const unsigned B = BAS_FN_BRACKETS;
    return bas_add_command(vm, "LONGSTRING", cmd_longstring, NULL) |
           bas_add_command(vm, "LMID", cmd_lmid, NULL) |
           bas_add_function(vm, "LLEN", fn_llen, NULL, B) |
           bas_add_function(vm, "LGETBYTE", fn_lgetbyte, NULL, B) |
           bas_add_function(vm, "LGETSTR$", fn_lgetstr, NULL, B) |
           bas_add_function(vm, "LINSTR", fn_linstr, NULL, B) |
           bas_add_function(vm, "LCOMPARE", fn_lcompare, NULL, B) |
           bas_add_function(vm, "LINPUT", fn_linput, NULL, B);
}
