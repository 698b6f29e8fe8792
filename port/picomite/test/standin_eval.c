/* Firmware stand-in, values: evaluate() over numeric and string literals,
 * unary signs, brackets and registered scalars; getint and getnumber
 * (core/MMBasic.c evaluate, getint, getnumber; FloatToInt64 in MMBasic.h). */
#include "MMBasic_Includes.h"
#include "standin.h"
#include "standin_internal.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- evaluate ------------------------------------------------------------ */
typedef struct value {
    int type;
    double f;
    long long i;
    unsigned char *s;
} value;

/* Length-prefixed string results live here until a few evaluations later,
 * the way the firmware keeps them in per-statement temporary memory. */
static unsigned char strings[8][STRINGSIZE];
static int next_string;

static unsigned char *expression(unsigned char *p, value *v);

static unsigned char *number(unsigned char *p, value *v)
{
    unsigned char *q = p;
    int is_float = 0;
    while (isdigit(*q))
        q++;
    if (*q == '.') {
        is_float = 1;
        q++;
        while (isdigit(*q))
            q++;
    }
    if ((*q == 'e' || *q == 'E') &&
        (isdigit(q[1]) || ((q[1] == '+' || q[1] == '-') && isdigit(q[2])))) {
        is_float = 1;
        q += 2;
        while (isdigit(*q))
            q++;
    }
    char text[64];
    size_t n = (size_t)(q - p);
    if (n == 0 || n >= sizeof text || (n == 1 && *p == '.'))
        SyntaxError();
    memcpy(text, p, n);
    text[n] = '\0';
    if (!is_float) {
        char *end;
        long long i = strtoll(text, &end, 10);
        if (i != LLONG_MAX) {
            v->type = T_INT;
            v->i = i;
            return q;
        }
    }
    v->type = T_NBR;
    v->f = strtod(text, NULL);
    return q;
}

static unsigned char *primary(unsigned char *p, value *v)
{
    p = standin_skip_blanks(p);
    if (*p == '-' || *p == '+') {
        int neg = *p == '-';
        p = primary(p + 1, v);
        if (v->type == T_STR)
            error("Expected a number");
        if (neg) {
            v->i = -v->i;
            v->f = -v->f;
        }
        return p;
    }
    if (*p == '(') {
        p = standin_skip_blanks(expression(p + 1, v));
        if (*p != ')')
            error("No closing bracket");
        return p + 1;
    }
    if (*p == '"') {
        unsigned char *s = strings[next_string];
        next_string = (next_string + 1) % 8;
        size_t n = 0;
        for (p++; *p && *p != '"'; p++) {
            if (n == STRINGSIZE - 1)
                error("String too long");
            s[1 + n++] = *p;
        }
        if (*p != '"')
            SyntaxError();
        s[0] = (unsigned char)n;
        v->type = T_STR;
        v->s = s;
        return p + 1;
    }
    if (isdigit(*p) || *p == '.')
        return number(p, v);
    char name[40];
    unsigned char *q = standin_read_name(p, name, sizeof name);
    if (!q || *standin_skip_blanks(q) == '(')
        SyntaxError();
    void *data;
    standin_scalar(name, &v->type, &data);
    if (v->type == T_NBR)
        v->f = *(double *)data;
    else if (v->type == T_INT)
        v->i = *(int64_t *)data;
    else if (v->type == T_STR)
        v->s = data;
    else
        SyntaxError();
    return q;
}

static unsigned char *expression(unsigned char *p, value *v)
{
    memset(v, 0, sizeof *v);
    return primary(p, v);
}

/* MMBasic.h FloatToInt64: outside the int64 range "Number too large";
 * beyond 2^52 (no fraction left) truncated, else rounded half away from
 * zero. */
static long long to_integer(double f)
{
    if (!(f >= -9223372036854775808.0 - 0.5 && f <= 9223372036854775807.0 + 0.5))
        error("Number too large");
    if (f < -4503599627370495.0 || f > 4503599627370495.0)
        return f >= 9223372036854775807.0 ? LLONG_MAX : (long long)f;
    return (long long)(f >= 0 ? f + 0.5 : f - 0.5);
}

/* MMBasic.c evaluate: the type checks, then (unless flags has E_NOERROR)
 * the check that the expression is followed by nothing, ',', ')' or '\''. */
unsigned char *evaluate(unsigned char *p, MMFLOAT *fa, long long int *ia,
                        unsigned char **sa, int *ta, int flags)
{
    value v;
    p = expression(p, &v);
    int want = *ta;
    if ((want & (T_NBR | T_INT)) && v.type == T_STR)
        error("Expected a number");
    if ((want & T_STR) && v.type != T_STR)
        error("Expected a string");
    if ((want & T_NBR) && v.type == T_INT)
        v.f = (double)v.i;
    if ((want & T_INT) && v.type == T_NBR)
        v.i = to_integer(v.f);
    *ta = v.type;
    *fa = v.f;
    *ia = v.i;
    *sa = v.s;
    if (!(flags & E_NOERROR)) {
        p = standin_skip_blanks(p);
        if (!(*p == '\0' || *p == ',' || *p == ')' || *p == '\''))
            error("Expression syntax");
    }
    return p;
}

/* MMBasic.c getint: the value and the bounds are printed as int64. */
long long int getint(unsigned char *p, long long int min, long long int max)
{
    MMFLOAT f = 0;
    long long int i = 0;
    unsigned char *s = NULL;
    int t = T_INT;
    evaluate(p, &f, &i, &s, &t, E_ERROR);
    if (t & T_NBR)
        i = to_integer(f);
    if (i < min || i > max)
        error("~ is invalid (valid is ~ to ~)", (int64_t)i, (int64_t)min, (int64_t)max);
    return i;
}

MMFLOAT getnumber(unsigned char *p)
{
    MMFLOAT f = 0;
    long long int i = 0;
    unsigned char *s = NULL;
    int t = T_NBR;
    evaluate(p, &f, &i, &s, &t, E_ERROR);
    return (t & T_INT) ? (MMFLOAT)i : f;
}
