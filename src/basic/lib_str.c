/* lib_str.c - string and conversion functions of the firmware's library that
 * the core's built-in table lacks: TRIM$, FIELD$, BASE$, SCHANGE$,
 * BIN2STR$, STR2BIN, BIT / BYTE / FLAG / FLAGS (function, command and
 * MM.FLAGS). Registered through the extension table; results are at most
 * 255 bytes. */
#include "lib.h"

#include <float.h>
#include <math.h>
#include <string.h>


/* double to float without the undefined behaviour of an out-of-range
 * conversion: beyond FLT_MAX it saturates to an infinity, as the
 * firmware's FPU does */
static float to_float(double d)
{
    if (d > FLT_MAX)
        return INFINITY;
    if (d < -FLT_MAX)
        return -INFINITY;
    return (float)d;
}

/* ---- TRIM$(s$ [, chars$ [, L|R|B]]) ------------------------------------ */

/* The firmware trims the LEFT side when no side is given, and reads its
 * strings as C strings (a CHR$(0) ends them). */
static bas_value fn_trim(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_check(a, 1, 3);
    size_t sl, ml = 1;
    const char *s = bas_arg_str(a, 0, &sl);
    const char *mask = " ";
    if (n >= 2 && bas_arg_present(a, 1))
        mask = bas_arg_str(a, 1, &ml);
    char where = 'L';
    if (n == 3) {
        if (bas_arg_is(a, 2, "L"))
            where = 'L';
        else if (bas_arg_is(a, 2, "R"))
            where = 'R';
        else if (bas_arg_is(a, 2, "B"))
            where = 'B';
        else {
            size_t wl;
            const char *w = bas_arg_str(a, 2, &wl);
            where = wl ? w[0] : 0;
            if (where != 'L' && where != 'R' && where != 'B')
                bas_lib_syntax(vm);
        }
    }
    const char *z = memchr(s, 0, sl);
    if (z)
        sl = (size_t)(z - s);
    z = memchr(mask, 0, ml);
    if (z)
        ml = (size_t)(z - mask);
    size_t b = 0, e = sl;
    if (where != 'R')
        while (b < e && memchr(mask, s[b], ml))
            b++;
    if (where != 'L')
        while (e > b && memchr(mask, s[e - 1], ml))
            e--;
    return bas_string(s + b, e - b);
}

/* ---- FIELD$(s$, n, delims$ [, quotes$]) -------------------------------- */

/* Index of the first delimiter at or after i (n if none), stepping over
 * text between a pair of the same quote byte. */
static size_t scan_delim(const char *s, size_t n, size_t i, const char *d,
                         size_t dl, const char *q, size_t ql)
{
    for (; i < n && !memchr(d, s[i], dl); i++) {
        if (ql && memchr(q, s[i], ql)) {
            char c = s[i++];
            while (i < n && s[i] != c)
                i++;
        }
    }
    return i;
}

static bas_value fn_field(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    (void)vm;
    int n = bas_arg_check(a, 2, 4);
    size_t sl, dl = 1, ql = 0;
    const char *s = bas_arg_str(a, 0, &sl);
    int64_t f = bas_arg_int(a, 1, 1, MAXSTR);
    const char *d = ",", *q = "";
    if (n > 2 && bas_arg_present(a, 2))
        d = bas_arg_str(a, 2, &dl);
    if (n > 3)
        q = bas_arg_str(a, 3, &ql);
    size_t i = 0;
    while (--f > 0) {
        i = scan_delim(s, sl, i, d, dl, q, ql);
        if (i >= sl)
            return bas_string("", 0);
        i++;
    }
    while (i < sl && s[i] == ' ')
        i++;
    size_t e = scan_delim(s, sl, i, d, dl, q, ql);
    while (e > i && s[e - 1] == ' ')
        e--;
    /* [compat] the manual's example returns a quoted field without its
     * quotes ("boo, zoo"); the firmware's code keeps them. We follow the
     * manual. */
    if (ql && e - i >= 2 && memchr(q, s[i], ql) && s[e - 1] == s[i]) {
        i++;
        e--;
    }
    return bas_string(s + i, e - i);
}

/* ---- BASE$(base, n [, chars]) ------------------------------------------ */

static bas_value radix(bas_vm *vm, uint64_t u, int base, int64_t width)
{
    char buf[80], out[MAXSTR + 1];
    int k = 0;
    do {
        buf[k++] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ"[u % (unsigned)base];
        u /= (unsigned)base;
    } while (u);
    if (width > MAXSTR)
        bas_raise(vm, "String too long");
    int pad = width > k ? (int)width - k : 0;
    memset(out, '0', (size_t)pad);
    for (int i = 0; i < k; i++)
        out[pad + i] = buf[k - 1 - i];
    return bas_lib_string(vm, out, (size_t)(pad + k));
}

static bas_value fn_base(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_check(a, 2, 3);
    int base = (int)bas_arg_int(a, 0, 2, 36);
    uint64_t u = (uint64_t)bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    int64_t w = n > 2 ? bas_arg_int(a, 2, 0, MAXSTR) : 1;
    return radix(vm, u, base, w);
}

/* ---- SCHANGE$(U|L|E|R, s$ [, n]): the firmware's internal form of UCASE$,
 * LCASE$, LEFT$ and RIGHT$ (its tokeniser writes those as SCHANGE$). ---- */

static bas_value fn_schange(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    size_t wl, sl;
    const char *w = bas_arg_text(a, 0, &wl);
    char c = wl ? (char)(w[0] & ~0x20) : 0;
    if (c == 'E' || c == 'R') {
        if (n != 3)
            bas_raise(vm, "Argument count");
        const char *s = bas_arg_str(a, 1, &sl);
        size_t k = (size_t)bas_arg_int(a, 2, 0, MAXSTR);
        if (k > sl)
            k = sl;
        return bas_string(c == 'E' ? s : s + sl - k, k);
    }
    if (n != 2)
        bas_raise(vm, "Argument count");
    const char *s = bas_arg_str(a, 1, &sl);
    char out[MAXSTR + 1];
    for (size_t i = 0; i < sl; i++) {
        unsigned char ch = (unsigned char)s[i];
        if (c == 'U' && ch >= 'a' && ch <= 'z')
            ch -= 32;
        else if (c != 'U' && ch >= 'A' && ch <= 'Z')
            ch += 32;
        out[i] = (char)ch;
    }
    return bas_lib_string(vm, out, sl);
}

/* ---- BIN2STR$ / STR2BIN ------------------------------------------------ */

typedef struct bintype {
    const char *name;
    int bytes;
    int is_float;
    int is_signed;
} bintype;

static const bintype bintypes[] = {
    {"DOUBLE", 8, 1, 1}, {"SINGLE", 4, 1, 1}, {"INT64", 8, 0, 1},
    {"INT32", 4, 0, 1},  {"INT16", 2, 0, 1},  {"INT8", 1, 0, 1},
    {"UINT64", 8, 0, 0}, {"UINT32", 4, 0, 0}, {"UINT16", 2, 0, 0},
    {"UINT8", 1, 0, 0},
};

static const bintype *bin_type(bas_vm *vm, bas_args *a)
{
    for (size_t i = 0; i < sizeof bintypes / sizeof bintypes[0]; i++)
        if (bas_arg_is(a, 0, bintypes[i].name))
            return &bintypes[i];
    bas_lib_syntax(vm);
}

static int bin_big(bas_vm *vm, bas_args *a, int n)
{
    if (n == 3 && !bas_arg_is(a, 2, "BIG"))
        bas_lib_syntax(vm);
    return n == 3;
}

static bas_value fn_bin2str(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n != 2 && n != 3)
        bas_lib_syntax(vm);
    int big = bin_big(vm, a, n);
    const bintype *t = bin_type(vm, a);
    uint64_t bits;
    if (t->is_float) {
        double f = bas_arg_float(a, 1);
        if (t->bytes == 8) {
            memcpy(&bits, &f, 8);
        } else {
            float g = to_float(f);
            uint32_t b32;
            memcpy(&b32, &g, 4);
            bits = b32;
        }
    } else {
        int64_t v = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
        int sh = t->bytes * 8;
        if (sh < 64) {
            int64_t lo = t->is_signed ? -((int64_t)1 << (sh - 1)) : 0;
            int64_t hi = t->is_signed ? ((int64_t)1 << (sh - 1)) - 1
                                      : (int64_t)(((uint64_t)1 << sh) - 1);
            if (v < lo || v > hi)
                bas_raise(vm, "Overflow");
        }
        bits = (uint64_t)v;
    }
    char out[8];
    for (int i = 0; i < t->bytes; i++) {
        char b = (char)(bits >> (8 * i));
        out[big ? t->bytes - 1 - i : i] = b;
    }
    return bas_lib_string(vm, out, (size_t)t->bytes);
}

static bas_value fn_str2bin(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n != 2 && n != 3)
        bas_lib_syntax(vm);
    int big = bin_big(vm, a, n);
    size_t sl;
    const char *s = bas_arg_str(a, 1, &sl);
    const bintype *t = bin_type(vm, a);
    if (sl != (size_t)t->bytes)
        bas_raise(vm, "String length");
    uint64_t bits = 0;
    for (int i = 0; i < t->bytes; i++) {
        unsigned char b = (unsigned char)s[big ? t->bytes - 1 - i : i];
        bits |= (uint64_t)b << (8 * i);
    }
    if (t->is_float) {
        if (t->bytes == 8) {
            double f;
            memcpy(&f, &bits, 8);
            return bas_float(f);
        }
        uint32_t b32 = (uint32_t)bits;
        float g;
        memcpy(&g, &b32, 4);
        return bas_float(g);
    }
    int sh = t->bytes * 8;
    if (sh < 64 && t->is_signed && (bits >> (sh - 1)) & 1)
        bits |= ~(uint64_t)0 << sh;
    return bas_int((int64_t)bits);
}

/* ---- BIT, BYTE, FLAG, FLAGS -------------------------------------------- */

/* The variable named by the tokens [pc, end) of an argument (a scalar or an
 * array element), which must be of type want. */
static void arg_lvalue(bas_vm *vm, int pc, int end, int want, lval *lv)
{
    const tok *t = &vm->toks[pc];
    if (t->k != TK_NAME)
        bas_raise(vm, "Invalid variable");
    var *v = bas_lookup(vm, t, 0);
    if (!(v->type & want))
        bas_raise(vm, want == T_INT ? "Not an integer" : "Not a string");
    int p = pc;
    bas_lvalue(vm, &p, lv);
    if (p != end)
        bas_lib_syntax(vm);
}

/* Split "(var, n) = value" (the tokens of BIT / BYTE used as a command):
 * *var_pc, *var_end the variable, *n_pc the bit or byte number, *eq the
 * '=' token. */
static void split_assign(bas_vm *vm, bas_args *a, int nargs, int *parts, int *eq)
{
    int pc, end;
    bas_args_range(a, &pc, &end);
    if (pc >= end || vm->toks[pc].k != TK_LP)
        bas_lib_syntax(vm);
    int rp = bas_match_rp(vm, pc);
    int k = 0, depth = 0;
    parts[k++] = pc + 1;
    for (int q = pc + 1; q < rp; q++) {
        const tok *t = &vm->toks[q];
        if (depth == 0 && t->k == TK_COMMA) {
            if (k == nargs)
                bas_raise(vm, "Argument count");
            parts[k++] = q + 1;
            continue;
        }
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
    if (k != nargs)
        bas_raise(vm, "Argument count");
    parts[k] = rp + 1; /* one past the ')' closes the last part */
    if (rp + 1 >= end || !(vm->toks[rp + 1].k == TK_OP && vm->toks[rp + 1].x == OP_EQ) ||
        rp + 2 >= end)
        bas_lib_syntax(vm);
    *eq = rp + 1;
}

static int64_t eval_range(bas_vm *vm, int pc, int end, int64_t lo, int64_t hi)
{
    int p = pc;
    val v;
    bas_eval(vm, &p, &v);
    if (p != end)
        bas_raise(vm, "Expression syntax");
    int64_t x = bas_toint(vm, &v);
    if (x < lo || x > hi)
        bas_range(vm, x, lo, hi);
    return x;
}

static bas_value fn_bit(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    bas_arg_check(a, 2, 2);
    bas_value v = bas_arg_value(a, 0);
    if (v.type != BAS_INTEGER)
        bas_raise(vm, "Not an integer");
    int64_t b = bas_arg_int(a, 1, 0, 63);
    return bas_int((int64_t)(((uint64_t)v.i >> b) & 1));
}

static void cmd_bit(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int parts[3], eq, end, pc;
    split_assign(vm, a, 2, parts, &eq);
    bas_args_range(a, &pc, &end);
    lval lv;
    arg_lvalue(vm, parts[0], parts[1] - 1, T_INT, &lv);
    int64_t b = eval_range(vm, parts[1], parts[2] - 1, 0, 63);
    int64_t on = eval_range(vm, eq + 1, end, 0, 1);
    uint64_t *p = lv.p;
    if (on)
        *p |= (uint64_t)1 << b;
    else
        *p &= ~((uint64_t)1 << b);
}

static bas_value fn_byte(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    bas_arg_check(a, 2, 2);
    bas_value v = bas_arg_value(a, 0);
    if (v.type != BAS_STRING)
        bas_raise(vm, "Not a string");
    /* [compat] the firmware allows byte numbers up to the variable's
     * capacity and returns whatever is stored past the end; here the
     * bytes past the length read as 0 */
    int64_t k = bas_arg_int(a, 1, 1, MAXSTR);
    return bas_int(k <= (int64_t)v.len ? (unsigned char)v.s[k - 1] : 0);
}

static void cmd_byte(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int parts[3], eq, end, pc;
    split_assign(vm, a, 2, parts, &eq);
    bas_args_range(a, &pc, &end);
    lval lv;
    arg_lvalue(vm, parts[0], parts[1] - 1, T_STR, &lv);
    uint8_t *s = lv.p;
    int64_t k = eval_range(vm, parts[1], parts[2] - 1, 1, s[0]);
    int64_t b = eval_range(vm, eq + 1, end, 0, 255);
    s[k] = (uint8_t)b;
}

static bas_value fn_flag(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    bas_arg_check(a, 1, 1);
    int64_t b = bas_arg_int(a, 0, 0, 63);
    return bas_int((int64_t)((vm->lib_flags >> b) & 1));
}

static void cmd_flag(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int parts[2], eq, end, pc;
    split_assign(vm, a, 1, parts, &eq);
    bas_args_range(a, &pc, &end);
    int64_t b = eval_range(vm, parts[0], parts[1] - 1, 0, 63);
    int64_t on = eval_range(vm, eq + 1, end, 0, 1);
    if (on)
        vm->lib_flags |= (uint64_t)1 << b;
    else
        vm->lib_flags &= ~((uint64_t)1 << b);
}

static void cmd_flags(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int pc, end;
    bas_args_range(a, &pc, &end);
    if (pc >= end || !(vm->toks[pc].k == TK_OP && vm->toks[pc].x == OP_EQ))
        bas_lib_syntax(vm);
    int p = pc + 1;
    val v;
    bas_eval(vm, &p, &v);
    if (p != end)
        bas_raise(vm, "Expression syntax");
    vm->lib_flags = (uint64_t)bas_toint(vm, &v);
}

static bas_value fn_flags(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    (void)a;
    return bas_int((int64_t)vm->lib_flags);
}

int bas_lib_str_register(bas_vm *vm)
{
    const unsigned B = BAS_FN_BRACKETS;
    return bas_add_function(vm, "TRIM$", fn_trim, NULL, B) |
           bas_add_function(vm, "FIELD$", fn_field, NULL, B) |
           bas_add_function(vm, "BASE$", fn_base, NULL, B) |
           bas_add_function(vm, "SCHANGE$", fn_schange, NULL, B) |
           bas_add_function(vm, "BIN2STR$", fn_bin2str, NULL, B) |
           bas_add_function(vm, "STR2BIN", fn_str2bin, NULL, B) |
           bas_add_function(vm, "BIT", fn_bit, NULL, B) |
           bas_add_command(vm, "BIT", cmd_bit, NULL) |
           bas_add_function(vm, "BYTE", fn_byte, NULL, B) |
           bas_add_command(vm, "BYTE", cmd_byte, NULL) |
           bas_add_function(vm, "FLAG", fn_flag, NULL, B) |
           bas_add_command(vm, "FLAG", cmd_flag, NULL) |
           bas_add_command(vm, "FLAGS", cmd_flags, NULL) |
           bas_add_function(vm, "MM.FLAGS", fn_flags, NULL, BAS_FN_BARE);
}
