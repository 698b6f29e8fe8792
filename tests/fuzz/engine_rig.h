/* The engine fuzzer's instruments: decoding arguments from the input
 * (engine_ops.h), allocation hooks that track every block, sprite images
 * of exactly their size, and framebuffers wrapped in guard bytes with the
 * checks of what the engine may not write. Each check traps when broken. */
#ifndef RAYMITE_FUZZ_ENGINE_RIG_H
#define RAYMITE_FUZZ_ENGINE_RIG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "raymite/ray.h"

/* A broken invariant stops the fuzzer right here. */
#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond))                                                       \
            __builtin_trap();                                              \
    } while (0)

/* Renders larger than this are cut in height so one input stays fast. */
#define FB_AREA_MAX (320 * 240)
#define FB_GUARD 32
/* the engine holds at most a map, a new map and its columns */
#define MAX_BLOCKS 8

typedef struct reader {
    const uint8_t *p, *end;
} reader;

/* The next input byte, 0 once the input is used up. */
unsigned rig_u8(reader *r);
/* An integer / double argument (selectors in engine_ops.h). */
int rig_int(reader *r);
double rig_double(reader *r);

typedef struct fuzz_mem {
    void *blocks[MAX_BLOCKS];
    int live;
    bool fail;
} fuzz_mem;

/* ray_alloc hooks over a fuzz_mem (ctx): fail while `fail` is set; release
 * traps on a block that is not live. */
void *rig_alloc(void *ctx, size_t bytes);
void rig_release(void *ctx, void *block);

typedef struct images {
    int w[RAY_MAX_BUFFERS + 1], h[RAY_MAX_BUFFERS + 1];
    uint8_t *pix[RAY_MAX_BUFFERS + 1]; /* exactly (w * h + 1) / 2 bytes */
} images;

/* ray_sprite_src.get over an images (ctx); traps on a buffer outside 1..64. */
bool rig_image_get(void *ctx, int buffer, ray_image *img);
/* Loads buffer n (1..64, else nothing) with a w x h image (each cut to
 * 320 x 240) of pixels made from `fill`; w or h < 1 empties it. */
void rig_image_set(images *im, int n, int w, int h, unsigned fill);
void rig_images_free(images *im);

typedef struct guarded_fb {
    ray_fb fb;
    bool valid;      /* a view the engine must accept (size-wise) */
    uint8_t *mem;    /* FB_GUARD + body + FB_GUARD bytes */
    uint8_t *before; /* copy of mem before the call */
    size_t total;
} guarded_fb;

/* A view of w x h (cut to FB_AREA_MAX) with extra % 4 padding bytes a row
 * (flags FB_SHORT_STRIDE / FB_NULL_PIXELS of engine_ops.h); a size the
 * engine must refuse gets a small buffer behind the claimed view, so
 * writing to it would be caught. False when out of memory (rig_fb_free it
 * all the same). */
bool rig_fb_make(guarded_fb *g, int w, int h, unsigned extra, unsigned flags);
void rig_fb_free(guarded_fb *g);
/* Every byte the engine may not touch is as it was: the guards, the row
 * padding past (width + 1) / 2, the spare high nibble of an odd-width row,
 * and - when nothing was drawn or the view is invalid - everything. Inside
 * the view, pixels outside [x0, x1) x [y0, y1) must be unchanged too. */
void rig_fb_check(const guarded_fb *g, bool drew, int x0, int y0, int x1,
                  int y1);

#endif
