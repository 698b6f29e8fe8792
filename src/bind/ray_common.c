/* ray_common.c - engine statuses to the firmware's RAY messages, the state
 * checks and the number/wall-type arguments shared by RAY and RAY(). */
#include "ray_common.h"

#include <math.h>

#include "raymite/ray_messages.h"

void bind_ray_check(bas_vm *vm, ray_status s)
{
    switch (s) {
    case RAY_OK:
        return;
    case RAY_ERR_NOT_INITIALISED:
        bind_fail(vm, RAY_MSG_NOT_INITIALISED);
    case RAY_ERR_NO_MAP:
        bind_fail(vm, RAY_MSG_NO_MAP);
    case RAY_ERR_NO_MEMORY:
        bind_fail(vm, RAY_MSG_NO_MEMORY);
    case RAY_ERR_NOT_FINITE:
        bind_fail(vm, RAY_MSG_NOT_FINITE);
    case RAY_ERR_TOO_MANY_DOORS:
        bind_fail(vm, RAY_MSG_TOO_MANY_DOORS, RAY_MAX_DOORS);
    case RAY_ERR_NO_FRAMEBUFFER:
        bind_fail(vm, RAY_MSG_NO_FRAMEBUFFER);
    default:
        break;
    }
    /* Range statuses cannot arrive (the arguments were checked first);
     * what is left is the engine refusing a display size. */
    bas_error(vm, "%s", ray_status_text(s));
}

ray_state *bind_ray_open(bas_vm *vm, bind_ctx *b)
{
    if (!ray_is_open(&b->ray))
        bind_fail(vm, RAY_MSG_NOT_INITIALISED);
    return &b->ray;
}

ray_state *bind_ray_mapped(bas_vm *vm, bind_ctx *b, int *w, int *h)
{
    bind_ray_check(vm, ray_map_size(&b->ray, w, h));
    return &b->ray;
}

double bind_ray_finite(bas_vm *vm, bas_args *a, int i)
{
    double v = bas_arg_float(a, i);
    if (!isfinite(v))
        bind_fail(vm, RAY_MSG_NOT_FINITE);
    return v;
}

int bind_ray_wall(bas_vm *vm, bas_args *a, int i, int lo)
{
    if (!bas_arg_present(a, i))
        bas_error(vm, "Argument count");
    bas_value v = bas_arg_value(a, i);
    long long t;
    if (v.type == BAS_STRING) {
        if (v.len != 1)
            bind_fail(vm, RAY_MSG_WALL_STRING);
        t = ray_map_char_value(v.s[0]);
        if (t < 0)
            bind_fail(vm, RAY_MSG_WALL_CHAR, (unsigned char)v.s[0]);
    } else if (v.type == BAS_INTEGER) {
        t = v.i;
    } else {
        /* a number here is an integer argument like any other: the
         * interpreter's float-to-integer rule (spec 3.4), so NaN, the
         * infinities and 1e300 are `Number too large` as for RAY CELL's
         * x, and the range message shows the value itself */
        double f = v.f;
        if (!(f > -9223372036854775808.0 && f < 9223372036854775808.0))
            bas_error(vm, "Number too large");
        if (f > -4503599627370496.0 && f < 4503599627370496.0)
            f = f >= 0 ? floor(f + 0.5) : ceil(f - 0.5);
        t = (long long)f;
    }
    if (t < lo || t > RAY_WALL_TYPES)
        bas_error(vm, "%lld is invalid (valid is %d to %d)", t, lo, RAY_WALL_TYPES);
    return (int)t;
}
