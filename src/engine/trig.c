/* Sine and cosine of an angle in degrees from + - * / only, so every
 * platform (glibc, newlib, the Pico SDK) gets bit-identical directions and
 * therefore bit-identical frames. Exact at multiples of 90 degrees. */
#include "internal.h"

/* Taylor series on [0, pi/4]: the first omitted terms are below 2e-9. */
static float sin_small(float x)
{
    float x2 = x * x;
    return x * (1.0f + x2 * (-1.0f / 6 + x2 * (1.0f / 120 + x2 * (-1.0f / 5040 +
                                                 x2 * (1.0f / 362880)))));
}

static float cos_small(float x)
{
    float x2 = x * x;
    return 1.0f + x2 * (-0.5f + x2 * (1.0f / 24 + x2 * (-1.0f / 720 +
                                          x2 * (1.0f / 40320 +
                                                x2 * (-1.0f / 3628800)))));
}

void ray_sincos_deg(float deg, float *s, float *c)
{
    const float to_rad = 3.14159265358979f / 180.0f;
    float a = ray_wrap_degrees(deg);
    int quadrant = (int)(a / 90.0f);
    if (quadrant > 3)
        quadrant = 3;
    /* exact: a and 90 * quadrant are within a factor of two (Sterbenz) */
    float r = a - 90.0f * (float)quadrant;
    if (r < 0.0f) {
        quadrant--;
        r += 90.0f;
    }
    /* past 45 degrees from the complement (exact for r in [45, 90]) */
    const bool far = r > 45.0f;
    const float x = (far ? 90.0f - r : r) * to_rad;
    const float sx = sin_small(x), cx = cos_small(x);
    float sr = far ? cx : sx, cr = far ? sx : cx;
    /* quadrant 1 turns (sr, cr) by 90 degrees, 2 by 180, 3 by both */
    if (quadrant & 1) {
        const float t = sr;
        sr = cr;
        cr = -t;
    }
    if (quadrant & 2) {
        sr = -sr;
        cr = -cr;
    }
    *s = sr;
    *c = cr;
}
