/* Colour reduction, the nominal palette and the RGB(name) table. */
#include "helpers.h"

#include <string.h>

static void rgb121_takes_the_top_bits_of_each_channel(void **state)
{
    (void)state;
    assert_int_equal(gfx_rgb121(0xFFFFFF), 15);
    assert_int_equal(gfx_rgb121(0x006400), 2);  /* RGB(0,100,0) */
    assert_int_equal(gfx_rgb121(0xC86432), 10); /* RGB(200,100,50) RUST */
    assert_int_equal(gfx_rgb121(0x7F7F7F), 2);  /* only green's MSB pair */
    assert_int_equal(gfx_rgb121(0x800000), 8);
    assert_int_equal(gfx_rgb121(0x008000), 4);
    assert_int_equal(gfx_rgb121(0x004000), 2);
    assert_int_equal(gfx_rgb121(0x000080), 1);
    assert_int_equal(gfx_rgb121(0x7FBF7F), 4);
}

static void small_numbers_are_black_not_palette_indexes(void **state)
{
    (void)state;
    for (uint32_t v = 0; v < 128; v++)
        assert_int_equal(gfx_rgb121(v), 0); /* CLS 15, PIXEL x, y, 5 */
    assert_int_equal(gfx_rgb121(0xFFFFFFFFu), 15); /* -1 */
}

static void every_nominal_value_maps_back_to_its_index(void **state)
{
    (void)state;
    for (int i = 0; i < 16; i++)
        assert_int_equal(gfx_rgb121(gfx_palette_nominal[i]), i);
    assert_int_equal(gfx_palette_nominal[2], 0x004000);
    assert_int_equal(gfx_palette_nominal[12], 0xFF8000);
}

static void colour_names_any_case_and_unknown_words(void **state)
{
    (void)state;
    uint32_t v = 1;
    assert_true(gfx_colour_by_name("white", 5, &v));
    assert_int_equal(v, 0xFFFFFF);
    assert_true(gfx_colour_by_name("MyRtLe", 6, &v));
    assert_int_equal(v, 0x004000);
    assert_true(gfx_colour_by_name("GREY", 4, &v));
    assert_int_equal(v, 0x808080);
    assert_true(gfx_colour_by_name("lightgray", 9, &v));
    assert_int_equal(v, 0xD2D2D2);
    assert_true(gfx_colour_by_name("SALMON", 6, &v));
    assert_int_equal(v, 0xFA8072);
    v = 7;
    assert_false(gfx_colour_by_name("PURPLE", 6, &v));
    assert_false(gfx_colour_by_name("\"RED\"", 5, &v));
    assert_false(gfx_colour_by_name("RE", 2, &v));
    assert_false(gfx_colour_by_name("REDD", 4, &v));
    assert_int_equal(v, 7);
    assert_int_equal(gfx_colour_name_count, 25);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rgb121_takes_the_top_bits_of_each_channel),
        cmocka_unit_test(small_numbers_are_black_not_palette_indexes),
        cmocka_unit_test(every_nominal_value_maps_back_to_its_index),
        cmocka_unit_test(colour_names_any_case_and_unknown_words),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
