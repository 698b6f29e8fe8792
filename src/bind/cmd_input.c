/* cmd_input.c - INKEY$ and KEYDOWN(n) (spec 11) over the platform's key
 * queue and held keys. Without a platform the queue is always empty. */
#include "bind_int.h"

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* INKEY$: the next queued key as a one-character string, or "" */
static bas_value fun_inkey(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    bind_ctx *b = ctx(ud);
    int code = b->plat ? plat_key_pop(b->plat) : -1;
    if (code < 0)
        return bas_string("", 0);
    /* the core copies the string after we return, so it must outlive us */
    b->key_text[0] = (char)code;
    return bas_string(b->key_text, 1);
}

/* KEYDOWN(n), n 0..8; every call empties the INKEY$ queue [S] */
static bas_value fun_keydown(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    bind_ctx *b = ctx(ud);
    bas_arg_check(a, 1, 1);
    int n = (int)bas_arg_int(a, 0, 0, 8);
    if (!b->plat)
        return bas_int(0);
    int v = plat_keydown(b->plat, n);
    plat_key_flush(b->plat);
    return bas_int(v);
}

int bind_input_register(bind_ctx *b, bas_vm *vm)
{
    if (bas_add_function(vm, "INKEY$", fun_inkey, b, BAS_FN_BARE) ||
        bas_add_function(vm, "KEYDOWN", fun_keydown, b, BAS_FN_BRACKETS))
        return -1;
    return 0;
}
