/* A deliberately plain reference renderer for the tests: per-pixel float
 * maths straight from the manual's definitions, its own DDA, no tricks. The
 * engine's optimised phases are checked against it. */
#ifndef RAYMITE_TEST_REF_RENDER_H
#define RAYMITE_TEST_REF_RENDER_H

#include "raymite/ray.h"

/* Renders the scene in `st` (read directly from the struct) into fb; dist
 * and wall (fb->width entries each) receive the per-column results. */
void ref_render(const ray_state *st, const ray_fb *fb,
                const ray_sprite_src *src, float *dist, int *wall);

/* The colour the reference scene shows at the continuous screen point
 * (sx, sy) of a w x h view (pixel centres are at x + 0.5, y + 0.5). Used to
 * check that a pixel differing from the reference shows what the scene has
 * within one pixel of it. */
int ref_sample(const ray_state *st, int w, int h, const ray_sprite_src *src,
               float sx, float sy);

/* A straightforward float DDA from (x, y) along (dx, dy); returns the
 * distance in units of the direction vector and the wall type hit (1 when
 * the ray leaves the map). */
float ref_cast(const ray_state *st, float x, float y, float dx, float dy,
               int *wall, int *side, float *wall_x);

#endif
