/* blit.c - BLIT's buffers (READ, WRITE, CLOSE, LOAD's install) and BLIT
 * RESIZE, with the firmware's clipping and sampling (graphics/Blit.c, read
 * for its rules; docs/sprites.md). */
#include "gfx_blit.h"
#include "internal.h"

#include <stdlib.h>
#include <string.h>

static uint8_t nib(const uint8_t *p, long i)
{
    return (i & 1) ? (uint8_t)(p[i >> 1] >> 4) : (uint8_t)(p[i >> 1] & 15);
}

static void set_nib(uint8_t *p, long i, uint8_t v)
{
    if (i & 1)
        p[i >> 1] = (uint8_t)((p[i >> 1] & 0x0F) | (v << 4));
    else
        p[i >> 1] = (uint8_t)((p[i >> 1] & 0xF0) | (v & 15));
}

void gfx_blits_reset(gfx_blits *bl)
{
    for (int n = 1; n <= GFX_BLITS; n++)
        gfx_blit_close(bl, n);
}

void gfx_blit_install(gfx_blits *bl, int n, int w, int h, uint8_t *p)
{
    bl->b[n].w = w;
    bl->b[n].h = h;
    bl->b[n].p = p;
}

gfx_status gfx_blit_close(gfx_blits *bl, int n)
{
    if (n < 1 || n > GFX_BLITS)
        return GFX_ERR_RANGE;
    if (!bl->b[n].p)
        return GFX_ERR_SPRITE_NOT_IN_USE;
    free(bl->b[n].p);
    memset(&bl->b[n], 0, sizeof bl->b[n]);
    return GFX_OK;
}

/* The RGB121 index a stored value stands for (MODE 1: 0 black, 1 white). */
static uint8_t index_of(const gfx_surf *s, uint8_t v)
{
    return s->bpp == 1 ? (uint8_t)(v ? 15 : 0) : v;
}

gfx_status gfx_blit_read(gfx_blits *bl, gfx_state *gs, int n, int x, int y, int w,
                         int h)
{
    if (n < 1 || n > GFX_BLITS)
        return GFX_ERR_RANGE;
    if (w < 1 || h < 1)
        return GFX_OK;
    long long x1 = x, y1 = y, ww = w, hh = h;
    if (x1 < 0) {
        ww += x1;
        x1 = 0;
    }
    if (y1 < 0) {
        hh += y1;
        y1 = 0;
    }
    if (x1 + ww > gs->hres)
        ww = gs->hres - x1;
    if (y1 + hh > gs->vres)
        hh = gs->vres - y1;
    if (ww < 1 || hh < 1)
        return GFX_OK;
    if (bl->b[n].p)
        return GFX_ERR_SPRITE_IN_USE;
    uint8_t *p = calloc(((size_t)ww * (size_t)hh + 1) / 2, 1);
    if (!p)
        return GFX_ERR_NO_MEMORY;
    gfx_surf s = gfx_surf_of(gs, gs->target);
    long i = 0;
    for (long long r = 0; r < hh; r++)
        for (long long c = 0; c < ww; c++, i++)
            set_nib(p, i, index_of(&s, gfx_surf_get(&s, (int)(x1 + c), (int)(y1 + r))));
    gfx_blit_install(bl, n, (int)ww, (int)hh, p);
    return GFX_OK;
}

gfx_status gfx_blit_write(gfx_blits *bl, gfx_state *gs, int n, int x, int y,
                          int mode)
{
    if (n < 1 || n > GFX_BLITS || mode < 0 || mode > 7)
        return GFX_ERR_RANGE;
    const gfx_blit_buf *b = &bl->b[n];
    if (!b->p)
        return GFX_ERR_SPRITE_NOT_IN_USE;
    gfx_surf s = gfx_surf_target(gs);
    for (int r = 0; r < b->h; r++) {
        int sy = (mode & 2) ? b->h - 1 - r : r;
        for (int c = 0; c < b->w; c++) {
            int sx = (mode & 1) ? b->w - 1 - c : c;
            uint8_t v = nib(b->p, (long)sy * b->w + sx);
            if ((mode & 4) && v == 0)
                continue; /* black is transparent */
            gfx_surf_put(&s, x + c, y + r, gfx_surf_ink(&s, v));
        }
    }
    return GFX_OK;
}

gfx_status gfx_blit_resize(gfx_state *gs, gfx_buf from, gfx_buf to, int sx, int sy,
                           int sw, int sh, int dx, int dy, int dw, int dh, int skip)
{
    if (gs->bpp != 4)
        return GFX_ERR_MONO;
    if (!gs->buf[from] || !gs->buf[to] || skip < -1 || skip > 15)
        return GFX_ERR_RANGE;
    if (sw < 1 || sh < 1 || dw < 1 || dh < 1)
        return GFX_OK;
    int W = gs->hres, H = gs->vres;
    if (sx < 0 || sy < 0 || (long long)sx + sw > W || (long long)sy + sh > H)
        return GFX_ERR_RANGE;
    long long x0 = dx < 0 ? 0 : dx, y0 = dy < 0 ? 0 : dy;
    long long x1 = (long long)dx + dw, y1 = (long long)dy + dh;
    if (x1 > W)
        x1 = W;
    if (y1 > H)
        y1 = H;
    if (x0 >= x1 || y0 >= y1)
        return GFX_OK;
    gfx_surf s = gfx_surf_of(gs, from), d = gfx_surf_of(gs, to);
    if (gfx_buf_shown(to))
        gs->n_drawn = true;
    /* an overlap in one buffer samples a copy of the source */
    uint8_t *copy = NULL;
    if (from == to && x0 < sx + sw && x1 > sx && y0 < sy + sh && y1 > sy) {
        copy = malloc(((size_t)sw * (size_t)sh + 1) / 2);
        if (!copy)
            return GFX_ERR_NO_MEMORY;
        long i = 0;
        for (int r = 0; r < sh; r++)
            for (int c = 0; c < sw; c++, i++)
                set_nib(copy, i, gfx_surf_get(&s, sx + c, sy + r));
    }
    int64_t ystep = ((int64_t)sh << 16) / dh;
    int64_t yfp = (((int64_t)(y0 - dy) * sh) << 16) / dh;
    int64_t xstep = ((int64_t)sw << 16) / dw;
    int64_t xfp0 = (((int64_t)(x0 - dx) * sw) << 16) / dw;
    for (long long y = y0; y < y1; y++, yfp += ystep) {
        int r = (int)(yfp >> 16);
        r = r < 0 ? 0 : r >= sh ? sh - 1 : r;
        int64_t xfp = xfp0;
        for (long long x = x0; x < x1; x++, xfp += xstep) {
            int c = (int)(xfp >> 16);
            c = c < 0 ? 0 : c >= sw ? sw - 1 : c;
            uint8_t v = copy ? nib(copy, (long)r * sw + c) : gfx_surf_get(&s, sx + c, sy + r);
            if (skip >= 0 && v == skip)
                continue;
            gfx_surf_put(&d, (int)x, (int)y, v);
        }
    }
    free(copy);
    return GFX_OK;
}
