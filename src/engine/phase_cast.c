/* Render phase 1: the ray through each screen column's pixel centre,
 * filling the column record (distance, wall, texel column, side, first wall
 * row). Columns are cast sparsely: every CAST_STRIDE-th ray is walked with
 * the DDA, and the rays between two walked ones that end on the same wall
 * line less than a cell apart are intersected with that line directly
 * (see spans_face); elsewhere the gap is halved and its middle walked. */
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
    ray_columns c;
    float inv_w;
    /* per walked column, in the floor phase's scratch arrays: the cell hit
     * (x, and y + 1 shifted left once with the side in bit 0), or -1 in
     * face_y when the ray met a door */
    int16_t *face_x, *face_y;
} caster;

static void store(const caster *k, int x, float perp, float wall_x, int wall,
                  int side)
{
    k->c.dist[x] = perp;
    k->c.wall[x] = (uint8_t)wall;
    k->c.tex[x] = (uint8_t)(((int)(wall_x * 16.0f) & 7) | side << 3);
    k->c.top[x] = wall_top(k->v->half_h, perp);
}

static void ray_of(const caster *k, int x, float *rdx, float *rdy)
{
    const ray_view *v = k->v;
    float cam = (float)(2 * x + 1 - v->fb->width) * k->inv_w;
    *rdx = v->dir_x + v->plane_x * cam;
    *rdy = v->dir_y + v->plane_y * cam;
}

static void walk(const caster *k, int x)
{
    float rdx, rdy;
    ray_of(k, x, &rdx, &rdy);
    ray_hit hit;
    ray_dda(k->st, rdx, rdy, &hit);
    store(k, x, hit.perp, hit.wall_x, hit.wall, hit.side);
    k->face_x[x] = (int16_t)hit.cell_x;
    k->face_y[x] = hit.door ? (int16_t)-1
                            : (int16_t)((hit.cell_y + 1) * 2 + hit.side);
}

/* The wall line two walked rays a and b end on, when every ray between
 * them provably ends there too, before meeting anything else: both hit the
 * same side of one cell, or of two neighbouring cells on one grid line,
 * less than a cell apart, and neither met a door. Then no solid cell
 * crosses the triangle camera-A-B (A, B the hit points): such a cell would
 * have to cross ray a or ray b (they met none before A and B), or the
 * segment AB (it lies on a grid line, which no cell interior crosses), or
 * lie inside the triangle, whose every cross-section parallel to AB is
 * shorter than |AB| < 1, narrower than a cell. */
typedef struct face_span {
    int side;
    float plane; /* the line's coordinate minus the camera's */
    float lo;    /* the lower of the two cells' coordinates along it */
    float eps;   /* hits this close to the two cells' edge are walked */
    bool two;    /* the cells differ */
    int wall_lo, wall_hi;
} face_span;

/* Where the ray of column x, stopped at distance perp, is along axis
 * `side` (0: y, 1: x) of a line crossed by it. */
static float along_of(const caster *k, int x, int side)
{
    float rdx, rdy;
    ray_of(k, x, &rdx, &rdy);
    return side ? k->st->cam_x + k->c.dist[x] * rdx
                : k->st->cam_y + k->c.dist[x] * rdy;
}

static bool spans_face(const caster *k, int a, int b, face_span *f)
{
    const int fa = k->face_y[a], fb = k->face_y[b];
    if (fa < 0 || fb < 0 || ((fa ^ fb) & 1))
        return false;
    const int side = fa & 1;
    const int xa = k->face_x[a], xb = k->face_x[b];
    const int ya = (fa >> 1) - 1, yb = (fb >> 1) - 1;
    /* the coordinate across the line must match, along it differ by <= 1 */
    const int across = side ? ya : xa;
    const int along_a = side ? xa : ya, along_b = side ? xb : yb;
    const int gap = along_a - along_b;
    if (across != (side ? yb : xb) || gap < -1 || gap > 1)
        return false;
    if (gap && fabsf(along_of(k, a, side) - along_of(k, b, side)) >= 0.999f)
        return false;
    const ray_state *st = k->st;
    const float cam_across = side ? st->cam_y : st->cam_x;
    const float cam_along = side ? st->cam_x : st->cam_y;
    /* the camera is on one side of the line: every ray crosses it the same
     * way, onto the near face of the cells */
    const float line =
        (float)across + (cam_across > (float)across ? 1.0f : 0.0f);
    const bool a_lo = along_a <= along_b;
    f->side = side;
    f->plane = line - cam_across;
    f->lo = (float)(a_lo ? along_a : along_b);
    f->two = gap != 0;
    f->wall_lo = k->c.wall[a_lo ? a : b];
    f->wall_hi = k->c.wall[a_lo ? b : a];
    /* A ray passing within rounding of the corner between the two cells
     * may go into either in the DDA, whose distances carry an error of
     * about (steps + 2) ulp: near the corner, rays are walked. The steps
     * and the distance are both below the Manhattan distance m; the bound
     * m^2 / 2^20 is some 16 times the worst such error. */
    const float m = fabsf(f->plane) + fabsf(cam_along - f->lo) + 8.0f;
    f->eps = m * m * (1.0f / 1048576.0f);
    return true;
}

/* Column x from the face span f: intersect its ray with the line. */
static void on_face(const caster *k, int x, const face_span *f)
{
    const ray_state *st = k->st;
    float rdx, rdy;
    ray_of(k, x, &rdx, &rdy);
    float perp, along;
    if (f->side == 0) {
        perp = f->plane / rdx;
        along = st->cam_y + perp * rdy - f->lo;
    } else {
        perp = f->plane / rdy;
        along = st->cam_x + perp * rdx - f->lo;
    }
    int wall = f->wall_lo;
    if (f->two) {
        if (along >= 1.0f - f->eps) {
            if (along < 1.0f + f->eps) {
                walk(k, x); /* too close to call: as the DDA sees it */
                return;
            }
            along -= 1.0f;
            wall = f->wall_hi;
        }
    }
    along = along < 0.0f ? 0.0f : along < 1.0f ? along : 0.99999994f;
    store(k, x, perp, along, wall, f->side);
}

/* Columns strictly between a and b, whose rays are known. */
static void refine(const caster *k, int a, int b)
{
    if (b - a < 2)
        return;
    face_span f;
    if (spans_face(k, a, b, &f)) {
        for (int x = a + 1; x < b; x++)
            on_face(k, x, &f);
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
    caster k = {st, v, c, 1.0f / (float)w, c.stack_x, c.stack_h};
    walk(&k, 0);
    for (int a = 0; a < w - 1; a += CAST_STRIDE) {
        int b = a + CAST_STRIDE < w - 1 ? a + CAST_STRIDE : w - 1;
        walk(&k, b);
        refine(&k, a, b);
    }
}
