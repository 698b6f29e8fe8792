/* Render phase 1: the ray through each screen column's pixel centre,
 * filling the column record (distance, wall, texel column, side, first wall
 * row). Columns are cast sparsely: when two rays hit the same face of the
 * same cell without meeting a door, every ray between them hits that face
 * too, and is computed from the face directly instead of walked. */
#include "internal.h"

/* Columns between two fully walked rays, before refining. */
#define CAST_STRIDE 8

/* First row of a wall of projected height h: the wall covers the rows whose
 * centres lie strictly within h / 2 of the horizon, which is symmetric, so
 * it spans [top, H - top). */
static int16_t wall_top(float half_h, float perp)
{
    float h = 2.0f * half_h / (perp > RAY_MIN_DIST ? perp : RAY_MIN_DIST);
    float top = half_h - 0.5f * h - 0.5f;
    if (top < 0.0f)
        return 0;
    return (int16_t)((int)top + 1);
}

typedef struct caster {
    const ray_state *st;
    const ray_view *v;
    float inv_w;
    /* per column, while casting: the face hit (cell index * 2 + side) or
     * -1 when a door was met, in the floor phase's scratch arrays */
    int16_t *face_lo, *face_hi;
} caster;

static void store(const caster *k, int x, float perp, float wall_x, int wall,
                  int side)
{
    const ray_columns c = k->v->cols;
    c.dist[x] = perp;
    c.wall[x] = (uint8_t)wall;
    c.tex[x] = (uint8_t)(((int)(wall_x * 16.0f) & 7) | side << 3);
    c.top[x] = wall_top(k->v->half_h, perp);
}

static void ray_of(const caster *k, int x, float *rdx, float *rdy)
{
    const ray_view *v = k->v;
    float cam = (float)(2 * x + 1 - v->fb->width) * k->inv_w;
    *rdx = v->dir_x + v->plane_x * cam;
    *rdy = v->dir_y + v->plane_y * cam;
}

static long face_of(const caster *k, int x)
{
    return (long)(uint16_t)k->face_lo[x] | (long)k->face_hi[x] << 16;
}

static void walk(const caster *k, int x)
{
    float rdx, rdy;
    ray_of(k, x, &rdx, &rdy);
    ray_hit hit;
    ray_dda(k->st, rdx, rdy, &hit);
    store(k, x, hit.perp, hit.wall_x, hit.wall, hit.side);
    long face = hit.door ? -1 : hit.cell * 2 + hit.side;
    k->face_lo[x] = (int16_t)(face & 0xFFFF);
    k->face_hi[x] = (int16_t)(face >> 16);
}

/* Column x meets the face `face` (cell index * 2 + side): intersect it. */
static void on_face(const caster *k, int x, long face, int wall)
{
    const ray_state *st = k->st;
    const int row = map_stride(st);
    float rdx, rdy;
    ray_of(k, x, &rdx, &rdy);
    int side = (int)(face & 1);
    long cell = face >> 1;
    int cx = (int)(cell % row) - 1, cy = (int)(cell / row) - 1;
    float perp, along;
    if (side == 0) {
        float fx = (float)cx + (rdx < 0.0f ? 1.0f : 0.0f);
        perp = (fx - st->cam_x) / rdx;
        along = st->cam_y + perp * rdy - (float)cy;
    } else {
        float fy = (float)cy + (rdy < 0.0f ? 1.0f : 0.0f);
        perp = (fy - st->cam_y) / rdy;
        along = st->cam_x + perp * rdx - (float)cx;
    }
    along = along < 0.0f ? 0.0f : along < 1.0f ? along : 0.99999994f;
    store(k, x, perp, along, wall, side);
    k->face_lo[x] = (int16_t)(face & 0xFFFF);
    k->face_hi[x] = (int16_t)(face >> 16);
}

/* Columns strictly between a and b, whose rays are known. */
static void refine(const caster *k, int a, int b)
{
    if (b - a < 2)
        return;
    long fa = face_of(k, a);
    if (fa >= 0 && fa == face_of(k, b)) {
        int wall = k->v->cols.wall[a];
        for (int x = a + 1; x < b; x++)
            on_face(k, x, fa, wall);
        return;
    }
    int m = (a + b) / 2;
    walk(k, m);
    refine(k, a, m);
    refine(k, m, b);
}

void ray_phase_cast(const ray_state *st, const ray_view *v)
{
    const int w = v->fb->width;
    const ray_columns c = v->cols;
    if (!ray_camera_in_map(st)) {
        /* the camera is inside the boundary wall: wall 1 everywhere */
        for (int x = 0; x < w; x++) {
            c.dist[x] = 0.0f;
            c.wall[x] = 1;
            c.tex[x] = 0;
            c.top[x] = 0;
        }
        return;
    }
    caster k = {st, v, 1.0f / (float)w, c.stack_x, c.stack_h};
    walk(&k, 0);
    for (int a = 0; a < w - 1; a += CAST_STRIDE) {
        int b = a + CAST_STRIDE < w - 1 ? a + CAST_STRIDE : w - 1;
        walk(&k, b);
        refine(&k, a, b);
    }
}
