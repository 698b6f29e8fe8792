/* test_format.c - the number formatter against the spec's table (3.8) and
 * the STR$ / FORMAT$ examples (6.2). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "bas_int.h"

static void expect_float(double f, const char *want)
{
    char buf[64];
    int n = bas_fmt_float(f, buf);
    assert_int_equal(n, (int)strlen(want));
    assert_string_equal(buf, want);
}

static void auto_format_matches_spec_table(void **state)
{
    (void)state;
    expect_float(10.0 / 4, "2.5");
    expect_float(1.0 / 3, "0.3333333333");
    expect_float(3.141592653589793, "3.141592654");
    expect_float(2.0, "2");
    expect_float(0.1 + 0.2, "0.3");
    expect_float(123456.7, "123456.7");
    expect_float(1234567.0, "1.234567e+06");
    expect_float(0.00001, "1e-05");
}

static void auto_format_edges(void **state)
{
    (void)state;
    expect_float(0.0, "0");
    expect_float(-0.0, "0");
    expect_float(0.0001, "0.0001");
    expect_float(999999.0, "999999");
    expect_float(1e6, "1e+06");
    expect_float(-2.5, "-2.5");
    expect_float(1e100, "1e+100");
    expect_float(-1.2345e-5, "-1.2345e-05");
    expect_float(1.0 / 0.0, "INF");
    expect_float(-1.0 / 0.0, "-INF");
}

static void integers_print_all_digits(void **state)
{
    (void)state;
    char buf[32];
    bas_fmt_int(INT64_MIN, buf);
    assert_string_equal(buf, "-9223372036854775808");
    bas_fmt_int(1234567, buf);
    assert_string_equal(buf, "1234567");
}

static void expect_str(bas_vm *vm, double f, int isint, int m, int d, int pad, int have_d, const char *want)
{
    val x;
    memset(&x, 0, sizeof x);
    x.t = isint ? T_INT : T_FLT;
    x.i = (int64_t)f;
    x.f = f;
    char buf[300];
    int n = bas_fmt_str(vm, &x, m, d, pad, have_d, buf);
    buf[n] = 0;
    assert_string_equal(buf, want);
}

static void str_options_match_spec_examples(void **state)
{
    (void)state;
    bas_vm *vm = bas_new(NULL);
    expect_str(vm, 123.456, 0, 6, 0, ' ', 0, "   123.456");
    expect_str(vm, 123.456, 0, -6, 0, ' ', 0, "  +123.456");
    expect_str(vm, -123.456, 0, 6, 5, ' ', 1, "  -123.45600");
    expect_str(vm, 53, 1, 6, 2, '*', 1, "****53.00");
    expect_str(vm, 3.7, 0, 0, 0, ' ', 1, "4");
    expect_str(vm, -5, 1, 4, 0, '0', 1, "-005");
    bas_free(vm);
}

static void expect_fmt(bas_vm *vm, double x, const char *fmt, const char *want)
{
    char buf[300];
    int n = bas_fmt_format(vm, x, (const uint8_t *)fmt, (int)strlen(fmt), buf);
    buf[n] = 0;
    assert_string_equal(buf, want);
}

static void format_defaults_to_four_digits(void **state)
{
    (void)state;
    bas_vm *vm = bas_new(NULL);
    expect_fmt(vm, 45, "%g", "45");
    expect_fmt(vm, 3.141592653589793, "%g", "3.142");
    expect_fmt(vm, 3.141592653589793, "%8.3f", "   3.142");
    expect_fmt(vm, 2.5, "x=%f;", "x=2.5000;");
    expect_fmt(vm, 1234.5, "%E", "1.2345E+03");
    bas_free(vm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(auto_format_matches_spec_table),
        cmocka_unit_test(auto_format_edges),
        cmocka_unit_test(integers_print_all_digits),
        cmocka_unit_test(str_options_match_spec_examples),
        cmocka_unit_test(format_defaults_to_four_digits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
