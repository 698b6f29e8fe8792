/* Shared fixtures for the engine tests: counting allocator with failure
 * injection, guarded framebuffers, maps from strings, sprite images. */
#ifndef RAYMITE_TEST_ENGINE_HELPERS_H
#define RAYMITE_TEST_ENGINE_HELPERS_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "raymite/ray.h"

/* Allocation hooks over malloc that count live blocks and can be told to
 * fail. */
typedef struct test_mem {
    int live;        /* blocks allocated and not released */
    int allocs;      /* successful allocations so far */
    int fail_after;  /* fail when allocs reaches this (-1: never) */
} test_mem;

ray_alloc test_alloc(test_mem *m);

/* A framebuffer with canary bytes before and after it. */
typedef struct test_fb {
    ray_fb fb;
    uint8_t *block;
    size_t size; /* bytes of the image proper */
} test_fb;

test_fb test_fb_new(int w, int h, uint8_t fill);
void test_fb_free(test_fb *t);
/* Asserts the canaries are intact. */
void test_fb_check_guards(const test_fb *t);
int test_px(const ray_fb *fb, int x, int y);

/* A map from `h` strings of `w` characters (0-9, A-V). */
void test_map(ray_state *st, int w, int h, const char *const *rows);

/* Sprite images for ray_sprite_src: buffers 1..64 set from strings of hex
 * digits (one RGB121 index a pixel), packed the firmware way. */
typedef struct test_images {
    ray_image img[RAY_MAX_BUFFERS + 1];
    uint8_t data[RAY_MAX_BUFFERS + 1][512];
} test_images;

void test_image_set(test_images *t, int n, int w, int h, const char *pixels);
ray_sprite_src test_sprite_src(test_images *t, int transparent);

/* Bytes of a state for "nothing changed" checks: the struct and the map. */
typedef struct test_snapshot {
    ray_state st;
    uint8_t cells[(RAY_MAP_MAX + 2) * (RAY_MAP_MAX + 2)];
    size_t cells_len;
} test_snapshot;

void test_snap(const ray_state *st, test_snapshot *out);
void test_assert_unchanged(const ray_state *st, const test_snapshot *before);

#endif
