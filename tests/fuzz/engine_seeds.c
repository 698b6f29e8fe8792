/* fuzz_engine_seeds OUT_DIR SCENE... : writes the engine fuzzer's seed
 * corpus - each bench scene as a call sequence (map, colours, doors,
 * images, sprites, then per pose camera, render, cast, moves, minimap) and
 * hand-made sequences around doors, collisions and refused calls -
 * in the byte encoding of engine_ops.h. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "engine_ops.h"
#include "scene.h"

typedef struct out {
    unsigned char *b;
    size_t n, cap;
} out;

static void put(out *o, unsigned v)
{
    if (o->n == o->cap) {
        o->cap = o->cap ? o->cap * 2 : 4096;
        o->b = realloc(o->b, o->cap);
        if (!o->b) {
            fprintf(stderr, "engine_seeds: out of memory\n");
            exit(1);
        }
    }
    o->b[o->n++] = (unsigned char)v;
}

static void put_int(out *o, long v)
{
    put(o, ARG_INT_TABLE_END); /* raw little-endian int32 */
    unsigned long u = (unsigned long)v;
    for (int i = 0; i < 4; i++)
        put(o, (unsigned)(u >> (8 * i)) & 255u);
}

static void put_double(out *o, double d)
{
    put(o, ARG_DBL_TABLE_END); /* raw IEEE double */
    unsigned char raw[sizeof d];
    memcpy(raw, &d, sizeof d);
    for (size_t i = 0; i < sizeof d; i++)
        put(o, raw[i]); /* x86-64 and the fuzzer agree: little-endian */
}

static void put_fb(out *o, int w, int h, unsigned extra, unsigned flags)
{
    put_int(o, w);
    put_int(o, h);
    put(o, extra);
    put(o, flags);
}

static int save(const char *dir, const char *name, const out *o)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(o->b, 1, o->n, f) != o->n || fclose(f) != 0) {
        fprintf(stderr, "engine_seeds: cannot write %s\n", path);
        return 1;
    }
    return 0;
}

static void scene_ops(out *o, const scene *sc)
{
    put(o, OP_MAP_ROWS);
    put_int(o, sc->map_w);
    put_int(o, sc->map_h);
    put_int(o, sc->map_h);
    put(o, FILL_BYTES);
    put(o, 0); /* no damage */
    put(o, 0);
    for (long i = 0; i < (long)sc->map_w * sc->map_h; i++)
        put(o, (unsigned char)sc->map[i]);
    if (sc->colour_count) {
        put(o, sc->colour_count == 2 ? OP_COLOUR : OP_COLOUR_PATTERN);
        for (int i = 0; i < sc->colour_count; i++)
            put_int(o, sc->colour[i]);
    }
    for (int i = 0; i < sc->door_count; i++) {
        put(o, OP_DOOR_SET);
        put_int(o, sc->doors[i].x);
        put_int(o, sc->doors[i].y);
        put_double(o, sc->doors[i].offset);
    }
    for (int b = 1; b <= RAY_MAX_BUFFERS; b++) {
        if (!sc->images[b].w)
            continue;
        put(o, OP_IMAGE);
        put_int(o, b);
        put_int(o, sc->images[b].w);
        put_int(o, sc->images[b].h);
        put(o, (unsigned)b);
    }
    for (int i = 0; i < sc->sprite_count; i++) {
        put(o, OP_SPRITE_SET);
        put_int(o, sc->sprites[i].id);
        put_int(o, sc->sprites[i].buffer);
        put_double(o, sc->sprites[i].x);
        put_double(o, sc->sprites[i].y);
        put(o, 0);
    }
    put(o, OP_RESERVE);
    put_int(o, sc->screen_w);
    for (int i = 0; i < sc->pose_count && i < 3; i++) {
        const scene_pose *p = &sc->poses[i];
        put(o, OP_CAMERA);
        put_double(o, p->x);
        put_double(o, p->y);
        put_double(o, p->angle_deg);
        put(o, 1);
        put_double(o, p->fov_deg);
        put(o, OP_RENDER);
        put_fb(o, sc->screen_w, sc->screen_h, 0, 0);
        put(o, OP_COLUMN_GET);
        put(o, OP_CAST);
        put_double(o, p->angle_deg);
        put(o, OP_MOVE);
        put_double(o, 0.5);
        put_double(o, 0.0);
        put(o, OP_MOVE);
        put_double(o, 3.0);
        put_double(o, -1.0);
        put(o, OP_TURN);
        put_double(o, 37.5);
        put(o, OP_MINIMAP);
        put_fb(o, sc->screen_w, sc->screen_h, 1, 0);
        put_int(o, 4);
        put_int(o, 4);
        put_int(o, 64);
    }
}

/* A walled 8x8 room with a door in its east wall, walked into. */
static void doors_and_walls(out *o)
{
    put(o, OP_MAP_CELLS);
    put_int(o, 8);
    put_int(o, 8);
    put_int(o, 64);
    put(o, FILL_BORDER | (1 << 2));
    put(o, OP_CELL_SET);
    put_int(o, 7);
    put_int(o, 4);
    put_int(o, 31);
    put(o, OP_CAMERA);
    put_double(o, 4.5);
    put_double(o, 4.5);
    put_double(o, 0.0);
    put(o, 0);
    put_double(o, 0);
    put(o, OP_MOVE); /* into the closed door */
    put_double(o, 10.0);
    put_double(o, 0.0);
    put(o, OP_DOOR_SET);
    put_int(o, 7);
    put_int(o, 4);
    put_double(o, 0.5);
    put(o, OP_MOVE); /* half open: still solid */
    put_double(o, 1.0);
    put_double(o, 0.0);
    put(o, OP_DOOR_SET);
    put_int(o, 7);
    put_int(o, 4);
    put_double(o, 1.0);
    put(o, OP_MOVE); /* open: through, stopped by the outside */
    put_double(o, 1e30);
    put_double(o, 0.25);
    put(o, OP_DOOR_GET);
    put_int(o, 7);
    put_int(o, 4);
    put(o, OP_DOOR_CLOSE);
    put_int(o, 7);
    put_int(o, 4);
    put(o, OP_RESERVE);
    put_int(o, 33);
    put(o, OP_RENDER);
    put_fb(o, 33, 17, 3, 0);
    put(o, OP_MINIMAP);
    put_fb(o, 40, 30, 0, 0);
    put_int(o, -2);
    put_int(o, 3);
    put_int(o, 30);
}

/* A map whose border is all doors (type 16): eight door slots fill up and
 * the ninth is refused; closing one frees a slot. */
static void nine_doors(out *o)
{
    put(o, OP_MAP_CELLS);
    put_int(o, 12);
    put_int(o, 6);
    put_int(o, 72);
    put(o, FILL_BORDER | (16 << 2));
    for (int i = 0; i < 9; i++) {
        put(o, OP_DOOR_SET);
        put_int(o, 1 + i);
        put_int(o, 0);
        put_double(o, i / 8.0);
    }
    put(o, OP_DOOR_CLOSE);
    put_int(o, 3);
    put_int(o, 0);
    put(o, OP_DOOR_SET);
    put_int(o, 0);
    put_int(o, 3);
    put_double(o, 1.0);
    put(o, OP_DEFINE); /* type 16 loses its door flag: the open door is solid */
    put_int(o, 16);
    put_int(o, 1);
    put_int(o, 2);
    put_int(o, 3);
    put_int(o, 0);
    put(o, OP_CAMERA);
    put_double(o, 1.0);
    put_double(o, 3.0);
    put_double(o, 180.0);
    put(o, 0);
    put_double(o, 0);
    put(o, OP_MOVE);
    put_double(o, 2.0);
    put_double(o, 0.0);
    put(o, OP_DOOR_CLEAR);
}

/* Calls that must be refused: closed state, no map, non-finite numbers,
 * out-of-range ids, no framebuffer, allocation failure. */
static void refused_calls(out *o)
{
    put(o, OP_MOVE);
    put_double(o, 1);
    put_double(o, 0);
    put(o, OP_CAMERA);
    put(o, 0xC0); /* NaN from the table */
    put_double(o, 1);
    put_double(o, 0);
    put(o, 0);
    put_double(o, 0);
    put(o, OP_COLOUR);
    put_int(o, 3);
    put_int(o, 16);
    put(o, OP_DEFINE);
    put_int(o, 5);
    put_int(o, 1);
    put_int(o, 2);
    put_int(o, 3);
    put_int(o, 0);
    put(o, OP_TURN);
    put_double(o, 1e300);
    put(o, OP_ALLOC_FAIL);
    put(o, 1);
    put(o, OP_MAP_CELLS);
    put_int(o, 4);
    put_int(o, 4);
    put_int(o, 16);
    put(o, FILL_EMPTY);
    put(o, OP_ALLOC_FAIL);
    put(o, 0);
    put(o, OP_MAP_CELLS);
    put_int(o, 4);
    put_int(o, 4);
    put_int(o, 15);
    put(o, FILL_EMPTY);
    put(o, OP_MAP_CELLS);
    put_int(o, 4);
    put_int(o, 4);
    put_int(o, 16);
    put(o, FILL_EMPTY);
    put(o, OP_RENDER);
    put_fb(o, 16, 8, 0, 0); /* no columns reserved yet */
    put(o, OP_RENDER);
    put_fb(o, 16, 8, 0, FB_NULL);
    put(o, OP_SPRITE_SET);
    put_int(o, 32);
    put_int(o, 1);
    put_double(o, 1);
    put_double(o, 1);
    put(o, 0);
    put(o, OP_TURN);
    put(o, 0xC2); /* +Inf */
    put(o, OP_CAMERA);
    put(o, 0xC6); /* -1e300 */
    put_double(o, 2);
    put_double(o, -1e30);
    put(o, 1);
    put_double(o, 500);
    put(o, OP_SHUTDOWN);
    put(o, OP_CAST);
    put_double(o, 0);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: fuzz_engine_seeds OUT_DIR SCENE...\n");
        return 2;
    }
    const char *dir = argv[1];
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "engine_seeds: cannot make %s\n", dir);
        return 1;
    }
    int status = 0;
    for (int i = 2; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        if (!f) {
            fprintf(stderr, "engine_seeds: cannot open %s\n", argv[i]);
            return 1;
        }
        static char text[1 << 20];
        size_t n = fread(text, 1, sizeof text, f);
        fclose(f);
        scene sc;
        char err[SCENE_ERR_LEN];
        if (scene_parse(text, n, &sc, err, sizeof err) != 0) {
            fprintf(stderr, "engine_seeds: %s: %s\n", argv[i], err);
            return 1;
        }
        out o = {0};
        scene_ops(&o, &sc);
        const char *base = strrchr(argv[i], '/');
        base = base ? base + 1 : argv[i];
        char name[256];
        snprintf(name, sizeof name, "scene-%s.ops", base);
        status |= save(dir, name, &o);
        free(o.b);
        scene_free(&sc);
    }
    out a = {0}, b = {0}, c = {0};
    doors_and_walls(&a);
    refused_calls(&b);
    nine_doors(&c);
    status |= save(dir, "doors-and-walls.ops", &a);
    status |= save(dir, "refused-calls.ops", &b);
    status |= save(dir, "nine-doors.ops", &c);
    free(a.b);
    free(b.b);
    free(c.b);
    if (!status)
        printf("engine_seeds: %d seeds in %s\n", argc + 1, dir); /* scenes + 3 */
    return status;
}
