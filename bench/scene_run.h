/* Drives the engine from a parsed scene, through the public ray.h API only.
 * Shared by the host tool (raymite-scene) and the bare-metal ARM runner, so
 * it uses no stdio, no allocation of its own and no clock. */
#ifndef RAYMITE_BENCH_SCENE_RUN_H
#define RAYMITE_BENCH_SCENE_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "raymite/ray.h"
#include "scene.h"

#define SCENE_FNV_INIT 0x811c9dc5u /* FNV-1a 32-bit offset basis */

/* A sprite source over the scene's images (transparent index 0). `sc` must
 * outlive every render that uses `src`. */
void scene_sprite_source(const scene *sc, ray_sprite_src *src);

/* Sets up an initialised (ray_init) state from `sc`: the map (which resets
 * the wall definitions to RAY MAP's defaults), RAY COLOUR, the doors, the
 * sprites (read through `src`) and column memory for the screen width. On
 * failure returns the engine's status and points *step (may be NULL) at the
 * name of the call that failed ("map", "colour", ...). */
ray_status scene_load(const scene *sc, ray_state *st,
                      const ray_sprite_src *src, const char **step);

/* RAY CAMERA for pose i (0..pose_count-1), FOV included. */
ray_status scene_pose_set(const scene *sc, int i, ray_state *st);

/* Bytes of one frame and the framebuffer view over `pixels` for it: rows
 * (screen_w + 1) / 2 bytes apart, no padding between rows. */
size_t scene_frame_bytes(const scene *sc);
ray_fb scene_frame_view(const scene *sc, uint8_t *pixels);

/* Continues a 32-bit FNV-1a hash `h` (start with SCENE_FNV_INIT) over n
 * bytes. */
uint32_t scene_fnv1a(uint32_t h, const uint8_t *bytes, size_t n);

#endif
