/* Render phase 1: the ray through each screen column's pixel centre,
 * filling the column record (distance, wall, texel column, side, first wall
 * row). Columns are cast sparsely: some rays are walked with the DDA, and
 * the columns between two walked rays are intersected with the cell faces
 * they provably end on (see the span rules below); where no rule applies
 * the gap is split, at the edge of the nearer face when it has one in the
 * gap, else in the middle. */
#include "internal.h"

/* Small helpers called from several places, forced inline for speed (a
 * call costs more than their bodies). Built for size (-Os: the firmware)
 * gcc decides instead: forcing them there cost 148 bytes of M33 code
 * and saved only 4.3K instructions of a hall frame. */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
#define CAST_INLINE __attribute__((always_inline)) inline
#else
#define CAST_INLINE inline
#endif

/* Columns between two walked rays, before refining: after a gap that no
 * one span covered, and at least and at most. */
#define CAST_STRIDE 8
#define CAST_MIN 4
#define CAST_MAX 32
/* Refinement recurses; past this depth the columns left are walked one by
 * one, so the stack stays small on the firmware (about 200 bytes a level
 * on the M33) whatever the scene. Halving a CAST_MAX gap needs 5 levels,
 * and the tests' random scenes reach 6, so a test build lowers it to run
 * the fallback (raymite_engine_shallow). */
#ifndef RAY_REFINE_DEPTH
#define RAY_REFINE_DEPTH 8
#endif

typedef struct caster {
    const ray_state *st;
    const ray_view *v;
    ray_columns c;
    float inv_w;
    float top_c;      /* half_h - 0.5 */
    int cam_x, cam_y; /* the camera's cell */
    /* per walked column, in the floor phase's scratch arrays: the face hit
     * (its grid line; the cell's coordinate along it + 1, with the side in
     * bit 14), or -1 in face_cell when the ray met a door */
    int16_t *face_line, *face_cell;
} caster;

/* Fills column x of the record. The wall covers the rows whose centres lie
 * strictly within h / 2 = half_h / perp of the horizon, which is
 * symmetric, so it spans [top, H - top). */
static void store(const caster *k, int x, float perp, float wall_x, int wall,
                  int side)
{
    k->c.dist[x] = perp;
    k->c.wall[x] = (uint8_t)wall;
    k->c.tex[x] = (uint8_t)(((int)(wall_x * 16.0f) & 7) | side << 3);
    const float top =
        k->top_c - k->v->half_h / (perp > RAY_MIN_DIST ? perp : RAY_MIN_DIST);
    k->c.top[x] = top < 0.0f ? (int16_t)0 : (int16_t)((int)top + 1);
}

static CAST_INLINE float cam_of(const caster *k, int x)
{
    return (float)(2 * x + 1 - k->v->fb->width) * k->inv_w;
}

static void walk(const caster *k, int x)
{
    const ray_view *v = k->v;
    const float cam = cam_of(k, x);
    ray_hit hit;
    ray_dda(k->st, v->dir_x + v->plane_x * cam, v->dir_y + v->plane_y * cam,
            &hit);
    store(k, x, hit.perp, hit.wall_x, hit.wall, hit.side);
    const int across = hit.side ? hit.cell_y : hit.cell_x;
    /* the camera is on one side of the line (never in the cell's row or
     * column): every ray crosses it the same way, onto the near face */
    k->face_line[x] =
        (int16_t)(across + (across < (hit.side ? k->cam_y : k->cam_x)));
    k->face_cell[x] =
        hit.door ? (int16_t)-1
                 : (int16_t)(((hit.side ? hit.cell_x : hit.cell_y) + 1) |
                             hit.side << 14);
}

/* ---- faces ------------------------------------------------------------ */
/* The face a walked ray ended on: its grid line (x = line for side 0, y =
 * line for side 1) and the cell's coordinate along the line. */
typedef struct face {
    int side, wall, line, cell;
} face;

/* Whether column x was walked onto a face (no door met); its face. */
static CAST_INLINE bool face_at(const caster *k, int x, face *f)
{
    const int fc = k->face_cell[x];
    if (fc < 0)
        return false;
    f->side = fc >> 14;
    f->wall = k->c.wall[x];
    f->line = k->face_line[x];
    f->cell = (fc & 0x3FFF) - 1;
    return true;
}

/* A face as the rays see it: the ray at camera offset cam reaches the
 * face's line at distance plane / (d + p * cam), at o + distance *
 * (d_o + p_o * cam) along it, counted from the cell. */
typedef struct face_view {
    float plane, d, p, d_o, p_o, o;
} face_view;

static void view_of(const caster *k, const face *f, face_view *fv)
{
    const ray_view *v = k->v;
    const int side = f->side;
    fv->plane = (float)f->line - (side ? v->pos_y : v->pos_x);
    fv->d = side ? v->dir_y : v->dir_x;
    fv->p = side ? v->plane_y : v->plane_x;
    fv->d_o = side ? v->dir_x : v->dir_y;
    fv->p_o = side ? v->plane_x : v->plane_y;
    fv->o = (side ? v->pos_x : v->pos_y) - (float)f->cell;
}

/* Where the ray at camera offset cam meets the line, along it from the
 * cell, and at what distance (<= 0 or infinite: it does not). */
static float meet(const face_view *fv, float cam, float *perp)
{
    *perp = fv->plane / (fv->d + fv->p * cam);
    return fv->o + *perp * (fv->d_o + fv->p_o * cam);
}

/* Where the walked ray of column x ended, along a line of side `side`. */
static CAST_INLINE float hit_along(const caster *k, int x, int side)
{
    const ray_view *v = k->v;
    const float cam = cam_of(k, x);
    return side ? v->pos_x + k->c.dist[x] * (v->dir_x + v->plane_x * cam)
                : v->pos_y + k->c.dist[x] * (v->dir_y + v->plane_y * cam);
}

/* ---- spans -------------------------------------------------------------- */
/* The rays strictly between two walked rays a and b (or between a walked
 * ray and the edge of its face) end on known faces when a ends on face fa
 * at A, b on face fb at B, no door was met, and either fa == fb, or fa and
 * fb meet at a corner K (the next cell on the same line, the other visible
 * face of the same cell, or the face across an inner corner), or b passes
 * fa's line beyond fa's end K, with |AB| < 1 (B: where b meets the line).
 * Every ray between then ends on the path A-K-B before meeting any solid
 * cell. Such a cell would have to cross ray a or ray b (they met none
 * before A and B), or the path (on grid lines, which no cell interior
 * crosses; past an inner corner the chord AB runs through the empty cell
 * both rays came through), or lie inside triangle camera-A-B, whose
 * inscribed circle has a radius under |AB| / 2 < 1/2: too small for a
 * cell. In the last case (an edge) the rays that pass fa's line beyond K
 * are not decided, and are walked.
 *
 * A ray passing within rounding of K may go either way in the DDA, whose
 * distances carry an error of about (steps + 2) ulp: rays passing that
 * close to K are walked. The steps and the distance are both below the
 * Manhattan distance m from the camera to K; eps = m^2 / 2^20 is some 16
 * times the worst error. */
enum span_kind { ONE_FACE, NEXT_CELL, EDGE };

typedef struct span {
    enum span_kind kind;
    face fa, fb;
    float k;    /* K along fa's line, from fa's cell */
    float sign; /* +1 when fa lies above K along its line, else -1 */
    float eps;
    float ab;   /* |AB| */
} span;

static void set_k(const caster *k, span *s, int kk)
{
    const face *f = &s->fa;
    s->k = (float)(kk - f->cell);
    s->sign = f->cell < kk ? -1.0f : 1.0f;
    const float kx = (float)(f->side ? kk : f->line) - k->st->cam_x;
    const float ky = (float)(f->side ? f->line : kk) - k->st->cam_y;
    const float m = fabsf(kx) + fabsf(ky) + 8.0f;
    s->eps = m * m * (1.0f / 1048576.0f);
}

/* The span between walked rays a < b, when one of the rules holds. */
static bool span_of(const caster *k, int a, int b, span *s)
{
    if (!face_at(k, a, &s->fa) || !face_at(k, b, &s->fb))
        return false;
    const face *fa = &s->fa, *fb = &s->fb;
    if (fa->side != fb->side || fa->line != fb->line)
        return false;
    /* |AB| < 1, with a margin for rounding */
    const float ab = hit_along(k, a, fa->side) - hit_along(k, b, fa->side);
    s->ab = fabsf(ab);
    if (fa->cell == fb->cell) {
        s->kind = ONE_FACE;
        s->k = -1.0f; /* no K: every hit is on fa */
        s->sign = 1.0f;
        s->eps = 0.0f;
        return true;
    }
    if ((fa->cell - fb->cell != 1 && fb->cell - fa->cell != 1) ||
        s->ab >= 0.998f)
        return false;
    s->kind = NEXT_CELL;
    set_k(k, s, fa->cell > fb->cell ? fa->cell : fb->cell);
    return true;
}

/* The columns strictly between a and b on fa's line: fa's cell, and for
 * NEXT_CELL fb's past K. The common case, kept tight. */
RAY_NOINLINE static void fill_line(const caster *k, int a, int b,
                                   const span *s)
{
    face_view f;
    view_of(k, &s->fa, &f);
    /* the ray's components across and along the line, stepped from column
     * to column (a few ulps from the per-column product, far inside the
     * 1e-4 the distances are held to) */
    const float cam = cam_of(k, a + 1), cam_step = 2.0f * k->inv_w;
    float r = f.d + f.p * cam, ro = f.d_o + f.p_o * cam;
    const float dr = f.p * cam_step, dro = f.p_o * cam_step;
    const float plane = f.plane, o = f.o, top_c = k->top_c;
    /* half the wall's height, half_h / perp, is r * half_h / plane */
    const float half_per_r = k->v->half_h / plane;
    const float kk = s->k, sign = s->sign, eps = s->eps;
    const float next = (float)(s->fb.cell - s->fa.cell);
    const bool has_next = s->kind == NEXT_CELL;
    const unsigned side = (unsigned)s->fa.side << 3;
    float *dist = k->c.dist;
    int16_t *top = k->c.top;
    uint8_t *walls = k->c.wall, *tex = k->c.tex;
    for (int x = a + 1; x < b; x++, r += dr, ro += dro) {
        const float perp = plane / r;
        float u = o + perp * ro;
        int wall = s->fa.wall;
        const float t = (u - kk) * sign; /* > 0 on fa's side of K */
        if (!(t > eps)) {
            if (t > -eps || !has_next) {
                walk(k, x); /* too close to K to call: as the DDA sees it */
                continue;
            }
            u -= next;
            wall = s->fb.wall;
        }
        /* u lies in [0, 1] up to rounding; truncation takes care of the
         * low end */
        if (u >= 1.0f)
            u = 0.99999994f;
        dist[x] = perp;
        walls[x] = (uint8_t)wall;
        tex[x] = (uint8_t)(((unsigned)(int)(u * 16.0f) & 7u) | side);
        /* (a camera standing on the line sees it at distance 0: h is
         * then not finite, and the wall fills the column) */
        const float h = top_c - r * half_per_r;
        top[x] = h < 0.0f || !(h <= top_c) ? (int16_t)0 : (int16_t)((int)h + 1);
    }
}

/* ---- where to walk ---------------------------------------------------- */
/* The column (fractional, in pixels) whose ray passes through world point
 * (qx, qy), or -1 when the point is not in front of the camera. */
static float column_of(const caster *k, float qx, float qy)
{
    const ray_view *v = k->v;
    qx -= v->pos_x;
    qy -= v->pos_y;
    /* q = t * (dir + cam * plane): solve for cam with cross products */
    const float across = qx * v->plane_y - qy * v->plane_x;
    const float depth = qx * v->dir_x + qy * v->dir_y;
    if (!(depth > 0.0f) || across == 0.0f)
        return -1.0f;
    const float cam = (qy * v->dir_x - qx * v->dir_y) / across;
    return ((cam + 1.0f) * (float)v->fb->width - 1.0f) * 0.5f;
}

/* The column of the point `along` cells along face f's line. */
static float column_at(const caster *k, const face *f, float along)
{
    const float u = (float)f->cell + along, l = (float)f->line;
    return f->side ? column_of(k, u, l) : column_of(k, l, u);
}

static void refine(const caster *k, int a, int b, int depth);

/* A gap (a, b) that no span covers, usually at the edge of the nearer
 * ray's face n against something farther. When that face's end K projects
 * into the gap, the column just past K is walked, and the columns from n
 * to it end on n's face if the EDGE rule holds; either way both parts are
 * refined. Returns false when there is no such edge. */
static bool split_at_edge(const caster *k, int a, int b, int depth)
{
    span s;
    const int n = k->c.dist[a] <= k->c.dist[b] ? a : b;
    face other;
    if (!face_at(k, n, &s.fa) || !face_at(k, n == a ? b : a, &other))
        return false;
    if (other.side == s.fa.side && other.line == s.fa.line)
        return false; /* one line, too long a stretch: halve it instead */
    for (int end = 0; end < 2; end++) {
        const float xe = column_at(k, &s.fa, (float)end);
        if (!(xe > (float)a + 1.0f && xe < (float)b - 1.0f))
            continue;
        /* c: the first column past K, seen from n */
        const int c = n == a ? (int)xe + 1 : (int)xe;
        walk(k, c);
        const int lo = n == a ? a : c, hi = n == a ? c : b;
        /* the EDGE rule: c clear up to fa's line, which it meets beyond
         * K, less than a cell from n's hit */
        face_view fv;
        view_of(k, &s.fa, &fv);
        float perp;
        const float u = meet(&fv, cam_of(k, c), &perp);
        const float un = hit_along(k, n, s.fa.side) - (float)s.fa.cell;
        set_k(k, &s, s.fa.cell + end);
        s.kind = EDGE;
        if (perp > 0.0f && k->c.dist[c] > perp * 1.0001f &&
            (u - s.k) * s.sign < 0.0f && fabsf(u - un) < 0.998f)
            fill_line(k, lo, hi, &s);
        else
            refine(k, lo, hi, depth + 1);
        if (n == a)
            refine(k, c, b, depth + 1);
        else
            refine(k, a, c, depth + 1);
        return true;
    }
    return false;
}

/* Columns strictly between a and b, whose rays are known. */
static void refine(const caster *k, int a, int b, int depth)
{
    if (b - a < 2)
        return;
    span s;
    if (span_of(k, a, b, &s)) {
        fill_line(k, a, b, &s);
        return;
    }
    if (depth >= RAY_REFINE_DEPTH) {
        for (int x = a + 1; x < b; x++)
            walk(k, x);
        return;
    }
    if (b - a > 3 && split_at_edge(k, a, b, depth))
        return;
    int m = (a + b) / 2;
    walk(k, m);
    refine(k, a, m, depth + 1);
    refine(k, m, b, depth + 1);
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
    caster k = {st,         v,         c, 1.0f / (float)w, v->half_h - 0.5f,
                (int)st->cam_x, (int)st->cam_y, c.stack_x, c.stack_h};
    walk(&k, 0);
    int gap = CAST_STRIDE;
    for (int a = 0; a < w - 1;) {
        const int b = a + gap < w - 1 ? a + gap : w - 1;
        walk(&k, b);
        span s;
        if (span_of(&k, a, b, &s)) {
            fill_line(&k, a, b, &s);
            /* the next gap: as wide as should put the hits 0.9 cells
             * apart on a wall that goes on the same way */
            const float g = (float)(b - a) * 0.9f / s.ab;
            gap = g < (float)CAST_MIN   ? CAST_MIN
                  : g > (float)CAST_MAX ? CAST_MAX
                                        : (int)g;
        } else {
            refine(&k, a, b, 0);
            gap = CAST_STRIDE;
        }
        a = b;
    }
}
