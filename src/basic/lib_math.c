/* lib_math.c - the MATH command: array arithmetic (SET, SCALE, ADD, POWER,
 * SHIFT, INTERPOLATE, WINDOW, C_ cell operations), vectors and matrices
 * (V_, M_), quaternions (Q_), FFT and MATH RANDOMIZE, with the firmware's
 * argument checks and texts. 2-D matrices are DIM m(columns, rows), the
 * first subscript varying fastest, as in the firmware. */
#include "lib_marr.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEG_PER_RAD 57.2957795130823229
#define PI_ 3.14159265358979323846

/* The firmware's optionangle: 1 in radians, degrees per radian in degrees. */
static double optangle(bas_vm *vm)
{
    return vm->opt_degrees ? DEG_PER_RAD : 1.0;
}

static void argc_is(bas_vm *vm, bas_args *a, int n)
{
    if (bas_arg_count(a) != n)
        bas_raise(vm, "Argument count");
}

/* A number argument that must not be a string ("Invalid syntax"). */
static double num_arg(bas_vm *vm, bas_args *a, int i)
{
    bas_value v = bas_arg_value(a, i);
    if (v.type == BAS_STRING)
        bas_lib_syntax(vm);
    return v.type == BAS_INTEGER ? (double)v.i : v.f;
}

static void same_card(bas_vm *vm, size_t a, size_t b, const char *msg)
{
    if (a != b)
        bas_raise(vm, msg);
}

/* ---- SET / SCALE / ADD / POWER / SHIFT / INTERPOLATE / WINDOW ---------- */

void bas_math_set(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 2);
    bas_array d;
    if (!bas_arg_array(a, 1, &d))
        bas_raise(vm, "Argument 2 must be a numerical array");
    bas_value v = bas_arg_value(a, 0);
    if (d.type == BAS_STRING) {
        if (v.type != BAS_STRING)
            bas_raise(vm, "Expected a string");
        for (size_t k = 0; k < d.count; k++)
            bas_array_set_str(vm, &d, k, v.s, v.len);
        return;
    }
    if (v.type == BAS_STRING)
        bas_raise(vm, "Expected a number");
    for (size_t k = 0; k < d.count; k++) {
        if (d.type == BAS_INTEGER)
            d.ints[k] = v.type == BAS_INTEGER ? v.i : bas_f2i(vm, v.f);
        else
            d.floats[k] = v.type == BAS_INTEGER ? (double)v.i : v.f;
    }
}

/* out() = in() op n, element by element; integer arithmetic when both
 * arrays and n are integers (SCALE multiplies, ADD adds). */
static void scale_add(bas_vm *vm, bas_args *a, int add)
{
    argc_is(vm, a, 3);
    bas_array in, out;
    size_t n1 = bas_marr(vm, a, 0, 1, MA_NUM, 0, &in);
    bas_value s = bas_arg_value(a, 1);
    if (s.type == BAS_STRING)
        bas_lib_syntax(vm);
    /* a float scale with an integer value counts as an integer */
    int sint = s.type == BAS_INTEGER ||
               (s.f > -9.2e18 && s.f < 9.2e18 && (double)(int64_t)s.f == s.f);
    double sf = s.type == BAS_INTEGER ? (double)s.i : s.f;
    int64_t si = s.type == BAS_INTEGER ? s.i : sint ? (int64_t)s.f : 0;
    size_t n2 = bas_marr(vm, a, 2, 3, MA_NUM, 0, &out);
    same_card(vm, n1, n2, add ? "Array size mismatch" : "Size mismatch");
    for (size_t k = 0; k < n1; k++) {
        if (in.type == BAS_INTEGER && out.type == BAS_INTEGER && sint)
            out.ints[k] = add ? (int64_t)((uint64_t)in.ints[k] + (uint64_t)si)
                              : (int64_t)((uint64_t)in.ints[k] * (uint64_t)si);
        else
            marr_put(vm, &out, k, add ? marr_get(&in, k) + sf : marr_get(&in, k) * sf);
    }
}

/* ARRAY ADD / MATH ADD also append a string to every element of a string
 * array. */
void bas_math_add(bas_vm *vm, bas_args *a)
{
    bas_array in, out;
    if (bas_arg_array(a, 0, &in) && in.type == BAS_STRING) {
        argc_is(vm, a, 3);
        size_t tl;
        bas_value t = bas_arg_value(a, 1);
        if (t.type != BAS_STRING)
            bas_lib_syntax(vm);
        tl = t.len;
        size_t n2 = bas_marr(vm, a, 2, 3, MA_STR, 0, &out);
        same_card(vm, in.count, n2, "Array size mismatch");
        for (size_t k = 0; k < in.count; k++) {
            size_t l;
            const char *s = bas_array_str(&in, k, &l);
            if (l + tl > out.stride - 1)
                bas_raise(vm, "String too long");
            char buf[2 * MAXSTR + 2];
            memcpy(buf, s, l);
            memcpy(buf + l, t.s, tl);
            bas_array_set_str(vm, &out, k, buf, l + tl);
        }
        return;
    }
    scale_add(vm, a, 1);
}

static void m_power(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 3);
    bas_array in, out;
    size_t n1 = bas_marr(vm, a, 0, 1, MA_NUM, 0, &in);
    double p = num_arg(vm, a, 1);
    size_t n2 = bas_marr(vm, a, 2, 3, MA_NUM, 0, &out);
    same_card(vm, n1, n2, "Array size mismatch");
    for (size_t k = 0; k < n1; k++)
        marr_put(vm, &out, k, p == 1.0 ? marr_get(&in, k) : pow(marr_get(&in, k), p));
}

static void m_shift(bas_vm *vm, bas_args *a)
{
    int n = bas_arg_count(a);
    if (n != 3 && n != 4)
        bas_raise(vm, "Argument count");
    bas_array in, out;
    size_t n1 = bas_marr(vm, a, 0, 1, MA_INT, 0, &in);
    int64_t sh = bas_arg_int(a, 1, -63, 63);
    size_t n2 = bas_marr(vm, a, 2, 3, MA_INT, 0, &out);
    same_card(vm, n1, n2, "Size mismatch");
    int uns = n == 4 && bas_arg_is(a, 3, "U");
    for (size_t k = 0; k < n1; k++) {
        uint64_t u = (uint64_t)in.ints[k];
        if (sh > 0)
            out.ints[k] = (int64_t)(u << sh);
        else if (uns)
            out.ints[k] = (int64_t)(u >> -sh);
        else
            out.ints[k] = in.ints[k] >> -sh;
    }
}

static void m_interpolate(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 4);
    bas_array i1, i2, out;
    size_t n1 = bas_marr(vm, a, 0, 1, MA_NUM, 0, &i1);
    size_t n2 = bas_marr(vm, a, 1, 2, MA_NUM, 0, &i2);
    double r = num_arg(vm, a, 2);
    size_t n3 = bas_marr(vm, a, 3, 4, MA_NUM, 0, &out);
    if (n1 != n2 || n1 != n3)
        bas_raise(vm, "Array size mismatch");
    if (i1.floats == out.floats && i1.ints == out.ints)
        bas_raise(vm, "Arrays must be different");
    if (i2.floats == out.floats && i2.ints == out.ints)
        bas_raise(vm, "Arrays must be different");
    for (size_t k = 0; k < n1; k++) {
        double x1 = marr_get(&i1, k), x2 = marr_get(&i2, k);
        marr_put(vm, &out, k, (x2 - x1) * r + x1);
    }
}

/* Store v in the numeric variable named by argument i. */
static void store_num(bas_vm *vm, bas_args *a, int i, double v)
{
    int pc, end;
    bas_args_range(a, &pc, &end);
    int q = pc, k = 0, depth = 0, s = pc;
    for (; q < end; q++) {
        const tok *t = &vm->toks[q];
        if (depth == 0 && t->k == TK_COMMA) {
            if (k == i)
                break;
            k++;
            s = q + 1;
            continue;
        }
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
    lval lv;
    int p = s;
    bas_lvalue(vm, &p, &lv);
    if (p != q)
        bas_lib_syntax(vm);
    if (lv.type == T_INT)
        *(int64_t *)lv.p = bas_f2i(vm, trunc(v));
    else if (lv.type == T_FLT)
        *(double *)lv.p = v;
    else
        bas_raise(vm, "Invalid variable");
}

static void m_window(bas_vm *vm, bas_args *a)
{
    int n = bas_arg_count(a);
    if (n != 4 && n != 6)
        bas_raise(vm, "Argument count");
    bas_array in, out;
    size_t n1 = bas_marr(vm, a, 0, 1, MA_NUM, 0, &in);
    double omin = bas_arg_float(a, 1), omax = bas_arg_float(a, 2);
    size_t n2 = bas_marr(vm, a, 3, 4, MA_NUM, 0, &out);
    same_card(vm, n1, n2, "Size mismatch");
    double lo = 1.5e308, hi = -1.5e308;
    for (size_t k = 0; k < n1; k++) {
        double v = marr_get(&in, k);
        lo = v < lo ? v : lo;
        hi = v > hi ? v : hi;
    }
    if (n == 6) {
        store_num(vm, a, 4, lo);
        store_num(vm, a, 5, hi);
    }
    for (size_t k = 0; k < n1; k++)
        marr_put(vm, &out, k, (marr_get(&in, k) - lo) / (hi - lo) * (omax - omin) + omin);
}

/* ---- C_ cell operations -------------------------------------------------- */

enum { C_ADD, C_SUB, C_MUL, C_DIV, C_AND, C_OR, C_XOR };

static void m_cell(bas_vm *vm, bas_args *a, int op)
{
    argc_is(vm, a, 3);
    bas_array x, y, z;
    int kind = op >= C_AND ? MA_INT : MA_NUM;
    size_t n1 = bas_marr(vm, a, 0, 1, kind, 0, &x);
    size_t n2 = bas_marr(vm, a, 1, 2, kind, 0, &y);
    size_t n3 = bas_marr(vm, a, 2, 3, kind, 0, &z);
    if (n1 != n2 || n1 != n3)
        bas_raise(vm, "Array size mismatch");
    if (x.type != y.type || x.type != z.type)
        bas_raise(vm, "Arrays must be all integer or all floating point");
    for (size_t k = 0; k < n1; k++) {
        if (x.type == BAS_FLOAT) {
            double p = x.floats[k], q = y.floats[k];
            z.floats[k] = op == C_ADD ? p + q : op == C_SUB ? p - q : op == C_MUL ? p * q : p / q;
            continue;
        }
        uint64_t p = (uint64_t)x.ints[k], q = (uint64_t)y.ints[k];
        switch (op) {
        case C_ADD: z.ints[k] = (int64_t)(p + q); break;
        case C_SUB: z.ints[k] = (int64_t)(p - q); break;
        case C_MUL: z.ints[k] = (int64_t)(p * q); break;
        case C_DIV:
            if (q == 0)
                bas_raise(vm, "Divide by zero");
            z.ints[k] = (x.ints[k] == INT64_MIN && y.ints[k] == -1) ? INT64_MIN
                                                                   : x.ints[k] / y.ints[k];
            break;
        case C_AND: z.ints[k] = (int64_t)(p & q); break;
        case C_OR: z.ints[k] = (int64_t)(p | q); break;
        default: z.ints[k] = (int64_t)(p ^ q); break;
        }
    }
}

/* ---- printing -------------------------------------------------------------- */

/* The firmware's PFlt: four characters before the point, four decimals. */
static void print_num(bas_vm *vm, const bas_array *arr, size_t k, int hex, int comma)
{
    char buf[400];
    int n;
    if (comma)
        bas_output(vm, ", ", 2);
    if (arr->type == BAS_FLOAT) {
        val v;
        v.t = T_FLT;
        v.f = arr->floats[k];
        n = bas_fmt_str(vm, &v, 4, 4, ' ', 1, buf);
    } else if (hex) {
        uint64_t u = (uint64_t)arr->ints[k];
        n = 0;
        char t[20];
        do {
            t[n++] = "0123456789ABCDEF"[u & 15];
            u >>= 4;
        } while (u);
        for (int i = 0; i < n; i++)
            buf[i] = t[n - 1 - i];
    } else {
        n = bas_fmt_int(arr->ints[k], buf);
    }
    bas_output(vm, buf, (size_t)n);
}

static void m_vprint(bas_vm *vm, bas_args *a)
{
    int n = bas_arg_count(a);
    if (n != 1 && n != 2)
        bas_raise(vm, "Argument count");
    bas_array v;
    size_t c = bas_marr(vm, a, 0, 1, MA_NUM, 1, &v);
    int hex = 0;
    if (n == 2) {
        if (v.type == BAS_FLOAT)
            bas_raise(vm, "Trying to print a float in HEX");
        if (!bas_arg_is(a, 1, "HEX"))
            bas_lib_syntax(vm);
        hex = 1;
    }
    for (size_t k = 0; k < c; k++)
        print_num(vm, &v, k, hex, k > 0);
    bas_output(vm, "\n", 1);
}

static void m_mprint(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 1);
    bas_array m;
    bas_marr(vm, a, 0, 1, MA_NUM, 2, &m);
    size_t cols = (size_t)m.dim[0], rows = (size_t)m.dim[1];
    for (size_t r = 0; r < rows; r++) {
        for (size_t c = 0; c < cols; c++)
            print_num(vm, &m, r * cols + c, 0, c > 0);
        bas_output(vm, "\n", 1);
    }
}

/* ---- vectors and matrices -------------------------------------------------- */

static int same_data(const bas_array *x, const bas_array *y)
{
    return x->floats == y->floats;
}

static void m_vnormalise(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 2);
    bas_array in, out;
    size_t n1 = bas_marr(vm, a, 0, 1, MA_FLT, 1, &in);
    size_t n2 = bas_marr(vm, a, 1, 2, MA_FLT, 1, &out);
    same_card(vm, n1, n2, "Array size mismatch");
    double mag = 0;
    for (size_t k = 0; k < n1; k++)
        mag += in.floats[k] * in.floats[k];
    mag = sqrt(mag);
    for (size_t k = 0; k < n1; k++)
        out.floats[k] = in.floats[k] / mag;
}

static void m_vmult(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 3);
    bas_array m, v, o;
    bas_marr(vm, a, 0, 1, MA_FLT, 2, &m);
    size_t cols = (size_t)m.dim[0], rows = (size_t)m.dim[1];
    if (bas_marr(vm, a, 1, 1, MA_FLT, 1, &v) != cols)
        bas_raise(vm, "Array size mismatch");
    if (bas_marr(vm, a, 2, 1, MA_FLT, 1, &o) != rows)
        bas_raise(vm, "Array size mismatch");
    if (same_data(&o, &m) || same_data(&o, &v))
        bas_raise(vm, "Destination array same as source");
    for (size_t r = 0; r < rows; r++) {
        double s = 0;
        for (size_t c = 0; c < cols; c++)
            s += m.floats[r * cols + c] * v.floats[c];
        o.floats[r] = s;
    }
}

static void m_vcross(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 3);
    bas_array x, y, z;
    if (bas_marr(vm, a, 0, 1, MA_FLT, 1, &x) != 3)
        bas_raise(vm, "Argument 1 must be a 3 element floating point array");
    if (bas_marr(vm, a, 1, 2, MA_FLT, 1, &y) != 3)
        bas_raise(vm, "Argument 2 must be a 3 element floating point array");
    if (bas_marr(vm, a, 2, 3, MA_FLT, 1, &z) != 3)
        bas_raise(vm, "Argument 3 must be a 3 element floating point array");
    double p[3], q[3];
    memcpy(p, x.floats, sizeof p);
    memcpy(q, y.floats, sizeof q);
    z.floats[0] = p[1] * q[2] - p[2] * q[1];
    z.floats[1] = p[2] * q[0] - p[0] * q[2];
    z.floats[2] = p[0] * q[1] - p[1] * q[0];
}

static void m_vrotate(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 7);
    double xo = bas_arg_float(a, 0), yo = bas_arg_float(a, 1);
    double ang = bas_arg_float(a, 2) / optangle(vm);
    double c = cos(ang), s = sin(ang);
    bas_array xi, yi, xq, yq;
    size_t n = bas_marr(vm, a, 3, 4, MA_NUM, 1, &xi);
    if (bas_marr(vm, a, 4, 5, MA_NUM, 1, &yi) != n ||
        bas_marr(vm, a, 5, 6, MA_NUM, 1, &xq) != n ||
        bas_marr(vm, a, 6, 7, MA_NUM, 1, &yq) != n)
        bas_raise(vm, "Array size mismatch");
    for (size_t k = 0; k < n; k++) {
        double x = marr_get(&xi, k) - xo, y = marr_get(&yi, k) - yo;
        double rx = x * c - y * s + xo, ry = y * c + x * s + yo;
        /* integer outputs take round(), as the firmware's code does */
        if (xq.type == BAS_FLOAT)
            xq.floats[k] = rx;
        else
            xq.ints[k] = bas_f2i(vm, round(rx));
        if (yq.type == BAS_FLOAT)
            yq.floats[k] = ry;
        else
            yq.ints[k] = bas_f2i(vm, round(ry));
    }
}

/* Determinant by Gaussian elimination with partial pivoting on a copy. */
double bas_math_det(double *m, int n)
{
    double det = 1;
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(m[r * n + c]) > fabs(m[p * n + c]))
                p = r;
        if (m[p * n + c] == 0)
            return 0;
        if (p != c) {
            for (int k = 0; k < n; k++) {
                double t = m[c * n + k];
                m[c * n + k] = m[p * n + k];
                m[p * n + k] = t;
            }
            det = -det;
        }
        det *= m[c * n + c];
        for (int r = c + 1; r < n; r++) {
            double f = m[r * n + c] / m[c * n + c];
            for (int k = c; k < n; k++)
                m[r * n + k] -= f * m[c * n + k];
        }
    }
    return det;
}

static void m_inverse(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 2);
    bas_array in, out;
    bas_marr(vm, a, 0, 1, MA_FLT, 2, &in);
    bas_marr(vm, a, 1, 2, MA_FLT, 2, &out);
    if (in.dim[0] != out.dim[0] || in.dim[1] != out.dim[1])
        bas_raise(vm, "Array size mismatch");
    if (in.dim[0] != in.dim[1])
        bas_raise(vm, "Array must be square");
    if (same_data(&in, &out))
        bas_raise(vm, "Same array specified for input and output");
    int n = in.dim[0];
    double *w = bas_xmalloc(vm, sizeof(double) * (size_t)n * (size_t)n * 3);
    double *aug = w + (size_t)n * n; /* n rows of 2n: [M | I] */
    memcpy(w, in.floats, sizeof(double) * (size_t)n * n);
    /* the firmware refuses a matrix whose determinant is exactly zero */
    if (bas_math_det(w, n) == 0) {
        free(w);
        bas_raise(vm, "Determinant of array is zero");
    }
    for (int r = 0; r < n; r++)
        for (int c = 0; c < 2 * n; c++)
            aug[r * 2 * n + c] = c < n ? in.floats[r * n + c] : (c - n == r);
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(aug[r * 2 * n + c]) > fabs(aug[p * 2 * n + c]))
                p = r;
        for (int k = 0; k < 2 * n; k++) {
            double t = aug[c * 2 * n + k];
            aug[c * 2 * n + k] = aug[p * 2 * n + k];
            aug[p * 2 * n + k] = t;
        }
        double d = aug[c * 2 * n + c];
        for (int k = 0; k < 2 * n; k++)
            aug[c * 2 * n + k] /= d;
        for (int r = 0; r < n; r++) {
            if (r == c)
                continue;
            double f = aug[r * 2 * n + c];
            for (int k = 0; k < 2 * n; k++)
                aug[r * 2 * n + k] -= f * aug[c * 2 * n + k];
        }
    }
    /* storage is row-major in (row, column) = element c + r * n, the
     * same order as m(column, row) with the first subscript fastest */
    for (int r = 0; r < n; r++)
        for (int c = 0; c < n; c++)
            out.floats[r * n + c] = aug[r * 2 * n + n + c];
    free(w);
}

static void m_transpose(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 2);
    bas_array in, out;
    bas_marr(vm, a, 0, 1, MA_FLT, 2, &in);
    bas_marr(vm, a, 1, 2, MA_FLT, 2, &out);
    if (out.dim[0] != in.dim[1] || out.dim[1] != in.dim[0])
        bas_raise(vm, "Array size mismatch");
    int cols = in.dim[0], rows = in.dim[1];
    double *t = bas_xmalloc(vm, sizeof(double) * (size_t)cols * (size_t)rows);
    for (int r = 0; r < rows; r++)
        for (int c = 0; c < cols; c++)
            t[c * rows + r] = in.floats[r * cols + c];
    memcpy(out.floats, t, sizeof(double) * (size_t)cols * rows);
    free(t);
}

static void m_mult(bas_vm *vm, bas_args *a)
{
    argc_is(vm, a, 3);
    bas_array x, y, z;
    bas_marr(vm, a, 0, 1, MA_FLT, 2, &x);
    bas_marr(vm, a, 1, 2, MA_FLT, 2, &y);
    int c1 = x.dim[0], r1 = x.dim[1], c2 = y.dim[0], r2 = y.dim[1];
    if (r2 != c1)
        bas_raise(vm, "Input array size mismatch");
    bas_marr(vm, a, 2, 3, MA_FLT, 2, &z);
    if (z.dim[0] != c2 || z.dim[1] != r1)
        bas_raise(vm, "Output array size mismatch");
    if (same_data(&z, &x) || same_data(&z, &y))
        bas_raise(vm, "Destination array same as source");
    for (int i = 0; i < r1; i++)
        for (int j = 0; j < c2; j++) {
            double s = 0;
            for (int k = 0; k < c1; k++)
                s += x.floats[i * c1 + k] * y.floats[k * c2 + j];
            z.floats[i * c2 + j] = s;
        }
}

/* ---- quaternions (w, x, y, z, magnitude) ---------------------------------- */

static double *quat(bas_vm *vm, bas_args *a, int i, int argno, int msgno)
{
    bas_array q;
    if (bas_marr(vm, a, i, argno, MA_FLT, 1, &q) != 5)
        bas_raisef(vm, "Argument %d must be a 5 element floating point array", msgno);
    return q.floats;
}

static void q_mult(const double *p, const double *q, double *n)
{
    double r[5];
    r[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
    r[1] = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
    r[2] = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
    r[3] = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
    r[4] = p[4] * q[4];
    memcpy(n, r, sizeof r);
}

static void q_invert(const double *q, double *n)
{
    double r[5] = {q[0], -q[1], -q[2], -q[3], q[4]};
    memcpy(n, r, sizeof r);
}

static void m_quat(bas_vm *vm, bas_args *a, const char *op)
{
    double ang = optangle(vm);
    if (!strcmp(op, "Q_INVERT")) {
        argc_is(vm, a, 2);
        double *q = quat(vm, a, 0, 1, 1), *n = quat(vm, a, 1, 2, 2);
        q_invert(q, n);
    } else if (!strcmp(op, "Q_VECTOR")) {
        argc_is(vm, a, 4);
        double x = bas_arg_float(a, 0), y = bas_arg_float(a, 1), z = bas_arg_float(a, 2);
        double *q = quat(vm, a, 3, 4, 4);
        double m = sqrt(x * x + y * y + z * z);
        q[0] = 0;
        q[1] = x / m;
        q[2] = y / m;
        q[3] = z / m;
        q[4] = m;
    } else if (!strcmp(op, "Q_EULER")) {
        argc_is(vm, a, 4);
        double yaw = -bas_arg_float(a, 0) / ang, pitch = bas_arg_float(a, 1) / ang;
        double roll = bas_arg_float(a, 2) / ang;
        double *q = quat(vm, a, 3, 4, 4);
        double s1 = sin(pitch / 2), c1 = cos(pitch / 2), s2 = sin(yaw / 2), c2 = cos(yaw / 2);
        double s3 = sin(roll / 2), c3 = cos(roll / 2);
        q[1] = s1 * c2 * c3 - c1 * s2 * s3;
        q[2] = c1 * s2 * c3 + s1 * c2 * s3;
        q[3] = c1 * c2 * s3 - s1 * s2 * c3;
        q[0] = c1 * c2 * c3 + s1 * s2 * s3;
        q[4] = 1;
    } else if (!strcmp(op, "Q_CREATE")) {
        argc_is(vm, a, 5);
        double th = bas_arg_float(a, 0), x = bas_arg_float(a, 1), y = bas_arg_float(a, 2);
        double z = bas_arg_float(a, 3);
        double *q = quat(vm, a, 4, 5, 4);
        /* [compat] as the firmware: the sine term honours OPTION ANGLE, the
         * cosine term always takes radians */
        double st = sin(th / 2 / ang);
        q[0] = cos(th / 2);
        q[1] = x * st;
        q[2] = y * st;
        q[3] = z * st;
        double m = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (int k = 0; k < 4; k++)
            q[k] /= m;
        q[4] = 1;
    } else if (!strcmp(op, "Q_MULT")) {
        argc_is(vm, a, 3);
        double *p = quat(vm, a, 0, 1, 1), *q = quat(vm, a, 1, 2, 2), *n = quat(vm, a, 2, 3, 3);
        q_mult(p, q, n);
    } else { /* Q_ROTATE */
        argc_is(vm, a, 3);
        double *r = quat(vm, a, 0, 1, 1), *v = quat(vm, a, 1, 2, 2), *n = quat(vm, a, 2, 3, 3);
        double t[5], ri[5];
        q_mult(r, v, t);
        q_invert(r, ri);
        q_mult(t, ri, n);
    }
}

/* ---- FFT ---------------------------------------------------------------------- */

/* In-place iterative radix-2 DFT, X[k] = sum x[n] e^(-2 pi i k n / N). */
static void fft(double complex *x, size_t n)
{
    for (size_t i = 1, j = 0; i < n; i++) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j) {
            double complex t = x[i];
            x[i] = x[j];
            x[j] = t;
        }
    }
    for (size_t len = 2; len <= n; len <<= 1) {
        double ang = -2 * PI_ / (double)len;
        for (size_t i = 0; i < n; i += len)
            for (size_t k = 0; k < len / 2; k++) {
                double complex w = cos(ang * (double)k) + sin(ang * (double)k) * I;
                double complex u = x[i + k], v = x[i + k + len / 2] * w;
                x[i + k] = u + v;
                x[i + k + len / 2] = u - v;
            }
    }
}

static void pow2(bas_vm *vm, size_t n)
{
    if (n == 0 || n >= 65536 || (n & (n - 1)))
        bas_raise(vm, "array size must be a power of 2");
}

static void m_fft(bas_vm *vm, bas_args *a)
{
    int mode = bas_arg_word(a, "MAGNITUDE") ? 1 : bas_arg_word(a, "PHASE") ? 2
             : bas_arg_word(a, "INVERSE") ? 3 : 0;
    bas_array in, out;
    argc_is(vm, a, 2);
    double complex *w;
    if (mode == 3) {
        bas_marr(vm, a, 0, 1, MA_FLT, 2, &in);
        size_t n = bas_marr(vm, a, 1, 2, MA_FLT, 1, &out);
        if ((size_t)in.dim[1] != n || in.dim[0] != 2)
            bas_raise(vm, "Array size mismatch");
        pow2(vm, n);
        w = bas_xmalloc(vm, n * sizeof *w);
        for (size_t k = 0; k < n; k++)
            w[k] = in.floats[2 * k] - in.floats[2 * k + 1] * I; /* conjugate */
        fft(w, n);
        for (size_t k = 0; k < n; k++)
            out.floats[k] = creal(conj(w[k]) / (double)n);
        free(w);
        return;
    }
    size_t n = bas_marr(vm, a, 0, 1, MA_FLT, 1, &in);
    if (mode) {
        if (bas_marr(vm, a, 1, 2, MA_FLT, 1, &out) != n)
            bas_raise(vm, "Array size mismatch");
    } else {
        bas_marr(vm, a, 1, 2, MA_FLT, 2, &out);
        if ((size_t)out.dim[1] != n || out.dim[0] != 2)
            bas_raise(vm, "Array size mismatch");
    }
    pow2(vm, n);
    w = bas_xmalloc(vm, n * sizeof *w);
    for (size_t k = 0; k < n; k++)
        w[k] = in.floats[k];
    fft(w, n);
    for (size_t k = 0; k < n; k++) {
        if (mode == 1)
            out.floats[k] = cabs(w[k]);
        else if (mode == 2)
            out.floats[k] = carg(w[k]);
        else {
            out.floats[2 * k] = creal(w[k]);
            out.floats[2 * k + 1] = cimag(w[k]);
        }
    }
    free(w);
}

/* ---- the command ------------------------------------------------------------- */


static void cmd_math(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    static const char *const cells[] = {"C_ADD", "C_SUB", "C_MUL", "C_DIV", "C_AND", "C_OR", "C_XOR"};
    static const char *const quats[] = {"Q_INVERT", "Q_VECTOR", "Q_EULER", "Q_CREATE",
                                        "Q_MULT", "Q_ROTATE"};
    if (bas_arg_word(a, "SET"))
        return bas_math_set(vm, a);
    if (bas_arg_word(a, "SCALE"))
        return scale_add(vm, a, 0);
    if (bas_arg_word(a, "ADD"))
        return bas_math_add(vm, a);
    if (bas_arg_word(a, "POWER"))
        return m_power(vm, a);
    if (bas_arg_word(a, "SHIFT"))
        return m_shift(vm, a);
    if (bas_arg_word(a, "INTERPOLATE"))
        return m_interpolate(vm, a);
    if (bas_arg_word(a, "WINDOW"))
        return m_window(vm, a);
    if (bas_arg_word(a, "SLICE"))
        return bas_array_slice(vm, a);
    if (bas_arg_word(a, "INSERT"))
        return bas_array_insert(vm, a);
    if (bas_arg_word(a, "C_MULT"))
        return m_cell(vm, a, C_MUL);
    for (int i = 0; i < 7; i++)
        if (bas_arg_word(a, cells[i]))
            return m_cell(vm, a, i);
    for (int i = 0; i < 6; i++)
        if (bas_arg_word(a, quats[i]))
            return m_quat(vm, a, quats[i]);
    if (bas_arg_word(a, "V_PRINT"))
        return m_vprint(vm, a);
    if (bas_arg_word(a, "M_PRINT"))
        return m_mprint(vm, a);
    if (bas_arg_word(a, "V_NORMALISE"))
        return m_vnormalise(vm, a);
    if (bas_arg_word(a, "V_MULT"))
        return m_vmult(vm, a);
    if (bas_arg_word(a, "V_CROSS"))
        return m_vcross(vm, a);
    if (bas_arg_word(a, "V_ROTATE"))
        return m_vrotate(vm, a);
    if (bas_arg_word(a, "M_INVERSE"))
        return m_inverse(vm, a);
    if (bas_arg_word(a, "M_TRANSPOSE"))
        return m_transpose(vm, a);
    if (bas_arg_word(a, "M_MULT"))
        return m_mult(vm, a);
    if (bas_arg_word(a, "FFT"))
        return m_fft(vm, a);
    if (bas_arg_word(a, "RANDOMIZE")) {
        int64_t s;
        if (bas_arg_count(a) == 1)
            s = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
        else
            s = (int64_t)(vm->host.seed ? vm->host.seed(vm->host.ctx) : 1) & 0x7fffffff;
        if ((int32_t)s < 0)
            bas_raise(vm, "Number out of bounds");
        bas_mt_seed(vm, (uint32_t)s);
        return;
    }
    if (bas_arg_word(a, "AES128")) {
        bas_math_aes(vm, a);
        return;
    }
    if (bas_arg_word(a, "SINC")) {
        bas_math_sinc(vm, a);
        return;
    }
    if (bas_arg_word(a, "PID")) {
        bas_math_pid(vm, a);
        return;
    }
    if (bas_arg_word(a, "SENSORFUSION")) {
        bas_math_fusion(vm, a);
        return;
    }
    bas_raise(vm, "Invalid command");
}

int bas_lib_math_register(bas_vm *vm)
{
    return bas_add_command(vm, "MATH", cmd_math, NULL);
}
