/* The display model: modes, the buffers N/F/L/T/2, the write target,
 * FRAMEBUFFER COPY/CLOSE, BLIT FRAMEBUFFER and compositing for
 * presentation. Owns every buffer allocation of gfx. */
#include "internal.h"

#include <stdlib.h>
#include <string.h>

static void *std_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    return malloc(bytes);
}

static void std_release(void *ctx, void *block)
{
    (void)ctx;
    free(block);
}

static const char *const status_text[GFX_STATUS_COUNT] = {
    [GFX_OK] = "ok",
    [GFX_ERR_NO_MEMORY] = "not enough memory",
    [GFX_ERR_MODE] = "no such mode in this edition",
    [GFX_ERR_RANGE] = "argument out of range",
    [GFX_ERR_BAD_BUFFER] = "buffer code not allowed here",
    [GFX_ERR_FB_EXISTS] = "framebuffer already exists",
    [GFX_ERR_FB2_EXISTS] = "framebuffer 2 already exists",
    [GFX_ERR_NO_F] = "frame buffer not created",
    [GFX_ERR_NO_L] = "layer not created",
    [GFX_ERR_NO_T] = "top layer not created",
    [GFX_ERR_NO_2] = "framebuffer 2 not created",
    [GFX_ERR_SAME_BUFFER] = "source and destination are the same buffer",
    [GFX_ERR_NO_FONT] = "no such font",
    [GFX_ERR_JUSTIFY] = "bad justification",
    [GFX_ERR_MONO] = "the display mode has 1 bit a pixel",
    [GFX_ERR_SPRITE_IN_USE] = "sprite buffer already in use",
    [GFX_ERR_SPRITE_NOT_IN_USE] = "sprite buffer not in use",
    [GFX_ERR_SPRITE_MAX] = "more than 64 sprite buffers",
    [GFX_ERR_SPR_SYNTAX] = "bad sprite file header",
    [GFX_ERR_SPR_SIZE] = "sprite size out of range",
    [GFX_ERR_SPR_SHORT] = "sprite file too short",
    [GFX_ERR_SPRITE_MSG] = "sprite engine refused",
    [GFX_ERR_FILE_NOT_FOUND] = "file not found",
    [GFX_ERR_FILE_READ] = "file cannot be read",
    [GFX_ERR_MODE_RES] = "mode not available in this resolution",
};

const char *gfx_status_text(gfx_status status)
{
    if ((unsigned)status >= GFX_STATUS_COUNT || !status_text[status])
        return "unknown status";
    return status_text[status];
}

gfx_status gfx_buf_from_char(char c, gfx_buf *out)
{
    switch (c) {
    case 'N': case 'n': *out = GFX_BUF_N; return GFX_OK;
    case 'F': case 'f': *out = GFX_BUF_F; return GFX_OK;
    case 'L': case 'l': *out = GFX_BUF_L; return GFX_OK;
    case 'T': case 't': *out = GFX_BUF_T; return GFX_OK;
    case '2': *out = GFX_BUF_2; return GFX_OK;
    default: return GFX_ERR_BAD_BUFFER;
    }
}

static void release(gfx_state *gs, gfx_buf b)
{
    if (gs->buf[b]) {
        gs->mem.release(gs->mem.ctx, gs->buf[b]);
        gs->buf[b] = NULL;
    }
}

/* A new zeroed buffer of the current mode's size, or NULL. */
static uint8_t *fresh(gfx_state *gs, size_t bytes)
{
    uint8_t *p = gs->mem.alloc(gs->mem.ctx, bytes);
    if (p)
        memset(p, 0, bytes);
    return p;
}

ray_alloc gfx_mem_hooks(const ray_alloc *mem)
{
    if (mem && mem->alloc && mem->release)
        return *mem;
    ray_alloc std = {.alloc = std_alloc, .release = std_release};
    return std;
}

gfx_status gfx_init(gfx_state *gs, const ray_alloc *mem)
{
    memset(gs, 0, sizeof *gs);
    gs->mem = gfx_mem_hooks(mem);
    gs->edition = GFX_ED_VGA;
    gs->res_w = 640;
    gs->res_h = 480;
    gfx_fonts_builtin(gs);
    return gfx_mode(gs, GFX_MODE_BOOT);
}

void gfx_free(gfx_state *gs)
{
    if (!gs->mem.release)
        return;
    for (int b = 0; b < GFX_BUF_COUNT; b++)
        release(gs, (gfx_buf)b);
    if (gs->tile_fg)
        gs->mem.release(gs->mem.ctx, gs->tile_fg);
    gs->tile_fg = gs->tile_bg = NULL;
}

gfx_status gfx_configure(gfx_state *gs, gfx_edition edition, int res_w,
                         int res_h)
{
    if (res_w == 0 && res_h == 0) {
        res_w = edition == GFX_ED_LCD ? 320 : 640;
        res_h = edition == GFX_ED_LCD ? 320 : 480;
    }
    if (!gfx_resolution_ok(edition, res_w, res_h))
        return GFX_ERR_RANGE;
    gfx_edition e0 = gs->edition;
    int w0 = gs->res_w, h0 = gs->res_h;
    gs->edition = edition;
    gs->res_w = res_w;
    gs->res_h = res_h;
    gfx_fonts_edition(gs);
    gfx_status st = gfx_mode(gs, GFX_MODE_BOOT);
    if (st != GFX_OK) {
        gs->edition = e0;
        gs->res_w = w0;
        gs->res_h = h0;
        gfx_fonts_edition(gs);
    }
    return st;
}

/* The font setmode() starts a mode with: font 7 in the half-size modes,
 * font 1 otherwise, except at the HDMI build's 1280x720 and 1024x768
 * (neither "FullColour" nor "MediumRes"), where MODE 1 starts in font 3. */
static int boot_font(const gfx_state *gs, int n)
{
    bool big = gs->edition == GFX_ED_HDMI && gs->res_w >= 1024 && gs->res_h >= 720;
    if (n == 2 || n == 4 || n == 5)
        return 7;
    return big && n == 1 ? 3 : 1;
}

gfx_status gfx_mode(gfx_state *gs, int n)
{
    int w, h;
    gfx_fmt fmt;
    gfx_status st = gfx_mode_geometry(gs->edition, gs->res_w, gs->res_h, n,
                                      &w, &h, &fmt);
    if (st != GFX_OK)
        return st;
    int bpp = fmt == GFX_FMT_MONO ? 1 : fmt == GFX_FMT_121 ? 4
              : fmt == GFX_FMT_332 ? 8 : 16;
    int stride = w * bpp / 8;
    size_t bytes = (size_t)stride * (size_t)h;
    uint8_t *display = fresh(gs, bytes);
    if (!display)
        return GFX_ERR_NO_MEMORY;
    uint8_t *tiles = NULL;
    int tiles_x = (w + 7) / 8;
    size_t cap = (size_t)tiles_x * (size_t)((h + 7) / 8);
    if (fmt == GFX_FMT_MONO) {
        tiles = fresh(gs, 2 * cap);
        if (!tiles) {
            gs->mem.release(gs->mem.ctx, display);
            return GFX_ERR_NO_MEMORY;
        }
    }
    if (gs->tile_fg)
        gs->mem.release(gs->mem.ctx, gs->tile_fg);
    gs->tile_fg = tiles;
    gs->tile_bg = tiles ? tiles + cap : NULL;
    gs->tiles_cap = tiles ? cap : 0;
    gs->tiles_x = tiles ? tiles_x : 0;
    gs->font = boot_font(gs, n);
    int fw = 8, fh = 12;
    gfx_font_cell(gs, gs->font, &fw, &fh);
    gs->tile_h = fh < 8 ? 8 : fh; /* the boot font's height */
    gs->tiles_y = tiles ? (h + gs->tile_h - 1) / gs->tile_h : 0;
    if (tiles) /* white on black, the firmware's default colours */
        memset(tiles, 15, cap);
    for (int b = 0; b < GFX_BUF_COUNT; b++)
        release(gs, (gfx_buf)b);
    gs->buf[GFX_BUF_N] = display;
    gs->mode = n;
    gs->hres = w;
    gs->vres = h;
    gs->fmt = fmt;
    gs->bpp = bpp;
    gs->stride = stride;
    gs->bytes = bytes;
    gs->target = GFX_BUF_N;
    memset(gs->transparent, 0, sizeof gs->transparent);
    gs->fg = 0xFFFFFF;
    gs->bg = 0x000000;
    gs->font_scale = 1;
    gs->cursor_x = gs->cursor_y = 0;
    gs->last_x = gs->last_y = 0;
    gs->n_drawn = true;
    return GFX_OK;
}

gfx_status gfx_fb_create(gfx_state *gs, gfx_buf which)
{
    if (which != GFX_BUF_F && which != GFX_BUF_2)
        return GFX_ERR_BAD_BUFFER;
    if (gs->buf[which])
        return which == GFX_BUF_F ? GFX_ERR_FB_EXISTS : GFX_ERR_FB2_EXISTS;
    gs->buf[which] = fresh(gs, gfx_buf_bytes(gs, which));
    return gs->buf[which] ? GFX_OK : GFX_ERR_NO_MEMORY;
}

gfx_status gfx_fb_layer(gfx_state *gs, bool top, int transparent)
{
    gfx_buf which = top ? GFX_BUF_T : GFX_BUF_L;
    if (transparent < 0 || transparent > (gs->bpp == 8 ? 255 : 15))
        return GFX_ERR_RANGE;
    if (gs->buf[which])
        return GFX_ERR_FB_EXISTS;
    uint8_t *p = fresh(gs, gfx_buf_bytes(gs, which));
    if (!p)
        return GFX_ERR_NO_MEMORY;
    gs->buf[which] = p;
    gs->transparent[which] = (uint8_t)transparent;
    gfx_surf s = gfx_surf_of(gs, which);
    gfx_surf_rect(&s, 0, 0, s.w - 1, s.h - 1,
                  gfx_surf_ink(&s, (uint32_t)transparent));
    return GFX_OK;
}

gfx_status gfx_fb_write(gfx_state *gs, gfx_buf which)
{
    static const gfx_status missing[GFX_BUF_COUNT] = {
        GFX_OK, GFX_ERR_NO_F, GFX_ERR_NO_L, GFX_ERR_NO_T, GFX_ERR_NO_2};
    if ((unsigned)which >= GFX_BUF_COUNT)
        return GFX_ERR_BAD_BUFFER;
    if (!gs->buf[which])
        return missing[which];
    gs->target = which;
    return GFX_OK;
}

gfx_buf gfx_fb_resolve(const gfx_state *gs, gfx_buf which)
{
    if ((unsigned)which >= GFX_BUF_COUNT || !gs->buf[which])
        return GFX_BUF_N;
    return which;
}

gfx_status gfx_fb_copy(gfx_state *gs, gfx_buf from, gfx_buf to, bool *to_n)
{
    gfx_buf src = gfx_fb_resolve(gs, from), dst = gfx_fb_resolve(gs, to);
    if (to_n)
        *to_n = false;
    if (src == dst)
        return GFX_ERR_SAME_BUFFER;
    if (gs->edition == GFX_ED_LCD)
        gfx_lcd_copy(gs, src, dst);
    else
        memcpy(gs->buf[dst], gs->buf[src], gs->bytes);
    if (gfx_buf_shown(dst))
        gs->n_drawn = true;
    if (dst == GFX_BUF_N) {
        gs->copies_to_n++;
        if (to_n)
            *to_n = true;
    }
    return GFX_OK;
}

gfx_status gfx_fb_close(gfx_state *gs, gfx_buf which)
{
    if ((unsigned)which >= GFX_BUF_COUNT || which == GFX_BUF_N)
        return GFX_ERR_BAD_BUFFER;
    if (gs->buf[which] && (which == GFX_BUF_L || which == GFX_BUF_T))
        gs->n_drawn = true; /* the screen loses a layer */
    release(gs, which);
    if (gs->target == which)
        gs->target = GFX_BUF_N;
    return GFX_OK;
}

void gfx_fb_close_all(gfx_state *gs)
{
    for (int b = GFX_BUF_F; b < GFX_BUF_COUNT; b++)
        gfx_fb_close(gs, (gfx_buf)b);
    gs->target = GFX_BUF_N;
}

/* Clips one axis of a blit: shifts both starts and shortens the length so
 * that [in, in + len) fits [0, in_max) and [out, out + len) fits
 * [0, out_max). Works in long long so no int can overflow. */
static bool clip_axis(long long *in, long long *out, long long *len,
                      int in_max, int out_max)
{
    long long d = 0;
    if (*in < 0)
        d = -*in;
    if (*out + d < 0)
        d = -*out;
    *in += d;
    *out += d;
    *len -= d;
    if (*in + *len > in_max)
        *len = in_max - *in;
    if (*out + *len > out_max)
        *len = out_max - *out;
    return *len > 0;
}

gfx_status gfx_blit(gfx_state *gs, gfx_buf from, gfx_buf to, int xin, int yin,
                    int xout, int yout, int w, int h, int skip)
{
    if (skip > 15)
        return GFX_ERR_RANGE;
    gfx_buf sb = gfx_fb_resolve(gs, from), db = gfx_fb_resolve(gs, to);
    gfx_surf s = gfx_surf_of(gs, sb), d = gfx_surf_of(gs, db);
    long long x0 = xin, y0 = yin, x1 = xout, y1 = yout, cw = w, ch = h;
    if (w <= 0 || h <= 0 || !clip_axis(&x0, &x1, &cw, s.w, d.w) ||
        !clip_axis(&y0, &y1, &ch, s.h, d.h))
        return GFX_OK;
    if (gfx_buf_shown(db))
        gs->n_drawn = true;
    long skipv = skip < 0 ? -1 : (long)gfx_surf_ink(&s, (uint32_t)skip);
    /* Same buffer: walk away from the overlap so no source pixel is
     * overwritten before it is read. */
    bool back_y = sb == db && y1 > y0;
    bool back_x = sb == db && y1 == y0 && x1 > x0;
    /* Every pixel copied as it is: row by row, bytes at once where they
     * line up (BLIT FRAMEBUFFER F, N of a whole view, every frame). */
    if (skipv < 0 && s.fmt == d.fmt && s.bpp == d.bpp && s.bpp != 1 &&
        !(sb == db && y1 == y0)) {
        for (long long j = 0; j < ch; j++) {
            long long jj = back_y ? ch - 1 - j : j;
            gfx_surf_copy_row(&d, (int)x1, (int)(y1 + jj), &s, (int)x0,
                              (int)(y0 + jj), (int)cw);
        }
        return GFX_OK;
    }
    for (long long j = 0; j < ch; j++) {
        long long jj = back_y ? ch - 1 - j : j;
        for (long long i = 0; i < cw; i++) {
            long long ii = back_x ? cw - 1 - i : i;
            gfx_ink v = gfx_surf_get(&s, (int)(x0 + ii), (int)(y0 + jj));
            if ((long)v == skipv)
                continue;
            if (s.fmt != d.fmt) /* an LCD's 4-bit buffer and its panel */
                v = gfx_surf_colour(&d, (int32_t)gfx_fmt_read(s.fmt, v));
            gfx_surf_put(&d, (int)(x1 + ii), (int)(y1 + jj), v);
        }
    }
    return GFX_OK;
}

gfx_status gfx_target_view(gfx_state *gs, ray_fb *out)
{
    if (gs->bpp != 4)
        return GFX_ERR_MONO;
    if (gfx_buf_shown(gs->target))
        gs->n_drawn = true;
    out->pixels = gs->buf[gs->target];
    out->width = gs->hres;
    out->height = gs->vres;
    out->stride = gs->stride;
    return GFX_OK;
}

size_t gfx_composite_bytes(const gfx_state *gs)
{
    return (size_t)(gs->hres / 2) * (size_t)gs->vres;
}

bool gfx_deep(const gfx_state *gs)
{
    return gs->bpp > 4;
}

/* The stored value the screen shows at (x, y): T over L over N. */
static gfx_ink shown_at(const gfx_state *gs, const gfx_surf *n,
                        const gfx_surf *l, const gfx_surf *t, int x, int y)
{
    if (t->p) {
        gfx_ink v = gfx_surf_get(t, x, y);
        if (v != gs->transparent[GFX_BUF_T])
            return v;
    }
    if (l->p) {
        gfx_ink v = gfx_surf_get(l, x, y);
        if (v != gs->transparent[GFX_BUF_L])
            return v;
    }
    return gfx_surf_get(n, x, y);
}

void gfx_composite_rgb(const gfx_state *gs, const uint8_t pal16[16][3],
                       uint32_t *out)
{
    if (gs->bpp <= 4) { /* the 16-colour image, through the palette */
        size_t rb = (size_t)(gs->hres / 2), need = rb * (size_t)gs->vres;
        uint8_t *tmp = gs->mem.alloc(gs->mem.ctx, need ? need : 1);
        if (!tmp) {
            memset(out, 0, sizeof *out * (size_t)gs->hres * (size_t)gs->vres);
            return;
        }
        gfx_composite(gs, tmp);
        for (int y = 0; y < gs->vres; y++)
            for (int x = 0; x < gs->hres; x++) {
                uint8_t b = tmp[(size_t)y * rb + (size_t)(x / 2)];
                out[(size_t)y * (size_t)gs->hres + (size_t)x] = gfx_fmt_show(
                    GFX_FMT_121, (x & 1) ? b >> 4 : b & 15, pal16);
            }
        gs->mem.release(gs->mem.ctx, tmp);
        return;
    }
    gfx_surf n = gfx_surf_of(gs, GFX_BUF_N), none = n;
    none.p = NULL;
    bool lcd = gs->edition == GFX_ED_LCD; /* its layer is only a buffer */
    gfx_surf l = gs->buf[GFX_BUF_L] && !lcd ? gfx_surf_of(gs, GFX_BUF_L) : none;
    gfx_surf t = gs->buf[GFX_BUF_T] && !lcd ? gfx_surf_of(gs, GFX_BUF_T) : none;
    for (int y = 0; y < gs->vres; y++)
        for (int x = 0; x < gs->hres; x++)
            out[(size_t)y * (size_t)gs->hres + (size_t)x] =
                gfx_fmt_show(gs->fmt, shown_at(gs, &n, &l, &t, x, y), pal16);
}

void gfx_map_set(gfx_state *gs, const uint8_t *m)
{
    gs->map_on = m != NULL;
    for (int i = 0; i < 16; i++)
        gs->map16[i] = m ? (uint8_t)(m[i] & 15) : (uint8_t)i;
    gs->n_drawn = true;
}

/* MAP: each code of the 16-colour image shown as its mapped code */
static void apply_map(const gfx_state *gs, uint8_t *out, size_t bytes)
{
    uint8_t lut[256];
    for (int v = 0; v < 256; v++)
        lut[v] = (uint8_t)(gs->map16[v & 15] | gs->map16[v >> 4] << 4);
    for (size_t i = 0; i < bytes; i++)
        out[i] = lut[out[i]];
}

void gfx_composite(const gfx_state *gs, uint8_t *out)
{
    size_t row_bytes = (size_t)(gs->hres / 2);
    if (gs->bpp > 4) { /* the nearest of the 16 colours, for 4-bit users */
        gfx_surf n = gfx_surf_of(gs, GFX_BUF_N), none = n;
        none.p = NULL;
        bool lcd = gs->edition == GFX_ED_LCD;
        gfx_surf l = gs->buf[GFX_BUF_L] && !lcd ? gfx_surf_of(gs, GFX_BUF_L) : none;
        gfx_surf t = gs->buf[GFX_BUF_T] && !lcd ? gfx_surf_of(gs, GFX_BUF_T) : none;
        memset(out, 0, row_bytes * (size_t)gs->vres);
        for (int y = 0; y < gs->vres; y++)
            for (int x = 0; x < gs->hres; x++) {
                uint8_t v = gfx_rgb121(gfx_fmt_read(gs->fmt, shown_at(gs, &n, &l, &t, x, y)));
                out[(size_t)y * row_bytes + (size_t)(x / 2)] |= (uint8_t)((x & 1) ? v << 4 : v);
            }
        return;
    }
    if (gs->bpp == 1) {
        gfx_surf n = gfx_surf_of(gs, GFX_BUF_N);
        for (int y = 0; y < gs->vres; y++) {
            size_t tile_row = (size_t)(y / gs->tile_h) * (size_t)gs->tiles_x;
            const uint8_t *fgs = gs->tile_fg + tile_row, *bgs = gs->tile_bg + tile_row;
            uint8_t *o = out + (size_t)y * row_bytes;
            for (int x = 0; x < gs->hres; x += 2) {
                /* x and x + 1 share a tile (tiles are 8 wide) */
                uint8_t fg = fgs[x >> 3], bg = bgs[x >> 3];
                uint8_t a = gfx_surf_get(&n, x, y) ? fg : bg;
                uint8_t b = x + 1 < gs->hres && gfx_surf_get(&n, x + 1, y) ? fg : bg;
                o[x >> 1] = (uint8_t)(a | b << 4);
            }
        }
        return;
    }
    memcpy(out, gs->buf[GFX_BUF_N], gs->bytes);
    const gfx_buf layers[2] = {GFX_BUF_L, GFX_BUF_T};
    for (int k = 0; k < 2; k++) {
        const uint8_t *lp = gs->buf[layers[k]];
        if (!lp)
            continue;
        uint8_t tr = gs->transparent[layers[k]];
        for (size_t i = 0; i < gs->bytes; i++) {
            uint8_t v = lp[i], o = out[i];
            if ((v & 15) != tr)
                o = (uint8_t)((o & 0xF0) | (v & 15));
            if ((v >> 4) != tr)
                o = (uint8_t)((o & 0x0F) | (v & 0xF0));
            out[i] = o;
        }
    }
    if (gs->map_on)
        apply_map(gs, out, gs->bytes);
}

bool gfx_take_n_drawn(gfx_state *gs)
{
    bool d = gs->n_drawn;
    gs->n_drawn = false;
    return d;
}
