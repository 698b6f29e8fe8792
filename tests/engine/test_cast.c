/* RAY CAST: analytic distances, sides, cells, parallel rays, leaving the
 * map, doors, and a camera outside the map. */
#include "helpers.h"

#include <math.h>

static test_mem mem;
static ray_state st;

/* 7 x 5 room, walls of type 2 on the border except the east wall (x = 6)
 * of type 3; cells (3,0) and (3,4) left open so rays can leave the map. */
static const char *const ROOM[] = {
    "2220223",
    "2000003",
    "2000003",
    "2000003",
    "2220223",
};

static int setup(void **unused)
{
    (void)unused;
    ray_alloc a = test_alloc(&mem);
    ray_init(&st, &a);
    test_map(&st, 7, 5, ROOM);
    return 0;
}

static int teardown(void **unused)
{
    (void)unused;
    ray_shutdown(&st);
    assert_int_equal(mem.live, 0);
    return 0;
}

static ray_cast_result cast_from(double x, double y, double angle)
{
    ray_camera(&st, x, y, 0, false, 0);
    assert_int_equal(ray_cast(&st, angle), RAY_OK);
    ray_cast_result r;
    assert_int_equal(ray_cast_get(&st, &r), RAY_OK);
    return r;
}

static void expect(ray_cast_result r, double dist, int wall, int side, int x,
                   int y)
{
    if (fabs(r.dist - dist) >= 1e-5 * (dist > 1 ? dist : 1) || r.wall != wall ||
        r.side != side || r.cell_x != x || r.cell_y != y)
        print_message("cast: dist %.7f wall %d side %d cell %d,%d; want "
                      "%.7f %d %d %d,%d\n",
                      r.dist, r.wall, r.side, r.cell_x, r.cell_y, dist, wall,
                      side, x, y);
    assert_true(fabs(r.dist - dist) < 1e-5 * (dist > 1 ? dist : 1));
    assert_int_equal(r.wall, wall);
    assert_int_equal(r.side, side);
    assert_int_equal(r.cell_x, x);
    assert_int_equal(r.cell_y, y);
}

static void axis_angles_hit_the_facing_walls(void **unused)
{
    (void)unused;
    /* from (2.5, 2.5): east wall face x = 6, west face x = 1, north face
     * y = 1, south face y = 4 */
    expect(cast_from(2.5, 2.5, 0), 3.5, 3, 0, 6, 2);
    expect(cast_from(2.5, 2.5, 180), 1.5, 2, 0, 0, 2);
    expect(cast_from(2.5, 2.5, 270), 1.5, 2, 1, 2, 0);
    expect(cast_from(2.5, 2.5, 90), 1.5, 2, 1, 2, 4);
    expect(cast_from(2.5, 2.5, 360), 3.5, 3, 0, 6, 2);
    expect(cast_from(2.5, 2.5, -90), 1.5, 2, 1, 2, 0);
    /* rays along grid lines */
    expect(cast_from(2.0, 2.0, 0), 4.0, 3, 0, 6, 2);
    expect(cast_from(1.5, 3.0, 90), 1.0, 2, 1, 1, 4);
}

static void diagonal_distances_are_euclidean(void **unused)
{
    (void)unused;
    /* 45 degrees from (2.5, 2.2): reaches y = 4 at t = 1.8 * sqrt 2 (x =
     * 4.3, inside the room), before x = 6 at t = 3.5 * sqrt 2 */
    expect(cast_from(2.5, 2.2, 45), 1.8 * sqrt(2.0), 2, 1, 4, 4);
    /* direction (3, 1) / sqrt(10) from (1.5, 1.2) reaches x = 6 after 4.5
     * in x, so at t = 1.5 * sqrt(10) and y = 2.7 */
    double a = atan2(1.0, 3.0) * 180.0 / 3.14159265358979323846;
    expect(cast_from(1.5, 1.2, a), 1.5 * sqrt(10.0), 3, 0, 6, 2);
    /* symmetry: mirrored angles give the same distance */
    ray_cast_result r1 = cast_from(3.5, 2.5, 30), r2 = cast_from(3.5, 2.5, -30);
    assert_true(fabsf(r1.dist - r2.dist) < 1e-5f);
    assert_int_equal(r1.cell_x, r2.cell_x);
    assert_int_equal(r1.cell_y + r2.cell_y, 4);
}

static void leaving_the_map_hits_type_1_at_the_boundary(void **unused)
{
    (void)unused;
    /* north through the gap at (3, 0): leaves at y = 0 into cell y = -1 */
    expect(cast_from(3.5, 2.5, 270), 2.5, 1, 1, 3, -1);
    expect(cast_from(3.5, 2.5, 90), 2.5, 1, 1, 3, 5);
}

static void casts_need_a_map_and_a_finite_angle(void **unused)
{
    (void)unused;
    assert_int_equal(ray_cast(&st, NAN), RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_cast(&st, INFINITY), RAY_ERR_NOT_FINITE);
    assert_int_equal(ray_cast(&st, 1e30), RAY_OK);
    assert_int_equal(ray_cast(&st, -1e300), RAY_OK);
    ray_state other;
    test_mem other_mem;
    ray_alloc a = test_alloc(&other_mem);
    ray_init(&other, &a);
    assert_int_equal(ray_cast(&other, 0), RAY_ERR_NOT_INITIALISED);
    ray_camera(&other, 1, 1, 0, false, 0);
    assert_int_equal(ray_cast(&other, 0), RAY_ERR_NO_MAP);
    ray_shutdown(&other);
    assert_int_equal(other_mem.live, 0);
}

static void camera_outside_the_map_hits_at_zero(void **unused)
{
    (void)unused;
    expect(cast_from(-3.0, 2.5, 0), 0.0, 1, 0, -1, 2);
    expect(cast_from(1e30, 1e30, 45), 0.0, 1, 0, 7, 5);
    expect(cast_from(7.0, 4.99, 45), 0.0, 1, 0, 7, 4);
}

static void doors_pass_rays_through_their_open_part(void **unused)
{
    (void)unused;
    /* a door (type 16) across the corridor at x = 4, row 2 */
    ray_cell_set(&st, 4, 1, 2);
    ray_cell_set(&st, 4, 3, 2);
    ray_cell_set(&st, 4, 2, 16);
    /* no slot: solid */
    expect(cast_from(1.5, 2.3, 0), 2.5, 16, 0, 4, 2);
    /* offset 0: solid */
    assert_int_equal(ray_door_set(&st, 4, 2, 0.0), RAY_OK);
    expect(cast_from(1.5, 2.3, 0), 2.5, 16, 0, 4, 2);
    /* offset 0.5: the face's fraction 0.3 is open, 0.5 and 0.7 are not */
    assert_int_equal(ray_door_set(&st, 4, 2, 0.5), RAY_OK);
    expect(cast_from(1.5, 2.3, 0), 4.5, 3, 0, 6, 2);
    expect(cast_from(1.5, 2.5, 0), 2.5, 16, 0, 4, 2);
    expect(cast_from(1.5, 2.7, 0), 2.5, 16, 0, 4, 2);
    /* from the other side the fraction is measured the same way (world y) */
    expect(cast_from(5.5, 2.3, 180), 4.5, 2, 0, 0, 2);
    expect(cast_from(5.5, 2.7, 180), 0.5, 16, 0, 4, 2);
    /* fully open: passes everywhere */
    assert_int_equal(ray_door_set(&st, 4, 2, 7.0), RAY_OK); /* clamped to 1 */
    float off;
    ray_door_get(&st, 4, 2, &off);
    assert_true(off == 1.0f);
    expect(cast_from(1.5, 2.7, 0), 4.5, 3, 0, 6, 2);
    /* closed again and released: solid */
    ray_door_set(&st, 4, 2, -3.0);
    ray_door_get(&st, 4, 2, &off);
    assert_true(off == 0.0f);
    assert_int_equal(ray_door_close(&st, 4, 2), RAY_OK);
    ray_door_get(&st, 4, 2, &off);
    assert_true(off == -1.0f);
    expect(cast_from(1.5, 2.3, 0), 2.5, 16, 0, 4, 2);
}

static void door_slots_are_limited_and_checked(void **unused)
{
    (void)unused;
    /* nine door cells along row 2 of a bigger map */
    static const char *const MAP[] = {
        "1111111111111",
        "1000000000001",
        "1GGGGGGGGG001",
        "1000000000001",
        "1111111111111",
    };
    test_map(&st, 13, 5, MAP);
    for (int x = 1; x <= 8; x++)
        assert_int_equal(ray_door_set(&st, x, 2, 0.5), RAY_OK);
    test_snapshot snap;
    test_snap(&st, &snap);
    assert_int_equal(ray_door_set(&st, 9, 2, 0.5), RAY_ERR_TOO_MANY_DOORS);
    assert_int_equal(ray_door_set(&st, 10, 2, 0.5), RAY_ERR_NOT_A_DOOR);
    assert_int_equal(ray_door_set(&st, 0, 0, 0.5), RAY_ERR_NOT_A_DOOR);
    assert_int_equal(ray_door_set(&st, 1, 1, 0.5), RAY_ERR_NOT_A_DOOR);
    assert_int_equal(ray_door_close(&st, 10, 2), RAY_ERR_NOT_A_DOOR);
    assert_int_equal(ray_door_set(&st, 13, 2, 0.5), RAY_ERR_CELL_X);
    assert_int_equal(ray_door_set(&st, 1, 5, 0.5), RAY_ERR_CELL_Y);
    assert_int_equal(ray_door_set(&st, 1, 2, NAN), RAY_ERR_NOT_FINITE);
    float off;
    assert_int_equal(ray_door_get(&st, -1, 2, &off), RAY_ERR_CELL_X);
    test_assert_unchanged(&st, &snap);
    /* updating an existing slot needs no new one */
    assert_int_equal(ray_door_set(&st, 3, 2, 0.25), RAY_OK);
    /* releasing one makes room; a type whose flag was removed is no door */
    assert_int_equal(ray_door_close(&st, 2, 2), RAY_OK);
    assert_int_equal(ray_door_set(&st, 9, 2, 0.5), RAY_OK);
    assert_int_equal(ray_door_clear(&st), RAY_OK);
    for (int x = 1; x <= 9; x++) {
        ray_door_get(&st, x, 2, &off);
        assert_true(off == -1.0f);
    }
    ray_define(&st, 16, 14, 12, 15, 0);
    assert_int_equal(ray_door_set(&st, 1, 2, 0.5), RAY_ERR_NOT_A_DOOR);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(axis_angles_hit_the_facing_walls, setup, teardown),
        cmocka_unit_test_setup_teardown(diagonal_distances_are_euclidean, setup, teardown),
        cmocka_unit_test_setup_teardown(leaving_the_map_hits_type_1_at_the_boundary, setup, teardown),
        cmocka_unit_test_setup_teardown(casts_need_a_map_and_a_finite_angle, setup, teardown),
        cmocka_unit_test_setup_teardown(camera_outside_the_map_hits_at_zero, setup, teardown),
        cmocka_unit_test_setup_teardown(doors_pass_rays_through_their_open_part, setup, teardown),
        cmocka_unit_test_setup_teardown(door_slots_are_limited_and_checked, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
