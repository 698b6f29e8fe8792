/* Fonts, TEXT (glyph bits, justification, orientation, scale,
 * transparency) and the screen console (wrap, scroll, TAB, PRINT @). */
#include "helpers.h"

#include <string.h>

/* Font 7's 'A', decoded by hand from the firmware's fonts/Font_8x6.h
 * (Chr$(65): 72 28 A2 FA 28 80, 48 bits as 8 rows of 6). */
static const char *const A7[8] = {
    ".###..", "#...#.", "#...#.", "#...#.",
    "#####.", "#...#.", "#...#.", "......",
};

static int setup(void **state)
{
    gfx_state *gs = malloc(sizeof *gs);
    if (!gs)
        return -1;
    mode2(gs);
    *state = gs;
    return 0;
}

static int teardown(void **state)
{
    gfx_free(*state);
    free(*state);
    return 0;
}

static void text(gfx_state *gs, int x, int y, const char *s, const char *just)
{
    gfx_text_style st;
    gfx_text_style_default(gs, &st);
    assert_int_equal(gfx_text_justify(&st, just, strlen(just)), GFX_OK);
    assert_int_equal(gfx_text(gs, x, y, s, strlen(s), &st), GFX_OK);
}

static void every_builtin_font_has_the_firmware_cell_size(void **state)
{
    gfx_state *gs = *state;
    const int cells[10][2] = {{0, 0},   {8, 12}, {12, 20}, {16, 16}, {10, 16},
                              {24, 32}, {32, 50}, {6, 8},  {4, 6},   {8, 10}};
    for (int n = 1; n <= 9; n++) {
        int w = 0, h = 0;
        assert_true(gfx_font_cell(gs, n, &w, &h));
        assert_int_equal(w, cells[n][0]);
        assert_int_equal(h, cells[n][1]);
    }
    for (int n = 10; n <= 17; n++) {
        int w, h;
        assert_false(gfx_font_cell(gs, n, &w, &h));
    }
    int w, h;
    assert_false(gfx_font_cell(gs, 0, &w, &h));
}

static void font_command_checks_the_slot_and_scale(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_font(gs, 10, 1), GFX_ERR_NO_FONT);
    assert_int_equal(gfx_font(gs, 16, 1), GFX_ERR_NO_FONT);
    assert_int_equal(gfx_font(gs, 0, 1), GFX_ERR_NO_FONT);
    assert_int_equal(gfx_font(gs, 1, 16), GFX_ERR_RANGE);
    assert_int_equal(gfx_font(gs, 1, 0), GFX_ERR_RANGE);
    assert_int_equal(gs->font, 7);
    assert_int_equal(gfx_font(gs, 5, 3), GFX_OK);
    assert_int_equal(gfx_font_width(gs), 72);
    assert_int_equal(gfx_font_height(gs), 96);
}

static void text_draws_glyph_bits_at_a_known_position(void **state)
{
    gfx_state *gs = *state;
    gfx_cls(gs, 0xFF0000);
    text(gs, 10, 20, "A", "");
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++)
            assert_int_equal(px(gs, 10 + x, 20 + y), A7[y][x] == '#' ? 15 : 0);
    assert_int_equal(px(gs, 9, 20), 8);
    assert_int_equal(px(gs, 16, 20), 8);
    assert_int_equal(count_px(gs, 15), 18);
    assert_int_equal(gs->cursor_x, 0); /* TEXT leaves the console alone */
}

static void text_scale_and_transparent_background(void **state)
{
    gfx_state *gs = *state;
    gfx_cls(gs, 0xFF0000);
    gfx_text_style st;
    gfx_text_style_default(gs, &st);
    st.scale = 3;
    st.bc = -1;
    st.fc = 0x00FF00;
    assert_int_equal(gfx_text(gs, 0, 0, "A", 1, &st), GFX_OK);
    for (int y = 0; y < 24; y++)
        for (int x = 0; x < 18; x++)
            assert_int_equal(px(gs, x, y), A7[y / 3][x / 3] == '#' ? 6 : 8);
    assert_int_equal(count_px(gs, 6), 18 * 9);
    st.scale = 16;
    assert_int_equal(gfx_text(gs, 0, 0, "A", 1, &st), GFX_ERR_RANGE);
    st.scale = 1;
    st.font = 10;
    assert_int_equal(gfx_text(gs, 0, 0, "A", 1, &st), GFX_ERR_NO_FONT);
}

/* TEXT with `just` at (x, y) gives the same pixels as LT at (lx, ly). */
static void same_as_lt(const char *s, const char *just, int x, int y, int lx,
                       int ly)
{
    gfx_state a, b;
    mode2(&a);
    mode2(&b);
    text(&a, x, y, s, just);
    text(&b, lx, ly, s, "LT");
    assert_memory_equal(a.buf[GFX_BUF_N], b.buf[GFX_BUF_N], a.bytes);
    assert_true(count_px(&a, 15) > 0);
    gfx_free(&a);
    gfx_free(&b);
}

static void justification_moves_the_box_by_its_size(void **state)
{
    (void)state;
    /* "AB" in font 7: 12 x 8 */
    same_as_lt("AB", "CT", 100, 50, 94, 50);
    same_as_lt("AB", "RT", 100, 50, 88, 50);
    same_as_lt("AB", "LM", 100, 50, 100, 46);
    same_as_lt("AB", "LB", 100, 50, 100, 42);
    same_as_lt("AB", "cm", 100, 50, 94, 46);
    same_as_lt("ABC", "C", 100, 50, 91, 50); /* 18 / 2 */
    same_as_lt("AB", " B", 100, 50, 100, 42); /* a blank keeps L */
}

static void bad_justification_is_refused(void **state)
{
    gfx_state *gs = *state;
    gfx_text_style st;
    gfx_text_style_default(gs, &st);
    assert_int_equal(gfx_text_justify(&st, "X", 1), GFX_ERR_JUSTIFY);
    assert_int_equal(gfx_text_justify(&st, "LX", 2), GFX_ERR_JUSTIFY);
    assert_int_equal(gfx_text_justify(&st, "LTZ", 3), GFX_ERR_JUSTIFY);
    assert_int_equal(gfx_text_justify(&st, "LTNN", 4), GFX_ERR_JUSTIFY);
    assert_int_equal(gfx_text_justify(&st, "TL", 2), GFX_ERR_JUSTIFY);
    assert_int_equal(st.h, 'L');
    assert_int_equal(gfx_text_justify(&st, "rbd", 3), GFX_OK);
    assert_int_equal(st.h, 'R');
    assert_int_equal(st.v, 'B');
    assert_int_equal(st.o, 'D');
    st.o = 'Q';
    assert_int_equal(gfx_text(gs, 0, 0, "A", 1, &st), GFX_ERR_JUSTIFY);
}

static void orientations_rotate_the_glyph(void **state)
{
    gfx_state *gs = *state;
    text(gs, 0, 0, "A", "LTI");
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++)
            assert_int_equal(px(gs, 5 - x, 7 - y), A7[y][x] == '#' ? 15 : 0);
    gfx_cls(gs, 0);
    text(gs, 0, 0, "A", "LTU"); /* 8 wide, 6 tall */
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++)
            assert_int_equal(px(gs, y, 5 - x), A7[y][x] == '#' ? 15 : 0);
    gfx_cls(gs, 0);
    text(gs, 0, 0, "A", "LTD");
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++)
            assert_int_equal(px(gs, 7 - y, x), A7[y][x] == '#' ? 15 : 0);
}

static void multi_character_orientations_order_the_cells(void **state)
{
    (void)state;
    /* V stacks downwards: "AB" = "A" at the top, "B" 8 rows lower */
    gfx_state a, b;
    mode2(&a);
    mode2(&b);
    text(&a, 20, 30, "AB", "LTV");
    text(&b, 20, 30, "A", "LT");
    text(&b, 20, 38, "B", "LT");
    assert_memory_equal(a.buf[GFX_BUF_N], b.buf[GFX_BUF_N], a.bytes);
    /* I reads right to left: the first character is on the right */
    gfx_cls(&a, 0);
    gfx_cls(&b, 0);
    text(&a, 20, 30, "AB", "LTI");
    text(&b, 26, 30, "A", "LTI");
    text(&b, 20, 30, "B", "LTI");
    assert_memory_equal(a.buf[GFX_BUF_N], b.buf[GFX_BUF_N], a.bytes);
    /* U reads bottom to top, D top to bottom, 6 rows a character */
    gfx_cls(&a, 0);
    gfx_cls(&b, 0);
    text(&a, 20, 30, "AB", "LTU");
    text(&b, 20, 36, "A", "LTU");
    text(&b, 20, 30, "B", "LTU");
    assert_memory_equal(a.buf[GFX_BUF_N], b.buf[GFX_BUF_N], a.bytes);
    gfx_cls(&a, 0);
    gfx_cls(&b, 0);
    text(&a, 20, 30, "AB", "RBD"); /* box 8 x 12 */
    text(&b, 12, 18, "A", "LTD");
    text(&b, 12, 24, "B", "LTD");
    assert_memory_equal(a.buf[GFX_BUF_N], b.buf[GFX_BUF_N], a.bytes);
    gfx_free(&a);
    gfx_free(&b);
}

static void text_clips_at_every_edge_and_far_away(void **state)
{
    gfx_state *gs = *state;
    text(gs, -3, 0, "A", "");
    for (int y = 0; y < 8; y++)
        for (int x = 3; x < 6; x++)
            assert_int_equal(px(gs, x - 3, y), A7[y][x] == '#' ? 15 : 0);
    gfx_cls(gs, 0);
    text(gs, 317, 236, "A", "");
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 3; x++)
            assert_int_equal(px(gs, 317 + x, 236 + y), A7[y][x] == '#' ? 15 : 0);
    text(gs, 2147483647, -2147483647 - 1, "AAAA", "RB");
    text(gs, -2147483647 - 1, 2147483647, "AAAA", "CMD");
    gfx_text_style st;
    gfx_text_style_default(gs, &st);
    st.scale = 15;
    st.font = 5;
    assert_int_equal(gfx_text(gs, -2147483647, 0, "WWWW", 4, &st), GFX_OK);
}

static void backquote_is_the_firmware_glyph(void **state)
{
    gfx_state *gs = *state;
    text(gs, 0, 0, "`", "");
    /* Font_8x6.h Chr$(96): 00 C4 8C 00 00 00, decoded by hand */
    const char *ring[8] = {"......", "..##..", ".#..#.", "..##..",
                           "......", "......", "......", "......"};
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++)
            assert_int_equal(px(gs, x, y), ring[y][x] == '#' ? 15 : 0);
    for (int n = 1; n <= 9; n++) {
        if (n == 6)
            continue; /* digits and ':' only */
        gfx_text_style st;
        gfx_text_style_default(gs, &st);
        if (gfx_font(gs, n, 1) != GFX_OK)
            continue;
        gfx_text_style_default(gs, &st);
        gfx_cls(gs, 0);
        assert_int_equal(gfx_text(gs, 0, 0, "`", 1, &st), GFX_OK);
        long on = count_px(gs, 15);
        /* a ring in each font but font 8, whose smallfont.h Chr$(96) is
         * a tick (bytes 84 00 00: rows "#...", ".#..") */
        if (n == 8) {
            assert_int_equal(on, 2);
            assert_int_equal(px(gs, 0, 0), 15);
            assert_int_equal(px(gs, 1, 1), 15);
        } else {
            assert_true(on >= 4);
        }
    }
}

static void console_wraps_at_the_right_edge(void **state)
{
    gfx_state *gs = *state;
    char line[61];
    memset(line, 'X', 60);
    gfx_print(gs, line, 60);
    /* 53 cells of 6 fit in 320: 7 wrap onto the second line */
    assert_int_equal(gs->cursor_x, 7 * 6);
    assert_int_equal(gs->cursor_y, 8);
    assert_int_equal(gfx_console_column(gs), 7);
    gfx_print(gs, "\r\n", 2);
    assert_int_equal(gs->cursor_x, 0);
    assert_int_equal(gs->cursor_y, 16);
    gfx_print(gs, "AB\b", 3);
    assert_int_equal(gfx_console_column(gs), 1);
}

static void console_draws_in_the_current_colours(void **state)
{
    gfx_state *gs = *state;
    gfx_colour(gs, 0x00FF00, true, 0x0000FF);
    gfx_print_at(gs, 50, 60);
    gfx_print(gs, "A", 1);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++)
            assert_int_equal(px(gs, 50 + x, 60 + y), A7[y][x] == '#' ? 6 : 1);
    assert_int_equal(gs->cursor_x, 56);
    /* a byte outside the font is a blank cell */
    gfx_print(gs, "\xC8", 1);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++)
            assert_int_equal(px(gs, 56 + x, 60 + y), 1);
    assert_int_equal(gs->cursor_x, 62);
}

static void console_tab_stops_every_two_columns(void **state)
{
    gfx_state *gs = *state;
    gfx_print(gs, "A\tB", 3);
    assert_int_equal(gfx_console_column(gs), 3);
    gfx_print(gs, "\tC", 2);
    assert_int_equal(gfx_console_column(gs), 5);
    gfx_print(gs, "\t", 1);
    assert_int_equal(gfx_console_column(gs), 6);
    gfx_print(gs, "\r\n\t", 3);
    assert_int_equal(gfx_console_column(gs), 2);
    /* a tab past the last stop goes to the next line */
    gfx_print_at(gs, 52 * 6, 0);
    gfx_print(gs, "\t", 1);
    assert_int_equal(gs->cursor_x, 0);
    assert_int_equal(gs->cursor_y, 8);
}

static void console_scrolls_the_target_at_the_bottom(void **state)
{
    gfx_state *gs = *state;
    gfx_colour(gs, 0xFFFFFF, true, 0xFF0000);
    gfx_cls(gs, -1);
    gfx_print_at(gs, 0, 29 * 8); /* the last row */
    gfx_print(gs, "A\r\n", 3);
    assert_int_equal(gs->cursor_y, 29 * 8);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++)
            assert_int_equal(px(gs, x, 28 * 8 + y),
                             A7[y][x] == '#' ? 15 : 8);
    for (int x = 0; x < 320; x++)
        assert_int_equal(px(gs, x, 239), 8); /* new rows: background */
    /* wrapping on the last line scrolls too */
    char line[60];
    memset(line, 'A', sizeof line);
    gfx_print(gs, line, sizeof line);
    assert_int_equal(gs->cursor_y, 29 * 8);
    assert_int_equal(gs->cursor_x, 7 * 6);
    /* the console writes into the current target, not N */
    assert_int_equal(gfx_fb_create(gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_write(gs, GFX_BUF_F), GFX_OK);
    gfx_cls(gs, 0);
    gfx_print(gs, "A", 1);
    assert_int_equal(count_px(gs, 15), 18);
}

int main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
    const struct CMUnitTest tests[] = {
        T(every_builtin_font_has_the_firmware_cell_size),
        T(font_command_checks_the_slot_and_scale),
        T(text_draws_glyph_bits_at_a_known_position),
        T(text_scale_and_transparent_background),
        cmocka_unit_test(justification_moves_the_box_by_its_size),
        T(bad_justification_is_refused),
        T(orientations_rotate_the_glyph),
        cmocka_unit_test(multi_character_orientations_order_the_cells),
        T(text_clips_at_every_edge_and_far_away),
        T(backquote_is_the_firmware_glyph),
        T(console_wraps_at_the_right_edge),
        T(console_draws_in_the_current_colours),
        T(console_tab_stops_every_two_columns),
        T(console_scrolls_the_target_at_the_bottom),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
