/* fn_misc.c - TIMER, DATE$, TIME$ (and setting them), MM.ERRNO and
 * MM.ERRMSG$. The calendar is the host's plus an offset that DATE$ = and
 * TIME$ = adjust. */
#include "bas_int.h"

#include <stdio.h>
#include <string.h>

/* Days since 1970-01-01 of a proleptic Gregorian date. */
static int64_t days_from_civil(int64_t y, int m, int d)
{
    y -= m <= 2;
    int64_t era = (y >= 0 ? y : y - 399) / 400;
    int64_t yoe = y - era * 400;
    int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}

static void civil_from_days(int64_t z, int *y, int *m, int *d)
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
    return days_from_civil(t.year, t.month, t.day) * 86400 + t.hour * 3600 +
           t.minute * 60 + t.second;
}

void bas_date_text(bas_vm *vm, char *out, int date)
{
    int64_t s = host_seconds(vm) + vm->clock_offset_s;
    int64_t days = s >= 0 ? s / 86400 : (s - 86399) / 86400;
    int64_t sec = s - days * 86400;
    if (date) {
        int y, m, d;
        civil_from_days(days, &y, &m, &d);
        sprintf(out, "%02d-%02d-%04d", d, m, y);
    } else {
        sprintf(out, "%02d:%02d:%02d", (int)(sec / 3600), (int)(sec / 60 % 60),
                (int)(sec % 60));
    }
}

static int read_num(const uint8_t *s, int n, int *i, int *v)
{
    int k = 0;
    *v = 0;
    while (*i < n && s[*i] >= '0' && s[*i] <= '9' && k < 6) {
        *v = *v * 10 + (s[*i] - '0');
        (*i)++;
        k++;
    }
    return k;
}

/* DATE$ = "DD-MM-YY[YY]" (or '/') or "YYYY-MM-DD"; TIME$ = "HH[:MM[:SS]]" */
void bas_set_clock(bas_vm *vm, const uint8_t *s, int n, int date)
{
    int64_t now = host_seconds(vm) + vm->clock_offset_s;
    int64_t days = now >= 0 ? now / 86400 : (now - 86399) / 86400;
    int64_t sec = now - days * 86400;
    int i = 0, a, b, c;
    if (date) {
        int la = read_num(s, n, &i, &a);
        if (!la || i >= n || (s[i] != '-' && s[i] != '/'))
            bas_raise(vm, "Invalid date");
        i++;
        if (!read_num(s, n, &i, &b) || i >= n || (s[i] != '-' && s[i] != '/'))
            bas_raise(vm, "Invalid date");
        i++;
        int lc = read_num(s, n, &i, &c);
        if (!lc || i != n)
            bas_raise(vm, "Invalid date");
        int y, m, d;
        if (la == 4) {
            y = a;
            m = b;
            d = c;
        } else {
            d = a;
            m = b;
            y = lc <= 2 ? 2000 + c : c;
        }
        if (m < 1 || m > 12 || d < 1 || d > 31)
            bas_raise(vm, "Invalid date");
        days = days_from_civil(y, m, d);
    } else {
        if (!read_num(s, n, &i, &a))
            bas_raise(vm, "Invalid time");
        b = c = 0;
        if (i < n && s[i] == ':') {
            i++;
            if (!read_num(s, n, &i, &b))
                bas_raise(vm, "Invalid time");
            if (i < n && s[i] == ':') {
                i++;
                if (!read_num(s, n, &i, &c))
                    bas_raise(vm, "Invalid time");
            }
        }
        if (i != n || a > 23 || b > 59 || c > 59)
            bas_raise(vm, "Invalid time");
        sec = a * 3600 + b * 60 + c;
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
