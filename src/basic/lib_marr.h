/* lib_marr.h - whole-array arguments for MATH, SORT and ARRAY: the
 * firmware's checks and error texts ("Argument 2 must be a 1D numerical
 * array"), element access as double, and the Mersenne Twister behind
 * MATH(RAND). Internal to src/basic. */
#ifndef RAYMITE_LIB_MARR_H
#define RAYMITE_LIB_MARR_H

#include "lib.h"

enum { MA_NUM, MA_FLT, MA_INT, MA_STR };

/* Argument i (0-based) must be NAME() of the kind (MA_NUM: integer or
 * float) with ndims dimensions (0: any); argno is the number the message
 * names. Fills *out, returns the element count. */
size_t bas_marr(bas_vm *vm, bas_args *a, int i, int argno, int kind, int ndims,
                bas_array *out);

static inline double marr_get(const bas_array *a, size_t k)
{
    return a->type == BAS_FLOAT ? a->floats[k] : (double)a->ints[k];
}

/* Store v in element k; an integer array gets it rounded as the firmware's
 * FloatToInt64 does ("Number too large" beyond int64). */
static inline void marr_put(bas_vm *vm, const bas_array *a, size_t k, double v)
{
    if (a->type == BAS_FLOAT)
        a->floats[k] = v;
    else
        a->ints[k] = bas_f2i(vm, v);
}

/* MATH RANDOMIZE / MATH(RAND): MT19937 seeded as the firmware seeds it
 * (Knuth's 69069-free "6069" recurrence), state kept in the VM. */
void bas_mt_seed(bas_vm *vm, uint32_t seed);
double bas_mt_rand(bas_vm *vm);

/* Sub-commands shared by MATH and ARRAY (lib_math.c, lib_array.c). */
void bas_math_set(bas_vm *vm, bas_args *a);
void bas_math_add(bas_vm *vm, bas_args *a);
void bas_array_slice(bas_vm *vm, bas_args *a);
void bas_array_insert(bas_vm *vm, bas_args *a);
/* Determinant of the n x n matrix m (destroyed), by elimination. */
double bas_math_det(double *m, int n);

/* AES-128 (lib_aes.c), shared by MATH AES128 and LONGSTRING AES128. */
enum { AES_ECB, AES_CBC, AES_CTR };
/* ENCRYPT|DECRYPT then CBC|ECB|CTR: the mode, or -1 */
int bas_aes_mode(bas_vm *vm, bas_args *a, int *encrypt);
/* argument i: 16 bytes (string, integer or float array); what names it */
void bas_aes_block16(bas_vm *vm, bas_args *a, int i, uint8_t out[16], const char *what);
void bas_aes_random_iv(bas_vm *vm, uint8_t iv[16]);
/* n bytes (a multiple of 16) in place; iv NULL for ECB */
void bas_aes_crypt(bas_vm *vm, int mode, int encrypt, const uint8_t key[16], const uint8_t iv[16],
                   uint8_t *data, size_t n);
void bas_math_aes(bas_vm *vm, bas_args *a);
/* MATH PID ... and MATH(PID ...) (lib_mpid.c) */
void bas_math_pid(bas_vm *vm, bas_args *a);
bas_value bas_math_pid_fn(bas_vm *vm, bas_args *a);
/* MATH SINC (lib_mfilter.c) */
void bas_math_sinc(bas_vm *vm, bas_args *a);
/* MATH SENSORFUSION MADGWICK | MAHONY ... (lib_mfusion.c) */
void bas_math_fusion(bas_vm *vm, bas_args *a);

int bas_lib_math_register(bas_vm *vm);
int bas_lib_array_register(bas_vm *vm);
int bas_lib_long_register(bas_vm *vm);
int bas_lib_mathfn_register(bas_vm *vm);

#endif
