/* Render phase 4: billboard sprites, far to near, scaled with distance at
 * the image's aspect, clipped per column against the wall distances. Drawn
 * a pair of screen columns (one framebuffer byte) at a time, as vertical
 * runs of equal texels found from per-column opacity and edge bit masks. */
#include "internal.h"

typedef struct visible {
    float dist2;
    int id;
} visible;

/* Sprites nearer than this (in cells, along the view) are not drawn. */
#define NEAR_PLANE 0.05f

/* Texel rows drawn in one pass: one bit each in a uint32_t mask. */
#define BAND 32

/* Images of at most BAND rows and CACHE_COLS columns get their column masks
 * built once a frame, shared by every sprite showing them (a crowd usually
 * repeats a few images); the pool holds CACHE_COLS columns of at most
 * CACHE_IMAGES images and starts over when full. */
#define CACHE_COLS 128
#define CACHE_IMAGES 8

/* One texel column over the band of texel rows t0 .. t0 + 31: bit k of
 * `opaque` is set when row t0 + k is not transparent, bit k of `edge` when
 * it differs from the row above it, so that a run of equal texels can only
 * start on an edge. */
typedef struct colmask {
    uint32_t opaque, edge;
} colmask;

typedef struct mask_cache {
    const uint8_t *key[CACHE_IMAGES]; /* the image's pixels, w and h */
    int key_w[CACHE_IMAGES], key_h[CACHE_IMAGES];
    int first[CACHE_IMAGES]; /* its column 0 in cols */
    int images, used;
    colmask cols[CACHE_COLS];
} mask_cache;

/* Index of the lowest set bit; m != 0. */
static inline int low_bit(uint32_t m)
{
#if defined(__GNUC__)
    return __builtin_ctz(m);
#else
    int n = 0;
    for (; !(m & 1u); m >>= 1)
        n++;
    return n;
#endif
}

/* f clamped to [0, n] as an int; NaN gives 0. */
static int clamp_px(float f, int n)
{
    if (!(f > 0.0f))
        return 0;
    return f < (float)n ? (int)f : n;
}

/* One sprite as it falls on the screen. */
typedef struct placed {
    const ray_image *img;
    int transparent;
    float depth, left, top, size_w, size_h;
    float u_per_px;       /* texel columns per screen column */
    float rows_per_texel; /* screen rows per texel row */
    int x0, x1, y0, y1;   /* the pixels it covers, clipped */
    int t_first, t_last;  /* texel rows shown at rows y0 and y1 - 1 */
} placed;

static bool place(const ray_view *v, const ray_sprite_slot *sp,
                  const ray_image *img, int transparent, placed *p)
{
    const ray_fb *fb = v->fb;
    float rx = sp->x - v->pos_x, ry = sp->y - v->pos_y;
    float inv_det = 1.0f / (v->plane_x * v->dir_y - v->dir_x * v->plane_y);
    float tx = inv_det * (v->dir_y * rx - v->dir_x * ry);
    p->depth = inv_det * (-v->plane_y * rx + v->plane_x * ry);
    if (!(p->depth > NEAR_PLANE))
        return false;
    p->img = img;
    p->transparent = transparent;
    p->size_h = 2.0f * v->half_h / p->depth;
    p->size_w = p->size_h * (float)img->w / (float)img->h;
    float centre_x = 0.5f * (float)fb->width * (1.0f + tx / p->depth);
    p->left = centre_x - 0.5f * p->size_w;
    p->top = v->half_h - 0.5f * p->size_h;
    /* pixel x is covered when its centre lies in [left, left + size_w) */
    p->x0 = clamp_px(ceilf(p->left - 0.5f), fb->width);
    p->x1 = clamp_px(ceilf(p->left + p->size_w - 0.5f), fb->width);
    p->y0 = clamp_px(ceilf(p->top - 0.5f), fb->height);
    p->y1 = clamp_px(ceilf(p->top + p->size_h - 0.5f), fb->height);
    return p->x0 < p->x1 && p->y0 < p->y1;
}

/* Texel row shown by screen row y. */
static int texel_v(const placed *p, int y)
{
    int t = (int)(((float)y + 0.5f - p->top) / p->rows_per_texel);
    return t < 0 ? 0 : t < p->img->h ? t : p->img->h - 1;
}

/* First screen row showing texel row t (t_first .. t_last + 1): the first
 * row whose centre reaches top + t * rows_per_texel, within [y0, y1]. */
static int row_start(const placed *p, int t)
{
    if (t <= p->t_first)
        return p->y0;
    if (t > p->t_last)
        return p->y1;
    float f = p->top + (float)t * p->rows_per_texel - 0.5f;
    if (!(f > (float)p->y0))
        return p->y0;
    if (!(f < (float)p->y1))
        return p->y1;
    int y = (int)f; /* f > 0: truncation is floor, and ceil is one more */
    return y + ((float)y < f);
}

/* The masks of texel column u over the texel rows t0 + k, k the bits of
 * `rows` (other rows stay clear); an edge compares with the previous row
 * taken. */
static colmask column_masks(const placed *p, int u, int t0, uint32_t rows)
{
    colmask m = {0, 0};
    const int w = p->img->w;
    int prev = -1;
    long i = (long)t0 * w + u;
    for (uint32_t bit = 1; rows; bit <<= 1, i += w) {
        if (!(rows & bit))
            continue;
        rows &= ~bit;
        int c = image_px_at(p->img->pixels, i);
        if (c != p->transparent)
            m.opaque |= bit;
        if (c != prev)
            m.edge |= bit;
        prev = c;
    }
    return m;
}

/* The column masks of a small image (see CACHE_COLS), built on its first
 * sprite of the frame. */
static const colmask *cached_masks(mask_cache *c, const placed *p)
{
    const ray_image *img = p->img;
    for (int i = 0; i < c->images; i++)
        if (c->key[i] == img->pixels && c->key_w[i] == img->w &&
            c->key_h[i] == img->h)
            return c->cols + c->first[i];
    if (c->images == CACHE_IMAGES || c->used + img->w > CACHE_COLS)
        c->images = c->used = 0;
    int i = c->images++;
    c->key[i] = img->pixels;
    c->key_w[i] = img->w;
    c->key_h[i] = img->h;
    c->first[i] = c->used;
    colmask *m = c->cols + c->used;
    c->used += img->w;
    uint32_t rows = 0xFFFFFFFFu >> (BAND - img->h);
    for (int u = 0; u < img->w; u++)
        m[u] = column_masks(p, u, 0, rows);
    return m;
}

/* One band of texel rows t0 .. t0 + 31 of a sprite being drawn. */
typedef struct band {
    const placed *p;
    const colmask *cached; /* all columns of a one-band image, or NULL */
    int t0;
    uint32_t rows; /* texel rows t0 + k covering at least one screen row */
    long off[BAND + 1]; /* byte offset of the first screen row of t0 + k */
    int memo_u;    /* the last column worked out when not cached */
    colmask memo;
} band;

static RAY_NOINLINE colmask column(band *b, int u)
{
    if (u != b->memo_u) {
        b->memo_u = u;
        b->memo = column_masks(b->p, u, b->t0, b->rows);
    }
    return b->memo;
}

/* Every column pair of the sprite over one band: the texel rows where either
 * column is opaque, split where either column's texel changes, each run a
 * fill of one colour byte (both columns opaque) or of one nibble. */
static void draw_band(const ray_view *v, band *b)
{
    const placed *p = b->p;
    const float *dist = v->cols.dist;
    const uint8_t *pix = p->img->pixels;
    const int w = p->img->w, last_u = w - 1, x0 = p->x0, x1 = p->x1;
    const long stride = v->fb->stride, row0 = (long)b->t0 * w;
    const float depth = p->depth, left = p->left, u_per_px = p->u_per_px;
    const colmask *cached = b->cached;
    const uint32_t rows = b->rows;
    const long *off = b->off;
    for (int x = x0 & ~1; x < x1; x += 2) {
        colmask ma = {0, 0}, mb = {0, 0};
        int ua = -1, ub = -1;
        if (x >= x0 && depth < dist[x]) {
            ua = (int)(((float)x + 0.5f - left) * u_per_px);
            ua = ua < 0 ? 0 : ua < w ? ua : last_u;
            ma = cached ? cached[ua] : column(b, ua);
        }
        if (x + 1 < x1 && depth < dist[x + 1]) {
            ub = (int)(((float)x + 1.5f - left) * u_per_px);
            ub = ub < 0 ? 0 : ub < w ? ub : last_u;
            mb = ub == ua ? ma : cached ? cached[ub] : column(b, ub);
        }
        uint32_t opaque = (ma.opaque | mb.opaque) & rows;
        if (!opaque)
            continue; /* transparent, or hidden by nearer walls */
        /* a run starts on an edge or after a row with nothing to draw, and
         * ends before the next start or the next such row */
        uint32_t starts = opaque & (ma.edge | mb.edge | ~(opaque << 1));
        uint32_t stops = starts | ~opaque;
        uint8_t *q = v->fb->pixels + (x >> 1);
        do {
            int t = low_bit(starts);
            starts &= starts - 1;
            uint32_t after = stops & ~((2u << t) - 1);
            long o = off[t], end = off[after ? low_bit(after) : BAND];
            uint32_t bit = 1u << t;
            long i = row0 + (long)t * w;
            if (ma.opaque & bit) {
                int ca = image_px_at(pix, i + ua);
                if (mb.opaque & bit) {
                    int cb = ub == ua ? ca : image_px_at(pix, i + ub);
                    uint8_t byte = (uint8_t)(ca | cb << 4);
                    do {
                        q[o] = byte;
                        o += stride;
                    } while (o < end);
                } else {
                    do {
                        q[o] = (uint8_t)((q[o] & 0xF0) | ca);
                        o += stride;
                    } while (o < end);
                }
            } else {
                int cb = image_px_at(pix, i + ub) << 4;
                do {
                    q[o] = (uint8_t)((q[o] & 0x0F) | cb);
                    o += stride;
                } while (o < end);
            }
        } while (starts);
    }
}

static void draw(const ray_view *v, placed *p, mask_cache *cache)
{
    const ray_image *img = p->img;
    /* Screen row y shows texel row floor((y + 0.5 - top) * h / size_h) and
     * column x texel column floor((x + 0.5 - left) * w / size_w). */
    p->rows_per_texel = p->size_h / (float)img->h;
    p->u_per_px = (float)img->w / p->size_w;
    p->t_first = texel_v(p, p->y0);
    p->t_last = texel_v(p, p->y1 - 1);
    band b;
    b.p = p;
    b.cached = img->h <= BAND && img->w <= CACHE_COLS ? cached_masks(cache, p)
                                                       : NULL;
    for (b.t0 = p->t_first & ~(BAND - 1); b.t0 <= p->t_last; b.t0 += BAND) {
        int rows = img->h - b.t0 < BAND ? img->h - b.t0 : BAND;
        const long stride = v->fb->stride;
        b.rows = 0;
        int prev = row_start(p, b.t0);
        b.off[0] = prev * stride;
        for (int k = 1; k <= rows; k++) {
            int y = row_start(p, b.t0 + k);
            b.off[k] = y * stride;
            if (y > prev)
                b.rows |= 1u << (k - 1);
            prev = y;
        }
        b.memo_u = -1;
        if (b.rows)
            draw_band(v, &b);
    }
}

void ray_phase_sprites(const ray_state *st, const ray_view *v,
                       const ray_sprite_src *src)
{
    if (!src->get)
        return;
    visible list[RAY_MAX_SPRITES];
    int n = 0;
    for (int id = 0; id < RAY_MAX_SPRITES; id++) {
        const ray_sprite_slot *sp = &st->sprites[id];
        if (!sp->active)
            continue;
        float dx = sp->x - v->pos_x, dy = sp->y - v->pos_y;
        /* insertion sort, farthest first; equal distances keep id order */
        visible e = {dx * dx + dy * dy, id};
        int i = n++;
        while (i > 0 && list[i - 1].dist2 < e.dist2) {
            list[i] = list[i - 1];
            i--;
        }
        list[i] = e;
    }
    mask_cache cache;
    cache.images = cache.used = 0;
    for (int i = 0; i < n; i++) {
        const ray_sprite_slot *sp = &st->sprites[list[i].id];
        ray_image img;
        if (!src->get(src->ctx, sp->buffer, &img) || img.w < 1 || img.h < 1 ||
            !img.pixels)
            continue; /* the buffer was closed since RAY SPRITE */
        placed p;
        if (place(v, sp, &img, src->transparent, &p))
            draw(v, &p, &cache);
    }
}
