/* varapi.c - the variables as the embedder sees them (bas.h "variables
 * seen from outside"): for LIST VARIABLES and VAR SAVE / RESTORE. */
#include "bas_int.h"

#include <ctype.h>
#include <string.h>

static int describe(bas_vm *vm, const var *v, bas_var *out)
{
    if (v->type != T_INT && v->type != T_FLT && v->type != T_STR)
        return 0; /* a kind of variable this view does not describe */
    memset(out, 0, sizeof *out);
    out->name = vm->syms[v->sym].name;
    out->type = v->type == T_INT ? 'i' : v->type == T_FLT ? 'f' : 's';
    out->suffix = (v->flags & V_SUFFIX) != 0;
    out->local = v->level > 0;
    out->is_const = (v->flags & V_CONST) != 0;
    out->cap = v->type == T_STR ? v->cap : 0;
    out->data = v->data;
    out->count = 1;
    if (v->flags & V_ARRAY) {
        out->ndim = v->ndim > 5 ? 5 : v->ndim;
        for (int k = 0; k < out->ndim; k++)
            out->ubound[k] = v->dim[k] + vm->opt_base - 1;
        out->count = (size_t)v->count;
    }
    return 1;
}

void bas_each_var(bas_vm *vm, void (*fn)(void *ctx, const bas_var *v), void *ctx)
{
    bas_var bv;
    for (const var *v = vm->globals; v; v = v->gnext)
        if (describe(vm, v, &bv))
            fn(ctx, &bv);
    for (int i = 0; i < vm->nlocals; i++)
        if (describe(vm, &vm->locals[i], &bv))
            fn(ctx, &bv);
}

static int sym_of(bas_vm *vm, const char *name, size_t len)
{
    char up[MAXNAME + 1];
    if (len == 0 || len > MAXNAME)
        return -1;
    for (size_t i = 0; i < len; i++)
        up[i] = (char)toupper((unsigned char)name[i]);
    return bas_find_sym(vm, up, (int)len);
}

int bas_global_var(bas_vm *vm, const char *name, size_t len, bas_var *out)
{
    int s = sym_of(vm, name, len);
    if (s < 0 || !vm->syms[s].global)
        return 0;
    return describe(vm, vm->syms[s].global, out);
}

int bas_new_global_var(bas_vm *vm, const char *name, size_t len, char type, int suffix,
                       bas_var *out)
{
    char up[MAXNAME + 1];
    if (len == 0 || len > MAXNAME || (type != 'i' && type != 'f' && type != 's'))
        return -1;
    for (size_t i = 0; i < len; i++)
        up[i] = (char)toupper((unsigned char)name[i]);
    int s = bas_intern(vm, up, (int)len);
    if (s < 0 || vm->syms[s].global)
        return -1;
    var *v = bas_new_global(vm, s, type == 'i' ? T_INT : type == 'f' ? T_FLT : T_STR, suffix != 0);
    if (type == 's')
        bas_var_storage(vm, v, 255); /* raises "Not enough memory" */
    return describe(vm, v, out) ? 0 : -1;
}
