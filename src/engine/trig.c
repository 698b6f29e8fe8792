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
    float sr, cr;
    if (r <= 45.0f) {
        sr = sin_small(r * to_rad);
        cr = cos_small(r * to_rad);
    } else {
        float q = 90.0f - r; /* exact for r in [45, 90] */
        sr = cos_small(q * to_rad);
        cr = sin_small(q * to_rad);
    }
    switch (quadrant) {
    case 0:
        *s = sr, *c = cr;
        break;
    case 1:
        *s = cr, *c = -sr;
        break;
    case 2:
        *s = -sr, *c = -cr;
        break;
    default:
        *s = -cr, *c = sr;
        break;
    }
}
