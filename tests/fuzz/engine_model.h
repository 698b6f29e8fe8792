/* The engine fuzzer's own model of a ray_state, kept from the arguments of
 * the calls that succeeded and written from ray.h (and the engine's check
 * order), not from the engine's code: what the engine should hold, which
 * status each call should return, and whether a collision box overlaps a
 * solid cell. */
#ifndef RAYMITE_FUZZ_ENGINE_MODEL_H
#define RAYMITE_FUZZ_ENGINE_MODEL_H

#include <stdbool.h>
#include <stdint.h>

#include "raymite/ray.h"

typedef struct model_door {
    bool active;
    int x, y;
    float offset; /* 0..1 */
} model_door;

typedef struct model_sprite {
    bool active;
    int buffer;
    float x, y;
} model_sprite;

typedef struct model {
    bool open, has_map;
    int w, h;
    uint8_t cells[RAY_MAP_MAX * RAY_MAP_MAX]; /* cells[y * w + x] */
    ray_wall_def walls[RAY_WALL_TYPES + 1];
    /* door slots belong to cell coordinates: RAY CELL and RAY DEFINE leave
     * them alone; RAY MAP and DOOR CLEAR release them */
    model_door doors[RAY_MAX_DOORS];
    model_sprite sprites[RAY_MAX_SPRITES];
    float cam_x, cam_y, angle, fov;
    int columns_cap, columns_used;
} model;

/* RAY CLOSE: everything gone. */
void model_close(model *m);
/* The state every opening call starts from (camera 0,0 heading 0, FOV 60,
 * the manual's default walls, no map, no columns). */
void model_open_defaults(model *m);
/* RAY MAP's resets once the new cells are in: default walls, no doors. */
void model_install_map(model *m, int w, int h);

bool model_colour_ok(long c);
bool model_pattern_ok(long p);
int model_cell(const model *m, int x, int y);
/* Index of the active door slot on (x, y), or -1. */
int model_door_slot(const model *m, int x, int y);
/* Whether (x, y) stops the collision box: outside the map, a wall, or a
 * door cell that is not fully open. */
bool model_blocks(const model *m, int x, int y);
/* Whether the RAY_BOX_HALF box centred on (x, y) overlaps (not merely
 * touches) a blocking cell; outside the map counts as blocking. */
bool model_box_hits(const model *m, double x, double y);
bool model_camera_in_map(const model *m);

/* The statuses of the shared preconditions, in the engine's order. */
ray_status model_need_open(const model *m);
ray_status model_need_map(const model *m);
ray_status model_check_cell(const model *m, long x, long y);

/* ray.h's conversions: finite double -> float saturating at +-FLT_MAX;
 * degrees folded into [0, 360). */
float model_to_float(double v);
double model_wrap_degrees(double deg);

#endif
