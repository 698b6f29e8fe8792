/* Render phase 4: billboard sprites, far to near, scaled with distance at
 * the image's aspect, clipped per column against the wall distances. A
 * sprite is drawn a pair of columns at a time and a texel row at a time, so
 * its pixels are written as whole bytes wherever both columns show an
 * opaque texel. */
#include "internal.h"

typedef struct visible {
    float dist2;
    int id;
} visible;

/* Sprites nearer than this (in cells, along the view) are not drawn. */
#define NEAR_PLANE 0.05f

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
    int x0, x1, y0, y1; /* the pixels it covers, clipped */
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

/* Texel column shown by screen column x. */
static int texel_u(const placed *p, int x)
{
    int u = (int)(((float)x + 0.5f - p->left) * (float)p->img->w / p->size_w);
    return u < 0 ? 0 : u < p->img->w ? u : p->img->w - 1;
}

/* Texel rows a sprite is split into at most, for the row table of draw();
 * taller images are drawn in several passes. */
#define ROW_TABLE 64

/* The sprite's rows from y0 on, texel rows t0 .. t0 + n - 1, texel row
 * t0 + i ending before row ends[i]. */
static void draw_rows(const ray_view *v, const placed *p, int y0,
                      int t0, int n, const int16_t *ends)
{
    const ray_fb *fb = v->fb;
    const float *dist = v->cols.dist;
    const uint8_t *pix = p->img->pixels;
    const int w = p->img->w, stride = fb->stride;
    const int transparent = p->transparent;
    const float depth = p->depth;
    for (int x = p->x0 & ~1; x < p->x1; x += 2) {
        bool va = x >= p->x0 && depth < dist[x];
        bool vb = x + 1 < p->x1 && depth < dist[x + 1];
        if (!va && !vb)
            continue; /* nearer walls hide both columns */
        long ia = (long)t0 * w + texel_u(p, va ? x : x + 1);
        long ib = va && vb ? (long)t0 * w + texel_u(p, x + 1) : ia;
        uint8_t *q = fb->pixels + (long)y0 * stride + (x >> 1);
        int y = y0;
        for (int r = 0; r < n; r++, ia += w, ib += w) {
            int ye = ends[r];
            int a = va ? image_px_at(pix, ia) : transparent;
            int b = vb ? image_px_at(pix, ib) : transparent;
            int rows = ye - y;
            y = ye;
            if (a != transparent) {
                if (b != transparent) {
                    uint8_t byte = (uint8_t)(a | b << 4);
                    for (; rows > 0; rows--, q += stride)
                        *q = byte;
                } else {
                    for (; rows > 0; rows--, q += stride)
                        *q = (uint8_t)((*q & 0xF0) | a);
                }
            } else if (b != transparent) {
                for (; rows > 0; rows--, q += stride)
                    *q = (uint8_t)((*q & 0x0F) | b << 4);
            } else {
                q += (long)rows * stride;
            }
        }
    }
}

static void draw(const ray_view *v, const placed *p)
{
    const int h = p->img->h;
    /* Screen row y shows texel row floor((y + 0.5 - top) * h / size_h):
     * texel row t begins at the first row whose centre reaches
     * top + t * size_h / h. The rows where each visible texel row ends are
     * worked out once, then every column pair walks that table. */
    const float rows_per_texel = p->size_h / (float)h;
    int t = (int)(((float)p->y0 + 0.5f - p->top) / rows_per_texel);
    if (t >= h)
        t = h - 1;
    int y = p->y0;
    while (y < p->y1) {
        int16_t ends[ROW_TABLE];
        int n = 0, t0 = t, y0 = y;
        for (; n < ROW_TABLE && y < p->y1; t++) {
            int ye = p->y1;
            if (t < h - 1) {
                float start = p->top + (float)(t + 1) * rows_per_texel - 0.5f;
                if (start < (float)p->y1)
                    ye = start <= (float)y ? y : (int)ceilf(start);
            }
            if (ye <= y && t < h - 1) {
                /* texel row t covers no row centre: skip it */
                if (n == 0)
                    t0++;
                else
                    ends[n++] = (int16_t)y;
                continue;
            }
            ends[n++] = (int16_t)ye;
            y = ye;
        }
        draw_rows(v, p, y0, t0, n, ends);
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
    for (int i = 0; i < n; i++) {
        const ray_sprite_slot *sp = &st->sprites[list[i].id];
        ray_image img;
        if (!src->get(src->ctx, sp->buffer, &img) || img.w < 1 || img.h < 1 ||
            !img.pixels)
            continue; /* the buffer was closed since RAY SPRITE */
        placed p;
        if (place(v, sp, &img, src->transparent, &p))
            draw(v, &p);
    }
}
