/* calc.c - CALC and the calculator prompt of the firmware's CALCPROMPT
 * build (every RP2350 build has it): CALC expr prints the value (a number
 * as PRINT prints it, with its leading space when not negative; a string
 * as it is) and keeps a number in the float variable MM.ANSWER. At the
 * prompt a statement that can only be an expression is a CALC without the
 * word: one that starts with a number, "(" or ".5"; with an operator
 * (+ - * / \ ^ < >: MM.ANSWER is its left side, "*2" too when no program
 * file of that name is there); with a built-in function ("SIN(1)"); with
 * a variable followed by an operator or a word ("x * 2", "a AND b"). */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"

#include "bind_files.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static void cmd_calc(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    bas_arg_check(a, 1, 1);
    bas_value v = bas_arg_value(a, 0);
    if (v.type == BAS_STRING) {
        con_write(c, v.s, v.len);
        con_print(c, "\n");
        return;
    }
    double d = v.type == BAS_INTEGER ? (double)v.i : v.f;
    bas_var ans;
    if (!bas_global_var(vm, "MM.ANSWER", 9, &ans) &&
        bas_new_global_var(vm, "MM.ANSWER", 9, 'f', 0, &ans))
        bas_error(vm, "Not enough memory");
    if (ans.type == 'f' && ans.ndim == 0 && !ans.is_const)
        *(double *)ans.data = d;
    else if (ans.type == 'i' && ans.ndim == 0 && !ans.is_const)
        *(int64_t *)ans.data = (int64_t)d;
    else
        bas_error(vm, "MM.ANSWER is not a number variable");
    char buf[64];
    buf[0] = ' ';
    int neg = v.type == BAS_INTEGER ? v.i < 0 : v.f < 0;
    bas_format_number(v, buf + !neg);
    con_print(c, buf);
    con_print(c, "\n");
}

int con_calc_register(console *c)
{
    return bas_add_command(c->cfg.vm, "CALC", cmd_calc, c);
}

/* ---- the names at the start of a statement ----------------------------- */

typedef struct name_ent {
    char name[40];
    char kind; /* 'c' command (or a statement keyword), 'f' function */
    int bracket;
} name_ent;

typedef struct names {
    name_ent *e;
    size_t n, cap;
} names;

static void add_name(void *ctx, const char *name, char kind)
{
    names *t = ctx;
    if (t->n == t->cap) {
        size_t cap = t->cap ? t->cap * 2 : 512;
        name_ent *q = realloc(t->e, cap * sizeof *q);
        if (!q)
            return;
        t->e = q;
        t->cap = cap;
    }
    name_ent *e = &t->e[t->n];
    size_t i = 0;
    /* the first word only ("EXIT DO" is EXIT), without the bracket */
    while (name[i] && name[i] != ' ' && name[i] != '(' && i + 1 < sizeof e->name) {
        e->name[i] = (char)toupper((unsigned char)name[i]);
        i++;
    }
    e->name[i] = 0;
    e->bracket = name[i] == '(';
    e->kind = kind == 'f' ? 'f' : 'c';
    if (i)
        t->n++;
}

/* The kind of word w (n bytes): 'c', 'f' (*bracket: it takes one) or 0. A
 * command wins over a function of the same name (PRINT, not a value). */
static char kind_of(console *c, const char *w, size_t n, int *bracket)
{
    static names t;
    static bas_vm *for_vm;
    if (for_vm != c->cfg.vm) { /* the table of this VM's names, made once */
        free(t.e);
        memset(&t, 0, sizeof t);
        bas_list_names(c->cfg.vm, add_name, &t);
        for_vm = c->cfg.vm;
    }
    char k = 0;
    for (size_t i = 0; i < t.n; i++)
        if (strlen(t.e[i].name) == n && !strncasecmp(t.e[i].name, w, n)) {
            if (t.e[i].kind == 'c')
                return 'c';
            k = 'f';
            *bracket = t.e[i].bracket;
        }
    return k;
}

/* Does the program define SUB w? */
static int is_sub(const console *c, const char *w, size_t n)
{
    for (size_t i = 0; i < c->prog_len;) {
        const char *p = c->prog + i, *e = memchr(p, '\n', c->prog_len - i);
        size_t len = e ? (size_t)(e - p) : c->prog_len - i;
        i += len + 1;
        while (len && *p == ' ')
            p++, len--;
        if (len < 5 || strncasecmp(p, "SUB ", 4) != 0)
            continue;
        p += 4, len -= 4;
        while (len && *p == ' ')
            p++, len--;
        if (len >= n && !strncasecmp(p, w, n) &&
            (len == n || p[n] == ' ' || p[n] == '(' || p[n] == '\''))
            return 1;
    }
    return 0;
}

static int name_start(char ch)
{
    return isalpha((unsigned char)ch) || ch == '_';
}

static int name_char(char ch)
{
    return isalnum((unsigned char)ch) || ch == '_' || ch == '.';
}

static int op_char(char ch)
{
    return ch && strchr("+-*/\\^<>", ch) != NULL;
}

/* Is the statement s[0..n) one CALC takes? *ans: MM.ANSWER goes first. */
static int implied(console *c, const char *s, size_t n, int *ans)
{
    *ans = 0;
    if (!n)
        return 0;
    if (isdigit((unsigned char)s[0]) || s[0] == '(' ||
        (s[0] == '.' && n > 1 && isdigit((unsigned char)s[1])))
        return 1;
    if (op_char(s[0])) {
        *ans = 1;
        return 1;
    }
    if (!name_start(s[0]))
        return 0;
    size_t i = 0;
    while (i < n && name_char(s[i]))
        i++;
    size_t wl = i;
    if (i < n && strchr("$%!", s[i]))
        i++;
    int bracket = 0;
    char k = kind_of(c, s, wl + (wl < i), &bracket);
    if (!k && wl < i)
        k = kind_of(c, s, wl, &bracket);
    if (k == 'c')
        return 0;
    size_t j = i;
    while (j < n && s[j] == ' ')
        j++;
    if (k == 'f')
        return !bracket || (j < n && s[j] == '(');
    if (j < n && s[j] == ':') /* a label */
        return 0;
    if (j < n && s[j] == '(') { /* an array element: skip its subscripts */
        int depth = 0;
        for (; j < n; j++) {
            if (s[j] == '(')
                depth++;
            else if (s[j] == ')' && --depth == 0) {
                j++;
                break;
            }
        }
        while (j < n && s[j] == ' ')
            j++;
    }
    if (j >= n || s[j] == '=')
        return 0;
    if (is_sub(c, s, wl)) /* [compat] a SUB called with arguments stays a call */
        return 0;
    return op_char(s[j]) || isalpha((unsigned char)s[j]);
}

int con_calc_implied(console *c, const char *in, char *out, size_t cap)
{
    size_t n = strlen(in), o = 0;
    int changed = 0, in_str = 0;
    size_t st = 0;
    for (size_t i = 0; i <= n; i++) {
        if (i < n && in[i] == '"')
            in_str = !in_str;
        int comment = i < n && in[i] == '\'' && !in_str;
        if (i < n && !comment && (in[i] != ':' || in_str))
            continue;
        /* a statement [st, i) */
        size_t a = st;
        while (a < i && in[a] == ' ')
            a++;
        int ans;
        const char *ins = NULL;
        if (implied(c, in + a, i - a, &ans)) {
            ins = ans ? "CALC MM.ANSWER " : "CALC ";
            changed = 1;
        }
        size_t need = (a - st) + (ins ? strlen(ins) : 0) + (i - a) + 1;
        if (o + need >= cap)
            return 0;
        memcpy(out + o, in + st, a - st);
        o += a - st;
        if (ins) {
            memcpy(out + o, ins, strlen(ins));
            o += strlen(ins);
        }
        memcpy(out + o, in + a, i - a);
        o += i - a;
        if (comment) { /* the rest is the comment */
            if (o + (n - i) >= cap)
                return 0;
            memcpy(out + o, in + i, n - i);
            o += n - i;
            break;
        }
        if (i < n)
            out[o++] = ':';
        st = i + 1;
    }
    out[o] = 0;
    return changed;
}

int con_prog_file_exists(console *c, const char *name, size_t n)
{
    fs_ctx *fs = &c->cfg.bind->fs;
    fs_path p;
    fs_info inf;
    if (!n || fs_parse(fs, name, n, &p) != FS_OK)
        return 0;
    if (fs_stat(fs, &p, &inf) == FS_OK && !inf.is_dir)
        return 1;
    if (strchr(fs_basename(&p), '.'))
        return 0;
    size_t l = strlen(p.rel);
    if (l + 4 > FS_NAME_MAX)
        return 0;
    memcpy(p.rel + l, ".bas", 5);
    return fs_stat(fs, &p, &inf) == FS_OK && !inf.is_dir;
}
