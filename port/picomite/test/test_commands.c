/* Every RAY command through cmd_ray(): both map forms, one-character wall
 * types, optional arguments, RAY COLOR, RAY CLOSE (and ray_close twice),
 * each checked through RAY() functions. Frames are compared in test_frame. */
#include "fixture.h"

#include <math.h>
#include <string.h>

#define NEAR(a, b) assert_true(fabs((double)(a) - (double)(b)) < 1e-4)

/* 5 x 4 room: walls of type 1 around, types 2, 16 inside. */
static void room(void)
{
    const int64_t cells[] = {
        1, 1, 1, 1, 1,
        1, 0, 0, 0, 1,
        1, 0, 2, 16, 1,
        1, 1, 1, 1, 1,
    };
    standin_int_array("room%", cells, 20);
    CMD_OK("MAP 5, 4, room%%()");
}

static void map_integer_form_stores_cells_row_by_row(void **state)
{
    (void)state;
    room();
    assert_int_equal(FUN_INT("MAPW"), 5);
    assert_int_equal(FUN_INT("MAPH"), 4);
    assert_int_equal(FUN_INT("CELL 2, 2"), 2);
    assert_int_equal(FUN_INT("CELL 3, 2"), 16);
    assert_int_equal(FUN_INT("CELL 1, 1"), 0);
    assert_int_equal(FUN_INT("CELL 4, 3"), 1);
}

static void map_accepts_more_elements_than_it_needs(void **state)
{
    (void)state;
    const int64_t cells[] = {3, 0, 0, 4, 9, 9};
    standin_int_array("m%", cells, 6);
    CMD_OK("MAP 2, 2, m%%()");
    assert_int_equal(FUN_INT("CELL 0, 0"), 3);
    assert_int_equal(FUN_INT("CELL 1, 1"), 4);
}

static void map_string_form_reads_digits_and_letters_in_either_case(void **state)
{
    (void)state;
    const char *rows[] = {"19AV", "0av99", "00Kk"};
    standin_str_array("rows$", rows, 3, 8);
    CMD_OK("MAP 4, 3, rows$()");
    assert_int_equal(FUN_INT("MAPW"), 4);
    assert_int_equal(FUN_INT("MAPH"), 3);
    assert_int_equal(FUN_INT("CELL 0, 0"), 1);
    assert_int_equal(FUN_INT("CELL 1, 0"), 9);
    assert_int_equal(FUN_INT("CELL 2, 0"), 10);
    assert_int_equal(FUN_INT("CELL 3, 0"), 31);
    assert_int_equal(FUN_INT("CELL 1, 1"), 10);
    assert_int_equal(FUN_INT("CELL 2, 1"), 31);
    assert_int_equal(FUN_INT("CELL 2, 2"), 20);
    assert_int_equal(FUN_INT("CELL 3, 2"), 20);
}

/* The firmware's parseintegerarray reports a stride in bytes
 * (core/MATHS.c): 8 for a plain INTEGER array. An adapter that took it for
 * elements read cells 0, 8, 16, ... of this array (and beyond its end). */
static void map_reads_a_plain_integer_array_with_stride_8(void **state)
{
    (void)state;
    const int64_t cells[] = {1, 2, 31, 0, 7, 0, 5, 6, 9, 10, 11, 12};
    standin_int_array("p%", cells, 12);
    CMD_OK("MAP 4, 3, p%%()");
    for (int i = 0; i < 12; i++)
        assert_int_equal(FUN_INT("CELL %d, %d", i % 4, i / 4), cells[i]);
}

/* An INTEGER member of a structure array: the stride is the structure's
 * size (here 20 bytes: a LENGTH 3 string, then the cell at byte 4 and a
 * FLOAT at byte 12), and the member is not 8-byte aligned. Element i's
 * member is at byte 4 + 20 * i. */
static void map_reads_an_integer_member_of_a_structure_array(void **state)
{
    (void)state;
    enum { SIZE = 20, OFFSET = 4, COUNT = 6 };
    const int64_t cells[COUNT] = {1, 2, 31, 0, 7, 16};
    unsigned char *data = standin_struct_array("t", COUNT, SIZE);
    standin_struct_member("t", "name", T_STR, 0);
    standin_struct_member("t", "cell", T_INT, OFFSET);
    standin_struct_member("t", "f", T_NBR, 12);
    for (int i = 0; i < COUNT; i++) {
        memcpy(data + i * SIZE + OFFSET, &cells[i], sizeof cells[i]);
        memset(data + i * SIZE + 12, 0x7f, 8); /* a FLOAT, not a cell */
        data[i * SIZE] = 3;
    }
    CMD_OK("MAP 3, 2, t().cell");
    for (int i = 0; i < COUNT; i++)
        assert_int_equal(FUN_INT("CELL %d, %d", i % 3, i / 3), cells[i]);
    /* the member array has COUNT elements, whatever its stride */
    CMD_FAILS("Map array too small: need 8 elements", "MAP 4, 2, t().cell");
    /* other members are no integer map */
    CMD_FAILS("Argument 3 must be an integer or string array", "MAP 3, 2, t().f");
    CMD_FAILS("Struct member arrays not supported for this command",
              "MAP 3, 2, t().name");
    CMD_FAILS("Argument 3 must be an integer or string array", "MAP 3, 2, t()");
    /* the firmware would count 6 elements from element 2 */
    CMD_FAILS("Invalid syntax", "MAP 2, 2, t(2).cell");
    /* element 0's member starts the array: the same as t().cell */
    CMD_OK("MAP 3, 2, t(0).cell");
    /* a bad value is found at its element, not at a byte offset */
    int64_t bad = 32;
    memcpy(data + 4 * SIZE + OFFSET, &bad, sizeof bad);
    CMD_FAILS("Map value 32 at element 4 is invalid (valid is 0 to 31)",
              "MAP 3, 2, t().cell");
}

/* A structure of exactly 8 bytes (one INTEGER) has stride 8 like a plain
 * array and takes the direct path. */
static void map_reads_a_one_member_structure_array(void **state)
{
    (void)state;
    const int64_t cells[] = {4, 0, 0, 5};
    unsigned char *data = standin_struct_array("u", 4, 8);
    standin_struct_member("u", "v", T_INT, 0);
    memcpy(data, cells, sizeof cells);
    CMD_OK("MAP 2, 2, u().v");
    assert_int_equal(FUN_INT("CELL 0, 0"), 4);
    assert_int_equal(FUN_INT("CELL 1, 1"), 5);
}

static void map_resets_wall_definitions_and_releases_doors(void **state)
{
    (void)state;
    room();
    CMD_OK("DEFINE 1, 8, 10, 3, 1");
    CMD_OK("DOOR 3, 2, 0.5");
    NEAR(FUN_FLOAT("DOOR 3, 2"), 0.5);
    CMD_OK("MAP 5, 4, room%%()");
    assert_int_equal(FUN_INT("DEFINE 1, 0"), 6);
    assert_int_equal(FUN_INT("DEFINE 1, 3"), 0);
    NEAR(FUN_FLOAT("DOOR 3, 2"), -1.0);
}

static void camera_places_the_viewer_and_normalises_the_angle(void **state)
{
    (void)state;
    CMD_OK("CAMERA 2.5, 1.25, -90");
    NEAR(FUN_FLOAT("CAMX"), 2.5);
    NEAR(FUN_FLOAT("CAMY"), 1.25);
    NEAR(FUN_FLOAT("CAMA"), 270.0);
    CMD_OK("CAMERA 1, 2, 720.5, 66");
    NEAR(FUN_FLOAT("CAMA"), 0.5);
    CMD_OK("camera (3), -(-4), 10");
    NEAR(FUN_FLOAT("CAMX"), 3.0);
    NEAR(FUN_FLOAT("CAMY"), 4.0);
}

static void colour_takes_two_or_six_arguments_and_color_is_the_same(void **state)
{
    (void)state;
    CMD_OK("COLOUR 12, 3");
    CMD_OK("COLOUR 12, 3, 8, 1, 1, 31");
    CMD_OK("COLOR 15, 0");
    CMD_OK("color 0, 15, 15, 0, 31, 0");
    /* COLOUR opens a fresh state: the camera queries work */
    NEAR(FUN_FLOAT("CAMA"), 0.0);
}

static void define_takes_a_number_or_one_character_and_an_optional_door(void **state)
{
    (void)state;
    CMD_OK("DEFINE 5, 8, 10, 3");
    assert_int_equal(FUN_INT("DEFINE 5, 0"), 8);
    assert_int_equal(FUN_INT("DEFINE 5, 1"), 10);
    assert_int_equal(FUN_INT("DEFINE 5, 2"), 3);
    assert_int_equal(FUN_INT("DEFINE 5, 3"), 0);
    CMD_OK("DEFINE \"A\", 1, 2, 31, 1");
    assert_int_equal(FUN_INT("DEFINE 10, 0"), 1);
    assert_int_equal(FUN_INT("DEFINE \"a\", 2"), 31);
    assert_int_equal(FUN_INT("DEFINE \"A\", 3"), 1);
    CMD_OK("DEFINE \"v\", 0, 0, 0, 0");
    assert_int_equal(FUN_INT("DEFINE 31, 3"), 0);
    standin_str_var("t$", "7");
    CMD_OK("DEFINE t$, 4, 5, 6, 1");
    assert_int_equal(FUN_INT("DEFINE 7, 3"), 1);
    CMD_OK("DEFINE 16, 1, 2, 3");
    assert_int_equal(FUN_INT("DEFINE 16, 3"), 0);
    CMD_OK("DEFINE 2.6, 9, 9, 9");
    assert_int_equal(FUN_INT("DEFINE 3, 0"), 9);
}

static void cell_takes_a_number_or_one_character(void **state)
{
    (void)state;
    room();
    CMD_OK("CELL 1, 1, 31");
    assert_int_equal(FUN_INT("CELL 1, 1"), 31);
    CMD_OK("CELL 1, 1, \"0\"");
    assert_int_equal(FUN_INT("CELL 1, 1"), 0);
    CMD_OK("CELL 2, 1, \"k\"");
    assert_int_equal(FUN_INT("CELL 2, 1"), 20);
    CMD_OK("CELL 2, 1, 0");
    assert_int_equal(FUN_INT("CELL 2, 1"), 0);
}

static void move_goes_forward_and_strafes_right(void **state)
{
    (void)state;
    room();
    CMD_OK("CAMERA 1.5, 1.5, 0");
    CMD_OK("MOVE 0.2");
    NEAR(FUN_FLOAT("CAMX"), 1.7);
    NEAR(FUN_FLOAT("CAMY"), 1.5);
    CMD_OK("MOVE 0, 0.2");
    NEAR(FUN_FLOAT("CAMX"), 1.7);
    NEAR(FUN_FLOAT("CAMY"), 1.7);
    CMD_OK("MOVE -0.2, -0.2");
    NEAR(FUN_FLOAT("CAMX"), 1.5);
    NEAR(FUN_FLOAT("CAMY"), 1.5);
}

static void move_of_any_size_stops_at_the_wall(void **state)
{
    (void)state;
    room();
    CMD_OK("CAMERA 1.5, 1.5, 0");
    CMD_OK("MOVE 1000");
    double x = FUN_FLOAT("CAMX");
    /* the 0.25 box stops against the wall at x = 4 */
    assert_true(x <= 3.75 + 1e-6 && x > 3.0);
    NEAR(FUN_FLOAT("CAMY"), 1.5);
}

static void turn_of_any_size_keeps_the_heading_in_range(void **state)
{
    (void)state;
    room();
    CMD_OK("CAMERA 1.5, 1.5, 10");
    CMD_OK("TURN 725");
    NEAR(FUN_FLOAT("CAMA"), 15.0);
    CMD_OK("TURN -30");
    NEAR(FUN_FLOAT("CAMA"), 345.0);
    CMD_OK("TURN 1e30");
    double a = FUN_FLOAT("CAMA");
    assert_true(a >= 0.0 && a < 360.0);
}

static void cast_reports_distance_wall_side_and_cell(void **state)
{
    (void)state;
    room();
    CMD_OK("CAMERA 1.5, 1.5, 0");
    NEAR(FUN_FLOAT("CASTDIST"), 0.0);
    CMD_OK("CAST 0");
    NEAR(FUN_FLOAT("CASTDIST"), 2.5);
    assert_int_equal(FUN_INT("CASTWALL"), 1);
    assert_int_equal(FUN_INT("CASTSIDE"), 0);
    assert_int_equal(FUN_INT("CASTX"), 4);
    assert_int_equal(FUN_INT("CASTY"), 1);
    CMD_OK("CAMERA 2.5, 1.5, 0");
    CMD_OK("CAST 90");
    NEAR(FUN_FLOAT("CASTDIST"), 0.5);
    assert_int_equal(FUN_INT("CASTWALL"), 2);
    assert_int_equal(FUN_INT("CASTSIDE"), 1);
    assert_int_equal(FUN_INT("CASTX"), 2);
    assert_int_equal(FUN_INT("CASTY"), 2);
}

static void sprite_places_removes_and_clears(void **state)
{
    (void)state;
    const uint8_t px[4] = {1, 2, 3, 4};
    fixture_sprite(9, 2, 2, px);
    CMD_OK("SPRITE 3, 9, 2.5, 1.25");
    assert_int_equal(FUN_INT("SPRITES"), 1);
    NEAR(FUN_FLOAT("SPRITEX 3"), 2.5);
    NEAR(FUN_FLOAT("SPRITEY 3"), 1.25);
    CMD_OK("SPRITE 31, 9, 1, 1");
    assert_int_equal(FUN_INT("SPRITES"), 2);
    CMD_OK("SPRITE REMOVE 3");
    assert_int_equal(FUN_INT("SPRITES"), 1);
    CMD_OK("SPRITE 0, 9, 1, 1");
    CMD_OK("sprite clear");
    assert_int_equal(FUN_INT("SPRITES"), 0);
}

static void door_opens_clamps_closes_and_clears(void **state)
{
    (void)state;
    room();
    NEAR(FUN_FLOAT("DOOR 3, 2"), -1.0);
    CMD_OK("DOOR 3, 2, 0.25");
    NEAR(FUN_FLOAT("DOOR 3, 2"), 0.25);
    CMD_OK("DOOR 3, 2, 7");
    NEAR(FUN_FLOAT("DOOR 3, 2"), 1.0);
    CMD_OK("DOOR 3, 2, -3");
    NEAR(FUN_FLOAT("DOOR 3, 2"), 0.0);
    CMD_OK("DOOR CLOSE 3, 2");
    NEAR(FUN_FLOAT("DOOR 3, 2"), -1.0);
    CMD_OK("DOOR CLOSE 3, 2");
    CMD_OK("DOOR 3, 2, 1");
    CMD_OK("DOOR CLEAR");
    NEAR(FUN_FLOAT("DOOR 3, 2"), -1.0);
}

static void a_fully_open_door_lets_the_camera_through(void **state)
{
    (void)state;
    const char *rows[] = {"11111", "10G01", "11111"};
    standin_str_array("d$", rows, 3, 5);
    CMD_OK("MAP 5, 3, d$()");
    CMD_OK("CAMERA 1.5, 1.5, 0");
    CMD_OK("MOVE 2");
    assert_true(FUN_FLOAT("CAMX") < 2.0);
    CMD_OK("DOOR 2, 1, 1");
    CMD_OK("MOVE 2");
    assert_true(FUN_FLOAT("CAMX") > 3.0);
}

static void render_and_minimap_draw_into_the_write_buffer(void **state)
{
    (void)state;
    room();
    CMD_OK("CAMERA 1.5, 1.5, 20");
    standin_display(64, 48);
    CMD_OK("RENDER");
    int changed = 0;
    for (int i = 0; i < 64 * 48 / 2; i++)
        changed += WriteBuf[i] != 0;
    assert_true(changed > 64 * 48 / 4);
    assert_true(FUN_FLOAT("DIST 0") > 0.0);
    assert_int_equal(FUN_INT("WALL 63") >= 1, 1);
    CMD_OK("MINIMAP 1, 1, 20");
    /* the minimap border is MYRTLE (2) at the corner (0, 0): low nibble */
    assert_int_equal(WriteBuf[0] & 15, 2);
}

static void render_follows_a_change_of_resolution(void **state)
{
    (void)state;
    room();
    CMD_OK("CAMERA 1.5, 1.5, 20");
    standin_display(32, 24);
    CMD_OK("RENDER");
    FUN_FAILS("32 is invalid (valid is 0 to 31)", "DIST 32");
    standin_display(640, 40);
    CMD_OK("RENDER");
    assert_true(FUN_FLOAT("DIST 639") > 0.0);
}

static void close_frees_every_block_and_is_safe_twice(void **state)
{
    (void)state;
    room();
    standin_display(32, 24);
    CMD_OK("RENDER");
    assert_int_equal(standin_heap_blocks(), 3); /* state, map, columns */
    CMD_OK("CLOSE");
    assert_int_equal(standin_heap_blocks(), 0);
    CMD_OK("CLOSE");
    ray_close();
    ray_close();
    assert_int_equal(standin_heap_blocks(), 0);
    FUN_FAILS("Raycaster not initialised", "MAPW");
}

static void opening_commands_start_again_with_the_defaults(void **state)
{
    (void)state;
    room();
    CMD_OK("DEFINE 16, 1, 1, 1, 0");
    CMD_OK("CAMERA 2, 2, 45, 90");
    ray_close();
    CMD_OK("CAMERA 1, 1, 0");
    FUN_FAILS("No map defined", "MAPW");
    assert_int_equal(FUN_INT("DEFINE 16, 0"), 14);
    assert_int_equal(FUN_INT("DEFINE 16, 3"), 1);
    assert_int_equal(FUN_INT("DEFINE 1, 2"), 0);
    ray_close();
    const uint8_t px[1] = {5};
    fixture_sprite(1, 1, 1, px);
    CMD_OK("SPRITE 0, 1, 1, 1");
    assert_int_equal(FUN_INT("SPRITES"), 1);
    ray_close();
    CMD_OK("DEFINE 2, 3, 4, 5");
    assert_int_equal(FUN_INT("DEFINE 2, 0"), 3);
    ray_close();
    CMD_OK("COLOUR 1, 2");
    NEAR(FUN_FLOAT("CAMX"), 0.0);
}

/* An empty last argument after a trailing comma is an omitted optional
 * one (docs/ray-commands.md; the desktop's bas_arg_present): the firmware's
 * splitter leaves no slot for it, the adapter counts it anyway. */
static void a_trailing_comma_omits_an_optional_argument(void **state)
{
    (void)state;
    room();
    CMD_OK("CAMERA 1.5, 1.5, 0, 90");
    CMD_OK("CAMERA 2.5, 1.5, 0,");
    NEAR(FUN_FLOAT("CAMX"), 2.5);
    CMD_OK("MOVE 0.5,");
    NEAR(FUN_FLOAT("CAMX"), 3.0);
    CMD_OK("DEFINE 3, 4, 5, 6,");
    assert_int_equal(FUN_INT("DEFINE 3, 3"), 0);
    assert_int_equal(FUN_INT("DEFINE 3, 0"), 4);
}

static void sub_commands_are_matched_without_regard_to_case(void **state)
{
    (void)state;
    const int64_t cells[] = {0, 0}; /* DIM one%(1): base 0 needs 2 elements */
    standin_int_array("one%", cells, 2);
    CMD_OK("  map 1,1,ONE%%()");
    CMD_OK("Camera 0.5,0.5,0");
    CMD_OK("tUrN 1");
    CMD_OK("Door Clear");
    CMD_OK("Sprite Clear");
    CMD_OK("close");
}

#define T(name) cmocka_unit_test_setup_teardown(name, fixture_setup, fixture_teardown)

int main(void)
{
    const struct CMUnitTest tests[] = {
        T(map_integer_form_stores_cells_row_by_row),
        T(map_accepts_more_elements_than_it_needs),
        T(map_string_form_reads_digits_and_letters_in_either_case),
        T(map_reads_a_plain_integer_array_with_stride_8),
        T(map_reads_an_integer_member_of_a_structure_array),
        T(map_reads_a_one_member_structure_array),
        T(a_trailing_comma_omits_an_optional_argument),
        T(map_resets_wall_definitions_and_releases_doors),
        T(camera_places_the_viewer_and_normalises_the_angle),
        T(colour_takes_two_or_six_arguments_and_color_is_the_same),
        T(define_takes_a_number_or_one_character_and_an_optional_door),
        T(cell_takes_a_number_or_one_character),
        T(move_goes_forward_and_strafes_right),
        T(move_of_any_size_stops_at_the_wall),
        T(turn_of_any_size_keeps_the_heading_in_range),
        T(cast_reports_distance_wall_side_and_cell),
        T(sprite_places_removes_and_clears),
        T(door_opens_clamps_closes_and_clears),
        T(a_fully_open_door_lets_the_camera_through),
        T(render_and_minimap_draw_into_the_write_buffer),
        T(render_follows_a_change_of_resolution),
        T(close_frees_every_block_and_is_safe_twice),
        T(opening_commands_start_again_with_the_defaults),
        T(sub_commands_are_matched_without_regard_to_case),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
