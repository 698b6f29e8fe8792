/* Every RAY() function through fun_ray(): its result type (iret/T_INT or
 * fret/T_NBR), its value against the engine queried directly, and the
 * keyword matching. */
#include "fixture.h"

#include <math.h>
#include <string.h>

static const char *const maze_rows[] = {
    "1111111111",
    "1000000001",
    "10220G0301",
    "1000000001",
    "1111111111",
};

static int row_of(void *ctx, int row, const char **chars)
{
    (void)ctx;
    *chars = maze_rows[row];
    return (int)strlen(maze_rows[row]);
}

static void direct_scene(ray_state *st, uint8_t *pixels)
{
    direct_open(st);
    ray_map_error err;
    assert_int_equal(ray_map_rows(st, 10, 5, 5, row_of, NULL, &err), RAY_OK);
    assert_int_equal(ray_camera(st, 1.5, 1.5, 30, true, 75), RAY_OK);
    assert_int_equal(ray_door_set(st, 5, 2, 0.5), RAY_OK);
    assert_int_equal(ray_reserve_columns(st, 80), RAY_OK);
    ray_fb fb = {pixels, 80, 60, 40};
    assert_int_equal(ray_render(st, &fb, NULL), RAY_OK);
}

static void adapter_scene(void)
{
    standin_str_array("maze$", maze_rows, 5, 10);
    CMD_OK("MAP 10, 5, maze$()");
    CMD_OK("CAMERA 1.5, 1.5, 30, 75");
    CMD_OK("DOOR 5, 2, 0.5");
    standin_display(80, 60);
    CMD_OK("RENDER");
}

static void dist_and_wall_return_every_column_of_the_last_render(void **state)
{
    (void)state;
    adapter_scene();
    ray_state st;
    static uint8_t pixels[40 * 60];
    direct_scene(&st, pixels);
    for (int col = 0; col < 80; col++) {
        float dist;
        int wall;
        assert_int_equal(ray_column_get(&st, col, &dist, &wall), RAY_OK);
        double d = FUN_FLOAT("DIST %d", col);
        assert_true(d == (double)dist);
        assert_int_equal(FUN_INT("WALL %d", col), wall);
    }
    direct_close(&st);
}

static void map_size_and_cells_are_integers(void **state)
{
    (void)state;
    adapter_scene();
    assert_int_equal(FUN_INT("MAPW"), 10);
    assert_int_equal(FUN_INT("MAPH"), 5);
    assert_int_equal(FUN_INT("CELL 2, 2"), 2);
    assert_int_equal(FUN_INT("CELL 5, 2"), 16);
    assert_int_equal(FUN_INT("CELL 7, 2"), 3);
    assert_int_equal(FUN_INT("CELL 9, 4"), 1);
}

static void camera_values_are_floats_held_in_single_precision(void **state)
{
    (void)state;
    CMD_OK("CAMERA 1.1, 2.2, 33.3");
    assert_true(FUN_FLOAT("CAMX") == (double)1.1f);
    assert_true(FUN_FLOAT("CAMY") == (double)2.2f);
    assert_true(FUN_FLOAT("CAMA") == (double)33.3f);
}

static void door_is_the_offset_or_minus_one(void **state)
{
    (void)state;
    adapter_scene();
    assert_true(FUN_FLOAT("DOOR 5, 2") == 0.5);
    assert_true(FUN_FLOAT("DOOR 2, 2") == -1.0);
}

static void cast_results_match_the_engine(void **state)
{
    (void)state;
    adapter_scene();
    ray_state st;
    static uint8_t pixels[40 * 60];
    direct_scene(&st, pixels);
    assert_true(FUN_FLOAT("CASTDIST") == 0.0);
    for (int angle = 0; angle < 360; angle += 15) {
        CMD_OK("CAST %d", angle);
        assert_int_equal(ray_cast(&st, angle), RAY_OK);
        ray_cast_result r;
        assert_int_equal(ray_cast_get(&st, &r), RAY_OK);
        assert_true(FUN_FLOAT("CASTDIST") == (double)r.dist);
        assert_int_equal(FUN_INT("CASTWALL"), r.wall);
        assert_int_equal(FUN_INT("CASTSIDE"), r.side);
        assert_int_equal(FUN_INT("CASTX"), r.cell_x);
        assert_int_equal(FUN_INT("CASTY"), r.cell_y);
    }
    direct_close(&st);
}

static void sprite_functions_count_and_locate(void **state)
{
    (void)state;
    const uint8_t px[2] = {3, 3};
    fixture_sprite(64, 2, 1, px);
    CMD_OK("SPRITE 7, 64, 3.25, 2.75");
    assert_int_equal(FUN_INT("SPRITES"), 1);
    assert_true(FUN_FLOAT("SPRITEX 7") == 3.25);
    assert_true(FUN_FLOAT("SPRITEY 7") == 2.75);
    assert_true(FUN_FLOAT("SPRITEX 8") == 0.0);
}

static void define_returns_each_field_of_a_wall_definition(void **state)
{
    (void)state;
    CMD_OK("DEFINE 20, 9, 11, 13, 0");
    assert_int_equal(FUN_INT("DEFINE 20, 0"), 9);
    assert_int_equal(FUN_INT("DEFINE 20, 1"), 11);
    assert_int_equal(FUN_INT("DEFINE 20, 2"), 13);
    assert_int_equal(FUN_INT("DEFINE \"K\", 3"), 0);
    assert_int_equal(FUN_INT("DEFINE 21, 0"), 14);
    assert_int_equal(FUN_INT("DEFINE 21, 1"), 12);
    assert_int_equal(FUN_INT("DEFINE 21, 2"), 20);
    assert_int_equal(FUN_INT("DEFINE 21, 3"), 1);
}

static void keywords_need_a_whole_word_and_ignore_case(void **state)
{
    (void)state;
    adapter_scene();
    assert_int_equal(FUN_INT("mapw"), 10);
    assert_int_equal(FUN_INT("  Cell 2,2"), 2);
    FUN_FAILS("Invalid syntax", "MAPWIDTH");
    FUN_FAILS("Invalid syntax", "SPRITE 1");
    FUN_FAILS("Invalid syntax", "CAS");
    FUN_FAILS("Invalid syntax", "");
    FUN_FAILS("Invalid syntax", "FOV");
}

#define T(name) cmocka_unit_test_setup_teardown(name, fixture_setup, fixture_teardown)

int main(void)
{
    const struct CMUnitTest tests[] = {
        T(dist_and_wall_return_every_column_of_the_last_render),
        T(map_size_and_cells_are_integers),
        T(camera_values_are_floats_held_in_single_precision),
        T(door_is_the_offset_or_minus_one),
        T(cast_results_match_the_engine),
        T(sprite_functions_count_and_locate),
        T(define_returns_each_field_of_a_wall_definition),
        T(keywords_need_a_whole_word_and_ignore_case),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
