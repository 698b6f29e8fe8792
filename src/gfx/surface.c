/* Pixel access to one buffer: the only gfx code that packs pixels into
 * bytes (4-bit nibbles or 1-bit MODE 1 bits). Everything here clips. */
#include "internal.h"

#include <string.h>

gfx_surf gfx_surf_of(const gfx_state *gs, gfx_buf b)
{
    if (gfx_lcd_buffer(gs, b)) { /* the LCD builds' 4-bit F and L */
        gfx_surf s = {gs->buf[b], gs->hres, gs->vres, (gs->hres + 1) / 2, 4,
                      GFX_FMT_121, NULL, NULL, 0, 0, 0};
        return s;
    }
    gfx_surf s = {gs->buf[b], gs->hres, gs->vres, gs->stride, gs->bpp, gs->fmt,
                  gs->tile_fg, gs->tile_bg, gs->tiles_x, gs->tiles_y, gs->tile_h};
    return s;
}

gfx_surf gfx_surf_target(gfx_state *gs)
{
    if (gfx_buf_shown(gs->target))
        gs->n_drawn = true;
    return gfx_surf_of(gs, gs->target);
}

gfx_ink gfx_surf_get(const gfx_surf *s, int x, int y)
{
    const uint8_t *row = s->p + (size_t)y * (size_t)s->stride;
    if (s->bpp == 1)
        return (uint8_t)((row[x >> 3] >> (x & 7)) & 1);
    if (s->bpp == 8)
        return row[x];
    if (s->bpp == 16) /* little-endian words, as the RP2350 stores them */
        return (gfx_ink)(row[2 * x] | row[2 * x + 1] << 8);
    uint8_t b = row[x >> 1];
    return (x & 1) ? (uint8_t)(b >> 4) : (uint8_t)(b & 15);
}

void gfx_surf_put(const gfx_surf *s, int x, int y, gfx_ink v)
{
    if (x < 0 || y < 0 || x >= s->w || y >= s->h)
        return;
    uint8_t *row = s->p + (size_t)y * (size_t)s->stride;
    if (s->bpp == 8) {
        row[x] = (uint8_t)v;
    } else if (s->bpp == 16) {
        row[2 * x] = (uint8_t)v;
        row[2 * x + 1] = (uint8_t)(v >> 8);
    } else if (s->bpp == 1) {
        uint8_t m = (uint8_t)(1u << (x & 7));
        row[x >> 3] = v ? (uint8_t)(row[x >> 3] | m) : (uint8_t)(row[x >> 3] & ~m);
    } else if (x & 1) {
        row[x >> 1] = (uint8_t)((row[x >> 1] & 0x0F) | (v << 4));
    } else {
        row[x >> 1] = (uint8_t)((row[x >> 1] & 0xF0) | (v & 15));
    }
}

void gfx_surf_copy_row(const gfx_surf *d, int xd, int yd, const gfx_surf *s,
                       int xs, int ys, int n)
{
    uint8_t *dr = d->p + (size_t)yd * (size_t)d->stride;
    const uint8_t *sr = s->p + (size_t)ys * (size_t)s->stride;
    if (s->bpp == 8 || s->bpp == 16) {
        size_t b = (size_t)s->bpp / 8;
        memmove(dr + (size_t)xd * b, sr + (size_t)xs * b, (size_t)n * b);
        return;
    }
    if (s->bpp == 4 && ((xs ^ xd) & 1) == 0) {
        if (xs & 1) { /* a leading odd pixel: its byte is shared */
            gfx_surf_put(d, xd++, yd, gfx_surf_get(s, xs++, ys));
            n--;
        }
        if (n >= 2)
            memmove(dr + xd / 2, sr + xs / 2, (size_t)(n / 2));
        if (n & 1) /* a trailing even pixel */
            gfx_surf_put(d, xd + n - 1, yd, gfx_surf_get(s, xs + n - 1, ys));
        return;
    }
    for (int i = 0; i < n; i++)
        gfx_surf_put(d, xd + i, yd, gfx_surf_get(s, xs + i, ys));
}

/* One clipped row x0..x1 (x0 <= x1, both on the surface): whole bytes in
 * the middle with memset, the partial ends pixel by pixel. */
static void span(const gfx_surf *s, int x0, int x1, int y, gfx_ink v)
{
    uint8_t *row = s->p + (size_t)y * (size_t)s->stride;
    if (s->bpp == 8) {
        memset(row + x0, (int)(v & 255), (size_t)(x1 - x0 + 1));
        return;
    }
    if (s->bpp == 16) {
        for (int x = x0; x <= x1; x++) {
            row[2 * x] = (uint8_t)v;
            row[2 * x + 1] = (uint8_t)(v >> 8);
        }
        return;
    }
    int ppb = s->bpp == 1 ? 8 : 2;
    uint8_t fill = s->bpp == 1 ? (v ? 0xFF : 0x00) : (uint8_t)(v * 0x11);
    while (x0 <= x1 && x0 % ppb)
        gfx_surf_put(s, x0++, y, v);
    while (x1 >= x0 && (x1 + 1) % ppb)
        gfx_surf_put(s, x1--, y, v);
    if (x0 <= x1)
        memset(row + x0 / ppb, fill, (size_t)((x1 - x0 + 1) / ppb));
}

void gfx_surf_rect(const gfx_surf *s, int x0, int y0, int x1, int y1,
                   gfx_ink v)
{
    if (x0 > x1) {
        int t = x0;
        x0 = x1;
        x1 = t;
    }
    if (y0 > y1) {
        int t = y0;
        y0 = y1;
        y1 = t;
    }
    if (x1 < 0 || y1 < 0 || x0 >= s->w || y0 >= s->h)
        return;
    if (x0 < 0)
        x0 = 0;
    if (y0 < 0)
        y0 = 0;
    if (x1 >= s->w)
        x1 = s->w - 1;
    if (y1 >= s->h)
        y1 = s->h - 1;
    for (int y = y0; y <= y1; y++)
        span(s, x0, x1, y, v);
}

void gfx_surf_scroll_up(const gfx_surf *s, int dy, gfx_ink v)
{
    if (dy <= 0)
        return;
    if (s->tfg && s->th > 0 && dy % s->th == 0 && dy / s->th < s->trows) {
        /* MODE 1 scrolls whole tile rows with the pixels; the rows that
         * come in keep the colours they had, as on the device */
        size_t off = (size_t)(dy / s->th) * (size_t)s->tcols;
        size_t n = (size_t)s->tcols * (size_t)s->trows - off;
        memmove(s->tfg, s->tfg + off, n);
        memmove(s->tbg, s->tbg + off, n);
    }
    if (dy < s->h)
        memmove(s->p, s->p + (size_t)dy * (size_t)s->stride,
                (size_t)(s->h - dy) * (size_t)s->stride);
    else
        dy = s->h;
    gfx_surf_rect(s, 0, s->h - dy, s->w - 1, s->h - 1, v);
}

static int clamp_to(long long v, int n)
{
    return v < 0 ? 0 : v >= n ? n - 1 : (int)v;
}

void gfx_fw_rect(const gfx_surf *s, long long x0, long long y0, long long x1,
                 long long y1, gfx_ink v)
{
    gfx_surf_rect(s, clamp_to(x0, s->w), clamp_to(y0, s->h), clamp_to(x1, s->w),
                  clamp_to(y1, s->h), v);
}

void gfx_fw_pixel(const gfx_surf *s, long long x, long long y, gfx_ink v)
{
    if (x >= 0 && y >= 0 && x < s->w && y < s->h)
        gfx_surf_put(s, (int)x, (int)y, v);
}
