/* Fuzz target 6: image files through LOAD BMP's decoder (gfx_bmp_load,
 * every BMP form including RLE8 / RLE4) and LOAD JPG's (plat_jpg_open /
 * plat_jpg_row over libjpeg-turbo), at a position taken from the input, on
 * a MODE 2 screen whose allocations are counted: each must return or
 * refuse, never write outside the screen, and release every byte it took.
 * The input is the file itself (its first two bytes also pick x, y). */
#include <stdlib.h>
#include <string.h>

#include "gfx.h"
#include "gfx_bmp.h"
#include "jpg_in.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond))                                                       \
            __builtin_trap();                                              \
    } while (0)

#define HEAP_CAP (64u << 20)

typedef struct counting_mem {
    size_t live_bytes;
    long live_blocks;
} counting_mem;

static void *mem_alloc(void *ctx, size_t bytes)
{
    counting_mem *m = ctx;
    if (bytes > HEAP_CAP || m->live_bytes > HEAP_CAP - bytes)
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

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    counting_mem cm = {0, 0};
    ray_alloc mem = {mem_alloc, mem_release, &cm};
    gfx_state gs;
    CHECK(gfx_init(&gs, &mem) == GFX_OK);
    CHECK(gfx_mode(&gs, 2) == GFX_OK);
    size_t base_bytes = cm.live_bytes;
    long base_blocks = cm.live_blocks;
    int x = size > 0 ? (int)data[0] - 128 : 0, y = size > 1 ? (int)data[1] - 128 : 0;
    /* BMP: the whole input, and with its first two bytes made "BM" */
    (void)gfx_bmp_load(&gs, data, size, x, y, 0, 0);
    CHECK(cm.live_bytes == base_bytes && cm.live_blocks == base_blocks);
    if (size >= 2 && size <= (1u << 20)) {
        uint8_t *copy = malloc(size);
        CHECK(copy != NULL);
        memcpy(copy, data, size);
        copy[0] = 'B', copy[1] = 'M';
        (void)gfx_bmp_load(&gs, copy, size, x, y, size > 2 ? copy[2] % 8 : 0, 0);
        CHECK(cm.live_bytes == base_bytes && cm.live_blocks == base_blocks);
        /* JPEG: the input with an SOI in front of it */
        copy[0] = 0xFF, copy[1] = 0xD8;
        plat_jpg *j = NULL;
        int w = 0, h = 0;
        if (plat_jpg_open(copy, size, &j, &w, &h) == 0) {
            CHECK(w >= 1 && w <= 16384 && h >= 1 && h <= 16384);
            uint8_t *row = malloc((size_t)w * 3);
            CHECK(row != NULL);
            for (int r = 0; r < h && r < 64; r++)
                if (plat_jpg_row(j, row))
                    break;
            free(row);
        }
        plat_jpg_close(j);
        free(copy);
    }
    gfx_free(&gs);
    CHECK(cm.live_bytes == 0 && cm.live_blocks == 0);
    return 0;
}
