/* fn_math.c - numeric built-in functions (ABS ... BOUND) and the shared
 * argument-list reader for built-in functions. */
#include "bas_int.h"

#include <math.h>

#define DEG_PER_RAD 57.2957795130823229

void bas_expect_rp(bas_vm *vm, int *pc)
{
    if (vm->toks[*pc].k != TK_RP)
        bas_raise(vm, "No closing bracket");
    (*pc)++;
}

/* Comma-separated values up to ')', which is consumed. */
void bas_fn_args(bas_vm *vm, int *pc, val *argv, int min, int max, int *argc)
{
    int n = 0;
    if (vm->toks[*pc].k != TK_RP) {
        for (;;) {
            if (n >= max)
                bas_raise(vm, "Argument count");
            bas_eval(vm, pc, &argv[n++]);
            if (vm->toks[*pc].k == TK_COMMA) {
                (*pc)++;
                continue;
            }
            break;
        }
    }
    bas_expect_rp(vm, pc);
    if (n < min)
        bas_raise(vm, "Argument count");
    *argc = n;
}

/* Step over one argument without evaluating it (CHOICE). */
static void skip_arg(bas_vm *vm, int *pc)
{
    int depth = 0;
    for (;; (*pc)++) {
        const tok *t = &vm->toks[*pc];
        if (t->k == TK_EOL || t->k == TK_END || t->k == TK_COLON)
            bas_raise(vm, "No closing bracket");
        if (depth == 0 && (t->k == TK_COMMA || t->k == TK_RP))
            return;
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
}

static void fnum(val *out, double f)
{
    out->t = T_FLT;
    out->f = f;
}

static void fint(val *out, int64_t i)
{
    out->t = T_INT;
    out->i = i;
}

static double angle_in(bas_vm *vm, double x)
{
    return vm->opt_degrees ? x / DEG_PER_RAD : x;
}

static double angle_out(bas_vm *vm, double x)
{
    return vm->opt_degrees ? x * DEG_PER_RAD : x;
}

static void bound(bas_vm *vm, int *pc, val *out)
{
    const tok *t = &vm->toks[*pc];
    if (!(t->k == TK_NAME && t[1].k == TK_LP && t[2].k == TK_RP))
        bas_raise(vm, "Expected an array");
    var *v = bas_lookup(vm, t, 0);
    if (!(v->flags & V_ARRAY))
        bas_raise(vm, "Expected an array");
    *pc += 3;
    int64_t d = 1;
    if (vm->toks[*pc].k == TK_COMMA) {
        (*pc)++;
        d = bas_eval_int(vm, pc);
    }
    bas_expect_rp(vm, pc);
    if (d < 0 || d > MAXDIM)
        bas_range(vm, d, 0, MAXDIM);
    if (d == 0)
        fint(out, vm->opt_base);
    else if (d > v->ndim)
        fint(out, 0);
    else
        fint(out, vm->opt_base + v->dim[d - 1] - 1);
}

void bas_fn_math(bas_vm *vm, int fn, int *pc, val *out)
{
    val a[2];
    int n;
    double x;
    switch (fn) {
    case FN_PI:
        fnum(out, 3.141592653589793);
        return;
    case FN_RND:
        if (vm->toks[*pc - 1].flags & TF_PAREN)
            bas_fn_args(vm, pc, a, 0, 1, &n); /* the argument is ignored */
        fnum(out, bas_rnd(vm));
        return;
    case FN_CHOICE: {
        int c = bas_eval_cond(vm, pc); /* [compat] any non-zero value selects
                                          the first branch; the firmware
                                          truncates 0.5 to 0 (15.2 #23) */
        if (vm->toks[*pc].k != TK_COMMA)
            bas_raise(vm, "Argument count");
        (*pc)++;
        if (c) {
            bas_eval(vm, pc, out);
            if (vm->toks[*pc].k != TK_COMMA)
                bas_raise(vm, "Argument count");
            (*pc)++;
            skip_arg(vm, pc);
        } else {
            skip_arg(vm, pc);
            if (vm->toks[*pc].k != TK_COMMA)
                bas_raise(vm, "Argument count");
            (*pc)++;
            bas_eval(vm, pc, out);
        }
        bas_expect_rp(vm, pc);
        return;
    }
    case FN_BOUND:
        bound(vm, pc, out);
        return;
    case FN_MAX:
    case FN_MIN: {
        /* [compat] the firmware starts the scan at -+3.4e38 (15.2 #23) */
        double r = 0;
        for (n = 0;; n++) {
            double y = bas_eval_num(vm, pc);
            if (n == 0 || (fn == FN_MAX ? y > r : y < r))
                r = y;
            if (vm->toks[*pc].k != TK_COMMA)
                break;
            (*pc)++;
        }
        bas_expect_rp(vm, pc);
        fnum(out, r);
        return;
    }
    case FN_ATAN2:
        bas_fn_args(vm, pc, a, 2, 2, &n);
        /* [compat] double precision; the firmware rounds to float first */
        fnum(out, angle_out(vm, atan2(bas_tonum(vm, &a[0]), bas_tonum(vm, &a[1]))));
        return;
    default:
        break;
    }
    bas_fn_args(vm, pc, a, 1, 1, &n);
    if (a[0].t == T_STR)
        bas_raise(vm, "Expected a number");
    switch (fn) {
    case FN_ABS:
        if (a[0].t == T_INT)
            fint(out, a[0].i < 0 ? (int64_t)(0 - (uint64_t)a[0].i) : a[0].i);
        else
            fnum(out, fabs(a[0].f));
        return;
    case FN_INT:
        fint(out, a[0].t == T_INT ? a[0].i : bas_f2i(vm, floor(a[0].f)));
        return;
    case FN_FIX:
        fint(out, a[0].t == T_INT ? a[0].i : bas_f2i(vm, trunc(a[0].f)));
        return;
    case FN_CINT:
        fint(out, bas_toint(vm, &a[0]));
        return;
    case FN_SGN:
        x = bas_tonum(vm, &a[0]);
        if (a[0].t == T_INT)
            fint(out, a[0].i > 0 ? 1 : a[0].i < 0 ? -1 : 0);
        else
            fint(out, x > 0 ? 1 : x < 0 ? -1 : 0);
        return;
    default:
        break;
    }
    x = bas_tonum(vm, &a[0]);
    switch (fn) {
    case FN_SQR:
        if (x < 0)
            bas_raise(vm, "Negative argument");
        fnum(out, sqrt(x));
        return;
    case FN_SIN:
        fnum(out, sin(angle_in(vm, x)));
        return;
    case FN_COS:
        fnum(out, cos(angle_in(vm, x)));
        return;
    case FN_TAN:
        fnum(out, tan(angle_in(vm, x)));
        return;
    case FN_ATN:
        fnum(out, angle_out(vm, atan(x)));
        return;
    case FN_ASIN:
    case FN_ACOS:
        if (x < -1 || x > 1)
            bas_raise(vm, "Number out of bounds");
        fnum(out, angle_out(vm, fn == FN_ASIN ? asin(x) : acos(x)));
        return;
    case FN_RAD:
        fnum(out, x / DEG_PER_RAD);
        return;
    case FN_DEG:
        fnum(out, x * DEG_PER_RAD);
        return;
    case FN_EXP:
        fnum(out, exp(x));
        return;
    case FN_LOG:
        if (x == 0)
            bas_raise(vm, "Divide by zero");
        if (x < 0)
            bas_raise(vm, "Negative argument");
        fnum(out, log(x));
        return;
    default:
        bas_raise(vm, "Syntax error");
    }
}
