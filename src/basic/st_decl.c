/* st_decl.c - declarations and assignment: LET / implied LET, the raymite
 * whole-array list assignment, DIM, LOCAL, STATIC, CONST, ERASE, OPTION and
 * INC. */
#include "bas_int.h"

#include <stdlib.h>
#include <string.h>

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

/* [raymite extension] "arr() = v, v, ..." stores the values in storage
 * order, as the raycaster manual's Quick Start writes it; the firmware
 * rejects it with "Dimensions" (spec 2.7), as do we with BAS_OPT_STRICT.
 * Fewer values leave the rest unchanged; more are an error. */
static int array_list(bas_vm *vm, int pc)
{
    if (vm->opt_strict)
        bas_raise(vm, "Dimensions");
    const tok *t = &vm->toks[pc];
    var *v = bas_lookup(vm, t, 0);
    if (!(v->flags & V_ARRAY))
        bas_raise(vm, "Array dimensions");
    if (v->flags & V_CONST)
        bas_raise(vm, "Cannot change a constant");
    int p = pc + 4;
    if (v->type == T_STRUCT)
        bas_raise(vm, "Dimensions");
    size_t es = bas_var_esize(vm, v);
    for (int k = 0;; k++) {
        if (k >= v->count)
            bas_raise(vm, "Number of initialising values");
        val x;
        bas_eval(vm, &p, &x);
        lval lv = {v->type, v->cap, (char *)v->data + (size_t)k * es, v, -1};
        bas_store(vm, &lv, &x);
        if (vm->toks[p].k != TK_COMMA)
            break;
        p++;
    }
    bas_expect_end(vm, p);
    return p;
}

int bas_st_assign(bas_vm *vm, int pc)
{
    const tok *t = &vm->toks[pc];
    const tok *n = t + 1;
    int p;
    if (t->k != TK_NAME)
        bas_raise(vm, "Invalid syntax");
    if (vm->ntypes) {
        lval lv;
        p = pc;
        if (bas_struct_place(vm, &p, &lv)) {
            if (!(vm->toks[p].k == TK_OP && vm->toks[p].x == OP_EQ))
                bas_raise(vm, "Unknown command");
            p++;
            if (lv.type == T_STRUCT) {
                bas_struct_assign(vm, &lv, &p);
            } else {
                val x;
                bas_eval(vm, &p, &x);
                bas_store(vm, &lv, &x);
            }
            if (!bas_stmt_end(&vm->toks[p]))
                bas_raise(vm, "Expression syntax");
            return p;
        }
    }
    if (n->k == TK_OP && n->x == OP_EQ) {
        /* the common case, kept short: scalar = expression */
        var *v = bas_lookup(vm, t, 1);
        if (v->type == T_STRUCT)
            bas_raise(vm, "Invalid structure type");
        if (v->flags & (V_CONST | V_ARRAY))
            bas_raise(vm, v->flags & V_CONST ? "Cannot change a constant" : "Array dimensions");
        p = pc + 2;
        val x;
        bas_eval(vm, &p, &x);
        if (!bas_stmt_end(&vm->toks[p]))
            bas_raise(vm, "Expression syntax");
        if (v->type == T_INT && x.t == T_INT)
            *(int64_t *)v->data = x.i; /* data: by-reference and STATIC alias */
        else if (v->type == T_FLT && x.t == T_FLT)
            *(double *)v->data = x.f;
        else {
            lval lv = {v->type, v->cap, v->data, v, -1};
            bas_store(vm, &lv, &x);
        }
        return p;
    }
    if (n->k == TK_LP) {
        int rp = bas_match_rp(vm, pc + 1);
        const tok *a = &vm->toks[rp + 1];
        if (!(a->k == TK_OP && a->x == OP_EQ))
            bas_raise(vm, "Unknown command");
        if (rp == pc + 2)
            return array_list(vm, pc);
    } else if (!(n->k == TK_OP && n->x == OP_EQ)) {
        bas_raise(vm, "Unknown command");
    }
    p = pc;
    lval lv;
    bas_lvalue(vm, &p, &lv);
    p++; /* '=' */
    val x;
    bas_eval(vm, &p, &x);
    if (!bas_stmt_end(&vm->toks[p]))
        bas_raise(vm, "Expression syntax");
    bas_store(vm, &lv, &x);
    return p;
}

/* Skip an initialiser we do not evaluate (STATIC on a later call). */
static int skip_expr(bas_vm *vm, int p)
{
    int depth = 0;
    for (;; p++) {
        const tok *t = &vm->toks[p];
        if (bas_stmt_end(t) || (depth == 0 && t->k == TK_COMMA))
            return p;
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
}

static var *find_static(bas_vm *vm, int owner, int s)
{
    for (var *v = vm->statics; v; v = v->gnext)
        if (v->owner == owner && v->sym == s)
            return v;
    return NULL;
}

/* DIM x AS type = (v, v, ...): every member of every element in storage
 * order, the elements of an array member one after another (the
 * firmware's texts). */
static int struct_init(bas_vm *vm, var *v, int p)
{
    if (vm->toks[p].k != TK_LP)
        bas_raise(vm, "Expected '(' for structure initialisation");
    p++;
    const stype *sd = &vm->types[v->stype];
    int n = (v->flags & V_ARRAY) ? v->count : 1;
    for (int e = 0; e < n; e++) {
        uint8_t *base = (uint8_t *)v->data + (size_t)e * (size_t)sd->size;
        for (int mi = 0; mi < sd->nmem; mi++) {
            const smember *m = &sd->m[mi];
            for (int k = 0; k < m->count; k++) {
                if (vm->toks[p].k == TK_RP || bas_stmt_end(&vm->toks[p]))
                    bas_raise(vm, "Not enough initialisation values");
                if (m->type == T_STRUCT)
                    bas_raise(vm, "Unsupported member type in initialisation");
                val x;
                bas_eval(vm, &p, &x);
                lval lv = {m->type, m->cap, base + m->off + (size_t)k * (size_t)m->esize, v, -1};
                bas_store(vm, &lv, &x);
                if (vm->toks[p].k == TK_COMMA)
                    p++;
                else if (vm->toks[p].k != TK_RP)
                    bas_raise(vm, "Expected ',' or ')' in structure initialisation");
            }
        }
    }
    if (vm->toks[p].k != TK_RP)
        bas_raise(vm, "Expected ')' at end of structure initialisation");
    return p + 1;
}

enum { D_DIM, D_LOCAL, D_STATIC };

static int st_dim(bas_vm *vm, int pc, int kind)
{
    if (kind != D_DIM && vm->nframes == 0)
        bas_raise(vm, "Invalid here");
    int p = pc + 1;
    int as_first = 0;
    if (bas_is_kw(&vm->toks[p], KW_AS)) {
        as_first = 1;
        p++;
    }
    int gtype = type_word(&vm->toks[p]);
    int gstype = gtype ? -1 : bas_type_word(vm, &vm->toks[p]);
    if (gstype >= 0 && !as_first && vm->toks[p + 1].k != TK_NAME)
        gstype = -1; /* DIM name ...: a variable named like a TYPE; DIM type name is a structure */
    if (gstype >= 0)
        gtype = T_STRUCT;
    if (gtype)
        p++;
    else if (as_first)
        bas_raise(vm, "Variable type");
    for (;;) {
        const tok *nt = &vm->toks[p];
        if (nt->k != TK_NAME) {
            if (nt->k == TK_BAD && nt->x == BADTOK_NAME_LONG)
                bas_raise(vm, "Variable name too long");
            bas_raise(vm, "Invalid syntax");
        }
        int s = nt->x, suffix = nt->sub;
        p++;
        if (gtype && suffix && suffix != gtype)
            bas_raise(vm, "Conflicting variable type");
        int ndim = 0;
        int32_t dims[MAXDIM];
        int64_t count = 1;
        if (vm->toks[p].k == TK_LP) {
            p++;
            if (vm->toks[p].k == TK_RP)
                bas_raise(vm, "Dimensions");
            for (;;) {
                int64_t ub = bas_eval_int(vm, &p);
                if (ndim >= MAXDIM || ub <= vm->opt_base || ub > 0x7fffffff)
                    bas_raise(vm, "Dimensions");
                dims[ndim++] = (int32_t)(ub - vm->opt_base + 1);
                count *= ub - vm->opt_base + 1;
                if (count > 0x7fffffff / 256)
                    bas_raise(vm, "Not enough memory");
                if (vm->toks[p].k == TK_COMMA) {
                    p++;
                    continue;
                }
                if (vm->toks[p].k != TK_RP)
                    bas_raise(vm, "Dimensions");
                p++;
                break;
            }
        }
        int cap = MAXSTR;
        if (bas_is_word(&vm->toks[p], W_LENGTH)) {
            p++;
            int64_t l = bas_eval_int_before_eq(vm, &p);
            if (l < 1 || l > MAXSTR)
                bas_range(vm, l, 1, MAXSTR);
            cap = (int)l;
        }
        int astype = 0, stix = gstype;
        if (bas_is_kw(&vm->toks[p], KW_AS)) {
            if (gtype)
                bas_raise(vm, "Type specified twice");
            astype = type_word(&vm->toks[p + 1]);
            if (!astype && (stix = bas_type_word(vm, &vm->toks[p + 1])) >= 0)
                astype = T_STRUCT;
            if (!astype)
                bas_raise(vm, "Variable type");
            if (suffix && suffix != astype)
                bas_raise(vm, "Conflicting variable type");
            p += 2;
        }
        if (gtype == T_STRUCT && suffix)
            bas_raise(vm, "Conflicting variable type");
        int type = suffix ? suffix : astype ? astype : gtype ? gtype : vm->opt_default;
        if (type == T_NONE)
            bas_raise(vm, "Variable type not specified");
        /* far beyond any PicoMite heap; keeps a typo from taking the host.
         * Checked against what is left of MAXVARMEM too, before the
         * variable exists, so a refused DIM leaves no name behind. */
        int64_t esz = type == T_STR ? cap + 1 : type == T_STRUCT ? vm->types[stix].size : 8;
        int64_t need = count * esz;
        if (need > ((int64_t)256 << 20) ||
            (kind != D_STATIC && (ndim || type == T_STR || type == T_STRUCT) &&
             (size_t)need > MAXVARMEM - vm->var_bytes))
            bas_raise(vm, "Not enough memory");
        if (vm->syms[s].sub >= 0)
            bas_raisef(vm, "A sub/fun has the same name: %s", vm->syms[s].name);
        var *v = NULL;
        int fresh = 1;
        if (kind == D_DIM) {
            if (vm->syms[s].global)
                bas_raise_name(vm, s, " already declared");
            v = bas_new_global(vm, s, type, suffix != 0);
            v->stype = (int16_t)stix;
        } else if (kind == D_LOCAL) {
            var *l = vm->syms[s].local;
            if (l && l->level == vm->level)
                bas_raise_name(vm, s, " already declared");
            v = bas_new_local(vm, s, type, suffix != 0);
            v->stype = (int16_t)stix;
        } else {
            frame *f = &vm->frames[vm->nframes - 1];
            int owner = f->sub;
            const char *rn = owner >= 0 ? vm->syms[vm->subs[owner].sym].name : "";
            if (strlen(rn) + 1 + vm->syms[s].len > MAXNAME)
                bas_raise(vm, "Variable name too long");
            var *st = find_static(vm, owner, s);
            var *l = vm->syms[s].local;
            if (l && l->level == vm->level) {
                if (!st || l->data != st->data)
                    bas_raise_name(vm, s, " already declared");
                fresh = 0; /* the same STATIC again in this call */
                v = NULL;
            } else {
                if (!st) {
                    st = bas_xcalloc(vm, sizeof *st);
                    st->type = (uint8_t)type;
                    st->stype = (int16_t)stix;
                    st->flags = suffix ? V_SUFFIX : 0;
                    st->sym = s;
                    st->owner = owner;
                    st->level = -1;
                    st->ndim = (uint8_t)ndim;
                    memcpy(st->dim, dims, sizeof(int32_t) * (size_t)ndim);
                    st->count = (int32_t)count;
                    if (ndim)
                        st->flags |= V_ARRAY;
                    st->data = &st->inl;
                    st->gnext = vm->statics;
                    vm->statics = st;
                    bas_var_storage(vm, st, cap);
                    if (ndim)
                        vm->array_made = 1;
                } else {
                    fresh = 0;
                }
                var *a = bas_new_local(vm, s, st->type, st->flags & V_SUFFIX);
                a->stype = st->stype;
                a->flags |= V_REF | (st->flags & V_ARRAY);
                a->ndim = st->ndim;
                memcpy(a->dim, st->dim, sizeof a->dim);
                a->count = st->count;
                a->cap = st->cap;
                a->data = st->data;
                v = a;
            }
        }
        if (kind != D_STATIC) {
            v->ndim = (uint8_t)ndim;
            memcpy(v->dim, dims, sizeof(int32_t) * (size_t)ndim);
            v->count = (int32_t)count;
            if (ndim) {
                v->flags |= V_ARRAY;
                vm->array_made = 1;
            }
            bas_var_storage(vm, v, cap);
        }
        if (vm->toks[p].k == TK_OP && vm->toks[p].x == OP_EQ) {
            p++;
            if (!fresh) {
                if ((ndim || type == T_STRUCT) && vm->toks[p].k == TK_LP)
                    p = bas_match_rp(vm, p) + 1;
                else
                    p = skip_expr(vm, p);
            } else if (type == T_STRUCT) {
                p = struct_init(vm, v, p);
            } else if (ndim) {
                if (vm->toks[p].k != TK_LP)
                    bas_raise(vm, "Number of initialising values");
                p++;
                size_t es = bas_var_esize(vm, v);
                for (int k = 0;; k++) {
                    if (k >= v->count)
                        bas_raise(vm, "Number of initialising values");
                    val x;
                    bas_eval(vm, &p, &x);
                    lval lv = {v->type, v->cap, (char *)v->data + (size_t)k * es, v, -1};
                    bas_store(vm, &lv, &x);
                    if (vm->toks[p].k == TK_COMMA) {
                        p++;
                        continue;
                    }
                    if (vm->toks[p].k != TK_RP)
                        bas_raise(vm, "No closing bracket");
                    if (k + 1 != v->count)
                        bas_raise(vm, "Number of initialising values");
                    p++;
                    break;
                }
            } else {
                val x;
                bas_eval(vm, &p, &x);
                lval lv = {v->type, v->cap, v->data, v, -1};
                bas_store(vm, &lv, &x);
                /* the firmware reads one value and ignores the rest of the
                 * variable's text: `DIM STRING s$ = "L" LENGTH 1` is a
                 * 255-byte s$ (programs have it) */
                p = skip_expr(vm, p);
            }
        }
        if (vm->toks[p].k == TK_COMMA) {
            p++;
            continue;
        }
        bas_expect_end(vm, p);
        return p;
    }
}

static int st_const(bas_vm *vm, int pc)
{
    int p = pc + 1;
    for (;;) {
        const tok *nt = &vm->toks[p];
        if (nt->k != TK_NAME)
            bas_raise(vm, "Invalid syntax");
        int s = nt->x, suffix = nt->sub;
        if (vm->toks[p + 1].k == TK_LP)
            bas_raise(vm, "Invalid constant");
        if (!(vm->toks[p + 1].k == TK_OP && vm->toks[p + 1].x == OP_EQ))
            bas_raise(vm, "Invalid syntax");
        p += 2;
        val x;
        bas_eval(vm, &p, &x);
        if (suffix && suffix != x.t)
            bas_raise(vm, "Invalid constant");
        if (vm->syms[s].sub >= 0)
            bas_raisef(vm, "A sub/fun has the same name: %s", vm->syms[s].name);
        var *v;
        if (vm->nframes == 0) {
            if (vm->syms[s].global)
                bas_raise_name(vm, s, " already declared");
            v = bas_new_global(vm, s, x.t, suffix != 0);
        } else {
            var *l = vm->syms[s].local;
            if (l && l->level == vm->level)
                bas_raise_name(vm, s, " already declared");
            v = bas_new_local(vm, s, x.t, suffix != 0);
        }
        bas_var_storage(vm, v, MAXSTR);
        lval lv = {v->type, v->cap, v->data, v, -1};
        bas_store(vm, &lv, &x);
        v->flags |= V_CONST;
        if (vm->toks[p].k != TK_COMMA) {
            bas_expect_end(vm, p);
            return p;
        }
        p++;
    }
}

static int st_erase(bas_vm *vm, int pc)
{
    int p = pc + 1;
    for (;;) {
        const tok *nt = &vm->toks[p];
        if (nt->k != TK_NAME)
            bas_raise(vm, "Invalid syntax");
        var *v = vm->syms[nt->x].global;
        if (!v)
            bas_raisef(vm, "Cannot find %s", vm->syms[nt->x].name);
        p++;
        if (vm->toks[p].k == TK_LP && vm->toks[p + 1].k == TK_RP)
            p += 2;
        bas_erase_global(vm, v);
        if (vm->toks[p].k != TK_COMMA) {
            bas_expect_end(vm, p);
            return p;
        }
        p++;
    }
}

var *bas_data_owner(bas_vm *vm, const void *data)
{
    for (var *v = vm->globals; v; v = v->gnext)
        if (v->data == data && !(v->flags & V_REF))
            return v;
    for (var *v = vm->statics; v; v = v->gnext)
        if (v->data == data && !(v->flags & V_REF))
            return v;
    for (int i = 0; i < vm->nlocals; i++)
        if (vm->locals[i].data == data && !(vm->locals[i].flags & V_REF))
            return &vm->locals[i];
    return NULL;
}

/* Gives every alias of old (by-reference parameters, a STATIC's local
 * name) the array's new shape, so none keeps a pointer to freed memory. */
static void patch_aliases(bas_vm *vm, const void *old, const var *owner)
{
    for (int i = 0; i < vm->nlocals; i++) {
        var *a = &vm->locals[i];
        if (a != owner && a->data == old) {
            a->data = owner->data;
            a->ndim = owner->ndim;
            memcpy(a->dim, owner->dim, sizeof a->dim);
            a->count = owner->count;
        }
    }
}

/* REDIM [PRESERVE] a(d1 [, d2 ...]) [, b(...) ...]: an existing array gets
 * new dimensions; PRESERVE keeps the elements that still fit, in storage
 * order (only the last dimension may change), otherwise every element is
 * 0 or "". The type and string LENGTH stay. */
static int st_redim(bas_vm *vm, int pc)
{
    int p = pc + 1;
    int preserve = 0;
    if (bas_is_word(&vm->toks[p], W_PRESERVE)) {
        preserve = 1;
        p++;
    }
    for (;;) {
        const tok *nt = &vm->toks[p];
        if (nt->k != TK_NAME || vm->toks[p + 1].k != TK_LP)
            bas_raise(vm, "Invalid syntax");
        var *v = bas_lookup(vm, nt, 0);
        if (!(v->flags & V_ARRAY)) {
            /* the firmware names the argument as written: "x(3)" */
            int rp = bas_match_rp(vm, p + 1);
            const char *txt = vm->text + vm->lines[bas_line_of(vm, p)].text;
            int c0 = nt->col, c1 = vm->toks[rp].col + 1;
            bas_raisef(vm, "%.*s is not an array ", c1 - c0 > 40 ? 40 : c1 - c0, txt + c0);
        }
        p += 2;
        int32_t dims[MAXDIM];
        int ndim = 0;
        int64_t count = 1;
        for (;;) {
            int64_t ub = bas_eval_int(vm, &p);
            if (ndim >= MAXDIM || ub <= vm->opt_base || ub > 0x7fffffff)
                bas_raise(vm, "Dimensions");
            dims[ndim++] = (int32_t)(ub - vm->opt_base + 1);
            count *= ub - vm->opt_base + 1;
            if (count > 0x7fffffff / 256)
                bas_raise(vm, "Not enough memory");
            if (vm->toks[p].k == TK_COMMA) {
                p++;
                continue;
            }
            if (vm->toks[p].k != TK_RP)
                bas_raise(vm, "Dimensions");
            p++;
            break;
        }
        if (preserve && v->count > 0 &&
            (ndim != v->ndim || memcmp(dims, v->dim, sizeof(int32_t) * (size_t)(ndim - 1)) != 0))
            bas_raise(vm, "Only the last array index can be changed");
        var *owner = bas_data_owner(vm, v->data);
        if (!owner)
            bas_raise(vm, "Invalid variable");
        size_t es = bas_var_esize(vm, owner);
        size_t bytes = es * (size_t)count;
        size_t room = MAXVARMEM - vm->var_bytes + owner->bytes;
        void *data = bytes <= room ? calloc(1, bytes) : NULL;
        if (!data)
            bas_raise(vm, "Not enough memory");
        void *old = owner->data;
        if (preserve)
            memcpy(data, old, owner->bytes < bytes ? owner->bytes : bytes);
        /* FOR loops over an element would point at freed memory */
        for (int i = 0; i < vm->nfors; i++)
            if ((char *)vm->fors[i].p >= (char *)old &&
                (char *)vm->fors[i].p < (char *)old + owner->bytes) {
                vm->nfors = i;
                break;
            }
        vm->var_bytes -= owner->bytes;
        if (owner->bytes) {
            bas_mem_forget(vm, old, owner->bytes);
            free(old);
        }
        owner->data = data;
        owner->bytes = bytes;
        vm->var_bytes += bytes;
        owner->ndim = (uint8_t)ndim;
        memset(owner->dim, 0, sizeof owner->dim);
        memcpy(owner->dim, dims, sizeof(int32_t) * (size_t)ndim);
        owner->count = (int32_t)count;
        patch_aliases(vm, old, owner);
        if (vm->toks[p].k != TK_COMMA)
            break;
        p++;
    }
    bas_expect_end(vm, p);
    return p;
}

/* CLEAR: every variable is deleted (at the program's top level only) */
int bas_st_clear(bas_vm *vm, int pc)
{
    bas_expect_end(vm, pc + 1);
    if (vm->level > 0)
        bas_raise(vm, "Invalid in a subroutine");
    vm->nfors = 0; /* their loop variables are gone */
    bas_free_globals(vm);
    return pc + 1;
}

/* OPTION DEFAULT MODE n is the prompt's saved option (the embedder's
 * OPTION command), not OPTION DEFAULT type */
static int default_mode(bas_vm *vm, const tok *u)
{
    return u->k == TK_NAME && u->sub == 0 && u->x == bas_find_sym(vm, "MODE", 4);
}

static int is_nocheck(bas_vm *vm, const tok *t)
{
    return t->k == TK_NAME && t->sub == 0 && t->x == bas_find_sym(vm, "NOCHECK", 7);
}

/* OPTION DEFAULT COLOURS fc, bc (option_fw.c) */
static int default_colours(bas_vm *vm, const tok *u)
{
    return u->k == TK_NAME && u->sub == 0 &&
           (u->x == bas_find_sym(vm, "COLOURS", 7) || u->x == bas_find_sym(vm, "COLORS", 6));
}

static int st_option(bas_vm *vm, int pc)
{
    int p = pc + 1;
    const tok *t = &vm->toks[p];
    if (bas_is_word(t, W_EXPLICIT)) {
        /* the firmware ignores what follows (OPTION EXPLICIT ON) */
        vm->opt_explicit = 1;
        return bas_skip_stmt(vm, p);
    } else if (t->k == TK_NAME && t->sub == 0 && t->x == W_CONSOLE) {
        const tok *u = t + 1;
        int where = bas_is_word(u, W_BOTH) ? 3 : bas_is_word(u, W_SERIAL) ? 1
                  : bas_is_word(u, W_SCREEN) ? 2 : bas_is_word(u, W_NONE) ? 0 : -1;
        if (where < 0)
            bas_raise(vm, "Invalid syntax");
        bas_flush(vm);
        if (vm->host.console)
            vm->host.console(vm->host.ctx, where);
        return bas_skip_stmt(vm, p + 1);
    } else if (bas_is_word(t, W_DEFAULT) && !default_mode(vm, t + 1) && !default_colours(vm, t + 1)) {
        const tok *u = &vm->toks[p + 1];
        int ty = type_word(u);
        if (!ty && !bas_is_word(u, W_NONE))
            bas_raise(vm, "Invalid syntax");
        vm->opt_default = (uint8_t)ty;
        p += 2;
    } else if (bas_is_word(t, W_BASE)) {
        p++;
        if (vm->array_made)
            bas_raise(vm, "Must be before DIM or LOCAL");
        int64_t b = bas_eval_int(vm, &p);
        if (b < 0 || b > 1)
            bas_range(vm, b, 0, 1);
        vm->opt_base = (uint8_t)b;
    } else if (bas_is_word(t, W_ANGLE)) {
        const tok *u = &vm->toks[p + 1];
        if (bas_is_word(u, W_DEGREES))
            vm->opt_degrees = 1;
        else if (bas_is_word(u, W_RADIANS))
            vm->opt_degrees = 0;
        else
            bas_raise(vm, "Invalid syntax");
        p += 2;
    } else if (bas_is_word(t, W_BREAK)) {
        p++;
        int64_t k = bas_eval_int(vm, &p);
        /* the firmware keeps any integer; only 1..255 can match a key */
        vm->opt_break = k >= INT32_MIN && k <= INT32_MAX ? (int)k : -1;
    } else if (bas_is_word(t, W_ESCAPE)) {
        vm->opt_escape = 1;
        return bas_skip_stmt(vm, p);
    } else if (bas_is_word(t, W_CONTINUATION) && bas_is_word(t + 1, W_LINES)) {
        /* [compat] a persistent option in the firmware that takes effect
         * when a program is loaded; here it is the loader switch
         * BAS_OPT_CONTINUATION (raymite --continuation), so running the
         * statement changes nothing. */
        const tok *u = t + 2;
        if (!(bas_is_word(u, W_ON) || bas_is_word(u, W_OFF) ||
              bas_is_word(u, W_ENABLE) || bas_is_word(u, W_DISABLE) ||
              bas_is_kw(u, KW_ON)))
            bas_raise(vm, "Invalid syntax");
        p += 3;
    } else {
        /* the firmware's other names (option_fw.c), then the prompt's
         * saved ones (LIST, CASE, TAB, ...): an embedder's command OPTION */
        int sy = bas_find_sym(vm, "OPTION", 6);
        int oc = sy >= 0 ? vm->syms[sy].ext_cmd : -1;
        int end = p;
        while (!bas_stmt_end(&vm->toks[end]))
            end++;
        if (is_nocheck(vm, t)) {
            /* ON / OFF; anything else is ignored, as the firmware */
            const tok *u = t + 1;
            if (bas_is_kw(u, KW_ON) || bas_is_word(u, W_ON))
                vm->opt_nocheck = 1;
            else if (bas_is_word(u, W_OFF))
                vm->opt_nocheck = 0;
            return end;
        }
        bas_option_fw(vm, p, end, oc >= 0);
        if (oc < 0) /* bas_option_fw raised already; kept for safety */
            bas_raise(vm, "Invalid Option");
        bas_ext_command(vm, oc, p, end);
        return end;
    }
    bas_expect_end(vm, p);
    return p;
}

static int st_inc(bas_vm *vm, int pc)
{
    int p = pc + 1;
    lval lv;
    bas_lvalue(vm, &p, &lv);
    val cur, by;
    bas_load_lval(vm, &lv, &cur);
    if (vm->toks[p].k == TK_COMMA) {
        p++;
        bas_eval(vm, &p, &by);
        /* the firmware evaluates the amount with nothing after it checked:
         * a stray ')' ends it and the rest is unread (splib's twm.inc) */
        if (vm->toks[p].k == TK_RP)
            while (!bas_stmt_end(&vm->toks[p]))
                p++;
    } else {
        if (lv.type == T_STR)
            bas_raise(vm, "Argument count");
        by.t = T_INT;
        by.i = 1;
    }
    bas_expect_end(vm, p);
    if (lv.type == T_STR) {
        if (by.t != T_STR)
            bas_raise(vm, "Expected a string");
        if (cur.n + by.n > lv.cap)
            bas_raise(vm, "String too long");
        uint8_t *q = lv.p;
        memcpy(q + 1 + q[0], by.s, (size_t)by.n);
        q[0] = (uint8_t)(q[0] + by.n);
        return p;
    }
    if (by.t == T_STR)
        bas_raise(vm, "Expected a number");
    val r;
    if (cur.t == T_INT && by.t == T_INT) {
        r.t = T_INT;
        r.i = (int64_t)((uint64_t)cur.i + (uint64_t)by.i);
    } else {
        r.t = T_FLT;
        r.f = bas_tonum(vm, &cur) + bas_tonum(vm, &by);
    }
    bas_store(vm, &lv, &r);
    return p;
}

int bas_st_decl(bas_vm *vm, int kw, int pc)
{
    switch (kw) {
    case KW_LET:
        return bas_st_assign(vm, pc + 1);
    case KW_DIM:
        return st_dim(vm, pc, D_DIM);
    case KW_LOCAL:
        return st_dim(vm, pc, D_LOCAL);
    case KW_STATIC:
        return st_dim(vm, pc, D_STATIC);
    case KW_CONST:
        return st_const(vm, pc);
    case KW_ERASE:
        return st_erase(vm, pc);
    case KW_OPTION:
        return st_option(vm, pc);
    case KW_INC:
        return st_inc(vm, pc);
    case KW_REDIM:
        return st_redim(vm, pc);
    default:
        bas_raise(vm, "Unknown command");
    }
}
