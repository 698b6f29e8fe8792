/* Firmware stand-in, variables: the registry the tests fill, findvar() and
 * the integer/string array parsers, following the firmware's behaviour
 * (core/MMBasic.c findvar, core/MATHS.c parseintegerarray and
 * parsestringarray in UKTailwind/PicoMite 6.03; OPTION BASE 0). */
#include "MMBasic_Includes.h"
#include "standin.h"
#include "standin_internal.h"

#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_VARS 32
#define MAX_MEMBERS 8

typedef struct member {
    char name[40];
    int type, offset;
} member;

typedef struct var {
    char name[40];     /* as registered, with suffix */
    int type;          /* T_NBR, T_INT, T_STR or T_STRUCT */
    int dims[MAXDIM];  /* upper bounds (OPTION BASE 0); all 0: a scalar */
    int length;        /* strings: declared LENGTH */
    int struct_size;   /* structures: bytes an element */
    member members[MAX_MEMBERS];
    int nmembers;
    void *data;
} var;

static var vars[MAX_VARS];
static int nvars;
static struct s_vartbl table[MAX_VARS];
struct s_vartbl *g_vartbl = table;
int g_VarIndex;
int g_StructMemberType;

void standin_forget_vars(void)
{
    for (int i = 0; i < nvars; i++)
        free(vars[i].data);
    memset(vars, 0, sizeof vars);
    memset(table, 0, sizeof table);
    nvars = 0;
    g_VarIndex = 0;
    g_StructMemberType = 0;
}

static var *add_var(const char *name, int type, int count, size_t bytes)
{
    if (nvars == MAX_VARS || strlen(name) >= sizeof vars[0].name) {
        fprintf(stderr, "standin: cannot register %s\n", name);
        abort();
    }
    var *v = &vars[nvars];
    snprintf(v->name, sizeof v->name, "%s", name);
    /* DIM a(0) is "Dimensions" under OPTION BASE 0 (MMBasic.c: a bound
     * must exceed the base), so an array has at least 2 elements */
    if (count == 1 || count < 0) {
        fprintf(stderr, "standin: %s: the firmware has no %d-element array\n", name, count);
        abort();
    }
    v->type = type;
    if (count > 0)
        v->dims[0] = count - 1;
    v->data = calloc(1, bytes ? bytes : 1);
    if (!v->data)
        abort();
    table[nvars].type = (unsigned char)type;
    table[nvars].val.s = v->data;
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

void standin_int_array(const char *name, const int64_t *values, int count)
{
    size_t bytes = (size_t)count * sizeof(int64_t);
    memcpy(add_var(name, T_INT, count, bytes)->data, values, bytes);
}

void standin_int_array_2d(const char *name, const int64_t *values, int n0, int n1)
{
    size_t bytes = (size_t)n0 * (size_t)n1 * sizeof(int64_t);
    var *v = add_var(name, T_INT, n0, bytes);
    v->dims[1] = n1 - 1;
    memcpy(v->data, values, bytes);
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

unsigned char *standin_struct_array(const char *name, int count, int size)
{
    var *v = add_var(name, T_STRUCT, count, (size_t)count * (size_t)size);
    v->struct_size = size;
    return v->data;
}

void standin_struct_member(const char *array, const char *name, int type,
                           int offset)
{
    for (int i = 0; i < nvars; i++) {
        var *v = &vars[i];
        if (v->type == T_STRUCT && strcmp(v->name, array) == 0 &&
            v->nmembers < MAX_MEMBERS && offset >= 0 && offset < v->struct_size) {
            member *m = &v->members[v->nmembers++];
            snprintf(m->name, sizeof m->name, "%s", name);
            m->type = type;
            m->offset = offset;
            return;
        }
    }
    fprintf(stderr, "standin: cannot add member %s to %s\n", name, array);
    abort();
}

/* ---- names ----------------------------------------------------------------- */
static int same_name(const char *a, const char *b)
{
    while (*a && toupper((unsigned char)*a) == toupper((unsigned char)*b)) {
        a++;
        b++;
    }
    return !*a && !*b;
}

static int lookup(const char *name)
{
    for (int i = 0; i < nvars; i++)
        if (same_name(vars[i].name, name))
            return i;
    return -1;
}

/* Reads a name with its optional suffix at p into out; returns the text
 * after it, or NULL when p does not start with a name. */
unsigned char *standin_read_name(unsigned char *p, char *out, size_t cap)
{
    size_t n = 0;
    if (!isalpha(*p) && *p != '_')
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

/* findvar's message for a missing variable names it in upper case without
 * its suffix (core/MMBasic.c findvar: "Cannot find $" under V_NOFIND_ERR,
 * else "$ is not declared"). */
static void missing(const char *name, int action)
{
    char upper[40];
    size_t n = 0;
    for (; name[n] && n + 1 < sizeof upper; n++)
        upper[n] = (char)toupper((unsigned char)name[n]);
    upper[n] = '\0';
    if (n && strchr("%!$", upper[n - 1]))
        upper[n - 1] = '\0';
    error(action & V_NOFIND_ERR ? "Cannot find $" : "$ is not declared", upper);
}

int standin_scalar(const char *name, int *type, void **data)
{
    int k = lookup(name);
    if (k < 0)
        missing(name, 0);
    if (vars[k].dims[0] != 0)
        error("Array dimensions");
    *type = vars[k].type;
    *data = vars[k].data;
    return k;
}

/* ---- findvar ----------------------------------------------------------------- */
/* Which reference findvar resolved last: whether it had empty brackets. */
static int last_empty;

void *findvar(unsigned char *p, int action)
{
    char name[40];
    g_StructMemberType = 0;
    unsigned char *q = standin_read_name(standin_skip_blanks(p), name, sizeof name);
    if (!q)
        error("Variable name");
    /* s.m on a scalar structure: '.' is a name character, so split it */
    char *dot = strchr(name, '.');
    char member_name[40] = "";
    if (dot && lookup(name) < 0) {
        snprintf(member_name, sizeof member_name, "%s", dot + 1);
        *dot = '\0';
    }
    q = standin_skip_blanks(q);
    int empty = 0;
    long index = -1;
    if (*q == '(') {
        q = standin_skip_blanks(q + 1);
        if (*q == ')') {
            if (!(action & V_EMPTY_OK))
                SyntaxError();
            empty = 1;
        } else {
            /* [stand-in] an index is one decimal literal */
            char *end;
            index = strtol((char *)q, &end, 10);
            if (end == (char *)q || index < 0)
                SyntaxError();
            q = standin_skip_blanks((unsigned char *)end);
            if (*q != ')')
                SyntaxError();
        }
        q = standin_skip_blanks(q + 1);
    }
    if (*q == '.' && !member_name[0]) {
        q = standin_read_name(q + 1, member_name, sizeof member_name);
        if (!q)
            SyntaxError();
    }
    if (*standin_skip_blanks(q))
        SyntaxError();
    int k = lookup(name);
    if (k < 0)
        missing(name, action);
    var *v = &vars[k];
    /* a scalar is named without brackets, an array with them */
    if ((empty || index >= 0) ? v->dims[0] == 0 : v->dims[0] != 0)
        error("Array dimensions");
    if (index >= 0 && (v->dims[1] != 0 || index > v->dims[0]))
        error("Index out of bounds");
    g_VarIndex = k;
    last_empty = empty;
    unsigned char *base = v->data;
    if (index >= 0) {
        size_t size = v->type == T_STRUCT ? (size_t)v->struct_size
                      : v->type == T_STR  ? (size_t)v->length + 1
                                          : 8;
        base += (size_t)index * size;
    }
    if (member_name[0]) {
        if (v->type != T_STRUCT)
            SyntaxError();
        for (int i = 0; i < v->nmembers; i++) {
            if (same_name(v->members[i].name, member_name)) {
                g_StructMemberType = v->members[i].type;
                return base + v->members[i].offset;
            }
        }
        error("Member not found");
    }
    return base;
}

/* ---- the array parsers --------------------------------------------------------- */
/* Elements of an array from its upper bounds (OPTION BASE 0). */
static int elements(const int *dims)
{
    int card = 1;
    for (int i = 0; i < MAXDIM; i++)
        card *= dims[i] + 1;
    return card;
}

/* The checks both parsers make after the type check (core/MATHS.c): the
 * variable must have been named with empty brackets (the firmware compares
 * findvar's pointer with the array's data), then the dimension count. */
static int shape(var *v, int argno, int dimensions, int *dims, const char *what)
{
    if (dims != NULL)
        memcpy(dims, v->dims, MAXDIM * sizeof(int));
    else
        dims = v->dims;
    if (!last_empty)
        SyntaxError();
    if (dimensions == 1 && (dims[0] <= 0 || dims[1] > 0))
        error("Argument % must be a 1D $ array", argno, what);
    if (dimensions == 2 && (dims[0] <= 0 || dims[1] <= 0 || dims[2] > 0))
        error("Argument % must be a 2D $ array", argno, what);
    return elements(dims);
}

int parseintegerarray(unsigned char *tp, int64_t **a1int, int argno,
                      int dimensions, int *dims, bool ConstantNotAllowed,
                      int *stride)
{
    (void)ConstantNotAllowed; /* the stand-in has no constant arrays */
    if (stride)
        *stride = (int)sizeof(int64_t);
    void *data = findvar(tp, V_FIND | V_EMPTY_OK | V_NOFIND_ERR);
    var *v = &vars[g_VarIndex];
    if (v->type == T_STRUCT && g_StructMemberType != 0) {
        /* a member of a structure array: element i at data + i * size;
         * neither dims nor the dimension count are looked at */
        if (stride == NULL)
            error("Struct member arrays not supported for this command");
        if (!(g_StructMemberType & T_INT))
            error("Argument % must be an integer array", argno);
        *stride = v->struct_size;
        *a1int = data;
        return elements(v->dims);
    }
    if (!(v->type & T_INT))
        error("Argument % must be an integer array", argno);
    *a1int = data;
    return shape(v, argno, dimensions, dims, "integer point");
}

int parsestringarray(unsigned char *tp, unsigned char **a1str, int argno,
                     int dimensions, int *dims, bool ConstantNotAllowed,
                     unsigned char *length)
{
    (void)ConstantNotAllowed;
    void *data = findvar(tp, V_FIND | V_EMPTY_OK | V_NOFIND_ERR);
    var *v = &vars[g_VarIndex];
    /* a structure's string member is not a string array here */
    if (!(v->type & T_STR))
        error("Argument % must be a string array", argno);
    *length = (unsigned char)v->length;
    *a1str = data;
    return shape(v, argno, dimensions, dims, "string");
}
