/* ray_common.h - what RAY commands (cmd_ray.c) and RAY() functions
 * (fun_ray.c) share: engine statuses as the firmware's messages, the state
 * checks in the order of docs/ray-commands.md, finite-number and wall-type
 * arguments. */
#ifndef RAYMITE_BIND_RAY_COMMON_H
#define RAYMITE_BIND_RAY_COMMON_H

#include "bind_int.h"

/* Raises the message of an engine status that needs no argument values
 * (RAY_OK returns). */
void bind_ray_check(bas_vm *vm, ray_status s);

/* The engine, which must be open: `Raycaster not initialised`. */
ray_state *bind_ray_open(bas_vm *vm, bind_ctx *b);

/* The engine with a map (`Raycaster not initialised`, `No map defined`);
 * *w, *h get the map size. */
ray_state *bind_ray_mapped(bas_vm *vm, bind_ctx *b, int *w, int *h);

/* Argument i as a finite number: `Number is not finite` otherwise. */
double bind_ray_finite(bas_vm *vm, bas_args *a, int i);

/* Argument i as a wall type lo..31, given as a number (rounded half away
 * from zero) or as one map character ("7", "A", "v"). Evaluated once. */
int bind_ray_wall(bas_vm *vm, bas_args *a, int i, int lo);

#endif
