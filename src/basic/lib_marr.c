/* lib_marr.c - whole-array arguments with the firmware's checks and texts,
 * and the Mersenne Twister of MATH RANDOMIZE / MATH(RAND). */
#include "lib_marr.h"

size_t bas_marr(bas_vm *vm, bas_args *a, int i, int argno, int kind, int ndims,
                bas_array *out)
{
    static const char *const what[] = {"numerical", "floating point", "integer", "string"};
    if (!bas_arg_array(a, i, out))
        bas_raisef(vm, "Argument %d must be a%s %s array", argno, kind == MA_INT ? "n" : "",
                   what[kind]);
    int ok = kind == MA_NUM ? out->type != BAS_STRING
           : kind == MA_FLT ? out->type == BAS_FLOAT
           : kind == MA_INT ? out->type == BAS_INTEGER
                            : out->type == BAS_STRING;
    if (!ok)
        bas_raisef(vm, "Argument %d must be a%s %s array", argno, kind == MA_INT ? "n" : "",
                   what[kind]);
    if (ndims && out->ndim != ndims)
        /* the firmware's text for integer arrays says "integer point" */
        bas_raisef(vm, "Argument %d must be a %dD %s array", argno, ndims,
                   kind == MA_INT ? "integer point" : what[kind]);
    return out->count;
}

#define MT_N 624
#define MT_M 397

void bas_mt_seed(bas_vm *vm, uint32_t seed)
{
    uint32_t *mt = vm->lib_mt;
    mt[0] = seed;
    for (int i = 1; i < MT_N; i++)
        mt[i] = 6069u * mt[i - 1];
    vm->lib_mt_index = MT_N;
    vm->lib_mt_seeded = 1;
}

static uint32_t mt_next(bas_vm *vm)
{
    uint32_t *mt = vm->lib_mt;
    if (vm->lib_mt_index >= MT_N) {
        for (int k = 0; k < MT_N; k++) {
            uint32_t y = (mt[k] & 0x80000000u) | (mt[(k + 1) % MT_N] & 0x7fffffffu);
            mt[k] = mt[(k + MT_M) % MT_N] ^ (y >> 1) ^ ((y & 1) ? 0x9908b0dfu : 0);
        }
        vm->lib_mt_index = 0;
    }
    uint32_t y = mt[vm->lib_mt_index++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680u;
    y ^= (y << 15) & 0xefc60000u;
    y ^= y >> 18;
    return y;
}

double bas_mt_rand(bas_vm *vm)
{
    if (!vm->lib_mt_seeded) {
        /* the firmware seeds from its microsecond clock; here from the
         * host's RUN seed, so --seed makes MATH(RAND) repeatable too */
        uint64_t s = vm->host.seed ? vm->host.seed(vm->host.ctx) : 1;
        bas_mt_seed(vm, (uint32_t)s);
        vm->lib_mt_seeded = 1;
    }
    return (double)mt_next(vm) / 4294967295.0;
}
