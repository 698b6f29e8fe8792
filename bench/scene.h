/* Benchmark scenes (*.scene, format in bench/scenes/FORMAT.md): the parsed
 * form and the parser. The parser reads a memory buffer and never touches
 * files, the engine or the process: it is fuzzed. */
#ifndef RAYMITE_BENCH_SCENE_H
#define RAYMITE_BENCH_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "raymite/ray.h"

#define SCENE_MAX_POSES 10000 /* frames a scene may ask for */
#define SCENE_ERR_LEN 160     /* room for an error message */

typedef struct scene_door {
    int x, y;      /* cell, 0..map_w-1 / 0..map_h-1, a door type in the map */
    double offset; /* 0..1 */
    int line;      /* where it was declared, for messages */
} scene_door;

typedef struct scene_sprite {
    int id;     /* raycaster slot 0..31, each at most once */
    int buffer; /* image 1..64, defined somewhere in the file */
    double x, y; /* cells, finite */
    int line;
} scene_sprite;

/* An `image N W H` block, packed as ray_image wants it: pixel i = y*w + x is
 * nibble i of `pixels` (even i low), no row padding, (w*h + 1) / 2 bytes.
 * w == 0 means buffer N is not defined. */
typedef struct scene_image {
    int w, h; /* 1..screen width / height */
    const uint8_t *pixels;
    int line;
} scene_image;

typedef struct scene_pose {
    double x, y;      /* cells, finite */
    double angle_deg; /* finite; the engine normalises it */
    double fov_deg;   /* RAY_FOV_MIN..RAY_FOV_MAX */
} scene_pose;

/* A whole scene. Pointers are owned by the scene when scene_parse made it
 * (release with scene_free) or point at static data when tools/arm's
 * generated code made it. */
typedef struct scene {
    int screen_w, screen_h; /* 1..RAY_SCREEN_MAX */
    int map_w, map_h;       /* 1..RAY_MAP_MAX */
    const char *map;        /* map_h rows of map_w characters, row after row,
                               no separators: '0'-'9', 'A'-'V', 'a'-'v' */
    int colour_count;       /* 0 (engine defaults), 2 or 6 */
    int colour[6];          /* ray_colour / ray_colour_pattern arguments */
    int door_count;         /* 0..RAY_MAX_DOORS */
    scene_door doors[RAY_MAX_DOORS];
    int sprite_count;       /* 0..RAY_MAX_SPRITES, in file order */
    scene_sprite sprites[RAY_MAX_SPRITES];
    scene_image images[RAY_MAX_BUFFERS + 1]; /* [0] unused */
    int pose_count;         /* 1..SCENE_MAX_POSES */
    const scene_pose *poses;
} scene;

/* Parses `len` bytes of scene text (need not be NUL-terminated; any byte
 * value is accepted as input and rejected with a message if it is not part
 * of the format). On success fills *out and returns 0. On failure returns
 * the 1-based line the problem is on (the line after the last when the file
 * ends too early), writes "line N: what is wrong" into err (err_len bytes,
 * may be 0) and leaves *out empty (safe to scene_free). Directives may come
 * in any order; `screen`, `map` and at least one `pose` are required. */
int scene_parse(const char *text, size_t len, scene *out, char *err,
                size_t err_len);

/* Frees what scene_parse allocated and empties *sc. Safe on an empty scene
 * and twice. */
void scene_free(scene *sc);

#endif
