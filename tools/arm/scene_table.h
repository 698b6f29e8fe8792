/* The scenes compiled into the bare-metal runner: generated as C data by
 * scene2c (tools/arm/scene2c.c) from bench/scenes/\*.scene. */
#ifndef RAYMITE_ARM_SCENE_TABLE_H
#define RAYMITE_ARM_SCENE_TABLE_H

#include "scene.h"

typedef struct scene_entry {
    const char *name; /* the file name without ".scene" */
    scene sc;         /* points at static const data; never scene_free it */
} scene_entry;

extern const scene_entry scene_table[];
extern const int scene_table_count;

#endif
