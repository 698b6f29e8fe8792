/* RAY MINIMAP: every pixel of a small map, door states, sprite and camera
 * dots, border, clipping, and limits. */
#include "helpers.h"

#include <string.h>

static test_mem mem;
static ray_state st;
static test_images images;

static const char *const MAP[] = {"1111", "10G1", "1111"};

static int setup(void **unused)
{
    (void)unused;
    ray_alloc a = test_alloc(&mem);
    ray_init(&st, &a);
    test_map(&st, 4, 3, MAP);
    ray_define(&st, 16, 9, 12, 15, 1); /* closed door shows MAGENTA */
    ray_camera(&st, 1.5, 1.5, 0, false, 0);
    memset(&images, 0, sizeof images);
    test_image_set(&images, 1, 1, 1, "9");
    ray_sprite_src src = test_sprite_src(&images, 0);
    ray_sprite_set(&st, 0, 1, 2.7, 1.2, &src);
    return 0;
}

static int teardown(void **unused)
{
    (void)unused;
    ray_shutdown(&st);
    assert_int_equal(mem.live, 0);
    return 0;
}

/* The expected picture of the 4 x 3 map at size 8 drawn at (ox, oy): 8 x 6
 * map pixels, pixel (i, j) showing cell (i / 2, j / 2). */
static int expected(int px, int py, int ox, int oy, int door_colour)
{
    int i = px - ox, j = py - oy;
    if (i >= -1 && i <= 8 && (j == -1 || j == 6))
        return 2;
    if ((i == -1 || i == 8) && j >= 0 && j < 6)
        return 2;
    if (i < 0 || i >= 8 || j < 0 || j >= 6)
        return 13;
    /* camera (1.5, 1.5) -> (3, 3), heading east: (4, 3) and (5, 3) */
    if (j == 3 && i >= 3 && i <= 5)
        return 15;
    /* sprite (2.7, 1.2) -> (5, 2) */
    if (i == 5 && j == 2)
        return 14;
    int cx = i / 2, cy = j / 2;
    if (cy != 1 || cx == 0 || cx == 3)
        return 6;
    return cx == 1 ? 0 : door_colour;
}

static void check(const test_fb *t, int ox, int oy, int door_colour)
{
    for (int y = 0; y < t->fb.height; y++)
        for (int x = 0; x < t->fb.width; x++)
            if (test_px(&t->fb, x, y) != expected(x, y, ox, oy, door_colour))
                fail_msg("minimap at %d,%d: pixel %d,%d is %d, want %d", ox,
                         oy, x, y, test_px(&t->fb, x, y),
                         expected(x, y, ox, oy, door_colour));
}

static void every_pixel_of_a_small_map(void **unused)
{
    (void)unused;
    test_fb t = test_fb_new(40, 40, 0xDD);
    assert_int_equal(ray_minimap(&st, &t.fb, 10, 20, 8), RAY_OK);
    check(&t, 10, 20, 9);
    test_fb_check_guards(&t);
    test_fb_free(&t);
}

static void door_states_change_the_door_colour(void **unused)
{
    (void)unused;
    const struct {
        double offset;
        int colour;
    } cases[] = {{0.0, 9}, {0.01, 14}, {0.5, 14}, {0.99, 14}, {1.0, 0}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        assert_int_equal(ray_door_set(&st, 2, 1, cases[k].offset), RAY_OK);
        test_fb t = test_fb_new(40, 40, 0xDD);
        ray_minimap(&st, &t.fb, 10, 20, 8);
        check(&t, 10, 20, cases[k].colour);
        test_fb_free(&t);
    }
    ray_door_close(&st, 2, 1);
    test_fb t = test_fb_new(40, 40, 0xDD);
    ray_minimap(&st, &t.fb, 10, 20, 8);
    check(&t, 10, 20, 9);
    test_fb_free(&t);
}

static void clipped_at_every_edge(void **unused)
{
    (void)unused;
    const int origins[][2] = {{-3, -2}, {35, 36}, {0, 0}, {-20, 5}, {5, 39}};
    for (size_t k = 0; k < sizeof origins / sizeof origins[0]; k++) {
        test_fb t = test_fb_new(40, 40, 0xDD);
        assert_int_equal(ray_minimap(&st, &t.fb, origins[k][0], origins[k][1], 8),
                         RAY_OK);
        check(&t, origins[k][0], origins[k][1], 9);
        test_fb_check_guards(&t);
        test_fb_free(&t);
    }
    test_fb t = test_fb_new(40, 40, 0xDD);
    assert_int_equal(ray_minimap(&st, &t.fb, 2000000000, -2000000000, 256),
                     RAY_OK);
    assert_int_equal(ray_minimap(&st, &t.fb, 30, 30, 256), RAY_OK);
    test_fb_check_guards(&t);
    test_fb_free(&t);
}

static void scale_fits_the_longer_axis(void **unused)
{
    (void)unused;
    /* 57 x 51 at size 48: 48 x 42 pixels, border at x 1 and 50 */
    static int64_t cells[57 * 51];
    for (int i = 0; i < 57 * 51; i++)
        cells[i] = 1;
    ray_map_cells(&st, 57, 51, cells, 57 * 51, NULL);
    ray_camera(&st, 1e30, 1e30, 0, false, 0); /* off the map: no dot */
    ray_sprite_clear(&st);
    test_fb t = test_fb_new(320, 240, 0xDD);
    ray_minimap(&st, &t.fb, 2, 2, 48);
    for (int x = 0; x < 60; x++) {
        int want = (x == 1 || x == 50) ? 2 : (x >= 2 && x < 50) ? 6 : 13;
        assert_int_equal(test_px(&t.fb, x, 20), want);
    }
    for (int y = 0; y < 60; y++) {
        int want = (y == 1 || y == 44) ? 2 : (y >= 2 && y < 44) ? 6 : 13;
        assert_int_equal(test_px(&t.fb, 20, y), want);
    }
    test_fb_free(&t);
}

static void minimap_limits(void **unused)
{
    (void)unused;
    test_fb t = test_fb_new(40, 40, 0xDD);
    assert_int_equal(ray_minimap(&st, &t.fb, 0, 0, 3), RAY_ERR_MINIMAP_SIZE);
    assert_int_equal(ray_minimap(&st, &t.fb, 0, 0, 257), RAY_ERR_MINIMAP_SIZE);
    assert_int_equal(ray_minimap(&st, NULL, 0, 0, 8), RAY_ERR_NO_FRAMEBUFFER);
    ray_fb bad = t.fb;
    bad.width = 0;
    assert_int_equal(ray_minimap(&st, &bad, 0, 0, 8), RAY_ERR_FB_SIZE);
    for (int i = 0; i < 40 * 20; i++)
        assert_int_equal(t.fb.pixels[i], 0xDD);
    ray_shutdown(&st);
    ray_camera(&st, 1, 1, 0, false, 0);
    assert_int_equal(ray_minimap(&st, &t.fb, 0, 0, 8), RAY_ERR_NO_MAP);
    test_fb_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(every_pixel_of_a_small_map, setup, teardown),
        cmocka_unit_test_setup_teardown(door_states_change_the_door_colour, setup, teardown),
        cmocka_unit_test_setup_teardown(clipped_at_every_edge, setup, teardown),
        cmocka_unit_test_setup_teardown(scale_fits_the_longer_axis, setup, teardown),
        cmocka_unit_test_setup_teardown(minimap_limits, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
