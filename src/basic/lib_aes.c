/* lib_aes.c - MATH AES128 and the cipher of LONGSTRING AES128: AES-128 in
 * ECB, CBC and CTR modes through nettle (no padding; CBC/CTR output starts
 * with the IV, decryption takes it from the input's first 16 bytes), with
 * the firmware's operand forms (string, integer or float array, any mix)
 * and texts. The browser build has no nettle: a clear error there. */
#include "lib_marr.h"

#include <string.h>
#ifndef __EMSCRIPTEN__
#include <nettle/aes.h>
#include <nettle/cbc.h>
#include <nettle/ctr.h>
#endif

/* one operand: an integer or float 1-D array, or a string variable */
typedef struct aesarg {
    int64_t *ints;
    double *flts;
    uint8_t *str; /* length byte, then the characters */
    int cap;      /* the string's LENGTH */
    size_t count; /* elements, or the string's current length */
} aesarg;

static void operand(bas_vm *vm, bas_args *a, int i, aesarg *o)
{
    memset(o, 0, sizeof *o);
    bas_array arr;
    if (bas_arg_array(a, i, &arr)) {
        if (arr.ndim != 1)
            bas_raise(vm, "Invalid variable");
        if (arr.type == BAS_STRING)
            bas_lib_syntax(vm);
        o->ints = arr.ints;
        o->flts = arr.floats;
        o->count = arr.count;
        return;
    }
    int p, e;
    bas_arg_span(a, i, &p, &e);
    const tok *t = &vm->toks[p];
    if (t->k != TK_NAME || e != p + 1)
        bas_lib_syntax(vm);
    var *v = bas_lookup(vm, t, 0);
    if (v->flags & V_ARRAY)
        bas_raise(vm, "Array dimensions");
    if (v->type != T_STR)
        bas_raise(vm, "Argument 1 must be a numerical array");
    o->str = v->data;
    o->cap = v->cap;
    o->count = o->str[0];
}

/* element k as a byte; numbers outside 0..255 raise msg */
static uint8_t byte_at(bas_vm *vm, const aesarg *o, size_t k, const char *msg)
{
    if (o->str)
        return o->str[1 + k];
    double d = o->ints ? (double)o->ints[k] : o->flts[k];
    if (d < 0 || d > 255)
        bas_raise(vm, msg);
    return (uint8_t)d;
}

void bas_aes_block16(bas_vm *vm, bas_args *a, int i, uint8_t out[16], const char *what)
{
    aesarg o;
    operand(vm, a, i, &o);
    if (o.count != 16)
        bas_raisef(vm, "%s must be 16 elements long", what);
    for (int k = 0; k < 16; k++)
        out[k] = byte_at(vm, &o, (size_t)k, "Key number out of bounds 0-255");
}

void bas_aes_random_iv(bas_vm *vm, uint8_t iv[16])
{
    for (int k = 0; k < 16; k++)
        iv[k] = (uint8_t)(bas_rnd(vm) * 256.0);
}

#ifndef __EMSCRIPTEN__
static void enc(const void *ctx, size_t n, uint8_t *d, const uint8_t *s)
{
    aes128_encrypt(ctx, n, d, s);
}

static void dec(const void *ctx, size_t n, uint8_t *d, const uint8_t *s)
{
    aes128_decrypt(ctx, n, d, s);
}
#endif

void bas_aes_crypt(bas_vm *vm, int mode, int encrypt, const uint8_t key[16], const uint8_t iv[16],
                   uint8_t *data, size_t n)
{
#ifdef __EMSCRIPTEN__
    (void)mode, (void)encrypt, (void)key, (void)iv, (void)data, (void)n;
    bas_raise(vm, "AES128 is not available in the browser build");
#else
    (void)vm;
    struct aes128_ctx ctx;
    uint8_t chain[16];
    memcpy(chain, iv ? iv : (const uint8_t *)"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0", 16);
    if (mode == AES_CTR || encrypt)
        aes128_set_encrypt_key(&ctx, key);
    else
        aes128_set_decrypt_key(&ctx, key);
    if (mode == AES_ECB)
        (encrypt ? enc : dec)(&ctx, n, data, data);
    else if (mode == AES_CBC && encrypt)
        cbc_encrypt(&ctx, enc, 16, chain, n, data, data);
    else if (mode == AES_CBC)
        cbc_decrypt(&ctx, dec, 16, chain, n, data, data);
    else
        ctr_crypt(&ctx, enc, 16, chain, n, data, data);
#endif
}

int bas_aes_mode(bas_vm *vm, bas_args *a, int *encrypt)
{
    *encrypt = bas_arg_word(a, "ENCRYPT");
    if (!*encrypt && !bas_arg_word(a, "DECRYPT"))
        return -1;
    if (bas_arg_word(a, "CBC"))
        return AES_CBC;
    if (bas_arg_word(a, "ECB"))
        return AES_ECB;
    if (bas_arg_word(a, "CTR"))
        return AES_CTR;
    (void)vm;
    return -1;
}

/* MATH AES128 ENCRYPT|DECRYPT CBC|ECB|CTR key, in, out [, iv] */
void bas_math_aes(bas_vm *vm, bas_args *a)
{
    int encrypt;
    int mode = bas_aes_mode(vm, a, &encrypt);
    if (mode < 0)
        bas_raise(vm, "Syntax");
    int ivmode = mode != AES_ECB;
    int n = bas_arg_count(a);
    if (n < 3 || n > (ivmode && encrypt ? 4 : 3))
        bas_raise(vm, "Syntax");
    uint8_t key[16], iv[16];
    bas_aes_block16(vm, a, 0, key, "Key");
    aesarg in, out;
    operand(vm, a, 1, &in);
    if (in.count % 16)
        bas_raise(vm, "input must be multiple of 16 elements long");
    if (ivmode && !encrypt && in.count < 16)
        bas_raise(vm, "input must be multiple of 16 elements long");
    operand(vm, a, 2, &out);
    size_t res = in.count + (ivmode ? (encrypt ? 16 : (size_t)-16) : 0);
    if (!out.str && out.count != res)
        bas_raise(vm, "Array size mismatch");
    if (ivmode && encrypt) {
        if (n == 4)
            bas_aes_block16(vm, a, 3, iv, "Initialisation vector");
        else
            bas_aes_random_iv(vm, iv);
    }
    /* the bytes: [IV] then the data, worked on in place */
    uint8_t *buf = bas_alloc(vm, in.count + 16);
    for (size_t k = 0; k < in.count; k++)
        buf[k + 16] = byte_at(vm, &in, k, "input number out of bounds 0-255");
    uint8_t *data = buf + 16;
    size_t dn = in.count;
    if (ivmode && !encrypt) {
        memcpy(iv, data, 16);
        data += 16;
        dn -= 16;
    }
    bas_aes_crypt(vm, mode, encrypt, key, ivmode ? iv : NULL, data, dn);
    const uint8_t *r = data;
    if (ivmode && encrypt) {
        memcpy(buf, iv, 16);
        r = buf;
    }
    if (out.str) {
        if (res >= 256)
            bas_raise(vm, "Too many elements for string output");
        if ((int)res > out.cap)
            bas_raise(vm, "String too long");
        memmove(out.str + 1, r, res);
        out.str[0] = (uint8_t)res;
    } else {
        for (size_t k = 0; k < res; k++) {
            if (out.ints)
                out.ints[k] = r[k];
            else
                out.flts[k] = r[k];
        }
    }
}
