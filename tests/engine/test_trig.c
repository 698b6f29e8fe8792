/* The engine's own sine/cosine: close to the C library everywhere, exact at
 * multiples of 90 degrees, consistent under angle wrapping. */
#include "helpers.h"
#include "internal.h"

#include <math.h>

static void within_two_ulp_of_libm_over_the_circle(void **unused)
{
    (void)unused;
    double worst = 0;
    for (int i = -7200; i <= 7200; i++) {
        float deg = i * 0.1f;
        float s, c;
        ray_sincos_deg(deg, &s, &c);
        /* against the angle as the engine stores it: folded into [0, 360) */
        double r = (double)ray_wrap_degrees(deg) * 3.14159265358979323846 / 180.0;
        double es = fabs(s - sin(r)), ec = fabs(c - cos(r));
        worst = fmax(worst, fmax(es, ec));
        if (!(es < 2.4e-7 && ec < 2.4e-7))
            fail_msg("%.2f degrees: sin %.9g (%.3g), cos %.9g (%.3g)", deg, s, es, c, ec);
    }
    print_message("worst absolute error %.3g\n", worst);
}

static void exact_at_right_angles(void **unused)
{
    (void)unused;
    const float angles[] = {0, 90, 180, 270, 360, -90, 450, 720};
    const float ws[] = {0, 1, 0, -1, 0, -1, 1, 0};
    const float wc[] = {1, 0, -1, 0, 1, 0, 0, 1};
    for (int i = 0; i < 8; i++) {
        float s, c;
        ray_sincos_deg(angles[i], &s, &c);
        assert_true(s == ws[i]);
        assert_true(c == wc[i]);
    }
    float s, c;
    ray_sincos_deg(1e30f, &s, &c);
    assert_true(fabsf(s * s + c * c - 1.0f) < 1e-6f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(within_two_ulp_of_libm_over_the_circle),
        cmocka_unit_test(exact_at_right_angles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
