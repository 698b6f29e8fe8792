/* Unit tests of the scene parser (bench/scene.c): values, image packing,
 * order independence and the line each kind of error names. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "scene.h"

static const char small[] =
    "# a small scene\n"
    "screen 32 24\n"
    "map 4 3\n"
    "1111\n"
    "1G0v\n"
    "1111\n"
    "sprite 2 7 1.5 1.25\n"
    "door 1 1 0.5\n"
    "pose 2.5 1.5 -90 66\n"
    "colour 12 3 8 1 1 3\n"
    "image 7 3 3\n"
    "123\n"
    "456\n"
    "789\n";

static int parse(const char *text, scene *sc, char *err)
{
    return scene_parse(text, strlen(text), sc, err, SCENE_ERR_LEN);
}

static void small_scene_parses_in_any_order(void **state)
{
    (void)state;
    scene sc;
    char err[SCENE_ERR_LEN];
    assert_int_equal(parse(small, &sc, err), 0);
    assert_int_equal(sc.screen_w, 32);
    assert_int_equal(sc.screen_h, 24);
    assert_int_equal(sc.map_w, 4);
    assert_int_equal(sc.map_h, 3);
    assert_memory_equal(sc.map, "11111G0v1111", 12);
    assert_int_equal(sc.colour_count, 6);
    assert_int_equal(sc.colour[0], 12);
    assert_int_equal(sc.colour[5], 3);
    assert_int_equal(sc.door_count, 1);
    assert_int_equal(sc.doors[0].x, 1);
    assert_true(sc.doors[0].offset == 0.5);
    assert_int_equal(sc.sprite_count, 1);
    assert_int_equal(sc.sprites[0].id, 2);
    assert_int_equal(sc.sprites[0].buffer, 7);
    assert_true(sc.sprites[0].y == 1.25);
    assert_int_equal(sc.pose_count, 1);
    assert_true(sc.poses[0].angle_deg == -90.0);
    assert_true(sc.poses[0].fov_deg == 66.0);
    scene_free(&sc);
    scene_free(&sc);
}

static void odd_width_image_continues_mid_byte(void **state)
{
    (void)state;
    scene sc;
    char err[SCENE_ERR_LEN];
    assert_int_equal(parse(small, &sc, err), 0);
    const scene_image *img = &sc.images[7];
    assert_int_equal(img->w, 3);
    assert_int_equal(img->h, 3);
    /* pixel i is nibble i, even i low: 1 2 | 3 4 | 5 6 | 7 8 | 9 - */
    static const uint8_t want[5] = {0x21, 0x43, 0x65, 0x87, 0x09};
    assert_memory_equal(img->pixels, want, sizeof want);
    assert_int_equal(sc.images[1].w, 0);
    scene_free(&sc);
}

static void crlf_and_trailing_blanks_are_accepted(void **state)
{
    (void)state;
    const char *text = "screen 8 8 \r\nmap 2 1\r\n12\t\r\npose 0.5 0.5 0 60\r\n";
    scene sc;
    char err[SCENE_ERR_LEN];
    assert_int_equal(parse(text, &sc, err), 0);
    assert_memory_equal(sc.map, "12", 2);
    assert_int_equal(sc.colour_count, 0);
    scene_free(&sc);
}

/* Replaces the first occurrence of `from` in `small` by `to` and expects
 * the parse to fail on `line` with `text` in the message. */
static void expect_error(const char *from, const char *to, int line,
                         const char *text)
{
    char buf[1024];
    const char *at = strstr(small, from);
    assert_non_null(at);
    size_t head = (size_t)(at - small);
    snprintf(buf, sizeof buf, "%.*s%s%s", (int)head, small, to,
             at + strlen(from));
    scene sc;
    char err[SCENE_ERR_LEN];
    int got = parse(buf, &sc, err);
    char want[32];
    snprintf(want, sizeof want, "line %d: ", line);
    if (got != line || strncmp(err, want, strlen(want)) != 0 ||
        !strstr(err, text))
        fail_msg("want line %d with '%s', got %d: %s", line, text, got, err);
    assert_null(sc.map);
    assert_null(sc.poses);
}

static void each_error_names_its_line(void **state)
{
    (void)state;
    expect_error("screen 32 24", "screen 0 24", 2, "screen width 0 is outside");
    expect_error("screen 32 24", "screen 32 24 1", 2, "expected screen W H");
    expect_error("screen 32 24", "screen 32 4097", 2, "outside 1..4096");
    expect_error("map 4 3", "map 257 3", 3, "map width 257");
    expect_error("1G0v", "1G0", 5, "has 3 characters, need 4");
    expect_error("1G0v", "1G0w", 5, "'w' at column 4");
    expect_error("1111\nsprite", "sprite", 6, "row 2 of the map has 19");
    expect_error("sprite 2 7", "sprite 32 7", 7, "sprite id 32");
    expect_error("sprite 2 7", "sprite 2 9", 7, "image 9, which is not defined");
    expect_error("1.25", "1.25x", 7, "'1.25x' is not a number");
    expect_error("1.25", "nan", 7, "not a finite number");
    expect_error("door 1 1 0.5", "door 2 1 0.5", 8, "wall type 0 there");
    expect_error("door 1 1 0.5", "door 4 1 0.5", 8, "outside the 4x3 map");
    expect_error("door 1 1 0.5", "door 1 1 1.5", 8, "door offset 1.5");
    expect_error("pose 2.5 1.5 -90 66", "pose 2.5 1.5 -90 5", 9,
                 "field of view 5");
    expect_error("pose 2.5 1.5 -90 66", "pose 2.5 1.5 -90", 9,
                 "expected pose X Y ANGLE FOV");
    expect_error("pose 2.5 1.5 -90 66", "pose 2.5 1.5 -90 66\npose 1 1 1", 10,
                 "expected pose");
    expect_error("colour 12 3 8 1 1 3", "colour 12 3 8", 10, "expected colour");
    expect_error("colour 12 3 8 1 1 3", "colour 12 16", 10,
                 "ceiling colour 16");
    expect_error("colour 12 3 8 1 1 3", "colour 12 3 8 1 1 32", 10,
                 "ceiling pattern 32");
    expect_error("colour 12 3 8 1 1 3", "colour 1 2\ncolour 1 2", 11,
                 "second 'colour' (the first is on line 10)");
    expect_error("image 7 3 3", "image 7 3 4", 15, "ends after 3 of the 4 rows");
    expect_error("screen 32 24", "screen 2 24", 11, "larger than the screen");
    expect_error("image 7 3 3", "image 65 3 3", 11, "image number 65");
    expect_error("456", "4g6", 13, "'g' at column 2 is not a hex digit");
    expect_error("# a small", "frobnicate\n# a small", 1, "unknown directive");
    expect_error("screen 32 24\n", "", 14, "no 'screen W H' line");
    expect_error("pose 2.5 1.5 -90 66\n", "", 14, "no 'pose' line");
}

static void nine_doors_are_too_many(void **state)
{
    (void)state;
    char buf[2048] = "screen 8 8\nmap 9 1\nGGGGGGGGG\npose 0.5 0.5 0 60\n";
    for (int i = 0; i < 9; i++) {
        char line[32];
        snprintf(line, sizeof line, "door %d 0 0\n", i);
        strcat(buf, line);
    }
    scene sc;
    char err[SCENE_ERR_LEN];
    assert_int_equal(parse(buf, &sc, err), 13);
    assert_non_null(strstr(err, "more than 8 doors"));
}

static void nul_bytes_are_rejected_not_read_past(void **state)
{
    (void)state;
    const char text[] = "screen 8 8\nmap 2 1\n1\0002\npose 0.5 0.5 0 60\n";
    scene sc;
    char err[SCENE_ERR_LEN];
    assert_int_equal(scene_parse(text, sizeof text - 1, &sc, err, sizeof err),
                     3);
    assert_non_null(strstr(err, "'?' at column 2"));
}

/* Found by the scene fuzzer: strtol stopped at the NUL and "2\0004" was
 * read as 2. */
static void nul_inside_a_number_is_rejected(void **state)
{
    (void)state;
    const char text[] = "screen 8 2\0004\nmap 2 1\n11\npose 0.5 0.5 0 60\n";
    scene sc;
    char err[SCENE_ERR_LEN];
    assert_int_equal(scene_parse(text, sizeof text - 1, &sc, err, sizeof err),
                     1);
    assert_non_null(strstr(err, "'2?4' is not a whole number"));
    const char pose[] = "screen 8 2\nmap 2 1\n11\npose 0.5 0.5\0009 0 60\n";
    assert_int_equal(scene_parse(pose, sizeof pose - 1, &sc, err, sizeof err),
                     4);
    assert_non_null(strstr(err, "'0.5?9' is not a number"));
}

/* Every truncation of a valid file either parses or names a line inside
 * (or just after) what is left; none may crash or leak (ASan build). */
static void every_prefix_is_handled(void **state)
{
    (void)state;
    size_t len = strlen(small);
    for (size_t n = 0; n <= len; n++) {
        scene sc;
        char err[SCENE_ERR_LEN];
        int lines = 1;
        for (size_t i = 0; i < n; i++)
            lines += small[i] == '\n';
        int got = scene_parse(small, n, &sc, err, sizeof err);
        if (got) {
            assert_in_range(got, 1, lines + 1);
            assert_int_equal(strncmp(err, "line ", 5), 0);
        }
        scene_free(&sc);
    }
}

static void tiny_error_buffer_is_respected(void **state)
{
    (void)state;
    scene sc;
    char err[8];
    memset(err, 'x', sizeof err);
    assert_int_equal(scene_parse("bogus", 5, &sc, err, 6), 1);
    assert_string_equal(err, "line ");
    assert_int_equal(err[6], 'x');
    assert_int_equal(scene_parse("bogus", 5, &sc, NULL, 0), 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(small_scene_parses_in_any_order),
        cmocka_unit_test(odd_width_image_continues_mid_byte),
        cmocka_unit_test(crlf_and_trailing_blanks_are_accepted),
        cmocka_unit_test(each_error_names_its_line),
        cmocka_unit_test(nine_doors_are_too_many),
        cmocka_unit_test(nul_bytes_are_rejected_not_read_past),
        cmocka_unit_test(nul_inside_a_number_is_rejected),
        cmocka_unit_test(every_prefix_is_handled),
        cmocka_unit_test(tiny_error_buffer_is_respected),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
