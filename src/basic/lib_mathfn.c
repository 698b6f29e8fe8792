/* lib_mathfn.c - the MATH() function: statistics over arrays (SUM, MEAN,
 * MEDIAN, SD, MAX, MIN, CORREL, CHI), vectors (MAGNITUDE, DOTPRODUCT,
 * M_DETERMINANT, CROSSING), CRC8/12/16/32, hyperbolic functions, LOG10,
 * ATAN3, RAND, BASE64 and the complex numbers C_... (a complex is two
 * 32-bit floats packed in one integer, real part in the low half, as the
 * firmware packs them). */
#include "lib_marr.h"

#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG_PER_RAD 57.2957795130823229
#define PI_ 3.14159265358979323846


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

static double optangle(bas_vm *vm)
{
    return vm->opt_degrees ? DEG_PER_RAD : 1.0;
}

static void argc_is(bas_vm *vm, bas_args *a, int n)
{
    if (bas_arg_count(a) != n)
        bas_raise(vm, "Argument count");
}

static int cmp_double(const void *x, const void *y)
{
    double p = *(const double *)x, q = *(const double *)y;
    return p < q ? -1 : p > q;
}

/* MAX / MIN of a numeric array, optionally storing the (OPTION BASE based)
 * index of the first extreme in an integer variable. */
static bas_value max_min(bas_vm *vm, bas_args *a, int is_max)
{
    int n = bas_arg_count(a);
    if (n != 1 && n != 2)
        bas_raise(vm, "Argument count");
    bas_array arr;
    size_t c = bas_marr(vm, a, 0, 1, MA_NUM, 0, &arr);
    int64_t *idx = NULL;
    if (n == 2) {
        if (arr.ndim != 1)
            bas_raise(vm, "Argument 1 must be a 1D numerical array");
        int pc, end, q, depth = 0;
        bas_args_range(a, &pc, &end);
        for (q = pc; q < end; q++) {
            const tok *t = &vm->toks[q];
            if (depth == 0 && t->k == TK_COMMA)
                break;
            depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
        }
        lval lv;
        int p = q + 1;
        bas_lvalue(vm, &p, &lv);
        if (p != end)
            bas_lib_syntax(vm);
        if (lv.type != T_INT)
            bas_raise(vm, "Invalid variable");
        idx = lv.p;
    }
    /* the firmware starts from -+3.0e38, so an array of larger magnitudes
     * only reports that start value */
    double best = is_max ? -3.0e38 : 3.0e38;
    for (size_t k = 0; k < c; k++) {
        double v = marr_get(&arr, k);
        if (is_max ? v > best : v < best) {
            best = v;
            if (idx)
                *idx = (int64_t)k + vm->opt_base;
        }
    }
    return bas_float(best);
}

static bas_value stat(bas_vm *vm, bas_args *a, const char *op)
{
    argc_is(vm, a, 1);
    bas_array arr;
    size_t c = bas_marr(vm, a, 0, 1, MA_NUM, 0, &arr);
    double sum = 0;
    for (size_t k = 0; k < c; k++)
        sum += marr_get(&arr, k);
    if (!strcmp(op, "SUM"))
        return bas_float(sum);
    double mean = sum / (double)c;
    if (!strcmp(op, "MEAN"))
        return bas_float(mean);
    if (!strcmp(op, "SD")) {
        double vsum = 0;
        for (size_t k = 0; k < c; k++) {
            double d = marr_get(&arr, k) - mean;
            vsum += d * d;
        }
        return bas_float(sqrt(vsum / (double)(c - 1)));
    }
    /* MEDIAN */
    double *t = bas_xmalloc(vm, c * sizeof *t);
    for (size_t k = 0; k < c; k++)
        t[k] = marr_get(&arr, k);
    qsort(t, c, sizeof *t, cmp_double);
    size_t h = (c - 1) / 2;
    double m = (c & 1) ? t[h] : (t[h] + t[h + 1]) / 2.0;
    free(t);
    return bas_float(m);
}

static bas_value correl(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 2);
    bas_array x, y;
    size_t n = bas_marr(vm, a, 0, 1, MA_NUM, 0, &x);
    if (bas_marr(vm, a, 1, 2, MA_NUM, 0, &y) != n)
        bas_raise(vm, "Array size mismatch");
    double mx = 0, my = 0, sxy = 0, sxx = 0, syy = 0;
    for (size_t k = 0; k < n; k++) {
        mx += marr_get(&x, k);
        my += marr_get(&y, k);
    }
    mx /= (double)n;
    my /= (double)n;
    for (size_t k = 0; k < n; k++) {
        double p = marr_get(&x, k) - mx, q = marr_get(&y, k) - my;
        sxx += p * p;
        syy += q * q;
        sxy += p * q;
    }
    return bas_float(sxy / sqrt(sxx * syy));
}

/* Pearson's chi-squared statistic of a 2-D contingency table. */
static bas_value chi(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 1);
    bas_array t;
    bas_marr(vm, a, 0, 1, MA_NUM, 2, &t);
    int cols = t.dim[0], rows = t.dim[1];
    double *rs = bas_xcalloc(vm, sizeof(double) * (size_t)(rows + cols));
    double *cs = rs + rows, total = 0;
    for (int r = 0; r < rows; r++)
        for (int c = 0; c < cols; c++) {
            double v = marr_get(&t, (size_t)(r * cols + c));
            total += v;
            rs[r] += v;
            cs[c] += v;
        }
    double x2 = 0;
    for (int r = 0; r < rows; r++)
        for (int c = 0; c < cols; c++) {
            double e = cs[c] * rs[r] / total, o = marr_get(&t, (size_t)(r * cols + c));
            x2 += (o - e) * (o - e) / e;
        }
    free(rs);
    return bas_float(x2);
}

/* ---- CRC ------------------------------------------------------------------ */

static uint64_t reflect(uint64_t v, int bits)
{
    uint64_t r = 0;
    for (int i = 0; i < bits; i++)
        if (v & ((uint64_t)1 << i))
            r |= (uint64_t)1 << (bits - 1 - i);
    return r;
}

/* MATH(CRCn data [, length [, poly [, start [, end [, revin [, revout]]]]]])
 * over a string or the first length elements of a numeric array (each
 * 0-255). [compat] as in the firmware, a revout argument takes the value
 * of revin, and CRC32 applies the end mask before reflecting the result
 * (the others after). */
static bas_value crc(bas_vm *vm, bas_args *a, int bits)
{
    int n = bas_arg_count(a);
    if (n < 1 || n > 7)
        bas_lib_syntax(vm);
    uint64_t mask = bits == 64 ? ~(uint64_t)0 : (((uint64_t)1 << bits) - 1);
    uint64_t poly = bits == 8 ? 0x07 : bits == 12 ? 0x80D : bits == 16 ? 0x1021 : 0x04C11DB7;
    uint64_t start = 0, endm = 0;
    int rin = 0, rout = 0;
    int64_t len = 0;
    if (n > 1 && bas_arg_present(a, 1))
        len = bas_arg_int(a, 1, 1, 65535);
    int64_t lim = bits == 8 ? 255 : bits == 12 ? 4095 : bits == 16 ? 65535 : 0xFFFFFFFFll;
    if (n > 2 && bas_arg_present(a, 2))
        poly = (uint64_t)bas_arg_int(a, 2, 0, lim);
    if (n > 3 && bas_arg_present(a, 3))
        start = (uint64_t)bas_arg_int(a, 3, 0, lim);
    if (n > 4 && bas_arg_present(a, 4))
        endm = (uint64_t)bas_arg_int(a, 4, 0, lim);
    if (n > 5 && bas_arg_present(a, 5))
        rin = (int)bas_arg_int(a, 5, 0, 1);
    if (n == 7 && bas_arg_present(a, 6))
        rout = (int)bas_arg_int(a, 5, 0, 1);
    bas_array arr;
    const unsigned char *str = NULL;
    size_t have;
    if (bas_arg_array(a, 0, &arr)) {
        if (arr.type == BAS_STRING)
            bas_raise(vm, "Argument 1 must be a numerical array");
        have = (size_t)arr.dim[0];
    } else {
        size_t sl;
        str = (const unsigned char *)bas_arg_str(a, 0, &sl);
        have = sl;
        if (len && (size_t)len > sl)
            bas_raise(vm, "String size");
    }
    if (!len)
        len = (int64_t)have;
    if ((size_t)len > have)
        bas_raise(vm, "Array size");
    uint64_t r = start, top = (uint64_t)1 << (bits - 1);
    for (int64_t i = 0; i < len; i++) {
        uint64_t b;
        if (str) {
            b = str[i];
        } else {
            double v = marr_get(&arr, (size_t)i);
            if (v > 255)
                bas_raise(vm, "Variable > 255");
            /* the firmware truncates to a byte */
            b = (uint64_t)(uint8_t)bas_f2i(vm, trunc(v));
        }
        if (rin)
            b = reflect(b, 8);
        r ^= b << (bits - 8);
        for (int k = 0; k < 8; k++)
            r = (r & top) ? ((r << 1) ^ poly) & mask : (r << 1) & mask;
    }
    if (bits == 32) {
        r ^= endm;
        if (rout)
            r = reflect(r, 32);
    } else {
        if (rout)
            r = reflect(r, bits);
        r ^= endm;
    }
    return bas_int((int64_t)(r & mask));
}

/* ---- BASE64 ------------------------------------------------------------ */

static const char b64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static bas_value base64(bas_vm *vm, bas_args *a)
{
    int enc = bas_arg_word(a, "ENCODE");
    if (!enc && !bas_arg_word(a, "DECODE"))
        bas_lib_syntax(vm);
    argc_is(vm, a, 1);
    size_t n;
    const unsigned char *s = (const unsigned char *)bas_arg_str(a, 0, &n);
    char out[2 * MAXSTR + 8];
    size_t o = 0;
    if (enc) {
        for (size_t i = 0; i < n; i += 3) {
            uint32_t v = (uint32_t)s[i] << 16 | (i + 1 < n ? (uint32_t)s[i + 1] << 8 : 0) |
                         (i + 2 < n ? s[i + 2] : 0);
            out[o++] = b64[v >> 18];
            out[o++] = b64[(v >> 12) & 63];
            out[o++] = i + 1 < n ? b64[(v >> 6) & 63] : '=';
            out[o++] = i + 2 < n ? b64[v & 63] : '=';
        }
        if (o > MAXSTR)
            bas_raise(vm, "Output exceeds string size");
    } else {
        uint32_t v = 0;
        int bits = 0;
        for (size_t i = 0; i < n && s[i] != '='; i++) {
            const char *p = memchr(b64, s[i], 64);
            if (!p)
                bas_lib_syntax(vm);
            v = v << 6 | (uint32_t)(p - b64);
            bits += 6;
            if (bits >= 8) {
                bits -= 8;
                out[o++] = (char)(v >> bits);
            }
        }
    }
    return bas_lib_string(vm, out, o);
}

/* ---- complex numbers ------------------------------------------------------ */

static float complex cget(bas_args *a, int i)
{
    int64_t v = bas_arg_int(a, i, INT64_MIN, INT64_MAX);
    float complex z;
    memcpy(&z, &v, sizeof z);
    return z;
}

/* re + im i built from its parts, not by arithmetic (inf * I is NaN) */
static float complex mkc(float re, float im)
{
    float p[2] = {re, im};
    float complex z;
    memcpy(&z, p, sizeof z);
    return z;
}

static bas_value cret(float complex z)
{
    int64_t v = 0;
    memcpy(&v, &z, sizeof z);
    return bas_int(v);
}

static bas_value complex_fn(bas_vm *vm, bas_args *a)
{
    static const char *const unary[] = {"CONJ", "ASINH", "ACOSH", "ATANH", "ACOS", "ASIN",
                                        "ATAN", "SINH", "COSH", "TANH", "SIN", "COS",
                                        "TAN", "EXP", "LOG", "SQRT", "PROJ"};
    if (bas_arg_word(a, "C_REAL")) {
        argc_is(vm, a, 1);
        return bas_float(crealf(cget(a, 0)));
    }
    if (bas_arg_word(a, "C_IMAG")) {
        argc_is(vm, a, 1);
        return bas_float(cimagf(cget(a, 0)));
    }
    if (bas_arg_word(a, "C_ABS")) {
        /* a complex number (|z| + 0i), not a float: the firmware's C_ABS
         * returns cabsf's value through its complex result path, C_MOD a
         * float */
        argc_is(vm, a, 1);
        return cret(mkc(cabsf(cget(a, 0)), 0.0f));
    }
    if (bas_arg_word(a, "C_MOD")) {
        argc_is(vm, a, 1);
        float complex z = cget(a, 0);
        double re = crealf(z), im = cimagf(z);
        return bas_float(sqrt(re * re + im * im));
    }
    if (bas_arg_word(a, "C_PHASE")) {
        argc_is(vm, a, 1);
        float complex z = cget(a, 0);
        return bas_float(atan2(cimagf(z), crealf(z)) * optangle(vm));
    }
    if (bas_arg_word(a, "C_CARG")) {
        argc_is(vm, a, 1);
        return bas_float(cargf(cget(a, 0)));
    }
    static const char *const binary[] = {"C_ADD", "C_MUL", "C_SUB", "C_DIV", "C_POW"};
    for (int i = 0; i < 5; i++)
        if (bas_arg_word(a, binary[i])) {
            argc_is(vm, a, 2);
            float complex x = cget(a, 0), y = cget(a, 1);
            float complex r = i == 0 ? x + y : i == 1 ? x * y : i == 2 ? x - y
                            : i == 3 ? x / y : cpowf(x, y);
            return cret(r);
        }
    if (bas_arg_word(a, "C_CPLX")) {
        argc_is(vm, a, 2);
        return cret(mkc(to_float(bas_arg_float(a, 0)), to_float(bas_arg_float(a, 1))));
    }
    if (bas_arg_word(a, "C_POLAR")) {
        argc_is(vm, a, 2);
        double r = bas_arg_float(a, 0), th = bas_arg_float(a, 1) / optangle(vm);
        return cret(mkc(to_float(cos(th) * r), to_float(sin(th) * r)));
    }
    char w[16];
    for (int i = 0; i < 17; i++) {
        snprintf(w, sizeof w, "C_%s", unary[i]);
        if (!bas_arg_word(a, w))
            continue;
        argc_is(vm, a, 1);
        float complex z = cget(a, 0), r;
        switch (i) {
        case 0: r = conjf(z); break;
        case 1: r = casinhf(z); break;
        case 2: r = cacoshf(z); break;
        case 3: r = catanhf(z); break;
        case 4: r = cacosf(z); break;
        case 5: r = casinf(z); break;
        case 6: r = catanf(z); break;
        case 7: r = csinhf(z); break;
        case 8: r = ccoshf(z); break;
        case 9: r = ctanhf(z); break;
        case 10: r = csinf(z); break;
        case 11: r = ccosf(z); break;
        case 12: r = ctanf(z); break;
        case 13: r = cexpf(z); break;
        case 14: r = clogf(z); break;
        case 15: r = csqrtf(z); break;
        default: r = cprojf(z); break;
        }
        return cret(r);
    }
    bas_lib_syntax(vm);
}

/* ---- the function ----------------------------------------------------------- */

static bas_value fn_math(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    static const char *const stats[] = {"SUM", "MEAN", "SD", "MEDIAN"};
    for (int i = 0; i < 4; i++)
        if (bas_arg_word(a, stats[i]))
            return stat(vm, a, stats[i]);
    if (bas_arg_word(a, "MAX"))
        return max_min(vm, a, 1);
    if (bas_arg_word(a, "MIN"))
        return max_min(vm, a, 0);
    if (bas_arg_word(a, "ATAN3")) {
        if (bas_arg_count(a) != 2)
            bas_lib_syntax(vm);
        double z = atan2(bas_arg_float(a, 0), bas_arg_float(a, 1));
        if (z < 0)
            z += 2 * PI_;
        return bas_float(z * optangle(vm));
    }
    static const char *const hyp[] = {"COSH", "SINH", "TANH"};
    for (int i = 0; i < 3; i++)
        if (bas_arg_word(a, hyp[i])) {
            argc_is(vm, a, 1);
            double x = bas_arg_float(a, 0);
            return bas_float(i == 0 ? cosh(x) : i == 1 ? sinh(x) : tanh(x));
        }
    if (bas_arg_word(a, "LOG10")) {
        argc_is(vm, a, 1);
        double x = bas_arg_float(a, 0);
        if (x == 0)
            bas_raise(vm, "Divide by zero");
        if (x < 0)
            bas_raise(vm, "Negative argument");
        return bas_float(log10(x));
    }
    static const char *const crcs[] = {"CRC8", "CRC12", "CRC16", "CRC32"};
    static const int crcbits[] = {8, 12, 16, 32};
    for (int i = 0; i < 4; i++)
        if (bas_arg_word(a, crcs[i]))
            return crc(vm, a, crcbits[i]);
    if (bas_arg_word(a, "MAGNITUDE")) {
        argc_is(vm, a, 1);
        bas_array v;
        size_t n = bas_marr(vm, a, 0, 1, MA_FLT, 0, &v);
        double m = 0;
        for (size_t k = 0; k < n; k++)
            m += v.floats[k] * v.floats[k];
        return bas_float(sqrt(m));
    }
    if (bas_arg_word(a, "DOTPRODUCT")) {
        argc_is(vm, a, 2);
        bas_array x, y;
        size_t n = bas_marr(vm, a, 0, 1, MA_FLT, 1, &x);
        if (bas_marr(vm, a, 1, 2, MA_FLT, 1, &y) != n)
            bas_raise(vm, "Array size mismatch");
        double s = 0;
        for (size_t k = 0; k < n; k++)
            s += x.floats[k] * y.floats[k];
        return bas_float(s);
    }
    if (bas_arg_word(a, "M_DETERMINANT")) {
        argc_is(vm, a, 1);
        bas_array m;
        bas_marr(vm, a, 0, 1, MA_FLT, 2, &m);
        if (m.dim[0] != m.dim[1])
            bas_raise(vm, "Array must be square");
        int n = m.dim[0];
        double *w = bas_xmalloc(vm, sizeof(double) * (size_t)n * (size_t)n);
        memcpy(w, m.floats, sizeof(double) * (size_t)n * n);
        double d = bas_math_det(w, n);
        free(w);
        return bas_float(d);
    }
    if (bas_arg_word(a, "CORREL"))
        return correl(vm, a);
    if (bas_arg_word(a, "CHI"))
        return chi(vm, a);
    if (bas_arg_word(a, "CROSSING")) {
        int n = bas_arg_count(a);
        if (n < 1 || n > 4)
            bas_lib_syntax(vm);
        double level = n > 1 && bas_arg_present(a, 1) ? bas_arg_float(a, 1) : 0;
        int64_t dir = n > 2 && bas_arg_present(a, 2) ? bas_arg_int(a, 2, -1, 1) : 1;
        if (dir == 0)
            bas_raise(vm, "Valid are -1 and 1");
        bas_array v;
        size_t len = bas_marr(vm, a, 0, 1, MA_NUM, 1, &v);
        int64_t confirm = n > 3 && bas_arg_present(a, 3) ? bas_arg_int(a, 3, 1, (int64_t)len) : 1;
        for (size_t i = 1; i < len; i++) {
            double p = marr_get(&v, i - 1), q = marr_get(&v, i);
            int crossed = dir == 1 ? (p < level && q >= level) : (p > level && q <= level);
            if (!crossed)
                continue;
            if (i + (size_t)confirm > len)
                break;
            int held = 1;
            for (size_t k = i; k < i + (size_t)confirm; k++) {
                double x = marr_get(&v, k);
                if ((dir == 1 && x < level) || (dir == -1 && x > level)) {
                    held = 0;
                    break;
                }
            }
            if (held)
                return bas_int((int64_t)i);
        }
        return bas_int(-1);
    }
    if (bas_arg_word(a, "RAND")) {
        if (!bas_arg_empty(a))
            bas_lib_syntax(vm);
        return bas_float(bas_mt_rand(vm));
    }
    if (bas_arg_word(a, "BASE64"))
        return base64(vm, a);
    if (bas_arg_word(a, "CHI_P") || bas_arg_word(a, "PID"))
        bas_raise(vm, "This MATH() form is not supported by raymite");
    return complex_fn(vm, a);
}

int bas_lib_mathfn_register(bas_vm *vm)
{
    return bas_add_function(vm, "MATH", fn_math, NULL, BAS_FN_BRACKETS);
}
