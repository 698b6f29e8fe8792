/* The scene tool's per-pose files: poseNN.fb (raw framebuffer bytes),
 * poseNN.dist (little-endian float32 per column), poseNN.wall (one byte per
 * column), poseNN.png, and the comparison of a frame with such files that
 * another run (the ARM runner) wrote. Host only: uses stdio. */
#ifndef RAYMITE_BENCH_FRAMES_H
#define RAYMITE_BENCH_FRAMES_H

#include <stddef.h>
#include <stdint.h>

/* One rendered pose as the tool keeps it. */
typedef struct frame {
    int pose;              /* 0-based; files are named pose%02d.* */
    int width, height;     /* pixels */
    const uint8_t *pixels; /* (width + 1) / 2 * height bytes, rows packed */
    const float *dist;     /* width perpendicular distances, RAY(DIST col) */
    const uint8_t *wall;   /* width wall types, RAY(WALL col) */
} frame;

/* How a frame differs from the files of the same pose in another folder. */
typedef struct frame_diff {
    long pixels;            /* pixels whose index differs */
    int first_x, first_y;   /* the first such pixel (row-major), if any */
    int col_lo, col_hi;     /* columns that hold differing pixels */
    int pixel_cols;         /* how many columns hold differing pixels */
    int pixel_cols_same_dist; /* ... of which have bit-identical dist */
    int dist_cols;          /* columns whose dist bits differ */
    uint32_t dist_max_ulps; /* largest of those differences, in ulps */
    int wall_cols;          /* columns whose wall type differs */
} frame_diff;

/* Writes DIR/poseNN.fb, .dist and .wall. 0, or -1 with a reason in err. */
int frames_dump(const char *dir, const frame *f, char *err, size_t err_len);

/* Writes DIR/poseNN.png in the manual's palette, scale 1. */
int frames_png(const char *dir, const frame *f, char *err, size_t err_len);

/* Compares f with DIR/poseNN.{fb,dist,wall}; a missing or wrongly sized
 * file is an error (-1 with a reason), differences are not. */
int frames_compare(const char *dir, const frame *f, frame_diff *d, char *err,
                   size_t err_len);

#endif
