/* Render phase 3: textured wall columns. The texture is mapped from the
 * full, unclipped wall span, so it stays fixed to the wall however tall the
 * wall is on screen. Columns are drawn in pairs, so that where both pixels
 * of a byte are wall the byte is written whole: short walls row by row,
 * tall ones run by run. */
#include "internal.h"

#include <string.h>

/* The eight-entry colour tables below are built a 32-bit word at a time. */
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "phase_walls.c builds its byte tables as little-endian words"
#endif

/* Texel rows are tracked in 3.29 fixed point, modulo 8: the top three bits
 * are the pattern row (the pattern repeats every 8 of a wall's 16 texel
 * rows), so unsigned wrap-around is exactly the repetition. */
#define V_ONE (1u << 29)
#define V_SCALE 536870912.0f /* 2^29 */
/* Walls stepping fewer texel rows than this per screen row (taller than 64
 * rows) are drawn run by run; shorter ones row by row. */
#define RUN_RATE 0.25f
/* [tolerance] The two columns of a pair share one texel mapping when that
 * moves no texel edge of either by more than this many pixels. */
#define SHARE_SHIFT 0.25f

/* Small helpers called from several places, forced inline for speed (a
 * call costs more than their bodies). Built for size (-Os: the firmware)
 * gcc decides instead: forcing them there cost 268 bytes of M33 code
 * and saved only 1.6K instructions of a hall frame. */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
#define WALLS_INLINE __attribute__((always_inline)) inline
#else
#define WALLS_INLINE inline
#endif

/* WALLS_QUAD: four columns over the same rows with one texel mapping
 * (group_ok) drawn as one, two bytes a row, on 64-bit hosts (x86-64)
 * only. The M33 draws them as two pairs with that mapping, the same
 * pixels: the quad's own code is worth more there than its speed. */
#if RAY_WIDE_HOST
#define WALLS_QUAD 1
#else
#define WALLS_QUAD 0
#endif

/* What the phase needs of the frame, and the colours of the last face. */
typedef struct walls_ctx {
    const ray_state *st;
    const ray_columns *cols;
    uint8_t *pixels;
    int stride, height;
    float half_h;
    float rate_k;  /* texel rows per screen row per unit of distance */
    unsigned key;  /* wall type | side << 5 of the colours below */
    uint32_t base, diff; /* bg in every byte, fg ^ bg in every byte */
    const uint8_t *pattern; /* the wall's pattern, by texel column */
} walls_ctx;

/* One wall column as the cast phase left it. */
typedef struct wcol {
    int top;       /* wall rows [top, H - top) */
    float perp;    /* distance (RAY_MIN_DIST and less: at the wall) */
    uint32_t w[2]; /* colour of pattern row k in the low nibble of byte k
                      of w[0] (rows 0..3) and w[1] (rows 4..7) */
} wcol;

/* Where texel rows fall on screen rows: row `top` shows pattern row v >> 29
 * and every row down adds `step` (mod 2^32: 8 texel rows). */
typedef struct tmap {
    uint32_t v, step;
    bool runs; /* tall enough to draw run by run */
} tmap;

/* spread[m]: byte i is 0xFF where bit i of m (0..15) is set */
static const uint32_t spread[16] = {
    0x00000000u, 0x000000FFu, 0x0000FF00u, 0x0000FFFFu,
    0x00FF0000u, 0x00FF00FFu, 0x00FFFF00u, 0x00FFFFFFu,
    0xFF000000u, 0xFF0000FFu, 0xFF00FF00u, 0xFF00FFFFu,
    0xFFFF0000u, 0xFFFF00FFu, 0xFFFFFF00u, 0xFFFFFFFFu,
};

/* Columns x .. x + n - 1 into c. */
static void load_columns(walls_ctx *k, int x, int n, wcol *c)
{
    const uint8_t *walls = k->cols->wall + x, *texs = k->cols->tex + x;
    const int16_t *tops = k->cols->top + x;
    const float *dist = k->cols->dist + x;
    unsigned key = k->key;
    uint32_t base = k->base, diff = k->diff;
    const uint8_t *pattern = k->pattern;
    for (int i = 0; i < n; i++, c++) {
        const unsigned wall = walls[i], tex = texs[i];
        if ((wall | (tex & 8) << 2) != key) {
            /* neighbouring columns mostly share a face */
            const ray_wall_def *def = &k->st->walls[wall];
            unsigned fg = def->fg, bg = def->bg;
            if (tex & 8) {
                fg = dim_colour((uint8_t)fg);
                bg = dim_colour((uint8_t)bg);
            }
            key = wall | (tex & 8) << 2;
            base = bg * 0x01010101u;
            diff = (fg ^ bg) * 0x01010101u;
            pattern = ray_pattern_columns[def->pattern];
        }
        const unsigned mask = pattern[tex & 7];
        c->w[0] = base ^ (diff & spread[mask & 15]);
        c->w[1] = base ^ (diff & spread[mask >> 4]);
        c->top = tops[i];
        c->perp = dist[i];
    }
    k->key = key;
    k->base = base;
    k->diff = diff;
    k->pattern = pattern;
}

/* The texel mapping of column c. Row y shows texel row
 * floor(8 + (y + 0.5 - H / 2) * 16 / span) of the whole, unclipped wall
 * (span = H / perp rows, centred on the horizon), so it is taken from the
 * horizon: with an odd height the middle row lies exactly on texel edge 8,
 * and gets texel row 8 as exact arithmetic would, in every column. */
static WALLS_INLINE void map_column(const walls_ctx *k, const wcol *c, tmap *m)
{
    /* [compat] the firmware stretches the pattern over the visible rows
     * only, so close walls swim; this maps from the whole span */
    const float perp = c->perp > RAY_MIN_DIST ? c->perp : RAY_MIN_DIST;
    const float rate = perp * k->rate_k; /* 16 / span */
    float r = rate;
    if (r >= 16.0f) /* under a row tall: the rate modulo 16 (exact) */
        r -= 16.0f * (float)(int)(r * 0.0625f);
    /* half a row's worth of texel rows, rounded down (< 2^32) */
    const uint32_t half = (uint32_t)(r * (V_SCALE * 0.5f));
    /* texel rows from the horizon back up to the middle of row top */
    const uint64_t back =
        (uint64_t)(uint32_t)(k->height - 1 - 2 * c->top) * half;
    /* the top row's centre lies inside the wall: texel row >= 0 unless
     * rounding says otherwise */
    m->v = back >> 32 ? 0u : 0u - (uint32_t)back;
    m->step = 2u * half;
    m->runs = rate < RUN_RATE;
}

/* The same, called: where a column's mapping is needed less often. */
RAY_NOINLINE static void map_column_call(const walls_ctx *k, const wcol *c,
                                         tmap *m)
{
    map_column(k, c, m);
}

/* Whether b may be drawn with a's texel mapping: a texel edge k sits at row
 * H / 2 + span * (k / 16 - 1 / 2), so another span moves it by at most
 * |span_a - span_b| / 2, and a visible one by at most
 * |perp_a - perp_b| / perp * (H / 2 + 1). */
static bool can_share(const walls_ctx *k, const wcol *a, const wcol *b)
{
    const float d = fabsf(a->perp - b->perp);
    const float near = a->perp < b->perp ? a->perp : b->perp;
    return d * k->half_h <= SHARE_SHIFT * a->perp * b->perp ||
           d * (k->half_h + 1.0f) <= SHARE_SHIFT * near;
}

/* Rows until a mapping stepping `step` (< V_ONE) from v reaches the next
 * texel row. */
static WALLS_INLINE int rows_left(uint32_t v, uint32_t step)
{
    return (int)((V_ONE - (v & (V_ONE - 1)) + step - 1) / step);
}

/* `n` rows of one byte from p down. */
static void fill(uint8_t *p, int stride, int n, uint8_t byte)
{
    for (; n >= 4; n -= 4) {
        p[0] = byte;
        p[stride] = byte;
        p[2 * stride] = byte;
        p[3 * stride] = byte;
        p += 4 * stride;
    }
    for (; n > 0; n--, p += stride)
        *p = byte;
}

/* `n` > 0 rows from p down coloured from tab by the mapping m (texel row v
 * at p); `keep` is the nibble of each byte to leave (0: write it whole). */
static void draw_rows(uint8_t *p, int stride, int n, uint32_t v,
                      const tmap *m, const uint8_t *tab, unsigned keep)
{
    const uint32_t step = m->step;
    if (!m->runs) {
        if (!keep) {
            for (; n > 0; n--, p += stride, v += step)
                *p = tab[v >> 29];
        } else {
            for (; n > 0; n--, p += stride, v += step)
                *p = (uint8_t)((*p & keep) | (tab[v >> 29] & ~keep));
        }
        return;
    }
    while (n > 0) {
        int r = rows_left(v, step);
        if (r > n)
            r = n;
        const uint8_t byte = tab[v >> 29];
        v += (uint32_t)r * step;
        n -= r;
        if (!keep) {
            fill(p, stride, r, byte);
            p += (long)r * stride;
        } else {
            const uint8_t put = (uint8_t)(byte & ~keep);
            for (; r > 0; r--, p += stride)
                *p = (uint8_t)((*p & keep) | put);
        }
    }
}

/* `n` rows from p down, both nibbles, each column by its own mapping:
 * column a from ta by ma (texel row va at p), b from tb by mb. */
static void draw_rows2(uint8_t *p, int stride, int n, uint32_t va,
                       const tmap *ma, const uint8_t *ta, uint32_t vb,
                       const tmap *mb, const uint8_t *tb)
{
    const uint32_t sa = ma->step, sb = mb->step;
    if (!ma->runs || !mb->runs) {
        for (; n > 0; n--, p += stride, va += sa, vb += sb)
            *p = (uint8_t)(ta[va >> 29] | tb[vb >> 29]);
        return;
    }
    int ra = rows_left(va, sa), rb = rows_left(vb, sb);
    while (n > 0) {
        int r = ra < rb ? ra : rb;
        if (r > n)
            r = n;
        const uint8_t byte = (uint8_t)(ta[va >> 29] | tb[vb >> 29]);
        va += (uint32_t)r * sa;
        vb += (uint32_t)r * sb;
        n -= r;
        ra -= r;
        rb -= r;
        if (!ra)
            ra = rows_left(va, sa);
        if (!rb)
            rb = rows_left(vb, sb);
        fill(p, stride, r, byte);
        p += (long)r * stride;
    }
}

/* Short walls seen whole: `n` rows of one byte (len 1) or two (len 2) from
 * p down, row by row. Kept apart so its few variables stay in registers. */
RAY_NOINLINE static void rows_whole(uint8_t *p, int stride, int n,
                                    uint32_t v, uint32_t step,
                                    const void *tab, int len)
{
    if (!WALLS_QUAD || len == 1) { /* len 2 only for the quads */
        const uint8_t *t = tab;
        for (int pairs = n >> 1; pairs > 0; pairs--) {
            p[0] = t[v >> 29];
            v += step;
            p[stride] = t[v >> 29];
            v += step;
            p += 2 * stride;
        }
        if (n & 1)
            *p = t[v >> 29];
    } else {
        const uint16_t *t = tab;
        for (int pairs = n >> 1; pairs > 0; pairs--) {
            memcpy(p, &t[v >> 29], 2);
            v += step;
            memcpy(p + stride, &t[v >> 29], 2);
            v += step;
            p += 2 * stride;
        }
        if (n & 1)
            memcpy(p, &t[v >> 29], 2);
    }
}

/* Column x alone, its own mapping, the other nibble of each byte kept. */
static void draw_single(const walls_ctx *k, int x, const wcol *c)
{
    const int end = k->height - c->top;
    if (c->top >= end)
        return;
    const int shift = (x & 1) * 4;
    uint32_t w[2] = {c->w[0] << shift, c->w[1] << shift};
    uint8_t tab[8];
    memcpy(tab, w, 8);
    tmap m;
    map_column_call(k, c, &m);
    draw_rows(k->pixels + (long)c->top * k->stride + (x >> 1), k->stride,
              end - c->top, m.v, &m, tab, (x & 1) ? 0x0Fu : 0xF0u);
}

/* The pair at x. Where both columns are wall each byte is written whole;
 * the taller column, t, is drawn alone above and below the other (as many
 * rows below as above: walls are symmetric about the horizon). When
 * can_share allows, both use t's mapping and one colour table. `shared`
 * (or NULL): the first column of a group_ok group of four the pair belongs
 * to, whose mapping both use, as draw_quad would. */
static void draw_pair(const walls_ctx *k, int x, const wcol *a,
                      const wcol *b, const wcol *shared)
{
    const bool a_tall = a->top <= b->top;
    const wcol *t = a_tall ? a : b, *o = a_tall ? b : a;
    if (2 * t->top >= k->height)
        return; /* no wall row in either column */
    if (2 * o->top >= k->height) { /* the other column has no wall row */
        draw_single(k, a_tall ? x : x + 1, t);
        return;
    }
    const bool share = shared || can_share(k, a, b);
    uint32_t w[2] = {a->w[0] | b->w[0] << 4, a->w[1] | b->w[1] << 4};
    uint8_t tab[8];
    memcpy(tab, w, 8);
    tmap m;
    map_column(k, shared ? shared : t, &m);
    const int stride = k->stride;
    const uint32_t step = m.step;
    uint8_t *p = k->pixels + (long)t->top * stride + (x >> 1);
    uint32_t v = m.v;
    const int alone = o->top - t->top, both = k->height - 2 * o->top;
    if (alone) {
        const unsigned keep = a_tall ? 0xF0u : 0x0Fu;
        draw_rows(p, stride, alone, v, &m, tab, keep);
        draw_rows(p + (long)(alone + both) * stride, stride, alone,
                  v + (uint32_t)(alone + both) * step, &m, tab, keep);
        p += (long)alone * stride;
        v += (uint32_t)alone * step;
    }
    if (!share) {
        uint32_t wa[2] = {a->w[0], a->w[1]};
        uint32_t wb[2] = {b->w[0] << 4, b->w[1] << 4};
        uint8_t tab_a[8], tab_b[8];
        memcpy(tab_a, wa, 8);
        memcpy(tab_b, wb, 8);
        tmap mo;
        map_column_call(k, o, &mo);
        if (a_tall)
            draw_rows2(p, stride, both, v, &m, tab_a, mo.v, &mo, tab_b);
        else
            draw_rows2(p, stride, both, mo.v, &mo, tab_a, v, &m, tab_b);
    } else if (m.runs) {
        draw_rows(p, stride, both, v, &m, tab, 0);
    } else { /* the common case: a short wall seen whole */
        rows_whole(p, stride, both, v, step, tab, 1);
    }
}

/* Whether the n columns at c may be drawn as one: the same rows, and the
 * first one's texel mapping good for all (as can_share). */
static bool group_ok(const walls_ctx *k, const wcol *c, int n)
{
    const int top = c[0].top;
    if (2 * top >= k->height)
        return false;
    float lo = c[0].perp, hi = c[0].perp;
    for (int i = 1; i < n; i++) {
        if (c[i].top != top)
            return false;
        lo = c[i].perp < lo ? c[i].perp : lo;
        hi = c[i].perp > hi ? c[i].perp : hi;
    }
    const float d = hi - lo;
    return d * k->half_h <= SHARE_SHIFT * lo * hi ||
           d * (k->half_h + 1.0f) <= SHARE_SHIFT * lo;
}

#if WALLS_QUAD
/* The four columns at x, all over the same rows (group_ok), two bytes a
 * row. */
static void draw_quad(const walls_ctx *k, int x, const wcol *c)
{
    /* entry i: pattern row i of pair 0 in its low byte, of pair 1 in its
     * high byte; built four entries at a time by interleaving the pairs'
     * bytes (the even rows, then the odd ones) */
    uint32_t tab32[4];
    for (int h = 0; h < 2; h++) {
        const uint32_t p0 = c[0].w[h] | c[1].w[h] << 4;
        const uint32_t p1 = c[2].w[h] | c[3].w[h] << 4;
        const uint32_t even = (p0 & 0x00FF00FFu) | (p1 & 0x00FF00FFu) << 8;
        const uint32_t odd = (p0 >> 8 & 0x00FF00FFu) | (p1 & 0xFF00FF00u);
        tab32[2 * h] = (even & 0xFFFFu) | odd << 16;
        tab32[2 * h + 1] = even >> 16 | (odd & 0xFFFF0000u);
    }
    uint16_t tab[8];
    memcpy(tab, tab32, 16);
    tmap m;
    map_column(k, &c[0], &m);
    const int stride = k->stride;
    const uint32_t step = m.step;
    uint8_t *p = k->pixels + (long)c[0].top * stride + (x >> 1);
    uint32_t v = m.v;
    int n = k->height - 2 * c[0].top;
    if (!m.runs) {
        rows_whole(p, stride, n, v, step, tab, 2);
        return;
    }
    while (n > 0) {
        int r = rows_left(v, step);
        if (r > n)
            r = n;
        const uint16_t pair = tab[v >> 29];
        v += (uint32_t)r * step;
        n -= r;
        for (; r > 0; r--, p += stride)
            memcpy(p, &pair, 2);
    }
}
#endif

void ray_phase_walls(const ray_state *st, const ray_view *v)
{
    const int w = v->fb->width;
    walls_ctx k;
    k.st = st;
    k.cols = &v->cols;
    k.pixels = v->fb->pixels;
    k.stride = v->fb->stride;
    k.height = v->fb->height;
    k.half_h = v->half_h;
    k.rate_k = 8.0f / v->half_h;
    k.key = ~0u;
    wcol c[4];
    int x = 0;
    for (; x + 3 < w; x += 4) {
        load_columns(&k, x, 4, c);
        const wcol *shared = group_ok(&k, c, 4) ? &c[0] : NULL;
#if WALLS_QUAD
        if (shared) {
            draw_quad(&k, x, c);
            continue;
        }
#endif
        draw_pair(&k, x, &c[0], &c[1], shared);
        draw_pair(&k, x + 2, &c[2], &c[3], shared);
    }
    for (; x < w; x += 2) {
        if (x + 1 == w) { /* the last column of an odd width */
            load_columns(&k, x, 1, c);
            draw_single(&k, x, &c[0]);
            break;
        }
        load_columns(&k, x, 2, c);
        draw_pair(&k, x, &c[0], &c[1], NULL);
    }
}
