/* gfx_draw3d.h - the DRAW3D engine (the firmware's graphics/Draw3D.c as the
 * main manual's "Appendix J - the CMM2 3D engine" describes it; the newer
 * docs/3D_Graphics_User_Manual.md for LIGHT, SET FLAGS, DIAGNOSE, depth
 * modes and the functions): up to 8 objects of vertices and faces, 3
 * cameras, quaternion rotation from the object's initial orientation,
 * back-face culling by the surface normal, painter's order by depth,
 * lighting, drawn into the write target with the firmware's LINE,
 * TRIANGLE and polygon fill. Arithmetic in float, as the firmware's
 * FLOAT3D, in the firmware's order of operations, so the projected pixels
 * are the device's. Pure C: statuses, no printing; ids are 1-based. */
#ifndef RAYMITE_GFX_DRAW3D_H
#define RAYMITE_GFX_DRAW3D_H

#include <stdbool.h>
#include <stdint.h>

#include "gfx.h"

#define GFX_3D_OBJECTS 8
#define GFX_3D_CAMERAS 3
#define GFX_3D_FACE_MAX 20   /* MAX_3D_POLYGON_VERTICES: vertices a face */
#define GFX_3D_NO_FILL 0xFFFFFFFFu
#define GFX_3D_NO_BOX 32767  /* xmin of an object not on the screen */

typedef struct gfx_quat { float w, x, y, z, m; } gfx_quat; /* unit x,y,z + length m */
typedef struct gfx_vec3 { float x, y, z; } gfx_vec3;

typedef struct gfx_3dobj {
    int nv, nf, camera;
    gfx_quat *qv, *rv;       /* vertices: initial and rotated */
    gfx_quat *qc, *rc;       /* face centroids: initial and rotated */
    uint16_t *fcount, *fstart, *fvert; /* vertices of face f: fvert[fstart[f] ...] */
    int tot, vmax;
    uint32_t *line, *fill;   /* RGB888; fill GFX_3D_NO_FILL = wireframe */
    uint8_t *flags;          /* 1 hide, 2 red, 4 invert normal, 8 light */
    float *dots, *depth;
    int *order;
    gfx_vec3 *normals;
    gfx_vec3 light;
    float ambient;           /* 0..1 */
    float cur_x, cur_y, cur_z; /* where it was last shown (-32767: never) */
    int nonormals, depthmode;
    int xmin, ymin, xmax, ymax; /* box of the last SHOW (xmin GFX_3D_NO_BOX: none) */
    float distance;          /* mean distance of the faces at the last display */
} gfx_3dobj;

typedef struct gfx_camera {
    bool set;
    float viewplane, x, y, z, panx, pany;
} gfx_camera;

typedef struct gfx_3d {
    ray_alloc mem;
    gfx_3dobj *obj[GFX_3D_OBJECTS + 1]; /* [1..8] */
    gfx_camera cam[GFX_3D_CAMERAS + 1]; /* [1..3] */
} gfx_3d;

/* What went wrong in gfx_3d_create, with the index/face it names. */
typedef enum gfx_3d_err {
    GFX_3D_OK = 0,
    GFX_3D_NO_MEMORY,     /* Not enough memory */
    GFX_3D_FACE_SHORT,    /* "Vertex count less than 3 for face %" (face + OPTION BASE) */
    GFX_3D_FACE_LONG,     /* a face of more than 20 vertices (the firmware's limit) */
    GFX_3D_VERTEX_INDEX,  /* a face names a vertex outside 0..nv-1 */
    GFX_3D_EDGE_INDEX,    /* "Edge colour Index %" */
    GFX_3D_FILL_INDEX,    /* "Fill colour Index %" */
} gfx_3d_err;

/* A BASIC number as the firmware's FLOAT3D: beyond the float range an
 * infinity (never an out-of-range conversion). */
float gfx_3d_float(double v);

void gfx_3d_init(gfx_3d *t, const ray_alloc *mem);
/* DRAW3D CLOSE ALL (and program start and end): every object freed, every
 * camera undefined. Nothing is drawn. */
void gfx_3d_close_all(gfx_3d *t);
/* Frees object n (no drawing). */
void gfx_3d_free(gfx_3d *t, int n);

/* DRAW3D CREATE: object n (empty) from nv vertices (xyz[3 * v + k] for
 * coordinate k of vertex v: the array's memory order, as the firmware
 * reads it), nf faces of fcount[f] vertices listed in faces[], colours[]
 * (ncol) and the per-face colour indices (line, fill; NULL: the default
 * line colour / no fill) less `base` (OPTION BASE). On an error *which is
 * the number the message names and nothing is created. */
gfx_3d_err gfx_3d_create(gfx_3d *t, int n, int nv, int nf, int cam, const double *xyz,
                         const int64_t *fcount, const int64_t *faces, const int64_t *colours,
                         int ncol, const int64_t *line, const int64_t *fill, int base,
                         uint32_t default_line, int *which);

/* DRAW3D ROTATE: the rotated copy of object n becomes q applied to its
 * initial orientation (q v q*, lengths times q.m squared). */
void gfx_3d_rotate(gfx_3d *t, int n, const gfx_quat *q);
/* DRAW3D RESET: the rotated copy becomes the initial orientation (the main
 * manual; so the next ROTATE starts from it). */
void gfx_3d_reset(gfx_3d *t, int n);

/* DRAW3D SHOW (clear = true) / WRITE (false) at x, y, z into the write
 * target: SHOW first clears the box of the previous SHOW to black. The
 * box is recorded for SHOW only (WRITE leaves none). depthmode 0
 * centroid, 1 farthest vertex, 2 hidden-line wireframe. GFX_ERR_NO_MEMORY
 * when the polygon fill's tables or the depth buffer cannot be had. */
gfx_status gfx_3d_display(gfx_state *gs, gfx_3d *t, int n, float x, float y, float z,
                          bool clear, int nonormals, int depthmode);
/* DRAW3D HIDE: the box of the last SHOW cleared to black, then no box. */
void gfx_3d_hide(gfx_state *gs, gfx_3d *t, int n);

/* DRAW3D DIAGNOSE: the per-face distance and dot product at x, y, z
 * (depth-sorted in order[] when sort); fills order, depth (distances,
 * sorted with order) and dots. */
void gfx_3d_diagnose(gfx_3d *t, int n, float x, float y, float z);

#endif
