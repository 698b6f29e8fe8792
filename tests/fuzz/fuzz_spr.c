/* Fuzz target 3: .spr sprite files through gfx_sprite_load_spr, with the
 * screen limits of MODE 2 and of the largest screen, into buffers that
 * already hold images. Checks that a refused file changes nothing, that a
 * loaded one fills one run of buffers of one size inside the limits, and
 * that every byte allocated is released. The input is the file itself. */
#include <stdlib.h>
#include <string.h>

#include "gfx_sprite.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond))                                                       \
            __builtin_trap();                                              \
    } while (0)

/* The sprite memory one load may hold (the RP2350 has far less); above it
 * the hook fails, as the firmware's heap would. */
#define SPRITE_HEAP_CAP (24u << 20)

typedef struct counting_mem {
    size_t live_bytes;
    long live_blocks;
} counting_mem;

/* Each block starts with its size, so the release can count it back. */
static void *mem_alloc(void *ctx, size_t bytes)
{
    counting_mem *m = ctx;
    if (bytes > SPRITE_HEAP_CAP || m->live_bytes > SPRITE_HEAP_CAP - bytes)
        return NULL;
    size_t *p = malloc(sizeof(size_t) * 2 + bytes);
    if (!p)
        return NULL;
    p[0] = bytes;
    m->live_bytes += bytes;
    m->live_blocks++;
    return p + 2;
}

static void mem_release(void *ctx, void *block)
{
    counting_mem *m = ctx;
    CHECK(block != NULL);
    size_t *p = (size_t *)block - 2;
    CHECK(p[0] <= m->live_bytes && m->live_blocks > 0);
    m->live_bytes -= p[0];
    m->live_blocks--;
    free(p);
}

typedef struct snapshot {
    int w[GFX_SPRITES + 1], h[GFX_SPRITES + 1];
    uint8_t *pix[GFX_SPRITES + 1]; /* copies */
} snapshot;

static size_t image_bytes(int w, int h)
{
    return ((size_t)w * (size_t)h + 1) / 2;
}

static void take(const gfx_sprites *sp, snapshot *s)
{
    for (int n = 1; n <= GFX_SPRITES; n++) {
        ray_image img;
        s->pix[n] = NULL;
        s->w[n] = s->h[n] = 0;
        if (!gfx_sprite_get(sp, n, &img))
            continue;
        s->w[n] = img.w;
        s->h[n] = img.h;
        size_t b = image_bytes(img.w, img.h);
        s->pix[n] = malloc(b);
        CHECK(s->pix[n] != NULL);
        memcpy(s->pix[n], img.pixels, b);
    }
}

static bool same(const gfx_sprites *sp, const snapshot *s, int n)
{
    ray_image img;
    if (!gfx_sprite_get(sp, n, &img))
        return s->pix[n] == NULL;
    return s->pix[n] && img.w == s->w[n] && img.h == s->h[n] &&
           memcmp(img.pixels, s->pix[n], image_bytes(img.w, img.h)) == 0;
}

static void drop(snapshot *s)
{
    for (int n = 1; n <= GFX_SPRITES; n++)
        free(s->pix[n]);
}

/* One load with the given arguments, checked against the buffers before. */
static void load_once(gfx_sprites *sp, const char *text, size_t len, int start,
                      int mode, int max_w, int max_h, int lines)
{
    snapshot before;
    take(sp, &before);
    gfx_spr_error err;
    memset(&err, 0x55, sizeof err);
    gfx_status st =
        gfx_sprite_load_spr(sp, text, len, start, mode, max_w, max_h, &err);
    int cap_w = max_w > RAY_SCREEN_MAX ? RAY_SCREEN_MAX : max_w;
    int cap_h = max_h > RAY_SCREEN_MAX ? RAY_SCREEN_MAX : max_h;
    if (st != GFX_OK) {
        CHECK(st == GFX_ERR_RANGE || st == GFX_ERR_SPR_SYNTAX ||
              st == GFX_ERR_SPR_SIZE || st == GFX_ERR_SPR_SHORT ||
              st == GFX_ERR_SPRITE_MAX || st == GFX_ERR_NO_MEMORY);
        if (st != GFX_ERR_RANGE && st != GFX_ERR_NO_MEMORY)
            CHECK(err.line >= 1 && err.line <= lines + 1);
        if (st == GFX_ERR_SPR_SIZE || st == GFX_ERR_SPRITE_MAX)
            CHECK(err.lo <= err.hi && (err.value < err.lo || err.value > err.hi ||
                                       st == GFX_ERR_SPRITE_MAX));
        for (int n = 1; n <= GFX_SPRITES; n++)
            CHECK(same(sp, &before, n)); /* nothing changed */
    } else {
        CHECK(start >= 1 && start <= GFX_SPRITES && (mode == 0 || mode == 1));
        for (int n = 1; n < start; n++)
            CHECK(same(sp, &before, n));
        ray_image first;
        CHECK(gfx_sprite_get(sp, start, &first));
        CHECK(first.w >= 1 && first.w <= cap_w && first.h >= 1 &&
              first.h <= cap_h);
        /* the loaded run: buffers of the first one's size (a buffer past
         * it that had that size before may or may not be part of it) */
        int n = start + 1;
        for (; n <= GFX_SPRITES; n++) {
            ray_image img;
            if (!gfx_sprite_get(sp, n, &img) || img.w != first.w ||
                img.h != first.h)
                break;
        }
        for (; n <= GFX_SPRITES; n++)
            CHECK(same(sp, &before, n));
        /* every pixel is a palette index; the last byte's spare nibble of
         * an odd pixel count is whatever, but the bytes are all there */
        volatile uint8_t sink = first.pixels[image_bytes(first.w, first.h) - 1];
        (void)sink;
    }
    /* the engine's view agrees with the buffers */
    ray_sprite_src src = gfx_sprite_source(sp);
    for (int b = 1; b <= GFX_SPRITES; b++) {
        ray_image a, c;
        bool got = src.get(src.ctx, b, &a);
        CHECK(got == gfx_sprite_get(sp, b, &c));
        if (got)
            CHECK(a.w == c.w && a.h == c.h && a.pixels == c.pixels);
    }
    drop(&before);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    counting_mem cm = {0, 0};
    ray_alloc mem = {mem_alloc, mem_release, &cm};
    gfx_sprites sp;
    gfx_sprites_init(&sp, &mem);
    /* images already loaded where a file may land, to see them kept or
     * replaced whole */
    const int64_t rgb[6] = {0xFF0000, 0x00FF00, 0x0000FF, -1, 0, 0x123456};
    CHECK(gfx_sprite_loadarray(&sp, 1, 3, 2, 320, 240, rgb) == GFX_OK);
    CHECK(gfx_sprite_loadarray(&sp, 2, 1, 1, 320, 240, rgb) == GFX_OK);
    CHECK(gfx_sprite_loadarray(&sp, 64, 2, 3, 320, 240, rgb) == GFX_OK);

    int lines = 1;
    for (size_t i = 0; i < size; i++)
        lines += data[i] == '\n';
    const char *text = (const char *)data;
    load_once(&sp, text, size, 1, 0, 320, 240, lines);
    load_once(&sp, text, size, 1 + (int)(size % GFX_SPRITES), 1, 5000, 4096,
              lines);
    load_once(&sp, text, size, 63, 0, 640, 480, lines);
    load_once(&sp, text, size, (size & 1) ? 0 : 65, 0, 320, 240, lines);
    load_once(&sp, text, size, 1, 2, 320, 240, lines);
    load_once(&sp, text, size, 1, 0, 0, 240, lines);

    gfx_sprites_reset(&sp);
    CHECK(cm.live_bytes == 0 && cm.live_blocks == 0);
    return 0;
}
