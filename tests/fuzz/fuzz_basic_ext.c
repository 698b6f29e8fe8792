/* FZ: a fuzz-only extension that drives every bas_arg_* helper from BASIC
 * (FZ INT 1, 2 / FZ ARR a() / x = FZ(...)), so the fuzzer reaches the
 * extension API the bindings use; and the list of extensions. */
#include "fuzz_basic_ext.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The FZ command: the first word picks the helper, the rest are its
 * arguments. Checks the helpers' own promises and traps if one breaks. */
static void cmd_fz(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "INT")) {
        int n = bas_arg_count(a);
        for (int i = 0; i < n; i++) {
            int64_t v = bas_arg_int(a, i, -1000, 1000);
            if (v < -1000 || v > 1000)
                __builtin_trap();
        }
    } else if (bas_arg_word(a, "WIDE")) {
        int n = bas_arg_count(a);
        for (int i = 0; i < n; i++)
            (void)bas_arg_int(a, i, INT64_MIN, INT64_MAX);
    } else if (bas_arg_word(a, "FLT")) {
        int n = bas_arg_count(a);
        for (int i = 0; i < n; i++)
            (void)bas_arg_float(a, i);
    } else if (bas_arg_word(a, "STR")) {
        int n = bas_arg_count(a);
        for (int i = 0; i < n; i++) {
            size_t len = 0;
            const char *s = bas_arg_str(a, i, &len);
            if (len > 255 || (len && !s))
                __builtin_trap();
            volatile char sink = len ? s[len - 1] : 0; /* ASan reads the end */
            (void)sink;
        }
    } else if (bas_arg_word(a, "ANY")) {
        int n = bas_arg_count(a);
        for (int i = 0; i < n; i++) {
            bas_value v = bas_arg_value(a, i);
            if (v.type != BAS_INTEGER && v.type != BAS_FLOAT &&
                v.type != BAS_STRING)
                __builtin_trap();
        }
    } else if (bas_arg_word(a, "TEXT")) {
        int n = bas_arg_count(a);
        for (int i = 0; i < n; i++) {
            size_t len = 0;
            const char *t = bas_arg_text(a, i, &len);
            if (bas_arg_present(a, i) != (len > 0 && t != NULL))
                __builtin_trap();
            (void)bas_arg_is_word(a, i);
            (void)bas_arg_hash(a, i);
        }
    } else if (bas_arg_word(a, "CHECK")) {
        int n = bas_arg_check(a, 1, 3);
        if (n < 1 || n > 3)
            __builtin_trap();
    } else if (bas_arg_word(a, "ARR")) {
        bas_array arr;
        if (!bas_arg_array(a, 0, &arr))
            bas_error(vm, "Argument %d must be an array", 1);
        if (arr.ndim < 1 || arr.ndim > 5 || arr.count == 0)
            __builtin_trap();
        size_t total = 1;
        for (int d = 0; d < arr.ndim; d++)
            total *= (size_t)arr.dim[d];
        if (total != arr.count)
            __builtin_trap();
        /* touch the last element: ASan checks the array is that long */
        size_t k = arr.count - 1;
        if (arr.type == BAS_INTEGER)
            arr.ints[k] ^= 1;
        else if (arr.type == BAS_FLOAT)
            arr.floats[k] = -arr.floats[k];
        else {
            size_t len = 0;
            const char *s = bas_array_str(&arr, k, &len);
            if (len + 1 > arr.stride || (len && !s))
                __builtin_trap();
            bas_array_set_str(vm, &arr, 0, "FZ", 2);
        }
    } else if (bas_arg_word(a, "ERR")) {
        size_t len = 0;
        const char *s = bas_arg_present(a, 0) ? bas_arg_str(a, 0, &len) : "";
        bas_error(vm, "FZ %.*s", (int)len, s);
    } else if (!bas_arg_empty(a)) {
        bas_error(vm, "Unknown FZ word");
    }
}

/* FZ(...): one argument gives it back, more are joined as strings, so
 * long results reach the core's "String too long" check. */
static bas_value fun_fz(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    char *buf = ud; /* 600 bytes from fz_setup */
    int n = bas_arg_check(a, 1, 8);
    if (n == 1)
        return bas_arg_value(a, 0);
    size_t used = 0;
    for (int i = 0; i < n; i++) {
        size_t len = 0;
        const char *s = bas_arg_str(a, i, &len);
        if (used + len > 600)
            len = 600 - used;
        memcpy(buf + used, s, len);
        used += len;
    }
    return bas_string(buf, used);
}

/* FZ.N: a bare function, the statements run so far. */
static bas_value fun_fz_n(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    return bas_int((int64_t)bas_statements(vm));
}

static void *fz_setup(bas_vm *vm, int *failed)
{
    char *buf = malloc(600);
    if (!buf || bas_add_command(vm, "FZ", cmd_fz, NULL) != 0 ||
        bas_add_function(vm, "FZ", fun_fz, buf, BAS_FN_BRACKETS) != 0 ||
        bas_add_function(vm, "FZ.N", fun_fz_n, NULL, BAS_FN_BARE) != 0)
        *failed = 1;
    return buf;
}

static void fz_teardown(void *ctx)
{
    free(ctx);
}

static const fuzz_basic_ext fz_ext = {
    .name = "fz", .setup = fz_setup, .teardown = fz_teardown};

#ifdef RAYMITE_FUZZ_BIND
extern const fuzz_basic_ext fuzz_basic_ext_bind; /* fuzz_basic_bind.c */
#endif

const fuzz_basic_ext *const fuzz_basic_exts[] = {
    &fz_ext,
#ifdef RAYMITE_FUZZ_BIND
    &fuzz_basic_ext_bind,
#endif
    NULL,
};
