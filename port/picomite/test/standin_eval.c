/* Firmware stand-in, values: evaluate() over numeric and string literals,
 * unary signs, brackets and registered scalars; getint/getnumber; findvar and
 * the integer/string array parsers over arrays registered by the test. */
#include "MMBasic_Includes.h"
#include "standin.h"
#include "standin_internal.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the variable registry --------------------------------------------- */
#define MAX_VARS 32
#define MAXDIM 5

typedef struct var {
    char name[40];     /* as registered, with suffix */
    int type;          /* T_NBR, T_INT or T_STR */
    int count;         /* array elements; 0 for a scalar */
    int stride;        /* integer arrays: what parseintegerarray reports */
    int length;        /* strings: declared LENGTH */
    void *data;        /* int64_t[], double[] or (length + 1)-byte strings */
} var;

static var vars[MAX_VARS];
static int nvars;
static struct s_vartbl table[MAX_VARS];
struct s_vartbl *g_vartbl = table;
int g_VarIndex;

void standin_forget_vars(void)
{
    for (int i = 0; i < nvars; i++)
        free(vars[i].data);
    memset(vars, 0, sizeof vars);
    memset(table, 0, sizeof table);
    nvars = 0;
    g_VarIndex = 0;
}

static var *add_var(const char *name, int type, int count, size_t bytes)
{
    if (nvars == MAX_VARS || strlen(name) >= sizeof vars[0].name) {
        fprintf(stderr, "standin: cannot register %s\n", name);
        abort();
    }
    var *v = &vars[nvars];
    snprintf(v->name, sizeof v->name, "%s", name);
    v->type = type;
    v->count = count;
    v->stride = 1;
    v->data = calloc(1, bytes ? bytes : 1);
    if (!v->data)
        abort();
    table[nvars].type = (unsigned char)type;
    nvars++;
    return v;
}

static void put_string(unsigned char *dst, const char *s, int length)
{
    size_t n = strlen(s);
    if (n > (size_t)length) {
        fprintf(stderr, "standin: \"%s\" longer than LENGTH %d\n", s, length);
        abort();
    }
    dst[0] = (unsigned char)n;
    memcpy(dst + 1, s, n);
}

void standin_float_var(const char *name, double value)
{
    *(double *)add_var(name, T_NBR, 0, sizeof(double))->data = value;
}

void standin_int_var(const char *name, long long value)
{
    *(int64_t *)add_var(name, T_INT, 0, sizeof(int64_t))->data = value;
}

void standin_str_var(const char *name, const char *value)
{
    var *v = add_var(name, T_STR, 0, STRINGSIZE);
    v->length = STRINGSIZE - 1;
    put_string(v->data, value, v->length);
}

void standin_int_array(const char *name, const int64_t *values, int count,
                       int stride)
{
    size_t n = (size_t)count * (size_t)stride;
    var *v = add_var(name, T_INT, count, n * sizeof(int64_t));
    v->stride = stride;
    memcpy(v->data, values, n * sizeof(int64_t));
}

void standin_str_array(const char *name, const char *const *values, int count,
                       int length)
{
    var *v = add_var(name, T_STR, count, (size_t)count * (size_t)(length + 1));
    v->length = length;
    for (int i = 0; i < count; i++)
        put_string((unsigned char *)v->data + (size_t)i * (size_t)(length + 1),
                   values[i], length);
}

void standin_float_array(const char *name, const double *values, int count)
{
    var *v = add_var(name, T_NBR, count, (size_t)count * sizeof(double));
    memcpy(v->data, values, (size_t)count * sizeof(double));
}

/* Reads a name with its optional suffix at p into out; returns the text
 * after it, or NULL when p does not start with a name. */
static unsigned char *read_name(unsigned char *p, char *out, size_t cap)
{
    size_t n = 0;
    if (!isalpha(*p))
        return NULL;
    while (standin_is_name_char(*p) || *p == '%' || *p == '!' || *p == '$') {
        int suffix = *p == '%' || *p == '!' || *p == '$';
        if (n + 1 < cap)
            out[n++] = (char)*p;
        p++;
        if (suffix)
            break;
    }
    out[n] = '\0';
    return p;
}

static int lookup(const char *name)
{
    for (int i = 0; i < nvars; i++) {
        const char *a = vars[i].name, *b = name;
        while (*a && toupper((unsigned char)*a) == toupper((unsigned char)*b)) {
            a++;
            b++;
        }
        if (!*a && !*b)
            return i;
    }
    return -1;
}

/* MMBasic reports a missing variable by its upper-case name without suffix. */
static void not_declared(const char *name)
{
    char upper[40];
    size_t n = 0;
    for (; name[n] && n + 1 < sizeof upper; n++)
        upper[n] = (char)toupper((unsigned char)name[n]);
    upper[n] = '\0';
    if (n && strchr("%!$", upper[n - 1]))
        upper[n - 1] = '\0';
    error("$ is not declared", upper);
}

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
    unsigned char *q = read_name(p, name, sizeof name);
    if (!q || *standin_skip_blanks(q) == '(')
        SyntaxError();
    int k = lookup(name);
    if (k < 0 || vars[k].count)
        not_declared(name);
    v->type = vars[k].type;
    if (v->type == T_NBR)
        v->f = *(double *)vars[k].data;
    else if (v->type == T_INT)
        v->i = *(int64_t *)vars[k].data;
    else
        v->s = vars[k].data;
    return q;
}

static unsigned char *expression(unsigned char *p, value *v)
{
    memset(v, 0, sizeof *v);
    return primary(p, v);
}

/* The firmware's float-to-integer conversion: rounds half away from zero. */
static long long to_integer(double f)
{
    if (!(f > -9.2e18 && f < 9.2e18))
        error("Number too large");
    return (long long)(f >= 0 ? f + 0.5 : f - 0.5);
}

/* [stand-in] the whole argument must be one expression: the argument texts
 * come from getcsargs, so anything left over is junk. */
unsigned char *evaluate(unsigned char *p, MMFLOAT *fa, long long int *ia,
                        unsigned char **sa, int *ta, int noerror)
{
    value v;
    p = standin_skip_blanks(expression(p, &v));
    if (*p)
        error("Expression syntax");
    int want = *ta;
    if (want == T_STR && v.type != T_STR && !noerror)
        error("Expected a string");
    if ((want == T_NBR || want == T_INT) && v.type == T_STR && !noerror)
        error("Expected a number");
    if (want == T_NBR && v.type == T_INT) {
        v.type = T_NBR;
        v.f = (double)v.i;
    } else if (want == T_INT && v.type == T_NBR) {
        v.type = T_INT;
        v.i = to_integer(v.f);
    }
    *ta = v.type;
    if (v.type == T_NBR)
        *fa = v.f;
    else if (v.type == T_INT)
        *ia = v.i;
    else
        *sa = v.s;
    return p;
}

long long int getint(unsigned char *p, long long int min, long long int max)
{
    MMFLOAT f;
    long long int i = 0;
    unsigned char *s;
    int t = T_INT;
    evaluate(p, &f, &i, &s, &t, 0);
    if (i < min || i > max)
        error("% is invalid (valid is % to %)", (int)i, (int)min, (int)max);
    return i;
}

MMFLOAT getnumber(unsigned char *p)
{
    MMFLOAT f = 0;
    long long int i;
    unsigned char *s;
    int t = T_NBR;
    evaluate(p, &f, &i, &s, &t, 0);
    return f;
}

/* ---- findvar and the array parsers -------------------------------------- */
void *findvar(unsigned char *p, int action)
{
    char name[40];
    unsigned char *q = read_name(standin_skip_blanks(p), name, sizeof name);
    if (!q)
        error("Invalid variable name");
    q = standin_skip_blanks(q);
    int brackets = 0;
    if (*q == '(') {
        q = standin_skip_blanks(q + 1);
        if (*q != ')' || !(action & V_EMPTY_OK))
            SyntaxError();
        brackets = 1;
        q++;
    }
    if (*standin_skip_blanks(q))
        SyntaxError();
    int k = lookup(name);
    if (k < 0) {
        if (action & V_NOFIND_ERR)
            not_declared(name);
        return NULL;
    }
    if (brackets && !vars[k].count)
        error("Array dimensions");
    g_VarIndex = k;
    return vars[k].data;
}

static var *array_arg(unsigned char *tp, int dimensions, int *dims)
{
    findvar(tp, V_FIND | V_EMPTY_OK | V_NOFIND_ERR);
    var *v = &vars[g_VarIndex];
    /* every registered array is one-dimensional */
    if (!v->count || dimensions != 1)
        error("Array dimensions");
    for (int d = 0; d < MAXDIM; d++)
        dims[d] = 0;
    dims[0] = v->count - 1;
    return v;
}

int parseintegerarray(unsigned char *tp, int64_t **a1int, int argno,
                      int dimensions, int *dims, bool ConstantNotAllowed,
                      int *stride)
{
    (void)ConstantNotAllowed; /* the stand-in has no constant arrays */
    var *v = array_arg(tp, dimensions, dims);
    if (v->type != T_INT)
        error("Argument % must be an integer array", argno);
    *a1int = v->data;
    *stride = v->stride;
    return v->count;
}

int parsestringarray(unsigned char *tp, unsigned char **a1str, int argno,
                     int dimensions, int *dims, bool ConstantNotAllowed,
                     unsigned char *length)
{
    (void)ConstantNotAllowed;
    var *v = array_arg(tp, dimensions, dims);
    if (v->type != T_STR)
        error("Argument % must be a string array", argno);
    *a1str = v->data;
    *length = (unsigned char)v->length;
    return v->count;
}
