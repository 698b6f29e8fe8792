/* RAY CAMERA / TURN / MOVE: single precision, normalisation, collision box,
 * sliding, doors, and moves of any speed. */
#include "helpers.h"

#include <float.h>
#include <math.h>

static test_mem mem;
static ray_state st;

/* 8 x 6 room; a one-cell-thick wall at x = 4 with a door (type 16) at
 * (4, 3). */
static const char *const ROOM[] = {
    "11111111",
    "10001001",
    "10001001",
    "1000G001",
    "10001001",
    "11111111",
};

static int setup(void **unused)
{
    (void)unused;
    ray_alloc a = test_alloc(&mem);
    ray_init(&st, &a);
    return 0;
}

static int teardown(void **unused)
{
    (void)unused;
    ray_shutdown(&st);
    assert_int_equal(mem.live, 0);
    return 0;
}

static float cx(void)
{
    return st.cam_x;
}

static float cy(void)
{
    return st.cam_y;
}

static void camera_values_are_single_precision(void **unused)
{
    (void)unused;
    assert_int_equal(ray_camera(&st, 2.1, 3.3, 45.0, true, 66.0), RAY_OK);
    float x, y, a, fov;
    ray_camera_get(&st, &x, &y, &a, &fov);
    assert_true(x == 2.1f);
    /* what RAY(CAMX) prints with ten significant digits: 2.099999905 */
    assert_true(fabs((double)x - 2.099999905) < 5e-10);
    assert_true(y == 3.3f);
    assert_true(a == 45.0f);
    assert_true(fov == 66.0f);
}

static void fov_is_clamped_or_kept(void **unused)
{
    (void)unused;
    float fov;
    ray_camera(&st, 1, 1, 0, true, 5.0);
    ray_camera_get(&st, NULL, NULL, NULL, &fov);
    assert_true(fov == 10.0f);
    ray_camera(&st, 1, 1, 0, true, 1e300);
    ray_camera_get(&st, NULL, NULL, NULL, &fov);
    assert_true(fov == 170.0f);
    ray_camera(&st, 1, 1, 0, true, -400);
    ray_camera_get(&st, NULL, NULL, NULL, &fov);
    assert_true(fov == 10.0f);
    ray_camera(&st, 1, 1, 0, true, 90);
    ray_camera(&st, 2, 2, 10, false, 0);
    ray_camera_get(&st, NULL, NULL, NULL, &fov);
    assert_true(fov == 90.0f);
}

static void camera_rejects_non_finite_and_saturates_huge(void **unused)
{
    (void)unused;
    ray_camera(&st, 1, 1, 0, true, 60);
    test_snapshot snap;
    test_snap(&st, &snap);
    assert_int_equal(ray_camera(&st, NAN, 1, 0, false, 0), RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_camera(&st, 1, INFINITY, 0, false, 0),
                     RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_camera(&st, 1, 1, -INFINITY, false, 0),
                     RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_camera(&st, 1, 1, 0, true, NAN), RAY_ERR_NOT_FINITE);
    test_assert_unchanged(&st, &snap);
    assert_int_equal(ray_camera(&st, 1e300, -1e300, 1e300, false, 0), RAY_OK);
    assert_true(st.cam_x == FLT_MAX);
    assert_true(st.cam_y == -FLT_MAX);
    assert_true(st.cam_angle >= 0.0f && st.cam_angle < 360.0f);
}

static void angles_normalise_to_0_360(void **unused)
{
    (void)unused;
    test_map(&st, 8, 6, ROOM);
    ray_camera(&st, 2.5, 2.5, -30, false, 0);
    assert_true(st.cam_angle == 330.0f);
    ray_camera(&st, 2.5, 2.5, 720, false, 0);
    assert_true(st.cam_angle == 0.0f);
    assert_int_equal(ray_turn(&st, -5), RAY_OK);
    assert_true(st.cam_angle == 355.0f);
    assert_int_equal(ray_turn(&st, 10), RAY_OK);
    assert_true(fabsf(st.cam_angle - 5.0f) < 1e-4f);
    assert_int_equal(ray_turn(&st, 360 * 3), RAY_OK);
    assert_true(fabsf(st.cam_angle - 5.0f) < 1e-3f);
    /* the firmware's subtraction loop never returns for these */
    assert_int_equal(ray_turn(&st, 1e30), RAY_OK);
    assert_true(st.cam_angle >= 0.0f && st.cam_angle < 360.0f);
    assert_int_equal(ray_turn(&st, -1e300), RAY_OK);
    assert_true(st.cam_angle >= 0.0f && st.cam_angle < 360.0f);
    assert_int_equal(ray_turn(&st, -1e-30), RAY_OK);
    assert_true(st.cam_angle >= 0.0f && st.cam_angle < 360.0f);
    float before = st.cam_angle;
    assert_int_equal(ray_turn(&st, NAN), RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_turn(&st, INFINITY), RAY_ERR_NOT_FINITE);
    assert_true(st.cam_angle == before);
    /* 16 turns of 5.625 make exactly 90 degrees (the demo relies on it) */
    ray_camera(&st, 2.5, 2.5, 0, false, 0);
    for (int i = 0; i < 64; i++)
        ray_turn(&st, 5.625);
    assert_true(st.cam_angle == 0.0f);
}

static void turn_and_move_need_a_map(void **unused)
{
    (void)unused;
    ray_camera(&st, 2.5, 2.5, 0, false, 0);
    assert_int_equal(ray_turn(&st, 5), RAY_ERR_NO_MAP);
    assert_int_equal(ray_move(&st, 0.1, 0), RAY_ERR_NO_MAP);
}

static void move_forward_backward_and_strafe(void **unused)
{
    (void)unused;
    test_map(&st, 8, 6, ROOM);
    ray_camera(&st, 2.0, 2.5, 0, false, 0);
    assert_int_equal(ray_move(&st, 0.25, 0), RAY_OK);
    assert_true(cx() == 2.25f && cy() == 2.5f);
    ray_move(&st, -0.25, 0);
    assert_true(cx() == 2.0f && cy() == 2.5f);
    /* strafe right of east is south (+y) */
    ray_move(&st, 0, 0.125);
    assert_true(fabsf(cx() - 2.0f) < 1e-6f && fabsf(cy() - 2.625f) < 1e-6f);
    ray_camera(&st, 2.0, 2.5, 90, false, 0);
    ray_move(&st, 0.25, 0);
    assert_true(fabsf(cx() - 2.0f) < 1e-6f && fabsf(cy() - 2.75f) < 1e-6f);
    assert_int_equal(ray_move(&st, NAN, 0), RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_move(&st, 0, -INFINITY), RAY_ERR_NOT_FINITE);
}

static void box_touching_a_wall_is_blocked(void **unused)
{
    (void)unused;
    test_map(&st, 8, 6, ROOM);
    /* facing the x = 4 wall: the box edge may come up to, not onto, x = 4 */
    ray_camera(&st, 3.5, 1.5, 0, false, 0);
    ray_move(&st, 0.2, 0);
    assert_true(cx() == 3.7f);
    ray_move(&st, 0.05, 0); /* 3.75 + 0.25 = 4.0 touches the wall cell */
    assert_true(cx() == 3.7f);
    assert_true(cy() == 1.5f);
    /* the top wall is row 0: an edge at y = 1.0 lies in row 1, which is
     * open, and one just below 1.0 lies in the wall */
    ray_camera(&st, 2.5, 1.3, 270, false, 0);
    ray_move(&st, 0.05, 0);
    assert_true(fabsf(cy() - 1.25f) < 1e-6f);
    float y = cy();
    ray_move(&st, 0.01, 0);
    assert_true(cy() == y);
}

static void blocked_moves_slide_along_walls(void **unused)
{
    (void)unused;
    test_map(&st, 8, 6, ROOM);
    /* heading 45 degrees into the x = 4 wall: X is blocked, Y slides */
    ray_camera(&st, 3.7, 2.0, 45, false, 0);
    float y0 = cy();
    ray_move(&st, 0.2, 0);
    assert_true(cx() == 3.7f);
    assert_true(cy() > y0 + 0.1f);
    /* heading 45 into the bottom wall (y = 5): Y blocked, X slides */
    ray_camera(&st, 2.0, 4.7, 45, false, 0);
    ray_move(&st, 0.2, 0);
    assert_true(cy() == 4.7f);
    assert_true(cx() > 2.1f);
    /* into the corner: both blocked, the camera stays */
    ray_camera(&st, 3.7, 4.7, 45, false, 0);
    ray_move(&st, 0.2, 0);
    assert_true(cx() == 3.7f && cy() == 4.7f);
}

static void doors_block_until_fully_open(void **unused)
{
    (void)unused;
    test_map(&st, 8, 6, ROOM);
    ray_camera(&st, 3.5, 3.5, 0, false, 0);
    ray_move(&st, 1.5, 0); /* a closed door (no slot) is a wall */
    assert_true(cx() < 3.75f);
    assert_int_equal(ray_door_set(&st, 4, 3, 0.99), RAY_OK);
    ray_camera(&st, 3.5, 3.5, 0, false, 0);
    ray_move(&st, 1.5, 0);
    assert_true(cx() < 3.75f);
    assert_int_equal(ray_door_set(&st, 4, 3, 1.0), RAY_OK);
    ray_camera(&st, 3.5, 3.5, 0, false, 0);
    ray_move(&st, 1.5, 0);
    assert_true(fabsf(cx() - 5.0f) < 1e-5f);
}

static void fast_moves_never_pass_through_walls(void **unused)
{
    (void)unused;
    test_map(&st, 8, 6, ROOM);
    const double speeds[] = {0.3, 0.9, 1.0, 2.0, 3.0, 10.0, 1e6, 1e30, 1e300};
    for (size_t i = 0; i < sizeof speeds / sizeof speeds[0]; i++) {
        double s = speeds[i];
        ray_camera(&st, 2.5, 1.5, 0, false, 0);
        assert_int_equal(ray_move(&st, s, 0), RAY_OK);
        /* arrives, or stops at most one step short of the x = 4 wall, but
         * stays in the left room */
        if (2.5 + s + 0.25 < 4.0)
            assert_true(fabs(cx() - (2.5 + s)) < 1e-5);
        else
            assert_true(cx() + 0.25f < 4.0f && cx() >= 3.5f - 1e-5f);
        ray_camera(&st, 2.5, 2.5, 180, false, 0);
        ray_move(&st, s, 0);
        if (2.5 - s - 0.25 >= 1.0)
            assert_true(fabs(cx() - (2.5 - s)) < 1e-5);
        else
            assert_true(cx() - 0.25f >= 1.0f && cx() <= 1.5f + 1e-5f);
        /* diagonal: slides to the corner, still inside */
        ray_camera(&st, 2.5, 2.5, 30, false, 0);
        ray_move(&st, speeds[i], speeds[i]);
        assert_true(cx() + 0.25f < 4.0f && cy() + 0.25f < 5.0f);
        assert_true(cx() - 0.25f >= 1.0f && cy() - 0.25f >= 1.0f);
    }
    /* the largest opposite speeds: their combination must not overflow */
    ray_camera(&st, 2.5, 2.5, 45, false, 0);
    assert_int_equal(ray_move(&st, 1.7e308, -1.7e308), RAY_OK);
    assert_true(isfinite(cx()) && isfinite(cy()));
    assert_true(cx() - 0.25f >= 1.0f && cx() + 0.25f < 4.0f);
    assert_true(cy() - 0.25f >= 1.0f && cy() + 0.25f < 5.0f);
    /* backward and strafing too */
    ray_camera(&st, 2.5, 2.5, 180, false, 0);
    ray_move(&st, -1e9, 0);
    assert_true(cx() + 0.25f < 4.0f && cx() > 3.4f);
    ray_camera(&st, 2.5, 2.5, 0, false, 0);
    ray_move(&st, 0, 1e9);
    assert_true(cy() + 0.25f < 5.0f && cy() > 4.4f);
}

static void a_long_move_in_the_open_arrives(void **unused)
{
    (void)unused;
    test_map(&st, 8, 6, ROOM);
    ray_camera(&st, 5.5, 1.5, 90, false, 0);
    ray_move(&st, 3.0, 0);
    assert_true(fabsf(cy() - 4.5f) < 1e-5f);
    assert_true(fabsf(cx() - 5.5f) < 1e-5f);
}

static void outside_the_map_everything_blocks(void **unused)
{
    (void)unused;
    test_map(&st, 8, 6, ROOM);
    ray_camera(&st, 1e30, -1e30, 0, false, 0);
    assert_int_equal(ray_move(&st, 0.2, 0.1), RAY_OK);
    assert_true(cx() == 1e30f && cy() == -1e30f);
    ray_camera(&st, -0.1f, 2.5, 0, false, 0);
    ray_move(&st, 0.1, 0);
    assert_true(cx() == -0.1f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(camera_values_are_single_precision, setup, teardown),
        cmocka_unit_test_setup_teardown(fov_is_clamped_or_kept, setup, teardown),
        cmocka_unit_test_setup_teardown(camera_rejects_non_finite_and_saturates_huge, setup, teardown),
        cmocka_unit_test_setup_teardown(angles_normalise_to_0_360, setup, teardown),
        cmocka_unit_test_setup_teardown(turn_and_move_need_a_map, setup, teardown),
        cmocka_unit_test_setup_teardown(move_forward_backward_and_strafe, setup, teardown),
        cmocka_unit_test_setup_teardown(box_touching_a_wall_is_blocked, setup, teardown),
        cmocka_unit_test_setup_teardown(blocked_moves_slide_along_walls, setup, teardown),
        cmocka_unit_test_setup_teardown(doors_block_until_fully_open, setup, teardown),
        cmocka_unit_test_setup_teardown(fast_moves_never_pass_through_walls, setup, teardown),
        cmocka_unit_test_setup_teardown(a_long_move_in_the_open_arrives, setup, teardown),
        cmocka_unit_test_setup_teardown(outside_the_map_everything_blocks, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
