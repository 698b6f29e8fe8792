/* lib_time.c - calendar functions over the program's clock (fn_misc.c):
 * DATETIME$(n | NOW), EPOCH(s$ | NOW), DAY$(s$ | NOW). Epoch numbers are
 * seconds since 1970-01-01 00:00:00 with no time zone, as the firmware's
 * gmtime/timegm use them. */
#include "lib.h"

#include <stdio.h>
#include <string.h>

static const char *const day_names[7] = {"Monday", "Tuesday", "Wednesday", "Thursday",
                                         "Friday", "Saturday", "Sunday"};

static int64_t floor_div(int64_t a, int64_t b)
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

static bas_value fn_datetime(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int64_t t;
    if (bas_arg_word(a, "NOW")) {
        if (!bas_arg_empty(a))
            bas_lib_syntax(vm);
        t = bas_clock_seconds(vm);
    } else {
        bas_arg_check(a, 1, 1);
        t = bas_arg_int(a, 0, INT64_MIN / 2, INT64_MAX / 2);
    }
    int64_t days = floor_div(t, 86400), sec = t - days * 86400;
    int y, m, d;
    bas_civil_from_days(days, &y, &m, &d);
    char buf[64];
    int n = snprintf(buf, sizeof buf, "%02d-%02d-%d %02d:%02d:%02d", d, m, y,
                     (int)(sec / 3600), (int)(sec / 60 % 60), (int)(sec % 60));
    return bas_lib_string(vm, buf, (size_t)n);
}

/* C atoi over s[b..e). */
static int atoi_n(const char *s, int b, int e)
{
    int neg = 0;
    long v = 0;
    while (b < e && s[b] == ' ')
        b++;
    if (b < e && (s[b] == '+' || s[b] == '-'))
        neg = s[b++] == '-';
    while (b < e && s[b] >= '0' && s[b] <= '9' && v < 100000000)
        v = v * 10 + (s[b++] - '0');
    return (int)(neg ? -v : v);
}

/* The six numbers of "dd-mm-yyyy hh:mm:ss" (any of - / space : between);
 * "Invalid syntax" unless there are exactly six fields. */
static void six_fields(bas_vm *vm, const char *s, size_t n, int *f)
{
    int k = 0, b = 0;
    for (int i = 0; i <= (int)n; i++) {
        if (i == (int)n || strchr("-/ :", s[i])) {
            if (k == 6)
                bas_lib_syntax(vm);
            f[k++] = atoi_n(s, b, i);
            b = i + 1;
        }
    }
    if (k != 6)
        bas_lib_syntax(vm);
}

static void fix_order(int *d, int *y)
{
    if (*d > 1000) {
        int t = *d;
        *d = *y;
        *y = t;
    }
    if (*y >= 0 && *y < 100)
        *y += 2000;
}

static bas_value fn_epoch(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "NOW")) {
        if (!bas_arg_empty(a))
            bas_lib_syntax(vm);
        return bas_int(bas_clock_seconds(vm));
    }
    bas_arg_check(a, 1, 1);
    size_t n;
    const char *s = bas_arg_str(a, 0, &n);
    int f[6];
    six_fields(vm, s, n, f);
    int d = f[0], m = f[1], y = f[2];
    fix_order(&d, &y);
    if (d < 1 || d > 31 || m < 1 || m > 12 || y < 1902 || y > 2999)
        bas_raise(vm, "Invalid date");
    if (f[3] < 0 || f[3] > 23 || f[4] < 0 || f[4] > 59 || f[5] < 0 || f[5] > 59)
        bas_raise(vm, "Invalid time");
    return bas_int(bas_days_from_civil(y, m, d) * 86400 + f[3] * 3600 + f[4] * 60 + f[5]);
}

static bas_value fn_day(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int64_t days;
    if (bas_arg_word(a, "NOW")) {
        if (!bas_arg_empty(a))
            bas_lib_syntax(vm);
        days = floor_div(bas_clock_seconds(vm), 86400);
    } else {
        bas_arg_check(a, 1, 1);
        size_t n;
        const char *s = bas_arg_str(a, 0, &n);
        int y, m, d;
        bas_parse_date(vm, (const uint8_t *)s, (int)n, &y, &m, &d);
        if (d < 1 || d > 31 || m < 1 || m > 12 || y < 1902 || y > 2999)
            bas_raise(vm, "Invalid date");
        /* an impossible day (31-02) rolls into the next month, as timegm
         * normalises it */
        days = bas_days_from_civil(y, m, 1) + d - 1;
    }
    /* 1970-01-01 was a Thursday (index 3) */
    int64_t w = ((days % 7) + 7 + 3) % 7;
    const char *name = day_names[w];
    return bas_string(name, strlen(name));
}

int bas_lib_time_register(bas_vm *vm)
{
    return bas_add_function(vm, "DATETIME$", fn_datetime, NULL, BAS_FN_BRACKETS) |
           bas_add_function(vm, "EPOCH", fn_epoch, NULL, BAS_FN_BRACKETS) |
           bas_add_function(vm, "DAY$", fn_day, NULL, BAS_FN_BRACKETS);
}
