/* The optimised renderer against the plain reference renderer on random
 * scenes: distances within 1e-4 relative, identical wall types, and every
 * differing pixel explained by a texel edge moved by at most one pixel. */
#include "helpers.h"
#include "ref_render.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint32_t rng = 12345;

static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}

static int range(int lo, int hi)
{
    return lo + (int)(next() % (uint32_t)(hi - lo + 1));
}

static double frand(double lo, double hi)
{
    return lo + (hi - lo) * (next() / 4294967296.0);
}

typedef struct scene_stats {
    long pixels, differ, worst_scene_differ;
    double worst_rel;
} scene_stats;

static void random_scene(ray_state *st, test_images *img, int *w, int *h)
{
    int mw = range(3, 24), mh = range(3, 24);
    static int64_t cells[24 * 24];
    for (int i = 0; i < mw * mh; i++) {
        int x = i % mw, y = i / mw;
        bool edge = x == 0 || y == 0 || x == mw - 1 || y == mh - 1;
        cells[i] = (edge && range(0, 4)) || range(0, 99) < 18 ? range(1, 31) : 0;
    }
    assert_int_equal(ray_map_cells(st, mw, mh, cells, mw * mh, NULL), RAY_OK);
    for (int t = 1; t <= 31; t++)
        if (range(0, 2) == 0)
            ray_define(st, t, range(0, 15), range(0, 15), range(0, 31),
                       range(0, 1));
    if (range(0, 1))
        ray_colour(st, range(0, 15), range(0, 15));
    else
        ray_colour_pattern(st, range(0, 15), range(0, 15), range(0, 15),
                           range(0, 15), range(0, 31), range(0, 31));
    for (int i = 0; i < 12; i++) {
        int x = range(0, mw - 1), y = range(0, mh - 1), v;
        ray_cell_get(st, x, y, &v);
        if (v && st->walls[v].door)
            ray_door_set(st, x, y, range(0, 3) == 0 ? frand(1.0, 2.0)
                                                   : frand(-0.2, 1.0));
    }
    /* the camera in an empty cell, or anywhere (inside walls, outside) */
    double cx, cy;
    int tries = 0;
    do {
        cx = frand(0.3, mw - 0.3);
        cy = frand(0.3, mh - 0.3);
    } while (cells[(int)cy * mw + (int)cx] != 0 && ++tries < 50);
    if (range(0, 19) == 0)
        cx = frand(-3, mw + 3);
    /* a quarter of the views look exactly along an axis, where one texel
     * axis never changes along a floor row */
    double angle = range(0, 3) ? frand(-720, 720) : 90.0 * range(-4, 4);
    ray_camera(st, cx, cy, angle, true, range(0, 4) ? frand(30, 100)
                                                    : frand(0, 200));
    memset(img, 0, sizeof *img);
    for (int n = 1; n <= 4; n++) {
        int iw = range(1, 16), ih = range(1, 16);
        char px[16 * 16 + 1];
        for (int i = 0; i < iw * ih; i++)
            px[i] = "0123456789ABCDEF"[range(0, 15)];
        px[iw * ih] = 0;
        test_image_set(img, n, iw, ih, px);
    }
    ray_sprite_src src = test_sprite_src(img, range(0, 15));
    ray_sprite_clear(st);
    for (int id = 0; id < range(0, 32); id++)
        ray_sprite_set(st, id, range(1, 4), frand(0, mw), frand(0, mh), &src);
    const int sizes[][2] = {{320, 240}, {321, 241}, {97, 55}, {64, 200},
                            {640, 480}, {2, 2}, {33, 17}};
    int k = range(0, 6);
    *w = sizes[k][0];
    *h = sizes[k][1];
}

/* Whether the reference scene shows colour c somewhere within one pixel of
 * pixel (x, y)'s centre: a texel edge moved by at most one pixel, in any
 * direction, including the sub-pixel texels near the horizon. */
static bool near_match(const ray_state *st, const ray_sprite_src *src, int w,
                       int h, int x, int y, int c)
{
    for (int j = -8; j <= 8; j++)
        for (int i = -8; i <= 8; i++)
            if (ref_sample(st, w, h, src, x + 0.5f + i / 8.0f,
                           y + 0.5f + j / 8.0f) == c)
                return true;
    return false;
}

static void engine_matches_reference_on_random_scenes(void **unused)
{
    (void)unused;
    test_mem mem;
    ray_alloc a = test_alloc(&mem);
    ray_state st;
    ray_init(&st, &a);
    static test_images img;
    scene_stats s = {0};
    static float ref_dist[640];
    static int ref_wall[640];
    for (int scene = 0; scene < 300; scene++) {
        int w, h;
        random_scene(&st, &img, &w, &h);
        ray_sprite_src src = test_sprite_src(&img, st.sprites[0].active ? 3 : 0);
        test_fb got = test_fb_new(w, h, 0xDD), ref = test_fb_new(w, h, 0xDD);
        assert_int_equal(ray_reserve_columns(&st, w), RAY_OK);
        assert_int_equal(ray_render(&st, &got.fb, &src), RAY_OK);
        test_fb_check_guards(&got);
        ref_render(&st, &ref.fb, &src, ref_dist, ref_wall);
        for (int x = 0; x < w; x++) {
            float d;
            int wall;
            ray_column_get(&st, x, &d, &wall);
            double rel = fabs(d - ref_dist[x]) / fmax(1.0, fabs(ref_dist[x]));
            if (rel > s.worst_rel)
                s.worst_rel = rel;
            if (rel > 1e-4 || wall != ref_wall[x])
                fail_msg("scene %d column %d: dist %g wall %d, reference %g %d",
                         scene, x, d, wall, ref_dist[x], ref_wall[x]);
        }
        long differ = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int c = test_px(&got.fb, x, y);
                if (c == test_px(&ref.fb, x, y))
                    continue;
                differ++;
                if (!near_match(&st, &src, w, h, x, y, c)) {
                    for (int py = y - 2; py <= y + 2; py++) {
                        char line[80];
                        int n = 0;
                        for (int px = x - 4; px <= x + 4; px++)
                            n += snprintf(line + n, sizeof line - n, "%c",
                                          px < 0 || py < 0 || px >= w || py >= h ? ' '
                                          : "0123456789ABCDEF"[test_px(&got.fb, px, py)]);
                        n += snprintf(line + n, sizeof line - n, " | ");
                        for (int px = x - 4; px <= x + 4; px++)
                            n += snprintf(line + n, sizeof line - n, "%c",
                                          px < 0 || py < 0 || px >= w || py >= h ? ' '
                                          : "0123456789ABCDEF"[test_px(&ref.fb, px, py)]);
                        print_message("%s\n", line);
                    }
                    fail_msg("scene %d (%dx%d): pixel %d,%d is %d, reference "
                             "%d, no neighbour has %d",
                             scene, w, h, x, y, c, test_px(&ref.fb, x, y), c);
                }
            }
        s.pixels += (long)w * h;
        s.differ += differ;
        if (differ * 1000 > s.worst_scene_differ * (long)w * h)
            s.worst_scene_differ = differ * 1000 / ((long)w * h);
        /* a systematic shift would move whole edges: keep it under 2 %, with
         * two rows of slack for tiny frames (with an odd height the centre
         * row lies exactly on a texel edge of every wall, a float tie) */
        if (differ * 50 > (long)w * h && differ > 2L * w) {
            for (int y = 0; y < h && w <= 64; y++) {
                char line[2 * 64 + 4];
                int n = 0;
                for (int x = 0; x < w; x++)
                    line[n++] = "0123456789ABCDEF"[test_px(&got.fb, x, y)];
                line[n++] = ' ';
                for (int x = 0; x < w; x++)
                    line[n++] = "0123456789ABCDEF"[test_px(&ref.fb, x, y)];
                line[n] = 0;
                print_message("%s\n", line);
            }
            fail_msg("scene %d: %ld of %d pixels differ", scene, differ, w * h);
        }
        test_fb_free(&got);
        test_fb_free(&ref);
    }
    print_message("reference check: %ld of %ld pixels differ (%.4f %%), worst "
                  "scene %.1f per mille, worst distance error %.2g\n",
                  s.differ, s.pixels, 100.0 * s.differ / s.pixels,
                  (double)s.worst_scene_differ, s.worst_rel);
    ray_shutdown(&st);
    assert_int_equal(mem.live, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(engine_matches_reference_on_random_scenes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
