/* var.c - variables: lookup through a symbol's global slot and innermost
 * local binding (O(1), no name compare at run time), implicit creation,
 * the one-type-per-name rule, array elements, lvalues and stores. */
#include "bas_int.h"

#include <stdlib.h>
#include <string.h>

_Noreturn void bas_raise_name(bas_vm *vm, int s, const char *what)
{
    bas_raisef(vm, "%s%s", vm->syms[s].name, what);
}

var *bas_find_var(bas_vm *vm, int s)
{
    sym *sy = &vm->syms[s];
    var *v = sy->local;
    if (!v || v->level != vm->level)
        v = sy->global;
    return v;
}

void bas_var_storage(bas_vm *vm, var *v, int cap)
{
    v->cap = (uint8_t)cap;
    size_t bytes = 0;
    if (v->flags & V_ARRAY) {
        size_t es = v->type == T_STR ? (size_t)cap + 1 : bas_var_esize(vm, v);
        bytes = es * (size_t)v->count;
    } else if (v->type == T_STR) {
        bytes = (size_t)cap + 1;
    } else if (v->type == T_STRUCT) {
        bytes = bas_var_esize(vm, v);
    }
    if (!bytes) {
        v->inl.i = 0;
        v->data = &v->inl;
        return;
    }
    void *data = bytes <= MAXVARMEM - vm->var_bytes ? calloc(1, bytes) : NULL;
    if (!data) {
        /* the variable exists already (a trapped error lets the program
         * go on): leave it safe to use - an array without elements (every
         * subscript is out of bounds), a string that holds nothing */
        memset(v->dim, 0, sizeof v->dim);
        v->count = 0;
        v->cap = 0;
        v->inl.i = 0;
        v->data = &v->inl;
        bas_raise(vm, "Not enough memory");
    }
    v->data = data;
    v->bytes = bytes;
    vm->var_bytes += bytes;
}

var *bas_new_global(bas_vm *vm, int s, int type, int suffix)
{
    var *v = bas_xcalloc(vm, sizeof *v);
    v->type = (uint8_t)type;
    v->flags = suffix ? V_SUFFIX : 0;
    v->sym = s;
    v->level = 0;
    v->data = &v->inl;
    v->gnext = vm->globals;
    vm->globals = v;
    vm->syms[s].global = v;
    return v;
}

var *bas_new_local(bas_vm *vm, int s, int type, int suffix)
{
    if (vm->nlocals >= MAXLOCALS)
        bas_raise(vm, "Not enough Local variable memory");
    var *v = &vm->locals[vm->nlocals++];
    memset(v, 0, sizeof *v);
    v->type = (uint8_t)type;
    v->flags = suffix ? V_SUFFIX : 0;
    v->sym = s;
    v->level = vm->level;
    v->data = &v->inl;
    v->prev = vm->syms[s].local;
    vm->syms[s].local = v;
    return v;
}

void bas_free_var(bas_vm *vm, var *v)
{
    if (vm->nmem) {
        bas_mem_forget(vm, &v->inl, sizeof v->inl);
        if (!(v->flags & V_REF) && v->data != &v->inl)
            bas_mem_forget(vm, v->data, v->bytes);
    }
    if (!(v->flags & V_REF) && v->data != &v->inl) {
        free(v->data);
        vm->var_bytes -= v->bytes;
    }
    v->bytes = 0;
    v->data = &v->inl;
}

void bas_pop_locals(bas_vm *vm, int base)
{
    while (vm->nlocals > base) {
        var *v = &vm->locals[--vm->nlocals];
        vm->syms[v->sym].local = v->prev;
        bas_free_var(vm, v);
    }
}

void bas_free_globals(bas_vm *vm)
{
    for (var *v = vm->globals, *n; v; v = n) {
        n = v->gnext;
        vm->syms[v->sym].global = NULL;
        bas_free_var(vm, v);
        free(v);
    }
    vm->globals = NULL;
    for (var *v = vm->statics, *n; v; v = n) {
        n = v->gnext;
        bas_free_var(vm, v);
        free(v);
    }
    vm->statics = NULL;
}

void bas_erase_global(bas_vm *vm, var *v)
{
    /* loops over the variable would point at freed memory */
    size_t es = bas_var_esize(vm, v);
    char *lo = v->data, *hi = lo + ((v->flags & V_ARRAY) ? es * (size_t)v->count : es);
    for (int i = 0; i < vm->nfors; i++)
        if ((char *)vm->fors[i].p >= lo && (char *)vm->fors[i].p < hi) {
            vm->nfors = i;
            break;
        }
    for (var **pp = &vm->globals; *pp; pp = &(*pp)->gnext)
        if (*pp == v) {
            *pp = v->gnext;
            break;
        }
    vm->syms[v->sym].global = NULL;
    bas_free_var(vm, v);
    free(v);
}

/* The variable named by token t, created if create and the rules allow. */
var *bas_lookup(bas_vm *vm, const tok *t, int create)
{
    sym *sy = &vm->syms[t->x];
    var *v = sy->local;
    if (!v || v->level != vm->level)
        v = sy->global;
    if (v) {
        if (t->sub != v->type &&
            (t->sub || ((v->flags & V_SUFFIX) && vm->opt_default != T_NONE &&
                        vm->opt_default != v->type)))
            bas_raise_name(vm, t->x, " Different type already declared");
        return v;
    }
    if (!create || vm->opt_explicit)
        bas_raise_name(vm, t->x, " is not declared");
    if (sy->sub >= 0)
        bas_raisef(vm, "A sub/fun has the same name: %s", sy->name);
    int type = t->sub ? t->sub : vm->opt_default;
    if (type == T_NONE)
        bas_raise(vm, "Variable type not specified");
    v = bas_new_global(vm, t->x, type, t->sub != 0);
    bas_var_storage(vm, v, MAXSTR);
    return v;
}

/* *pc at '(' after an array name: the addressed element. */
void *bas_element(bas_vm *vm, var *v, int *pc)
{
    if (!(v->flags & V_ARRAY))
        bas_raise(vm, "Array dimensions");
    int p = *pc + 1;
    if (vm->toks[p].k == TK_RP)
        bas_raise(vm, "Dimensions");
    int64_t off = 0, mul = 1;
    int k = 0;
    for (;;) {
        int64_t ix;
        const tok *t = &vm->toks[p];
        if (t->k == TK_INT && (t[1].k == TK_COMMA || t[1].k == TK_RP)) {
            ix = t->v.i;
            p++;
        } else {
            ix = bas_eval_int(vm, &p);
        }
        if (k >= v->ndim)
            bas_raise(vm, "Array dimensions");
        ix -= vm->opt_base;
        if (ix < 0 || ix >= v->dim[k])
            bas_raise(vm, "Index out of bounds");
        off += ix * mul;
        mul *= v->dim[k];
        k++;
        if (vm->toks[p].k == TK_COMMA) {
            p++;
            continue;
        }
        if (vm->toks[p].k != TK_RP)
            bas_raise(vm, "No closing bracket");
        break;
    }
    if (k != v->ndim)
        bas_raise(vm, "Array dimensions");
    *pc = p + 1;
    size_t es = bas_var_esize(vm, v);
    return (char *)v->data + (size_t)off * es;
}

/* An assignable place at *pc (a name, maybe with subscripts). */
void bas_lvalue(bas_vm *vm, int *pc, lval *out)
{
    const tok *t = &vm->toks[*pc];
    if (t->k != TK_NAME) {
        if (t->k == TK_BAD)
            bas_raise(vm, bas_badtok_text(t->x));
        bas_raise(vm, "Invalid variable");
    }
    if (vm->ntypes && bas_struct_place(vm, pc, out))
        return;
    int paren = vm->toks[*pc + 1].k == TK_LP;
    var *v = bas_lookup(vm, t, !paren);
    if (v->type == T_STRUCT)
        bas_raise(vm, "Invalid structure type");
    if (v->flags & V_CONST)
        bas_raise(vm, "Cannot change a constant");
    (*pc)++;
    out->type = v->type;
    out->cap = v->cap;
    out->v = v;
    out->stype = -1;
    if (paren) {
        out->p = bas_element(vm, v, pc);
    } else {
        if (v->flags & V_ARRAY)
            bas_raise(vm, "Array dimensions");
        out->p = v->data;
    }
}

void bas_store(bas_vm *vm, const lval *lv, const val *x)
{
    switch (lv->type) {
    case T_INT:
        if (x->t == T_INT)
            *(int64_t *)lv->p = x->i;
        else if (x->t == T_FLT)
            *(int64_t *)lv->p = bas_f2i(vm, x->f);
        else
            bas_raise(vm, "Expected a number");
        break;
    case T_FLT:
        if (x->t == T_FLT)
            *(double *)lv->p = x->f;
        else if (x->t == T_INT)
            *(double *)lv->p = (double)x->i;
        else
            bas_raise(vm, "Expected a number");
        break;
    case T_STRUCT:
        bas_raise(vm, "Expected a structure value");
    default:
        if (x->t != T_STR)
            bas_raise(vm, "Expected a string");
        if (x->n > lv->cap)
            bas_raise(vm, "String too long");
        memmove((uint8_t *)lv->p + 1, x->s, (size_t)x->n);
        *(uint8_t *)lv->p = (uint8_t)x->n;
        break;
    }
}

void bas_load_lval(bas_vm *vm, const lval *lv, val *out)
{
    if (lv->type == T_STRUCT)
        bas_raise(vm, "Expected a number");
    out->t = lv->type;
    if (lv->type == T_INT)
        out->i = *(int64_t *)lv->p;
    else if (lv->type == T_FLT)
        out->f = *(double *)lv->p;
    else {
        const uint8_t *p = lv->p;
        uint8_t *c = bas_alloc(vm, p[0]);
        memcpy(c, p + 1, p[0]);
        out->s = c;
        out->n = p[0];
    }
}
