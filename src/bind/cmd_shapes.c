/* cmd_shapes.c - RBOX, TRIANGLE and the array forms of PIXEL, RBOX and
 * TRIANGLE: argument parsing as the firmware does it (an argument is a
 * whole array NAME() or a single value), range checks, drawing left to
 * gfx. */
#include "bind_int.h"

#include <math.h>
#include <stdlib.h>

#define RGB_MAX 0xFFFFFF

/* One argument that may be a whole numeric array or a single value. */
typedef struct vec {
    bool is_array;
    bas_array arr;
    int64_t value;
} vec;

/* Argument i as a vec; returns its element count (1 for a value). String
 * arrays raise `Expected a number`. A single value is read with `lo`..`hi`
 * checks (coordinates: saturated instead). */
static size_t vec_arg(bas_vm *vm, bas_args *a, int i, vec *v, bool coord,
                      int64_t lo, int64_t hi)
{
    v->is_array = bas_arg_array(a, i, &v->arr) != 0;
    if (v->is_array) {
        if (v->arr.type == BAS_STRING)
            bas_error(vm, "Expected a number");
        return v->arr.count;
    }
    v->value = coord ? bind_arg_coord(a, i) : bas_arg_int(a, i, lo, hi);
    return 1;
}

/* Element k: integers as they are, floats truncated towards zero (the
 * firmware's (int) cast), both held within +-BIND_COORD_MAX so they clip
 * like any coordinate. */
static int64_t vec_at(const vec *v, size_t k)
{
    if (!v->is_array)
        return v->value;
    if (v->arr.type == BAS_INTEGER)
        return bind_coord_clip(v->arr.ints[k]);
    double f = v->arr.floats[k];
    if (!(f == f))
        return 0;
    if (f > BIND_COORD_MAX)
        return BIND_COORD_MAX;
    if (f < -BIND_COORD_MAX)
        return -BIND_COORD_MAX;
    return (int64_t)f;
}

/* A colour (or width) array: every element is checked against lo..hi
 * before anything is drawn, as the firmware does. */
static void vec_check(bas_vm *vm, const vec *v, int64_t lo, int64_t hi)
{
    if (!v->is_array)
        return;
    for (size_t k = 0; k < v->arr.count; k++) {
        int64_t c = v->arr.type == BAS_INTEGER ? v->arr.ints[k]
                                               : (int64_t)v->arr.floats[k];
        if (c < lo || c > hi)
            bas_error(vm, "%lld is invalid (valid is %lld to %lld)",
                      (long long)c, (long long)lo, (long long)hi);
    }
}

static size_t min_n(size_t n, size_t m)
{
    return m > 1 && m < n ? m : n;
}

/* PIXEL x, y [, c] and PIXEL x(), y() [, c()] */
void bind_cmd_pixel(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ud;
    gfx_state *gs = &b->gfx;
    bas_arg_check(a, 2, 3);
    bas_array probe;
    if (!bas_arg_array(a, 0, &probe)) {
        int x = bind_arg_coord(a, 0);
        int y = bind_arg_coord(a, 1);
        gfx_pixel(gs, x, y, bind_arg_colour(a, 2, -1, RGB_MAX, gs->fg));
        return;
    }
    vec vx, vy, vc;
    size_t n = vec_arg(vm, a, 0, &vx, true, 0, 0);
    size_t ny = vec_arg(vm, a, 1, &vy, true, 0, 0);
    if (ny < n) /* [compat] the firmware takes y's count and reads past x */
        n = ny;
    vc.is_array = false;
    vc.value = gs->fg;
    if (bas_arg_present(a, 2)) {
        size_t nc = vec_arg(vm, a, 2, &vc, false, 0, RGB_MAX);
        vec_check(vm, &vc, 0, RGB_MAX);
        n = min_n(n, nc);
    }
    int lx = gs->last_x, ly = gs->last_y;
    for (size_t k = 0; k < n; k++)
        gfx_pixel(gs, (int)vec_at(&vx, k), (int)vec_at(&vy, k),
                  (int32_t)vec_at(&vc, k));
    gs->last_x = lx; /* the array form leaves the graphics position */
    gs->last_y = ly;
}

/* RBOX x, y, w, h [, r [, c [, fill]]] and the array form */
static void cmd_rbox(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_arg_check(a, 4, 7);
    bas_array probe;
    if (!bas_arg_array(a, 0, &probe)) {
        int x = bind_arg_coord(a, 0), y = bind_arg_coord(a, 1);
        int w = bind_arg_coord(a, 2), h = bind_arg_coord(a, 3);
        int r = (int)bind_arg_int_or(a, 4, 0, 100, 10);
        int32_t c = bind_arg_colour(a, 5, 0, RGB_MAX, gs->fg);
        int32_t f = bind_arg_colour(a, 6, -1, RGB_MAX, -1);
        bind_gfx_check(vm, gfx_rbox(gs, x, y, w, h, r, c, f));
        return;
    }
    /* [compat] as the firmware: in the array form the radius defaults to
     * 1 and the fill to 0 (black), and a single fill value must be 0 or
     * more */
    vec vx, vy, vw, vh, vr, vc, vf;
    size_t n = vec_arg(vm, a, 0, &vx, true, 0, 0);
    size_t m;
    m = vec_arg(vm, a, 1, &vy, true, 0, 0);
    n = m < n ? m : n;
    m = vec_arg(vm, a, 2, &vw, true, 0, 0);
    n = m < n ? m : n;
    m = vec_arg(vm, a, 3, &vh, true, 0, 0);
    n = m < n ? m : n;
    vr = (vec){.is_array = false, .value = 1};
    vc = (vec){.is_array = false, .value = gs->fg};
    vf = (vec){.is_array = false, .value = 0};
    if (bas_arg_present(a, 4)) {
        n = min_n(n, vec_arg(vm, a, 4, &vr, false, 0, 100));
        vec_check(vm, &vr, 0, 100);
    }
    if (bas_arg_present(a, 5)) {
        n = min_n(n, vec_arg(vm, a, 5, &vc, false, 0, RGB_MAX));
        vec_check(vm, &vc, 0, RGB_MAX);
    }
    if (bas_arg_present(a, 6)) {
        n = min_n(n, vec_arg(vm, a, 6, &vf, false, 0, RGB_MAX));
        vec_check(vm, &vf, -1, RGB_MAX);
    }
    for (size_t k = 0; k < n; k++)
        bind_gfx_check(vm, gfx_rbox(gs, (int)vec_at(&vx, k), (int)vec_at(&vy, k),
                                    (int)vec_at(&vw, k), (int)vec_at(&vh, k),
                                    (int)vec_at(&vr, k), (int32_t)vec_at(&vc, k),
                                    (int32_t)vec_at(&vf, k)));
}

/* TRIANGLE x1, y1, x2, y2, x3, y3 [, c [, fill]] and the array form, which
 * stops at a triangle whose six coordinates are all -1 */
static void cmd_triangle(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ud;
    gfx_state *gs = &b->gfx;
    if (bas_arg_word(a, "SAVE")) { /* TRIANGLE SAVE [#]n, x1, y1, x2, y2, x3, y3 */
        if (bas_arg_count(a) != 7)
            bas_error(vm, "Invalid syntax");
        int n = (int)bas_arg_int(a, 0, 1, GFX_BLITS);
        int p[6];
        for (int i = 0; i < 6; i++)
            p[i] = bind_arg_coord(a, i + 1);
        gfx_status st = gfx_triangle_save(&b->blits, gs, n, p[0], p[1], p[2], p[3], p[4], p[5]);
        if (st == GFX_ERR_SPRITE_IN_USE)
            bas_error(vm, "Buffer in use");
        bind_gfx_check(vm, st);
        return;
    }
    if (bas_arg_word(a, "RESTORE")) { /* TRIANGLE RESTORE [#]n */
        bas_arg_check(a, 1, 1);
        gfx_status st = gfx_triangle_restore(&b->blits, gs, (int)bas_arg_int(a, 0, 1, GFX_BLITS));
        if (st == GFX_ERR_BAD_BUFFER)
            bas_error(vm, "Invalid buffer for restore");
        bind_gfx_check(vm, st);
        return;
    }
    bas_arg_check(a, 6, 8);
    vec v[6], vc, vf;
    size_t n = SIZE_MAX;
    bas_array probe;
    bool arrays = bas_arg_array(a, 0, &probe) != 0;
    for (int i = 0; i < 6; i++) {
        size_t m = vec_arg(vm, a, i, &v[i], true, 0, 0);
        if (m < n)
            n = m;
    }
    vc = (vec){.is_array = false, .value = gs->fg};
    vf = (vec){.is_array = false, .value = -1};
    if (bas_arg_present(a, 6)) {
        size_t m = vec_arg(vm, a, 6, &vc, false, 0, RGB_MAX);
        vec_check(vm, &vc, 0, RGB_MAX);
        n = min_n(n, m);
    }
    if (bas_arg_present(a, 7)) {
        size_t m = vec_arg(vm, a, 7, &vf, false, -1, RGB_MAX);
        vec_check(vm, &vf, -1, RGB_MAX);
        n = min_n(n, m);
    }
    for (size_t k = 0; k < n; k++) {
        int p[6];
        bool all_minus_one = true;
        for (int i = 0; i < 6; i++) {
            p[i] = (int)vec_at(&v[i], k);
            all_minus_one = all_minus_one && p[i] == -1;
        }
        if (arrays && all_minus_one)
            break;
        bind_gfx_check(vm, gfx_triangle(gs, p[0], p[1], p[2], p[3], p[4], p[5],
                                        (int32_t)vec_at(&vc, k),
                                        (int32_t)vec_at(&vf, k)));
    }
}


/* The firmware's angle normalisation: whole degrees 0..359. */
static int norm_angle(bas_vm *vm, double a)
{
    if (!(a == a) || a > 2e18 || a < -2e18)
        bas_error(vm, "Number too large");
    long long d = (long long)a % 360; /* the int conversion truncates */
    return (int)(d < 0 ? d + 360 : d);
}

/* ARC x, y, r1, [r2], a1, a2 [, c] */
static void cmd_arc(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_arg_check(a, 6, 7);
    int x = bind_arg_coord(a, 0), y = bind_arg_coord(a, 1);
    int r1 = bind_arg_coord(a, 2), r2;
    if (bas_arg_present(a, 3)) {
        r2 = bind_arg_coord(a, 3);
    } else { /* a one-pixel arc just inside r1 */
        r2 = r1;
        r1--;
    }
    if (r2 < r1)
        bas_error(vm, "Inner radius < outer");
    int a1 = norm_angle(vm, bas_arg_float(a, 4));
    int a2 = norm_angle(vm, bas_arg_float(a, 5));
    if (a1 == a2)
        bas_error(vm, "Radials");
    int32_t c = bind_arg_colour(a, 6, 0, RGB_MAX, gs->fg);
    bind_gfx_check(vm, gfx_arc(gs, x, y, r1, r2, a1, a2, c));
}

/* Element k of a numeric array as a float (the firmware's TFLOAT). */
static float vec_float(const vec *v, size_t k)
{
    if (!v->is_array)
        return (float)v->value;
    return v->arr.type == BAS_INTEGER ? (float)v->arr.ints[k]
                                      : (float)v->arr.floats[k];
}

/* One polygon of `count` corners starting at element `first`. */
static void polygon_one(bas_vm *vm, gfx_state *gs, const vec *vx,
                        const vec *vy, size_t first, int count, bool filled,
                        bool close, int32_t c, int32_t f)
{
    if (filled) {
        float *px = malloc(2 * (size_t)count * sizeof(float));
        if (!px)
            bas_error(vm, "Not enough memory");
        for (int i = 0; i < count; i++) {
            px[i] = vec_float(vx, first + (size_t)i);
            px[count + i] = vec_float(vy, first + (size_t)i);
        }
        gfx_status s = gfx_polygon_fill(gs, px, px + count, count, c, f);
        free(px);
        bind_gfx_check(vm, s);
        return;
    }
    int lx = gs->last_x, ly = gs->last_y;
    for (int i = 0; i < count - (close ? 0 : 1); i++) {
        size_t j = first + (size_t)(i + 1 < count ? i + 1 : 0);
        size_t k = first + (size_t)i;
        bind_gfx_check(vm, gfx_line(gs, (int)vec_at(vx, k), (int)vec_at(vy, k),
                                    (int)vec_at(vx, j), (int)vec_at(vy, j), 1, c));
    }
    gs->last_x = lx; /* DrawLine leaves the graphics position alone */
    gs->last_y = ly;
}

/* POLYGON n, x(), y() [, c [, fill]] and POLYGON n(), x(), y() [, c() [,
 * fill()]] (several polygons, their corner counts in n(), ending at a 0) */
static void cmd_polygon(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_arg_check(a, 3, 5);
    vec vn, vx, vy, vc, vf;
    size_t nn = vec_arg(vm, a, 0, &vn, false, INT64_MIN, INT64_MAX);
    bool filled = bas_arg_present(a, 4);
    if (nn == 1) {
        int64_t count = vec_at(&vn, 0);
        if ((count < 3 || count > 9999) && count != 0)
            bas_error(vm, "Invalid number of vertices");
        size_t nx = vec_arg(vm, a, 1, &vx, true, 0, 0);
        if (count == 0)
            count = (int64_t)nx;
        if (nx < (size_t)count)
            bas_error(vm, "X Dimensions %d", (int)nx);
        size_t ny = vec_arg(vm, a, 2, &vy, true, 0, 0);
        if (ny < (size_t)count)
            bas_error(vm, "Y Dimensions %d", (int)ny);
        int32_t c = bind_arg_colour(a, 3, 0, RGB_MAX, gs->fg);
        int32_t f = filled ? bind_arg_colour(a, 4, 0, RGB_MAX, 0) : -1;
        polygon_one(vm, gs, &vx, &vy, 0, (int)count, filled, true, c, f);
        return;
    }
    size_t polys = 0, total = 0;
    for (; polys < nn; polys++) {
        int64_t k = vec_at(&vn, polys);
        if (k == 0)
            break;
        total += (size_t)(k > 0 ? k : 0);
        if (k < 3 || k > 9999)
            bas_error(vm, "Invalid number of vertices, polygon %d", (int)polys);
    }
    size_t nx = vec_arg(vm, a, 1, &vx, true, 0, 0);
    if (nx < total)
        bas_error(vm, "X Dimensions %d", (int)nx);
    size_t ny = vec_arg(vm, a, 2, &vy, true, 0, 0);
    if (ny < total)
        bas_error(vm, "Y Dimensions %d", (int)ny);
    vc = (vec){.is_array = false, .value = gs->fg};
    vf = (vec){.is_array = false, .value = 0};
    if (bas_arg_present(a, 3)) {
        size_t m = vec_arg(vm, a, 3, &vc, false, 0, RGB_MAX);
        if (m > 1 && m < polys)
            bas_error(vm, "Foreground colour Dimensions");
        vec_check(vm, &vc, 0, RGB_MAX);
    }
    if (filled) {
        size_t m = vec_arg(vm, a, 4, &vf, false, 0, RGB_MAX);
        if (m > 1 && m < polys)
            bas_error(vm, "Background colour Dimensions");
        vec_check(vm, &vf, 0, RGB_MAX);
    }
    size_t first = 0;
    for (size_t i = 0; i < polys; i++) {
        int count = (int)vec_at(&vn, i);
        polygon_one(vm, gs, &vx, &vy, first, count, filled, true,
                    (int32_t)vec_at(&vc, i), (int32_t)vec_at(&vf, i));
        first += (size_t)count;
    }
}

/* LINE GRAPH x(), y() [, c [, fill]]: the firmware runs it as POLYGON 0,
 * x(), y(), ... without the closing line (a fill closes it). */
bool bind_line_graph(bas_vm *vm, bas_args *a, void *ud)
{
    if (!bas_arg_word(a, "GRAPH"))
        return false;
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_arg_check(a, 2, 4);
    vec vx, vy;
    size_t nx = vec_arg(vm, a, 0, &vx, true, 0, 0);
    size_t ny = vec_arg(vm, a, 1, &vy, true, 0, 0);
    if (ny < nx)
        bas_error(vm, "Y Dimensions %d", (int)ny);
    int32_t c = bind_arg_colour(a, 2, 0, RGB_MAX, gs->fg);
    bool filled = bas_arg_present(a, 3);
    int32_t f = filled ? bind_arg_colour(a, 3, 0, RGB_MAX, 0) : -1;
    if (filled && nx < 3) /* [compat] the device reads corners that are not there */
        bas_error(vm, "Invalid number of vertices");
    if (nx > INT32_MAX)
        bas_error(vm, "Not enough memory");
    polygon_one(vm, gs, &vx, &vy, 0, (int)nx, filled, false, c, f);
    return true;
}

/* A width/colour argument of an array form: absent -> dflt; a single
 * value checked lo..hi; an array, every element checked against
 * elo..ehi (the firmware's error 26 text uses its own bounds). */
static void vec_opt(bas_vm *vm, bas_args *a, int i, vec *v, int64_t dflt,
                    int64_t lo, int64_t hi, int64_t elo, int64_t ehi,
                    int64_t tlo, int64_t thi, size_t *n)
{
    *v = (vec){.is_array = false, .value = dflt};
    if (!bas_arg_present(a, i))
        return;
    size_t m = vec_arg(vm, a, i, v, false, lo, hi);
    if (v->is_array) {
        for (size_t k = 0; k < v->arr.count; k++) {
            int64_t e = v->arr.type == BAS_INTEGER ? v->arr.ints[k]
                                                   : (int64_t)v->arr.floats[k];
            if (e < elo || e > ehi)
                bas_error(vm, "%lld is invalid (valid is %lld to %lld)",
                          (long long)e, (long long)tlo, (long long)thi);
        }
    }
    *n = min_n(*n, m);
}

/* CIRCLE x(), y(), r() [, lw() [, aspect() [, c() [, fill()]]]]: returns
 * false when the first argument is not an array (the single form). */
bool bind_circle_arrays(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_array probe;
    if (!bas_arg_array(a, 0, &probe))
        return false;
    bas_arg_check(a, 3, 7);
    vec vx, vy, vr, vw, va, vc, vf;
    /* [compat] the firmware takes r's count and reads past shorter x, y */
    size_t n = vec_arg(vm, a, 0, &vx, true, 0, 0);
    size_t m = vec_arg(vm, a, 1, &vy, true, 0, 0);
    if (m < n)
        n = m;
    m = vec_arg(vm, a, 2, &vr, true, 0, 0);
    if (m < n)
        n = m;
    vec_opt(vm, a, 3, &vw, 1, 0, 100, 0, 100, 0, 100, &n);
    double asp1 = 1.0;
    va = (vec){.is_array = false};
    if (bas_arg_present(a, 4)) {
        va.is_array = bas_arg_array(a, 4, &va.arr) != 0;
        if (va.is_array) {
            if (va.arr.type == BAS_STRING)
                bas_error(vm, "Expected a number");
            n = min_n(n, va.arr.count);
        } else {
            asp1 = bas_arg_float(a, 4);
        }
    }
    vec_opt(vm, a, 5, &vc, gs->fg, 0, RGB_MAX, 0, RGB_MAX, 0, RGB_MAX, &n);
    vec_opt(vm, a, 6, &vf, -1, -1, RGB_MAX, -1, RGB_MAX, -1, RGB_MAX, &n);
    for (size_t k = 0; k < n; k++) {
        double asp = asp1;
        if (va.is_array)
            asp = va.arr.type == BAS_INTEGER ? (double)va.arr.ints[k] : va.arr.floats[k];
        if (!isfinite(asp))
            bas_error(vm, "Number out of bounds");
        /* [compat] the array form draws radius r - 1, as the firmware */
        bind_gfx_check(vm, gfx_circle(gs, (int)vec_at(&vx, k), (int)vec_at(&vy, k),
                                      (int)vec_at(&vr, k) - 1, (int)vec_at(&vw, k),
                                      asp, (int32_t)vec_at(&vc, k),
                                      (int32_t)vec_at(&vf, k)));
    }
    return true;
}

/* LINE x1(), y1(), x2(), y2() [, lw() [, c()]] */
bool bind_line_arrays(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_array probe;
    if (!bas_arg_array(a, 0, &probe))
        return false;
    if (bas_arg_count(a) < 4)
        bas_error(vm, "Argument count");
    bas_arg_check(a, 4, 6);
    vec v[4], vw, vc;
    size_t n = SIZE_MAX;
    for (int i = 0; i < 4; i++) {
        size_t m = vec_arg(vm, a, i, &v[i], true, 0, 0);
        if (m < n)
            n = m;
    }
    vec_opt(vm, a, 4, &vw, 1, -100, 100, -100, 100, 0, 100, &n);
    vec_opt(vm, a, 5, &vc, gs->fg, 0, RGB_MAX, 0, RGB_MAX, 0, RGB_MAX, &n);
    int lx = gs->last_x, ly = gs->last_y;
    for (size_t k = 0; k < n; k++) {
        int w = (int)vec_at(&vw, k);
        if (w)
            bind_gfx_check(vm, gfx_line(gs, (int)vec_at(&v[0], k), (int)vec_at(&v[1], k),
                                        (int)vec_at(&v[2], k), (int)vec_at(&v[3], k), w,
                                        (int32_t)vec_at(&vc, k)));
    }
    gs->last_x = lx;
    gs->last_y = ly;
    return true;
}

/* BOX x(), y(), w(), h() [, lw() [, c() [, fill()]]] */
bool bind_box_arrays(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_array probe;
    if (!bas_arg_array(a, 0, &probe))
        return false;
    bas_arg_check(a, 4, 7);
    vec vx, vy, vw, vh, vl, vc, vf;
    size_t n = vec_arg(vm, a, 0, &vx, true, 0, 0);
    size_t ny = vec_arg(vm, a, 1, &vy, true, 0, 0);
    if (ny < n)
        n = ny;
    size_t m = vec_arg(vm, a, 2, &vw, false, 1, gs->hres);
    if (vw.is_array)
        for (size_t k = 0; k < vw.arr.count; k++) {
            int64_t e = vw.arr.type == BAS_INTEGER ? vw.arr.ints[k] : (int64_t)vw.arr.floats[k];
            if (e < 1 || e > gs->hres)
                bas_error(vm, "Width %lld is invalid (valid is 1 to %d)", (long long)e, gs->hres);
        }
    n = min_n(n, m);
    m = vec_arg(vm, a, 3, &vh, false, 1, gs->vres);
    if (vh.is_array)
        for (size_t k = 0; k < vh.arr.count; k++) {
            int64_t e = vh.arr.type == BAS_INTEGER ? vh.arr.ints[k] : (int64_t)vh.arr.floats[k];
            if (e < 1 || e > gs->vres)
                bas_error(vm, "Height %lld is invalid (valid is 1 to %d)", (long long)e, gs->vres);
        }
    n = min_n(n, m);
    vec_opt(vm, a, 4, &vl, 1, 0, 100, 0, 100, 0, 100, &n);
    vec_opt(vm, a, 5, &vc, gs->fg, 0, RGB_MAX, 0, RGB_MAX, 0, RGB_MAX, &n);
    /* [compat] a single fill must be 0 or more here, as the firmware */
    vec_opt(vm, a, 6, &vf, -1, 0, RGB_MAX, -1, RGB_MAX, -1, RGB_MAX, &n);
    for (size_t k = 0; k < n; k++)
        bind_gfx_check(vm, gfx_box(gs, (int)vec_at(&vx, k), (int)vec_at(&vy, k),
                                   (int)vec_at(&vw, k), (int)vec_at(&vh, k),
                                   (int)vec_at(&vl, k), (int32_t)vec_at(&vc, k),
                                   (int32_t)vec_at(&vf, k)));
    return true;
}

int bind_shapes_register(bind_ctx *b, bas_vm *vm)
{
    if (bas_add_command(vm, "RBOX", cmd_rbox, b) ||
        bas_add_command(vm, "TRIANGLE", cmd_triangle, b) ||
        bas_add_command(vm, "ARC", cmd_arc, b) ||
        bas_add_command(vm, "POLYGON", cmd_polygon, b))
        return -1;
    return 0;
}

/* A plotted y: integers as they are, floats truncated as the firmware's
 * (int) cast, then held on the screen's rows. */
static int plot_y(const bas_array *ya, size_t k, int vres)
{
    double v = ya->type == BAS_INTEGER ? (double)ya->ints[k] : ya->floats[k];
    if (!(v == v) || v < 0)
        return 0;
    return v >= vres ? vres - 1 : (int)v;
}

bool bind_line_plot(bas_vm *vm, bas_args *a, void *ud)
{
    if (!bas_arg_word(a, "PLOT"))
        return false;
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_arg_check(a, 1, 7);
    bas_array ya;
    if (!bas_arg_array(a, 0, &ya) || ya.count < 2)
        bas_error(vm, "Argument 1 is not an array");
    if (ya.type == BAS_STRING)
        bas_error(vm, "Expected a number");
    int64_t n = (int64_t)ya.count, hres = gs->hres;
    int64_t segs = bas_arg_present(a, 1) ? bas_arg_int(a, 1, 1, hres - 1) : n;
    if (segs > n)
        segs = n;
    int64_t xs = bind_arg_int_or(a, 2, 0, hres - 1, 0);
    int64_t xinc = bind_arg_int_or(a, 3, 1, hres - 1, 1);
    int64_t ys = bind_arg_int_or(a, 4, ya.base, n - 2 + ya.base, ya.base);
    int64_t yinc = bind_arg_int_or(a, 5, 1, n - 1, 1);
    int32_t c = bind_arg_colour(a, 6, 0, RGB_MAX, gs->fg);
    /* the firmware's loop: its index bound is the segment count, not the
     * array's size, and points past the right edge end the plot */
    int lx = gs->last_x, ly = gs->last_y;
    int64_t y = ys - ya.base;
    for (int64_t i = 0; i < segs - 1; i++) {
        if (y >= segs || y + yinc >= segs)
            break;
        int64_t x1 = xs + i * xinc, x2 = xs + (i + 1) * xinc;
        if (x1 >= hres)
            break;
        if (x2 >= hres)
            x2 = hres - 1;
        bind_gfx_check(vm, gfx_line(gs, (int)x1, plot_y(&ya, (size_t)y, gs->vres), (int)x2,
                                    plot_y(&ya, (size_t)(y + yinc), gs->vres), 1, c));
        y += yinc;
    }
    gs->last_x = lx;
    gs->last_y = ly;
    return true;
}
