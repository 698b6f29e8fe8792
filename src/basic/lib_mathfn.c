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
/* chi-square critical values (the standard table, as the firmware holds
 * it): row df - 1, column k the value exceeded with probability
 * chi_p_levels[k] */
static const double chi_p_levels[15] = {0.995, 0.99, 0.975, 0.95, 0.9, 0.5, 0.2, 0.1, 0.05, 0.025, 0.02, 0.01, 0.005, 0.002, 0.001};
static const double chi_p_table[50][15] = {
    {0.0000397, 0.000157, 0.000982, 0.00393, 0.0158, 0.455, 1.642, 2.706, 3.841, 5.024, 5.412, 6.635, 7.879, 9.550, 10.828},
    {0.0100, 0.020, 0.051, 0.103, 0.211, 1.386, 3.219, 4.605, 5.991, 7.378, 7.824, 9.210, 10.597, 12.429, 13.816},
    {0.072, 0.115, 0.216, 0.352, 0.584, 2.366, 4.642, 6.251, 7.815, 9.348, 9.837, 11.345, 12.838, 14.796, 16.266},
    {0.207, 0.297, 0.484, 0.711, 1.064, 3.357, 5.989, 7.779, 9.488, 11.143, 11.668, 13.277, 14.860, 16.924, 18.467},
    {0.412, 0.554, 0.831, 1.145, 1.610, 4.351, 7.289, 9.236, 11.070, 12.833, 13.388, 15.086, 16.750, 18.907, 20.515},
    {0.676, 0.872, 1.237, 1.635, 2.204, 5.348, 8.558, 10.645, 12.592, 14.449, 15.033, 16.812, 18.548, 20.791, 22.458},
    {0.989, 1.239, 1.690, 2.167, 2.833, 6.346, 9.803, 12.017, 14.067, 16.013, 16.622, 18.475, 20.278, 22.601, 24.322},
    {1.344, 1.646, 2.180, 2.733, 3.490, 7.344, 11.030, 13.362, 15.507, 17.535, 18.168, 20.090, 21.955, 24.352, 26.124},
    {1.735, 2.088, 2.700, 3.325, 4.168, 8.343, 12.242, 14.684, 16.919, 19.023, 19.679, 21.666, 23.589, 26.056, 27.877},
    {2.156, 2.558, 3.247, 3.940, 4.865, 9.342, 13.442, 15.987, 18.307, 20.483, 21.161, 23.209, 25.188, 27.722, 29.588},
    {2.603, 3.053, 3.816, 4.575, 5.578, 10.341, 14.631, 17.275, 19.675, 21.920, 22.618, 24.725, 26.757, 29.354, 31.264},
    {3.074, 3.571, 4.404, 5.226, 6.304, 11.340, 15.812, 18.549, 21.026, 23.337, 24.054, 26.217, 28.300, 30.957, 32.909},
    {3.565, 4.107, 5.009, 5.892, 7.042, 12.340, 16.985, 19.812, 22.362, 24.736, 25.472, 27.688, 29.819, 32.535, 34.528},
    {4.075, 4.660, 5.629, 6.571, 7.790, 13.339, 18.151, 21.064, 23.685, 26.119, 26.873, 29.141, 31.319, 34.091, 36.123},
    {4.601, 5.229, 6.262, 7.261, 8.547, 14.339, 19.311, 22.307, 24.996, 27.488, 28.259, 30.578, 32.801, 35.628, 37.697},
    {5.142, 5.812, 6.908, 7.962, 9.312, 15.338, 20.465, 23.542, 26.296, 28.845, 29.633, 32.000, 34.267, 37.146, 39.252},
    {5.697, 6.408, 7.564, 8.672, 10.085, 16.338, 21.615, 24.769, 27.587, 30.191, 30.995, 33.409, 35.718, 38.648, 40.790},
    {6.265, 7.015, 8.231, 9.390, 10.865, 17.338, 22.760, 25.989, 28.869, 31.526, 32.346, 34.805, 37.156, 40.136, 42.312},
    {6.844, 7.633, 8.907, 10.117, 11.651, 18.338, 23.900, 27.204, 30.144, 32.852, 33.687, 36.191, 38.582, 41.610, 43.820},
    {7.434, 8.260, 9.591, 10.851, 12.443, 19.337, 25.038, 28.412, 31.410, 34.170, 35.020, 37.566, 39.997, 43.072, 45.315},
    {8.034, 8.897, 10.283, 11.591, 13.240, 20.337, 26.171, 29.615, 32.671, 35.479, 36.343, 38.932, 41.401, 44.522, 46.797},
    {8.643, 9.542, 10.982, 12.338, 14.041, 21.337, 27.301, 30.813, 33.924, 36.781, 37.659, 40.289, 42.796, 45.962, 48.268},
    {9.260, 10.196, 11.689, 13.091, 14.848, 22.337, 28.429, 32.007, 35.172, 38.076, 38.968, 41.638, 44.181, 47.391, 49.728},
    {9.886, 10.856, 12.401, 13.848, 15.659, 23.337, 29.553, 33.196, 36.415, 39.364, 40.270, 42.980, 45.559, 48.812, 51.179},
    {10.520, 11.524, 13.120, 14.611, 16.473, 24.337, 30.675, 34.382, 37.652, 40.646, 41.566, 44.314, 46.928, 50.223, 52.620},
    {11.160, 12.198, 13.844, 15.379, 17.292, 25.336, 31.795, 35.563, 38.885, 41.923, 42.856, 45.642, 48.290, 51.627, 54.052},
    {11.808, 12.879, 14.573, 16.151, 18.114, 26.336, 32.912, 36.741, 40.113, 43.195, 44.140, 46.963, 49.645, 53.023, 55.476},
    {12.461, 13.565, 15.308, 16.928, 18.939, 27.336, 34.027, 37.916, 41.337, 44.461, 45.419, 48.278, 50.993, 54.411, 56.892},
    {13.121, 14.256, 16.047, 17.708, 19.768, 28.336, 35.139, 39.087, 42.557, 45.722, 46.693, 49.588, 52.336, 55.792, 58.301},
    {13.787, 14.953, 16.791, 18.493, 20.599, 29.336, 36.250, 40.256, 43.773, 46.979, 47.962, 50.892, 53.672, 57.167, 59.703},
    {14.458, 15.655, 17.539, 19.281, 21.434, 30.336, 37.359, 41.422, 44.985, 48.232, 49.226, 52.191, 55.003, 58.536, 61.098},
    {15.134, 16.362, 18.291, 20.072, 22.271, 31.336, 38.466, 42.585, 46.194, 49.480, 50.487, 53.486, 56.328, 59.899, 62.487},
    {15.815, 17.074, 19.047, 20.867, 23.110, 32.336, 39.572, 43.745, 47.400, 50.725, 51.743, 54.776, 57.648, 61.256, 63.870},
    {16.501, 17.789, 19.806, 21.664, 23.952, 33.336, 40.676, 44.903, 48.602, 51.966, 52.995, 56.061, 58.964, 62.608, 65.247},
    {17.192, 18.509, 20.569, 22.465, 24.797, 34.336, 41.778, 46.059, 49.802, 53.203, 54.244, 57.342, 60.275, 63.955, 66.619},
    {17.887, 19.233, 21.336, 23.269, 25.643, 35.336, 42.879, 47.212, 50.998, 54.437, 55.489, 58.619, 61.581, 65.296, 67.985},
    {18.586, 19.960, 22.106, 24.075, 26.492, 36.336, 43.978, 48.363, 52.192, 55.668, 56.730, 59.892, 62.883, 66.633, 69.346},
    {19.289, 20.691, 22.878, 24.884, 27.343, 37.335, 45.076, 49.513, 53.384, 56.896, 57.969, 61.162, 64.181, 67.966, 70.703},
    {19.996, 21.426, 23.654, 25.695, 28.196, 38.335, 46.173, 50.660, 54.572, 58.120, 59.204, 62.428, 65.476, 69.294, 72.055},
    {20.707, 22.164, 24.433, 26.509, 29.051, 39.335, 47.269, 51.805, 55.758, 59.342, 60.436, 63.691, 66.766, 70.618, 73.402},
    {21.421, 22.906, 25.215, 27.326, 29.907, 40.335, 48.363, 52.949, 56.942, 60.561, 61.665, 64.950, 68.053, 71.938, 74.745},
    {22.138, 23.650, 25.999, 28.144, 30.765, 41.335, 49.456, 54.090, 58.124, 61.777, 62.892, 66.206, 69.336, 73.254, 76.084},
    {22.859, 24.398, 26.785, 28.965, 31.625, 42.335, 50.548, 55.230, 59.304, 62.990, 64.116, 67.459, 70.616, 74.566, 77.419},
    {23.584, 25.148, 27.575, 29.787, 32.487, 43.335, 51.639, 56.369, 60.481, 64.201, 65.337, 68.710, 71.893, 75.874, 78.750},
    {24.311, 25.901, 28.366, 30.612, 33.350, 44.335, 52.729, 57.505, 61.656, 65.410, 66.555, 69.957, 73.166, 77.179, 80.077},
    {25.041, 26.657, 29.160, 31.439, 34.215, 45.335, 53.818, 58.641, 62.830, 66.617, 67.771, 71.201, 74.437, 78.481, 81.400},
    {25.775, 27.416, 29.956, 32.268, 35.081, 46.335, 54.906, 59.774, 64.001, 67.821, 68.985, 72.443, 75.704, 79.780, 82.720},
    {26.511, 28.177, 30.755, 33.098, 35.949, 47.335, 55.993, 60.907, 65.171, 69.023, 70.197, 73.683, 76.969, 81.075, 84.037},
    {27.249, 28.941, 31.555, 33.930, 36.818, 48.335, 57.079, 62.038, 66.339, 70.222, 71.406, 74.919, 78.231, 82.367, 85.351},
    {27.991, 29.707, 32.357, 34.764, 37.689, 49.335, 58.164, 63.167, 67.505, 71.420, 72.613, 76.154, 79.490, 83.657, 86.661},
};

/* MATH(CHI a()) is Pearson's chi-square of the contingency table a(cols,
 * rows); MATH(CHI_P a()) the probability in % of a value at least that
 * large, read from the table: the column level of the last critical value
 * it reaches when it is above the 10 % one, else of the first one it does
 * not exceed (so 0.5 % .. 99.5 % in the table's 15 steps). [compat] df =
 * (cols - 1) * (rows - 1); the firmware multiplies the upper bounds, which
 * is that under OPTION BASE 0 only, and reads past its table beyond 50. */
static bas_value chi(bas_vm *vm, bas_args *a, int want_p)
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
    if (!want_p)
        return bas_float(x2);
    int df = (cols - 1) * (rows - 1);
    if (df < 1)
        bas_raise(vm, "Dimensions");
    if (df > 50)
        bas_raise(vm, "Too many degrees of freedom (max 50)");
    const double *crit = chi_p_table[df - 1];
    int k = 7;
    if (x2 > crit[7])
        while (k < 14 && x2 >= crit[k + 1])
            k++;
    else
        while (k > 0 && x2 <= crit[k - 1])
            k--;
    return bas_float(chi_p_levels[k] * 100);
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
        return chi(vm, a, 0);
    if (bas_arg_word(a, "CHI_P"))
        return chi(vm, a, 1);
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
    if (bas_arg_word(a, "PID"))
        return bas_math_pid_fn(vm, a);
    return complex_fn(vm, a);
}

int bas_lib_mathfn_register(bas_vm *vm)
{
    return bas_add_function(vm, "MATH", fn_math, NULL, BAS_FN_BRACKETS);
}
