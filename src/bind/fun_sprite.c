/* fun_sprite.c - the SPRITE() function (docs/sprites.md): a letter, then
 * a buffer, collision index, second buffer or static object. Values and
 * the "not shown" answers follow the firmware's SPRITE function. */
#include "bind_sprite.h"

#include <math.h>
#include <string.h>
#include <strings.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* SPRITE(A): buffer n's pixels sit in the memory model at a window of
 * their own (BAS_MEM_EXT_BASE + (n - 1) * 4 MB), so PEEK and POKE reach
 * them; a copy answers with its master's window, since it shares those
 * pixels as on the device. 4 MB holds the largest screen's image. */
#define SPR_ADDR_STRIDE (4u << 20)
_Static_assert((uint64_t)GFX_SPRITES * SPR_ADDR_STRIDE <= BAS_MEM_EXT_END - BAS_MEM_EXT_BASE,
               "sprite windows");

static int64_t spr_addr(const gfx_sprites *sp, int n)
{
    int root = sp->buf[n].master > 0 ? sp->buf[n].master : n;
    return (int64_t)BAS_MEM_EXT_BASE + (int64_t)(root - 1) * SPR_ADDR_STRIDE;
}

/* Whether argument i is the bare word w (any case). */
static bool word_is(bas_args *a, int i, const char *w)
{
    size_t len = 0;
    const char *t = bas_arg_text(a, i, &len);
    return t && bas_arg_is_word(a, i) && len == strlen(w) && strncasecmp(t, w, len) == 0;
}

/* SPRITE(ST, COLLISION) / (ST, OBJECT) / (ST, n, X|Y|W|H|A) */
static bas_value fun_static(bas_vm *vm, bas_args *a, gfx_sprites *sp, int na)
{
    if (na < 2)
        bas_error(vm, "Invalid syntax");
    if (word_is(a, 1, "COLLISION"))
        return bas_int(sp->st_sprite);
    if (word_is(a, 1, "OBJECT"))
        return bas_int(sp->st_object);
    if (na < 3)
        bas_error(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 1, 1, GFX_SPR_STATICS);
    const gfx_spr_static *o = &sp->st[n];
    if (word_is(a, 2, "X"))
        return bas_int(o->active ? o->x : -1);
    if (word_is(a, 2, "Y"))
        return bas_int(o->active ? o->y : -1);
    if (word_is(a, 2, "W"))
        return bas_int(o->active ? o->w : -1);
    if (word_is(a, 2, "H"))
        return bas_int(o->active ? o->h : -1);
    if (word_is(a, 2, "A"))
        return bas_int(o->active);
    bas_error(vm, "Invalid syntax");
}

/* SPRITE(V, n, m) and (D, n, m): from the centre of n to the centre of m */
static bas_value fun_vector(bas_vm *vm, bas_args *a, gfx_sprites *sp, int n, int na,
                            bool angle)
{
    if (na < 3)
        bas_error(vm, "Invalid syntax");
    int m = (int)bas_arg_int(a, 2, 1, GFX_SPRITES);
    const gfx_sprite_buf *p = &sp->buf[n], *q = &sp->buf[m];
    if (!(n && p->active && q->active))
        return bas_float(-1.0);
    /* integer centres, as the firmware computes them */
    int x = p->x + p->w / 2, y = p->y + p->h / 2;
    int x1 = q->x + q->w / 2, y1 = q->y + q->h / 2;
    if (!angle)
        return bas_float(sqrt((double)(x1 - x) * (x1 - x) + (double)(y1 - y) * (y1 - y)));
    double v = atan2((double)(y1 - y), (double)(x1 - x)) + 1.57079632679489661923;
    if (v < 0)
        v += 6.28318530717958647692;
    return bas_float(v);
}

/* SPRITE(B, n [, side]) */
static bas_value fun_background(bas_vm *vm, bas_args *a, gfx_sprites *sp, int na)
{
    if (na < 2)
        bas_error(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 1, 1, GFX_SPRITES);
    if (na == 2) {
        int r = gfx_spr_background(sp, n);
        if (r < 0)
            bas_error(vm, "Not enough memory");
        return bas_int(r);
    }
    if (na != 3)
        bas_error(vm, "Invalid syntax");
    int side = (int)bas_arg_int(a, 2, 0, 7);
    return bas_int(sp->buf[n].bgc[side]);
}

static bas_value fun_sprite(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_sprites *sp = &ctx(ud)->sprites;
    int na = bas_arg_count(a);
    if (na > 3)
        bas_error(vm, "Argument count");
    if (na < 1)
        bas_error(vm, "Invalid syntax");
    if (word_is(a, 0, "ST"))
        return fun_static(vm, a, sp, na);
    static const char *const letters = "WHXYLCVTEDANSB";
    size_t len = 0;
    const char *t = bas_arg_text(a, 0, &len);
    const char *at = NULL;
    if (t && len == 1 && bas_arg_is_word(a, 0))
        at = strchr(letters, t[0] & ~0x20);
    if (!at)
        bas_error(vm, "Invalid syntax");
    char k = *at;
    if (k == 'B')
        return fun_background(vm, a, sp, na);
    if (k == 'N') {
        if (na == 2)
            return bas_int(sp->layer_use[bas_arg_int(a, 1, 0, GFX_SPR_LAYERS - 1)]);
        return bas_int(sp->in_use);
    }
    if (k == 'S')
        return bas_int(sp->which_collided);
    if (na < 2)
        bas_error(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 1, 0, GFX_SPRITES);
    int c = 0;
    const gfx_sprite_buf *p = &sp->buf[n];
    if (n == 0) {
        if (!sp->any_defined)
            bas_error(vm, "No sprites defined");
        if (na == 3 && k != 'V' && k != 'D')
            c = sp->coll0[bas_arg_int(a, 2, 1, sp->coll0[0])];
        else
            c = sp->coll0[0];
    }
    bool shown = n && p->active;
    if (shown) {
        if (na == 3 && k != 'V' && k != 'D')
            c = p->coll[bas_arg_int(a, 2, 1, p->coll[0])];
        else
            c = p->coll[0];
    }
    switch (k) {
    case 'W':
        return bas_int(n && p->pixels ? p->w : -1);
    case 'H':
        return bas_int(n && p->pixels ? p->h : -1);
    case 'X':
        return bas_int(shown ? p->x : GFX_SPR_INACTIVE);
    case 'Y':
        return bas_int(shown ? p->y : GFX_SPR_INACTIVE);
    case 'L':
        return bas_int(shown ? p->layer : -1);
    case 'T':
        return bas_int(shown ? (int64_t)p->lastcoll : 0);
    case 'E':
        return bas_int(shown ? p->edges : 0);
    case 'C': {
        /* #0 is the list of sprites that hit something in the last MOVE,
         * RESTORE or SCROLL */
        int count = n ? p->coll[0] : sp->coll0[0];
        return bas_int(count ? c : -1);
    }
    case 'V':
    case 'D':
        return fun_vector(vm, a, sp, n, na, k == 'V');
    default: /* 'A': 0 when empty, as the firmware */
        return bas_int(n && p->pixels ? spr_addr(sp, n) : 0);
    }
}

/* The memory model's hook: an address in a buffer's window is a byte of
 * its pixels while it is loaded, looked up at every PEEK / POKE. */
static uint8_t *sprite_mem(void *ud, uint32_t addr, size_t *avail)
{
    gfx_sprites *sp = &ctx(ud)->sprites;
    if (addr < BAS_MEM_EXT_BASE)
        return NULL;
    uint32_t k = (addr - BAS_MEM_EXT_BASE) / SPR_ADDR_STRIDE;
    uint32_t off = (addr - BAS_MEM_EXT_BASE) % SPR_ADDR_STRIDE;
    if (k >= GFX_SPRITES)
        return NULL;
    const gfx_sprite_buf *p = &sp->buf[k + 1];
    size_t bytes = p->pixels ? ((size_t)p->w * (size_t)p->h + 1) / 2 : 0;
    if (off >= bytes)
        return NULL;
    *avail = bytes - off;
    return p->pixels + off;
}

int bind_sprite_fun_register(bind_ctx *b, bas_vm *vm)
{
    bas_set_mem_ext(vm, sprite_mem, b);
    return bas_add_function(vm, "SPRITE", fun_sprite, b, BAS_FN_BRACKETS);
}
