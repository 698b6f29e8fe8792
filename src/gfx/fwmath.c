/* Exact integer helpers for the shape algorithms: products that do not fit
 * 64 bits divided back down, and integer square roots. No I/O. */
#include "internal.h"

#include <math.h>

long long gfx_floor_muldiv(long long a, long long b, long long c, long long d)
{
    /* A floating estimate of the quotient, then the remainder computed
     * modulo 2^64: exact because the estimate is off by at most a few
     * units, so the true remainder is small. */
    unsigned long long num = (unsigned long long)a * (unsigned long long)b +
                             (unsigned long long)c;
    long double est = ((long double)a * (long double)b + (long double)c) /
                      (long double)d;
    long long q = (long long)floorl(est);
    long long r = (long long)(num - (unsigned long long)q * (unsigned long long)d);
    while (r < 0) {
        q--;
        r += d;
    }
    while (r >= d) {
        q++;
        r -= d;
    }
    return q;
}

unsigned long long gfx_isqrt(unsigned long long n)
{
    unsigned long long s = (unsigned long long)sqrtl((long double)n);
    while (s > 0 && (s > n / s))
        s--;
    while ((s + 1) <= n / (s + 1))
        s++;
    return s;
}
