/* LINE as the firmware draws it (graphics/Draw.c DrawLine / DrawBuffered,
 * studied for which pixels light): the width-1 Bresenham walk from the
 * first end, drawn in runs, and the stepped-float thick line. Only the
 * parts that can reach the surface are walked, so any ints are cheap. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>

/* The width-1 walk, in closed form. The firmware's error-term loop starts
 * at (x1, y1) and steps the major axis every pixel; after i steps the
 * minor axis has moved m(i) = floor((2 i dm + d) / (2 d)) (d the major,
 * dm the minor distance): halves round away from the first end, so a
 * line and its reverse can differ. The pixels come in "segments" of equal
 * minor coordinate; segment k starts at step first(k). */
typedef struct walk {
    long long maj0, min0; /* first end: major, minor coordinate */
    int smaj, smin;       /* step signs */
    long long d, dm;      /* major and minor distance, d >= dm */
    bool steep;           /* major axis is y */
} walk;

static long long minor_at(const walk *w, long long i)
{
    return w->d ? gfx_floor_muldiv(2 * i, w->dm, w->d, 2 * w->d) : 0;
}

/* The first step of segment k (0 <= k <= dm + 1; dm + 1 is one past the
 * end). */
static long long first_step(const walk *w, long long k)
{
    if (k <= 0)
        return 0;
    if (k > w->dm)
        return w->d + 1;
    return gfx_floor_muldiv(2 * k - 1, w->d, 2 * w->dm - 1, 2 * w->dm);
}

/* Runs along the major axis: DrawBuffered collects up to 6 pixels of one
 * row (or column) and draws them as a rectangle, which clamps onto the
 * surface; a run of one pixel is a DrawPixel, which clips. */
static void run(const gfx_surf *s, const walk *w, long long ia, long long ib,
                long long mn, gfx_ink v)
{
    long long a = w->maj0 + w->smaj * ia, b = w->maj0 + w->smaj * ib;
    if (ia == ib) {
        if (w->steep)
            gfx_fw_pixel(s, mn, a, v);
        else
            gfx_fw_pixel(s, a, mn, v);
    } else if (w->steep) {
        gfx_fw_rect(s, mn, a, mn, b, v);
    } else {
        gfx_fw_rect(s, a, mn, b, mn, v);
    }
}

/* The steps whose major coordinate is on the surface: [*lo, *hi]
 * (empty when *lo > *hi). */
static void visible_steps(const walk *w, long long size, long long *lo,
                          long long *hi)
{
    /* maj0 + smaj * i in [0, size - 1] */
    long long a, b;
    if (w->smaj > 0) {
        a = -w->maj0;
        b = size - 1 - w->maj0;
    } else {
        a = w->maj0 - (size - 1);
        b = w->maj0;
    }
    *lo = a < 0 ? 0 : a;
    *hi = b > w->d ? w->d : b;
}

/* Segment k split into runs of 6 from its first step. Runs wholly off the
 * surface along the major axis all clamp onto the same edge pixel, so only
 * the visible ones and one run on each side are drawn. */
static void segment(const gfx_surf *s, const walk *w, long long k,
                    long long vlo, long long vhi, gfx_ink v)
{
    long long ia = first_step(w, k), ib = first_step(w, k + 1) - 1;
    long long mn = w->min0 + w->smin * k;
    long long lo = ia > vlo ? ia : vlo, hi = ib < vhi ? ib : vhi;
    long long last = (ib - ia) / 6; /* index of the last run */
    long long jlo, jhi;
    if (lo > hi) { /* nothing of it on the surface along the major axis */
        jlo = 0;
        jhi = -1;
    } else {
        jlo = (lo - ia) / 6;
        jhi = (hi - ia) / 6;
    }
    if (jlo > 0) /* the runs before: full runs of 6, one edge pixel */
        run(s, w, ia, ia + 5, mn, v);
    for (long long j = jlo; j <= jhi; j++) {
        long long a = ia + 6 * j, b = a + 5 < ib ? a + 5 : ib;
        run(s, w, a, b, mn, v);
    }
    if (jhi < last) { /* the runs after: one edge pixel, unless the only
                           one left is a single pixel, which clips away */
        long long a = ia + 6 * (jhi + 1), b = a + 5 < ib ? a + 5 : ib;
        run(s, w, a, b, mn, v);
    }
}

/* Whether segments k0..k1 hold a run of two or more pixels (some segment
 * longer than one pixel): such a run, wholly off the surface, still clamps
 * onto a corner. */
static bool has_long_segment(const walk *w, long long k0, long long k1)
{
    return first_step(w, k1 + 1) - first_step(w, k0) > k1 - k0 + 1;
}

void gfx_fw_line1(const gfx_surf *s, long long x1, long long y1, long long x2,
                  long long y2, gfx_ink v)
{
    walk w;
    long long dx = llabs(x2 - x1), dy = llabs(y2 - y1);
    w.steep = dy > dx;
    w.maj0 = w.steep ? y1 : x1;
    w.min0 = w.steep ? x1 : y1;
    w.smaj = (w.steep ? y1 < y2 : x1 < x2) ? 1 : -1;
    w.smin = (w.steep ? x1 < x2 : y1 < y2) ? 1 : -1;
    w.d = w.steep ? dy : dx;
    w.dm = w.steep ? dx : dy;
    long long msize = w.steep ? s->h : s->w, nsize = w.steep ? s->w : s->h;

    /* Segments worth walking: those on a visible minor coordinate (row of
     * a shallow line) and those reaching visible major coordinates. */
    long long vlo, vhi;
    visible_steps(&w, msize, &vlo, &vhi);
    long long ka, kb; /* minor coordinate min0 + smin * k in [0, nsize) */
    if (w.smin > 0) {
        ka = -w.min0;
        kb = nsize - 1 - w.min0;
    } else {
        ka = w.min0 - (nsize - 1);
        kb = w.min0;
    }
    if (ka < 0)
        ka = 0;
    if (kb > w.dm)
        kb = w.dm;
    long long kc = 1, kd = 0; /* segments holding visible steps */
    if (vlo <= vhi) {
        kc = minor_at(&w, vlo);
        kd = minor_at(&w, vhi);
    }
    /* Up to two intervals of segments, in order; the gaps between and
     * around them clamp to a corner each. */
    long long iv[2][2];
    int n = 0;
    if (ka <= kb) {
        iv[n][0] = ka;
        iv[n][1] = kb;
        n++;
    }
    if (kc <= kd) {
        if (n && kc <= iv[0][1] + 1 && kd >= iv[0][0] - 1) {
            iv[0][0] = kc < iv[0][0] ? kc : iv[0][0];
            iv[0][1] = kd > iv[0][1] ? kd : iv[0][1];
        } else {
            iv[n][0] = kc;
            iv[n][1] = kd;
            n++;
        }
    }
    if (n == 2 && iv[1][0] < iv[0][0]) {
        long long t0 = iv[0][0], t1 = iv[0][1];
        iv[0][0] = iv[1][0];
        iv[0][1] = iv[1][1];
        iv[1][0] = t0;
        iv[1][1] = t1;
    }
    long long next = 0; /* first segment not yet handled */
    for (int i = 0; i <= n; i++) {
        long long gap_end = i < n ? iv[i][0] - 1 : w.dm;
        if (gap_end >= next && has_long_segment(&w, next, gap_end)) {
            /* every pixel of the gap clamps to the same corner */
            long long mj = w.maj0 + w.smaj * first_step(&w, next);
            long long mn = w.min0 + w.smin * next;
            if (w.steep)
                gfx_fw_rect(s, mn, mj, mn, mj, v);
            else
                gfx_fw_rect(s, mj, mn, mj, mn, v);
        }
        if (i == n)
            break;
        for (long long k = iv[i][0]; k <= iv[i][1]; k++)
            segment(s, &w, k, vlo, vhi, v);
        next = iv[i][1] + 1;
    }
}

void gfx_fw_drawline1(const gfx_surf *s, long long x1, long long y1,
                      long long x2, long long y2, gfx_ink v)
{
    if (y1 == y2 || x1 == x2) /* DrawLine's rectangle cases */
        gfx_fw_rect(s, x1, y1, x2, y2, v);
    else
        gfx_fw_line1(s, x1, y1, x2, y2, v);
}

/* LINE with |lw| >= 2 that is not drawn as a rectangle: the firmware steps
 * along the line one pixel length at a time in single-precision floats
 * and, at each step, across it in quarter pixels from `start` to `end`
 * (0..lw for lw > 0, -lw/2..lw/2 for lw < 0), lighting the rounded
 * position each time. The arithmetic below is the same float arithmetic,
 * so the same pixels light; only the steps that can come near the
 * surface are evaluated. [compat] a zero-length line divides 0 by 0 on
 * the device and lights whatever NaN converts to; here it draws nothing. */
void gfx_fw_line_thick(const gfx_surf *s, long long x1, long long y1,
                       long long x2, long long y2, int lw, gfx_ink v)
{
    float start, end;
    if (lw < 0) {
        int n = -lw;
        start = -((float)n / 2.0f);
        end = (float)n / 2.0f;
    } else {
        start = 0.0f;
        end = (float)lw;
    }
    float dx = (float)(x2 - x1), dy = (float)(y2 - y1);
    float length = sqrtf(dx * dx + dy * dy);
    if (!(length > 0.0f))
        return;
    float nx = dx / length, ny = dy / length;
    float px = -ny, py = nx;
    float fx1 = (float)x1, fy1 = (float)y1;
    /* Steps whose centre is within a margin of the surface. The margin
     * covers the width (at most 100) and the float error of coordinates
     * up to 2^31 (a few hundred pixels), generously. */
    const double m = 1024.0;
    double t0 = 0.0, t1 = floor((double)length);
    const double p[4] = {-(double)nx, (double)nx, -(double)ny, (double)ny};
    const double q[4] = {(double)fx1 + m, (double)s->w + m - (double)fx1,
                         (double)fy1 + m, (double)s->h + m - (double)fy1};
    for (int k = 0; k < 4; k++) {
        if (p[k] == 0.0) {
            if (q[k] < 0)
                return;
            continue;
        }
        double r = q[k] / p[k];
        if (p[k] < 0 && r > t0)
            t0 = r;
        else if (p[k] > 0 && r < t1)
            t1 = r;
    }
    if (t0 > t1)
        return;
    long long ilo = (long long)floor(t0), ihi = (long long)ceil(t1);
    if (ilo < 0)
        ilo = 0;
    for (long long i = ilo; i <= ihi && (float)i <= length; i++) {
        float lx = fx1 + (float)i * nx;
        float ly = fy1 + (float)i * ny;
        for (float j = start; j <= end; j += 0.25f) {
            float fx = roundf(lx + j * px), fy = roundf(ly + j * py);
            if (fx >= 0.0f && fy >= 0.0f && fx < (float)s->w &&
                fy < (float)s->h)
                gfx_surf_put(s, (int)fx, (int)fy, v);
        }
    }
}
