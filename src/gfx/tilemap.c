/* tilemap.c - the TILEMAP engine (gfx_tilemap.h): maps of 16-bit cells,
 * their attribute tables, drawing through the tile set picture, the
 * collision queries and the 64 tile sprites. Coordinates are worked in
 * long long so any int arguments are safe. */
#include "gfx_tilemap.h"
#include "internal.h"

#include <stdlib.h>
#include <string.h>

void gfx_tilemaps_init(gfx_tilemaps *t, const ray_alloc *mem)
{
    memset(t, 0, sizeof *t);
    t->mem = gfx_mem_hooks(mem);
}

void gfx_tilemap_destroy(gfx_tilemaps *t, int id)
{
    gfx_tilemap *m = &t->map[id];
    if (m->cells)
        t->mem.release(t->mem.ctx, m->cells);
    if (m->attrs)
        t->mem.release(t->mem.ctx, m->attrs);
    memset(m, 0, sizeof *m);
}

void gfx_tilemaps_close(gfx_tilemaps *t)
{
    if (!t->mem.release)
        return; /* never initialised */
    for (int i = 0; i < GFX_TILEMAPS; i++)
        gfx_tilemap_destroy(t, i);
    memset(t->spr, 0, sizeof t->spr);
}

static uint16_t *words_of(gfx_tilemaps *t, const int64_t *v, size_t n)
{
    uint16_t *w = t->mem.alloc(t->mem.ctx, n * sizeof *w);
    if (w)
        for (size_t i = 0; i < n; i++)
            w[i] = (uint16_t)(uint64_t)v[i]; /* the firmware's uint16_t cast */
    return w;
}

gfx_status gfx_tilemap_create(gfx_tilemaps *t, int id, int slot, int tile_w, int tile_h,
                              int tiles_per_row, int cols, int rows, const int64_t *cells)
{
    gfx_tilemap_destroy(t, id);
    uint16_t *c = words_of(t, cells, (size_t)cols * (size_t)rows);
    if (!c)
        return GFX_ERR_NO_MEMORY;
    gfx_tilemap *m = &t->map[id];
    m->cells = c;
    m->slot = slot;
    m->tile_w = tile_w;
    m->tile_h = tile_h;
    m->tiles_per_row = tiles_per_row;
    m->cols = cols;
    m->rows = rows;
    m->active = true;
    return GFX_OK;
}

gfx_status gfx_tilemap_attr(gfx_tilemaps *t, int id, const int64_t *vals, int n)
{
    gfx_tilemap *m = &t->map[id];
    if (m->attrs)
        t->mem.release(t->mem.ctx, m->attrs);
    m->attrs = NULL;
    m->nattrs = 0;
    uint16_t *a = words_of(t, vals, (size_t)n);
    if (!a)
        return GFX_ERR_NO_MEMORY;
    m->attrs = a;
    m->nattrs = n;
    return GFX_OK;
}

static long long floordiv(long long a, long long b)
{
    long long q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

static long long max_ll(long long a, long long b)
{
    return a > b ? a : b;
}

static long long min_ll(long long a, long long b)
{
    return a < b ? a : b;
}

/* Copies the tile set's pixels (tx, ty) .. (tx + w - 1, ty + h - 1) to
 * (dx, dy) of s, inside the clip rectangle [cx0, cx1) x [cy0, cy1) (already
 * inside s) and inside the picture; `transparent` pixels skipped. */
static void put_tile(const gfx_surf *s, const gfx_tileset *ts, long long tx, long long ty,
                     long long w, long long h, long long dx, long long dy, long long cx0,
                     long long cy0, long long cx1, long long cy1, int transparent)
{
    long long x0 = max_ll(max_ll(dx, cx0), dx - tx);
    long long x1 = min_ll(min_ll(dx + w, cx1), dx - tx + ts->w);
    long long y0 = max_ll(max_ll(dy, cy0), dy - ty);
    long long y1 = min_ll(min_ll(dy + h, cy1), dy - ty + ts->h);
    if (x0 >= x1)
        return;
    size_t sstride = ((size_t)ts->w + 1) / 2;
    long long sx0 = tx + x0 - dx;
    if (s->bpp != 4) { /* MODE 1 (TILEMAP refuses it; kept correct anyway) */
        for (long long y = y0; y < y1; y++) {
            const uint8_t *src = ts->pixels + (size_t)(ty + y - dy) * sstride;
            for (long long x = x0, sx = sx0; x < x1; x++, sx++) {
                uint8_t v = (uint8_t)((sx & 1) ? src[sx >> 1] >> 4 : src[sx >> 1] & 15);
                if (v != transparent)
                    gfx_surf_put(s, (int)x, (int)y, v);
            }
        }
        return;
    }
    bool same = ((sx0 ^ x0) & 1) == 0;
    for (long long y = y0; y < y1; y++) {
        const uint8_t *src = ts->pixels + (size_t)(ty + y - dy) * sstride;
        uint8_t *row = s->p + (size_t)y * (size_t)s->stride;
        long long x = x0, sx = sx0;
        if (transparent >= 0) {
            for (; x < x1; x++, sx++) {
                uint8_t v = (uint8_t)((sx & 1) ? src[sx >> 1] >> 4 : src[sx >> 1] & 15);
                if (v == transparent)
                    continue;
                uint8_t *d = &row[x >> 1];
                *d = (x & 1) ? (uint8_t)((*d & 0x0F) | (v << 4)) : (uint8_t)((*d & 0xF0) | v);
            }
            continue;
        }
        if (x & 1) { /* a leading high nibble */
            uint8_t v = (uint8_t)((sx & 1) ? src[sx >> 1] >> 4 : src[sx >> 1] & 15);
            row[x >> 1] = (uint8_t)((row[x >> 1] & 0x0F) | (v << 4));
            x++;
            sx++;
        }
        long long whole = (x1 - x) >> 1;
        if (whole > 0) {
            if (same) { /* the nibbles line up: whole bytes (blit121's fast path) */
                memcpy(row + (x >> 1), src + (sx >> 1), (size_t)whole);
            } else { /* each byte from the high and the next low nibble */
                uint8_t *d = row + (x >> 1);
                const uint8_t *q = src + (sx >> 1);
                for (long long k = 0; k < whole; k++)
                    d[k] = (uint8_t)((q[k] >> 4) | (q[k + 1] << 4));
            }
            x += 2 * whole;
            sx += 2 * whole;
        }
        if (x < x1) { /* a trailing low nibble */
            uint8_t v = (uint8_t)((sx & 1) ? src[sx >> 1] >> 4 : src[sx >> 1] & 15);
            row[x >> 1] = (uint8_t)((row[x >> 1] & 0xF0) | v);
        }
    }
}

static bool tile_origin(const gfx_tilemap *m, int tile, long long *tx, long long *ty)
{
    if (tile == 0)
        return false;
    *tx = (long long)((tile - 1) % m->tiles_per_row) * m->tile_w;
    *ty = (long long)((tile - 1) / m->tiles_per_row) * m->tile_h;
    return true;
}

void gfx_tilemap_draw(gfx_state *gs, gfx_tilemaps *t, int id, gfx_buf dest,
                      const gfx_tileset *ts, int vx, int vy, int sx, int sy, int vw, int vh,
                      int transparent)
{
    gfx_tilemap *m = &t->map[id];
    m->view_x = vx;
    m->view_y = vy;
    if (!ts || !ts->pixels || vw < 1 || vh < 1)
        return;
    gfx_buf b = gfx_fb_resolve(gs, dest);
    gfx_surf s = gfx_surf_of(gs, b);
    if (gfx_buf_shown(b))
        gs->n_drawn = true;
    /* the clip: the viewport on the buffer */
    long long cx0 = max_ll(sx, 0), cy0 = max_ll(sy, 0);
    long long cx1 = min_ll((long long)sx + vw, s.w), cy1 = min_ll((long long)sy + vh, s.h);
    if (cx0 >= cx1 || cy0 >= cy1)
        return;
    /* the world pixels that land in the clip, and their cells (on the map) */
    long long wx0 = cx0 - sx + vx, wx1 = cx1 - 1 - sx + vx;
    long long wy0 = cy0 - sy + vy, wy1 = cy1 - 1 - sy + vy;
    long long c0 = max_ll(floordiv(wx0, m->tile_w), 0);
    long long c1 = min_ll(floordiv(wx1, m->tile_w), m->cols - 1);
    long long r0 = max_ll(floordiv(wy0, m->tile_h), 0);
    long long r1 = min_ll(floordiv(wy1, m->tile_h), m->rows - 1);
    for (long long r = r0; r <= r1; r++)
        for (long long c = c0; c <= c1; c++) {
            long long tx, ty;
            if (!tile_origin(m, m->cells[c + r * m->cols], &tx, &ty))
                continue;
            long long dx = sx + c * m->tile_w - vx, dy = sy + r * m->tile_h - vy;
            put_tile(&s, ts, tx, ty, m->tile_w, m->tile_h, dx, dy, cx0, cy0, cx1, cy1,
                     transparent);
        }
}

void gfx_tilemap_scroll(gfx_tilemaps *t, int id, int dx, int dy, int hres, int vres)
{
    gfx_tilemap *m = &t->map[id];
    long long x = (long long)m->view_x + dx, y = (long long)m->view_y + dy;
    long long max_x = (long long)m->cols * m->tile_w - hres;
    long long max_y = (long long)m->rows * m->tile_h - vres;
    if (x < 0)
        x = 0;
    if (y < 0)
        y = 0;
    if (max_x > 0 && x > max_x)
        x = max_x;
    if (max_y > 0 && y > max_y)
        y = max_y;
    /* [compat] a huge step saturates instead of wrapping the int */
    m->view_x = (int)min_ll(x, 2147483647LL);
    m->view_y = (int)min_ll(y, 2147483647LL);
}

int gfx_tilemap_tile(const gfx_tilemaps *t, int id, int px, int py)
{
    const gfx_tilemap *m = &t->map[id];
    long long c = floordiv(px, m->tile_w), r = floordiv(py, m->tile_h);
    if (c < 0 || c >= m->cols || r < 0 || r >= m->rows)
        return 0;
    return m->cells[c + r * m->cols];
}

int gfx_tilemap_collision(const gfx_tilemaps *t, int id, int x, int y, int w, int h,
                          int64_t mask)
{
    const gfx_tilemap *m = &t->map[id];
    if (w < 1 || h < 1)
        return 0;
    long long c0 = max_ll(floordiv(x, m->tile_w), 0);
    long long c1 = min_ll(floordiv((long long)x + w - 1, m->tile_w), m->cols - 1);
    long long r0 = max_ll(floordiv(y, m->tile_h), 0);
    long long r1 = min_ll(floordiv((long long)y + h - 1, m->tile_h), m->rows - 1);
    for (long long r = r0; r <= r1; r++)
        for (long long c = c0; c <= c1; c++) {
            int tile = m->cells[c + r * m->cols];
            if (tile == 0)
                continue;
            if (mask == 0)
                return tile;
            if (m->attrs && tile <= m->nattrs && (m->attrs[tile - 1] & mask))
                return tile;
        }
    return 0;
}

int gfx_tilemap_attr_of(const gfx_tilemaps *t, int id, int tile)
{
    const gfx_tilemap *m = &t->map[id];
    if (!m->attrs || tile < 1 || tile > m->nattrs)
        return 0;
    return m->attrs[tile - 1];
}

void gfx_tm_sprites_draw(gfx_state *gs, gfx_tilemaps *t, gfx_buf dest,
                         const gfx_tileset *(*ts_of)(void *ctx, int slot), void *ctx,
                         int transparent)
{
    gfx_buf b = gfx_fb_resolve(gs, dest);
    gfx_surf s = gfx_surf_of(gs, b);
    if (gfx_buf_shown(b))
        gs->n_drawn = true;
    for (int i = 0; i < GFX_TM_SPRITES; i++) {
        const gfx_tm_sprite *sp = &t->spr[i];
        const gfx_tilemap *m = &t->map[sp->map];
        long long tx, ty;
        if (!sp->active || !m->active || !tile_origin(m, sp->tile, &tx, &ty))
            continue;
        const gfx_tileset *ts = ts_of(ctx, m->slot);
        if (!ts || !ts->pixels)
            continue;
        put_tile(&s, ts, tx, ty, m->tile_w, m->tile_h, sp->x, sp->y, 0, 0, s.w, s.h,
                 transparent);
    }
}

int gfx_tm_sprite_hit(const gfx_tilemaps *t, int a, int b)
{
    const gfx_tm_sprite *p = &t->spr[a], *q = &t->spr[b];
    /* a destroyed map has tile size 0, as the firmware's zeroed slot */
    int w1 = t->map[p->map].tile_w, h1 = t->map[p->map].tile_h;
    int w2 = t->map[q->map].tile_w, h2 = t->map[q->map].tile_h;
    return p->x < q->x + w2 && p->x + w1 > q->x && p->y < q->y + h2 && p->y + h1 > q->y;
}
