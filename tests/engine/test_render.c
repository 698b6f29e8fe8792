/* RAY RENDER: analytic wall extents and distances, hand-computed texels on
 * walls, floor and ceiling, close walls cropped not squeezed, Y-side
 * dimming, mirror symmetry, odd sizes, guards, and the render's checks. */
#include "helpers.h"

#include <math.h>
#include <string.h>

static test_mem mem;
static ray_state st;

static const double TAN30 = 0.57735026918962576;

/* 5 x 5 room, wall type 5 at x = 4 facing a camera at (2.5, 2.5). */
static const char *const ROOM[] = {
    "11111", "10005", "10005", "10005", "11111",
};

static int setup(void **unused)
{
    (void)unused;
    ray_alloc a = test_alloc(&mem);
    ray_init(&st, &a);
    test_map(&st, 5, 5, ROOM);
    return 0;
}

static int teardown(void **unused)
{
    (void)unused;
    ray_shutdown(&st);
    assert_int_equal(mem.live, 0);
    return 0;
}

static void render(test_fb *t)
{
    assert_int_equal(ray_reserve_columns(&st, t->fb.width), RAY_OK);
    assert_int_equal(ray_render(&st, &t->fb, NULL), RAY_OK);
    test_fb_check_guards(t);
}

/* Texel index of a world coordinate, or -1 when the coordinate is within
 * `eps` texels of a texel edge (float rounding may go either way there). */
static int texel(double world, double eps)
{
    double t = world * 16.0;
    double f = t - floor(t);
    if (f < eps || f > 1.0 - eps)
        return -1;
    return (int)floor(t) & 7;
}

static double cam_of(int x, int w)
{
    return (2.0 * x + 1.0 - w) / w;
}

static void facing_wall_distance_and_extent(void **unused)
{
    (void)unused;
    ray_camera(&st, 2.5, 2.5, 0, true, 60);
    test_fb t = test_fb_new(320, 240, 0xDD);
    render(&t);
    assert_int_equal(ray_column_count(&st), 320);
    for (int x = 0; x < 320; x++) {
        float d;
        int w;
        assert_int_equal(ray_column_get(&st, x, &d, &w), RAY_OK);
        assert_true(fabsf(d - 1.5f) < 1e-5f);
        assert_int_equal(w, 5);
        /* h = 240 / 1.5 = 160 rows centred on the horizon: 40..199 */
        assert_int_equal(test_px(&t.fb, x, 39), 7);  /* cyan ceiling */
        assert_int_not_equal(test_px(&t.fb, x, 40), 7);
        assert_int_not_equal(test_px(&t.fb, x, 199), 0);
        assert_int_equal(test_px(&t.fb, x, 200), 0);  /* black floor */
    }
    float d;
    int w;
    assert_int_equal(ray_column_get(&st, 320, &d, &w), RAY_ERR_COLUMN);
    assert_int_equal(ray_column_get(&st, -1, &d, &w), RAY_ERR_COLUMN);
    test_fb_free(&t);
}

static void wall_texels_match_the_pattern_bits(void **unused)
{
    (void)unused;
    /* pattern 7 sets texel u = v in row v: fg on the diagonal */
    ray_define(&st, 5, 9, 1, 7, 0);
    ray_camera(&st, 2.5, 2.5, 0, true, 60);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t);
    int checked = 0;
    for (int x = 0; x < 320; x++) {
        int u = texel(2.5 + 1.5 * TAN30 * cam_of(x, 320), 1e-3);
        for (int y = 40; y < 200; y++) {
            /* v = (y + 0.5 - 40) / 160 of the wall, 16 texels a wall */
            double tv = (y + 0.5 - 40.0) * 16.0 / 160.0;
            double fv = tv - floor(tv);
            if (u < 0 || fv < 1e-3 || fv > 1 - 1e-3)
                continue;
            int v = (int)floor(tv) & 7;
            assert_int_equal(test_px(&t.fb, x, y), u == v ? 9 : 1);
            checked++;
        }
    }
    assert_true(checked > 300 * 150);
    test_fb_free(&t);
}

static void floor_and_ceiling_texels_match_the_pattern_bits(void **unused)
{
    (void)unused;
    ray_colour_pattern(&st, 12, 3, 8, 1, 7, 7);
    ray_camera(&st, 2.5, 2.5, 0, true, 60);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t);
    int checked = 0;
    for (int y = 200; y < 240; y++) {
        /* the floor seen at row y lies half_h / (y + 0.5 - half_h) away */
        double d = 120.0 / (y + 0.5 - 120.0);
        for (int x = 0; x < 320; x++) {
            int u = texel(2.5 + d, 1e-3);
            int v = texel(2.5 + d * TAN30 * cam_of(x, 320), 1e-3);
            if (u < 0 || v < 0)
                continue;
            assert_int_equal(test_px(&t.fb, x, y), u == v ? 12 : 8);
            assert_int_equal(test_px(&t.fb, x, 239 - y), u == v ? 3 : 1);
            checked++;
        }
    }
    assert_true(checked > 30 * 300);
    test_fb_free(&t);
}

/* rows of a wall `perp` away drawn with pattern 3 (texel rows 0 and 4 set)
 * that must be foreground */
static void check_horizontal_lines(double perp, const int *fg_rows, int n)
{
    ray_define(&st, 5, 6, 4, 3, 0);
    ray_camera(&st, 4.0 - perp, 2.5, 0, true, 60);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t);
    for (int x = 0; x < 320; x += 7) {
        for (int y = 0; y < 240; y++) {
            bool fg = false;
            for (int i = 0; i < n; i += 2)
                fg |= y >= fg_rows[i] && y <= fg_rows[i + 1];
            if (test_px(&t.fb, x, y) != (fg ? 6 : 4))
                fail_msg("perp %.2f pixel %d,%d is %d", perp, x, y,
                         test_px(&t.fb, x, y));
        }
    }
    test_fb_free(&t);
}

static void close_walls_are_cropped_not_squeezed(void **unused)
{
    (void)unused;
    /* 0.3 away the wall is 800 rows tall, its top at row -280: texel row
     * (y + 280.5) * 16 / 800 is 8 (pattern row 0) for rows 120..169 only */
    const int at_03[] = {120, 169};
    check_horizontal_lines(0.3, at_03, 2);
    /* 0.6 away: 400 rows from -80; texel rows 4, 8 and 12 */
    const int at_06[] = {20, 44, 120, 144, 220, 239};
    check_horizontal_lines(0.6, at_06, 6);
}

static void y_side_dimming_table(void **unused)
{
    (void)unused;
    /* green field (bits 2..1) minus one, saturating; red and blue kept */
    const uint8_t dimmed[16] = {0, 1, 0, 1, 2, 3, 4, 5,
                                8, 9, 8, 9, 10, 11, 12, 13};
    for (int c = 0; c < 16; c++)
        assert_int_equal(ray_dim_colour((uint8_t)c), dimmed[c]);
    assert_int_equal(ray_dim_colour(6), 4);   /* GREEN -> MIDGREEN */
    assert_int_equal(ray_dim_colour(14), 12); /* YELLOW -> BROWN */
    assert_int_equal(ray_dim_colour(8), 8);   /* RED stays */
    assert_int_equal(ray_dim_colour(1), 1);   /* BLUE stays */
}

static void y_side_walls_are_drawn_dimmed(void **unused)
{
    (void)unused;
    /* facing south at the y = 4 wall: a Y-side hit */
    static const char *const SOUTH[] = {"11111", "10001", "10001", "10001",
                                        "15551"};
    test_map(&st, 5, 5, SOUTH);
    ray_define(&st, 5, 6, 14, 1, 0); /* checkerboard GREEN / YELLOW */
    ray_camera(&st, 2.5, 2.5, 90, true, 60);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t);
    int seen[16] = {0};
    for (int x = 0; x < 320; x++)
        for (int y = 60; y < 180; y++)
            seen[test_px(&t.fb, x, y)]++;
    assert_true(seen[4] > 1000 && seen[12] > 1000);
    assert_int_equal(seen[6] + seen[14], 0);
    /* the X-side wall seen facing east is not dimmed */
    test_map(&st, 5, 5, ROOM);
    ray_define(&st, 5, 6, 14, 1, 0);
    ray_camera(&st, 2.5, 2.5, 0, true, 60);
    render(&t);
    memset(seen, 0, sizeof seen);
    for (int x = 0; x < 320; x++)
        for (int y = 60; y < 180; y++)
            seen[test_px(&t.fb, x, y)]++;
    assert_true(seen[6] > 1000 && seen[14] > 1000);
    assert_int_equal(seen[4] + seen[12], 0);
    test_fb_free(&t);
}

/* Whether colour c appears within one pixel of (x, y). */
static bool near_colour(const ray_fb *fb, int x, int y, int c)
{
    for (int ny = y - 1; ny <= y + 1; ny++)
        for (int nx = x - 1; nx <= x + 1; nx++)
            if (nx >= 0 && ny >= 0 && nx < fb->width && ny < fb->height &&
                test_px(fb, nx, ny) == c)
                return true;
    return false;
}

static void symmetric_room_renders_mirror_symmetric(void **unused)
{
    (void)unused;
    /* symmetric about y = 3.5 with patterns symmetric left-right (walls)
     * and top-bottom (floor, ceiling) */
    static const char *const HALL[] = {
        "111111111111", "100000000004", "1000D0000005", "100000000006",
        "1000D0000005", "100000000004", "111111111111",
    };
    test_map(&st, 12, 7, HALL);
    ray_define(&st, 6, 9, 3, 18, 0);
    ray_define(&st, 13, 10, 2, 21, 0);
    ray_colour_pattern(&st, 12, 3, 8, 1, 4, 18);
    const int widths[] = {320, 321, 64, 7};
    for (int k = 0; k < 4; k++) {
        int w = widths[k];
        ray_camera(&st, 1.5, 3.5, 0, true, 66);
        test_fb t = test_fb_new(w, 240, 0);
        render(&t);
        /* Mirror images, up to float rounding: a pixel may differ from its
         * mirror only by a texel edge moved one pixel, and rarely */
        int differ = 0;
        for (int y = 0; y < 240; y++)
            for (int x = 0; x < w / 2; x++) {
                int a = test_px(&t.fb, x, y), b = test_px(&t.fb, w - 1 - x, y);
                if (a == b)
                    continue;
                differ++;
                if (!near_colour(&t.fb, w - 1 - x, y, a) ||
                    !near_colour(&t.fb, x, y, b))
                    fail_msg("width %d: pixel %d,%d is %d, its mirror %d", w,
                             x, y, a, b);
            }
        assert_true(differ * 1000 <= w * 240);
        for (int x = 0; x < w / 2; x++) {
            float a, b;
            ray_column_get(&st, x, &a, NULL);
            ray_column_get(&st, w - 1 - x, &b, NULL);
            assert_true(fabsf(a - b) <= 1e-5f * a);
        }
        test_fb_free(&t);
    }
}

static void every_pixel_is_drawn_at_any_size(void **unused)
{
    (void)unused;
    /* LILAC (13) appears nowhere in the scene: any 13 left over is a pixel
     * the render skipped (the firmware never draws one screen row) */
    ray_colour_pattern(&st, 12, 3, 8, 1, 1, 3);
    ray_camera(&st, 2.5, 2.5, 20, true, 60);
    const int sizes[][2] = {{320, 240}, {321, 241}, {1, 1}, {2, 1}, {1, 2},
                            {3, 3},     {17, 9},    {640, 480}, {4, 239}};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        int w = sizes[k][0], h = sizes[k][1];
        test_fb t = test_fb_new(w, h, 0xDD);
        render(&t);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++)
                if (test_px(&t.fb, x, y) == 13)
                    fail_msg("%dx%d: pixel %d,%d not drawn", w, h, x, y);
            if (w & 1) /* the spare nibble of an odd row is left alone */
                assert_int_equal(test_px(&t.fb, w, y), 13);
        }
        test_fb_free(&t);
    }
}

static void render_keeps_to_its_stride(void **unused)
{
    (void)unused;
    ray_camera(&st, 2.5, 2.5, 0, true, 60);
    /* a 100 x 50 view inside a wider buffer: bytes beyond 50 per row stay */
    uint8_t buf[80 * 50];
    memset(buf, 0xDD, sizeof buf);
    ray_fb fb = {buf, 100, 50, 80};
    assert_int_equal(ray_reserve_columns(&st, 100), RAY_OK);
    assert_int_equal(ray_render(&st, &fb, NULL), RAY_OK);
    for (int y = 0; y < 50; y++)
        for (int b = 50; b < 80; b++)
            assert_int_equal(buf[y * 80 + b], 0xDD);
}

static void render_checks_and_does_not_allocate(void **unused)
{
    (void)unused;
    test_fb t = test_fb_new(320, 240, 0);
    assert_int_equal(ray_render(&st, &t.fb, NULL), RAY_ERR_FB_SIZE);
    assert_int_equal(ray_reserve_columns(&st, 0), RAY_ERR_FB_SIZE);
    assert_int_equal(ray_reserve_columns(&st, RAY_SCREEN_MAX + 1),
                     RAY_ERR_FB_SIZE);
    assert_int_equal(ray_reserve_columns(&st, 200), RAY_OK);
    assert_int_equal(ray_render(&st, &t.fb, NULL), RAY_ERR_FB_SIZE);
    assert_int_equal(ray_reserve_columns(&st, 320), RAY_OK);
    int allocs = mem.allocs;
    assert_int_equal(ray_reserve_columns(&st, 100), RAY_OK);
    assert_int_equal(ray_render(&st, &t.fb, NULL), RAY_OK);
    assert_int_equal(ray_render(&st, &t.fb, NULL), RAY_OK);
    assert_int_equal(mem.allocs, allocs);
    ray_fb bad = t.fb;
    bad.pixels = NULL;
    assert_int_equal(ray_render(&st, &bad, NULL), RAY_ERR_NO_FRAMEBUFFER);
    assert_int_equal(ray_render(&st, NULL, NULL), RAY_ERR_NO_FRAMEBUFFER);
    bad = t.fb;
    bad.stride = 159;
    assert_int_equal(ray_render(&st, &bad, NULL), RAY_ERR_FB_SIZE);
    bad = t.fb;
    bad.height = 0;
    assert_int_equal(ray_render(&st, &bad, NULL), RAY_ERR_FB_SIZE);
    bad.height = RAY_SCREEN_MAX + 1;
    assert_int_equal(ray_render(&st, &bad, NULL), RAY_ERR_FB_SIZE);
    ray_state fresh;
    test_mem fresh_mem;
    ray_alloc a = test_alloc(&fresh_mem);
    ray_init(&fresh, &a);
    ray_camera(&fresh, 1, 1, 0, false, 0);
    ray_reserve_columns(&fresh, 320);
    assert_int_equal(ray_render(&fresh, &t.fb, NULL), RAY_ERR_NO_MAP);
    float d;
    assert_int_equal(ray_column_get(&fresh, 0, &d, NULL), RAY_ERR_COLUMN);
    ray_shutdown(&fresh);
    assert_int_equal(fresh_mem.live, 0);
    test_fb_free(&t);
}

static void camera_outside_the_map_sees_the_boundary(void **unused)
{
    (void)unused;
    ray_camera(&st, -1e30, 1e30, 33, true, 60);
    test_fb t = test_fb_new(32, 24, 0xDD);
    render(&t);
    for (int x = 0; x < 32; x++) {
        float d;
        int w;
        ray_column_get(&st, x, &d, &w);
        assert_true(d == 0.0f);
        assert_int_equal(w, 1);
        for (int y = 0; y < 24; y++) /* wall type 1: solid GREEN */
            assert_int_equal(test_px(&t.fb, x, y), 6);
    }
    test_fb_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(facing_wall_distance_and_extent, setup, teardown),
        cmocka_unit_test_setup_teardown(wall_texels_match_the_pattern_bits, setup, teardown),
        cmocka_unit_test_setup_teardown(floor_and_ceiling_texels_match_the_pattern_bits, setup, teardown),
        cmocka_unit_test_setup_teardown(close_walls_are_cropped_not_squeezed, setup, teardown),
        cmocka_unit_test(y_side_dimming_table),
        cmocka_unit_test_setup_teardown(y_side_walls_are_drawn_dimmed, setup, teardown),
        cmocka_unit_test_setup_teardown(symmetric_room_renders_mirror_symmetric, setup, teardown),
        cmocka_unit_test_setup_teardown(every_pixel_is_drawn_at_any_size, setup, teardown),
        cmocka_unit_test_setup_teardown(render_keeps_to_its_stride, setup, teardown),
        cmocka_unit_test_setup_teardown(render_checks_and_does_not_allocate, setup, teardown),
        cmocka_unit_test_setup_teardown(camera_outside_the_map_sees_the_boundary, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
