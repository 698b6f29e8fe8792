/* lib_mfilter.c - MATH SINC: a windowed-sinc low-pass filter over a curve
 * given as x() and y() arrays (smoothing onto the same n points) or its
 * resampling onto m evenly spaced points. The firmware's 6.03 code is the
 * only specification (the manual has no entry): its argument forms, ranges,
 * texts, its Hamming-windowed kernel and its edge handling. */
#include "lib_marr.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* the Hamming window over k = 0 .. size - 1 */
static double hamming(int k, int size)
{
    return 0.54 - 0.46 * cos(2.0 * M_PI * k / (size - 1));
}

/* the ideal low-pass impulse response at offset t for cutoff f */
static double sinc_at(double t, double f)
{
    return t == 0.0 ? 2.0 * f : sin(2.0 * M_PI * f * t) / (M_PI * t);
}

/* Same n points: each output is the normalised kernel's weighted sum of
 * the inputs around it; beyond either end the end value repeats. */
static void smooth(const double *in, double *out, int n, const double *kern, int size)
{
    int half = size / 2;
    for (int i = 0; i < n; i++) {
        double s = 0.0;
        for (int j = 0; j < size; j++) {
            int k = i + j - half;
            s += in[k < 0 ? 0 : k >= n ? n - 1 : k] * kern[j];
        }
        out[i] = s;
    }
}

/* m points from x[0] to x[n-1], the inputs taken as evenly spaced; the
 * weights of the samples that exist are normalised per point. */
static void resample(const double *x, const double *y, int n, int m, double f, int size,
                     double *xo, double *yo)
{
    int half = size / 2;
    double x0 = x[0], span = x[n - 1] - x[0];
    double step = m > 1 ? span / (m - 1) : 0.0;
    double spacing = span / (n - 1);
    if (spacing == 0.0)
        spacing = 1.0;
    for (int i = 0; i < m; i++) {
        double xt = x0 + step * i, pos = (xt - x0) / spacing;
        double first = floor(pos), frac = pos - first;
        double acc = 0.0, norm = 0.0;
        for (int j = -half; j <= half; j++) {
            double src = first + j;
            if (src < 0 || src >= n)
                continue;
            double w = sinc_at(j - frac, f) * hamming(j + half, size);
            acc += y[(int)src] * w;
            norm += w;
        }
        xo[i] = xt;
        yo[i] = norm != 0.0 ? acc / norm : 0.0;
    }
}

/* MATH SINC xin!(), yin!(), n, window, freq, xout!(), yout!()
 * MATH SINC xin!(), yin!(), n, m, window, freq, xout!(), yout!()
 * n 1-10000, m 1-20000, window 3-101 (an even size is made odd), freq the
 * cutoff as a fraction of the sample rate, > 0 and <= 0.5. The inputs are
 * copied first, so an output may be an input array. */
void bas_math_sinc(bas_vm *vm, bas_args *a)
{
    int argc = bas_arg_count(a);
    if (argc != 7 && argc != 8)
        bas_raise(vm, "Argument count");
    int n = (int)bas_arg_int(a, 2, 1, 10000), m = n, w = 3;
    if (argc == 8) {
        m = (int)bas_arg_int(a, 3, 1, 20000);
        w = 4;
    }
    int size = (int)bas_arg_int(a, w, 3, 101);
    double f = bas_arg_float(a, w + 1);
    if (!(f > 0.0 && f <= 0.5))
        bas_raise(vm, "Frequency must be >0 and <=0.5");
    bas_array xi, yi, xo, yo;
    if (bas_marr(vm, a, 0, 1, MA_FLT, 1, &xi) < (size_t)n ||
        bas_marr(vm, a, 1, 2, MA_FLT, 1, &yi) < (size_t)n ||
        bas_marr(vm, a, w + 2, 3, MA_FLT, 1, &xo) < (size_t)m ||
        bas_marr(vm, a, w + 3, 4, MA_FLT, 1, &yo) < (size_t)m)
        bas_raise(vm, "Array size");
    if (size % 2 == 0)
        size++;
    double *buf = bas_xcalloc(vm, sizeof(double) * (size_t)(2 * n + size));
    double *x = buf, *y = buf + n, *kern = buf + 2 * n;
    memcpy(x, xi.floats, sizeof(double) * (size_t)n);
    memcpy(y, yi.floats, sizeof(double) * (size_t)n);
    if (m == n) {
        double sum = 0.0;
        for (int j = 0; j < size; j++)
            sum += kern[j] = sinc_at(j - size / 2, f) * hamming(j, size);
        for (int j = 0; j < size; j++)
            kern[j] /= sum;
        smooth(x, xo.floats, n, kern, size);
        smooth(y, yo.floats, n, kern, size);
    } else if (n > 1) {
        /* (one input point cannot be resampled: the firmware leaves the
         * outputs as they were) */
        resample(x, y, n, m, f, size, xo.floats, yo.floats);
    }
    free(buf);
}
