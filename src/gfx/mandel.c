/* MANDELBROT: the firmware 6.03's fixed-point Mandelbrot renderer
 * (DrawFill.c, studied for its number format, view and colours). All
 * arithmetic is 32-bit two's complement with wrap-around, as the RP2350
 * computes it, done here on unsigned values so C defines it. */
#include "gfx_paint.h"
#include "internal.h"

#include <math.h>

#define FRAC 24
#define ONE (1 << FRAC)

static int32_t wrap(uint32_t v)
{
    return (int32_t)v; /* two's complement: GCC and Clang define it */
}

static int32_t add(int32_t a, int32_t b)
{
    return wrap((uint32_t)a + (uint32_t)b);
}

static int32_t sub(int32_t a, int32_t b)
{
    return wrap((uint32_t)a - (uint32_t)b);
}

/* (int32_t)(((int64_t)a * b) >> sh): the product's bits sh..sh+31 */
static int32_t mulsh(int32_t a, int32_t b, int sh)
{
    int64_t p = (int64_t)a * (int64_t)b;
    return wrap((uint32_t)((uint64_t)(p >> sh) & 0xFFFFFFFFu));
}

/* scale * n truncated to 32 bits */
static int32_t times(int32_t scale, int64_t n)
{
    return wrap((uint32_t)((uint64_t)scale * (uint64_t)n));
}

void gfx_mandel_reset(gfx_mandel *m, const gfx_state *gs)
{
    m->centre_r = (int32_t)(-0.5 * ONE);
    m->centre_i = 0;
    double h = 3.5 / gs->hres, v = 3.0 / gs->vres;
    double s = (h > v ? h : v) * ONE;
    m->scale = s < 1 ? 1 : (int32_t)s;
    m->maxiter = 64;
    m->ready = true;
}

/* BLUE, COBALT, CERULEAN, CYAN, MIDGREEN, GREEN, MYRTLE, YELLOW, BROWN,
 * RUST, RED, MAGENTA, FUCHSIA, LILAC, WHITE, BLUE: iteration count & 15 */
static const int32_t cycle[16] = {
    0x0000FF, 0x0040FF, 0x0080FF, 0x00FFFF, 0x008000, 0x00FF00, 0x004000, 0xFFFF00,
    0xFF8000, 0xFF4000, 0xFF0000, 0xFF00FF, 0xFF40FF, 0xFF80FF, 0xFFFFFF, 0x0000FF,
};

void gfx_mandel_draw(gfx_state *gs, const gfx_mandel *m,
                     bool (*row_done)(void *ctx), void *ctx)
{
    gfx_surf s = gfx_surf_target(gs);
    int w = gs->hres, h = gs->vres;
    gfx_ink inks[16], black = gfx_surf_colour(&s, 0);
    for (int i = 0; i < 16; i++)
        inks[i] = gfx_surf_colour(&s, cycle[i]);
    int32_t r0 = sub(m->centre_r, times(m->scale, w >> 1));
    int32_t i0 = sub(m->centre_i, times(m->scale, h >> 1));
    for (int py = 0; py < h; py++) {
        int32_t ci = add(i0, times(m->scale, py));
        int32_t cr = r0;
        for (int px = 0; px < w; px++) {
            int32_t zr = 0, zi = 0;
            int n = 0;
            while (n < m->maxiter) {
                int32_t zr2 = mulsh(zr, zr, FRAC), zi2 = mulsh(zi, zi, FRAC);
                if (add(zr2, zi2) > 4 * ONE)
                    break;
                int32_t nzi = add(mulsh(zr, zi, FRAC - 1), ci);
                zr = add(sub(zr2, zi2), cr);
                zi = nzi;
                n++;
            }
            gfx_surf_put(&s, px, py, n >= m->maxiter ? black : inks[n & 15]);
            cr = add(cr, m->scale);
        }
        if (row_done && !row_done(ctx))
            return;
    }
}

void gfx_mandel_pan(gfx_mandel *m, int64_t dx, int64_t dy)
{
    /* the firmware's getinteger: the value as a 32-bit int */
    m->centre_r = add(m->centre_r, times(m->scale, (int32_t)(uint32_t)(uint64_t)dx));
    m->centre_i = add(m->centre_i, times(m->scale, (int32_t)(uint32_t)(uint64_t)dy));
}

void gfx_mandel_centre(gfx_mandel *m, const gfx_state *gs, int px, int py)
{
    int32_t r0 = sub(m->centre_r, times(m->scale, gs->hres >> 1));
    int32_t i0 = sub(m->centre_i, times(m->scale, gs->vres >> 1));
    m->centre_r = add(r0, times(m->scale, px));
    m->centre_i = add(i0, times(m->scale, py));
}

void gfx_mandel_zoom(gfx_mandel *m, double factor)
{
    double s = (double)m->scale / factor;
    if (!(s >= 1.0))
        s = 1.0;
    if (s > 2147483647.0) /* [compat] the device's conversion is undefined */
        s = 2147483647.0;
    m->scale = (int32_t)s;
}
