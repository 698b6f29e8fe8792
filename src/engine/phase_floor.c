/* Render phase 2: patterned floor and ceiling, only where no wall covers
 * them. A floor row and its mirrored ceiling row see the same world points,
 * so one texel walk serves both; spans come from the wall heights, and a
 * span is either filled run by run (wide texels) or walked pixel by pixel,
 * in both cases a 32-bit word (eight pixels) of each row at a time. */
#include "internal.h"

#include <stdint.h>
#include <string.h>

/* The loop copies below must be inlined for their constants: gcc -Os
 * would call them. */
#if defined(__GNUC__)
#define FLOOR_INLINE __attribute__((always_inline)) inline
#else
#define FLOOR_INLINE inline
#endif

/* The fills below are a few bytes long: a memset call would cost more. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-tree-loop-distribute-patterns")
#endif

/* Texel coordinates as 3.29 fixed point: the top three bits are the texel
 * index modulo 8 (the pattern repeats every 8 texels), so wrap-around in
 * unsigned arithmetic is exactly the tiling. */
#define FRAC_BITS 29
/* Spans whose texels change at least this often per pixel are walked pixel
 * by pixel; slower ones are filled run by run. Measured on the bench scenes
 * (x86 and M33): 0.35 beats 0.25 and 0.5. */
#define DENSE_RATE 0.35f

/* FLOOR_PAIR: 64-bit registers (the x86-64 host). There the floor and
 * ceiling words of a wide-texel span are merged as one 64-bit pair (half
 * the operations) and texels convert to fixed point through a 64-bit
 * integer. The M33 keeps two 32-bit words read from two tables (a scaled
 * load each; a pair costs it more registers than it saves) and converts in
 * 32-bit steps (a 64-bit conversion is a library call there). Only the
 * instructions differ: the pixels are the same, which target-bench checks
 * frame by frame. */
#if RAY_WIDE_HOST
#define FLOOR_PAIR 1
#define BOTH(m) ((uint64_t)(m) << 32 | (m))
/* high_nibbles[k] in both halves of a pair */
static const uint64_t both_high[8] = {
    BOTH(0xFFFFFFFFu), BOTH(0xFFFFFFF0u), BOTH(0xFFFFFF00u), BOTH(0xFFFFF000u),
    BOTH(0xFFFF0000u), BOTH(0xFFF00000u), BOTH(0xFF000000u), BOTH(0xF0000000u),
};
#undef BOTH
#else
#define FLOOR_PAIR 0
#endif

/* Per-frame colour tables, in the RAY_FRAME_SCRATCH block. */
typedef struct floor_tables {
    /* texel t = v << 4 | u: eight pixels of the floor (in the low half of
     * a pair), eight of the ceiling (in the high half) */
#if FLOOR_PAIR
    uint64_t fc[128];
#else
    uint32_t ff[128], cf[128];
#endif
    /* texel t = v << 3 | u in pixel k (0..3) of a group of four: the floor
     * nibble at bit 4k, the ceiling nibble at bit 16 + 4k */
    uint32_t quad[4][64];
} floor_tables;

_Static_assert(sizeof(floor_tables) <= RAY_FRAME_SCRATCH,
               "floor tables fit the frame scratch");

typedef struct span_ctx {
    const ray_view *v;
    const floor_tables *tab;
    bool uniform; /* every texel the same colours: no texel walk needed */
    float inv_w;
} span_ctx;

/* high_nibbles[k]: the nibbles of pixels k..7 of an eight-pixel word */
static const uint32_t high_nibbles[9] = {
    0xFFFFFFFFu, 0xFFFFFFF0u, 0xFFFFFF00u, 0xFFFFF000u, 0xFFFF0000u,
    0xFFF00000u, 0xFF000000u, 0xF0000000u, 0x00000000u,
};

/* texels -> 3.29 fixed point modulo 8 texels: the low 32 bits of
 * trunc(texels * 2^29), 0 beyond +-9e18 (never undefined). A 64-bit host
 * converts to 64 bits in one instruction; on the M33 that is a library
 * call, so there it is done in 32-bit integer steps with the same result:
 * past 2^31 a float is an integer m * 2^k (k >= 8), whose low bits are m
 * shifted. Not forced inline: on the M33 that would cost 576 bytes of
 * code for 0.7 % of the hall frame. */
static uint32_t to_fix(float texels)
{
    const float f = texels * (float)(1u << FRAC_BITS);
    if (!(f > -9.0e18f && f < 9.0e18f))
        return 0;
#if FLOOR_PAIR
    return (uint32_t)(uint64_t)(int64_t)f;
#else
    if (f > -2147483648.0f && f < 2147483648.0f)
        return (uint32_t)(int32_t)f;
    uint32_t bits;
    memcpy(&bits, &f, sizeof bits);
    const unsigned k = ((bits >> 23) & 0xFFu) - 150u; /* 8..39 */
    const uint32_t low = k < 32u ? ((bits & 0x7FFFFFu) | 0x800000u) << k : 0u;
    return bits >> 31 ? 0u - low : low;
#endif
}

static bool build_tables(const ray_state *st, floor_tables *tab)
{
    bool uniform = true;
    uint32_t first = 0;
    for (int t = 0; t < 64; t++) {
        int u = t & 7, v = t >> 3;
        uint32_t f = pattern_bit(st->floor_pat, u, v) ? st->floor_fg
                                                      : st->floor_bg;
        uint32_t c = pattern_bit(st->ceil_pat, u, v) ? st->ceil_fg : st->ceil_bg;
        if (t == 0)
            first = f | c << 4;
        uniform &= (f | c << 4) == first;
#if FLOOR_PAIR
        tab->fc[v << 4 | u] = (uint64_t)(c * 0x11111111u) << 32 |
                              f * 0x11111111u;
#else
        tab->ff[v << 4 | u] = f * 0x11111111u;
        tab->cf[v << 4 | u] = c * 0x11111111u;
#endif
        for (int k = 0; k < 4; k++)
            tab->quad[k][t] = f << (4 * k) | c << (16 + 4 * k);
    }
    return uniform;
}

/* Pixels [from, to) (0..8) of the words wf, wc into the floor and ceiling
 * bytes at p and p + dc; the other pixels keep what is there (a wall drawn
 * later, another span, or a row's spare nibble). */
static void put_partial(uint8_t *p, ptrdiff_t dc, uint32_t wf, uint32_t wc,
                        int from, int to)
{
    if (from < 0)
        from = 0;
    if (to > 8)
        to = 8;
    uint32_t mine = high_nibbles[from] & ~high_nibbles[to];
    for (int i = from >> 1; i < (to + 1) >> 1; i++) {
        uint8_t m = (uint8_t)(mine >> (8 * i));
        p[i] = (uint8_t)((p[i] & ~m) | ((wf >> (8 * i)) & m));
        p[i + dc] = (uint8_t)((p[i + dc] & ~m) | ((wc >> (8 * i)) & m));
    }
}

/* Texels changing at least DENSE_RATE times a pixel (narrower than about
 * three pixels): one lookup per pixel, eight pixels
 * (one word of the floor row, one of the ceiling row) at a time. Both
 * texel coordinates share one register, u in the high half and v in the
 * low half (3.13 fixed point each); a carry out of v moves u by 1/8192
 * texel, far below a pixel. */
RAY_NOINLINE static void walk_dense(const span_ctx *s, uint8_t *f, uint8_t *c,
                                    int x0, int x1, float tu, float tv,
                                    float su, float sv)
{
    const uint32_t d = (to_fix(su) & 0xFFFF0000u) +
                       (uint32_t)(int32_t)(int16_t)(to_fix(sv) >> 16);
    int base = x0 & ~7;
    /* start at the word's first pixel; pixels before x0 are not stored */
    uint32_t uv = ((to_fix(tu) & 0xFFFF0000u) | to_fix(tv) >> 16) -
                  (uint32_t)(x0 - base) * d;
#if FLOOR_PAIR
    /* x86-64 addresses base + scaled index + offset in one operand */
    const uint32_t(*q)[64] = s->tab->quad;
#define Q(k, i) q[k][i]
#else
    /* one base register each: the M33 loads with a scaled index, no add */
    const uint32_t *q0 = s->tab->quad[0], *q1 = s->tab->quad[1],
                   *q2 = s->tab->quad[2], *q3 = s->tab->quad[3];
#define Q(k, i) q##k[i]
#endif
    const ptrdiff_t dc = c - f;
    uint8_t *p = f + (base >> 1);
#define TEXEL(uv) (((uv) >> 29) | (((uv) >> 10) & 0x38))
#define FOUR(w)                                                                \
    do {                                                                       \
        w = Q(0, TEXEL(uv));                                                   \
        uv += d;                                                               \
        w |= Q(1, TEXEL(uv));                                                  \
        uv += d;                                                               \
        w |= Q(2, TEXEL(uv));                                                  \
        uv += d;                                                               \
        w |= Q(3, TEXEL(uv));                                                  \
        uv += d;                                                               \
    } while (0)
/* eight pixels from uv on into wf, wc */
#define EIGHT(wf, wc)                                                          \
    do {                                                                       \
        uint32_t a, b;                                                         \
        FOUR(a);                                                               \
        FOUR(b);                                                               \
        wf = (a & 0xFFFFu) | b << 16;                                          \
        wc = a >> 16 | (b & 0xFFFF0000u);                                      \
    } while (0)
#if FLOOR_PAIR
    if (base < x0 || base + 8 > x1) { /* a first word only partly ours */
        uint32_t wf, wc;
        EIGHT(wf, wc);
        put_partial(p, dc, wf, wc, x0 - base, x1 - base);
        base += 8;
        p += 4;
    }
    const int wend = x1 & ~7;
    for (; base < wend; base += 8, p += 4) {
        uint32_t wf, wc;
        EIGHT(wf, wc);
        memcpy(p, &wf, 4);
        memcpy(p + dc, &wc, 4);
    }
    if (base < x1) { /* a last word only partly ours */
        uint32_t wf, wc;
        EIGHT(wf, wc);
        put_partial(p, dc, wf, wc, 0, x1 - base);
    }
#else
    /* The M33 builds the partial first and last words in the word loop:
     * their own copies of EIGHT cost it 368 bytes of code to save 4.7K
     * instructions of a hall frame. */
    for (;;) {
        uint32_t wf, wc;
        EIGHT(wf, wc);
        if (base < x0 || base + 8 > x1) {
            put_partial(p, dc, wf, wc, x0 - base, x1 - base);
        } else {
            memcpy(p, &wf, 4);
            memcpy(p + dc, &wc, 4);
        }
        base += 8;
        if (base >= x1)
            break;
        p += 4;
    }
#endif
#undef EIGHT
#undef Q
#undef FOUR
#undef TEXEL
}

/* The walk along a span of wide texels: crossings of each texel axis in
 * 16.16 pixels, biased so that >> 16 is the first pixel of the new texel,
 * and the texel index t = v << 4 | u (a spare bit above each field, so a
 * step is one add and a mask). */
typedef struct run_walk {
    uint32_t nu, nv;             /* next crossing of u, of v */
    uint32_t period_u, period_v; /* pixels between crossings */
    unsigned t;
} run_walk;

/* The whole words [base, wend) of a span, with the texel steps du, dv as
 * constants on 64-bit hosts (the caller picks one of four copies by the
 * signs of the steps). The M33 has one copy, called with the steps as
 * arguments: the other three cost it 212 bytes of code for 21.5K
 * instructions a hall frame (its spills), the better trade among those
 * measured (one copy inlined with the steps in registers, two copies, the
 * partial words in the same loop, mirrored texel indexes were all worse).
 * One pass over the crossings in order of position: a crossing inside the word being built
 * replaces its nibbles from that pixel on (a tie of u and v is two changes
 * at one pixel, ending in the same colours). A word without crossings
 * costs one failed comparison more than its store: on the bench most words
 * have one, so looking ahead for runs of plain words cost more than it
 * saved. */
#if FLOOR_PAIR
FLOOR_INLINE
#else
RAY_NOINLINE
#endif
static void runs_words(run_walk *r, const floor_tables *tab, uint8_t *p,
                       ptrdiff_t dc, int base, int wend, const unsigned du,
                       const unsigned dv)
{
    uint32_t nu = r->nu, nv = r->nv;
    const uint32_t period_u = r->period_u, period_v = r->period_v;
    size_t t = r->t; /* pointer-sized: no widening for the table index */
    const uint32_t lim_end = (uint32_t)wend << 16;
    uint32_t lim = (uint32_t)(base + 8) << 16; /* the word's end */
#if FLOOR_PAIR
    const uint64_t *fc = tab->fc;
    uint64_t w = fc[t];
#define LOAD_WORDS() (w = fc[t])
#define MERGE_WORDS(k) (w ^= (w ^ fc[t]) & both_high[k])
#define STORE_WORDS()                                                          \
    do {                                                                       \
        const uint32_t wf = (uint32_t)w, wc = (uint32_t)(w >> 32);             \
        memcpy(p, &wf, 4);                                                     \
        memcpy(p + dc, &wc, 4);                                                \
    } while (0)
#else
    const uint32_t *ff = tab->ff, *cf = tab->cf;
    uint32_t wf = ff[t], wc = cf[t];
#define LOAD_WORDS() (wf = ff[t], wc = cf[t])
#define MERGE_WORDS(k)                                                         \
    do {                                                                       \
        const uint32_t m = high_nibbles[k];                                    \
        wf ^= (wf ^ ff[t]) & m;                                                \
        wc ^= (wc ^ cf[t]) & m;                                                \
    } while (0)
#define STORE_WORDS()                                                          \
    do {                                                                       \
        memcpy(p + dc, &wc, 4);                                                \
        memcpy(p, &wf, 4);                                                     \
    } while (0)
#endif
    for (;;) {
        uint32_t k; /* pixel of the crossing in the word */
        if (nu <= nv) {
            if (nu >= lim)
                goto word_done;
            k = (nu >> 16) & 7;
            nu += period_u;
            t = (t + du) & 0x77u;
        } else {
            if (nv >= lim)
                goto word_done;
            k = (nv >> 16) & 7;
            nv += period_v;
            t = (t + dv) & 0x77u;
        }
        MERGE_WORDS(k);
        continue;
    word_done:
        STORE_WORDS();
        p += 4;
        lim += 8u << 16;
        if (lim > lim_end)
            break;
        LOAD_WORDS();
    }
#undef LOAD_WORDS
#undef MERGE_WORDS
#undef STORE_WORDS
    r->nu = nu;
    r->nv = nv;
    r->t = (unsigned)t;
}

/* Wider texels: the span is built eight pixels (one
 * 32-bit word of the floor row, one of the ceiling row) at a time, with the
 * crossings of a run_walk. */
RAY_NOINLINE static void walk_runs(const span_ctx *s, uint8_t *f, uint8_t *c,
                                   int x0, int x1, float tu, float tv,
                                   float su, float sv)
{
    const float limit = (float)(x1 - x0 + 1);
    float fu = tu - floorf(tu), fv = tv - floorf(tv);
    float first_u = su > 0.0f ? (1.0f - fu) / su : su < 0.0f ? fu / -su : limit;
    float first_v = sv > 0.0f ? (1.0f - fv) / sv : sv < 0.0f ? fv / -sv : limit;
    float pu = su != 0.0f ? 1.0f / fabsf(su) : limit;
    float pv = sv != 0.0f ? 1.0f / fabsf(sv) : limit;
    run_walk r;
    /* rounded up, so a crossing inside pixel 0 still starts at pixel 1;
     * going down, the texel changes just after the exact crossing */
    r.nu = ((uint32_t)x0 << 16) + 0xFFFFu + (su < 0.0f) +
           (uint32_t)ceilf((first_u < limit ? first_u : limit) * 65536.0f);
    r.nv = ((uint32_t)x0 << 16) + 0xFFFFu + (sv < 0.0f) +
           (uint32_t)ceilf((first_v < limit ? first_v : limit) * 65536.0f);
    r.period_u = (uint32_t)((pu < limit ? pu : limit) * 65536.0f);
    r.period_v = (uint32_t)((pv < limit ? pv : limit) * 65536.0f);
    r.t = (to_fix(tv) >> FRAC_BITS) << 4 | to_fix(tu) >> FRAC_BITS;
    const unsigned du = su < 0.0f ? 0x07u : 0x01u, dv = sv < 0.0f ? 0x70u : 0x10u;
    const floor_tables *tab = s->tab;
#if FLOOR_PAIR
#define FLOOR_WORD(t) ((uint32_t)tab->fc[t])
#define CEIL_WORD(t) ((uint32_t)(tab->fc[t] >> 32))
#else
#define FLOOR_WORD(t) (tab->ff[t])
#define CEIL_WORD(t) (tab->cf[t])
#endif
    const ptrdiff_t dc = c - f;

/* The texel changes before 16.16 position `lim`, merged into wf, wc. */
#define ADVANCE_TO(lim)                                                        \
    while (r.nu < (lim) || r.nv < (lim)) {                                     \
        uint32_t at;                                                           \
        if (r.nu <= r.nv) {                                                    \
            at = r.nu;                                                         \
            r.nu += r.period_u;                                                \
            r.t = (r.t + du) & 0x77u;                                          \
        } else {                                                               \
            at = r.nv;                                                         \
            r.nv += r.period_v;                                                \
            r.t = (r.t + dv) & 0x77u;                                          \
        }                                                                      \
        const uint32_t m = high_nibbles[(at >> 16) & 7];                       \
        wf ^= (wf ^ FLOOR_WORD(r.t)) & m;                                      \
        wc ^= (wc ^ CEIL_WORD(r.t)) & m;                                       \
    }

    int base = x0 & ~7;
    uint8_t *p = f + (base >> 1);
    if (base < x0 || base + 8 > x1) { /* a first word only partly ours */
        const int end = base + 8 < x1 ? base + 8 : x1;
        uint32_t wf = FLOOR_WORD(r.t), wc = CEIL_WORD(r.t);
        ADVANCE_TO((uint32_t)end << 16);
        put_partial(p, dc, wf, wc, x0 - base, x1 - base);
        base += 8;
        p += 4;
    }
    const int wend = x1 & ~7;
    if (base < wend) {
#if FLOOR_PAIR
        if (du == 1u && dv == 0x10u)
            runs_words(&r, tab, p, dc, base, wend, 0x01u, 0x10u);
        else if (du == 1u)
            runs_words(&r, tab, p, dc, base, wend, 0x01u, 0x70u);
        else if (dv == 0x10u)
            runs_words(&r, tab, p, dc, base, wend, 0x07u, 0x10u);
        else
            runs_words(&r, tab, p, dc, base, wend, 0x07u, 0x70u);
#else
        runs_words(&r, tab, p, dc, base, wend, du, dv);
#endif
        p += (wend - base) >> 1;
        base = wend;
    }
    if (base < x1) { /* a last word only partly ours */
        uint32_t wf = FLOOR_WORD(r.t), wc = CEIL_WORD(r.t);
        ADVANCE_TO((uint32_t)x1 << 16);
        put_partial(p, dc, wf, wc, 0, x1 - base);
    }
#undef ADVANCE_TO
#undef FLOOR_WORD
#undef CEIL_WORD
}

/* Floor row y, columns [x0, x1), and its mirrored ceiling row. */
static void span(const span_ctx *s, int y, int x0, int x1)
{
    const ray_view *v = s->v;
    const ray_fb *fb = v->fb;
    /* the floor seen at row offset p from the horizon is half_h / p away:
     * where a wall of that distance has its foot */
    float d = v->half_h / ((float)y + 0.5f - v->half_h);
    float cam = (float)(2 * x0 + 1 - fb->width) * s->inv_w;
    float tu = 16.0f * (v->pos_x + d * (v->dir_x + v->plane_x * cam));
    float tv = 16.0f * (v->pos_y + d * (v->dir_y + v->plane_y * cam));
    float su = 32.0f * d * v->plane_x * s->inv_w;
    float sv = 32.0f * d * v->plane_y * s->inv_w;
    uint8_t *fr = fb->pixels + (long)y * fb->stride;
    uint8_t *cr = fb->pixels + (long)(fb->height - 1 - y) * fb->stride;
    if (s->uniform) /* solid floor and ceiling: one long run */
        walk_runs(s, fr, cr, x0, x1, 0.0f, 0.0f, 0.0f, 0.0f);
    else if (fabsf(su) + fabsf(sv) >= DENSE_RATE)
        walk_dense(s, fr, cr, x0, x1, tu, tv, su, sv);
    else
        walk_runs(s, fr, cr, x0, x1, tu, tv, su, sv);
}

/* Floor rows [H - hi, H - lo) over columns [x0, x1). */
static void band(const span_ctx *s, int x0, int x1, int lo, int hi)
{
    const int h = s->v->fb->height;
    for (int y = h - hi; y < h - lo; y++)
        span(s, y, x0, x1);
}

void ray_phase_floor(const ray_state *st, const ray_view *v)
{
    span_ctx s;
    s.v = v;
    s.inv_w = 1.0f / (float)v->fb->width;
    floor_tables *tab = v->cols.scratch;
    s.uniform = build_tables(st, tab);
    s.tab = tab;
    /* The visible floor is a histogram: column x shows its bottom top[x]
     * rows (and the ceiling its top top[x] rows). A stack of rising heights
     * cuts it into bands of maximal spans, each row's span drawn once. */
    const int w = v->fb->width;
    const int16_t *top = v->cols.top;
    int16_t *sx = v->cols.stack_x, *sh = v->cols.stack_h;
    int n = 0;
    for (int x = 0; x <= w;) {
        const int hx = x < w ? top[x] : 0;
        int start = x;
        while (n > 0 && sh[n - 1] > hx) {
            n--;
            int below = n > 0 && sh[n - 1] > hx ? sh[n - 1] : hx;
            band(&s, sx[n], x, below, sh[n]);
            start = sx[n];
        }
        if (hx > 0 && (n == 0 || sh[n - 1] < hx)) {
            sx[n] = (int16_t)start;
            sh[n] = (int16_t)hx;
            n++;
        }
        /* the stack now ends at height hx (or is empty at 0): columns of
         * the same height change nothing */
        x++;
        while (x < w && top[x] == hx)
            x++;
    }
}
