/* raymite-scene: renders every pose of a *.scene file through the public
 * engine API and prints frames, wall time per render call and a checksum of
 * all frames; optionally writes PNGs, raw dumps, or compares with dumps. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "frames.h"
#include "raymite/ray.h"
#include "scene.h"
#include "scene_run.h"

enum { EXIT_USAGE = 1, EXIT_SCENE = 2, EXIT_ENGINE = 3, EXIT_DIFFER = 4 };

#define MAX_SCENE_FILE (64L * 1024 * 1024)

typedef struct options {
    const char *file, *png_dir, *dump_dir, *compare_dir;
    long repeat;
} options;

static void usage(void)
{
    fprintf(stderr,
            "usage: raymite-scene FILE.scene [--png DIR] [--dump DIR] "
            "[--compare DIR] [--repeat N]\n"
            "  --png DIR      write DIR/poseNN.png (the manual's palette)\n"
            "  --dump DIR     write DIR/poseNN.fb, .dist, .wall\n"
            "  --compare DIR  compare each frame with DIR/poseNN.{fb,dist,wall}\n"
            "  --repeat N     render each pose N times (1..1000000) for timing\n");
}

static int parse_options(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    o->repeat = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char **dir = NULL;
        if (strcmp(a, "--png") == 0)
            dir = &o->png_dir;
        else if (strcmp(a, "--dump") == 0)
            dir = &o->dump_dir;
        else if (strcmp(a, "--compare") == 0)
            dir = &o->compare_dir;
        if (dir || strcmp(a, "--repeat") == 0) {
            if (i + 1 >= argc) {
                fprintf(stderr, "raymite-scene: %s needs a value\n", a);
                return -1;
            }
            const char *v = argv[++i];
            if (dir) {
                *dir = v;
                continue;
            }
            char *end;
            errno = 0;
            o->repeat = strtol(v, &end, 10);
            if (*v == '\0' || *end != '\0' || errno || o->repeat < 1 ||
                o->repeat > 1000000) {
                fprintf(stderr, "raymite-scene: --repeat wants 1..1000000\n");
                return -1;
            }
        } else if (a[0] == '-') {
            fprintf(stderr, "raymite-scene: unknown option %s\n", a);
            return -1;
        } else if (o->file) {
            fprintf(stderr, "raymite-scene: one scene file only\n");
            return -1;
        } else {
            o->file = a;
        }
    }
    if (!o->file) {
        usage();
        return -1;
    }
    return 0;
}

static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "raymite-scene: cannot open %s: %s\n", path,
                strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap || ferror(f))
            break;
        if (cap >= (size_t)MAX_SCENE_FILE) {
            fprintf(stderr, "raymite-scene: %s is larger than %ld bytes\n",
                    path, MAX_SCENE_FILE);
            free(buf);
            buf = NULL;
            break;
        }
        char *grown = realloc(buf, cap * 2);
        if (!grown) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = grown;
        cap *= 2;
    }
    if (buf && ferror(f)) {
        fprintf(stderr, "raymite-scene: cannot read %s\n", path);
        free(buf);
        buf = NULL;
    }
    fclose(f);
    *len = n;
    return buf;
}

/* "dir/maze.scene" -> "maze" */
static void scene_name(const char *path, char *out, size_t len)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t n = strlen(base);
    if (n > 6 && strcmp(base + n - 6, ".scene") == 0)
        n -= 6;
    snprintf(out, len, "%.*s", (int)n, base);
}

static int make_dir(const char *dir)
{
    if (mkdir(dir, 0777) == 0 || errno == EEXIST)
        return 0;
    fprintf(stderr, "raymite-scene: cannot create %s: %s\n", dir,
            strerror(errno));
    return -1;
}

static void *heap_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    return malloc(bytes);
}

static void heap_release(void *ctx, void *block)
{
    (void)ctx;
    free(block);
}

static int64_t now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}

/* What one run accumulates over the poses. */
typedef struct totals {
    uint32_t checksum;
    int64_t ns;
    long differ_pixels, differ_dist, differ_wall;
} totals;

static int report_diff(const options *o, const frame *f, totals *t)
{
    frame_diff d;
    char err[512];
    if (frames_compare(o->compare_dir, f, &d, err, sizeof err)) {
        fprintf(stderr, "raymite-scene: %s\n", err);
        return EXIT_USAGE;
    }
    t->differ_pixels += d.pixels;
    t->differ_dist += d.dist_cols;
    t->differ_wall += d.wall_cols;
    if (d.pixels || d.dist_cols || d.wall_cols)
        printf("differ pose=%02d pixels=%ld first=%d,%d columns=%d..%d "
               "pixel_columns=%d of_which_same_dist=%d dist_columns=%d "
               "max_ulps=%u wall_columns=%d\n",
               f->pose, d.pixels, d.first_x, d.first_y, d.col_lo, d.col_hi,
               d.pixel_cols, d.pixel_cols_same_dist, d.dist_cols,
               (unsigned)d.dist_max_ulps, d.wall_cols);
    return 0;
}

static int outputs(const options *o, const frame *f, totals *t)
{
    char err[512];
    if (o->png_dir && frames_png(o->png_dir, f, err, sizeof err)) {
        fprintf(stderr, "raymite-scene: %s\n", err);
        return EXIT_USAGE;
    }
    if (o->dump_dir && frames_dump(o->dump_dir, f, err, sizeof err)) {
        fprintf(stderr, "raymite-scene: %s\n", err);
        return EXIT_USAGE;
    }
    if (o->compare_dir)
        return report_diff(o, f, t);
    return 0;
}

static int render_all(const options *o, const scene *sc, ray_state *st,
                      const ray_sprite_src *src, totals *t)
{
    size_t bytes = scene_frame_bytes(sc);
    uint8_t *pixels = malloc(bytes);
    float *dist = malloc((size_t)sc->screen_w * sizeof *dist);
    uint8_t *wall = malloc((size_t)sc->screen_w);
    int rc = 0;
    if (!pixels || !dist || !wall) {
        fprintf(stderr, "raymite-scene: out of memory for the frame\n");
        rc = EXIT_USAGE;
    }
    ray_fb fb = scene_frame_view(sc, pixels);
    for (int p = 0; rc == 0 && p < sc->pose_count; p++) {
        /* A cleared frame per pose keeps each frame independent of the
         * previous one, whatever the engine leaves undrawn. */
        memset(pixels, 0, bytes);
        ray_status s = scene_pose_set(sc, p, st);
        for (long r = 0; s == RAY_OK && r < o->repeat; r++) {
            int64_t t0 = now_ns();
            s = ray_render(st, &fb, src);
            t->ns += now_ns() - t0;
        }
        for (int c = 0; s == RAY_OK && c < sc->screen_w; c++) {
            int w = 0;
            s = ray_column_get(st, c, &dist[c], &w);
            wall[c] = (uint8_t)w;
        }
        if (s != RAY_OK) {
            fprintf(stderr, "raymite-scene: %s: pose %d: %s\n", o->file, p,
                    ray_status_text(s));
            rc = EXIT_ENGINE;
            break;
        }
        t->checksum = scene_fnv1a(t->checksum, pixels, bytes);
        frame f = {p, sc->screen_w, sc->screen_h, pixels, dist, wall};
        rc = outputs(o, &f, t);
    }
    free(pixels);
    free(dist);
    free(wall);
    return rc;
}

int main(int argc, char **argv)
{
    options o;
    if (parse_options(argc, argv, &o))
        return EXIT_USAGE;
    size_t len;
    char *text = read_all(o.file, &len);
    if (!text)
        return EXIT_USAGE;
    scene sc;
    char err[SCENE_ERR_LEN];
    int bad = scene_parse(text, len, &sc, err, sizeof err);
    free(text);
    if (bad) {
        /* "line N: why" -> "FILE:N: why", the form editors jump to. */
        const char *at = strncmp(err, "line ", 5) == 0 ? err + 5 : err;
        fprintf(stderr, "%s:%s\n", o.file, at);
        return EXIT_SCENE;
    }
    const char *dirs[2] = {o.png_dir, o.dump_dir};
    for (int i = 0; i < 2; i++)
        if (dirs[i] && make_dir(dirs[i])) {
            scene_free(&sc);
            return EXIT_USAGE;
        }
    ray_alloc mem = {heap_alloc, heap_release, NULL};
    ray_state st;
    ray_init(&st, &mem);
    ray_sprite_src src;
    scene_sprite_source(&sc, &src);
    const char *step;
    ray_status s = scene_load(&sc, &st, &src, &step);
    int rc = 0;
    totals t = {SCENE_FNV_INIT, 0, 0, 0, 0};
    if (s != RAY_OK) {
        fprintf(stderr, "raymite-scene: %s: loading the %s: %s\n", o.file,
                step, ray_status_text(s));
        rc = EXIT_ENGINE;
    } else {
        rc = render_all(&o, &sc, &st, &src, &t);
    }
    if (rc == 0) {
        char name[256];
        scene_name(o.file, name, sizeof name);
        long frames = (long)sc.pose_count * o.repeat;
        printf("scene=%s frames=%d repeat=%ld ns_per_frame=%lld "
               "checksum=%08x\n",
               name, sc.pose_count, o.repeat,
               (long long)((t.ns + frames / 2) / frames),
               (unsigned)t.checksum);
        if (o.compare_dir) {
            printf("scene=%s compare=%s pixels_differ=%ld "
                   "dist_columns_differ=%ld wall_columns_differ=%ld\n",
                   name, o.compare_dir, t.differ_pixels, t.differ_dist,
                   t.differ_wall);
            if (t.differ_pixels || t.differ_dist || t.differ_wall)
                rc = EXIT_DIFFER;
        }
    }
    ray_shutdown(&st);
    scene_free(&sc);
    return rc;
}
