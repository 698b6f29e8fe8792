/* fn_misc.c - TIMER, DATE$, TIME$ (and setting them), MM.ERRNO and
 * MM.ERRMSG$. The calendar is the host's plus an offset that DATE$ = and
 * TIME$ = adjust. */
#include "bas_int.h"
#include "lib.h"

#include <stdio.h>
#include <string.h>

/* Days since 1970-01-01 of a proleptic Gregorian date. */
int64_t bas_days_from_civil(int64_t y, int m, int d)
{
    y -= m <= 2;
    int64_t era = (y >= 0 ? y : y - 399) / 400;
    int64_t yoe = y - era * 400;
    int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}

void bas_civil_from_days(int64_t z, int *y, int *m, int *d)
{
    z += 719468;
    int64_t era = (z >= 0 ? z : z - 146096) / 146097;
    int64_t doe = z - era * 146097;
    int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    int64_t mp = (5 * doy + 2) / 153;
    *d = (int)(doy - (153 * mp + 2) / 5 + 1);
    *m = (int)(mp < 10 ? mp + 3 : mp - 9);
    *y = (int)(yoe + era * 400 + (*m <= 2));
}

static int64_t host_seconds(bas_vm *vm)
{
    bas_datetime t;
    if (vm->host.calendar)
        vm->host.calendar(vm->host.ctx, &t);
    else
        bas_default_calendar(&t);
    return bas_days_from_civil(t.year, t.month, t.day) * 86400 + t.hour * 3600 +
           t.minute * 60 + t.second;
}

void bas_date_text(bas_vm *vm, char *out, int date)
{
    int64_t s = host_seconds(vm) + vm->clock_offset_s;
    int64_t days = s >= 0 ? s / 86400 : (s - 86399) / 86400;
    int64_t sec = s - days * 86400;
    if (date) {
        int y, m, d;
        bas_civil_from_days(days, &y, &m, &d);
        sprintf(out, "%02d-%02d-%04d", d, m, y);
    } else {
        sprintf(out, "%02d:%02d:%02d", (int)(sec / 3600), (int)(sec / 60 % 60),
                (int)(sec % 60));
    }
}

int64_t bas_clock_seconds(bas_vm *vm)
{
    return host_seconds(vm) + vm->clock_offset_s;
}

/* The C library's atoi over s[0..n): spaces, a sign, digits; 0 if none. */
static int field_atoi(const uint8_t *s, int n)
{
    int i = 0, neg = 0;
    long v = 0;
    while (i < n && (s[i] == ' ' || (s[i] >= 9 && s[i] <= 13)))
        i++;
    if (i < n && (s[i] == '+' || s[i] == '-'))
        neg = s[i++] == '-';
    while (i < n && s[i] >= '0' && s[i] <= '9' && v < 100000000)
        v = v * 10 + (s[i++] - '0');
    return (int)(neg ? -v : v);
}

/* Split s[0..n) at any byte of delims into at most max fields; returns the
 * field count, or max + 1 when there are more. */
static int split_fields(const uint8_t *s, int n, const char *delims, int max,
                        int *st, int *len)
{
    int k = 0, b = 0;
    for (int i = 0; i <= n; i++) {
        if (i == n || strchr(delims, s[i])) {
            if (k == max)
                return max + 1;
            st[k] = b;
            len[k++] = i - b;
            b = i + 1;
        }
    }
    return k;
}

int bas_parse_date(bas_vm *vm, const uint8_t *s, int n, int *y, int *m, int *d)
{
    int st[4], ln[4];
    if (split_fields(s, n, "-/", 3, st, ln) != 3)
        bas_raise(vm, "Invalid syntax");
    *d = field_atoi(s + st[0], ln[0]);
    *m = field_atoi(s + st[1], ln[1]);
    *y = field_atoi(s + st[2], ln[2]);
    if (*d > 1000) { /* YYYY-MM-DD */
        int t = *d;
        *d = *y;
        *y = t;
    }
    if (*y >= 0 && *y < 100)
        *y += 2000;
    return 0;
}

static int leap(int y)
{
    return y % 400 == 0 || (y % 4 == 0 && y % 100 != 0);
}

/* DATE$ = "DD-MM-YY[YY]" or "YYYY-MM-DD" ('-' or '/'), checked as the
 * firmware checks it; TIME$ = "H[:M[:S]]" or a number of seconds to move
 * the clock by. */
void bas_set_clock(bas_vm *vm, const val *v, int date)
{
    int64_t now = bas_clock_seconds(vm);
    int64_t days = now >= 0 ? now / 86400 : (now - 86399) / 86400;
    int64_t sec = now - days * 86400;
    if (date) {
        if (v->t != T_STR)
            bas_raise(vm, "Expected a string");
        int y, m, d;
        bas_parse_date(vm, v->s, v->n, &y, &m, &d);
        static const uint8_t mdays[13] = {0, 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
        if (y < 1900 || y > 9999)
            bas_raise(vm, "Year is not valid");
        if (m < 1 || m > 12)
            bas_raise(vm, "Month is not valid");
        if (d < 1 || (d > mdays[m] && !(m == 2 && d == 29 && leap(y))))
            bas_raise(vm, "Day is invalid");
        days = bas_days_from_civil(y, m, d);
    } else if (v->t == T_STR) {
        int st[4], ln[4];
        int k = split_fields(v->s, v->n, ":", 3, st, ln);
        if (k > 3)
            bas_raise(vm, "Invalid syntax");
        int h = field_atoi(v->s + st[0], ln[0]);
        int mi = k > 1 ? field_atoi(v->s + st[1], ln[1]) : 0;
        int se = k > 2 ? field_atoi(v->s + st[2], ln[2]) : 0;
        if (h < 0 || h > 23 || mi < 0 || mi > 59 || se < 0 || se > 59)
            bas_raise(vm, "Invalid time");
        sec = h * 3600 + mi * 60 + se;
    } else {
        /* a number: move the time of day by that many seconds, the date
         * staying as it is (the firmware keeps only the new hh:mm:ss) */
        int64_t off = bas_toint(vm, v) % 86400;
        sec = ((sec + off) % 86400 + 86400) % 86400;
    }
    vm->clock_offset_s += days * 86400 + sec - now;
}

void bas_fn_misc(bas_vm *vm, int fn, int *pc, val *out)
{
    (void)pc;
    char buf[32];
    switch (fn) {
    case FN_TIMER:
        out->t = T_FLT;
        out->f = bas_now_ms(vm) - vm->timer_base;
        return;
    case FN_DATE:
    case FN_TIME:
        bas_date_text(vm, buf, fn == FN_DATE);
        *out = bas_mkstr(vm, (const uint8_t *)buf, (int)strlen(buf));
        return;
    case FN_POS: /* the console's column, 1 at the start of a line */
        out->t = T_INT;
        out->i = vm->col + 1;
        return;
    case FN_ERRNO:
        out->t = T_INT;
        out->i = vm->errno_;
        return;
    case FN_ERRMSG:
        *out = bas_mkstr(vm, (const uint8_t *)vm->errmsg, (int)strlen(vm->errmsg));
        return;
    default:
        bas_raise(vm, "Syntax error");
    }
}
