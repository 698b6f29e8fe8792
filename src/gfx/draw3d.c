/* draw3d.c - the DRAW3D engine (gfx_draw3d.h). Every computation is in
 * float in the order the firmware makes it, so a vertex projects to the
 * pixel it does on the device; float-to-int conversions saturate as the
 * RP2350's do (NaN 0) before the firmware's 16-bit coordinate wrap, so
 * no value is undefined here. */
#include "gfx_draw3d.h"
#include "internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void gfx_3d_init(gfx_3d *t, const ray_alloc *mem)
{
    memset(t, 0, sizeof *t);
    t->mem = gfx_mem_hooks(mem);
}

void gfx_3d_free(gfx_3d *t, int n)
{
    gfx_3dobj *o = t->obj[n];
    if (!o)
        return;
    void *blocks[] = {o->qv, o->rv, o->qc, o->rc, o->fcount, o->fstart, o->fvert,
                      o->line, o->fill, o->flags, o->dots, o->depth, o->order, o->normals};
    for (size_t i = 0; i < sizeof blocks / sizeof blocks[0]; i++)
        if (blocks[i])
            t->mem.release(t->mem.ctx, blocks[i]);
    t->mem.release(t->mem.ctx, o);
    t->obj[n] = NULL;
}

void gfx_3d_close_all(gfx_3d *t)
{
    if (!t->mem.release)
        return;
    for (int n = 1; n <= GFX_3D_OBJECTS; n++)
        gfx_3d_free(t, n);
    memset(t->cam, 0, sizeof t->cam);
}

/* ---- numbers as the device makes them ------------------------------------ */

/* float -> int32 as the Cortex-M33's VCVT: saturating, NaN 0 */
static int32_t f2i(float v)
{
    if (v != v)
        return 0;
    if (v >= 2147483647.0f)
        return 2147483647;
    if (v <= -2147483648.0f)
        return (-2147483647 - 1);
    return (int32_t)v;
}

/* the firmware's short screen coordinates: the low 16 bits of that */
static int16_t f2s(float v)
{
    return (int16_t)(uint16_t)(uint32_t)f2i(v);
}

/* double -> float as the device's: beyond the float range an infinity
 * (made explicitly, so the conversion is never out of range) */
float gfx_3d_float(double v)
{
    if (v > 3.4028234663852886e38)
        return INFINITY;
    if (v < -3.4028234663852886e38)
        return -INFINITY;
    return (float)v;
}

static void qmul(const gfx_quat *a, const gfx_quat *b, gfx_quat *n)
{
    n->w = a->w * b->w - a->x * b->x - a->y * b->y - a->z * b->z;
    n->x = a->w * b->x + a->x * b->w + a->y * b->z - a->z * b->y;
    n->y = a->w * b->y - a->x * b->z + a->y * b->w + a->z * b->x;
    n->z = a->w * b->z + a->x * b->y - a->y * b->x + a->z * b->w;
    n->m = a->m * b->m;
}

/* q v q^-1 with the conjugate as the inverse (q is meant to be a unit) */
static void qrot(const gfx_quat *q, const gfx_quat *v, gfx_quat *out)
{
    gfx_quat tmp, inv = {q->w, -q->x, -q->y, -q->z, q->m};
    qmul(q, v, &tmp);
    qmul(&tmp, &inv, out);
}

static void unit(gfx_vec3 *v)
{
    float n = sqrtf(v->x * v->x + v->y * v->y + v->z * v->z);
    v->x /= n;
    v->y /= n;
    v->z /= n;
}

/* ---- CREATE -------------------------------------------------------------- */

static void *grab(gfx_3d *t, size_t n, size_t size, bool *ok)
{
    void *p = t->mem.alloc(t->mem.ctx, n ? n * size : 1);
    if (!p)
        *ok = false;
    else
        memset(p, 0, n ? n * size : 1);
    return p;
}

gfx_3d_err gfx_3d_create(gfx_3d *t, int n, int nv, int nf, int cam, const double *xyz,
                         const int64_t *fcount, const int64_t *faces, const int64_t *colours,
                         int ncol, const int64_t *line, const int64_t *fill, int base,
                         uint32_t default_line, int *which)
{
    /* faces first, so nothing is allocated for an object that is refused */
    long long tot = 0;
    int vmax = 0;
    for (int f = 0; f < nf; f++) {
        if (fcount[f] < 3) {
            *which = f + base;
            return GFX_3D_FACE_SHORT;
        }
        if (fcount[f] > GFX_3D_FACE_MAX) {
            *which = f + base;
            return GFX_3D_FACE_LONG;
        }
        if (fcount[f] > vmax)
            vmax = (int)fcount[f];
        tot += fcount[f];
    }
    for (long long i = 0; i < tot; i++)
        if (faces[i] < 0 || faces[i] >= nv) {
            *which = (int)(faces[i] < -2147483647 ? -2147483647
                           : faces[i] > 2147483647 ? 2147483647 : faces[i]);
            return GFX_3D_VERTEX_INDEX;
        }
    for (int f = 0; f < nf; f++) {
        if (line && (line[f] - base >= ncol || line[f] - base < 0)) {
            *which = (int)(line[f] - base);
            return GFX_3D_EDGE_INDEX;
        }
        if (fill && (fill[f] - base >= ncol || fill[f] - base < 0)) {
            *which = (int)(fill[f] - base);
            return GFX_3D_FILL_INDEX;
        }
    }
    if (tot > 65535)
        return GFX_3D_NO_MEMORY; /* the firmware's 16-bit face table */
    bool ok = true;
    gfx_3dobj *o = grab(t, 1, sizeof *o, &ok);
    if (!o)
        return GFX_3D_NO_MEMORY;
    t->obj[n] = o;
    o->nv = nv;
    o->nf = nf;
    o->camera = cam;
    o->tot = (int)tot;
    o->vmax = vmax;
    o->qv = grab(t, (size_t)nv, sizeof *o->qv, &ok);
    o->rv = grab(t, (size_t)nv, sizeof *o->rv, &ok);
    o->qc = grab(t, (size_t)nf, sizeof *o->qc, &ok);
    o->rc = grab(t, (size_t)nf, sizeof *o->rc, &ok);
    o->fcount = grab(t, (size_t)nf, sizeof *o->fcount, &ok);
    o->fstart = grab(t, (size_t)nf, sizeof *o->fstart, &ok);
    o->fvert = grab(t, (size_t)tot, sizeof *o->fvert, &ok);
    o->line = grab(t, (size_t)nf, sizeof *o->line, &ok);
    o->fill = grab(t, (size_t)nf, sizeof *o->fill, &ok);
    o->flags = grab(t, (size_t)nf, sizeof *o->flags, &ok);
    o->dots = grab(t, (size_t)nf, sizeof *o->dots, &ok);
    o->depth = grab(t, (size_t)nf, sizeof *o->depth, &ok);
    o->order = grab(t, (size_t)nf, sizeof *o->order, &ok);
    o->normals = grab(t, (size_t)nf, sizeof *o->normals, &ok);
    if (!ok) {
        gfx_3d_free(t, n);
        return GFX_3D_NO_MEMORY;
    }
    o->cur_x = o->cur_y = o->cur_z = -32767;
    o->xmin = o->ymin = GFX_3D_NO_BOX;
    o->xmax = o->ymax = -32767;
    for (int v = 0; v < nv; v++) {
        gfx_quat *q = &o->qv[v];
        q->x = gfx_3d_float(xyz[3 * v]);
        q->y = gfx_3d_float(xyz[3 * v + 1]);
        q->z = gfx_3d_float(xyz[3 * v + 2]);
        float m = 0.0f;
        m += q->x * q->x;
        m += q->y * q->y;
        m += q->z * q->z;
        if (m != 0.0f) {
            m = (float)sqrt((double)m);
            q->x /= m;
            q->y /= m;
            q->z /= m;
            q->m = m;
        } else {
            q->x = q->y = q->z = 0.0f;
            q->m = 1.0f;
        }
        q->w = 0.0f;
        o->rv[v] = *q;
    }
    int at = 0;
    for (int f = 0; f < nf; f++) {
        o->fcount[f] = (uint16_t)fcount[f];
        o->fstart[f] = (uint16_t)at;
        at += (int)fcount[f];
    }
    for (int i = 0; i < o->tot; i++)
        o->fvert[i] = (uint16_t)faces[i];
    for (int f = 0; f < nf; f++) {
        o->line[f] = line ? (uint32_t)colours[line[f] - base] : default_line;
        o->fill[f] = fill ? (uint32_t)colours[fill[f] - base] : GFX_3D_NO_FILL;
        float x = 0, y = 0, z = 0;
        for (int v = 0; v < o->fcount[f]; v++) {
            const gfx_quat *q = &o->qv[o->fvert[o->fstart[f] + v]];
            float m = q->m;
            x += q->x * m;
            y += q->y * m;
            z += q->z * m;
        }
        x /= (float)o->fcount[f];
        y /= (float)o->fcount[f];
        z /= (float)o->fcount[f];
        float scale = (float)sqrt((double)(x * x + y * y + z * z));
        gfx_quat *c = &o->qc[f];
        c->x = x / scale;
        c->y = y / scale;
        c->z = z / scale;
        c->m = scale;
        c->w = 0.0f;
        o->rc[f] = *c;
    }
    return GFX_3D_OK;
}

void gfx_3d_rotate(gfx_3d *t, int n, const gfx_quat *q)
{
    gfx_3dobj *o = t->obj[n];
    for (int v = 0; v < o->nv; v++)
        qrot(q, &o->qv[v], &o->rv[v]);
    for (int f = 0; f < o->nf; f++)
        qrot(q, &o->qc[f], &o->rc[f]);
}

void gfx_3d_reset(gfx_3d *t, int n)
{
    gfx_3dobj *o = t->obj[n];
    memcpy(o->qv, o->rv, (size_t)o->nv * sizeof *o->qv);
    memcpy(o->qc, o->rc, (size_t)o->nf * sizeof *o->qc);
}

/* ---- display --------------------------------------------------------------- */

static gfx_vec3 world(const gfx_3dobj *o, int vi, float x, float y, float z)
{
    const gfx_quat *q = &o->rv[vi];
    gfx_vec3 p = {q->x * q->m + x, q->y * q->m + y, q->z * q->m + z};
    return p;
}

static float sq_dist(const gfx_quat *q, float x, float y, float z, const gfx_camera *c)
{
    float m = q->m;
    float dz = q->z * m + z - c->z, dy = q->y * m + y - c->y, dx = q->x * m + x - c->x;
    return dz * dz + dy * dy + dx * dx;
}

/* the firmware's bubble sort: farthest first, equal depths keep their order */
static void depth_sort(float *d, int n, int *idx)
{
    bool swapped = true;
    for (int j = n; swapped; j--) {
        swapped = false;
        for (int i = 1; i < j; i++)
            if (d[i] > d[i - 1]) {
                float f = d[i];
                d[i] = d[i - 1];
                d[i - 1] = f;
                int k = idx[i];
                idx[i] = idx[i - 1];
                idx[i - 1] = k;
                swapped = true;
            }
    }
}

/* normals, dots, depths and the sorted order at (x, y, z); returns the
 * light direction the firmware lights every face with: that of the last
 * face's first point (its `lighting` is left from the loop's last pass) */
static gfx_vec3 faces_at(gfx_3dobj *o, const gfx_camera *c, float x, float y, float z,
                         int depthmode)
{
    gfx_vec3 lighting = {0, 0, 0};
    o->distance = 0.0f;
    for (int f = 0; f < o->nf; f++) {
        int vp = o->fstart[f];
        gfx_vec3 p1 = world(o, o->fvert[vp + 1], x, y, z);
        gfx_vec3 p2 = world(o, o->fvert[vp + 2], x, y, z);
        gfx_vec3 p3 = world(o, o->fvert[vp], x, y, z);
        gfx_vec3 u = {p2.x - p1.x, p2.y - p1.y, p2.z - p1.z};
        gfx_vec3 v = {p3.x - p1.x, p3.y - p1.y, p3.z - p1.z};
        gfx_vec3 *nm = &o->normals[f];
        nm->x = u.y * v.z - u.z * v.y;
        nm->y = u.z * v.x - u.x * v.z;
        nm->z = u.x * v.y - u.y * v.x;
        unit(nm);
        gfx_vec3 ray = {p1.x - c->x, p1.y - c->y, p1.z - c->z};
        unit(&ray);
        lighting.x = p1.x - o->light.x;
        lighting.y = p1.y - o->light.y;
        lighting.z = p1.z - o->light.z;
        unit(&lighting);
        o->dots[f] = ray.x * nm->x + ray.y * nm->y + ray.z * nm->z;
        if (depthmode == 0) {
            o->depth[f] = sq_dist(&o->rc[f], x, y, z, c);
        } else {
            float mx = -32767.0f;
            for (int k = 0; k < o->fcount[f]; k++) {
                float d = sq_dist(&o->rv[o->fvert[vp + k]], x, y, z, c);
                if (d > mx)
                    mx = d;
            }
            o->depth[f] = mx;
        }
        o->order[f] = f;
        o->distance += sqrtf(o->depth[f]);
    }
    o->distance /= (float)o->nf;
    depth_sort(o->depth, o->nf, o->order);
    return lighting;
}

typedef struct proj {
    int16_t x, y;
    float iz; /* 1 / depth, for the hidden-line depth buffer */
} proj;

static proj project(const gfx_camera *c, gfx_vec3 p, int w, int h)
{
    float at = p.x - c->x, bt = p.y - c->y, ct = p.z - c->z;
    if ((double)ct > -0.0005 && (double)ct < 0.0005)
        ct = (float)(ct < 0.0f ? -0.0005 : 0.0005);
    float t = -(p.z + -c->viewplane) / ct;
    proj r;
    r.x = f2s(p.x + roundf(at * t) + (float)(w >> 1) - c->x - c->panx);
    r.y = f2s((float)h - roundf(p.y + bt * t) - 1.0f);
    r.y = f2s((float)r.y - ((float)(h >> 1) - c->y - c->pany));
    if ((double)ct < 0.0005)
        ct = 0.0005f;
    r.iz = 1.0f / ct;
    return r;
}

static int32_t lit(uint32_t c, float ratio)
{
    int r = f2i(roundf((float)((c & 0xFF0000u) >> 16) * ratio));
    int g = f2i(roundf((float)((c & 0xFF00u) >> 8) * ratio));
    int b = f2i(roundf((float)(c & 0xFFu) * ratio));
    return (int32_t)(((uint32_t)r << 16) | ((uint32_t)g << 8) | (uint32_t)b);
}

/* The firmware's DrawPolygon for one face. */
static gfx_status draw_face(gfx_state *gs, const proj *p, int nvx, int32_t c, uint32_t fill)
{
    if (fill == GFX_3D_NO_FILL) {
        for (int i = 0; i < nvx; i++) {
            int j = i + 1 < nvx ? i + 1 : 0;
            gfx_line(gs, p[i].x, p[i].y, p[j].x, p[j].y, 1, c);
        }
        return GFX_OK;
    }
    int32_t f = (int32_t)fill;
    if (nvx == 3)
        return gfx_triangle(gs, p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y, c, f);
    if (nvx == 4) {
        gfx_status s = gfx_triangle(gs, p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y, f, f);
        if (s == GFX_OK)
            s = gfx_triangle(gs, p[0].x, p[0].y, p[2].x, p[2].y, p[3].x, p[3].y, f, f);
        if (s == GFX_OK && f != c) {
            gfx_line(gs, p[0].x, p[0].y, p[1].x, p[1].y, 1, c);
            gfx_line(gs, p[1].x, p[1].y, p[2].x, p[2].y, 1, c);
            gfx_line(gs, p[2].x, p[2].y, p[3].x, p[3].y, 1, c);
            gfx_line(gs, p[0].x, p[0].y, p[3].x, p[3].y, 1, c);
        }
        return s;
    }
    float xs[GFX_3D_FACE_MAX], ys[GFX_3D_FACE_MAX];
    for (int i = 0; i < nvx; i++) {
        xs[i] = p[i].x;
        ys[i] = p[i].y;
    }
    return gfx_polygon_fill(gs, xs, ys, nvx, c, f);
}

static void clear_box(gfx_state *gs, gfx_3dobj *o)
{
    if (o->xmin != GFX_3D_NO_BOX) {
        gfx_surf s = gfx_surf_target(gs);
        gfx_fw_rect(&s, o->xmin, o->ymin, o->xmax, o->ymax, gfx_surf_colour(&s, 0));
    }
    o->xmin = o->ymin = GFX_3D_NO_BOX;
    o->xmax = o->ymax = -32767;
}

void gfx_3d_hide(gfx_state *gs, gfx_3d *t, int n)
{
    clear_box(gs, t->obj[n]);
}

static bool face_shown(const gfx_3dobj *o, int f, int nonormals)
{
    return nonormals || o->dots[f] < 0;
}

static gfx_status hidden_line(gfx_state *gs, gfx_3dobj *o, const gfx_camera *c, float x,
                              float y, float z, bool clear, int nonormals);

gfx_status gfx_3d_display(gfx_state *gs, gfx_3d *t, int n, float x, float y, float z,
                          bool clear, int nonormals, int depthmode)
{
    gfx_3dobj *o = t->obj[n];
    const gfx_camera *c = &t->cam[o->camera];
    if (clear)
        clear_box(gs, o);
    o->xmin = o->ymin = GFX_3D_NO_BOX;
    o->xmax = o->ymax = -32767;
    gfx_vec3 lighting = faces_at(o, c, x, y, z, depthmode);
    o->cur_x = x;
    o->cur_y = y;
    o->cur_z = z;
    o->nonormals = nonormals;
    o->depthmode = depthmode;
    if (depthmode == 2)
        return hidden_line(gs, o, c, x, y, z, clear, nonormals);
    gfx_status st = GFX_OK;
    for (int k = 0; k < o->nf && st == GFX_OK; k++) {
        int f = o->order[k];
        if (o->flags[f] & 4)
            o->dots[f] = -o->dots[f];
        if (!face_shown(o, f, nonormals))
            continue;
        proj p[GFX_3D_FACE_MAX];
        int vp = o->fstart[f];
        for (int v = 0; v < o->fcount[f]; v++) {
            p[v] = project(c, world(o, o->fvert[vp + v], x, y, z), gs->hres, gs->vres);
            if (clear) {
                if (p[v].x > o->xmax)
                    o->xmax = p[v].x;
                if (p[v].x < o->xmin)
                    o->xmin = p[v].x;
                if (p[v].y > o->ymax)
                    o->ymax = p[v].y;
                if (p[v].y < o->ymin)
                    o->ymin = p[v].y;
            }
        }
        if (o->flags[f] & 1)
            continue;
        uint32_t fill = o->fill[f];
        int32_t line = (int32_t)o->line[f];
        if (o->flags[f] & 2)
            fill = 0xFF0000u;
        if (o->flags[f] & 8) {
            const gfx_vec3 *nm = &o->normals[f];
            float r = fabsf(lighting.x * nm->x + lighting.y * nm->y + lighting.z * nm->z);
            r = r * o->ambient + o->ambient;
            fill = (uint32_t)lit(fill, r);
            line = lit((uint32_t)line, r);
        }
        st = draw_face(gs, p, o->fcount[f], line, fill);
    }
    return st;
}

/* ---- hidden-line wireframe (depthmode 2) ---------------------------------------
 * The visible faces are rasterised into a depth buffer of 1/z over their
 * screen box (the nearest surface wins); then each wireframe edge is walked
 * pixel by pixel and a pixel is lit where the edge is not behind that
 * surface (within 0.0005). Filled faces are drawn as in the other modes. */

static void zfill(float *zb, int bx0, int by0, int bx1, int by1, int bw, proj a, proj b,
                  proj c)
{
    int minx = a.x < b.x ? a.x : b.x, maxx = a.x > b.x ? a.x : b.x;
    int miny = a.y < b.y ? a.y : b.y, maxy = a.y > b.y ? a.y : b.y;
    minx = c.x < minx ? c.x : minx;
    maxx = c.x > maxx ? c.x : maxx;
    miny = c.y < miny ? c.y : miny;
    maxy = c.y > maxy ? c.y : maxy;
    if (minx < bx0)
        minx = bx0;
    if (maxx > bx1)
        maxx = bx1;
    if (miny < by0)
        miny = by0;
    if (maxy > by1)
        maxy = by1;
    long long den = (long long)(b.y - c.y) * (a.x - c.x) + (long long)(c.x - b.x) * (a.y - c.y);
    if (den == 0)
        return;
    float inv = 1.0f / (float)den;
    float wa = a.iz * inv, wb = b.iz * inv, wc = c.iz * inv;
    int sign = den > 0 ? 1 : -1;
    for (int yy = miny; yy <= maxy; yy++)
        for (int xx = minx; xx <= maxx; xx++) {
            /* the three edge functions: barycentric weights times den */
            long long ea = (long long)(b.y - c.y) * (xx - c.x) + (long long)(c.x - b.x) * (yy - c.y);
            long long eb = (long long)(c.y - a.y) * (xx - c.x) + (long long)(a.x - c.x) * (yy - c.y);
            long long ec = den - ea - eb;
            if (ea * sign < 0 || eb * sign < 0 || ec * sign < 0)
                continue;
            float iz = (float)ea * wa + (float)eb * wb + (float)ec * wc;
            float *cell = &zb[(size_t)(yy - by0) * (size_t)bw + (size_t)(xx - bx0)];
            if (iz > *cell)
                *cell = iz;
        }
}

static void zedge(gfx_surf *s, const float *zb, int bx0, int by0, int bx1, int by1, int bw,
                  proj a, proj b, uint8_t ink)
{
    int dx = abs(b.x - a.x), dy = abs(b.y - a.y);
    int steps = dx > dy ? dx : dy;
    float step = steps ? (b.iz - a.iz) / (float)steps : 0.0f;
    int sx = a.x < b.x ? 1 : -1, sy = a.y < b.y ? 1 : -1;
    int err = dx - dy, xx = a.x, yy = a.y;
    float iz = a.iz;
    for (int i = 0; i <= steps; i++) {
        if (xx >= bx0 && xx <= bx1 && yy >= by0 && yy <= by1 &&
            iz >= zb[(size_t)(yy - by0) * (size_t)bw + (size_t)(xx - bx0)] - 0.0005f)
            gfx_surf_put(s, xx, yy, ink);
        int e2 = 2 * err;
        if (e2 > -dy) {
            err -= dy;
            xx += sx;
        }
        if (e2 < dx) {
            err += dx;
            yy += sy;
        }
        iz += step;
    }
}

static gfx_status hidden_line(gfx_state *gs, gfx_3dobj *o, const gfx_camera *c, float x,
                              float y, float z, bool clear, int nonormals)
{
    size_t tot = (size_t)o->tot;
    proj *pp = gs->mem.alloc(gs->mem.ctx, tot * sizeof *pp + (size_t)o->nf);
    if (!pp)
        return GFX_ERR_NO_MEMORY;
    uint8_t *vis = (uint8_t *)(pp + tot);
    memset(vis, 0, (size_t)o->nf);
    int bx0 = gs->hres, bx1 = -1, by0 = gs->vres, by1 = -1;
    for (int k = 0; k < o->nf; k++) {
        int f = o->order[k];
        float d = (o->flags[f] & 4) ? -o->dots[f] : o->dots[f];
        if ((o->flags[f] & 1) || !(nonormals || d < 0))
            continue;
        vis[f] = 1;
        int vp = o->fstart[f];
        for (int v = 0; v < o->fcount[f]; v++) {
            proj q = project(c, world(o, o->fvert[vp + v], x, y, z), gs->hres, gs->vres);
            pp[vp + v] = q;
            bx0 = q.x < bx0 ? q.x : bx0;
            bx1 = q.x > bx1 ? q.x : bx1;
            by0 = q.y < by0 ? q.y : by0;
            by1 = q.y > by1 ? q.y : by1;
            if (clear) {
                o->xmax = q.x > o->xmax ? q.x : o->xmax;
                o->xmin = q.x < o->xmin ? q.x : o->xmin;
                o->ymax = q.y > o->ymax ? q.y : o->ymax;
                o->ymin = q.y < o->ymin ? q.y : o->ymin;
            }
        }
    }
    bx0 = bx0 < 0 ? 0 : bx0;
    by0 = by0 < 0 ? 0 : by0;
    bx1 = bx1 >= gs->hres ? gs->hres - 1 : bx1;
    by1 = by1 >= gs->vres ? gs->vres - 1 : by1;
    gfx_status st = GFX_OK;
    if (bx1 >= bx0 && by1 >= by0) {
        int bw = bx1 - bx0 + 1, bh = by1 - by0 + 1;
        float *zb = gs->mem.alloc(gs->mem.ctx, (size_t)bw * (size_t)bh * sizeof *zb);
        if (!zb) {
            gs->mem.release(gs->mem.ctx, pp);
            return GFX_ERR_NO_MEMORY;
        }
        for (size_t i = 0; i < (size_t)bw * (size_t)bh; i++)
            zb[i] = 0.0f;
        for (int k = 0; k < o->nf; k++) {
            int f = o->order[k];
            if (!vis[f])
                continue;
            int vp = o->fstart[f];
            for (int v = 1; v < o->fcount[f] - 1; v++)
                zfill(zb, bx0, by0, bx1, by1, bw, pp[vp], pp[vp + v], pp[vp + v + 1]);
        }
        gfx_surf s = gfx_surf_target(gs);
        for (int k = 0; k < o->nf && st == GFX_OK; k++) {
            int f = o->order[k];
            if (!vis[f])
                continue;
            int vp = o->fstart[f], nvx = o->fcount[f];
            if (o->fill[f] == GFX_3D_NO_FILL) {
                uint8_t ink = gfx_surf_colour(&s, (int32_t)o->line[f]);
                for (int v = 0; v < nvx; v++)
                    zedge(&s, zb, bx0, by0, bx1, by1, bw, pp[vp + v],
                          pp[vp + (v + 1 == nvx ? 0 : v + 1)], ink);
            } else {
                st = draw_face(gs, pp + vp, nvx, (int32_t)o->line[f], o->fill[f]);
            }
        }
        gs->mem.release(gs->mem.ctx, zb);
    }
    gs->mem.release(gs->mem.ctx, pp);
    return st;
}

void gfx_3d_diagnose(gfx_3d *t, int n, float x, float y, float z)
{
    gfx_3dobj *o = t->obj[n];
    const gfx_camera *c = &t->cam[o->camera];
    for (int f = 0; f < o->nf; f++) {
        int vp = o->fstart[f];
        gfx_vec3 p1 = world(o, o->fvert[vp + 1], x, y, z);
        gfx_vec3 p2 = world(o, o->fvert[vp + 2], x, y, z);
        gfx_vec3 p3 = world(o, o->fvert[vp], x, y, z);
        gfx_vec3 u = {p2.x - p1.x, p2.y - p1.y, p2.z - p1.z};
        gfx_vec3 v = {p3.x - p1.x, p3.y - p1.y, p3.z - p1.z};
        gfx_vec3 nm = {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
        unit(&nm);
        gfx_vec3 ray = {p1.x - c->x, p1.y - c->y, p1.z};
        unit(&ray);
        o->dots[f] = ray.x * nm.x + ray.y * nm.y + ray.z * nm.z;
        o->depth[f] = sqrtf(sq_dist(&o->rc[f], x, y, z, c));
        o->order[f] = f;
    }
    depth_sort(o->depth, o->nf, o->order);
}
