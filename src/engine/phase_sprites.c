/* Render phase 4: billboard sprites, far to near, scaled with distance at
 * the image's aspect, clipped per column against the wall distances. A
 * sprite is drawn by texel rows: a texel row is composed once into a line of
 * framebuffer bytes with a keep mask (once for all the rows of the image
 * that repeat it), then blended into every screen row it covers. */
#include "internal.h"

#include <string.h>

typedef struct visible {
    float dist2;
    int id;
} visible;

/* Sprites nearer than this (in cells, along the view) are not drawn. */
#define NEAR_PLANE 0.05f

/* Framebuffer bytes composed at a time; wider sprites take several
 * chunks. */
#define LINE 64
/* Texel columns one chunk may show: its unpacked texel row holds them at
 * 1..TEXELS (and the last once more after them), 0 standing for "nothing to
 * draw" (a pixel hidden by a nearer wall or outside the chunk); an index
 * may overshoot by 1 (see build_chunk()) and still fits a byte. A sprite
 * shrunk so far that a chunk would need more is split into more chunks. */
#define TEXELS 126
/* Texel rows handled at a time: one bit each in a uint32_t. */
#define BAND 32
/* Images of at most BAND rows of at most this many bytes have their equal
 * rows found once a frame, for that many images. */
#define CLASS_BYTES 64
#define CLASS_IMAGES 6
#define NO_ROW 0xFF

/* SPRITES_WIDE: 64-bit hosts (x86-64). There the repeated rows of small
 * images are found once a frame (row_classes_of), so a row content is
 * composed once for all its rows, and lines are blended 8 bytes at a time.
 * The M33 composes every texel row and blends 4 bytes at a time (its
 * registers are 32-bit): the same pixels, and the code those paths cost is
 * worth more there than the time (crowd has the headroom). */
#if RAY_WIDE_HOST
#define SPRITES_WIDE 1
#else
#define SPRITES_WIDE 0
#endif

/* The rows of small images that repeat an earlier row, found once a frame
 * (the images of a crowd are usually few, and symmetric or striped). */
typedef struct row_classes {
    const uint8_t *key;
    int w, h;
    uint8_t next[BAND];    /* the next row with row t's texels, or NO_ROW */
    uint8_t run_end[BAND]; /* the last of the rows from t on equal to t */
} row_classes;

typedef struct class_cache {
    row_classes img[CLASS_IMAGES];
    int used;
} class_cache;

/* One sprite as it falls on the screen. */
typedef struct placed {
    const ray_image *img;
    float depth, left, top, size_w, size_h;
    float u_per_px;            /* texel columns per screen column */
    float rows_per_texel;      /* screen rows per texel row */
    uint64_t edge0, half_rows; /* see edge() */
    int x0, x1, y0, y1;        /* the pixels it covers, clipped */
    int t_first, t_last;       /* texel rows shown at rows y0 and y1 - 1 */
    const row_classes *rows;   /* the image's repeated rows, or NULL */
} placed;

/* What a chunk of a sprite shows along a row: bytes j0 .. j0 + n - 1 of
 * every row, whose pixels show unpacked texels px[2 (j - j0)] (low) and
 * px[2 (j - j0) + 1] (high) of the texel row. */
typedef struct chunk {
    int j0, n;
    int u0, columns; /* texel columns u0 .. u0 + columns - 1 are unpacked */
    uint8_t px[2 * LINE];
} chunk;

/* A composed row: framebuffer byte j = (byte & keep[j]) | set[j], with
 * set = bytes and keep = bytes + LINE. */
typedef struct line {
    _Alignas(8) uint8_t bytes[2 * LINE];
} line;

/* texel colour -> set bits | keep bits << 8 for the low pixel of a byte:
 * the colour and no keep bits, or for the transparent colour no set bits
 * and keep 0x0F; the high pixel's entry is the same shifted by 4 */
typedef uint16_t nibble_table[16];

/* The first pixel whose centre reaches `edge` (pixel i's centre is i + 0.5),
 * clamped to [0, n]; NaN gives 0. Not inlined: its four copies would cost
 * more code than the calls cost time. */
static RAY_NOINLINE int first_px(float edge, int n)
{
    float f = ceilf(edge - 0.5f);
    if (!(f > 0.0f))
        return 0;
    return f < (float)n ? (int)f : n;
}

static bool place(const ray_view *v, const ray_sprite_slot *sp,
                  const ray_image *img, placed *p)
{
    const ray_fb *fb = v->fb;
    float rx = sp->x - v->pos_x, ry = sp->y - v->pos_y;
    float inv_det = 1.0f / (v->plane_x * v->dir_y - v->dir_x * v->plane_y);
    float tx = inv_det * (v->dir_y * rx - v->dir_x * ry);
    p->depth = inv_det * (-v->plane_y * rx + v->plane_x * ry);
    if (!(p->depth > NEAR_PLANE))
        return false;
    p->img = img;
    p->size_h = 2.0f * v->half_h / p->depth;
    p->size_w = p->size_h * (float)img->w / (float)img->h;
    float centre_x = 0.5f * (float)fb->width * (1.0f + tx / p->depth);
    p->left = centre_x - 0.5f * p->size_w;
    p->top = v->half_h - 0.5f * p->size_h;
    /* pixel x is covered when its centre lies in [left, left + size_w) */
    p->x0 = first_px(p->left, fb->width);
    p->x1 = first_px(p->left + p->size_w, fb->width);
    p->y0 = first_px(p->top, fb->height);
    p->y1 = first_px(p->top + p->size_h, fb->height);
    return p->x0 < p->x1 && p->y0 < p->y1;
}

/* Texel row shown by screen row y. */
static int texel_v(const placed *p, int y)
{
    int t = (int)(((float)y + 0.5f - p->top) / p->rows_per_texel);
    return t < 0 ? 0 : t < p->img->h ? t : p->img->h - 1;
}

/* Texel row edges: texel row t begins at the first screen row whose centre
 * reaches top + t * rows_per_texel, that is at
 *   ceil((H - 1) / 2 + (2 t - h) * rows_per_texel / 2),
 * worked out from the horizon in 32.32 fixed point, offset by EDGE_OFFSET
 * rows so that it stays positive: edge0 is the first term and half_rows
 * rows_per_texel / 2. Exact integer steps make the middle edge of an
 * odd-height frame fall exactly on its centre row, as the walls' does. */
#define EDGE_OFFSET (1 << 30)

static uint64_t edge(const placed *p, int t)
{
    return p->edge0 + (uint64_t)((int64_t)(2 * t - p->img->h) *
                                 (int64_t)p->half_rows);
}

/* The screen row of edge position e, within [y0, y1]. */
static int edge_row(uint64_t e, int y0, int y1)
{
    int y = (int)((int64_t)((e + 0xFFFFFFFFu) >> 32) - EDGE_OFFSET);
    return y < y0 ? y0 : y > y1 ? y1 : y;
}

#if SPRITES_WIDE
/* The repeated rows of a small image (see CLASS_BYTES), or NULL. Rows of an
 * odd-width image do not start on a byte and are taken as all different. */
static const row_classes *row_classes_of(class_cache *cc,
                                         const ray_image *img)
{
    const int half = img->w / 2;
    if (img->h > BAND || (img->w & 1) || half > CLASS_BYTES)
        return NULL;
    for (int i = 0; i < cc->used; i++)
        if (cc->img[i].key == img->pixels && cc->img[i].w == img->w &&
            cc->img[i].h == img->h)
            return &cc->img[i];
    if (cc->used == CLASS_IMAGES)
        cc->used = 0; /* full: start over */
    row_classes *rc = &cc->img[cc->used++];
    rc->key = img->pixels;
    rc->w = img->w;
    rc->h = img->h;
    /* the latest row so far of the k-th distinct row content (compared
     * with the C library's memcmp, which the firmware has anyway) */
    uint8_t last[BAND];
    int kinds = 0;
    for (int t = 0; t < img->h; t++) {
        const uint8_t *row = img->pixels + (long)t * half;
        int k = 0;
        while (k < kinds &&
               memcmp(img->pixels + (long)last[k] * half, row, (size_t)half))
            k++;
        rc->next[t] = NO_ROW;
        if (k == kinds)
            kinds++;
        else
            rc->next[last[k]] = (uint8_t)t;
        last[k] = (uint8_t)t;
    }
    for (int t = img->h - 1; t >= 0; t--)
        rc->run_end[t] = t + 1 < img->h && rc->next[t] == t + 1
                             ? rc->run_end[t + 1]
                             : (uint8_t)t;
    return rc;
}
#endif

/* The unpacked-texel indexes of pixels out .. end - 1 (see chunk): 0 where
 * the wall distance (dist, as int32 patterns) is not beyond depth, else
 * (u_fx >> 32) + 1 with u_fx stepped by `step` a pixel. */
static RAY_NOINLINE void index_pixels(uint8_t *out, const uint8_t *end,
                                      const float *dist, int32_t depth,
                                      uint64_t u_fx, uint64_t step)
{
    do {
        int32_t d;
        memcpy(&d, dist++, 4);
        *out = depth < d ? (uint8_t)((uint32_t)(u_fx >> 32) + 1) : 0;
        u_fx += step;
    } while (++out != end);
}

/* The chunk of the sprite starting at pixel xs: as many pixels as fit in
 * LINE bytes and TEXELS texel columns. Returns the pixel after it. */
static RAY_NOINLINE int build_chunk(const ray_view *v, const placed *p,
                                    int xs, chunk *c)
{
    const int last_u = p->img->w - 1;
    /* The texel column of pixel x, xs on, in 32.32 fixed point above the
     * column u_at of pixel xs, stepped along the row: 32 fraction bits keep
     * it within 2^-24 texel of the exact one across a chunk, finer than the
     * float the reference maps each pixel with. From 2^24 texels a pixel on
     * ("steep") a chunk is one pixel. (Built from 32-bit halves: float to
     * 64-bit conversion is a library call on the M33.) */
    const float k = p->u_per_px;
    const bool steep = !(k < 16777216.0f);
    const uint32_t k_int = steep ? 0 : (uint32_t)k;
    const uint64_t step = (uint64_t)k_int << 32 |
                          (uint32_t)((k - (float)k_int) * 4294967296.0f);
    float f = ((float)xs + 0.5f - p->left) * k; /* >= 0 but for rounding */
    f = f > 0.0f ? f : 0.0f;
    const uint32_t u_at = f < (float)last_u ? (uint32_t)f : (uint32_t)last_u;
    uint64_t u_fx = 0; /* when pixel xs is already past the last column */
    if (f < (float)last_u + 1.0f)
        u_fx = (uint32_t)((f - (float)u_at) * 4294967296.0f);
    c->j0 = xs >> 1;
    c->u0 = (int)u_at;
    uint8_t *const px = c->px;
    const int at = xs & 1; /* px[at] is pixel xs */
    px[0] = 0;             /* the low pixel of an odd start */
    int x_end = 2 * (c->j0 + LINE) < p->x1 ? 2 * (c->j0 + LINE) : p->x1;
    /* Covered pixel centres lie left of left + size_w, so u < w exactly;
     * the float rounding of the sprite's right edge (2^-24 of at most 4096
     * pixels, at w / size_w <= w texels a pixel when a chunk has two
     * pixels) and of u_fx leave u <= w: one past the last column, which
     * unpack() repeats, so with at most TEXELS columns from u_at to the
     * last no clamp is needed. Wider images end the chunk before TEXELS
     * columns. */
    if (steep || step >= (uint64_t)TEXELS << 32) {
        x_end = xs + 1;
    } else if (last_u - (int)u_at >= TEXELS) {
        /* pixels n with u_fx + (n - 1) step < TEXELS << 32, in 32-bit
         * arithmetic (no 64-bit division on the M33): both terms shifted
         * down 8 bits, the divisor rounded up, so n never comes out high */
        uint32_t room = (uint32_t)((((uint64_t)TEXELS << 32) - 1 - u_fx) >> 8);
        int n = (int)(room / ((uint32_t)(step >> 8) + 1)) + 1;
        x_end = x_end - xs < n ? x_end : xs + n;
    }
    int32_t depth;
    memcpy(&depth, &p->depth, 4); /* > 0: see index_pixels() */
    index_pixels(px + at, px + at + (x_end - xs), v->cols.dist + xs, depth,
                 u_fx, step);
    if (x_end & 1)
        px[at + (x_end - xs)] = 0; /* the high pixel of an odd end */
    c->n = ((x_end + 1) >> 1) - c->j0;
    uint32_t u_last =
        u_at + (uint32_t)((u_fx + (uint64_t)(x_end - xs - 1) * step) >> 32);
    c->columns = (int)((u_last < (uint32_t)last_u ? u_last : (uint32_t)last_u) -
                       u_at) + 1;
    if (u_last > (uint32_t)last_u + 1) /* a safety net for the above */
        for (int i = at; i < at + (x_end - xs); i++)
            if (px[i] > c->columns)
                px[i] = (uint8_t)c->columns;
    return x_end;
}

/* Texel row t of the chunk's columns into e[1 .. columns] as nibble-table
 * entries, and the last of them again into e[columns + 1]. */
static RAY_NOINLINE void unpack(const ray_image *img, const chunk *c, int t,
                                const uint16_t *nib, uint16_t *e)
{
    long i = (long)t * img->w + c->u0;
    const uint8_t *src = img->pixels + (i >> 1);
    int n = c->columns;
    uint16_t *out = e + 1;
    if (i & 1) {
        *out++ = nib[*src++ >> 4];
        n--;
    }
    /* two bytes (four texels) at a time, then one: an odd count writes one
     * entry more, from the byte that holds the last texel, which the repeat
     * below overwrites */
    for (; n > 2; n -= 4, out += 4, src += 2) {
        unsigned b = src[0] | (unsigned)src[1] << 8;
        out[0] = nib[b & 15];
        out[1] = nib[b >> 4 & 15];
        out[2] = nib[b >> 8 & 15];
        out[3] = nib[b >> 12];
    }
    if (n > 0) {
        out[0] = nib[*src & 15];
        out[1] = nib[*src >> 4];
    }
    e[c->columns + 1] = e[c->columns];
}

/* The chunk's bytes for unpacked texel row e. */
static RAY_NOINLINE void compose(const chunk *c, const uint16_t *e, line *out)
{
    const uint8_t *px = c->px;
    uint8_t *set = out->bytes, *const end = set + c->n;
    do {
        unsigned v = e[px[0]] | (unsigned)e[px[1]] << 4;
        set[0] = (uint8_t)v;
        set[LINE] = (uint8_t)(v >> 8); /* keep */
        px += 2;
    } while (++set != end);
}

/* Screen rows y .. y + rows - 1. */
typedef struct span {
    int16_t y, rows;
} span;

#if SPRITES_WIDE
/* One column of 8 bytes of every span's rows, q at the column's byte in
 * row 0: byte = (byte & keep) | set. Applying it twice changes nothing, so
 * the last column of a row may overlap the one before. */
static RAY_NOINLINE void blend8(uint8_t *q, long stride, const span *sp,
                                int spans, const uint8_t *set,
                                const uint8_t *keep)
{
    uint64_t s, k;
    memcpy(&k, keep, 8);
    if (k == UINT64_MAX)
        return; /* transparent */
    memcpy(&s, set, 8);
    /* r never steps past the last row: a pointer a row past the frame would
     * not be valid C */
    for (; spans > 0; spans--, sp++) {
        uint8_t *r = q + sp->y * stride;
        int n = sp->rows;
        if (k == 0) {
            for (;; r += stride) {
                memcpy(r, &s, 8);
                if (!--n)
                    break;
            }
        } else {
            for (;; r += stride) {
                uint64_t d;
                memcpy(&d, r, 8);
                d = (d & k) | s;
                memcpy(r, &d, 8);
                if (!--n)
                    break;
            }
        }
    }
}
#endif

static RAY_NOINLINE void blend4(uint8_t *q, long stride, const span *sp,
                                int spans, const uint8_t *set,
                                const uint8_t *keep)
{
    uint32_t s, k;
    memcpy(&k, keep, 4);
    if (k == UINT32_MAX)
        return;
    memcpy(&s, set, 4);
    for (; spans > 0; spans--, sp++) {
        uint8_t *r = q + sp->y * stride;
        for (int n = sp->rows;; r += stride) {
            uint32_t d;
            memcpy(&d, r, 4);
            d = (d & k) | s;
            memcpy(r, &d, 4);
            if (!--n)
                break;
        }
    }
}

/* The composed line (n bytes) into the spans' rows, q at row 0. */
static RAY_NOINLINE void blend(uint8_t *q, long stride, const span *sp,
                               int spans, const line *l, int n)
{
    const uint8_t *set = l->bytes, *keep = l->bytes + LINE;
    if (n < 4) {
        for (; spans > 0; spans--, sp++)
            for (int y = 0; y < sp->rows; y++) {
                uint8_t *r = q + (sp->y + y) * stride;
                for (int i = 0; i < n; i++)
                    r[i] = (uint8_t)((r[i] & keep[i]) | set[i]);
            }
        return;
    }
    /* words across the row, the last one flush with its end */
#if SPRITES_WIDE
    const int size = n >= 8 ? 8 : 4;
#else
    const int size = 4;
#endif
    for (int i = 0;; i += size) {
        i = i + size < n ? i : n - size;
#if SPRITES_WIDE
        if (size == 8)
            blend8(q + i, stride, sp, spans, set + i, keep + i);
        else
#endif
            blend4(q + i, stride, sp, spans, set + i, keep + i);
        if (i + size == n)
            break;
    }
}

/* start[k] = the first screen row showing texel row t0 + k, k = 0 .. n:
 * y0 up to t_first, y1 after t_last. */
static RAY_NOINLINE void row_starts(const placed *p, int t0, int n,
                                    int16_t *start)
{
    uint64_t e = edge(p, t0);
    const uint64_t step = 2 * p->half_rows;
    const int y0 = p->y0, y1 = p->y1;
    for (int k = 0; k <= n; k++, e += step)
        start[k] = (int16_t)edge_row(e, y0, y1);
    if (t0 <= p->t_first)
        start[0] = (int16_t)p->y0;
    if (t0 + n > p->t_last)
        start[n] = (int16_t)p->y1;
}

/* Texel rows t0 .. t1 (at most BAND) of one chunk: each row content is
 * composed once and blended into the screen rows of every texel row that
 * repeats it. */
static void draw_band(const ray_view *v, const placed *p, const chunk *c,
                      const uint16_t *nib, int t0, int t1)
{
    const int n = t1 - t0 + 1;
    int16_t start[BAND + 1];
    row_starts(p, t0, n, start);
    uint16_t e[TEXELS + 2];
    e[0] = 0x0F00; /* nothing to draw: keep the pixel */
    line l;
    span sp[BAND];
    /* (a constant NULL on the M33, so its code folds away) */
    const row_classes *rc = SPRITES_WIDE ? p->rows : NULL;
    uint32_t done = 0;
    for (int k = 0; k < n; k++) {
        if ((done >> k & 1) || start[k + 1] == start[k])
            continue;
        /* the texel rows repeating row k, ascending, neighbours among them
         * joined into one span of screen rows */
        int spans = 0;
        for (int r = k;;) {
            int last = rc ? rc->run_end[t0 + r] - t0 : r;
            last = last < n ? last : n - 1;
            done |= (2u << last) - (1u << r);
            if (start[last + 1] > start[r]) {
                sp[spans].y = start[r];
                sp[spans++].rows = (int16_t)(start[last + 1] - start[r]);
            }
            if (!rc || rc->next[t0 + last] > t1)
                break;
            r = rc->next[t0 + last] - t0;
        }
        unpack(p->img, c, t0 + k, nib, e);
        compose(c, e, &l);
        blend(v->fb->pixels + c->j0, v->fb->stride, sp, spans, &l, c->n);
    }
}

static void draw(const ray_view *v, placed *p, const uint16_t *nib,
                 class_cache *cc)
{
    /* columns hidden by nearer walls at either side are left out */
    const float *dist = v->cols.dist;
    const float depth = p->depth;
    int x0 = p->x0, x1 = p->x1;
    while (x0 < x1 && !(depth < dist[x0]))
        x0++;
    while (x0 < x1 && !(depth < dist[x1 - 1]))
        x1--;
    if (x0 == x1)
        return;
    p->x0 = x0;
    p->x1 = x1;
    const ray_image *img = p->img;
    /* Screen row y shows texel row floor((y + 0.5 - top) * h / size_h) and
     * column x texel column floor((x + 0.5 - left) * w / size_w). */
    p->rows_per_texel = p->size_h / (float)img->h;
    const float half = 0.5f * p->rows_per_texel; /* < 2^31 */
    const uint32_t half_int = (uint32_t)half;
    p->half_rows = (uint64_t)half_int << 32 |
                   (uint32_t)((half - (float)half_int) * 4294967296.0f);
    p->edge0 = ((uint64_t)EDGE_OFFSET << 32) +
               ((uint64_t)(v->fb->height - 1) << 31);
    p->u_per_px = (float)img->w / p->size_w;
    p->t_first = texel_v(p, p->y0);
    p->t_last = texel_v(p, p->y1 - 1);
#if SPRITES_WIDE
    p->rows = row_classes_of(cc, img);
#else
    (void)cc;
    p->rows = NULL;
#endif
    chunk c;
    for (int x = p->x0; x < p->x1;) {
        x = build_chunk(v, p, x, &c);
        for (int t = p->t_first; t <= p->t_last; t += BAND)
            draw_band(v, p, &c, nib, t,
                      p->t_last - t < BAND ? p->t_last : t + BAND - 1);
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
    nibble_table nib;
    for (int c = 0; c < 16; c++)
        nib[c] = c == src->transparent ? 0x0F00 : (uint16_t)c;
    class_cache cc;
    cc.used = 0;
    for (int i = 0; i < n; i++) {
        const ray_sprite_slot *sp = &st->sprites[list[i].id];
        ray_image img;
        if (!src->get(src->ctx, sp->buffer, &img) || img.w < 1 || img.h < 1 ||
            !img.pixels)
            continue; /* the buffer was closed since RAY SPRITE */
        placed p;
        if (place(v, sp, &img, &p))
            draw(v, &p, nib, &cc);
    }
}
