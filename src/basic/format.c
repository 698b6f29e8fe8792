/* format.c - number to text: the firmware's automatic format (PRINT and
 * STR$(x): ten significant digits, fixed between 1e-4 and 1e6), STR$ with
 * width/decimals/padding, and FORMAT$'s single C-style specification. */
#include "bas_int.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int bas_fmt_int(int64_t i, char *out)
{
    return sprintf(out, "%lld", (long long)i);
}

/* Drop trailing zeros of the fraction in s[0..n), and a bare '.'. */
static int strip_zeros(char *s, int n)
{
    if (!memchr(s, '.', (size_t)n))
        return n;
    while (n > 0 && s[n - 1] == '0')
        n--;
    if (n > 0 && s[n - 1] == '.')
        n--;
    s[n] = 0;
    return n;
}

int bas_fmt_float(double f, char *out)
{
    if (isnan(f)) /* [compat] the firmware's NaN text is undefined */
        return sprintf(out, "NaN");
    if (isinf(f))
        return sprintf(out, f > 0 ? "INF" : "-INF");
    if (f == 0)
        return sprintf(out, "0");
    double a = fabs(f);
    if (a >= 1e-4 && a < 1e6) {
        int e = (int)floor(log10(a));
        int n = sprintf(out, "%.*f", 9 - e, f);
        return strip_zeros(out, n);
    }
    char m[48];
    sprintf(m, "%.9e", f);
    char *e = strchr(m, 'e');
    int ml = (int)(e - m);
    char mant[40];
    memcpy(mant, m, (size_t)ml);
    mant[ml] = 0;
    ml = strip_zeros(mant, ml);
    return sprintf(out, "%s%s", mant, e);
}

/* STR$(x, m, d, c$): m = minimum characters before the point (negative:
 * also force a '+'), d = decimals (0 none, negative: scientific with |d|
 * mantissa decimals), pad = padding byte. have_d: d was given. */
int bas_fmt_str(bas_vm *vm, const val *x, int m, int d, int pad, int have_d,
                char *out)
{
    char body[400];
    int n;
    int force_plus = m < 0;
    if (m < 0)
        m = -m;
    if (!have_d) {
        n = x->t == T_INT ? bas_fmt_int(x->i, body) : bas_fmt_float(x->f, body);
    } else if (d == 0) {
        if (x->t == T_INT)
            n = bas_fmt_int(x->i, body);
        else
            n = snprintf(body, sizeof body, "%.0f", round(x->f));
    } else if (d > 0) {
        if (x->t == T_INT) {
            n = bas_fmt_int(x->i, body);
            body[n++] = '.';
            for (int k = 0; k < d; k++)
                body[n++] = '0';
            body[n] = 0;
        } else {
            n = snprintf(body, sizeof body, "%.*f", d, x->f);
        }
    } else {
        double f = x->t == T_INT ? (double)x->i : x->f;
        n = snprintf(body, sizeof body, "%.*e", -d, f);
    }
    if (n >= (int)sizeof body)
        n = (int)sizeof body - 1;
    const char *digits = body;
    char sign = 0;
    if (body[0] == '-') {
        sign = '-';
        digits++;
        n--;
    } else if (force_plus) {
        sign = '+';
    }
    int before = 0;
    while (before < n && digits[before] != '.' && digits[before] != 'e')
        before++;
    int have = before + (sign != 0);
    int padn = m > have ? m - have : 0;
    if (have + padn + (n - before) > MAXSTR)
        bas_raise(vm, "String too long");
    int o = 0;
    if (pad == '0') {
        if (sign)
            out[o++] = sign;
        for (int k = 0; k < padn; k++)
            out[o++] = '0';
    } else {
        for (int k = 0; k < padn; k++)
            out[o++] = (char)pad;
        if (sign)
            out[o++] = sign;
    }
    memcpy(out + o, digits, (size_t)n);
    o += n;
    return o;
}

/* FORMAT$: the format string is checked as the firmware checks it (one '%';
 * inside the specification only digits, + - . and space until one of
 * g G f e E l ends it), then the number is rendered by the C library, whose
 * %e/%f/%g agree with the firmware's own renderer; precision defaults to 4
 * (the manual, and the 6.03 code: FORMAT$(1000000, "%e") = "1.0000e+06"). */
int bas_fmt_format(bas_vm *vm, double x, const uint8_t *fmt, int n, char *out)
{
    int inspec = 0, pct = -1;
    for (int i = 0; i < n && fmt[i]; i++) {
        int c = fmt[i];
        if (c == '%') {
            if (++inspec > 1)
                bas_raise(vm, "Only one format specifier (%) allowed");
            pct = i;
            continue;
        }
        if (inspec == 1 && strchr("gGfeEl", c)) {
            inspec++;
            continue;
        }
        if (inspec == 1 && !((c >= '0' && c <= '9') || c == '+' || c == '-' ||
                             c == '.' || c == ' '))
            bas_raise(vm, "Illegal character in format specification");
    }
    if (inspec != 2)
        bas_raise(vm, "Format specification not found");
    const uint8_t *z = memchr(fmt, 0, (size_t)n);
    if (z)
        n = (int)(z - fmt);
    char spec[40];
    int s = 0, i = pct + 1;
    spec[s++] = '%';
    while (i < n && strchr("-+ 0", fmt[i])) {
        if (s < 8)
            spec[s++] = (char)fmt[i];
        i++;
    }
    int width = 0, prec = 4;
    while (i < n && fmt[i] >= '0' && fmt[i] <= '9') {
        if (width < 1000)
            width = width * 10 + (fmt[i] - '0');
        i++;
    }
    if (i < n && fmt[i] == '.') {
        i++;
        prec = 0;
        while (i < n && fmt[i] >= '0' && fmt[i] <= '9') {
            if (prec < 1000)
                prec = prec * 10 + (fmt[i] - '0');
            i++;
        }
    }
    while (i < n && (fmt[i] == 'l' || fmt[i] == 'L' || fmt[i] == 'h'))
        i++;
    int type = i < n ? fmt[i] : 0;
    if (i < n)
        i++; /* the conversion letter; what follows is literal text */
    if (!strchr("eEgG", type) || type == 0)
        type = 'f';
    if (prec > 30)
        prec = 30;
    if (width > 250)
        width = 250;
    s += sprintf(spec + s, "%d.%d%c", width, prec, type);
    char num[400];
    int nl = snprintf(num, sizeof num, spec, x);
    int tail = n - i;
    if (pct + nl + tail > MAXSTR)
        bas_raise(vm, "String too long");
    memcpy(out, fmt, (size_t)pct);
    memcpy(out + pct, num, (size_t)nl);
    memcpy(out + pct + nl, fmt + i, (size_t)tail);
    return pct + nl + tail;
}

int bas_format_number(bas_value v, char *out)
{
    return v.type == BAS_INTEGER ? bas_fmt_int(v.i, out) : bas_fmt_float(v.f, out);
}
