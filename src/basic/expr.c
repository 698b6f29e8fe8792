/* expr.c - expression evaluation over the token stream: the firmware's
 * operator precedence (unary operators bind to one operand, comparisons
 * above "=", AND/OR/XOR lowest), its integer/float rules, and the float to
 * integer conversion used everywhere (round half away from zero). */
#include "bas_int.h"

#include <math.h>
#include <string.h>

/* Binding power; 0 = not a binary operator. */
static const uint8_t bpow[] = {
    [OP_POW] = 7, [OP_MUL] = 6, [OP_DIV] = 6, [OP_IDIV] = 6, [OP_MOD] = 6,
    [OP_ADD] = 5, [OP_SUB] = 5, [OP_SHL] = 4, [OP_SHR] = 4, [OP_NE] = 3,
    [OP_LT] = 3,  [OP_GT] = 3,  [OP_LE] = 3,  [OP_GE] = 3,  [OP_EQ] = 2,
    [OP_AND] = 1, [OP_OR] = 1,  [OP_XOR] = 1, [OP_NOT] = 0, [OP_INV] = 0,
};

int64_t bas_f2i(bas_vm *vm, double f)
{
    if (!(f > -9223372036854775808.0 && f < 9223372036854775808.0)) {
        if (f == -9223372036854775808.0)
            return INT64_MIN;
        bas_raise(vm, "Number too large");
    }
    /* beyond 2^52 every double is already an integer */
    if (f > 4503599627370495.0 || f < -4503599627370495.0)
        return (int64_t)f;
    return (int64_t)(f < 0 ? f - 0.5 : f + 0.5);
}

double bas_tonum(bas_vm *vm, const val *v)
{
    if (v->t == T_FLT)
        return v->f;
    if (v->t == T_INT)
        return (double)v->i;
    bas_raise(vm, "Expected a number");
}

int64_t bas_toint(bas_vm *vm, const val *v)
{
    if (v->t == T_INT)
        return v->i;
    if (v->t == T_FLT)
        return bas_f2i(vm, v->f);
    bas_raise(vm, "Expected a number");
}

int bas_strcmp(const val *a, const val *b)
{
    int n = a->n < b->n ? a->n : b->n;
    int c = memcmp(a->s, b->s, (size_t)n);
    if (c)
        return c < 0 ? -1 : 1;
    return a->n < b->n ? -1 : a->n > b->n;
}

val bas_mkstr(bas_vm *vm, const uint8_t *s, int n)
{
    val v;
    v.t = T_STR;
    if (n > MAXSTR)
        bas_raise(vm, "String too long");
    uint8_t *p = bas_alloc(vm, (size_t)n);
    memcpy(p, s, (size_t)n);
    v.s = p;
    v.n = n;
    v.i = 0;
    v.f = 0;
    return v;
}

static int hexval(int c)
{
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
         : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

/* OPTION ESCAPE: decode backslash escapes of a literal. */
static void unescape(bas_vm *vm, const uint8_t *s, int n, val *out)
{
    uint8_t *o = bas_alloc(vm, (size_t)n + 1);
    int k = 0;
    for (int i = 0; i < n; i++) {
        int c = s[i];
        if (c == '\\' && i + 1 < n) {
            int e = s[++i];
            switch (e) {
            case 'a': c = 7; break;
            case 'b': c = 8; break;
            case 'e': c = 27; break;
            case 'f': c = 12; break;
            case 'n': c = 10; break;
            case 'q': c = 34; break;
            case 'r': c = 13; break;
            case 't': c = 9; break;
            case 'v': c = 11; break;
            case '&':
                if (i + 2 < n && hexval(s[i + 1]) >= 0 && hexval(s[i + 2]) >= 0) {
                    c = hexval(s[i + 1]) * 16 + hexval(s[i + 2]);
                    i += 2;
                } else
                    c = '&';
                break;
            default:
                if (e >= '0' && e <= '9' && i + 2 < n && s[i + 1] >= '0' &&
                    s[i + 1] <= '9' && s[i + 2] >= '0' && s[i + 2] <= '9') {
                    c = (e - '0') * 100 + (s[i + 1] - '0') * 10 + (s[i + 2] - '0');
                    i += 2;
                    if (c > 255)
                        bas_raise(vm, "Illegal escape sequence");
                } else
                    c = e;
                break;
            }
            if (c == 0)
                bas_raise(vm, "Illegal escape sequence, use CHR$(0) for the Null character");
        }
        o[k++] = (uint8_t)c;
    }
    out->t = T_STR;
    out->s = o;
    out->n = k;
}

static void overflow_check(bas_vm *vm, double r)
{
    if (isinf(r) && r > 0)
        bas_raise(vm, "Overflow");
}

static int64_t ipow(int64_t b, int64_t e)
{
    uint64_t r = 1, x = (uint64_t)b;
    while (e > 0) {
        if (e & 1)
            r *= x;
        x *= x;
        e >>= 1;
    }
    return (int64_t)r;
}

static void apply(bas_vm *vm, int op, val *a, const val *b)
{
    if ((a->t | b->t) & T_STR) {
        if (a->t != b->t)
            bas_raise(vm, "Incompatible types in expression");
        int c;
        switch (op) {
        case OP_ADD: {
            int n = a->n + b->n;
            if (n > MAXSTR)
                bas_raise(vm, "String too long");
            uint8_t *p = bas_alloc(vm, (size_t)n);
            memcpy(p, a->s, (size_t)a->n);
            memcpy(p + a->n, b->s, (size_t)b->n);
            a->s = p;
            a->n = n;
            return;
        }
        case OP_EQ: c = bas_strcmp(a, b) == 0; break;
        case OP_NE: c = bas_strcmp(a, b) != 0; break;
        case OP_LT: c = bas_strcmp(a, b) < 0; break;
        case OP_GT: c = bas_strcmp(a, b) > 0; break;
        case OP_LE: c = bas_strcmp(a, b) <= 0; break;
        case OP_GE: c = bas_strcmp(a, b) >= 0; break;
        default: bas_raise(vm, "Invalid operator");
        }
        a->t = T_INT;
        a->i = c;
        return;
    }
    int both_int = a->t == T_INT && b->t == T_INT;
    double x, y, r;
    int64_t i, j;
    switch (op) {
    case OP_ADD:
        if (both_int) {
            a->i = (int64_t)((uint64_t)a->i + (uint64_t)b->i);
            return;
        }
        r = bas_tonum(vm, a) + bas_tonum(vm, b);
        overflow_check(vm, r);
        break;
    case OP_SUB:
        if (both_int) {
            a->i = (int64_t)((uint64_t)a->i - (uint64_t)b->i);
            return;
        }
        r = bas_tonum(vm, a) - bas_tonum(vm, b);
        break;
    case OP_MUL:
        if (both_int) {
            a->i = (int64_t)((uint64_t)a->i * (uint64_t)b->i);
            return;
        }
        r = bas_tonum(vm, a) * bas_tonum(vm, b);
        overflow_check(vm, r);
        break;
    case OP_DIV:
        x = bas_tonum(vm, a);
        y = bas_tonum(vm, b);
        if (y == 0)
            bas_raise(vm, "Divide by zero");
        r = x / y;
        overflow_check(vm, r);
        break;
    case OP_IDIV:
    case OP_MOD:
        i = bas_toint(vm, a);
        j = bas_toint(vm, b);
        if (j == 0)
            bas_raise(vm, "Divide by zero");
        a->t = T_INT;
        if (j == -1) /* INT64_MIN / -1 traps in C */
            a->i = op == OP_MOD ? 0 : (int64_t)(0 - (uint64_t)i);
        else
            a->i = op == OP_MOD ? i % j : i / j;
        return;
    case OP_POW:
        if (both_int && b->i >= 0) {
            a->i = ipow(a->i, b->i);
            return;
        }
        r = pow(bas_tonum(vm, a), bas_tonum(vm, b));
        overflow_check(vm, r);
        break;
    case OP_SHL:
    case OP_SHR:
        i = bas_toint(vm, a);
        j = bas_toint(vm, b);
        a->t = T_INT;
        /* [compat] counts outside 0..63 are undefined in the firmware;
         * here they shift everything out */
        if (j < 0 || j > 63)
            a->i = 0;
        else
            a->i = op == OP_SHL ? (int64_t)((uint64_t)i << j) : (int64_t)((uint64_t)i >> j);
        return;
    case OP_AND:
    case OP_OR:
    case OP_XOR:
        i = bas_toint(vm, a);
        j = bas_toint(vm, b);
        a->t = T_INT;
        a->i = op == OP_AND ? (i & j) : op == OP_OR ? (i | j) : (i ^ j);
        return;
    default: {
        /* comparisons. [compat] INTEGER < > <= >= compare the values, not
         * the firmware's 64-bit difference (spec 15.2 #22) */
        int c;
        if (both_int) {
            i = a->i;
            j = b->i;
            c = op == OP_EQ ? i == j : op == OP_NE ? i != j : op == OP_LT ? i < j
              : op == OP_GT ? i > j : op == OP_LE ? i <= j : i >= j;
        } else {
            x = bas_tonum(vm, a);
            y = bas_tonum(vm, b);
            c = op == OP_EQ ? x == y : op == OP_NE ? x != y : op == OP_LT ? x < y
              : op == OP_GT ? x > y : op == OP_LE ? x <= y : x >= y;
        }
        a->t = T_INT;
        a->i = c;
        return;
    }
    }
    a->t = T_FLT;
    a->f = r;
}

static void operand(bas_vm *vm, int *pc, val *v);

static void binary(bas_vm *vm, int *pc, val *v, int minbp)
{
    operand(vm, pc, v);
    for (;;) {
        const tok *t = &vm->toks[*pc];
        if (t->k != TK_OP)
            return;
        int op = t->x, b = bpow[op];
        if (b < minbp || b == 0)
            return;
        (*pc)++;
        val r;
        binary(vm, pc, &r, b + 1);
        apply(vm, op, v, &r);
    }
}

static void name_operand(bas_vm *vm, int *pc, const tok *t, val *v)
{
    sym *s = &vm->syms[t->x];
    if (s->ext_fn >= 0) {
        const ext *e = &vm->exts[s->ext_fn];
        /* map%(0) and map$(0) are arrays, not MAP(): the firmware's
         * tokenizer takes a function only as it is spelt (MM.INFO$ is
         * MM.INFO's other spelling) */
        int br = (e->flags & BAS_FN_BRACKETS) && (t->flags & TF_PAREN) &&
                 bas_ext_suffix_fits(s, e, t);
        if (br || ((e->flags & BAS_FN_BARE) && e->suffix == t->sub)) {
            if (++vm->depth > MAXDEPTH)
                bas_raise(vm, "Expression too complex");
            bas_ext_function(vm, s->ext_fn, pc, br, v);
            vm->depth--;
            return;
        }
    }
    if (s->sub >= 0 && vm->subs[s->sub].is_fn && (t->flags & TF_PAREN)) {
        /* counted like brackets: f(f(f(...))) nests C calls too */
        if (++vm->depth > MAXDEPTH)
            bas_raise(vm, "Expression too complex");
        bas_call_fn(vm, s->sub, pc, v);
        vm->depth--;
        if (v->t == T_STRUCT)
            bas_raise(vm, "Expected a number");
        return;
    }
    if (vm->ntypes) {
        lval lv;
        if (bas_struct_place(vm, pc, &lv)) {
            bas_load_lval(vm, &lv, v);
            return;
        }
    }
    var *x = bas_lookup(vm, t, !(t->flags & TF_PAREN));
    (*pc)++;
    const void *p = x->data;
    if (x->flags & V_ARRAY) {
        if (vm->toks[*pc].k != TK_LP)
            bas_raise(vm, "Array dimensions");
        p = bas_element(vm, x, pc);
    } else if (t->flags & TF_PAREN) {
        bas_raise(vm, "Array dimensions");
    }
    v->t = x->type;
    if (x->type == T_INT)
        v->i = *(const int64_t *)p;
    else if (x->type == T_FLT)
        v->f = *(const double *)p;
    else if (x->type == T_STRUCT) /* its TYPE is gone (a CHAINed program without it) */
        bas_raise(vm, "Invalid structure type");
    else {
        const uint8_t *q = p;
        /* copy: a function called later in the expression may change it */
        uint8_t *c = bas_alloc(vm, q[0]);
        memcpy(c, q + 1, q[0]);
        v->s = c;
        v->n = q[0];
    }
}

static void operand(bas_vm *vm, int *pc, val *v)
{
    const tok *t = &vm->toks[*pc];
    switch (t->k) {
    case TK_INT:
        v->t = T_INT;
        v->i = t->v.i;
        (*pc)++;
        return;
    case TK_FLT:
        v->t = T_FLT;
        v->f = t->v.f;
        (*pc)++;
        return;
    case TK_STR:
        (*pc)++;
        if (vm->opt_escape) {
            unescape(vm, vm->strpool + t->x, t->v.j[0], v);
        } else {
            v->t = T_STR;
            v->s = vm->strpool + t->x;
            v->n = t->v.j[0];
        }
        return;
    case TK_NAME:
        name_operand(vm, pc, t, v);
        return;
    case TK_FN:
        (*pc)++;
        if (++vm->depth > MAXDEPTH)
            bas_raise(vm, "Expression too complex");
        bas_operand_fn(vm, pc, t, v);
        vm->depth--;
        return;
    case TK_LP:
        (*pc)++;
        if (++vm->depth > MAXDEPTH)
            bas_raise(vm, "Expression too complex");
        binary(vm, pc, v, 1);
        vm->depth--;
        if (vm->toks[*pc].k != TK_RP)
            bas_raise(vm, "No closing bracket");
        (*pc)++;
        return;
    case TK_OP:
        if (t->x == OP_SUB || t->x == OP_ADD || t->x == OP_NOT || t->x == OP_INV) {
            (*pc)++;
            if (++vm->depth > MAXDEPTH)
                bas_raise(vm, "Expression too complex");
            operand(vm, pc, v);
            vm->depth--;
            if (v->t == T_STR)
                bas_raise(vm, "Expected a number");
            if (t->x == OP_SUB) {
                if (v->t == T_INT)
                    v->i = (int64_t)(0 - (uint64_t)v->i);
                else
                    v->f = -v->f;
            } else if (t->x == OP_NOT) {
                if (v->t == T_INT)
                    v->i = v->i == 0;
                else
                    v->f = v->f == 0;
            } else if (t->x == OP_INV) {
                v->i = ~bas_toint(vm, v);
                v->t = T_INT;
            }
            return;
        }
        break;
    case TK_KW:
        if (t->x == KW_CALL && vm->toks[*pc + 1].k == TK_LP) {
            if (++vm->depth > MAXDEPTH)
                bas_raise(vm, "Expression too complex");
            bas_call_fn_named(vm, pc, v);
            vm->depth--;
            if (v->t == T_STRUCT)
                bas_raise(vm, "Expected a number");
            return;
        }
        break;
    case TK_BAD:
        bas_raise(vm, bas_badtok_text(t->x));
    default:
        break;
    }
    bas_raise(vm, "Syntax error");
}

void bas_eval(bas_vm *vm, int *pc, val *out)
{
    binary(vm, pc, out, 1);
}

int64_t bas_eval_int(bas_vm *vm, int *pc)
{
    val v;
    binary(vm, pc, &v, 1);
    if (v.t == T_INT)
        return v.i;
    if (v.t == T_FLT)
        return bas_f2i(vm, v.f);
    bas_raise(vm, "Expected a number");
}

void bas_eval_before_eq(bas_vm *vm, int *pc, val *out)
{
    binary(vm, pc, out, bpow[OP_EQ] + 1);
}

int64_t bas_eval_int_before_eq(bas_vm *vm, int *pc)
{
    val v;
    binary(vm, pc, &v, bpow[OP_EQ] + 1);
    if (v.t == T_INT)
        return v.i;
    if (v.t == T_FLT)
        return bas_f2i(vm, v.f);
    bas_raise(vm, "Expected a number");
}

double bas_eval_num(bas_vm *vm, int *pc)
{
    val v;
    binary(vm, pc, &v, 1);
    if (v.t == T_FLT)
        return v.f;
    if (v.t == T_INT)
        return (double)v.i;
    bas_raise(vm, "Expected a number");
}

void bas_eval_str(bas_vm *vm, int *pc, val *out)
{
    binary(vm, pc, out, 1);
    if (out->t != T_STR)
        bas_raise(vm, "Expected a string");
}

int bas_eval_cond(bas_vm *vm, int *pc)
{
    val v;
    binary(vm, pc, &v, 1);
    if (v.t == T_INT)
        return v.i != 0;
    if (v.t == T_FLT)
        return v.f != 0;
    bas_raise(vm, "Expected a number");
}

void bas_operand_fn(bas_vm *vm, int *pc, const tok *t, val *out)
{
    int fn = t->x;
    if ((t->flags & TF_PAREN) == 0 && fn != FN_PI && fn != FN_RND &&
        fn < FN_TIMER)
        bas_raise(vm, "Syntax error");
    if (fn <= FN_BOUND)
        bas_fn_math(vm, fn, pc, out);
    else if (fn <= FN_TAB)
        bas_fn_str(vm, fn, pc, out);
    else
        bas_fn_misc(vm, fn, pc, out);
}
