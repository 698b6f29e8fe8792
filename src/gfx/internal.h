/* gfx internals shared by the gfx files: a surface (one buffer seen as
 * pixels) and the only code that knows how pixels are packed (surface.c). */
#ifndef RAYMITE_GFX_INTERNAL_H
#define RAYMITE_GFX_INTERNAL_H

#include "gfx.h"

/* One buffer as pixels. bpp 4: two pixels a byte, even x in the low
 * nibble. bpp 1: eight pixels a byte, x & 7 = bit number (bit 0 leftmost,
 * the same "lower x, lower bits" order as the nibbles). */
typedef struct gfx_surf {
    uint8_t *p;
    int w, h, stride, bpp;
    gfx_fmt fmt;
    /* MODE 1: the state's colour tiles (text on tile boundaries and
     * scrolling change them), else NULL */
    uint8_t *tfg, *tbg;
    int tcols, trows, th;
} gfx_surf;

/* Whether drawing into b changes what the screen shows (N and the layers
 * composited over it). */
static inline bool gfx_buf_shown(gfx_buf b)
{
    return b == GFX_BUF_N || b == GFX_BUF_L || b == GFX_BUF_T;
}

/* The surface of buffer `b` (which must exist). */
gfx_surf gfx_surf_of(const gfx_state *gs, gfx_buf b);
/* The write target's surface; marks N drawn when the target is shown. */
gfx_surf gfx_surf_target(gfx_state *gs);

/* On an LCD edition the framebuffers F and L are RGB121 nibbles over the
 * RGB565 panel, as on the device; not composited onto the screen. */
static inline bool gfx_lcd_buffer(const gfx_state *gs, gfx_buf b)
{
    return gs->edition == GFX_ED_LCD && b != GFX_BUF_N;
}
/* The bytes of buffer b (gs->bytes, or an LCD buffer's nibbles). */
static inline size_t gfx_buf_bytes(const gfx_state *gs, gfx_buf b)
{
    return gfx_lcd_buffer(gs, b) ? (size_t)((gs->hres + 1) / 2) * (size_t)gs->vres
                                 : gs->bytes;
}

/* A pixel as stored: 0/1 (MODE 1), a 4-bit RGB121 index, an RGB332 byte
 * or an RGB555 / RGB565 word. */
typedef uint32_t gfx_ink;

/* Index as stored: a 4-bit index, or 0/1 on a 1-bit surface (8 and 16
 * bits: the index as it is, a palette index of a layer). */
static inline gfx_ink gfx_surf_ink(const gfx_surf *s, uint32_t idx)
{
    return s->bpp == 1 ? (gfx_ink)(idx != 0)
           : s->bpp == 4 ? (gfx_ink)(idx & 15)
           : s->bpp == 8 ? (gfx_ink)(idx & 255) : (gfx_ink)(idx & 0xFFFF);
}

/* Stored value at (x, y), which must be on the surface. */
gfx_ink gfx_surf_get(const gfx_surf *s, int x, int y);
/* Sets (x, y) to stored value v when it is on the surface. */
void gfx_surf_put(const gfx_surf *s, int x, int y, gfx_ink v);
/* Copies n pixels from row ys of s at xs to row yd of d at xd, both on
 * their surfaces, of one format and not 1-bit: whole bytes at once where
 * the pixels line up (4 bits: xs and xd of one parity), else pixel by
 * pixel. The two rows must not be the same row of the same buffer. */
void gfx_surf_copy_row(const gfx_surf *d, int xd, int yd, const gfx_surf *s,
                       int xs, int ys, int n);
/* Fills the inclusive rectangle (x0..x1, y0..y1), corners in any order,
 * clipped, with stored value v. */
void gfx_surf_rect(const gfx_surf *s, int x0, int y0, int x1, int y1,
                   gfx_ink v);
/* The firmware's DrawRectangle: each corner coordinate is first clamped
 * onto the surface (x to 0..w-1, y to 0..h-1), then the rectangle between
 * them is filled. So a rectangle wholly off one edge still lights the
 * edge pixels nearest to it, as on the device (RGB121.c's rectangle
 * clamps rather than clips); every firmware algorithm that fills through
 * DrawRectangle (BOX, filled circles, rings, short line runs, RBOX,
 * triangles) draws through this. Any long long values are safe. */
void gfx_fw_rect(const gfx_surf *s, long long x0, long long y0, long long x1,
                 long long y1, gfx_ink v);
/* The firmware's DrawPixel: clipped (drawn only when on the surface). */
void gfx_fw_pixel(const gfx_surf *s, long long x, long long y, gfx_ink v);
/* LINE with width 1 or -1 as the firmware draws it (fw_line.c). */
void gfx_fw_line1(const gfx_surf *s, long long x1, long long y1, long long x2,
                  long long y2, gfx_ink v);
/* The firmware's DrawLine(x1, y1, x2, y2, 1, c), which shapes call for
 * their outlines: a rectangle when the line is horizontal or vertical
 * (clamped, even a single point), else gfx_fw_line1. */
void gfx_fw_drawline1(const gfx_surf *s, long long x1, long long y1,
                      long long x2, long long y2, gfx_ink v);
/* LINE with a width of 2 or more (or -2 or less) off the axes (fw_line.c). */
void gfx_fw_line_thick(const gfx_surf *s, long long x1, long long y1,
                       long long x2, long long y2, int lw, gfx_ink v);

/* floor((a * b + c) / d) exactly, for 0 <= a, b, c with a * b + c below
 * 2^70 and 0 < d < 2^62, the quotient fitting a long long (fwmath.c). */
long long gfx_floor_muldiv(long long a, long long b, long long c, long long d);
/* floor(sqrt(n)) exactly. */
unsigned long long gfx_isqrt(unsigned long long n);

/* Moves rows [dy, h) up to [0, h - dy) and fills the bottom dy rows with v
 * (dy >= h fills everything). */
void gfx_surf_scroll_up(const gfx_surf *s, int dy, gfx_ink v);

/* The stored value for an RGB888 colour on s: its RGB121 index, or on a
 * 1-bit surface whether the colour is not 0 (the firmware's MODE 1 test:
 * even &H000001, black in RGB121, sets the pixel). */
gfx_ink gfx_fmt_colour(gfx_fmt fmt, uint32_t rgb);
static inline gfx_ink gfx_surf_colour(const gfx_surf *s, int32_t rgb)
{
    if (s->bpp == 1)
        return (gfx_ink)(rgb != 0);
    return gfx_fmt_colour(s->fmt, (uint32_t)rgb);
}
/* The 24-bit value PIXEL() reads for a stored pixel of a 4-, 8- or 16-bit
 * format, as the firmware's ReadBuffer builds it (RGB121: the nominal
 * palette; RGB332 / 555 / 565: the fields shifted to the top of their
 * bytes, low bits 0). */
uint32_t gfx_fmt_read(gfx_fmt fmt, gfx_ink v);
/* The colour the screen shows for a stored pixel (gfx_composite_rgb). */
uint32_t gfx_fmt_show(gfx_fmt fmt, gfx_ink v, const uint8_t pal16[16][3]);

/* TRIANGLE's fill spans (shapes.c): the firmware's edge walk over the
 * three corners; row(ctx, y, lo, hi) for each row 0..surf_h-1 the
 * triangle covers (lo, hi not clipped). -1 when out of memory. */
int gfx_tri_spans(const ray_alloc *mem, int surf_h, long long a0, long long b0,
                  long long a1, long long b1, long long a2, long long b2,
                  void (*row)(void *ctx, long long y, long long lo, long long hi),
                  void *ctx);

/* Font access (text.c). */
typedef struct gfx_font_info {
    int w, h, first, count;
    const uint8_t *bits; /* glyph k from byte k * w * h / 8, MSB first */
    size_t nbytes;       /* bytes at bits (reads past them are clear) */
} gfx_font_info;
bool gfx_font_info_get(const gfx_state *gs, int n, gfx_font_info *out);
/* gfx_configure: font 3 follows the edition unless a program redefined it */
void gfx_fonts_edition(gfx_state *gs);
/* The font and scale glyph ch of FONT n is drawn with: n's own, except
 * that FONT 6 (digits and ':') draws '+', '-' and '=' with font 1 at four
 * times the scale, as the firmware does. False when n has no data. */
bool gfx_glyph_font(const gfx_state *gs, int n, int ch, int scale,
                    gfx_font_info *out, int *out_scale);
/* Draws glyph code `ch` of font f scaled by `scale` with its top-left at
 * (x, y), rotated by orientation o ('N', 'I', 'U', 'D'), in RGB888
 * colours fc and bc (bc < 0: transparent). A code not in the font fills
 * its cell and one pixel more right and down with bc, as the firmware
 * does (bc -1 is then white), and returns false. */
bool gfx_draw_glyph(const gfx_surf *s, const gfx_font_info *f, int ch, int x,
                    int y, int scale, char o, int32_t fc, int32_t bc);

/* The caller's allocation hooks when it gave both, else malloc/free (display.c):
 * what every gfx store keeps in its mem field. */
ray_alloc gfx_mem_hooks(const ray_alloc *mem);

#endif
