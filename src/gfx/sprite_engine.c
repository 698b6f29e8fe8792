/* sprite_engine.c - the SPRITE engine over the buffers of sprite.c: show,
 * hide, the display order, background stores, collisions, static objects,
 * scrolling. Follows the behaviour of the firmware's sprite engine
 * (graphics/Sprite.c, read for its rules; docs/sprites.md lists them):
 * each sprite saves the pixels it covers when it is drawn and puts them
 * back when it is hidden, sprites are hidden top-down and redrawn
 * bottom-up so every store stays exact, and collisions are bounding boxes
 * that touch or overlap. */
#include "internal.h"
#include "sprite_internal.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

static gfx_status fail(gfx_sprites *sp, const char *msg, int n)
{
    sp->err = msg;
    sp->err_n = n;
    return GFX_ERR_SPRITE_MSG;
}

static uint8_t nib(const uint8_t *p, long i)
{
    return (i & 1) ? (uint8_t)(p[i >> 1] >> 4) : (uint8_t)(p[i >> 1] & 15);
}

/* ---- pixels ------------------------------------------------------------- */

/* Whether a w x h area at (x, y) lies wholly on a 4-bit surface: the
 * common case, done a row at a time on the nibbles without a call per
 * pixel (the same pixels as the general loops). */
static bool inside4(const gfx_surf *s, int x, int y, int w, int h)
{
    return s->bpp == 4 && x >= 0 && y >= 0 && (long)x + w <= s->w && (long)y + h <= s->h;
}

static uint8_t *row4(const gfx_surf *s, int y)
{
    return s->p + (size_t)y * (size_t)s->stride;
}

static void put_nib(uint8_t *p, long i, uint8_t v)
{
    uint8_t *q = p + (i >> 1);
    *q = (i & 1) ? (uint8_t)((*q & 0x0F) | v << 4) : (uint8_t)((*q & 0xF0) | v);
}

/* The w x h area at (x, y) of the target into `out` (packed like a
 * sprite); pixels off the target read as 0. */
static void read_area(gfx_state *gs, int x, int y, int w, int h, uint8_t *out)
{
    gfx_surf s = gfx_surf_of(gs, gs->target);
    long i = 0;
    if (inside4(&s, x, y, w, h) && !(x & 1) && !(w & 1)) {
        /* rows start on whole bytes on both sides: copy bytes */
        for (int r = 0; r < h; r++)
            memcpy(out + (size_t)r * (size_t)(w / 2), row4(&s, y + r) + x / 2, (size_t)w / 2);
        return;
    }
    if (inside4(&s, x, y, w, h) && !(w & 1)) {
        /* odd x: each stored byte is the high half of one screen byte and
         * the low half of the next */
        for (int r = 0; r < h; r++) {
            const uint8_t *row = row4(&s, y + r) + x / 2;
            uint8_t *o = out + (size_t)r * (size_t)(w / 2);
            for (int k = 0; k < w / 2; k++)
                o[k] = (uint8_t)(row[k] >> 4 | (row[k + 1] & 15) << 4);
        }
        return;
    }
    if (inside4(&s, x, y, w, h)) {
        for (int r = 0; r < h; r++) {
            const uint8_t *row = row4(&s, y + r);
            for (int px = x; px < x + w; px++, i++)
                put_nib(out, i, (px & 1) ? (uint8_t)(row[px >> 1] >> 4)
                                         : (uint8_t)(row[px >> 1] & 15));
        }
        return;
    }
    for (int r = 0; r < h; r++)
        for (int c = 0; c < w; c++, i++) {
            int px = x + c, py = y + r;
            uint8_t v = 0;
            if (px >= 0 && py >= 0 && px < s.w && py < s.h)
                v = gfx_surf_get(&s, px, py);
            gfx_sprite_set_pixel(out, i, v);
        }
}

/* Puts a stored area back exactly (every pixel, clipped). */
static void put_area(gfx_state *gs, int x, int y, int w, int h, const uint8_t *in)
{
    gfx_surf s = gfx_surf_target(gs);
    long i = 0;
    if (inside4(&s, x, y, w, h) && !(x & 1) && !(w & 1)) {
        for (int r = 0; r < h; r++)
            memcpy(row4(&s, y + r) + x / 2, in + (size_t)r * (size_t)(w / 2), (size_t)w / 2);
        return;
    }
    if (inside4(&s, x, y, w, h) && !(w & 1)) {
        for (int r = 0; r < h; r++) {
            uint8_t *row = row4(&s, y + r) + x / 2;
            const uint8_t *src = in + (size_t)r * (size_t)(w / 2);
            for (int k = 0; k < w / 2; k++) {
                row[k] = (uint8_t)((row[k] & 0x0F) | src[k] << 4);
                row[k + 1] = (uint8_t)((row[k + 1] & 0xF0) | src[k] >> 4);
            }
        }
        return;
    }
    if (inside4(&s, x, y, w, h)) {
        for (int r = 0; r < h; r++) {
            uint8_t *row = row4(&s, y + r);
            for (int px = x; px < x + w; px++, i++)
                put_nib(row, px, nib(in, i));
        }
        return;
    }
    for (int r = 0; r < h; r++)
        for (int c = 0; c < w; c++, i++)
            gfx_surf_put(&s, x + c, y + r, nib(in, i));
}

/* Draws image `img` with flips rot (bit 0 mirror left-right, bit 1 up-down);
 * opaque: every pixel, else the transparent index is skipped. */
static void draw_image(gfx_sprites *sp, gfx_state *gs, const gfx_sprite_buf *b,
                       int x, int y, int rot, bool opaque)
{
    gfx_surf s = gfx_surf_target(gs);
    int skip = opaque ? -1 : sp->transparent;
    if (inside4(&s, x, y, b->w, b->h) && !(x & 1) && !(b->w & 1) && !(rot & 1)) {
        /* whole bytes: a byte with no transparent half goes as it is */
        size_t bw = (size_t)b->w / 2;
        for (int r = 0; r < b->h; r++) {
            int sy = (rot & 2) ? b->h - 1 - r : r;
            const uint8_t *src = b->pixels + (size_t)sy * bw;
            uint8_t *dst = row4(&s, y + r) + x / 2;
            for (size_t k = 0; k < bw; k++) {
                uint8_t v = src[k], lo = v & 15, hi = v >> 4;
                if (lo != skip && hi != skip)
                    dst[k] = v;
                else if (lo != skip)
                    dst[k] = (uint8_t)((dst[k] & 0xF0) | lo);
                else if (hi != skip)
                    dst[k] = (uint8_t)((dst[k] & 0x0F) | hi << 4);
            }
        }
        return;
    }
    if (inside4(&s, x, y, b->w, b->h) && !(b->w & 1) && !(rot & 1)) {
        /* odd x: the low half of a stored byte goes to a screen byte's
         * high half, its high half to the next byte's low half */
        size_t bw = (size_t)b->w / 2;
        for (int r = 0; r < b->h; r++) {
            int sy = (rot & 2) ? b->h - 1 - r : r;
            const uint8_t *src = b->pixels + (size_t)sy * bw;
            uint8_t *dst = row4(&s, y + r) + x / 2;
            for (size_t k = 0; k < bw; k++) {
                uint8_t v = src[k], lo = v & 15, hi = v >> 4;
                if (lo != skip)
                    dst[k] = (uint8_t)((dst[k] & 0x0F) | lo << 4);
                if (hi != skip)
                    dst[k + 1] = (uint8_t)((dst[k + 1] & 0xF0) | hi);
            }
        }
        return;
    }
    if (inside4(&s, x, y, b->w, b->h)) {
        for (int r = 0; r < b->h; r++) {
            int sy = (rot & 2) ? b->h - 1 - r : r;
            long base = (long)sy * b->w;
            uint8_t *row = row4(&s, y + r);
            for (int c = 0; c < b->w; c++) {
                int sx = (rot & 1) ? b->w - 1 - c : c;
                uint8_t v = nib(b->pixels, base + sx);
                if (v != skip)
                    put_nib(row, x + c, v);
            }
        }
        return;
    }
    for (int r = 0; r < b->h; r++) {
        int sy = (rot & 2) ? b->h - 1 - r : r;
        for (int c = 0; c < b->w; c++) {
            int sx = (rot & 1) ? b->w - 1 - c : c;
            uint8_t v = nib(b->pixels, (long)sy * b->w + sx);
            if (v == skip)
                continue;
            gfx_surf_put(&s, x + c, y + r, gfx_surf_ink(&s, v));
        }
    }
}

static gfx_status need_store(gfx_sprites *sp, gfx_sprite_buf *b)
{
    if (!b->store) {
        b->store = gfx_sprite_alloc(sp, b->w, b->h);
        if (!b->store)
            return GFX_ERR_NO_MEMORY;
    }
    return GFX_OK;
}

/* Take down sprite n: its background back, inactive. */
static void blit_hide(gfx_sprites *sp, gfx_state *gs, int n)
{
    gfx_sprite_buf *b = &sp->buf[n];
    b->active = false;
    if (b->store)
        put_area(gs, b->x, b->y, b->w, b->h, b->store);
}

/* The firmware's show step. mode: 0 redraw where it is (no restore), 1
 * show (restore the old place first), 2 swap in (restore, keep the
 * store), 4 write (no restore, not made active); | 8: opaque. */
static gfx_status blit_show(gfx_sprites *sp, gfx_state *gs, int n, int x, int y,
                            int mode)
{
    gfx_sprite_buf *b = &sp->buf[n];
    int m = mode & 7;
    if (!b->pixels)
        return GFX_OK;
    gfx_status st = need_store(sp, b);
    if (st != GFX_OK)
        return st;
    if (!(m == 0 || (m & 4)) && b->active)
        put_area(gs, b->x, b->y, b->w, b->h, b->store);
    b->x = x;
    b->y = y;
    if (m != 2)
        read_area(gs, x, y, b->w, b->h, b->store);
    draw_image(sp, gs, b, x, y, b->rotation, (mode & 8) != 0);
    if (!(m & 4))
        b->active = true;
    return GFX_OK;
}

/* ---- display order ------------------------------------------------------ */

static void list_remove(uint8_t *l, int *count, int n)
{
    int j = 0;
    for (int i = 0; i < *count; i++)
        if (l[i] != n)
            l[j++] = l[i];
    *count = j;
}

static void list_add(uint8_t *l, int *count, int n)
{
    list_remove(l, count, n);
    l[(*count)++] = (uint8_t)n;
}

static void list_swap(uint8_t *l, int count, int n, int m)
{
    for (int i = 0; i < count; i++)
        if (l[i] == n)
            l[i] = (uint8_t)m;
}

static void order_add(gfx_sprites *sp, int n, int layer)
{
    sp->buf[n].layer = layer;
    sp->layer_use[layer]++;
    if (layer == 0)
        list_add(sp->zorder, &sp->nzorder, n);
    else
        list_add(sp->order, &sp->norder, n);
    sp->in_use++;
}

static void order_remove(gfx_sprites *sp, int n)
{
    gfx_sprite_buf *b = &sp->buf[n];
    if (b->layer < 0)
        return;
    sp->layer_use[b->layer]--;
    if (b->layer == 0)
        list_remove(sp->zorder, &sp->nzorder, n);
    else
        list_remove(sp->order, &sp->norder, n);
    sp->in_use--;
}

/* A hidden sprite's bookkeeping, as HIDE leaves it. */
static void forget_place(gfx_sprite_buf *b)
{
    b->x = b->y = GFX_SPR_INACTIVE;
    b->next_x = b->next_y = GFX_SPR_INACTIVE;
    b->layer = -1;
    b->lastcoll = 0;
    b->edges = 0;
}

static void hide_everything(gfx_sprites *sp, gfx_state *gs)
{
    for (int i = sp->norder - 1; i >= 0; i--)
        blit_hide(sp, gs, sp->order[i]);
    for (int i = sp->nzorder - 1; i >= 0; i--)
        blit_hide(sp, gs, sp->zorder[i]);
}

static void take_next(gfx_sprite_buf *b)
{
    if (b->next_x != GFX_SPR_INACTIVE) {
        b->x = b->next_x;
        b->next_x = GFX_SPR_INACTIVE;
    }
    if (b->next_y != GFX_SPR_INACTIVE) {
        b->y = b->next_y;
        b->next_y = GFX_SPR_INACTIVE;
    }
}

/* Redraws layer 0 from index z0 and the other layers from o0, bottom-up;
 * with `next`, NEXT positions are taken first (layer 0 too when
 * next_zero). */
static gfx_status redraw(gfx_sprites *sp, gfx_state *gs, int z0, int o0, bool next,
                         bool next_zero)
{
    gfx_status st = GFX_OK;
    for (int i = z0; i < sp->nzorder && st == GFX_OK; i++) {
        gfx_sprite_buf *b = &sp->buf[sp->zorder[i]];
        if (next_zero)
            take_next(b);
        st = blit_show(sp, gs, sp->zorder[i], b->x, b->y, 0);
    }
    for (int i = o0; i < sp->norder && st == GFX_OK; i++) {
        gfx_sprite_buf *b = &sp->buf[sp->order[i]];
        if (next)
            take_next(b);
        st = blit_show(sp, gs, sp->order[i], b->x, b->y, 0);
    }
    return st;
}

/* Hides the sprites above n top-down and n itself; *zero says n was on
 * layer 0 and *at is its index in its list (-1 if not found). */
static void hide_down_to(gfx_sprites *sp, gfx_state *gs, int n, bool *zero, int *at)
{
    *zero = false;
    *at = -1;
    for (int i = sp->norder - 1; i >= 0; i--) {
        blit_hide(sp, gs, sp->order[i]);
        if (sp->order[i] == n) {
            *at = i;
            return;
        }
    }
    for (int i = sp->nzorder - 1; i >= 0; i--) {
        blit_hide(sp, gs, sp->zorder[i]);
        if (sp->zorder[i] == n) {
            *at = i;
            *zero = true;
            return;
        }
    }
}

/* ---- collisions --------------------------------------------------------- */

static bool boxes_touch(const gfx_sprite_buf *a, const gfx_sprite_buf *b)
{
    /* the firmware's test: boxes that overlap or share an edge line */
    return !(a->x + a->w < b->x || a->x > b->x + b->w || a->y + a->h < b->y ||
             a->y > b->y + b->h);
}

static void add_coll(gfx_sprite_buf *b, int *n, int code)
{
    if (*n < GFX_SPR_MAXCOLL)
        b->coll[(*n)++] = (uint8_t)code;
}

/* Edges newly crossed (reported once until the sprite is back inside). */
static void check_edges(gfx_state *gs, gfx_sprite_buf *b, int *n)
{
    static const int bit[4] = {1, 2, 4, 8};
    bool out[4] = {b->x < 0, b->y < 0, b->x + b->w > gs->hres, b->y + b->h > gs->vres};
    for (int e = 0; e < 4; e++) {
        if (out[e]) {
            if (!(b->edges & bit[e])) {
                b->edges |= bit[e];
                add_coll(b, n, 0xF0 | bit[e]);
            }
        } else {
            b->edges &= ~bit[e];
        }
    }
}

static void check_statics(gfx_sprites *sp, int k, int *n)
{
    gfx_sprite_buf *b = &sp->buf[k];
    for (int i = 1; i <= GFX_SPR_STATICS; i++) {
        const gfx_spr_static *o = &sp->st[i];
        if (!o->active)
            continue;
        /* strict overlap here, unlike sprite against sprite */
        if (b->x + b->w <= o->x || b->x >= o->x + o->w || b->y + b->h <= o->y ||
            b->y >= o->y + o->h)
            continue;
        add_coll(b, n, 0x80 | i);
        sp->st_found = true;
        sp->st_sprite = k;
        sp->st_object = i;
    }
}

static uint64_t bit_of(int k)
{
    return (uint64_t)1 << (k - 1);
}

/* Collisions after sprite `moved` (1..64) moved, or after everything
 * moved (moved = 0: MOVE, RESTORE, SCROLL). */
static void process_collisions(gfx_sprites *sp, gfx_state *gs, int moved)
{
    sp->coll_found = false;
    sp->which_collided = -1;
    memset(sp->coll0, 0, sizeof sp->coll0);
    if (moved) {
        gfx_sprite_buf *b = &sp->buf[moved];
        int n = 1;
        memset(b->coll, 0, sizeof b->coll);
        bool any = b->layer == 0 ||
                   sp->layer_use[b->layer] + sp->layer_use[0] > 1;
        for (int k = 1; k <= GFX_SPRITES && any; k++) {
            gfx_sprite_buf *o = &sp->buf[k];
            if (k == moved || !o->defined)
                continue;
            uint64_t m = bit_of(k);
            if (!o->active) {
                b->lastcoll &= ~m;
                continue;
            }
            /* a sprite on layer 0 meets every layer; others their own
             * layer and layer 0 */
            if (b->layer != 0 && o->layer != b->layer && o->layer != 0)
                continue;
            if (boxes_touch(o, b)) {
                if (!(b->lastcoll & m))
                    add_coll(b, &n, k);
                b->lastcoll |= m;
                o->lastcoll |= bit_of(moved);
            } else {
                b->lastcoll &= ~m;
                o->lastcoll &= ~bit_of(moved);
            }
        }
        check_edges(gs, b, &n);
        check_statics(sp, moved, &n);
        if (n > 1) {
            sp->coll_found = true;
            sp->which_collided = moved;
            b->coll[0] = (uint8_t)(n - 1);
        }
        return;
    }
    int bcol = 1;
    for (int k = 1; k <= GFX_SPRITES; k++) {
        gfx_sprite_buf *b = &sp->buf[k];
        if (!b->active)
            continue;
        int n = 1;
        memset(b->coll, 0, sizeof b->coll);
        if (sp->layer_use[b->layer] + sp->layer_use[0] > 1) {
            for (int kk = 1; kk <= GFX_SPRITES; kk++) {
                gfx_sprite_buf *o = &sp->buf[kk];
                if (kk == k || !o->active)
                    continue;
                if (o->layer != b->layer && o->layer != 0)
                    continue;
                uint64_t m = bit_of(k); /* [compat] the firmware's mask here
                                           is the sprite's own bit */
                if (boxes_touch(o, b)) {
                    if (!(b->lastcoll & m))
                        add_coll(b, &n, kk);
                    b->lastcoll |= m;
                } else {
                    b->lastcoll &= ~m;
                }
            }
        }
        check_edges(gs, b, &n);
        check_statics(sp, k, &n);
        /* [compat] as the firmware: a sprite with three reports is not
         * counted (its n has reached the limit) */
        if (n > 1 && n < GFX_SPR_MAXCOLL && bcol < GFX_SPR_MAXCOLL) {
            sp->coll0[bcol++] = (uint8_t)k;
            b->coll[0] = (uint8_t)(n - 1);
        }
    }
    if (bcol > 1) {
        sp->coll_found = true;
        sp->which_collided = 0;
        sp->coll0[0] = (uint8_t)(bcol - 1);
    }
}

/* ---- commands ----------------------------------------------------------- */

static gfx_status loaded(gfx_sprites *sp, int n)
{
    if (n < 1 || n > GFX_SPRITES || !sp->buf[n].pixels)
        return fail(sp, "Buffer not in use", 0);
    return GFX_OK;
}

gfx_status gfx_spr_show(gfx_sprites *sp, gfx_state *gs, int n, int x, int y,
                        int layer, int rot, bool safe, bool renew)
{
    if (sp->hidden_all)
        return fail(sp, "Sprites are hidden", 0);
    gfx_status st = loaded(sp, n);
    if (st != GFX_OK)
        return st;
    if (layer < 0 || layer >= GFX_SPR_LAYERS || rot < 0 || rot > 7)
        return GFX_ERR_RANGE;
    gfx_sprite_buf *b = &sp->buf[n];
    if ((st = need_store(sp, b)) != GFX_OK)
        return st;
    int mode = 1;
    b->rotation = rot & 3;
    if (rot > 3)
        mode |= 8;
    if (!safe) {
        if (b->active)
            order_remove(sp, n);
        order_add(sp, n, layer);
        st = blit_show(sp, gs, n, x, y, mode);
    } else if (!b->active) {
        order_add(sp, n, layer);
        st = blit_show(sp, gs, n, x, y, mode);
    } else if (renew) {
        bool zero;
        int at;
        hide_down_to(sp, gs, n, &zero, &at);
        order_remove(sp, n);
        forget_place(b);
        st = zero ? redraw(sp, gs, at, 0, false, false)
                  : redraw(sp, gs, sp->nzorder, at, false, false);
        if (st == GFX_OK) {
            order_add(sp, n, layer);
            st = blit_show(sp, gs, n, x, y, mode);
        }
    } else {
        /* [compat] the firmware's SHOW SAFE of a shown sprite keeps its
         * layer and draws it with transparency */
        bool zero;
        int at;
        hide_down_to(sp, gs, n, &zero, &at);
        st = blit_show(sp, gs, n, x, y, 1);
        if (st == GFX_OK && at >= 0)
            st = zero ? redraw(sp, gs, at + 1, 0, false, false)
                      : redraw(sp, gs, sp->nzorder, at + 1, false, false);
    }
    if (st == GFX_OK)
        process_collisions(sp, gs, n);
    return st;
}

gfx_status gfx_spr_hide(gfx_sprites *sp, gfx_state *gs, int n, bool safe)
{
    if (safe && sp->hidden_all)
        return fail(sp, "Sprites are hidden", 0);
    gfx_status st = loaded(sp, n);
    if (st != GFX_OK)
        return st;
    gfx_sprite_buf *b = &sp->buf[n];
    if (!b->active)
        return fail(sp, "Not Showing", 0);
    if (!safe) {
        blit_hide(sp, gs, n);
        order_remove(sp, n);
        forget_place(b);
        return GFX_OK;
    }
    bool zero;
    int at;
    hide_down_to(sp, gs, n, &zero, &at);
    order_remove(sp, n);
    forget_place(b);
    /* what was above it comes back, each saving its background afresh */
    return zero ? redraw(sp, gs, at, 0, false, false)
                : redraw(sp, gs, sp->nzorder, at, false, false);
}

gfx_status gfx_spr_hide_all(gfx_sprites *sp, gfx_state *gs)
{
    if (sp->hidden_all)
        return fail(sp, "Sprites are hidden", 0);
    hide_everything(sp, gs);
    sp->hidden_all = true;
    return GFX_OK;
}

gfx_status gfx_spr_restore(gfx_sprites *sp, gfx_state *gs)
{
    if (!sp->hidden_all)
        return fail(sp, "Sprites are not hidden", 0);
    gfx_status st = redraw(sp, gs, 0, 0, true, false);
    sp->hidden_all = false;
    process_collisions(sp, gs, 0);
    return st;
}

gfx_status gfx_spr_move(gfx_sprites *sp, gfx_state *gs)
{
    if (sp->hidden_all)
        return fail(sp, "Sprites are hidden", 0);
    hide_everything(sp, gs);
    gfx_status st = redraw(sp, gs, 0, 0, true, true);
    process_collisions(sp, gs, 0);
    return st;
}

gfx_status gfx_spr_next(gfx_sprites *sp, int n, int x, int y)
{
    if (n < 1 || n > GFX_SPRITES || !sp->buf[n].defined)
        return fail(sp, "Buffer not in use", 0);
    sp->buf[n].next_x = x;
    sp->buf[n].next_y = y;
    return GFX_OK;
}

gfx_status gfx_spr_swap(gfx_sprites *sp, gfx_state *gs, int n, int m, int rot)
{
    if (sp->hidden_all)
        return fail(sp, "Sprites are hidden", 0);
    if (n < 1 || n > GFX_SPRITES || m < 1 || m > GFX_SPRITES || rot < 0 || rot > 7)
        return GFX_ERR_RANGE;
    gfx_sprite_buf *a = &sp->buf[n], *b = &sp->buf[m];
    if (!a->pixels || !a->active)
        return fail(sp, "Original buffer not displayed", 0);
    if (!b->pixels)
        return fail(sp, "New buffer not defined", 0);
    if (b->active)
        return fail(sp, "New buffer already displayed", 0);
    if (a->w != b->w || a->h != b->h)
        return fail(sp, "Size mismatch", 0);
    /* b takes a's place and a's background store */
    uint8_t *t = b->store;
    b->store = a->store;
    a->store = t;
    b->x = a->x;
    b->y = a->y;
    b->layer = a->layer;
    b->lastcoll = a->lastcoll;
    if (b->layer == 0)
        list_swap(sp->zorder, sp->nzorder, n, m);
    else
        list_swap(sp->order, sp->norder, n, m);
    a->x = a->y = a->next_x = a->next_y = GFX_SPR_INACTIVE;
    a->layer = -1;
    a->active = false;
    a->lastcoll = 0;
    int mode = 2;
    b->rotation = rot & 3;
    if (rot > 3)
        mode |= 8;
    /* [compat] as the firmware: the old image is not taken down first
     * (b was not active), so it shows where the new one is transparent
     * until the next hide */
    return blit_show(sp, gs, m, b->x, b->y, mode);
}

gfx_status gfx_spr_write(gfx_sprites *sp, gfx_state *gs, int n, int x, int y,
                         int rot)
{
    gfx_status st = loaded(sp, n);
    if (st != GFX_OK)
        return st;
    if (rot < 0 || rot > 7)
        return GFX_ERR_RANGE;
    gfx_sprite_buf *b = &sp->buf[n];
    int mode = 4;
    if (!(rot & 4))
        mode |= 8;
    b->rotation = rot & 3;
    /* [compat] the firmware's WRITE goes through the show step, so it
     * also records the place and saves the background there */
    return blit_show(sp, gs, n, x, y, mode);
}

gfx_status gfx_spr_read(gfx_sprites *sp, gfx_state *gs, int n, int x, int y,
                        int w, int h)
{
    if (n < 1 || n > GFX_SPRITES)
        return GFX_ERR_RANGE;
    if (w < 1 || h < 1)
        return GFX_OK;
    gfx_sprite_buf *b = &sp->buf[n];
    if (!b->pixels) {
        /* bigger than any framebuffer cannot be a sensible sprite and is
         * more memory than the device has */
        if (w > 4096 || h > 4096)
            return GFX_ERR_NO_MEMORY;
        uint8_t *p = gfx_sprite_alloc(sp, w, h);
        if (!p)
            return GFX_ERR_NO_MEMORY;
        gfx_spr_install(sp, n, w, h, p);
    } else {
        if (b->master)
            return fail(sp, "Can't read into a copy", 0);
        if (b->copies)
            return fail(sp, "Copies exist", 0);
        if (b->w != w || b->h != h)
            return fail(sp, "Existing buffer is incorrect size", 0);
    }
    read_area(gs, x, y, w, h, b->pixels);
    return GFX_OK;
}

gfx_status gfx_spr_copy(gfx_sprites *sp, int n, int first, int count)
{
    gfx_status st = loaded(sp, n);
    if (st != GFX_OK)
        return st;
    if (first < 1 || first > GFX_SPRITES || count < 1)
        return GFX_ERR_RANGE;
    for (int c = first; c < first + count; c++) {
        if (c > GFX_SPRITES)
            return GFX_ERR_SPRITE_MAX; /* the firmware runs off its table */
        if (sp->buf[c].pixels)
            return fail(sp, "Buffer already in use %", c);
        if (sp->buf[n].master)
            return fail(sp, "Can't copy a copy", 0);
    }
    for (int c = first; c < first + count; c++) {
        gfx_sprite_buf *d = &sp->buf[c];
        d->store = gfx_sprite_alloc(sp, sp->buf[n].w, sp->buf[n].h);
        if (!d->store)
            return GFX_ERR_NO_MEMORY;
        gfx_spr_install(sp, c, sp->buf[n].w, sp->buf[n].h, sp->buf[n].pixels);
        d->master = n;
        sp->buf[n].copies++;
    }
    sp->buf[n].lastcoll = 0;
    return GFX_OK;
}

/* Moves the centre of a box by (dx, -dy) with wrap-around, as layer 0 and
 * static objects follow the background. */
static void wrap_centre(int *x, int *y, int w, int h, int dx, int dy, int W, int H)
{
    int cx = *x + (w >> 1) + dx, cy = *y + (h >> 1) - dy;
    if (cx >= W)
        cx -= W;
    if (cx < 0)
        cx += W;
    if (cy >= H)
        cy -= H;
    if (cy < 0)
        cy += H;
    *x = cx - (w >> 1);
    *y = cy - (h >> 1);
}

/* Shifts the whole target: content moves right by dx (left if negative)
 * and up by dy (down if negative); the columns and rows that come in
 * wrap round (fill -2), are filled (fill >= 0) or keep what they had. */
static gfx_status scroll_target(gfx_state *gs, int dx, int dy, int32_t fill)
{
    gfx_surf s = gfx_surf_target(gs);
    int W = s.w, H = s.h;
    gfx_ink *row = malloc(sizeof *row * (size_t)(W > H ? W : H)); /* any depth */
    if (!row)
        return GFX_ERR_NO_MEMORY;
    if (dx) {
        int ax = dx > 0 ? dx : -dx;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++)
                row[x] = gfx_surf_get(&s, x, y);
            for (int x = 0; x < W; x++) {
                int from = x - dx;
                bool in = from >= 0 && from < W;
                if (in)
                    gfx_surf_put(&s, x, y, row[from]);
                else if (fill == -2)
                    gfx_surf_put(&s, x, y, row[(from + W) % W]);
            }
        }
        if (fill >= 0) {
            gfx_ink v = gfx_surf_colour(&s, fill);
            if (dx > 0)
                gfx_surf_rect(&s, 0, 0, ax - 1, H - 1, v);
            else
                gfx_surf_rect(&s, W - ax, 0, W - 1, H - 1, v);
        }
    }
    if (dy) {
        int ay = dy > 0 ? dy : -dy;
        for (int x = 0; x < W; x++) {
            for (int y = 0; y < H; y++)
                row[y] = gfx_surf_get(&s, x, y);
            for (int y = 0; y < H; y++) {
                int from = y + dy;
                bool in = from >= 0 && from < H;
                if (in)
                    gfx_surf_put(&s, x, y, row[from]);
                else if (fill == -2)
                    gfx_surf_put(&s, x, y, row[(from % H + H) % H]);
            }
        }
        if (fill >= 0) {
            gfx_ink v = gfx_surf_colour(&s, fill);
            if (dy > 0)
                gfx_surf_rect(&s, 0, H - ay, W - 1, H - 1, v);
            else
                gfx_surf_rect(&s, 0, 0, W - 1, ay - 1, v);
        }
    }
    free(row);
    return GFX_OK;
}

gfx_status gfx_spr_scroll(gfx_sprites *sp, gfx_state *gs, int x, int y,
                          int32_t fill)
{
    if (sp->hidden_all)
        return fail(sp, "Sprites are hidden", 0);
    if (x == 0 && y == 0)
        return GFX_OK;
    int W = gs->hres, H = gs->vres;
    for (int i = sp->norder - 1; i >= 0; i--)
        blit_hide(sp, gs, sp->order[i]);
    for (int i = sp->nzorder - 1; i >= 0; i--) {
        gfx_sprite_buf *b = &sp->buf[sp->zorder[i]];
        blit_hide(sp, gs, sp->zorder[i]);
        wrap_centre(&b->x, &b->y, b->w, b->h, x, y, W, H);
    }
    for (int i = 1; i <= GFX_SPR_STATICS; i++)
        if (sp->st[i].active)
            wrap_centre(&sp->st[i].x, &sp->st[i].y, sp->st[i].w, sp->st[i].h, x, y,
                        W, H);
    gfx_status st = scroll_target(gs, x, y, fill);
    gfx_status st2 = redraw(sp, gs, 0, 0, true, false);
    process_collisions(sp, gs, 0);
    return st != GFX_OK ? st : st2;
}

void gfx_spr_static_set(gfx_sprites *sp, int n, bool on, int x, int y, int w,
                        int h)
{
    if (n < 1 || n > GFX_SPR_STATICS)
        return;
    gfx_spr_static *o = &sp->st[n];
    if (!on) {
        memset(o, 0, sizeof *o);
        return;
    }
    o->x = x;
    o->y = y;
    o->w = w;
    o->h = h;
    o->active = true;
}

void gfx_spr_static_clear(gfx_sprites *sp)
{
    memset(sp->st, 0, sizeof sp->st);
    sp->st_found = false;
    sp->st_sprite = -1;
    sp->st_object = -1;
}

void gfx_spr_install(gfx_sprites *sp, int n, int w, int h, uint8_t *p)
{
    gfx_sprite_buf *b = &sp->buf[n];
    uint8_t *store = b->store;
    memset(b, 0, sizeof *b);
    b->store = store;
    b->w = w;
    b->h = h;
    b->pixels = p;
    b->defined = true;
    b->layer = -1;
    b->x = b->y = b->next_x = b->next_y = GFX_SPR_INACTIVE;
    sp->any_defined = true;
}

int gfx_spr_background(gfx_sprites *sp, int n)
{
    if (n < 1 || n > GFX_SPRITES)
        return 0;
    gfx_sprite_buf *b = &sp->buf[n];
    if (!b->active || !b->store)
        return 0;
    int w = b->w, h = b->h;
    /* each row's first and last opaque column, each column's first and
     * last opaque row, of the image as stored (unflipped) */
    int *bl = malloc(sizeof(int) * (size_t)(2 * h + 2 * w));
    if (!bl)
        return -1;
    int *br = bl + h, *bt = br + h, *bb = bt + w;
    for (int x = 0; x < w; x++) {
        bt[x] = INT_MAX;
        bb[x] = -1;
    }
    for (int y = 0; y < h; y++) {
        bl[y] = w;
        br[y] = -1;
        for (int x = 0; x < w; x++) {
            if (nib(b->pixels, (long)y * w + x) == sp->transparent)
                continue;
            if (bl[y] == w)
                bl[y] = x;
            br[y] = x;
            bb[x] = y;
            if (bt[x] == INT_MAX)
                bt[x] = y;
        }
    }
    int *g = b->bgc;
    int ret = 0;
    g[0] = -1, g[1] = INT_MAX, g[2] = -1, g[3] = INT_MAX;
    g[4] = g[5] = g[6] = g[7] = -1;
    for (int py = 0; py < h; py++)
        for (int px = 0; px < w; px++) {
            if (nib(b->store, (long)py * w + px) == sp->transparent)
                continue;
            if (px > g[0])
                g[0] = px;
            if (px < g[1])
                g[1] = px;
            if (py > g[2])
                g[2] = py;
            if (py < g[3])
                g[3] = py;
            if (ret == 0)
                ret = 1;
            int bx = (b->rotation & 1) ? w - 1 - px : px;
            int by = (b->rotation & 2) ? h - 1 - py : py;
            if (bx >= bl[by] && bx <= br[by]) {
                if (bx - bl[by] > g[4]) {
                    g[4] = bx - bl[by];
                    ret = 2;
                }
                if (br[by] - bx > g[5]) {
                    g[5] = br[by] - bx;
                    ret = 2;
                }
            }
            if (by >= bt[bx] && by <= bb[bx]) {
                if (by - bt[bx] > g[6]) {
                    g[6] = by - bt[bx];
                    ret = 2;
                }
                if (bb[bx] - by > g[7]) {
                    g[7] = bb[bx] - by;
                    ret = 2;
                }
            }
        }
    free(bl);
    g[0] = g[0] == -1 ? 0 : g[0] + 1;
    g[1] = g[1] == INT_MAX ? 0 : w - g[1];
    g[2] = g[2] == -1 ? 0 : g[2] + 1;
    g[3] = g[3] == INT_MAX ? 0 : h - g[3];
    for (int i = 4; i < 8; i++)
        g[i] = g[i] == -1 ? 0 : g[i] + 1;
    if (g[0] == w)
        g[0] = 0;
    if (g[1] == w)
        g[1] = 0;
    if (g[2] == h)
        g[2] = 0;
    if (g[3] == h)
        g[3] = 0;
    for (int i = 4; i < 8; i += 2) {
        if (g[i] && g[i + 1]) {
            if (g[i] < g[i + 1])
                g[i + 1] = 0;
            else if (g[i] > g[i + 1])
                g[i] = 0;
            else
                g[i] = g[i + 1] = 0;
        }
    }
    return ret;
}
