/* Billboard sprites: projection size and position, texel sampling of odd
 * widths, transparency, depth order, occlusion by nearer walls, and the
 * slot commands with their limits. */
#include "helpers.h"

#include <math.h>
#include <string.h>

static test_mem mem;
static ray_state st;
static test_images images;

/* 9 x 5 room; the east wall (type 5) is 5.5 from a camera at (2.5, 2.5). */
static const char *const ROOM[] = {
    "111111111", "100000005", "100000005", "100000005", "111111111",
};

static int setup(void **unused)
{
    (void)unused;
    ray_alloc a = test_alloc(&mem);
    ray_init(&st, &a);
    test_map(&st, 9, 5, ROOM);
    ray_camera(&st, 2.5, 2.5, 0, true, 60);
    memset(&images, 0, sizeof images);
    return 0;
}

static int teardown(void **unused)
{
    (void)unused;
    ray_shutdown(&st);
    assert_int_equal(mem.live, 0);
    return 0;
}

static void render(test_fb *t, int transparent)
{
    ray_sprite_src src = test_sprite_src(&images, transparent);
    assert_int_equal(ray_reserve_columns(&st, t->fb.width), RAY_OK);
    assert_int_equal(ray_render(&st, &t->fb, &src), RAY_OK);
    test_fb_check_guards(t);
}

/* 8 x 8 image: texel (u, v) = 1 + (u + 2 v) % 15, index 0 where u == v */
static void checker_image(int n)
{
    char px[65];
    for (int v = 0; v < 8; v++)
        for (int u = 0; u < 8; u++)
            px[v * 8 + u] = u == v ? '0' : "0123456789ABCDEF"[1 + (u + 2 * v) % 15];
    px[64] = 0;
    test_image_set(&images, n, 8, 8, px);
}

static void sprite_size_position_and_texels(void **unused)
{
    (void)unused;
    checker_image(3);
    ray_sprite_src src = test_sprite_src(&images, 0);
    /* 1.2 ahead: 200 rows tall, centred: rows 20..219, columns 60..259,
     * 25 pixels a texel */
    assert_int_equal(ray_sprite_set(&st, 4, 3, 3.7, 2.5, &src), RAY_OK);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t, 0);
    test_fb t0 = test_fb_new(320, 240, 0);
    ray_sprite_remove(&st, 4);
    render(&t0, 0);
    for (int y = 0; y < 240; y++) {
        for (int x = 0; x < 320; x++) {
            int got = test_px(&t.fb, x, y), bare = test_px(&t0.fb, x, y);
            bool inside = x >= 60 && x < 260 && y >= 20 && y < 220;
            if (!inside) {
                assert_int_equal(got, bare);
                continue;
            }
            int u = (x - 60) / 25, v = (y - 20) / 25;
            int want = u == v ? bare : 1 + (u + 2 * v) % 15;
            if (got != want)
                fail_msg("pixel %d,%d: %d, want %d", x, y, got, want);
        }
    }
    test_fb_free(&t);
    test_fb_free(&t0);
}

static void sprites_keep_their_image_aspect(void **unused)
{
    (void)unused;
    char px[16 * 8 + 1];
    memset(px, '9', 16 * 8);
    px[16 * 8] = 0;
    test_image_set(&images, 1, 16, 8, px);
    ray_sprite_src src = test_sprite_src(&images, 0);
    /* 2.0 ahead: 120 rows tall, so 240 wide: columns 40..279 */
    ray_sprite_set(&st, 0, 1, 4.5, 2.5, &src);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t, 0);
    for (int x = 0; x < 320; x++) {
        bool inside = x >= 40 && x < 280;
        assert_int_equal(test_px(&t.fb, x, 120) == 9, inside);
    }
    for (int y = 0; y < 240; y++)
        assert_int_equal(test_px(&t.fb, 160, y) == 9, y >= 60 && y < 180);
    test_fb_free(&t);
}

static void odd_width_images_do_not_shear(void **unused)
{
    (void)unused;
    /* 3 x 2, packed continuously: row 1 starts in the middle of byte 1 */
    test_image_set(&images, 7, 3, 2, "123456");
    assert_int_equal(images.data[7][1], 0x43);
    ray_sprite_src src = test_sprite_src(&images, 0);
    ray_sprite_set(&st, 0, 7, 4.5, 2.5, &src);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t, 0);
    /* 120 rows tall (60..179), 180 wide (70..249): 60 pixels a texel */
    const int rows[2] = {90, 150}, cols[3] = {100, 160, 220};
    for (int r = 0; r < 2; r++)
        for (int c = 0; c < 3; c++)
            assert_int_equal(test_px(&t.fb, cols[c], rows[r]), 1 + r * 3 + c);
    test_fb_free(&t);
}

static void transparent_colour_is_not_drawn(void **unused)
{
    (void)unused;
    test_image_set(&images, 2, 2, 1, "5A");
    ray_sprite_src src = test_sprite_src(&images, 10);
    ray_sprite_set(&st, 0, 2, 4.5, 2.5, &src);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t, 10);
    /* 120 wide: the left texel (100..159) drawn, the right one not */
    assert_int_equal(test_px(&t.fb, 130, 120), 5);
    int right = test_px(&t.fb, 190, 120);
    assert_int_not_equal(right, 10);
    render(&t, 5);
    assert_int_equal(test_px(&t.fb, 190, 120), 10);
    assert_int_not_equal(test_px(&t.fb, 130, 120), 5);
    test_fb_free(&t);
}

static void nearer_sprites_are_drawn_over_farther_ones(void **unused)
{
    (void)unused;
    test_image_set(&images, 1, 1, 1, "9");
    test_image_set(&images, 2, 1, 1, "A");
    ray_sprite_src src = test_sprite_src(&images, 0);
    for (int order = 0; order < 2; order++) {
        int far_id = order ? 7 : 2, near_id = order ? 2 : 7;
        ray_sprite_clear(&st);
        /* far: 3.0 ahead, columns 120..199, rows 80..159; near: 2.0 ahead,
         * 0.4 to the right, columns 155..274, rows 60..179 */
        ray_sprite_set(&st, far_id, 1, 5.5, 2.5, &src);
        ray_sprite_set(&st, near_id, 2, 4.5, 2.9, &src);
        test_fb t = test_fb_new(320, 240, 0);
        render(&t, 0);
        assert_int_equal(test_px(&t.fb, 130, 120), 9);
        assert_int_equal(test_px(&t.fb, 180, 120), 10); /* overlap */
        assert_int_equal(test_px(&t.fb, 156, 100), 10);
        assert_int_equal(test_px(&t.fb, 154, 100), 9);
        assert_int_equal(test_px(&t.fb, 250, 170), 10);
        test_fb_free(&t);
    }
}

static void walls_nearer_than_a_sprite_hide_it(void **unused)
{
    (void)unused;
    /* a pillar at (3, 3) whose north face is nearer than 1.2 for columns
     * right of about 275; a sprite 1.2 ahead spanning columns 175..319 */
    ray_cell_set(&st, 3, 3, 2);
    test_image_set(&images, 1, 1, 1, "9");
    ray_sprite_src src = test_sprite_src(&images, 0);
    ray_sprite_set(&st, 0, 1, 3.7, 3.0, &src);
    ray_define(&st, 2, 6, 6, 0, 0);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t, 0);
    int hidden = 0, shown = 0;
    for (int x = 180; x < 320; x++) {
        float d;
        ray_column_get(&st, x, &d, NULL);
        int px = test_px(&t.fb, x, 120);
        if (d < 1.2f) {
            assert_int_not_equal(px, 9);
            hidden++;
        } else {
            assert_int_equal(px, 9);
            shown++;
        }
    }
    assert_true(hidden > 30 && shown > 80);
    /* behind the east wall: not drawn at all */
    ray_sprite_set(&st, 0, 1, 8.5, 2.5, &src);
    render(&t, 0);
    for (int x = 0; x < 320; x++)
        for (int y = 0; y < 240; y++)
            assert_int_not_equal(test_px(&t.fb, x, y), 9);
    /* behind the camera: not drawn */
    ray_sprite_set(&st, 0, 1, 1.5, 2.5, &src);
    render(&t, 0);
    for (int x = 0; x < 320; x++)
        assert_int_not_equal(test_px(&t.fb, x, 120), 9);
    test_fb_free(&t);
}

static void closed_buffers_are_skipped(void **unused)
{
    (void)unused;
    test_image_set(&images, 5, 1, 1, "9");
    ray_sprite_src src = test_sprite_src(&images, 0);
    ray_sprite_set(&st, 3, 5, 4.5, 2.5, &src);
    images.img[5].pixels = NULL; /* SPRITE CLOSE 5 */
    test_fb t = test_fb_new(320, 240, 0);
    render(&t, 0);
    assert_int_not_equal(test_px(&t.fb, 160, 120), 9);
    int n;
    ray_sprite_count(&st, &n);
    assert_int_equal(n, 1);
    test_fb_free(&t);
}

static void slot_commands_and_limits(void **unused)
{
    (void)unused;
    test_image_set(&images, 64, 1, 1, "9");
    test_image_set(&images, 1, 1, 1, "9");
    ray_sprite_src src = test_sprite_src(&images, 0);
    assert_int_equal(ray_sprite_set(&st, 31, 64, 1.25, 2.1, &src), RAY_OK);
    assert_int_equal(ray_sprite_set(&st, 0, 1, 3, 3, &src), RAY_OK);
    test_snapshot snap;
    test_snap(&st, &snap);
    assert_int_equal(ray_sprite_set(&st, 32, 1, 1, 1, &src), RAY_ERR_SPRITE_ID);
    assert_int_equal(ray_sprite_set(&st, -1, 1, 1, 1, &src), RAY_ERR_SPRITE_ID);
    assert_int_equal(ray_sprite_set(&st, 0, 0, 1, 1, &src),
                     RAY_ERR_SPRITE_BUFFER);
    assert_int_equal(ray_sprite_set(&st, 0, 65, 1, 1, &src),
                     RAY_ERR_SPRITE_BUFFER);
    assert_int_equal(ray_sprite_set(&st, 0, 2, 1, 1, &src),
                     RAY_ERR_SPRITE_NOT_LOADED);
    assert_int_equal(ray_sprite_set(&st, 0, 1, NAN, 1, &src),
                     RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_sprite_set(&st, 0, 1, 1, -INFINITY, &src),
                     RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_sprite_set(&st, 0, 1, 1, 1, NULL),
                     RAY_ERR_SPRITE_NOT_LOADED);
    assert_int_equal(ray_sprite_remove(&st, 32), RAY_ERR_SPRITE_ID);
    float x, y;
    bool active;
    assert_int_equal(ray_sprite_get(&st, -1, &x, &y, &active),
                     RAY_ERR_SPRITE_ID);
    test_assert_unchanged(&st, &snap);
    int n;
    ray_sprite_count(&st, &n);
    assert_int_equal(n, 2);
    ray_sprite_get(&st, 31, &x, &y, &active);
    assert_true(x == 1.25f && y == 2.1f && active);
    ray_sprite_remove(&st, 31);
    ray_sprite_count(&st, &n);
    assert_int_equal(n, 1);
    ray_sprite_get(&st, 31, &x, &y, &active);
    assert_true(x == 1.25f && !active);
    ray_sprite_clear(&st);
    ray_sprite_count(&st, &n);
    assert_int_equal(n, 0);
    /* huge positions are accepted (saturated) and render harmlessly */
    assert_int_equal(ray_sprite_set(&st, 5, 1, 1e300, -1e300, &src), RAY_OK);
    assert_int_equal(ray_sprite_set(&st, 6, 1, 2.5, 2.5, &src), RAY_OK);
    test_fb t = test_fb_new(64, 48, 0);
    render(&t, 0);
    test_fb_free(&t);
    /* RAY SPRITE opens a fresh state after RAY CLOSE */
    ray_shutdown(&st);
    assert_int_equal(ray_sprite_set(&st, 0, 1, 1, 1, &src), RAY_OK);
    assert_true(ray_is_open(&st));
}

static void thirty_two_sprites_render(void **unused)
{
    (void)unused;
    checker_image(9);
    ray_sprite_src src = test_sprite_src(&images, 0);
    for (int id = 0; id < 32; id++)
        assert_int_equal(ray_sprite_set(&st, id, 9, 3.0 + (id % 8) * 0.6,
                                        1.3 + (id / 8) * 0.7, &src),
                         RAY_OK);
    test_fb t = test_fb_new(320, 240, 0);
    render(&t, 0);
    int n;
    ray_sprite_count(&st, &n);
    assert_int_equal(n, 32);
    test_fb_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(sprite_size_position_and_texels, setup, teardown),
        cmocka_unit_test_setup_teardown(sprites_keep_their_image_aspect, setup, teardown),
        cmocka_unit_test_setup_teardown(odd_width_images_do_not_shear, setup, teardown),
        cmocka_unit_test_setup_teardown(transparent_colour_is_not_drawn, setup, teardown),
        cmocka_unit_test_setup_teardown(nearer_sprites_are_drawn_over_farther_ones, setup, teardown),
        cmocka_unit_test_setup_teardown(walls_nearer_than_a_sprite_hide_it, setup, teardown),
        cmocka_unit_test_setup_teardown(closed_buffers_are_skipped, setup, teardown),
        cmocka_unit_test_setup_teardown(slot_commands_and_limits, setup, teardown),
        cmocka_unit_test_setup_teardown(thirty_two_sprites_render, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
