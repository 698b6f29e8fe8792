/* Render phase 3: textured wall columns. The texture is mapped from the
 * full, unclipped wall span, so it stays fixed to the wall however tall the
 * wall is on screen. Columns are drawn in pairs, so that where both pixels
 * of a byte are wall the byte is written whole: short walls row by row,
 * tall ones run by run. */
#include "internal.h"

#include <string.h>

/* Walls at least this many rows tall are drawn run by run. */
#define RUN_SPAN 48.0f
/* Longest run list of one column: 16 texel rows a wall and the partial ones
 * at either end, with equal neighbours merged. */
#define MAX_RUNS 20

/* One wall column: where it is, how its texel rows fall on screen rows. */
typedef struct column {
    int top, end;         /* wall rows [top, end) */
    uint8_t colour[24];   /* colour of texel row k (0..23: a fixed-point
                             row index may round past 15), shifted to the
                             column's nibble */
    unsigned mask;        /* bit k: texel row k is foreground */
    uint8_t fg, bg;
    float span, span_top; /* the full, unclipped wall */
    float texels_per_row;
    uint32_t v_top;       /* texel row at `top`, 5.27 fixed point */
    uint32_t v_step;      /* texel rows per screen row, 5.27 */
} column;

typedef struct run_list {
    int16_t end[MAX_RUNS]; /* first row after the run */
    uint8_t colour[MAX_RUNS];
    int n;
} run_list;

static void column_of(const ray_state *st, const ray_view *v, int x,
                      column *col)
{
    const ray_columns c = v->cols;
    const ray_wall_def *def = &st->walls[c.wall[x]];
    int u = c.tex[x] & 7, side = c.tex[x] >> 3;
    col->fg = side ? dim_colour(def->fg) : def->fg;
    col->bg = side ? dim_colour(def->bg) : def->bg;
    col->mask = ray_pattern_columns[def->pattern][u];
    /* the eight texel-row colours at once: spread the mask's bits to bytes
     * (0x00 or 0xFF), then choose between fg and bg byte by byte */
    const int shift = (x & 1) * 4;
    uint64_t sel = ((uint64_t)col->mask * 0x0101010101010101u) &
                   0x8040201008040201u;
    sel = (((sel + 0x7F7F7F7F7F7F7F7Fu) & 0x8080808080808080u) >> 7) * 0xFF;
    uint64_t fg8 = (uint64_t)(uint8_t)(col->fg << shift) * 0x0101010101010101u;
    uint64_t bg8 = (uint64_t)(uint8_t)(col->bg << shift) * 0x0101010101010101u;
    uint64_t colours = bg8 ^ ((fg8 ^ bg8) & sel);
    memcpy(col->colour, &colours, 8);
    memcpy(col->colour + 8, &colours, 8);
    memcpy(col->colour + 16, &colours, 8);
    col->top = c.top[x];
    col->end = v->fb->height - col->top;
    float perp = c.dist[x] > RAY_MIN_DIST ? c.dist[x] : RAY_MIN_DIST;
    col->span = 2.0f * v->half_h / perp;
    col->span_top = v->half_h - 0.5f * col->span;
    col->texels_per_row = perp * (8.0f / v->half_h); /* 16 / span */
    /* [compat] the firmware stretches the pattern over the visible rows
     * only, so close walls swim; this maps from the whole span: the texel
     * row at row y is (y + 0.5 - span_top) * 16 / span */
    float k0 = ((float)col->top + 0.5f - v->half_h) * col->texels_per_row + 8.0f;
    if (k0 < 0.0f)
        k0 = 0.0f;
    col->v_top = (uint32_t)(k0 * 134217728.0f);
    col->v_step = (uint32_t)(col->texels_per_row * 134217728.0f);
}

/* The colour runs of a tall column over its rows [top, end): row y shows
 * texel row floor((y + 0.5 - span_top) * 16 / span). */
static void column_runs(const column *col, run_list *out)
{
    const unsigned mask = col->mask;
    const int y1 = col->end;
    if (mask == 0 || mask == 0xFF) { /* one colour all the way */
        out->end[0] = (int16_t)y1;
        out->colour[0] = mask ? col->fg : col->bg;
        out->n = 1;
        return;
    }
    const float rows_per_texel = col->span * (1.0f / 16.0f);
    int n = 0, y = col->top;
    while (y < y1) {
        int k = (int)(((float)y + 0.5f - col->span_top) * col->texels_per_row);
        unsigned bit = (mask >> (k & 7)) & 1;
        int k2 = k + 1; /* the following texel rows of the same colour */
        while (((mask >> (k2 & 7)) & 1) == bit)
            k2++;
        /* the run ends at the first row whose centre lies in texel row k2:
         * estimate it, then settle it with the per-row formula */
        float start = col->span_top + (float)k2 * rows_per_texel - 0.5f;
        int ye = start >= (float)y1  ? y1
                 : start <= (float)y ? y + 1
                                     : (int)ceilf(start);
        while (ye > y + 1 && (int)(((float)ye - 0.5f - col->span_top) *
                                   col->texels_per_row) >= k2)
            ye--;
        while (ye < y1 && (int)(((float)ye + 0.5f - col->span_top) *
                                col->texels_per_row) < k2)
            ye++;
        out->end[n] = (int16_t)ye;
        out->colour[n] = bit ? col->fg : col->bg;
        n++;
        y = ye;
    }
    out->n = n;
}

/* Column x alone over rows [y0, y1), stepping its texel row per row. */
static void single_rows(const ray_fb *fb, int x, const column *col, int y0,
                        int y1)
{
    uint8_t *p = fb->pixels + (long)y0 * fb->stride + (x >> 1);
    const uint8_t keep = (x & 1) ? 0x0F : 0xF0;
    uint32_t vv = col->v_top + (uint32_t)(y0 - col->top) * col->v_step;
    for (int y = y0; y < y1; y++, p += fb->stride, vv += col->v_step)
        *p = (uint8_t)((*p & keep) | col->colour[vv >> 27]);
}

/* Column x alone over rows [y0, y1), from its run list. */
static void single_runs(const ray_fb *fb, int x, const run_list *r, int y0,
                        int y1)
{
    uint8_t *p = fb->pixels + (long)y0 * fb->stride + (x >> 1);
    const uint8_t keep = (x & 1) ? 0x0F : 0xF0;
    const int shift = (x & 1) ? 4 : 0;
    int y = y0;
    for (int i = 0; i < r->n && y < y1; i++) {
        int ye = r->end[i] < y1 ? r->end[i] : y1;
        uint8_t c = (uint8_t)(r->colour[i] << shift);
        for (; y < ye; y++, p += fb->stride)
            *p = (uint8_t)((*p & keep) | c);
    }
}

/* Both columns of the pair at x over rows [y0, y1), row by row. */
static void pair_rows(const ray_fb *fb, int x, const column *a,
                      const column *b, int y0, int y1)
{
    const int stride = fb->stride;
    uint8_t *p = fb->pixels + (long)y0 * stride + (x >> 1);
    const uint8_t *ca = a->colour, *cb = b->colour;
    const uint32_t sa = a->v_step, sb = b->v_step;
    uint32_t va = a->v_top + (uint32_t)(y0 - a->top) * sa;
    uint32_t vb = b->v_top + (uint32_t)(y0 - b->top) * sb;
    /* va, vb stay below 16 texel rows (plus rounding): no masking */
    for (int n = y1 - y0; n > 0; n--, p += stride, va += sa, vb += sb)
        *p = (uint8_t)(ca[va >> 27] | cb[vb >> 27]);
}

/* Both columns of the pair at x over rows [y0, y1), merging their runs. */
static void pair_runs(const ray_fb *fb, int x, const run_list *a,
                      const run_list *b, int y0, int y1)
{
    uint8_t *p = fb->pixels + (long)y0 * fb->stride + (x >> 1);
    const int stride = fb->stride;
    int i = 0, j = 0, y = y0;
    while (a->end[i] <= y)
        i++;
    while (b->end[j] <= y)
        j++;
    while (y < y1) {
        int ye = a->end[i] < b->end[j] ? a->end[i] : b->end[j];
        if (ye > y1)
            ye = y1;
        uint8_t byte = (uint8_t)(a->colour[i] | b->colour[j] << 4);
        int n = ye - y;
        y = ye;
        for (; n >= 4; n -= 4) {
            p[0] = byte;
            p[stride] = byte;
            p[2 * stride] = byte;
            p[3 * stride] = byte;
            p += 4 * stride;
        }
        for (; n > 0; n--) {
            *p = byte;
            p += stride;
        }
        if (a->end[i] == ye)
            i++;
        if (b->end[j] == ye)
            j++;
    }
}

void ray_phase_walls(const ray_state *st, const ray_view *v)
{
    const ray_fb *fb = v->fb;
    const int w = fb->width;
    column a, b;
    run_list ra, rb;
    for (int x = 0; x < w; x += 2) {
        column_of(st, v, x, &a);
        if (x + 1 == w) { /* the last column of an odd width */
            single_rows(fb, x, &a, a.top, a.end);
            break;
        }
        column_of(st, v, x + 1, &b);
        /* both are wall on [inner, h - inner); the taller one alone on the
         * rows above and below that */
        const column *tall = a.top < b.top ? &a : &b;
        const column *low = a.top < b.top ? &b : &a;
        int tall_x = a.top < b.top ? x : x + 1;
        if (tall->top >= tall->end)
            continue; /* no wall row in either column */
        if (tall->span < RUN_SPAN) {
            single_rows(fb, tall_x, tall, tall->top, low->top);
            single_rows(fb, tall_x, tall, low->end, tall->end);
            pair_rows(fb, x, &a, &b, low->top, low->end);
            continue;
        }
        column_runs(&a, &ra);
        column_runs(&b, &rb);
        const run_list *tall_runs = tall == &a ? &ra : &rb;
        single_runs(fb, tall_x, tall_runs, tall->top, low->top);
        single_runs(fb, tall_x, tall_runs, low->end, tall->end);
        if (low->top < low->end)
            pair_runs(fb, x, &ra, &rb, low->top, low->end);
    }
}
