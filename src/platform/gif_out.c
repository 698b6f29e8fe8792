/* Animated GIF writer over giflib; see gif_out.h. Frames after the first
 * are written as the rectangle that changed since the previous one, over
 * a "do not dispose" base, which keeps recordings small. */
#define _POSIX_C_SOURCE 200809L
#include "gif_out.h"

#include <errno.h>
#include <gif_lib.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "out_file.h"
#include "png_out.h"

struct plat_gif {
    FILE *f;
    bool own_file;
    plat_out out;       /* own_file: where f goes and how it gets there */
    char *path;         /* as given, for messages */
    GifFileType *gif;
    int scale;
    int w, h;           /* GIF size in frame pixels (0 before the first) */
    uint8_t *pending;   /* w x h indexes, one byte each */
    int64_t pending_cs;
    bool has_pending;
    uint8_t *shown;     /* what the GIF shows after the frames written */
    bool has_shown;
    uint8_t *row;       /* one scaled output row */
    uint8_t *idx;       /* a frame's indexes before merging */
    size_t idx_cap;
    bool started;       /* the first frame chose the palette: */
    bool deep;          /* 256 RGB332 colours (else the 16 display colours) */
    long frames;
    int write_errno;    /* first failure: errno of the write, or -1 */
};

static int out_func(GifFileType *gif, const GifByteType *buf, int len)
{
    plat_gif *g = gif->UserData;
    size_t n = fwrite(buf, 1, (size_t)len, g->f);
    if (n != (size_t)len && !g->write_errno)
        g->write_errno = errno ? errno : EIO;
    return (int)n;
}

static void say(char *err, size_t err_len, const char *path, const char *why)
{
    if (err && err_len)
        snprintf(err, err_len, "cannot write %s: %s", path, why);
}

static void fail(plat_gif *g)
{
    if (!g->write_errno)
        g->write_errno = errno ? errno : -1;
}

static plat_gif *start(FILE *f, int scale, const char *name, char *err,
                       size_t err_len)
{
    plat_gif *g = calloc(1, sizeof *g);
    if (!g) {
        say(err, err_len, name, "out of memory");
        return NULL;
    }
    g->f = f;
    g->scale = scale < 1 ? 1 : scale > 16 ? 16 : scale;
    int e = 0;
    g->gif = EGifOpen(g, out_func, &e);
    if (!g->gif) {
        say(err, err_len, name, GifErrorString(e));
        free(g);
        return NULL;
    }
    EGifSetGifVersion(g->gif, true);
    return g;
}

plat_gif *plat_gif_open_stream(FILE *f, int scale, char *err, size_t err_len)
{
    return start(f, scale, "stream", err, err_len);
}

plat_gif *plat_gif_open(const char *path, int scale, char *err,
                        size_t err_len)
{
    size_t n = strlen(path);
    char *copy = malloc(n + 1);
    if (!copy) {
        say(err, err_len, path, "out of memory");
        return NULL;
    }
    memcpy(copy, path, n + 1);
    plat_out out;
    if (plat_out_open(&out, path, err, err_len) != 0) {
        free(copy);
        return NULL;
    }
    plat_gif *g = start(out.f, scale, path, err, err_len);
    if (!g) {
        plat_out_commit(&out, 0);
        free(copy);
        return NULL;
    }
    g->own_file = true;
    g->out = out;
    g->path = copy;
    return g;
}

/* The screen description, the palette and the loop extension, once the
 * first frame gives the size. */
static int header(plat_gif *g, int w, int h)
{
    g->w = w;
    g->h = h;
    size_t px = (size_t)w * (size_t)h;
    g->pending = malloc(px);
    g->shown = malloc(px);
    g->row = malloc((size_t)w * (size_t)g->scale);
    if (!g->pending || !g->shown || !g->row)
        return errno = ENOMEM, -1;
    GifColorType colours[256];
    int n = g->deep ? 256 : 16;
    for (int i = 0; i < n; i++) {
        if (g->deep) { /* the HDMI build's default map of RGB332 */
            colours[i].Red = (GifByteType)(((i >> 5) * 255 + 3) / 7);
            colours[i].Green = (GifByteType)((((i >> 2) & 7) * 255 + 3) / 7);
            colours[i].Blue = (GifByteType)((i & 3) * 0x55);
        } else {
            colours[i].Red = plat_palette_display[i][0];
            colours[i].Green = plat_palette_display[i][1];
            colours[i].Blue = plat_palette_display[i][2];
        }
    }
    ColorMapObject *map = GifMakeMapObject(n, colours);
    if (!map)
        return errno = ENOMEM, -1;
    int rc = EGifPutScreenDesc(g->gif, w * g->scale, h * g->scale, g->deep ? 8 : 4, 0, map);
    GifFreeMapObject(map);
    if (rc != GIF_OK)
        return -1;
    /* NETSCAPE2.0: loop forever */
    static const GifByteType app[11] = {'N', 'E', 'T', 'S', 'C', 'A',
                                        'P', 'E', '2', '.', '0'};
    static const GifByteType loop[3] = {1, 0, 0};
    if (EGifPutExtensionLeader(g->gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
        EGifPutExtensionBlock(g->gif, 11, app) != GIF_OK ||
        EGifPutExtensionBlock(g->gif, 3, loop) != GIF_OK ||
        EGifPutExtensionTrailer(g->gif) != GIF_OK)
        return -1;
    return 0;
}

/* Writes `pending` shown for delay_cs (1..65535), as the rectangle that
 * differs from `shown` (the whole frame the first time). */
static int write_frame(plat_gif *g, int delay_cs)
{
    int x0 = 0, y0 = 0, x1 = g->w - 1, y1 = g->h - 1;
    if (g->has_shown) {
        x0 = g->w;
        y0 = g->h;
        x1 = y1 = -1;
        for (int y = 0; y < g->h; y++)
            for (int x = 0; x < g->w; x++) {
                size_t i = (size_t)y * (size_t)g->w + (size_t)x;
                if (g->pending[i] != g->shown[i]) {
                    if (x < x0) x0 = x;
                    if (x > x1) x1 = x;
                    if (y < y0) y0 = y;
                    if (y > y1) y1 = y;
                }
            }
        if (x1 < 0) /* nothing changed: a 1-pixel frame carries the delay */
            x0 = x1 = y0 = y1 = 0;
    }
    GraphicsControlBlock gcb = {0};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.DelayTime = delay_cs;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    size_t n = EGifGCBToExtension(&gcb, ext);
    int s = g->scale;
    int rw = (x1 - x0 + 1) * s, rh = (y1 - y0 + 1) * s;
    if (EGifPutExtension(g->gif, GRAPHICS_EXT_FUNC_CODE, (int)n, ext) !=
            GIF_OK ||
        EGifPutImageDesc(g->gif, x0 * s, y0 * s, rw, rh, false, NULL) !=
            GIF_OK)
        return -1;
    for (int oy = 0; oy < rh; oy++) {
        const uint8_t *src = g->pending + (size_t)(y0 + oy / s) * (size_t)g->w;
        for (int ox = 0; ox < rw; ox++)
            g->row[ox] = src[x0 + ox / s];
        if (EGifPutLine(g->gif, g->row, rw) != GIF_OK)
            return -1;
    }
    memcpy(g->shown, g->pending, (size_t)g->w * (size_t)g->h);
    g->has_shown = true;
    g->frames++;
    return 0;
}

/* Writes the pending frame for `delay` centiseconds, splitting delays past
 * GIF's 16-bit limit into repeats. */
static int flush_pending(plat_gif *g, int64_t delay)
{
    if (delay < 1)
        delay = 1;
    while (delay > 0) {
        int d = delay > 65535 ? 65535 : (int)delay;
        if (write_frame(g, d) != 0)
            return -1;
        delay -= d;
    }
    return 0;
}

/* Takes a frame of one index byte a pixel (w x h, rows w apart). */
static int frame_idx(plat_gif *g, const uint8_t *idx, int w, int h, int64_t t_cs)
{
    if (g->write_errno)
        return -1;
    if (!g->w && header(g, w, h) != 0) {
        fail(g);
        return -1;
    }
    size_t px = (size_t)g->w * (size_t)g->h;
    if (g->has_pending && t_cs > g->pending_cs) {
        /* Unchanged frames only extend the pending one. */
        bool same = true;
        for (int y = 0; y < g->h && same; y++)
            for (int x = 0; x < g->w; x++) {
                uint8_t v = x < w && y < h ? idx[(size_t)y * (size_t)w + (size_t)x] : 0;
                if (g->pending[(size_t)y * (size_t)g->w + (size_t)x] != v) {
                    same = false;
                    break;
                }
            }
        if (same)
            return 0;
        if (flush_pending(g, t_cs - g->pending_cs) != 0) {
            fail(g);
            return -1;
        }
    }
    memset(g->pending, 0, px);
    for (int y = 0; y < g->h && y < h; y++)
        for (int x = 0; x < g->w && x < w; x++)
            g->pending[(size_t)y * (size_t)g->w + (size_t)x] =
                idx[(size_t)y * (size_t)w + (size_t)x];
    if (!g->has_pending || t_cs > g->pending_cs)
        g->pending_cs = t_cs;
    g->has_pending = true;
    return 0;
}

/* RGB332 of a colour: the deep GIF's palette index. */
static uint8_t idx332(uint32_t c)
{
    return (uint8_t)((c >> 16 & 0xE0) | (c >> 11 & 0x1C) | (c >> 6 & 0x03));
}

/* The nearest of the 16 display colours (a deep frame in a 16-colour GIF). */
static uint8_t idx16(uint32_t c)
{
    int best = 0;
    long bd = -1;
    for (int i = 0; i < 16; i++) {
        long dr = (long)(c >> 16 & 255) - plat_palette_display[i][0];
        long dg = (long)(c >> 8 & 255) - plat_palette_display[i][1];
        long db = (long)(c & 255) - plat_palette_display[i][2];
        long d = dr * dr + dg * dg + db * db;
        if (bd < 0 || d < bd) {
            bd = d;
            best = i;
        }
    }
    return (uint8_t)best;
}

static uint8_t *scratch(plat_gif *g, size_t n)
{
    if (n > g->idx_cap) {
        uint8_t *p = realloc(g->idx, n);
        if (!p)
            return NULL;
        g->idx = p;
        g->idx_cap = n;
    }
    return g->idx;
}

int plat_gif_frame(plat_gif *g, const uint8_t *pixels, int w, int h,
                   int stride, int64_t t_cs)
{
    if (!g->w && !g->started)
        g->started = true; /* a 16-colour GIF */
    uint8_t *idx = scratch(g, (size_t)w * (size_t)h);
    if (!idx) {
        errno = ENOMEM;
        fail(g);
        return -1;
    }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t b = pixels[(size_t)y * (size_t)stride + (size_t)(x >> 1)];
            uint8_t v = (x & 1) ? (uint8_t)(b >> 4) : (uint8_t)(b & 15);
            if (g->deep) {
                const uint8_t *c = plat_palette_display[v];
                v = idx332((uint32_t)c[0] << 16 | (uint32_t)c[1] << 8 | c[2]);
            }
            idx[(size_t)y * (size_t)w + (size_t)x] = v;
        }
    return frame_idx(g, idx, w, h, t_cs);
}

int plat_gif_frame_rgb(plat_gif *g, const uint32_t *rgb, int w, int h,
                       int64_t t_cs)
{
    if (!g->w && !g->started) {
        g->started = true;
        g->deep = true;
    }
    uint8_t *idx = scratch(g, (size_t)w * (size_t)h);
    if (!idx) {
        errno = ENOMEM;
        fail(g);
        return -1;
    }
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
        idx[i] = g->deep ? idx332(rgb[i]) : idx16(rgb[i]);
    return frame_idx(g, idx, w, h, t_cs);
}

long plat_gif_frames(const plat_gif *g)
{
    return g->frames;
}

static void release(plat_gif *g)
{
    free(g->pending);
    free(g->shown);
    free(g->row);
    free(g->idx);
    free(g->path);
    free(g);
}

int plat_gif_close(plat_gif *g, int64_t end_cs, char *err, size_t err_len)
{
    const char *name = g->path ? g->path : "stream";
    if (!g->write_errno && !g->w) {
        /* no frame at all: a 1 x 1 black image keeps the file valid */
        static const uint8_t black = 0;
        if (plat_gif_frame(g, &black, 1, 1, 1, end_cs) != 0)
            fail(g);
    }
    if (!g->write_errno && g->has_pending &&
        flush_pending(g, end_cs - g->pending_cs) != 0)
        fail(g);
    int e = 0;
    if (EGifCloseFile(g->gif, &e) != GIF_OK)
        fail(g);
    g->gif = NULL;
    if (g->own_file) {
        int ce = plat_out_commit(&g->out, !g->write_errno);
        if (ce > 0 && !g->write_errno)
            g->write_errno = ce;
    } else if (fflush(g->f) != 0 || ferror(g->f)) {
        fail(g);
    }
    int rc = 0;
    if (g->write_errno) {
        say(err, err_len, name,
            g->write_errno > 0 ? strerror(g->write_errno) : "GIF encoding failed");
        rc = -1;
    }
    release(g);
    return rc;
}

void plat_gif_abort(plat_gif *g)
{
    if (!g)
        return;
    if (g->gif) {
        int e;
        EGifCloseFile(g->gif, &e);
    }
    if (g->own_file)
        plat_out_commit(&g->out, 0);
    release(g);
}
