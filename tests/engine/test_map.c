/* RAY MAP / CELL / COLOUR / DEFINE: loading, defaults, limits, and the
 * closed state. */
#include "helpers.h"

#include <string.h>

static test_mem mem;
static ray_state st;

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

static void map_from_integers_reads_row_major(void **unused)
{
    (void)unused;
    const int64_t cells[6] = {1, 2, 3, 0, 31, 5};
    assert_int_equal(ray_map_cells(&st, 3, 2, cells, 6, NULL), RAY_OK);
    int w = 0, h = 0, v = -1;
    assert_int_equal(ray_map_size(&st, &w, &h), RAY_OK);
    assert_int_equal(w, 3);
    assert_int_equal(h, 2);
    assert_int_equal(ray_cell_get(&st, 2, 0, &v), RAY_OK);
    assert_int_equal(v, 3);
    assert_int_equal(ray_cell_get(&st, 1, 1, &v), RAY_OK);
    assert_int_equal(v, 31);
    assert_int_equal(ray_cell_get(&st, 0, 1, &v), RAY_OK);
    assert_int_equal(v, 0);
}

static void map_from_strings_decodes_digits_and_letters(void **unused)
{
    (void)unused;
    ray_map_error err;
    assert_int_equal(ray_map_rows(&st, 4, 2, 2, NULL, NULL, &err),
                     RAY_ERR_MAP_ROWS);
    const char *good[] = {"09AV", "av0b"};
    test_map(&st, 4, 2, good);
    const int expect[8] = {0, 9, 10, 31, 10, 31, 0, 11};
    for (int i = 0; i < 8; i++) {
        int v;
        assert_int_equal(ray_cell_get(&st, i % 4, i / 4, &v), RAY_OK);
        assert_int_equal(v, expect[i]);
    }
}

typedef struct rows_ctx {
    const char *const *rows;
} rows_ctx;

static int get_row(void *ctx, int r, const char **chars)
{
    const rows_ctx *c = ctx;
    *chars = c->rows[r];
    return (int)strlen(c->rows[r]);
}

/* Every one of the 256 characters against the manual's table, written out
 * here rather than computed the engine's way. */
static void map_char_values_follow_the_manual(void **unused)
{
    (void)unused;
    const char *digits = "0123456789";
    const char *upper = "ABCDEFGHIJKLMNOPQRSTUV", *lower = "abcdefghijklmnopqrstuv";
    for (int c = 0; c < 256; c++) {
        int want = -1;
        for (int i = 0; digits[i]; i++)
            if (c == digits[i])
                want = i;
        for (int i = 0; upper[i]; i++)
            if (c == upper[i] || c == lower[i])
                want = 10 + i;
        assert_int_equal(ray_map_char_value((char)c), want);
    }
}

static void map_string_errors_name_row_and_column(void **unused)
{
    (void)unused;
    ray_map_error err;
    const char *bad_char[] = {"1111", "10W1"};
    rows_ctx c = {bad_char};
    assert_int_equal(ray_map_rows(&st, 4, 2, 2, get_row, &c, &err),
                     RAY_ERR_MAP_CHAR);
    assert_int_equal(err.row, 1);
    assert_int_equal(err.col, 2);
    assert_int_equal(err.ch, 'W');

    const char *lower_w[] = {"1111", "1w11"};
    c.rows = lower_w;
    assert_int_equal(ray_map_rows(&st, 4, 2, 2, get_row, &c, &err),
                     RAY_ERR_MAP_CHAR);
    assert_int_equal(err.col, 1);

    const char *space[] = {"1 11", "1111"};
    c.rows = space;
    assert_int_equal(ray_map_rows(&st, 4, 2, 2, get_row, &c, &err),
                     RAY_ERR_MAP_CHAR);
    assert_int_equal(err.row, 0);
    assert_int_equal(err.ch, ' ');

    const char *short_row[] = {"1111", "111"};
    c.rows = short_row;
    assert_int_equal(ray_map_rows(&st, 4, 2, 2, get_row, &c, &err),
                     RAY_ERR_MAP_ROW_SHORT);
    assert_int_equal(err.row, 1);
    assert_int_equal(err.need, 4);

    /* longer rows are fine: only the first w characters are used */
    const char *long_rows[] = {"1111xyz", "1001!!"};
    c.rows = long_rows;
    assert_int_equal(ray_map_rows(&st, 4, 2, 2, get_row, &c, &err), RAY_OK);

    assert_int_equal(ray_map_rows(&st, 4, 3, 2, get_row, &c, &err),
                     RAY_ERR_MAP_ROWS);
    assert_int_equal(err.need, 3);
    assert_false(ray_is_open(&st) && st.map_h == 3);
}

static void map_integer_errors_name_the_index(void **unused)
{
    (void)unused;
    ray_map_error err;
    const int64_t high[4] = {1, 1, 32, 1};
    assert_int_equal(ray_map_cells(&st, 2, 2, high, 4, &err),
                     RAY_ERR_MAP_VALUE);
    assert_int_equal(err.index, 2);
    assert_int_equal(err.value, 32);
    const int64_t low[4] = {1, -1, 0, 1};
    assert_int_equal(ray_map_cells(&st, 2, 2, low, 4, &err),
                     RAY_ERR_MAP_VALUE);
    assert_int_equal(err.index, 1);
    assert_int_equal(err.value, -1);
    const int64_t huge[4] = {1, 1, 1, INT64_MAX};
    assert_int_equal(ray_map_cells(&st, 2, 2, huge, 4, &err),
                     RAY_ERR_MAP_VALUE);
    assert_int_equal(err.index, 3);
    assert_int_equal(ray_map_cells(&st, 2, 2, high, 3, &err),
                     RAY_ERR_MAP_TOO_SMALL);
    assert_int_equal(err.need, 4);
    /* nothing was opened by the rejected calls */
    assert_false(ray_is_open(&st));
    assert_int_equal(mem.live, 0);
}

static void map_size_limits(void **unused)
{
    (void)unused;
    static int64_t cells[257 * 257];
    assert_int_equal(ray_map_cells(&st, 0, 5, cells, 0, NULL), RAY_ERR_MAP_SIZE);
    assert_int_equal(ray_map_cells(&st, 5, 0, cells, 0, NULL), RAY_ERR_MAP_SIZE);
    assert_int_equal(ray_map_cells(&st, 257, 1, cells, 257, NULL),
                     RAY_ERR_MAP_SIZE);
    assert_int_equal(ray_map_cells(&st, 1, 257, cells, 257, NULL),
                     RAY_ERR_MAP_SIZE);
    assert_int_equal(ray_map_cells(&st, -3, 2, cells, 257, NULL),
                     RAY_ERR_MAP_SIZE);
    assert_int_equal(ray_map_cells(&st, 256, 256, cells, 256 * 256, NULL),
                     RAY_OK);
    assert_int_equal(ray_map_cells(&st, 1, 1, cells, 1, NULL), RAY_OK);
    int w, h;
    ray_map_size(&st, &w, &h);
    assert_int_equal(w * h, 1);
}

static void map_resets_definitions_and_doors(void **unused)
{
    (void)unused;
    const int64_t cells[4] = {16, 0, 0, 0};
    assert_int_equal(ray_map_cells(&st, 2, 2, cells, 4, NULL), RAY_OK);
    assert_int_equal(ray_define(&st, 3, 8, 10, 7, 1), RAY_OK);
    assert_int_equal(ray_door_set(&st, 0, 0, 0.5), RAY_OK);
    assert_int_equal(ray_map_cells(&st, 2, 2, cells, 4, NULL), RAY_OK);
    int v;
    ray_define_get(&st, 3, 0, &v);
    assert_int_equal(v, 6);
    ray_define_get(&st, 3, 3, &v);
    assert_int_equal(v, 0);
    float off;
    ray_door_get(&st, 0, 0, &off);
    assert_true(off == -1.0f);
}

static void defaults_match_the_manual(void **unused)
{
    (void)unused;
    const int64_t cells[1] = {0};
    assert_int_equal(ray_map_cells(&st, 1, 1, cells, 1, NULL), RAY_OK);
    for (int t = 1; t <= 31; t++) {
        int fg, bg, pat, door;
        ray_define_get(&st, t, 0, &fg);
        ray_define_get(&st, t, 1, &bg);
        ray_define_get(&st, t, 2, &pat);
        ray_define_get(&st, t, 3, &door);
        assert_int_equal(fg, t <= 15 ? 6 : 14);
        assert_int_equal(bg, t <= 15 ? 4 : 12);
        assert_int_equal(pat, t - 1);
        assert_int_equal(door, t <= 15 ? 0 : 1);
    }
    /* floor black, ceiling cyan, both solid; FOV 60 */
    assert_int_equal(st.floor_fg, 0);
    assert_int_equal(st.floor_bg, 0);
    assert_int_equal(st.floor_pat, 0);
    assert_int_equal(st.ceil_fg, 7);
    assert_int_equal(st.ceil_bg, 7);
    assert_int_equal(st.ceil_pat, 0);
    float fov;
    ray_camera_get(&st, NULL, NULL, NULL, &fov);
    assert_true(fov == 60.0f);
}

static void cell_write_and_limits(void **unused)
{
    (void)unused;
    int v;
    assert_int_equal(ray_cell_set(&st, 0, 0, 1), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_camera(&st, 1, 1, 0, false, 0), RAY_OK);
    assert_int_equal(ray_cell_set(&st, 0, 0, 1), RAY_ERR_NO_MAP);
    assert_int_equal(ray_cell_get(&st, 0, 0, &v), RAY_ERR_NO_MAP);
    const int64_t cells[6] = {0};
    ray_map_cells(&st, 3, 2, cells, 6, NULL);
    assert_int_equal(ray_cell_set(&st, 2, 1, 31), RAY_OK);
    assert_int_equal(ray_cell_get(&st, 2, 1, &v), RAY_OK);
    assert_int_equal(v, 31);
    test_snapshot snap;
    test_snap(&st, &snap);
    assert_int_equal(ray_cell_set(&st, 3, 0, 1), RAY_ERR_CELL_X);
    assert_int_equal(ray_cell_set(&st, -1, 0, 1), RAY_ERR_CELL_X);
    assert_int_equal(ray_cell_set(&st, 0, 2, 1), RAY_ERR_CELL_Y);
    assert_int_equal(ray_cell_set(&st, 0, -1, 1), RAY_ERR_CELL_Y);
    assert_int_equal(ray_cell_set(&st, 0, 0, 32), RAY_ERR_CELL_VALUE);
    assert_int_equal(ray_cell_set(&st, 0, 0, -1), RAY_ERR_CELL_VALUE);
    assert_int_equal(ray_cell_get(&st, 3, 0, &v), RAY_ERR_CELL_X);
    assert_int_equal(ray_cell_get(&st, 0, 9, &v), RAY_ERR_CELL_Y);
    test_assert_unchanged(&st, &snap);
}

static void colour_and_define_limits(void **unused)
{
    (void)unused;
    assert_int_equal(ray_colour_pattern(&st, 12, 3, 8, 1, 1, 3), RAY_OK);
    assert_int_equal(st.floor_pat, 1);
    assert_int_equal(st.ceil_bg, 1);
    test_snapshot snap;
    test_snap(&st, &snap);
    assert_int_equal(ray_colour(&st, 16, 0), RAY_ERR_COLOUR);
    assert_int_equal(ray_colour(&st, 0, -1), RAY_ERR_COLOUR);
    assert_int_equal(ray_colour_pattern(&st, 0, 0, 16, 0, 0, 0), RAY_ERR_COLOUR);
    assert_int_equal(ray_colour_pattern(&st, 0, 0, 0, 99, 0, 0), RAY_ERR_COLOUR);
    assert_int_equal(ray_colour_pattern(&st, 0, 0, 0, 0, 32, 0),
                     RAY_ERR_PATTERN);
    assert_int_equal(ray_colour_pattern(&st, 0, 0, 0, 0, 0, -1),
                     RAY_ERR_PATTERN);
    assert_int_equal(ray_define(&st, 0, 1, 1, 1, 0), RAY_ERR_WALL_TYPE);
    assert_int_equal(ray_define(&st, 32, 1, 1, 1, 0), RAY_ERR_WALL_TYPE);
    assert_int_equal(ray_define(&st, 1, 16, 1, 1, 0), RAY_ERR_COLOUR);
    assert_int_equal(ray_define(&st, 1, 1, -1, 1, 0), RAY_ERR_COLOUR);
    assert_int_equal(ray_define(&st, 1, 1, 1, 32, 0), RAY_ERR_PATTERN);
    assert_int_equal(ray_define(&st, 1, 1, 1, 1, 2), RAY_ERR_DOOR_FLAG);
    assert_int_equal(ray_define(&st, 1, 1, 1, 1, -1), RAY_ERR_DOOR_FLAG);
    int v;
    assert_int_equal(ray_define_get(&st, 0, 0, &v), RAY_ERR_WALL_TYPE);
    assert_int_equal(ray_define_get(&st, 1, 4, &v), RAY_ERR_DEFINE_FIELD);
    assert_int_equal(ray_define_get(&st, 1, -1, &v), RAY_ERR_DEFINE_FIELD);
    test_assert_unchanged(&st, &snap);
    assert_int_equal(ray_colour(&st, 5, 9), RAY_OK);
    assert_int_equal(st.floor_fg, 5);
    assert_int_equal(st.floor_bg, 5);
    assert_int_equal(st.floor_pat, 0);
    assert_int_equal(ray_define(&st, 7, 1, 3, 6, 1), RAY_OK);
    ray_define_get(&st, 7, 3, &v);
    assert_int_equal(v, 1);
    ray_define_get(&st, 7, 2, &v);
    assert_int_equal(v, 6);
}

static void close_returns_to_the_closed_state(void **unused)
{
    (void)unused;
    const int64_t cells[4] = {1, 0, 0, 1};
    ray_map_cells(&st, 2, 2, cells, 4, NULL);
    assert_int_equal(ray_reserve_columns(&st, 64), RAY_OK);
    assert_int_equal(mem.live, 2);
    ray_shutdown(&st);
    ray_shutdown(&st);
    assert_int_equal(mem.live, 0);
    assert_false(ray_is_open(&st));
    float f;
    int i;
    ray_cast_result cr;
    assert_int_equal(ray_camera_get(&st, &f, &f, &f, &f),
                     RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_map_size(&st, &i, &i), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_turn(&st, 5), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_move(&st, 0.1, 0), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_cast(&st, 0), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_cast_get(&st, &cr), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_door_set(&st, 0, 0, 1), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_door_close(&st, 0, 0), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_door_clear(&st), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_door_get(&st, 0, 0, &f), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_sprite_remove(&st, 0), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_sprite_clear(&st), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_sprite_count(&st, &i), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_sprite_get(&st, 0, &f, &f, NULL),
                     RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_define_get(&st, 1, 0, &i), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_column_get(&st, 0, &f, &i), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_reserve_columns(&st, 8), RAY_ERR_NOT_INITIALISED);
    test_fb t = test_fb_new(8, 8, 0);
    assert_int_equal(ray_render(&st, &t.fb, NULL), RAY_ERR_NOT_INITIALISED);
    assert_int_equal(ray_minimap(&st, &t.fb, 0, 0, 8), RAY_ERR_NOT_INITIALISED);
    test_fb_free(&t);
    assert_int_equal(mem.live, 0);
    /* each of these opens a fresh state with the defaults */
    assert_int_equal(ray_colour(&st, 1, 2), RAY_OK);
    assert_true(ray_is_open(&st));
    assert_int_equal(ray_map_size(&st, &i, &i), RAY_ERR_NO_MAP);
    ray_shutdown(&st);
    assert_int_equal(ray_define(&st, 2, 1, 1, 1, 0), RAY_OK);
    assert_true(ray_is_open(&st));
    ray_shutdown(&st);
    assert_int_equal(ray_camera(&st, 1, 2, 3, false, 0), RAY_OK);
    assert_true(ray_is_open(&st));
}

static void allocation_failure_changes_nothing(void **unused)
{
    (void)unused;
    const int64_t cells[4] = {1, 0, 0, 1};
    assert_int_equal(ray_map_cells(&st, 2, 2, cells, 4, NULL), RAY_OK);
    test_snapshot snap;
    test_snap(&st, &snap);
    mem.fail_after = mem.allocs;
    const int64_t other[9] = {0};
    assert_int_equal(ray_map_cells(&st, 3, 3, other, 9, NULL),
                     RAY_ERR_NO_MEMORY);
    assert_int_equal(ray_reserve_columns(&st, 320), RAY_ERR_NO_MEMORY);
    test_assert_unchanged(&st, &snap);
    mem.fail_after = -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(map_from_integers_reads_row_major, setup, teardown),
        cmocka_unit_test_setup_teardown(map_from_strings_decodes_digits_and_letters, setup, teardown),
        cmocka_unit_test(map_char_values_follow_the_manual),
        cmocka_unit_test_setup_teardown(map_string_errors_name_row_and_column, setup, teardown),
        cmocka_unit_test_setup_teardown(map_integer_errors_name_the_index, setup, teardown),
        cmocka_unit_test_setup_teardown(map_size_limits, setup, teardown),
        cmocka_unit_test_setup_teardown(map_resets_definitions_and_doors, setup, teardown),
        cmocka_unit_test_setup_teardown(defaults_match_the_manual, setup, teardown),
        cmocka_unit_test_setup_teardown(cell_write_and_limits, setup, teardown),
        cmocka_unit_test_setup_teardown(colour_and_define_limits, setup, teardown),
        cmocka_unit_test_setup_teardown(close_returns_to_the_closed_state, setup, teardown),
        cmocka_unit_test_setup_teardown(allocation_failure_changes_nothing, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
