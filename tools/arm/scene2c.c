/* scene2c (host): parses *.scene files with bench/scene.c and writes them as
 * C data for the bare-metal runner (scene_table.h), so the target renders
 * exactly the values the host parsed: every double is written as a C99 hex
 * float literal, which is exact. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"

static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap)
            break;
        char *grown = cap < (64u << 20) ? realloc(buf, cap * 2) : NULL;
        if (!grown)
            free(buf);
        buf = grown;
        cap *= 2;
    }
    if (ferror(f)) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    *len = n;
    return buf;
}

static void emit_map(FILE *out, int k, const scene *sc)
{
    size_t n = (size_t)sc->map_w * (size_t)sc->map_h;
    fprintf(out, "static const char s%d_map[%zu] =", k, n + 1);
    for (int r = 0; r < sc->map_h; r++)
        fprintf(out, "\n    \"%.*s\"", sc->map_w, sc->map + (size_t)r * sc->map_w);
    fprintf(out, ";\n");
}

static void emit_images(FILE *out, int k, const scene *sc)
{
    for (int b = 1; b <= RAY_MAX_BUFFERS; b++) {
        const scene_image *img = &sc->images[b];
        if (!img->w)
            continue;
        size_t n = ((size_t)img->w * (size_t)img->h + 1) / 2;
        fprintf(out, "static const uint8_t s%d_img%d[%zu] = {", k, b, n);
        for (size_t i = 0; i < n; i++)
            fprintf(out, "%s0x%02x,", i % 12 ? " " : "\n    ", img->pixels[i]);
        fprintf(out, "\n};\n");
    }
}

static void emit_poses(FILE *out, int k, const scene *sc)
{
    fprintf(out, "static const scene_pose s%d_poses[%d] = {\n", k,
            sc->pose_count);
    for (int i = 0; i < sc->pose_count; i++) {
        const scene_pose *p = &sc->poses[i];
        fprintf(out, "    {%a, %a, %a, %a},\n", p->x, p->y, p->angle_deg,
                p->fov_deg);
    }
    fprintf(out, "};\n");
}

static void emit_entry(FILE *out, int k, const char *name, const scene *sc)
{
    fprintf(out, "    {\"%s\", {\n", name);
    fprintf(out, "        .screen_w = %d, .screen_h = %d,\n", sc->screen_w,
            sc->screen_h);
    fprintf(out, "        .map_w = %d, .map_h = %d, .map = s%d_map,\n",
            sc->map_w, sc->map_h, k);
    fprintf(out, "        .colour_count = %d, .colour = {", sc->colour_count);
    for (int i = 0; i < 6; i++)
        fprintf(out, "%s%d", i ? ", " : "", sc->colour[i]);
    fprintf(out, "},\n        .door_count = %d, .doors = {", sc->door_count);
    for (int i = 0; i < sc->door_count; i++) {
        const scene_door *d = &sc->doors[i];
        fprintf(out, "\n            {%d, %d, %a, %d},", d->x, d->y, d->offset,
                d->line);
    }
    fprintf(out, "},\n        .sprite_count = %d, .sprites = {",
            sc->sprite_count);
    for (int i = 0; i < sc->sprite_count; i++) {
        const scene_sprite *s = &sc->sprites[i];
        fprintf(out, "\n            {%d, %d, %a, %a, %d},", s->id, s->buffer,
                s->x, s->y, s->line);
    }
    fprintf(out, "},\n        .images = {");
    for (int b = 1; b <= RAY_MAX_BUFFERS; b++) {
        const scene_image *img = &sc->images[b];
        if (img->w)
            fprintf(out, "\n            [%d] = {%d, %d, s%d_img%d, %d},", b,
                    img->w, img->h, k, b, img->line);
    }
    fprintf(out, "},\n        .pose_count = %d, .poses = s%d_poses,\n    }},\n",
            sc->pose_count, k);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: scene2c OUT.c NAME=FILE.scene...\n");
        return 1;
    }
    int count = argc - 2;
    scene *scenes = calloc((size_t)count, sizeof *scenes);
    char **names = calloc((size_t)count, sizeof *names);
    if (!scenes || !names)
        return 1;
    for (int k = 0; k < count; k++) {
        char *arg = argv[k + 2];
        char *eq = strchr(arg, '=');
        if (!eq || eq == arg || strspn(arg, "abcdefghijklmnopqrstuvwxyz"
                                             "0123456789_-") != (size_t)(eq - arg)) {
            fprintf(stderr, "scene2c: want NAME=FILE, got %s\n", arg);
            return 1;
        }
        *eq = '\0';
        names[k] = arg;
        size_t len;
        char *text = read_all(eq + 1, &len);
        if (!text) {
            fprintf(stderr, "scene2c: cannot read %s: %s\n", eq + 1,
                    strerror(errno));
            return 1;
        }
        char err[SCENE_ERR_LEN];
        int bad = scene_parse(text, len, &scenes[k], err, sizeof err);
        free(text);
        if (bad) {
            fprintf(stderr, "%s:%s\n", eq + 1, err + 5);
            return 1;
        }
    }
    FILE *out = fopen(argv[1], "w");
    if (!out) {
        fprintf(stderr, "scene2c: cannot create %s\n", argv[1]);
        return 1;
    }
    fprintf(out, "/* Generated by tools/arm/scene2c; do not edit. */\n"
                 "#include \"scene_table.h\"\n\n");
    for (int k = 0; k < count; k++) {
        emit_map(out, k, &scenes[k]);
        emit_images(out, k, &scenes[k]);
        emit_poses(out, k, &scenes[k]);
    }
    fprintf(out, "\nconst scene_entry scene_table[] = {\n");
    for (int k = 0; k < count; k++)
        emit_entry(out, k, names[k], &scenes[k]);
    fprintf(out, "};\nconst int scene_table_count = %d;\n", count);
    int bad = ferror(out);
    if (fclose(out) != 0 || bad) {
        fprintf(stderr, "scene2c: cannot write %s\n", argv[1]);
        return 1;
    }
    for (int k = 0; k < count; k++)
        scene_free(&scenes[k]);
    free(scenes);
    free(names);
    return 0;
}
