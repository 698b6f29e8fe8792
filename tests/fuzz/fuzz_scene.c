/* Fuzz target 4: bench scene files through scene_parse. A refused file
 * names a line that exists and leaves the scene empty; an accepted one
 * holds only in-range values, loads into the engine without an error
 * (scene.c promises nothing downstream sees a bad value) and renders its
 * first poses inside the framebuffer. The input is the file itself. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raymite/ray.h"
#include "scene.h"
#include "scene_run.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond))                                                       \
            __builtin_trap();                                              \
    } while (0)

/* Scenes with bigger screens are parsed and loaded but not rendered, so
 * one input stays fast. */
#define RENDER_AREA_MAX (320 * 240)
#define RENDER_POSES 2
#define GUARD 32

static void *mem_alloc(void *ctx, size_t n)
{
    (void)ctx;
    return malloc(n);
}

static void mem_release(void *ctx, void *p)
{
    (void)ctx;
    free(p);
}

static void check_ranges(const scene *sc)
{
    CHECK(sc->screen_w >= 1 && sc->screen_w <= RAY_SCREEN_MAX);
    CHECK(sc->screen_h >= 1 && sc->screen_h <= RAY_SCREEN_MAX);
    CHECK(sc->map_w >= 1 && sc->map_w <= RAY_MAP_MAX);
    CHECK(sc->map_h >= 1 && sc->map_h <= RAY_MAP_MAX);
    CHECK(sc->map != NULL);
    /* reading the last map character: ASan checks the rows are all there */
    volatile char last = sc->map[(size_t)sc->map_w * sc->map_h - 1];
    (void)last;
    CHECK(sc->colour_count == 0 || sc->colour_count == 2 ||
          sc->colour_count == 6);
    CHECK(sc->door_count >= 0 && sc->door_count <= RAY_MAX_DOORS);
    for (int i = 0; i < sc->door_count; i++) {
        const scene_door *d = &sc->doors[i];
        CHECK(d->x >= 0 && d->x < sc->map_w && d->y >= 0 && d->y < sc->map_h);
        CHECK(d->offset >= 0 && d->offset <= 1);
    }
    CHECK(sc->sprite_count >= 0 && sc->sprite_count <= RAY_MAX_SPRITES);
    for (int i = 0; i < sc->sprite_count; i++) {
        const scene_sprite *s = &sc->sprites[i];
        CHECK(s->id >= 0 && s->id < RAY_MAX_SPRITES);
        CHECK(s->buffer >= 1 && s->buffer <= RAY_MAX_BUFFERS);
        CHECK(sc->images[s->buffer].w > 0);
        CHECK(isfinite(s->x) && isfinite(s->y));
        for (int j = 0; j < i; j++)
            CHECK(sc->sprites[j].id != s->id);
    }
    for (int b = 1; b <= RAY_MAX_BUFFERS; b++) {
        const scene_image *im = &sc->images[b];
        if (im->w == 0)
            continue;
        CHECK(im->w >= 1 && im->w <= sc->screen_w);
        CHECK(im->h >= 1 && im->h <= sc->screen_h);
        CHECK(im->pixels != NULL);
        volatile uint8_t px = im->pixels[((size_t)im->w * im->h + 1) / 2 - 1];
        (void)px;
    }
    CHECK(sc->pose_count >= 1 && sc->pose_count <= SCENE_MAX_POSES);
    for (int i = 0; i < sc->pose_count; i++) {
        const scene_pose *p = &sc->poses[i];
        CHECK(isfinite(p->x) && isfinite(p->y) && isfinite(p->angle_deg));
        CHECK(p->fov_deg >= RAY_FOV_MIN && p->fov_deg <= RAY_FOV_MAX);
    }
}

static void render_some(const scene *sc)
{
    ray_alloc mem = {mem_alloc, mem_release, NULL};
    ray_state st;
    ray_init(&st, &mem);
    ray_sprite_src src;
    scene_sprite_source(sc, &src);
    const char *step = NULL;
    CHECK(scene_load(sc, &st, &src, &step) == RAY_OK);
    if ((long)sc->screen_w * sc->screen_h <= RENDER_AREA_MAX) {
        size_t bytes = scene_frame_bytes(sc);
        uint8_t *mem_fb = malloc(bytes + 2 * GUARD);
        CHECK(mem_fb != NULL);
        memset(mem_fb, 0xA5, bytes + 2 * GUARD);
        ray_fb fb = scene_frame_view(sc, mem_fb + GUARD);
        for (int i = 0; i < sc->pose_count && i < RENDER_POSES; i++) {
            CHECK(scene_pose_set(sc, i, &st) == RAY_OK);
            CHECK(ray_render(&st, &fb, &src) == RAY_OK);
            CHECK(ray_column_count(&st) == sc->screen_w);
        }
        for (int i = 0; i < GUARD; i++)
            CHECK(mem_fb[i] == 0xA5 && mem_fb[GUARD + bytes + i] == 0xA5);
        free(mem_fb);
    }
    ray_shutdown(&st);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int lines = 1;
    for (size_t i = 0; i < size; i++)
        lines += data[i] == '\n';
    scene sc;
    char err[SCENE_ERR_LEN];
    memset(err, 0, sizeof err);
    int line = scene_parse((const char *)data, size, &sc, err, sizeof err);
    if (line != 0) {
        CHECK(line >= 1 && line <= lines + 1);
        char want[32];
        snprintf(want, sizeof want, "line %d: ", line);
        CHECK(strncmp(err, want, strlen(want)) == 0);
        CHECK(memchr(err, 0, sizeof err) != NULL);
        CHECK(sc.map == NULL && sc.poses == NULL);
        scene_free(&sc);
        scene_free(&sc); /* scene.h: safe twice */
        return 0;
    }
    check_ranges(&sc);
    render_some(&sc);
    scene_free(&sc);
    scene_free(&sc);
    return 0;
}
