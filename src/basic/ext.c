/* ext.c - the extension API: registering commands and functions (resolved
 * through the symbol table, so dispatch costs no string compare) and the
 * argument helpers handlers use, which raise BASIC errors themselves. */
#include "bas_int.h"
#include "lib.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct bas_args {
    bas_vm *vm;
    int pc, end;  /* tokens [pc, end) left */
    int n;        /* argument count, -1 until split */
    const char *text; /* the statement's line text */
    const char *seps[3]; /* words that separate like a comma (bas_arg_split_at) */
    int nseps;
    int32_t as[MAXARGS], ae[MAXARGS];
};

bas_value bas_int(int64_t v)
{
    bas_value r = {BAS_INTEGER, v, 0, NULL, 0};
    return r;
}

bas_value bas_float(double v)
{
    bas_value r = {BAS_FLOAT, 0, v, NULL, 0};
    return r;
}

bas_value bas_string(const char *s, size_t len)
{
    bas_value r = {BAS_STRING, 0, 0, s, len};
    return r;
}

/* NAME -> symbol and suffix; -1 if the name is not valid. */
static int ext_sym(bas_vm *vm, const char *name, int *suffix)
{
    char up[MAXNAME + 1];
    int n = (int)strlen(name);
    *suffix = 0;
    if (n > 0 && (name[n - 1] == '$' || name[n - 1] == '%' || name[n - 1] == '!')) {
        *suffix = name[n - 1] == '$' ? T_STR : name[n - 1] == '%' ? T_INT : T_FLT;
        n--;
    }
    if (n < 1 || n > MAXNAME || !(isalpha((unsigned char)name[0]) || name[0] == '_'))
        return -1;
    for (int i = 0; i < n; i++) {
        unsigned char c = (unsigned char)name[i];
        if (!(isalnum(c) || c == '_' || c == '.'))
            return -1;
        up[i] = (char)toupper(c);
    }
    return bas_intern(vm, up, n);
}

static int ext_slot(bas_vm *vm, int32_t *idx)
{
    if (*idx >= 0)
        return *idx;
    if (vm->nexts == vm->capexts) {
        int cap = vm->capexts ? vm->capexts * 2 : 16;
        ext *n = realloc(vm->exts, (size_t)cap * sizeof *n);
        if (!n)
            return -1;
        vm->exts = n;
        vm->capexts = cap;
    }
    memset(&vm->exts[vm->nexts], 0, sizeof(ext));
    *idx = vm->nexts;
    return vm->nexts++;
}

int bas_add_command(bas_vm *vm, const char *name, bas_cmd_fn fn, void *ud)
{
    int suffix, s = ext_sym(vm, name, &suffix);
    if (s < 0 || suffix || !fn)
        return -1;
    int e = ext_slot(vm, &vm->syms[s].ext_cmd);
    if (e < 0)
        return -1;
    vm->exts[e].cmd = fn;
    vm->exts[e].cmd_ud = ud;
    return 0;
}

int bas_add_function(bas_vm *vm, const char *name, bas_fun_fn fn, void *ud,
                     unsigned flags)
{
    int suffix, s = ext_sym(vm, name, &suffix);
    if (s < 0 || !fn || !(flags & (BAS_FN_BRACKETS | BAS_FN_BARE)))
        return -1;
    int e = ext_slot(vm, &vm->syms[s].ext_fn);
    if (e < 0)
        return -1;
    vm->exts[e].fun = fn;
    vm->exts[e].fun_ud = ud;
    vm->exts[e].flags = flags;
    vm->exts[e].suffix = (uint8_t)suffix;
    return 0;
}

static void args_init(bas_vm *vm, bas_args *a, int pc, int end)
{
    a->vm = vm;
    a->pc = pc;
    a->end = end;
    a->n = -1;
    a->nseps = 0;
    int li = bas_line_of(vm, pc);
    a->text = li >= 0 ? vm->text + vm->lines[li].text : "";
}

int bas_words_at(bas_vm *vm, int pc, int end, const char *words)
{
    bas_args a;
    args_init(vm, &a, pc, end);
    return bas_arg_words(&a, words) > 0;
}

void bas_ext_command(bas_vm *vm, int exti, int pc, int end)
{
    bas_args a;
    args_init(vm, &a, pc, end);
    const ext *e = &vm->exts[exti];
    const int views = vm->nmviews;
    e->cmd(vm, &a, e->cmd_ud);
    if (vm->nmviews > views)
        bas_struct_views_done(vm, views);
    /* a handler may wait on the host (a frame, a refresh) and learn of a
     * break there: stop now, as PAUSE does, not up to BAS_POLL_INTERVAL
     * statements later */
    if (vm->brk)
        bas_throw(vm, THROW_BREAK);
}

void bas_ext_function(bas_vm *vm, int exti, int *pc, int bracket, val *out)
{
    bas_args a;
    int next;
    if (bracket) {
        int lp = *pc + 1;
        int rp = bas_match_rp(vm, lp);
        args_init(vm, &a, lp + 1, rp);
        next = rp + 1;
    } else {
        args_init(vm, &a, *pc + 1, *pc + 1);
        next = *pc + 1;
    }
    const ext *e = &vm->exts[exti];
    const int views = vm->nmviews;
    bas_value r = e->fun(vm, &a, e->fun_ud);
    if (vm->nmviews > views)
        bas_struct_views_done(vm, views);
    if (vm->brk)
        bas_throw(vm, THROW_BREAK);
    switch (r.type) {
    case BAS_INTEGER:
        out->t = T_INT;
        out->i = r.i;
        break;
    case BAS_FLOAT:
        out->t = T_FLT;
        out->f = r.f;
        break;
    case BAS_STRING:
        if (r.len > MAXSTR)
            bas_raise(vm, "String too long");
        *out = bas_mkstr(vm, (const uint8_t *)(r.s ? r.s : ""), (int)r.len);
        break;
    default:
        bas_raise(vm, "Syntax error");
    }
    *pc = next;
}

/* ---- argument helpers -------------------------------------------------- */

/* 1 if token q is the word (case-insensitive) */
static int tok_is(const bas_args *a, int q, const char *word)
{
    const tok *t = &a->vm->toks[q];
    if (t->k != TK_NAME && t->k != TK_KW && t->k != TK_OP && t->k != TK_FN)
        return 0;
    size_t n = strlen(word);
    if (t->len != n)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (toupper((unsigned char)a->text[t->col + i]) != toupper((unsigned char)word[i]))
            return 0;
    return 1;
}

/* 1 if token q is a separator word of bas_arg_split_at */
static int is_sep(const bas_args *a, int q)
{
    for (int w = 0; w < a->nseps; w++)
        if (tok_is(a, q, a->seps[w]))
            return 1;
    return 0;
}

static void split(bas_args *a)
{
    if (a->n >= 0)
        return;
    bas_vm *vm = a->vm;
    a->n = 0;
    if (a->pc >= a->end)
        return;
    int s = a->pc, depth = 0;
    for (int q = a->pc;; q++) {
        if (q == a->end ||
            (depth == 0 && (vm->toks[q].k == TK_COMMA || (a->nseps && is_sep(a, q))))) {
            if (a->n >= MAXARGS)
                bas_raise(vm, "Argument count");
            a->as[a->n] = s;
            a->ae[a->n++] = q;
            if (q == a->end)
                break;
            s = q + 1;
            continue;
        }
        /* a built-in function token has taken its '(' already (TF_PAREN);
         * its ')' still closes a bracket */
        const tok *t = &vm->toks[q];
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
}

int bas_arg_word(bas_args *a, const char *word)
{
    if (a->pc >= a->end)
        return 0;
    const tok *t = &a->vm->toks[a->pc];
    if (t->k != TK_NAME && t->k != TK_KW && t->k != TK_OP && t->k != TK_FN)
        return 0;
    size_t n = strlen(word);
    if (t->len != n)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (toupper((unsigned char)a->text[t->col + i]) != toupper((unsigned char)word[i]))
            return 0;
    a->pc++;
    a->n = -1;
    return 1;
}

/* Whether token t's text is w[0..n) in any case. */
static int tok_text_is(const bas_args *a, const tok *t, const char *w, size_t n)
{
    if (t->k != TK_NAME && t->k != TK_KW && t->k != TK_OP && t->k != TK_FN)
        return 0;
    if (t->len != n)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (toupper((unsigned char)a->text[t->col + i]) != toupper((unsigned char)w[i]))
            return 0;
    return 1;
}

int bas_args_match(const bas_args *a, const char *words)
{
    int q = a->pc, k = 0;
    const char *w = words;
    while (*w) {
        const char *e = strchr(w, ' ');
        size_t n = e ? (size_t)(e - w) : strlen(w);
        if (q >= a->end || !tok_text_is(a, &a->vm->toks[q], w, n))
            return 0;
        q++;
        k++;
        w += n;
        while (*w == ' ')
            w++;
    }
    return k;
}

int bas_arg_words(bas_args *a, const char *words)
{
    int k = bas_args_match(a, words);
    if (k) {
        a->pc += k;
        a->n = -1;
    }
    return k;
}

int bas_arg_split_at(bas_args *a, const char *word)
{
    if (a->nseps < 3)
        a->seps[a->nseps++] = word;
    a->n = -1;
    split(a);
    for (int i = 1; i < a->n; i++)
        if (tok_is(a, a->as[i] - 1, word))
            return i;
    return -1;
}

int bas_arg_empty(bas_args *a)
{
    return a->pc >= a->end;
}

int bas_arg_count(bas_args *a)
{
    split(a);
    return a->n;
}

int bas_arg_check(bas_args *a, int min, int max)
{
    split(a);
    if (a->n < min || a->n > max)
        bas_raise(a->vm, "Argument count");
    return a->n;
}

int bas_arg_present(bas_args *a, int i)
{
    split(a);
    return i >= 0 && i < a->n && a->as[i] < a->ae[i];
}

static void eval_arg(bas_args *a, int i, val *out)
{
    if (!bas_arg_present(a, i))
        bas_raise(a->vm, "Argument count");
    int p = a->as[i], e = a->ae[i];
    if (a->vm->toks[p].k == TK_HASH)
        p++;
    /* CTRLVAL(#ref) = v: the command's first argument is "(#ref)" */
    if (a->vm->toks[p].k == TK_LP && p + 1 < e && a->vm->toks[p + 1].k == TK_HASH &&
        a->vm->toks[e - 1].k == TK_RP) {
        p += 2;
        bas_eval(a->vm, &p, out);
        if (p != e - 1)
            bas_raise(a->vm, "Expression syntax");
        return;
    }
    /* an argument that ends at an '=' made a separator by bas_arg_split_at
     * (MAP(n) = rgb) must not read the '=' as a comparison */
    if (e < a->end && a->vm->toks[e].k == TK_OP && a->vm->toks[e].x == OP_EQ)
        bas_eval_before_eq(a->vm, &p, out);
    else
        bas_eval(a->vm, &p, out);
    if (p != a->ae[i])
        bas_raise(a->vm, "Expression syntax");
}

int64_t bas_arg_int(bas_args *a, int i, int64_t lo, int64_t hi)
{
    val v;
    eval_arg(a, i, &v);
    int64_t x = bas_toint(a->vm, &v);
    if (x < lo || x > hi)
        bas_range(a->vm, x, lo, hi);
    return x;
}

double bas_arg_float(bas_args *a, int i)
{
    val v;
    eval_arg(a, i, &v);
    return bas_tonum(a->vm, &v);
}

const char *bas_arg_str(bas_args *a, int i, size_t *len)
{
    val v;
    eval_arg(a, i, &v);
    if (v.t != T_STR)
        bas_raise(a->vm, "Expected a string");
    *len = (size_t)v.n;
    return (const char *)v.s;
}

bas_value bas_arg_value(bas_args *a, int i)
{
    val v;
    eval_arg(a, i, &v);
    if (v.t == T_INT)
        return bas_int(v.i);
    if (v.t == T_FLT)
        return bas_float(v.f);
    return bas_string((const char *)v.s, (size_t)v.n);
}

int bas_arg_hash(bas_args *a, int i)
{
    return bas_arg_present(a, i) && a->vm->toks[a->as[i]].k == TK_HASH;
}

const char *bas_arg_text(bas_args *a, int i, size_t *len)
{
    if (!bas_arg_present(a, i)) {
        *len = 0;
        return NULL;
    }
    const tok *f = &a->vm->toks[a->as[i]], *l = &a->vm->toks[a->ae[i] - 1];
    *len = (size_t)(l->col + l->len - f->col);
    return a->text + f->col;
}

int bas_arg_is_word(bas_args *a, int i)
{
    if (!bas_arg_present(a, i) || a->ae[i] != a->as[i] + 1)
        return 0;
    const tok *t = &a->vm->toks[a->as[i]];
    return t->k == TK_NAME && !(t->flags & TF_PAREN);
}

int bas_arg_interrupt(bas_args *a, int i)
{
    if (!bas_arg_present(a, i))
        bas_raise(a->vm, "Argument count");
    return bas_irq_register(a->vm, a->as[i], a->ae[i]);
}

int bas_arg_array(bas_args *a, int i, bas_array *out)
{
    if (!bas_arg_present(a, i))
        return 0;
    bas_vm *vm = a->vm;
    int p = a->as[i];
    const tok *t = &vm->toks[p];
    if (vm->ntypes && bas_struct_view(vm, p, a->ae[i], out))
        return 1;
    if (!(t->k == TK_NAME && a->ae[i] == p + 3 && t[1].k == TK_LP && t[2].k == TK_RP))
        return 0;
    var *v = bas_lookup(vm, t, 0);
    if (!(v->flags & V_ARRAY))
        bas_raise(vm, "Array dimensions");
    if (v->type == T_STRUCT)
        return 0; /* a whole array of structures is no array of numbers or strings */
    memset(out, 0, sizeof *out);
    out->type = v->type == T_INT ? BAS_INTEGER : v->type == T_FLT ? BAS_FLOAT : BAS_STRING;
    out->name = vm->syms[v->sym].name;
    out->ndim = v->ndim;
    for (int k = 0; k < v->ndim; k++)
        out->dim[k] = v->dim[k];
    out->base = vm->opt_base;
    out->count = (size_t)v->count;
    if (v->type == T_INT)
        out->ints = v->data;
    else if (v->type == T_FLT)
        out->floats = v->data;
    else {
        out->strings = v->data;
        out->stride = (size_t)v->cap + 1;
    }
    return 1;
}

const char *bas_array_str(const bas_array *arr, size_t k, size_t *len)
{
    const unsigned char *e = arr->strings + k * arr->stride;
    *len = e[0];
    return (const char *)e + 1;
}

void bas_array_set_str(bas_vm *vm, const bas_array *arr, size_t k,
                       const char *s, size_t len)
{
    if (len > arr->stride - 1)
        bas_raise(vm, "String too long");
    unsigned char *e = arr->strings + k * arr->stride;
    memmove(e + 1, s, len);
    e[0] = (unsigned char)len;
}

/* ---- for the library (lib.h) -------------------------------------------- */

void bas_args_range(bas_args *a, int *pc, int *end)
{
    *pc = a->pc;
    *end = a->end;
}

void bas_arg_span(bas_args *a, int i, int *pc, int *end)
{
    if (!bas_arg_present(a, i))
        bas_raise(a->vm, "Argument count");
    *pc = a->as[i];
    *end = a->ae[i];
}

/* The lvalue argument i names, all of it (nothing after the variable). */
static void arg_lvalue(bas_args *a, int i, lval *lv)
{
    int pc, end;
    bas_arg_span(a, i, &pc, &end);
    bas_lvalue(a->vm, &pc, lv);
    if (pc != end)
        bas_raise(a->vm, "Invalid syntax");
    if (lv->type == T_STRUCT)
        bas_raise(a->vm, "Invalid variable");
}

int bas_arg_var_type(bas_args *a, int i)
{
    lval lv;
    arg_lvalue(a, i, &lv);
    return lv.type == T_INT ? BAS_INTEGER : lv.type == T_FLT ? BAS_FLOAT : BAS_STRING;
}

void bas_arg_store(bas_args *a, int i, bas_value v)
{
    lval lv;
    arg_lvalue(a, i, &lv);
    val x;
    memset(&x, 0, sizeof x);
    if (v.type == BAS_INTEGER) {
        x.t = T_INT;
        x.i = v.i;
    } else if (v.type == BAS_FLOAT) {
        x.t = T_FLT;
        x.f = v.f;
    } else {
        x.t = T_STR;
        x.s = (const uint8_t *)v.s;
        x.n = (int)v.len;
    }
    bas_store(a->vm, &lv, &x);
}

_Noreturn void bas_lib_syntax(bas_vm *vm)
{
    bas_raise(vm, "Invalid syntax");
}

int bas_arg_is(bas_args *a, int i, const char *w)
{
    if (!bas_arg_present(a, i) || a->ae[i] != a->as[i] + 1)
        return 0;
    const tok *t = &a->vm->toks[a->as[i]];
    if (t->k != TK_NAME && t->k != TK_KW && t->k != TK_FN && t->k != TK_OP)
        return 0;
    if (t->flags & TF_PAREN)
        return 0;
    size_t n = strlen(w);
    if (t->len != n)
        return 0;
    for (size_t k = 0; k < n; k++)
        if (toupper((unsigned char)a->text[t->col + k]) != toupper((unsigned char)w[k]))
            return 0;
    return 1;
}

bas_value bas_lib_string(bas_vm *vm, const void *s, size_t n)
{
    if (n > MAXSTR)
        bas_raise(vm, "String too long");
    uint8_t *p = bas_alloc(vm, n ? n : 1);
    memcpy(p, s, n);
    return bas_string((const char *)p, n);
}

bas_args *bas_args_sub(bas_args *a, int pc, int end)
{
    bas_args *n = (bas_args *)bas_alloc(a->vm, sizeof *n);
    args_init(a->vm, n, pc, end);
    return n;
}

void bas_list_names(bas_vm *vm, void (*fn)(void *ctx, const char *name, char kind),
                    void *ctx)
{
    char buf[MAXNAME + 4];
    for (int k = 1; k < KW_COUNT; k++)
        if (bas_kw_names[k])
            fn(ctx, bas_kw_names[k], 'k');
    fn(ctx, "CAT", 'k'); /* INC's other name (lex.c find_kw) */
    for (int f = 0; f < FN_COUNT; f++)
        fn(ctx, bas_fn_names[f], 'f');
    for (int i = 0; i < vm->nsyms; i++) {
        const sym *s = &vm->syms[i];
        if (s->ext_cmd >= 0)
            fn(ctx, s->name, 'c');
        if (s->ext_fn >= 0) {
            const ext *e = &vm->exts[s->ext_fn];
            const char *sfx = e->suffix == T_STR ? "$" : e->suffix == T_INT ? "%"
                            : e->suffix == T_FLT ? "!" : "";
            if (e->flags & BAS_FN_BRACKETS) {
                snprintf(buf, sizeof buf, "%s%s(", s->name, sfx);
                fn(ctx, buf, 'f');
            }
            if (e->flags & BAS_FN_BARE) {
                snprintf(buf, sizeof buf, "%s%s", s->name, sfx);
                fn(ctx, buf, 'f');
            }
        }
    }
}

size_t bas_arg_data_ints(bas_args *a, int i, int64_t *out, size_t n)
{
    if (!bas_arg_present(a, i))
        bas_raise(a->vm, "Argument count");
    const tok *t = &a->vm->toks[a->as[i]];
    if (t->k != TK_NAME || a->ae[i] != a->as[i] + 1)
        bas_raise(a->vm, "Expected label");
    int target = bas_line_target(a->vm, a->as[i]);
    return bas_data_ints(a->vm, target, out, n);
}
