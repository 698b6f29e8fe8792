/* Render phase 4: billboard sprites, far to near, scaled with distance at
 * the image's aspect, clipped per column against the wall distances. */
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

static void draw_one(const ray_view *v, const ray_sprite_slot *sp,
                     const ray_image *img, int transparent)
{
    const ray_fb *fb = v->fb;
    const int w = fb->width, h = fb->height;
    float rx = sp->x - v->pos_x, ry = sp->y - v->pos_y;
    float inv_det = 1.0f / (v->plane_x * v->dir_y - v->dir_x * v->plane_y);
    float tx = inv_det * (v->dir_y * rx - v->dir_x * ry);
    float depth = inv_det * (-v->plane_y * rx + v->plane_x * ry);
    if (!(depth > NEAR_PLANE))
        return;
    float size_h = 2.0f * v->half_h / depth;
    float size_w = size_h * (float)img->w / (float)img->h;
    float centre_x = 0.5f * (float)w * (1.0f + tx / depth);
    float left = centre_x - 0.5f * size_w, top = v->half_h - 0.5f * size_h;
    /* pixel x is covered when its centre lies in [left, left + size_w) */
    float fx0 = ceilf(left - 0.5f), fx1 = ceilf(left + size_w - 0.5f);
    float fy0 = ceilf(top - 0.5f), fy1 = ceilf(top + size_h - 0.5f);
    int x0 = clamp_px(fx0, w), x1 = clamp_px(fx1, w);
    int y0 = clamp_px(fy0, h), y1 = clamp_px(fy1, h);
    for (int x = x0; x < x1; x++) {
        if (!(depth < v->cols.dist[x]))
            continue; /* a nearer wall hides this column */
        int u = (int)(((float)x + 0.5f - left) * (float)img->w / size_w);
        if (u >= img->w)
            u = img->w - 1;
        for (int y = y0; y < y1; y++) {
            int t = (int)(((float)y + 0.5f - top) * (float)img->h / size_h);
            if (t >= img->h)
                t = img->h - 1;
            uint8_t c = image_px(img, (long)t * img->w + u);
            if (c != transparent)
                put_px(fb, x, y, c);
        }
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
        draw_one(v, sp, &img, src->transparent);
    }
}
