/* st_call.c - calls: GOSUB frames, SUB and FUNCTION calls with their
 * by-reference / BYVAL argument binding, parameter lists, and the statement
 * that starts with a name (extension command, SUB call or assignment). */
#include "bas_int.h"

#include <string.h>

int bas_match_rp(bas_vm *vm, int lp)
{
    tok *t = &vm->toks[lp];
    if (t->flags & TF_DONE)
        return t->v.j[0];
    int depth = 0, q = lp;
    for (;; q++) {
        const tok *u = &vm->toks[q];
        if (TOK_OPENS(u))
            depth++;
        else if (u->k == TK_RP && --depth == 0)
            break;
        else if (u->k == TK_EOL || u->k == TK_END || u->k == TK_COLON)
            bas_raise(vm, "No closing bracket");
    }
    t->v.j[0] = q;
    t->flags |= TF_DONE;
    return q;
}

static void push_frame(bas_vm *vm, int kind, int subi)
{
    if (kind == FR_GOSUB) {
        if (vm->ngosubs >= MAXGOSUB)
            bas_raise(vm, "Too many nested GOSUB");
        vm->ngosubs++;
    } else {
        if (vm->ncalls >= MAXCALL)
            bas_raise(vm, "Too many nested SUB/FUN");
        vm->ncalls++;
    }
    frame *f = &vm->frames[vm->nframes++];
    f->kind = (uint8_t)kind;
    f->sub = subi;
    f->local_base = vm->nlocals;
    f->for_base = vm->for_base;
    f->do_base = vm->do_base;
    f->level_save = vm->level;
    vm->for_base = vm->nfors;
    vm->do_base = vm->ndos;
}

static void pop_frame(bas_vm *vm)
{
    frame *f = &vm->frames[--vm->nframes];
    bas_pop_locals(vm, f->local_base);
    vm->nfors = vm->for_base;
    vm->ndos = vm->do_base;
    vm->for_base = f->for_base;
    vm->do_base = f->do_base;
    vm->level = f->level_save;
    if (f->kind == FR_GOSUB)
        vm->ngosubs--;
    else
        vm->ncalls--;
}

void bas_unwind_frames(bas_vm *vm, int nframes)
{
    while (vm->nframes > nframes)
        pop_frame(vm);
}

void bas_gosub(bas_vm *vm, int target)
{
    push_frame(vm, FR_GOSUB, -1);
    vm->level = vm->nframes; /* the routine gets its own LOCAL level */
    int saved = vm->stmt_pc;
    bas_exec_block(vm, target);
    vm->stmt_pc = saved;
    pop_frame(vm);
}

static int type_word(const tok *t)
{
    if (bas_is_word(t, W_INTEGER))
        return T_INT;
    if (bas_is_word(t, W_FLOAT))
        return T_FLT;
    if (bas_is_word(t, W_STRING))
        return T_STR;
    return T_NONE;
}

/* Errors here are the definition's fault and are reported at its line. */
void bas_parse_params(bas_vm *vm, sub *s)
{
    vm->err_pc = s->def_pc;
    int p = s->def_pc + 1;
    const tok *nm = &vm->toks[p];
    if (!s->is_fn && nm->sub)
        bas_raisef(vm, "Type specification is invalid: %c",
                   nm->sub == T_STR ? '$' : nm->sub == T_INT ? '%' : '!');
    p++;
    int br = 0;
    if (vm->toks[p].k == TK_LP) {
        br = 1;
        p++;
    } else if (s->is_fn) {
        bas_raise(vm, "Function definition");
    }
    param tmp[MAXPARAMS];
    int n = 0;
    if (!(br && vm->toks[p].k == TK_RP) && !(!br && bas_stmt_end(&vm->toks[p]))) {
        for (;;) {
            param pr;
            memset(&pr, 0, sizeof pr);
            if (bas_is_word(&vm->toks[p], W_BYVAL)) {
                pr.mode = 1;
                p++;
            } else if (bas_is_word(&vm->toks[p], W_BYREF)) {
                pr.mode = 2;
                p++;
            }
            const tok *t = &vm->toks[p];
            if (t->k != TK_NAME)
                bas_raise(vm, "Invalid syntax");
            pr.sym = t->x;
            pr.type = t->sub;
            pr.suffix = t->sub != 0;
            p++;
            if (vm->toks[p].k == TK_LP && vm->toks[p + 1].k == TK_RP) {
                pr.array = 1;
                p += 2;
            }
            if (bas_is_kw(&vm->toks[p], KW_AS)) {
                int ty = type_word(&vm->toks[p + 1]);
                int st = ty ? -1 : bas_type_word(vm, &vm->toks[p + 1]);
                if (st >= 0) {
                    if (pr.type)
                        bas_raise(vm, "Conflicting variable type");
                    ty = T_STRUCT;
                    pr.stype = (int16_t)st;
                }
                if (!ty)
                    bas_raise(vm, "Variable type");
                if (pr.type && pr.type != ty)
                    bas_raise(vm, "Conflicting variable type");
                pr.type = (uint8_t)ty;
                p += 2;
            }
            if (n >= MAXPARAMS)
                bas_raise(vm, "Argument list");
            tmp[n++] = pr;
            if (vm->toks[p].k != TK_COMMA)
                break;
            p++;
        }
    }
    if (br) {
        if (vm->toks[p].k != TK_RP)
            bas_raise(vm, "No closing bracket");
        p++;
    }
    if (s->is_fn && bas_is_kw(&vm->toks[p], KW_AS)) {
        int ty = type_word(&vm->toks[p + 1]);
        int st = ty ? -1 : bas_type_word(vm, &vm->toks[p + 1]);
        if (st >= 0 && !s->suffix) {
            ty = T_STRUCT;
            s->stype = (int16_t)st;
        }
        if (!ty)
            bas_raise(vm, "Variable type");
        if (s->suffix && s->suffix != ty)
            bas_raise(vm, "Conflicting variable type");
        s->type = (uint8_t)ty;
        p += 2;
    }
    bas_expect_end(vm, p);
    s->params = bas_xmalloc(vm, sizeof(param) * (size_t)(n ? n : 1));
    memcpy(s->params, tmp, sizeof(param) * (size_t)n);
    s->nparams = n;
    vm->err_pc = -1;
}

typedef struct argb {
    int kind; /* 0 missing, 1 value, 2 reference, 3 array, 4 structure */
    val v;
    lval lv;
    var *arr;
} argb;

static int ptype(bas_vm *vm, const param *p)
{
    int t = p->type ? p->type : vm->opt_default;
    if (t == T_NONE)
        bas_raise(vm, "Variable type not specified");
    return t;
}

static int plain_var_arg(bas_vm *vm, int a, int e)
{
    const tok *t = &vm->toks[a];
    if (t->k != TK_NAME)
        return 0;
    const sym *s = &vm->syms[t->x];
    if ((s->ext_fn >= 0 && bas_ext_suffix_fits(s, &vm->exts[s->ext_fn], t)) ||
        (s->sub >= 0 && vm->subs[s->sub].is_fn && (t->flags & TF_PAREN)))
        return 0;
    if (a + 1 == e)
        return 1;
    return vm->toks[a + 1].k == TK_LP && bas_match_rp(vm, a + 1) == e - 1 &&
           vm->toks[a + 2].k != TK_RP;
}

static _Noreturn void arg_text_err(bas_vm *vm, const char *what, int a, int e);

/* An argument that is exactly a member of a structure (p.x, ps(i).x):
 * passed by reference as the firmware does. */
static int struct_member_arg(bas_vm *vm, int a, int e, lval *lv)
{
    if (!vm->ntypes || vm->toks[a].k != TK_NAME)
        return 0;
    int p = a;
    if (!bas_struct_place(vm, &p, lv))
        return 0;
    if (lv->type == T_STRUCT)
        arg_text_err(vm, "Incompatible type: ", a, e);
    return p == e;
}

static _Noreturn void arg_text_err(bas_vm *vm, const char *what, int a, int e)
{
    int li = bas_line_of(vm, a);
    const char *txt = vm->text + vm->lines[li].text;
    int c0 = vm->toks[a].col, c1 = vm->toks[e - 1].col + vm->toks[e - 1].len;
    bas_raisef(vm, "%s%.*s", what, c1 - c0, txt + c0);
}

/* Evaluate the arguments in [pc, end) against s's parameters, in the
 * caller's scope, before any local of the callee exists. */
static int bind_args(bas_vm *vm, sub *s, int pc, int end, argb *ab)
{
    if (s->nparams < 0)
        bas_parse_params(vm, s);
    int n = 0, a = pc;
    if (pc >= end)
        return 0;
    for (;;) {
        int e = a, depth = 0;
        while (e < end && !(depth == 0 && vm->toks[e].k == TK_COMMA)) {
            depth += TOK_OPENS(&vm->toks[e]) ? 1 : vm->toks[e].k == TK_RP ? -1 : 0;
            e++;
        }
        if (n >= s->nparams)
            bas_raise(vm, "Argument list");
        const param *pr = &s->params[n];
        argb *b = &ab[n++];
        b->kind = 0;
        if (e > a) {
            int ty = ptype(vm, pr);
            if (pr->array) {
                const tok *t = &vm->toks[a];
                if (pr->mode == 1)
                    bas_raisef(vm, "Array as BYVAL not allowed %s", vm->syms[pr->sym].name);
                if (!(t->k == TK_NAME && e == a + 3 && vm->toks[a + 1].k == TK_LP &&
                      vm->toks[a + 2].k == TK_RP))
                    bas_raise(vm, "Expected an array");
                var *v = bas_lookup(vm, t, 0);
                if (!(v->flags & V_ARRAY))
                    bas_raise(vm, "Expected an array");
                if (v->type != ty)
                    arg_text_err(vm, "Incompatible type: ", a, e);
                if (ty == T_STRUCT && v->stype != pr->stype)
                    arg_text_err(vm, "Structure type mismatch: ", a, e);
                b->kind = 3;
                b->arr = v;
            } else if (ty == T_STRUCT) {
                /* structures go by reference only (as arrays do) */
                int p = a;
                if (!bas_struct_place(vm, &p, &b->lv) || p != e || b->lv.type != T_STRUCT)
                    arg_text_err(vm, "Expected a structure variable: ", a, e);
                if (b->lv.stype != pr->stype)
                    arg_text_err(vm, "Structure type mismatch: ", a, e);
                b->kind = 4;
            } else if (pr->mode != 1 && struct_member_arg(vm, a, e, &b->lv)) {
                if ((b->lv.type == T_STR) != (ty == T_STR))
                    arg_text_err(vm, "Incompatible type: ", a, e);
                if (b->lv.type == ty) {
                    b->kind = 2;
                } else {
                    if (pr->mode == 2)
                        bas_raisef(vm, "BYREF requires same types: %s", vm->syms[pr->sym].name);
                    bas_load_lval(vm, &b->lv, &b->v);
                    b->kind = 1;
                }
            } else if (pr->mode != 1 && plain_var_arg(vm, a, e) &&
                       !(bas_find_var(vm, vm->toks[a].x) &&
                         (bas_find_var(vm, vm->toks[a].x)->flags & V_CONST))) {
                int p = a;
                bas_lvalue(vm, &p, &b->lv);
                if ((b->lv.type == T_STR) != (ty == T_STR))
                    arg_text_err(vm, "Incompatible type: ", a, e);
                if (b->lv.type == ty) {
                    b->kind = 2;
                } else {
                    if (pr->mode == 2)
                        bas_raisef(vm, "BYREF requires same types: %s", vm->syms[pr->sym].name);
                    bas_load_lval(vm, &b->lv, &b->v);
                    b->kind = 1;
                }
            } else {
                if (pr->mode == 2)
                    bas_raisef(vm, "Variable required for BYREF %s", vm->syms[pr->sym].name);
                int p = a;
                bas_eval(vm, &p, &b->v);
                if (p != e)
                    bas_raise(vm, "Expression syntax");
                if ((b->v.t == T_STR) != (ty == T_STR))
                    arg_text_err(vm, "Incompatible type: ", a, e);
                b->kind = 1;
            }
        }
        if (e >= end)
            break;
        a = e + 1;
        if (a >= end) { /* trailing comma: one more empty argument */
            if (n >= s->nparams)
                bas_raise(vm, "Argument list");
            ab[n++].kind = 0;
            break;
        }
    }
    return n;
}

static void make_locals(bas_vm *vm, sub *s, argb *ab, int n)
{
    for (int i = 0; i < s->nparams; i++) {
        const param *pr = &s->params[i];
        int ty = ptype(vm, pr);
        argb *b = i < n ? &ab[i] : NULL;
        int kind = b ? b->kind : 0;
        var *v = bas_new_local(vm, pr->sym, ty, pr->suffix);
        if (kind == 3) {
            var *src = b->arr;
            v->flags |= V_ARRAY | V_REF;
            v->ndim = src->ndim;
            memcpy(v->dim, src->dim, sizeof v->dim);
            v->count = src->count;
            v->cap = src->cap;
            v->stype = src->stype;
            v->data = src->data;
        } else if (kind == 4) {
            v->flags |= V_REF;
            v->stype = b->lv.stype;
            v->data = b->lv.p;
        } else if (ty == T_STRUCT) {
            bas_raisef(vm, "Expected a structure variable: %s", vm->syms[pr->sym].name);
        } else if (kind == 2) {
            v->flags |= V_REF;
            v->cap = b->lv.cap;
            v->data = b->lv.p;
        } else if (pr->array) {
            bas_raise(vm, "Expected an array");
        } else {
            bas_var_storage(vm, v, MAXSTR);
            if (kind == 1) {
                lval lv = {v->type, v->cap, v->data, v, -1};
                bas_store(vm, &lv, &b->v);
            }
        }
    }
}

/* Run routine s with arguments [pc, end); for a FUNCTION *out gets its
 * value. */
static void invoke(bas_vm *vm, int subi, int pc, int end, val *out)
{
    sub *s = &vm->subs[subi];
    /* in the statement arena, not on the C stack: calls nest deeply */
    argb *ab = (argb *)bas_alloc(vm, sizeof(argb) * MAXPARAMS);
    int n = bind_args(vm, s, pc, end, ab);
    push_frame(vm, s->is_fn ? FR_FN : FR_SUB, subi);
    vm->level = vm->nframes;
    var *rv = NULL;
    if (s->is_fn) {
        int ty = s->type ? s->type : vm->opt_default;
        if (ty == T_NONE)
            bas_raise(vm, "Variable type not specified");
        rv = bas_new_local(vm, s->sym, ty, s->suffix != 0);
        rv->stype = s->stype;
        bas_var_storage(vm, rv, MAXSTR);
    }
    make_locals(vm, s, ab, n);
    int saved = vm->stmt_pc;
    bas_exec_block(vm, s->body_pc);
    vm->stmt_pc = saved;
    if (rv) {
        out->t = rv->type;
        if (rv->type == T_INT)
            out->i = rv->inl.i;
        else if (rv->type == T_FLT)
            out->f = rv->inl.f;
        else if (rv->type == T_STRUCT) {
            /* the structure's bytes outlive the callee's locals */
            size_t sz = (size_t)vm->types[rv->stype].size;
            uint8_t *c = bas_alloc(vm, sz);
            memcpy(c, rv->data, sz);
            out->s = c;
            out->n = (int)sz;
            out->i = rv->stype;
        } else {
            const uint8_t *q = rv->data;
            *out = bas_mkstr(vm, q + 1, q[0]);
        }
    }
    pop_frame(vm);
}

void bas_call_sub(bas_vm *vm, int subi, int pc, int end)
{
    invoke(vm, subi, pc, end, NULL);
}

void bas_call_fn(bas_vm *vm, int subi, int *pc, val *out)
{
    int lp = *pc + 1;
    while (vm->toks[lp].k != TK_LP)
        lp++;
    int rp = bas_match_rp(vm, lp);
    invoke(vm, subi, lp + 1, rp, out);
    *pc = rp + 1;
}

int bas_call_mm_end(bas_vm *vm)
{
    int s = bas_find_sym(vm, "MM.END", 6);
    if (s < 0 || vm->syms[s].sub < 0 || vm->subs[vm->syms[s].sub].is_fn)
        return 0;
    bas_call_sub(vm, vm->syms[s].sub, 0, 0);
    return 1;
}

static int stmt_end_pc(bas_vm *vm, int p)
{
    while (!bas_stmt_end(&vm->toks[p]))
        p++;
    return p;
}

int bas_st_name(bas_vm *vm, int pc)
{
    const tok *t = &vm->toks[pc];
    const sym *s = &vm->syms[t->x];
    /* a name with a type suffix (map%() = ...) is a variable, never a
     * command, as the firmware's tokenizer has it */
    if (s->ext_cmd >= 0 && !t->sub) {
        int end = stmt_end_pc(vm, pc + 1);
        bas_ext_command(vm, s->ext_cmd, pc + 1, end);
        return end;
    }
    if (s->sub >= 0 && !vm->subs[s->sub].is_fn) {
        int subi = s->sub;
        if (t->sub)
            bas_raise(vm, "Type specification");
        int p = pc + 1, end;
        if (vm->toks[p].k == TK_LP) {
            int rp = bas_match_rp(vm, p);
            if (bas_stmt_end(&vm->toks[rp + 1])) {
                bas_call_sub(vm, subi, p + 1, rp);
                return rp + 1;
            }
            /* `name(args);` / `name(args))`: the firmware's argument
             * splitter ends a bracketed list at its ')' and ignores what
             * follows (sptools' tests write a stray ';' or ')' there) */
            if (vm->toks[rp + 1].k == TK_SEMI || vm->toks[rp + 1].k == TK_RP) {
                end = stmt_end_pc(vm, rp + 1);
                bas_call_sub(vm, subi, p + 1, rp);
                return end;
            }
        }
        end = stmt_end_pc(vm, p);
        bas_call_sub(vm, subi, p, end);
        return end;
    }
    if (t->x == W_TYPE && t->sub == 0 && vm->ntypes && !(t->flags & TF_PAREN) &&
        vm->toks[pc + 1].k == TK_NAME)
        return bas_struct_skip_type(vm, pc);
    if (t->x == W_CLEAR && t->sub == 0 && !(t->flags & TF_PAREN) &&
        !(vm->toks[pc + 1].k == TK_OP && vm->toks[pc + 1].x == OP_EQ))
        return bas_st_clear(vm, pc);
    return bas_st_assign(vm, pc);
}

/* The SUB (want_fn 0) or FUNCTION (1) whose name the string expression at
 * *p gives, for CALL and CALL(); *p moves past the expression. */
static int named_routine(bas_vm *vm, int *p, int want_fn)
{
    const char *unknown = want_fn ? "Unknown user function" : "Unknown user subroutine";
    val v;
    bas_eval_str(vm, p, &v);
    char up[MAXNAME + 1];
    int n = v.n;
    /* "name()" names the routine as "name" does: the firmware's CALL runs
     * the string as the start of a call (sptools: CALL "tr.process_" + k$ + "()") */
    while (n > 0 && v.s[n - 1] == ' ')
        n--;
    if (n > 2 && v.s[n - 1] == ')') {
        int k = n - 2;
        while (k > 0 && v.s[k] == ' ')
            k--;
        if (v.s[k] == '(')
            for (n = k; n > 0 && v.s[n - 1] == ' '; n--) {
            }
    }
    if (n < 1 || n > MAXNAME)
        bas_raise(vm, unknown);
    if (n > 1 && (v.s[n - 1] == '$' || v.s[n - 1] == '%' || v.s[n - 1] == '!'))
        n--; /* "f$" names FUNCTION f$: the suffix is not in the symbol */
    for (int i = 0; i < n; i++)
        up[i] = (char)(v.s[i] >= 'a' && v.s[i] <= 'z' ? v.s[i] - 32 : v.s[i]);
    int s = bas_find_sym(vm, up, n);
    if (s < 0 || vm->syms[s].sub < 0 || vm->subs[vm->syms[s].sub].is_fn != want_fn)
        bas_raise(vm, unknown);
    return vm->syms[s].sub;
}

void bas_call_fn_named(bas_vm *vm, int *pc, val *out)
{
    int lp = *pc + 1, rp = bas_match_rp(vm, lp), p = lp + 1;
    int subi = named_routine(vm, &p, 1);
    if (vm->toks[p].k == TK_COMMA)
        p++;
    else if (p != rp)
        bas_raise(vm, "Invalid syntax");
    invoke(vm, subi, p, rp, out);
    *pc = rp + 1;
}

/* CALL name$ [, args]: the SUB named by a string. */
int bas_st_call(bas_vm *vm, int pc)
{
    int p = pc + 1;
    int subi = named_routine(vm, &p, 0);
    int end = stmt_end_pc(vm, p);
    if (vm->toks[p].k == TK_COMMA)
        p++;
    else if (p != end)
        bas_raise(vm, "Invalid syntax");
    bas_call_sub(vm, subi, p, end);
    return end;
}
