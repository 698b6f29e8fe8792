/* st_flow.c - control-flow statements: IF (single-line and block), DO/LOOP,
 * FOR/NEXT, SELECT CASE, GOTO/GOSUB/ON, EXIT/CONTINUE, END and RETURN.
 * Jump targets are found by static nesting once and cached in the token. */
#include "bas_int.h"

#include <stdlib.h>
#include <string.h>


static int goto_cached(bas_vm *vm, int kwpc, int tpc)
{
    tok *t = &vm->toks[kwpc];
    if (!(t->flags & TF_DONE)) {
        t->v.j[0] = bas_line_target(vm, tpc);
        t->flags |= TF_DONE;
    }
    return t->v.j[0];
}

/* ---- IF -------------------------------------------------------------------- */

/* IF / ELSEIF's condition. The firmware cuts the statement at THEN first
 * and lets an expression end at a ')' (evaluate accepts one after it), so
 * `IF LEN(a$)) > n THEN` runs there with everything from the stray ')' to
 * THEN unread; published libraries (splib) have such lines. */
static int if_cond(bas_vm *vm, int *p)
{
    int c = bas_eval_cond(vm, p);
    if (vm->toks[*p].k == TK_RP)
        while (!bas_stmt_end(&vm->toks[*p]) && !bas_is_kw(&vm->toks[*p], KW_THEN) &&
               !bas_is_kw(&vm->toks[*p], KW_GOTO))
            (*p)++;
    return c;
}

/* Jump target of a false IF/ELSEIF: evaluates ELSEIF conditions in turn. */
static int block_false(bas_vm *vm, int q)
{
    for (;;) {
        tok *t = &vm->toks[q];
        if (!(t->flags & TF_DONE)) {
            int kind = 0;
            t->v.j[0] = bas_find_endif(vm, q, &kind);
            t->flags |= TF_DONE;
        }
        int target = t->v.j[0];
        const tok *b = &vm->toks[target];
        if (b->x != KW_ELSEIF)
            return target + 1; /* after ELSE or ENDIF */
        int p = target + 1;
        if (bas_is_kw(&vm->toks[p], KW_THEN) || vm->toks[p].k == TK_EOL)
            bas_raise(vm, "Invalid syntax");
        int c = if_cond(vm, &p);
        if (!bas_is_kw(&vm->toks[p], KW_THEN))
            bas_raise(vm, "IF without THEN");
        if (c)
            return p + 1;
        q = target;
    }
}

static int at_stmt_start(const bas_vm *vm, int pc)
{
    /* TK_END: the start of an EVAL / EXECUTE line after the program */
    return pc == 0 || vm->toks[pc - 1].k == TK_EOL || vm->toks[pc - 1].k == TK_COLON ||
           vm->toks[pc - 1].k == TK_END;
}

static int to_endif(bas_vm *vm, int pc)
{
    tok *t = &vm->toks[pc];
    if (!(t->flags & TF_DONE2)) {
        int kind = 1;
        t->v.j[1] = bas_find_endif(vm, pc, &kind);
        t->flags |= TF_DONE2;
    }
    return t->v.j[1] + 1;
}

static int branch_number(bas_vm *vm, int pc)
{
    /* "THEN 100" / "ELSE 200": a line number is a GOTO */
    const tok *n = &vm->toks[pc];
    return n->k == TK_INT && bas_stmt_end(&vm->toks[pc + 1]);
}

static int eol_of(const bas_vm *vm, int q)
{
    while (vm->toks[q].k != TK_EOL && vm->toks[q].k != TK_END)
        q++;
    return q;
}

static int st_if(bas_vm *vm, int pc)
{
    tok *t = &vm->toks[pc];
    int p = pc + 1;
    int c = if_cond(vm, &p);
    const tok *n = &vm->toks[p];
    if (bas_is_kw(n, KW_GOTO)) {
        if (!c)
            return eol_of(vm, p);
        return goto_cached(vm, pc, p + 1);
    }
    if (!bas_is_kw(n, KW_THEN))
        bas_raise(vm, "IF without THEN");
    int then = p;
    if (vm->toks[then + 1].k == TK_EOL) /* block IF */
        return c ? then + 1 : block_false(vm, pc);
    if (!(t->flags & TF_DONE)) {
        t->v.j[0] = bas_find_else(vm, then);
        t->flags |= TF_DONE;
    }
    int els = t->v.j[0];
    if (els >= 0) {
        const tok *a = &vm->toks[then + 1], *b = &vm->toks[els + 1];
        if (bas_is_kw(a, KW_DO) || bas_is_kw(a, KW_FOR) || bas_is_kw(b, KW_DO) ||
            bas_is_kw(b, KW_FOR))
            bas_raise(vm, "Invalid inside THEN ... ELSE");
    }
    if (c) {
        if (branch_number(vm, then + 1))
            return goto_cached(vm, then, then + 1);
        if (els >= 0)
            vm->then_else = 1;
        return then + 1;
    }
    if (els < 0)
        return eol_of(vm, then);
    if (branch_number(vm, els + 1))
        return goto_cached(vm, els, els + 1);
    return els + 1;
}

/* ---- DO / LOOP ------------------------------------------------------------- */

static int loop_of(bas_vm *vm, int do_pc)
{
    tok *t = &vm->toks[do_pc];
    if (!(t->flags & TF_DONE)) {
        t->v.j[0] = bas_find_loop(vm, do_pc);
        t->flags |= TF_DONE;
    }
    return t->v.j[0];
}

static int after_loop(bas_vm *vm, int loop_pc)
{
    return bas_skip_stmt(vm, loop_pc);
}

static int st_do(bas_vm *vm, int pc)
{
    int p = pc + 1;
    const tok *n = &vm->toks[p];
    int cond = bas_is_kw(n, KW_WHILE) ? 1 : bas_is_kw(n, KW_UNTIL) ? 2 : 0;
    if (vm->ndos <= vm->do_base || vm->dos[vm->ndos - 1].do_pc != pc) {
        int lp = loop_of(vm, pc);
        for (int i = vm->ndos - 1; i >= vm->do_base; i--)
            if (vm->dos[i].do_pc == pc) {
                vm->ndos = i; /* re-entered after a GOTO out of it */
                break;
            }
        if (vm->ndos >= MAXDO)
            bas_raise(vm, "Too many nested DO or WHILE loops");
        doent *d = &vm->dos[vm->ndos++];
        d->do_pc = pc;
        d->loop_pc = lp;
        d->top_cond = (uint8_t)cond;
    }
    if (!cond) {
        bas_expect_end(vm, p);
        return p;
    }
    p++;
    int c = bas_eval_cond(vm, &p);
    bas_expect_end(vm, p);
    if (cond == 1 ? !c : c) {
        int lp = vm->dos[vm->ndos - 1].loop_pc;
        vm->ndos--;
        return after_loop(vm, lp);
    }
    return p;
}

static int st_loop(bas_vm *vm, int pc)
{
    int i = vm->ndos - 1;
    while (i >= vm->do_base && vm->dos[i].loop_pc != pc)
        i--;
    if (i < vm->do_base)
        bas_raise(vm, "LOOP without a matching DO");
    vm->ndos = i + 1;
    doent *d = &vm->dos[i];
    int p = pc + 1;
    const tok *n = &vm->toks[p];
    int cond = bas_is_kw(n, KW_WHILE) ? 1 : bas_is_kw(n, KW_UNTIL) ? 2 : 0;
    if (cond) {
        if (d->top_cond)
            bas_raise(vm, cond == 1 ? "LOOP has a WHILE test" : "LOOP has an UNTIL test");
        p++;
        int c = bas_eval_cond(vm, &p);
        bas_expect_end(vm, p);
        if (cond == 1 ? !c : c) {
            vm->ndos = i;
            return p;
        }
    } else {
        bas_expect_end(vm, p);
    }
    return d->do_pc;
}

/* ---- FOR / NEXT ------------------------------------------------------------ */

static void next_of(bas_vm *vm, int for_pc, int32_t *next_pc, int32_t *name_pc)
{
    tok *t = &vm->toks[for_pc];
    if (!(t->flags & TF_DONE)) {
        bas_find_next(vm, for_pc, &t->v.j[0], &t->v.j[1]);
        t->flags |= TF_DONE;
    }
    *next_pc = t->v.j[0];
    *name_pc = t->v.j[1];
}

/* Step loop i; the body pc if it goes on, else -1 (and the loop is gone). */
static int step_loop(bas_vm *vm, int i)
{
    forent *f = &vm->fors[i];
    if (f->type == T_INT) {
        int64_t v = (int64_t)((uint64_t)*(int64_t *)f->p + (uint64_t)f->istep);
        *(int64_t *)f->p = v;
        if (f->istep >= 0 ? v <= f->ilim : v >= f->ilim)
            return f->body_pc;
    } else {
        double v = *(double *)f->p + f->fstep;
        *(double *)f->p = v;
        if (f->fstep >= 0 ? v <= f->flim : v >= f->flim)
            return f->body_pc;
    }
    vm->nfors = i;
    return -1;
}

/* NEXT's list of names from p (at a name). */
static int next_names(bas_vm *vm, int p)
{
    for (;;) {
        const tok *t = &vm->toks[p];
        if (t->k != TK_NAME)
            bas_raise(vm, "Invalid syntax");
        int i = vm->nfors - 1;
        void *ptr = NULL;
        if (vm->toks[p + 1].k == TK_LP) {
            lval lv;
            bas_lvalue(vm, &p, &lv);
            ptr = lv.p;
            while (i >= vm->for_base && vm->fors[i].p != ptr)
                i--;
        } else {
            while (i >= vm->for_base && vm->fors[i].sym != t->x)
                i--;
            p++;
        }
        if (i < vm->for_base)
            bas_raise(vm, "Cannot find a matching FOR");
        vm->nfors = i + 1;
        int r = step_loop(vm, i);
        if (r >= 0)
            return r;
        if (vm->toks[p].k != TK_COMMA) {
            bas_expect_end(vm, p);
            return p;
        }
        p++;
    }
}

int bas_st_next(bas_vm *vm, int pc)
{
    int p = pc + 1;
    if (bas_stmt_end(&vm->toks[p])) {
        if (vm->nfors <= vm->for_base)
            bas_raise(vm, "Cannot find a matching FOR");
        int r = step_loop(vm, vm->nfors - 1);
        return r >= 0 ? r : p;
    }
    return next_names(vm, p);
}

/* Continue after the NEXT of the loop at for_pc, as if that loop ended. */
static int past_next(bas_vm *vm, int for_pc)
{
    int32_t np, nm;
    next_of(vm, for_pc, &np, &nm);
    if (nm < 0)
        return bas_skip_stmt(vm, np);
    int p = nm + 1;
    if (vm->toks[p].k == TK_LP)
        p = bas_match_rp(vm, p) + 1;
    if (vm->toks[p].k == TK_COMMA)
        return next_names(vm, p + 1);
    return bas_skip_stmt(vm, p);
}

static int st_for(bas_vm *vm, int pc)
{
    int p = pc + 1;
    if (vm->toks[p].k != TK_NAME)
        bas_raise(vm, "FOR with misplaced = or TO");
    lval lv;
    bas_lvalue(vm, &p, &lv);
    if (lv.type == T_STR)
        bas_raise(vm, "Invalid variable");
    if (!(vm->toks[p].k == TK_OP && vm->toks[p].x == OP_EQ))
        bas_raise(vm, "FOR with misplaced = or TO");
    p++;
    val start, lim, step;
    bas_eval(vm, &p, &start);
    if (!bas_is_kw(&vm->toks[p], KW_TO))
        bas_raise(vm, "FOR with misplaced = or TO");
    p++;
    bas_eval(vm, &p, &lim);
    if (bas_is_kw(&vm->toks[p], KW_STEP)) {
        p++;
        bas_eval(vm, &p, &step);
    } else {
        step.t = T_INT;
        step.i = 1;
    }
    bas_expect_end(vm, p);
    bas_store(vm, &lv, &start);
    for (int i = vm->nfors - 1; i >= vm->for_base; i--)
        if (vm->fors[i].p == lv.p) {
            vm->nfors = i;
            break;
        }
    forent f;
    f.p = lv.p;
    f.type = lv.type;
    f.sym = vm->toks[pc + 1].x;
    f.for_pc = pc;
    f.body_pc = p;
    int run;
    if (lv.type == T_INT) {
        f.ilim = bas_toint(vm, &lim);
        f.istep = bas_toint(vm, &step);
        int64_t v = *(int64_t *)lv.p;
        run = f.istep >= 0 ? v <= f.ilim : v >= f.ilim;
    } else {
        f.flim = bas_tonum(vm, &lim);
        f.fstep = bas_tonum(vm, &step);
        double v = *(double *)lv.p;
        run = f.fstep >= 0 ? v <= f.flim : v >= f.flim;
    }
    if (!run)
        return past_next(vm, pc);
    if (vm->nfors >= MAXFOR)
        bas_raise(vm, "Too many nested FOR loops");
    vm->fors[vm->nfors++] = f;
    return p;
}

static int st_exit_for(bas_vm *vm, int pc, int cont)
{
    if (vm->nfors <= vm->for_base)
        bas_raise(vm, "No FOR loop is in effect");
    bas_expect_end(vm, pc + 1);
    int i = vm->nfors - 1;
    int for_pc = vm->fors[i].for_pc;
    if (!cont) {
        vm->nfors = i;
        return past_next(vm, for_pc);
    }
    int32_t np, nm;
    next_of(vm, for_pc, &np, &nm);
    if (nm < 0)
        return np; /* runs the NEXT statement */
    return next_names(vm, nm);
}

/* ---- SELECT CASE ------------------------------------------------------------ */

static int case_next(bas_vm *vm, int q)
{
    tok *t = &vm->toks[q];
    if (!(t->flags & TF_DONE)) {
        t->v.j[0] = bas_find_case(vm, q);
        t->flags |= TF_DONE;
    }
    return t->v.j[0];
}

static int cmp_sel(bas_vm *vm, const val *sel, val *x)
{
    if (sel->t == T_STR) {
        if (x->t != T_STR)
            bas_raise(vm, "Expected a string");
        return bas_strcmp(sel, x);
    }
    if (x->t == T_STR)
        bas_raise(vm, "Expected a number");
    if (sel->t == T_INT) {
        int64_t b = bas_toint(vm, x);
        return sel->i < b ? -1 : sel->i > b;
    }
    double b = bas_tonum(vm, x);
    return sel->f < b ? -1 : sel->f > b;
}

static int case_match(bas_vm *vm, int *pc, const val *sel)
{
    int p = *pc;
    for (;;) {
        const tok *t = &vm->toks[p];
        int op = -1;
        if (bas_is_word(t, W_IS)) {
            p++;
            t = &vm->toks[p];
            if (t->k != TK_OP)
                bas_raise(vm, "Invalid syntax");
        }
        if (t->k == TK_OP && t->x >= OP_NE && t->x <= OP_EQ) {
            op = t->x;
            p++;
        }
        val a;
        bas_eval(vm, &p, &a);
        int hit;
        if (op >= 0) {
            int c = cmp_sel(vm, sel, &a);
            hit = op == OP_EQ ? c == 0 : op == OP_NE ? c != 0 : op == OP_LT ? c < 0
                : op == OP_GT ? c > 0 : op == OP_LE ? c <= 0 : c >= 0;
        } else if (bas_is_kw(&vm->toks[p], KW_TO)) {
            p++;
            val b;
            bas_eval(vm, &p, &b);
            hit = cmp_sel(vm, sel, &a) >= 0 && cmp_sel(vm, sel, &b) <= 0;
        } else {
            hit = cmp_sel(vm, sel, &a) == 0;
        }
        if (hit) {
            *pc = bas_skip_stmt(vm, p);
            return 1;
        }
        if (vm->toks[p].k != TK_COMMA) {
            bas_expect_end(vm, p);
            return 0;
        }
        p++;
    }
}

static int st_select(bas_vm *vm, int pc)
{
    if (vm->toks[pc].sub)
        bas_raise(vm, "Invalid syntax");
    int p = pc + 1;
    val sel;
    bas_eval(vm, &p, &sel);
    bas_expect_end(vm, p);
    if (sel.t == T_STR) /* keep it: CASE expressions may call functions */
        sel = bas_mkstr(vm, sel.s, sel.n);
    int q = case_next(vm, pc);
    for (;;) {
        const tok *c = &vm->toks[q];
        if (c->x == KW_ENDSELECT || c->x == KW_CASEELSE)
            return q + 1;
        int r = q + 1;
        if (case_match(vm, &r, &sel))
            return r;
        q = case_next(vm, q);
    }
}

static int st_case(bas_vm *vm, int pc)
{
    /* reached at the end of the previous CASE's block */
    tok *t = &vm->toks[pc];
    if (!(t->flags & TF_DONE2)) {
        t->v.j[1] = bas_find_endselect(vm, pc);
        t->flags |= TF_DONE2;
    }
    return t->v.j[1] + 1;
}

/* ---- GOTO, GOSUB, ON, RETURN, END ----------------------------------------- */

static int st_on(bas_vm *vm, int pc)
{
    int p = pc + 1;
    if (bas_is_kw(&vm->toks[p], KW_ERROR))
        return bas_st_io(vm, KW_ON, pc);
    if (vm->toks[p].k == TK_NAME && vm->toks[p].sub == 0 &&
        !strcmp(vm->syms[vm->toks[p].x].name, "KEY") && !(vm->toks[p].flags & TF_PAREN))
        return bas_st_onkey(vm, p);
    if (vm->toks[p].k == TK_NAME && vm->toks[p].sub == 0 &&
        !strcmp(vm->syms[vm->toks[p].x].name, "PS2") && !(vm->toks[p].flags & TF_PAREN))
        return bas_st_onps2(vm, p);
    int64_t n = bas_eval_int(vm, &p);
    if (n < 0 || n > 255)
        bas_range(vm, n, 0, 255);
    int kw = bas_is_kw(&vm->toks[p], KW_GOTO) ? KW_GOTO
           : bas_is_kw(&vm->toks[p], KW_GOSUB) ? KW_GOSUB : 0;
    if (!kw)
        bas_raise(vm, "Invalid syntax");
    p++;
    int target = -1;
    for (int k = 1;; k++) {
        if (k == n)
            target = bas_line_target(vm, p);
        p++;
        if (vm->toks[p].k != TK_COMMA)
            break;
        p++;
    }
    bas_expect_end(vm, p);
    if (target < 0)
        return p;
    if (kw == KW_GOTO)
        return target;
    bas_gosub(vm, target);
    return p;
}

int bas_st_flow(bas_vm *vm, int kw, int pc)
{
    switch (kw) {
    case KW_IF:
        return st_if(vm, pc);
    case KW_ELSEIF:
        return to_endif(vm, pc);
    case KW_ELSE:
        if (!at_stmt_start(vm, pc))
            bas_raise(vm, "Invalid syntax");
        return to_endif(vm, pc);
    case KW_ENDIF:
    case KW_ENDSELECT:
        return pc + 1;
    case KW_DO:
        return st_do(vm, pc);
    case KW_LOOP:
        return st_loop(vm, pc);
    case KW_EXITDO:
    case KW_CONTINUEDO: {
        if (vm->ndos <= vm->do_base)
            bas_raise(vm, "No DO loop is in effect");
        bas_expect_end(vm, pc + 1);
        doent *d = &vm->dos[vm->ndos - 1];
        if (kw == KW_CONTINUEDO)
            return d->loop_pc;
        vm->ndos--;
        return after_loop(vm, d->loop_pc);
    }
    case KW_FOR:
        return st_for(vm, pc);
    case KW_NEXT:
        return bas_st_next(vm, pc);
    case KW_EXITFOR:
        return st_exit_for(vm, pc, 0);
    case KW_CONTINUEFOR:
        return st_exit_for(vm, pc, 1);
    case KW_SELECT:
        return st_select(vm, pc);
    case KW_CASE:
    case KW_CASEELSE:
        return st_case(vm, pc);
    case KW_GOTO:
        return goto_cached(vm, pc, pc + 1);
    case KW_GOSUB: {
        int target = goto_cached(vm, pc, pc + 1);
        bas_expect_end(vm, pc + 2);
        bas_gosub(vm, target);
        return pc + 2;
    }
    case KW_ON:
        return st_on(vm, pc);
    case KW_RETURN:
    case KW_ENDSUB:
    case KW_ENDFUNCTION:
    case KW_EXITSUB:
    case KW_EXITFUNCTION:
        /* the firmware runs all of these through one command */
        if (vm->nframes == 0)
            bas_raise(vm, "Nothing to return to");
        return -1;
    case KW_END:
        if (bas_is_word(&vm->toks[pc + 1], W_TYPE))
            bas_raise(vm, "END TYPE without TYPE");
        if (bas_is_word(&vm->toks[pc + 1], W_NOEND)) {
            vm->noend = 1;
        } else if (!bas_stmt_end(&vm->toks[pc + 1])) {
            /* END cmd$: kept for the embedder to run at the prompt */
            int p = pc + 1;
            val v;
            bas_eval_str(vm, &p, &v);
            bas_expect_end(vm, p);
            char *c = bas_xmalloc(vm, (size_t)v.n + 1);
            memcpy(c, v.s, (size_t)v.n);
            c[v.n] = 0;
            free(vm->end_cmd);
            vm->end_cmd = c;
        }
        bas_flush(vm);
        bas_throw(vm, THROW_END);
    case KW_SUB:
    case KW_FUNCTION: {
        /* definitions are stepped over, never fallen into */
        const tok *n = &vm->toks[pc + 1];
        if (n->k == TK_NAME && vm->syms[n->x].sub >= 0 &&
            vm->subs[vm->syms[n->x].sub].def_pc == pc)
            return vm->subs[vm->syms[n->x].sub].after_pc;
        bas_raise(vm, "Invalid syntax");
    }
    default:
        break;
    }
    bas_raise(vm, "Unknown command");
}
