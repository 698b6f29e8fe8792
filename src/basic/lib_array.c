/* lib_array.c - ARRAY SET / ADD / SLICE / INSERT (also reached as MATH SET,
 * ADD, SLICE, INSERT) and SORT, with the firmware's checks and texts. SORT
 * is stable in both directions, as the firmware's exchange sort is. */
#include "lib_marr.h"

#include <stdlib.h>
#include <string.h>


/* ---- SLICE / INSERT -------------------------------------------------------- */

/* Shared by SLICE and INSERT: big() is the array of two or more dimensions
 * (argument 0), then one index per dimension with exactly one left empty,
 * then the 1-D vector. *stride and *first locate the vector's elements in
 * big(); returns 0 when no index was left empty (nothing to do). */
static int slice_plan(bas_vm *vm, bas_args *a, const char *what, bas_array *big,
                      bas_array *vec, size_t *first, size_t *stride)
{
    int n = bas_arg_count(a);
    if (n < 4)
        bas_raise(vm, "Argument count");
    if (!bas_arg_array(a, 0, big))
        bas_raise(vm, "Argument 1 must be a numerical array");
    if (big->ndim < 2)
        bas_raise(vm, "Argument 1 must be a 2D or more array");
    if (n - 2 != big->ndim)
        bas_raise(vm, "Argument count");
    int target = -1;
    size_t off = 0, mul = 1;
    for (int d = 0; d < big->ndim; d++) {
        if (bas_arg_present(a, d + 1)) {
            int64_t p = bas_arg_int(a, d + 1, big->base, big->base + big->dim[d] - 1);
            off += (size_t)(p - big->base) * mul;
        } else {
            if (target != -1)
                bas_raise(vm, "Only one index can be omitted");
            target = d;
            *stride = mul;
        }
        mul *= (size_t)big->dim[d];
    }
    int vi = big->ndim + 1;
    bas_marr(vm, a, vi, vi + 1, big->type == BAS_STRING ? MA_STR : MA_NUM, 1, vec);
    if (target == -1)
        return 0;
    if (vec->dim[0] != big->dim[target])
        bas_raisef(vm, "Size mismatch between %s and target array", what);
    if (big->type == BAS_STRING && big->stride != vec->stride)
        bas_raise(vm, "String arrays differ in string length");
    *first = off;
    return 1;
}

static void copy_elem(bas_vm *vm, const bas_array *from, size_t i, const bas_array *to, size_t j)
{
    if (from->type == BAS_STRING) {
        size_t l;
        const char *s = bas_array_str(from, i, &l);
        bas_array_set_str(vm, to, j, s, l);
    } else if (from->type == to->type && from->type == BAS_INTEGER) {
        to->ints[j] = from->ints[i];
    } else {
        marr_put(vm, to, j, marr_get(from, i));
    }
}

void bas_array_slice(bas_vm *vm, bas_args *a)
{
    bas_array big, vec;
    size_t first, stride;
    if (!slice_plan(vm, a, "slice", &big, &vec, &first, &stride))
        return;
    for (int k = 0; k < vec.dim[0]; k++)
        copy_elem(vm, &big, first + (size_t)k * stride, &vec, (size_t)k);
}

void bas_array_insert(bas_vm *vm, bas_args *a)
{
    bas_array big, vec;
    size_t first, stride;
    if (!slice_plan(vm, a, "insert", &big, &vec, &first, &stride))
        return;
    for (int k = 0; k < vec.dim[0]; k++)
        copy_elem(vm, &vec, (size_t)k, &big, first + (size_t)k * stride);
}

static void cmd_array(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "SET"))
        return bas_math_set(vm, a);
    if (bas_arg_word(a, "ADD"))
        return bas_math_add(vm, a);
    if (bas_arg_word(a, "SLICE"))
        return bas_array_slice(vm, a);
    if (bas_arg_word(a, "INSERT"))
        return bas_array_insert(vm, a);
    bas_lib_syntax(vm);
}

/* ---- SORT -------------------------------------------------------------------- */

typedef struct sorter {
    const bas_array *arr;
    size_t first;
    int flags;
} sorter;

static int str_cmp(const sorter *s, size_t i, size_t j)
{
    size_t li, lj;
    const unsigned char *p = (const unsigned char *)bas_array_str(s->arr, i, &li);
    const unsigned char *q = (const unsigned char *)bas_array_str(s->arr, j, &lj);
    size_t n = li < lj ? li : lj;
    for (size_t k = 0; k < n; k++) {
        int x = p[k], y = q[k];
        if (s->flags & 2) {
            x = x >= 'a' && x <= 'z' ? x - 32 : x;
            y = y >= 'a' && y <= 'z' ? y - 32 : y;
        }
        if (x != y)
            return x < y ? -1 : 1;
    }
    return li < lj ? -1 : li > lj;
}

/* <0, 0, >0 as element i sorts before, with, after element j */
static int elem_cmp(const sorter *s, size_t i, size_t j)
{
    int c;
    if (s->arr->type == BAS_STRING)
        c = str_cmp(s, i, j);
    else if (s->arr->type == BAS_INTEGER)
        c = s->arr->ints[i] < s->arr->ints[j] ? -1 : s->arr->ints[i] > s->arr->ints[j];
    else
        c = s->arr->floats[i] < s->arr->floats[j] ? -1 : s->arr->floats[i] > s->arr->floats[j];
    return (s->flags & 1) ? -c : c;
}

/* Stable merge sort of the permutation perm[0..n) (element numbers). */
static void merge_sort(const sorter *s, size_t *perm, size_t *tmp, size_t n)
{
    if (n < 2)
        return;
    size_t h = n / 2;
    merge_sort(s, perm, tmp, h);
    merge_sort(s, perm + h, tmp, n - h);
    size_t i = 0, j = h, k = 0;
    while (i < h && j < n)
        tmp[k++] = elem_cmp(s, perm[j], perm[i]) < 0 ? perm[j++] : perm[i++];
    while (i < h)
        tmp[k++] = perm[i++];
    while (j < n)
        tmp[k++] = perm[j++];
    memcpy(perm, tmp, n * sizeof *perm);
}

static void cmd_sort(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n < 1 || n > 5)
        bas_raise(vm, "Argument count");
    bas_array arr, idx;
    if (!bas_arg_array(a, 0, &arr))
        bas_raise(vm, "Argument 1 must be a numerical array");
    if (arr.ndim != 1)
        bas_raise(vm, "Invalid variable");
    size_t total = arr.count;
    int64_t *index = NULL;
    if (n > 1 && bas_arg_present(a, 1)) {
        if (bas_marr(vm, a, 1, 2, MA_INT, 1, &idx) != total)
            bas_raise(vm, "Array size mismatch");
        index = idx.ints;
    }
    int flags = n > 2 && bas_arg_present(a, 2) ? (int)bas_arg_int(a, 2, 0, 7) : 0;
    int64_t last = (int64_t)total - 1; /* the firmware's "size" */
    int64_t start = 0;
    if (n > 3 && bas_arg_present(a, 3))
        start = bas_arg_int(a, 3, arr.base, last + arr.base);
    int64_t cnt = last - start; /* elements after the first, as the firmware counts */
    if (n > 4)
        cnt = bas_arg_int(a, 4, 1, cnt + 1 + arr.base) - 1;
    if (start)
        start -= arr.base;
    size_t m = (size_t)(cnt + 1);
    if ((size_t)start + m > total)
        bas_raise(vm, "Array size");
    if (index)
        for (size_t k = 0; k < total; k++)
            index[k] = (int64_t)k + arr.base;
    sorter s = {&arr, (size_t)start, flags};
    size_t *perm = bas_xmalloc(vm, 2 * m * sizeof *perm);
    for (size_t k = 0; k < m; k++)
        perm[k] = (size_t)start + k;
    merge_sort(&s, perm, perm + m, m);
    /* empty strings to the end (flag 4), or, with a reverse sort (flags
     * 5), to the front as the firmware's code does */
    if (arr.type == BAS_STRING && (flags & 4)) {
        size_t *t = perm + m, e = 0, k2 = 0;
        for (size_t k = 0; k < m; k++) {
            size_t l;
            bas_array_str(&arr, perm[k], &l);
            if (l == 0)
                e++;
        }
        int empties_first = (flags & 5) == 5;
        size_t ne = 0, nn = 0;
        for (size_t k = 0; k < m; k++) {
            size_t l;
            bas_array_str(&arr, perm[k], &l);
            if ((l == 0) == empties_first)
                t[ne++] = perm[k];
        }
        for (size_t k = 0; k < m; k++) {
            size_t l;
            bas_array_str(&arr, perm[k], &l);
            if ((l == 0) != empties_first)
                t[ne + nn++] = perm[k];
        }
        (void)e;
        (void)k2;
        memcpy(perm, t, m * sizeof *perm);
    }
    /* apply the permutation through a copy */
    size_t esz = arr.type == BAS_STRING ? arr.stride : sizeof(int64_t);
    unsigned char *base = arr.type == BAS_STRING ? arr.strings
                        : arr.type == BAS_INTEGER ? (unsigned char *)arr.ints
                                                  : (unsigned char *)arr.floats;
    unsigned char *copy = malloc(m * esz + 1);
    int64_t *icopy = index ? malloc(m * sizeof *icopy + 1) : NULL;
    if (!copy || (index && !icopy)) {
        free(copy);
        free(icopy);
        free(perm);
        bas_raise(vm, "Not enough memory");
    }
    for (size_t k = 0; k < m; k++) {
        memcpy(copy + k * esz, base + perm[k] * esz, esz);
        if (index)
            icopy[k] = index[perm[k]];
    }
    memcpy(base + (size_t)start * esz, copy, m * esz);
    if (index)
        memcpy(index + start, icopy, m * sizeof *icopy);
    free(copy);
    free(icopy);
    free(perm);
}

int bas_lib_array_register(bas_vm *vm)
{
    return bas_add_command(vm, "ARRAY", cmd_array, NULL) |
           bas_add_command(vm, "SORT", cmd_sort, NULL);
}
