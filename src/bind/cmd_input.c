/* cmd_input.c - KEYDOWN(n) (spec 11) over the platform's held keys, and
 * the platform's keys as console input (INKEY$ and INPUT are the core's,
 * reading the console through bas_host.in). Without a platform there are
 * no keys. */
#include "bind_int.h"

static bind_ctx *ctx(void *ud)
{
    return ud;
}

int bind_console_in(bind_ctx *b, int wait)
{
    if (!b->plat)
        return BAS_IN_EOF;
    for (;;) {
        int code = plat_key_pop(b->plat);
        if (code >= 0)
            return code;
        if (!wait)
            return BAS_IN_NONE;
        if (!plat_keys_to_come(b->plat))
            return BAS_IN_EOF;
        plat_pause(b->plat, 1000.0 / 60.0);
        if (bind_check_stop(b) != PLAT_RUNNING)
            return BAS_IN_NONE;
    }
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
    if (bas_add_function(vm, "KEYDOWN", fun_keydown, b, BAS_FN_BRACKETS))
        return -1;
    return 0;
}
