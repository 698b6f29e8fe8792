/* gfx_paint.h - the drawing commands that read the screen back or draw
 * curves: FILL (flood fill), LINE AA (anti-aliased lines), BEZIER and
 * MANDELBROT, each lighting the pixels the firmware 6.03 lights
 * (docs/gfx.md "FILL, LINE AA, BEZIER, MANDELBROT"). They draw into the
 * write target, like every gfx primitive, and clip silently. */
#ifndef RAYMITE_GFX_PAINT_H
#define RAYMITE_GFX_PAINT_H

#include "gfx.h"

#ifdef __cplusplus
extern "C" {
#endif

/* FILL x, y, c [, boundary]: x 0..hres-1, y 0..vres-1 (else GFX_ERR_RANGE,
 * the binder raises the firmware's range error first). Pixels are
 * compared by the 24-bit value PIXEL() reads for them. Without a boundary
 * (boundary < 0) the 4-connected region of pixels that read as (x, y)
 * reads becomes c; nothing happens when that value equals c. With one,
 * every pixel 4-connected to (x, y) through pixels that do not read as
 * `boundary` becomes c; nothing when (x, y) reads as the boundary.
 * GFX_ERR_NO_MEMORY when the bitmap (hres * vres / 8 bytes) or the span
 * stack cannot be had; nothing is drawn then. */
gfx_status gfx_fill(gfx_state *gs, int x, int y, int32_t c, int32_t boundary);

/* LINE AA x1, y1, x2, y2, lw, c: lw 1..100 (else GFX_ERR_RANGE). A
 * horizontal or vertical line (equal x or equal y) is LINE's rectangle of
 * width lw at the truncated coordinates. Others are Wu's algorithm as the
 * firmware runs it: each pixel gets c weighted by its coverage over the
 * colour PIXEL() reads there (per byte, the two truncated products added
 * modulo 256), and only pixels inside the bounding box of the truncated
 * end points are drawn. Coordinates beyond +-1e9 are held there. The
 * graphics position does not move. */
gfx_status gfx_line_aa(gfx_state *gs, double x1, double y1, double x2,
                       double y2, int lw, int32_t c);

#define GFX_BEZIER_MAX 16 /* control points the firmware's tables hold */

/* BEZIER through n control points x[], y[] (1..GFX_BEZIER_MAX, else
 * GFX_ERR_RANGE; one point is a dot) in colour c: the firmware's 8.24 fixed-point Bernstein
 * evaluation at 10..2000 steps (three per pixel of the control points'
 * bounding-box diagonal), the points joined by width-1 LINE segments
 * (straight runs merged, jumps bridged). Coordinates are held within
 * +-1e9. The graphics position does not move. */
gfx_status gfx_bezier(gfx_state *gs, const int64_t *x, const int64_t *y,
                      int n, int32_t c);

/* MANDELBROT's view, kept between commands (and across RUN, as the
 * firmware keeps it): centre and units per pixel in 8.24 fixed point. */
typedef struct gfx_mandel {
    bool ready; /* false: the first command resets the view */
    int32_t centre_r, centre_i, scale;
    int maxiter;
} gfx_mandel;

/* MANDELBROT RESET: centre (-0.5, 0), scale the larger of 3.5 / hres and
 * 3.0 / vres (at least 1 unit), 64 iterations. */
void gfx_mandel_reset(gfx_mandel *m, const gfx_state *gs);
/* Draws the view over the whole write target (hres x vres pixels): each
 * pixel iterates z = z^2 + c in 8.24 fixed point (32-bit wrap-around
 * arithmetic, as the RP2350 computes it) until |z|^2 > 4 or maxiter;
 * BLACK inside, else the firmware's 16-colour cycle by iteration count.
 * row_done (may be NULL) is called after each row with ctx and returns
 * false to stop (Ctrl-C). */
void gfx_mandel_draw(gfx_state *gs, const gfx_mandel *m,
                     bool (*row_done)(void *ctx), void *ctx);
/* PAN dx, dy (pixels), CENTRE px, py (a pixel of the last view, in
 * range), ZOOM f (f > 0 and finite; the scale divided by f, at least 1):
 * the view only; the caller draws. */
void gfx_mandel_pan(gfx_mandel *m, int64_t dx, int64_t dy);
void gfx_mandel_centre(gfx_mandel *m, const gfx_state *gs, int px, int py);
void gfx_mandel_zoom(gfx_mandel *m, double factor);

#ifdef __cplusplus
}
#endif
#endif
