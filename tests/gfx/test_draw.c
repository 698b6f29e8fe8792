/* Exact pixels of PIXEL, LINE, BOX and CIRCLE, clipping at every edge and
 * nibble packing at odd coordinates. */
#include "helpers.h"

#include <limits.h>
#include <math.h>

#define RED 0xFF0000
#define WHITE 0xFFFFFF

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

static void pixel_packs_even_x_low_and_odd_x_high(void **state)
{
    gfx_state *gs = *state;
    gfx_pixel(gs, 5, 3, RED);
    gfx_pixel(gs, 4, 3, 0x0000FF);
    assert_int_equal(gs->buf[GFX_BUF_N][3 * 160 + 2], 0x81);
    gfx_pixel(gs, 319, 239, WHITE);
    assert_int_equal(gs->buf[GFX_BUF_N][38399], 0xF0);
    uint32_t rgb;
    assert_int_equal(gfx_pixel_get(gs, 5, 3, &rgb), GFX_OK);
    assert_int_equal(rgb, 0xFF0000);
    gfx_pixel(gs, 6, 3, 0x336699); /* reads back as the nominal value */
    assert_int_equal(gfx_pixel_get(gs, 6, 3, &rgb), GFX_OK);
    assert_int_equal(rgb, 0x004000 | 0x0000FF); /* COBALT, index 3 */
    assert_int_equal(gfx_pixel_get(gs, 320, 0, &rgb), GFX_ERR_RANGE);
    assert_int_equal(gfx_pixel_get(gs, 0, -1, &rgb), GFX_ERR_RANGE);
    gfx_pixel(gs, -1, 0, RED);
    gfx_pixel(gs, 320, 0, RED);
    gfx_pixel(gs, INT_MIN, INT_MAX, RED);
    assert_int_equal(count_px(gs, 8), 1);
    gfx_pixel(gs, 9, 8, -1); /* moves only */
    assert_int_equal(gs->last_x, 9);
    assert_int_equal(gs->last_y, 8);
    assert_int_equal(count_px(gs, 0), 320L * 240 - 4);
}

static void line_includes_both_endpoints_and_rounds_halves_up(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_line(gs, 0, 0, 4, 2, 1, RED), GFX_OK);
    const int want[5][2] = {{0, 0}, {1, 1}, {2, 1}, {3, 2}, {4, 2}};
    for (int i = 0; i < 5; i++)
        assert_int_equal(px(gs, want[i][0], want[i][1]), 8);
    assert_int_equal(count_px(gs, 8), 5);
    assert_int_equal(gs->last_x, 4);
    assert_int_equal(gs->last_y, 2);
    /* drawn the other way round the halves round away from (4, 2): the
     * firmware's walk starts at the first end, m(i) = floor((4i + 4) / 8)
     * steps down from y = 2 */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_line(gs, 4, 2, 0, 0, -1, RED), GFX_OK);
    const int back[5][2] = {{4, 2}, {3, 1}, {2, 1}, {1, 0}, {0, 0}};
    for (int i = 0; i < 5; i++)
        assert_int_equal(px(gs, back[i][0], back[i][1]), 8);
    assert_int_equal(count_px(gs, 8), 5);
    /* steep line */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_line(gs, 10, 10, 11, 13, 1, RED), GFX_OK);
    assert_int_equal(px(gs, 10, 10), 8);
    assert_int_equal(px(gs, 10, 11), 8); /* round(1/3) = 0 */
    assert_int_equal(px(gs, 11, 12), 8); /* round(2/3) = 1 */
    assert_int_equal(px(gs, 11, 13), 8);
    assert_int_equal(count_px(gs, 8), 4);
    /* a single point */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_line(gs, 7, 7, 7, 7, 1, RED), GFX_OK);
    assert_int_equal(count_px(gs, 8), 1);
}

static void line_widths_follow_the_horizontal_vertical_rules(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_line(gs, 20, 5, 10, 5, 3, RED), GFX_OK);
    for (int y = 5; y <= 7; y++)
        for (int x = 10; x <= 20; x++)
            assert_int_equal(px(gs, x, y), 8);
    assert_int_equal(count_px(gs, 8), 33);
    gfx_cls(gs, 0);
    assert_int_equal(gfx_line(gs, 50, 30, 50, 20, 2, RED), GFX_OK);
    for (int y = 20; y <= 30; y++)
        assert_true(px(gs, 50, y) == 8 && px(gs, 51, y) == 8);
    assert_int_equal(count_px(gs, 8), 22);
    /* zero width draws nothing; out of range is refused */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_line(gs, 0, 0, 100, 100, 0, RED), GFX_OK);
    assert_int_equal(count_px(gs, 8), 0);
    assert_int_equal(gfx_line(gs, 0, 0, 100, 100, 101, RED), GFX_ERR_RANGE);
    assert_int_equal(gfx_line(gs, 0, 0, 100, 100, -101, RED), GFX_ERR_RANGE);
    /* a negative width on a horizontal line takes the stepped path:
     * across offsets -1.5 .. 1.5 in quarters, y = 50 + j rounded half away
     * from zero: 48.5 -> 49 ... 51.5 -> 52, so rows 49 to 52 */
    assert_int_equal(gfx_line(gs, 0, 50, 9, 50, -3, RED), GFX_OK);
    for (int x = 0; x <= 9; x++)
        for (int y = 49; y <= 52; y++)
            assert_int_equal(px(gs, x, y), 8);
    assert_int_equal(count_px(gs, 8), 40);
    /* a horizontal line wholly off the screen is a rectangle, and the
     * firmware's rectangle clamps its corners: it lights the edge pixel */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_line(gs, -100, 50, -10, 50, 1, RED), GFX_OK);
    assert_int_equal(px(gs, 0, 50), 8);
    assert_int_equal(count_px(gs, 8), 1);
    /* a zero-length line of width -3 draws nothing here (NaN on the
     * device, docs/gfx.md) */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_line(gs, 9, 9, 9, 9, -3, RED), GFX_OK);
    assert_int_equal(count_px(gs, 8), 0);
}

static void short_runs_off_the_screen_clamp_onto_the_edge(void **state)
{
    gfx_state *gs = *state;
    /* (-10, 3) to (2, 5): x-major, m(i) = floor((4i + 12) / 24): rows 3 for
     * i 0..2, 4 for i 3..8, 5 for i 9..12. Row 3's run x -10..-8 and row
     * 4's run -7..-2 are rectangles that clamp to (0, 3) and (0, 4); row 5
     * is x -1..2, drawn as one run clamped to 0..2. */
    assert_int_equal(gfx_line(gs, -10, 3, 2, 5, 1, RED), GFX_OK);
    assert_int_equal(px(gs, 0, 3), 8);
    assert_int_equal(px(gs, 0, 4), 8);
    for (int x = 0; x <= 2; x++)
        assert_int_equal(px(gs, x, 5), 8);
    assert_int_equal(count_px(gs, 8), 5);
    /* a 45-degree line off the screen is single pixels, which clip */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_line(gs, -20, -20, -1, -1, 1, RED), GFX_OK);
    assert_int_equal(count_px(gs, 8), 0);
}

static void lines_with_extreme_coordinates_clip_and_finish(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_line(gs, INT_MIN, 10, INT_MAX, 10, 1, RED), GFX_OK);
    for (int x = 0; x < 320; x++)
        assert_int_equal(px(gs, x, 10), 8);
    assert_int_equal(count_px(gs, 8), 320);
    gfx_cls(gs, 0);
    /* the full int range in floats: coarse (2^31 has 256-pixel float
     * steps) but finite and quick */
    assert_int_equal(gfx_line(gs, INT_MIN, INT_MIN, INT_MAX, INT_MAX, -100,
                              RED), GFX_OK);
    assert_int_equal(gfx_line(gs, INT_MAX, INT_MIN, INT_MIN, INT_MAX, 100,
                              RED), GFX_OK);
    assert_int_equal(gfx_line(gs, 0, INT_MAX, 0, INT_MAX - 5, 100, RED),
                     GFX_OK);
    assert_int_equal(gfx_line(gs, INT_MAX, 0, INT_MAX - 9, 0, 100, RED),
                     GFX_OK);
    gfx_cls(gs, 0);
    /* a shallow line from far off: row 0 holds x up to -5e8 - 1, row 1
     * -5e8 .. 5e8 - 1 (first(k) = ceil((2k - 1) * 2e9 / 4)), row 2 the
     * rest; rows 0 and 2 are off to the sides and clamp onto (0, 0) and
     * (319, 2) */
    assert_int_equal(gfx_line(gs, -1000000000, 0, 1000000000, 2, 1, RED),
                     GFX_OK);
    for (int x = 0; x < 320; x++)
        assert_int_equal(px(gs, x, 1), 8);
    assert_int_equal(px(gs, 0, 0), 8);
    assert_int_equal(px(gs, 319, 2), 8);
    assert_int_equal(count_px(gs, 8), 322);
}

static void box_outline_inside_the_rectangle(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_box(gs, 10, 10, 5, 4, 1, RED, -1), GFX_OK);
    for (int x = 10; x <= 14; x++)
        assert_true(px(gs, x, 10) == 8 && px(gs, x, 13) == 8);
    for (int y = 10; y <= 13; y++)
        assert_true(px(gs, 10, y) == 8 && px(gs, 14, y) == 8);
    assert_int_equal(px(gs, 11, 11), 0);
    assert_int_equal(count_px(gs, 8), 14);
    /* negative sizes draw left of / above the corner */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_box(gs, 14, 13, -5, -4, 1, RED, -1), GFX_OK);
    for (int x = 10; x <= 14; x++)
        assert_true(px(gs, x, 10) == 8 && px(gs, x, 13) == 8);
    assert_int_equal(count_px(gs, 8), 14);
    /* fill inside a 2-pixel outline */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_box(gs, 0, 0, 6, 6, 2, RED, 0x00FF00), GFX_OK);
    assert_int_equal(count_px(gs, 8), 36 - 4);
    assert_int_equal(count_px(gs, 6), 4);
    assert_int_equal(px(gs, 2, 2), 6);
    assert_int_equal(px(gs, 3, 3), 6);
    assert_int_equal(px(gs, 1, 4), 8);
}

static void box_width_is_limited_and_thin_boxes_need_a_fill(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_box(gs, 5, 5, 1, 10, 1, RED, -1), GFX_OK);
    assert_int_equal(count_px(gs, 8), 0); /* lw limited to w - 1 = 0 */
    assert_int_equal(gfx_box(gs, 5, 5, 1, 10, 1, RED, WHITE), GFX_OK);
    assert_int_equal(count_px(gs, 15), 10);
    gfx_cls(gs, 0);
    /* lw is limited to 2 (x 5..9, y 5..7): the sides cover everything,
     * then the fill's crossed corners (7, 7)-(7, 5) are swapped and fill
     * column 7 */
    assert_int_equal(gfx_box(gs, 5, 5, 5, 3, 100, RED, WHITE), GFX_OK);
    assert_int_equal(count_px(gs, 8), 12);
    assert_int_equal(count_px(gs, 15), 3);
    assert_int_equal(px(gs, 7, 6), 15);
    gfx_cls(gs, 0);
    assert_int_equal(gfx_box(gs, 5, 5, 0, 3, 1, RED, WHITE), GFX_OK);
    assert_int_equal(gfx_box(gs, 5, 5, 3, 0, 1, RED, WHITE), GFX_OK);
    assert_int_equal(count_px(gs, 15), 0);
    assert_int_equal(gfx_box(gs, 5, 5, 3, 3, 101, RED, WHITE), GFX_ERR_RANGE);
    assert_int_equal(gfx_box(gs, 5, 5, 3, 3, -1, RED, WHITE), GFX_ERR_RANGE);
    gfx_cls(gs, 0);
    assert_int_equal(gfx_box(gs, 0, 0, 3, 3, 0, RED, WHITE), GFX_OK);
    assert_int_equal(count_px(gs, 15), 9); /* no outline: all fill */
}

static void boxes_clip_at_all_four_edges(void **state)
{
    gfx_state *gs = *state;
    /* 10 x 10 boxes centred on each edge: half of each is visible */
    assert_int_equal(gfx_box(gs, -5, 100, 10, 10, 0, 0, RED), GFX_OK);
    assert_int_equal(gfx_box(gs, 315, 100, 10, 10, 0, 0, RED), GFX_OK);
    assert_int_equal(gfx_box(gs, 100, -5, 10, 10, 0, 0, RED), GFX_OK);
    assert_int_equal(gfx_box(gs, 100, 235, 10, 10, 0, 0, RED), GFX_OK);
    assert_int_equal(count_px(gs, 8), 4 * 50);
    assert_int_equal(px(gs, 0, 100), 8);
    assert_int_equal(px(gs, 319, 109), 8);
    assert_int_equal(px(gs, 109, 0), 8);
    assert_int_equal(px(gs, 100, 239), 8);
    gfx_cls(gs, 0);
    assert_int_equal(gfx_box(gs, INT_MIN, INT_MIN, INT_MAX, INT_MAX, 100, RED,
                             WHITE), GFX_OK);
    assert_int_equal(gfx_box(gs, INT_MAX, INT_MAX, INT_MIN, INT_MIN, 100, RED,
                             WHITE), GFX_OK);
    /* the second box spans -1..INT_MAX: the outline covers the screen's
     * top-left region only as far as 100 pixels in */
    assert_int_equal(px(gs, 50, 50), 8);
    assert_int_equal(px(gs, 200, 200), 15);
}

static void odd_coordinates_and_widths_pack_nibbles(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_box(gs, 1, 0, 3, 1, 0, 0, RED), GFX_OK);
    const uint8_t *row = gs->buf[GFX_BUF_N];
    assert_int_equal(row[0], 0x80);
    assert_int_equal(row[1], 0x88);
    assert_int_equal(row[2], 0x00);
    assert_int_equal(gfx_box(gs, 4, 1, 7, 1, 0, 0, WHITE), GFX_OK);
    row += 160;
    assert_int_equal(row[1], 0x00);
    assert_int_equal(row[2], 0xFF);
    assert_int_equal(row[4], 0xFF);
    assert_int_equal(row[5], 0x0F);
    assert_int_equal(row[6], 0x00);
}

static int circle_pixel(const gfx_state *gs, int cx, int cy, int dx, int dy)
{
    return px(gs, cx + dx, cy + dy);
}

static void circle_small_ring_and_fill_are_exact(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_circle(gs, 50, 50, 2, 1, 1.0, RED, WHITE), GFX_OK);
    /* rows -2..2 of the ring: [-1,1] / +-2 / +-2 / +-2 / [-1,1] */
    const char *want[5] = {".RRR.", "RWWWR", "RWWWR", "RWWWR", ".RRR."};
    for (int dy = -2; dy <= 2; dy++)
        for (int dx = -2; dx <= 2; dx++) {
            char c = want[dy + 2][dx + 2];
            int v = circle_pixel(gs, 50, 50, dx, dy);
            assert_int_equal(v, c == 'R' ? 8 : c == 'W' ? 15 : 0);
        }
    assert_int_equal(count_px(gs, 8), 12);
    assert_int_equal(count_px(gs, 15), 9);
    /* radius 0 or less: the firmware's loops need radius > 0 */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_circle(gs, 10, 10, 0, 1, 1.0, RED, WHITE), GFX_OK);
    assert_int_equal(gfx_circle(gs, 10, 10, -1, 1, 1.0, RED, -1), GFX_OK);
    assert_int_equal(count_px(gs, 8) + count_px(gs, 15), 0);
    /* ... except a ring (width 2+), whose outer step (0, 0) lights the
     * centre */
    assert_int_equal(gfx_circle(gs, 10, 10, 0, 3, 1.0, RED, -1), GFX_OK);
    assert_int_equal(px(gs, 10, 10), 8);
    assert_int_equal(count_px(gs, 8), 1);
}

static void circles_are_symmetric_in_both_axes_and_the_diagonal(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_circle(gs, 100, 100, 37, 3, 1.0, RED, -1), GFX_OK);
    long n = 0;
    for (int dy = -40; dy <= 40; dy++)
        for (int dx = -40; dx <= 40; dx++) {
            int v = circle_pixel(gs, 100, 100, dx, dy);
            assert_int_equal(v, circle_pixel(gs, 100, 100, -dx, dy));
            assert_int_equal(v, circle_pixel(gs, 100, 100, dx, -dy));
            assert_int_equal(v, circle_pixel(gs, 100, 100, dy, dx));
            n += v == 8;
        }
    assert_true(n > 0);
    assert_int_equal(circle_pixel(gs, 100, 100, 37, 0), 8);
    assert_int_equal(circle_pixel(gs, 100, 100, 35, 0), 8);
    assert_int_equal(circle_pixel(gs, 100, 100, 34, 0), 0);
    assert_int_equal(circle_pixel(gs, 100, 100, 38, 0), 0);
    assert_int_equal(circle_pixel(gs, 100, 100, 0, -37), 8);
    /* an ellipse half as wide: x is scaled by (37 * 512) >> 10 = 18 */
    gfx_cls(gs, 0);
    assert_int_equal(gfx_circle(gs, 100, 100, 37, 1, 0.5, RED, -1), GFX_OK);
    assert_int_equal(circle_pixel(gs, 100, 100, 18, 0), 8);
    assert_int_equal(circle_pixel(gs, 100, 100, 19, 0), 0);
    assert_int_equal(circle_pixel(gs, 100, 100, -18, 0), 8);
    assert_int_equal(circle_pixel(gs, 100, 100, 0, 37), 8);
    assert_int_equal(gfx_circle(gs, 1, 1, 5, 1, NAN, RED, -1), GFX_ERR_RANGE);
    /* a negative aspect draws (mirrored, the same set of pixels) */
    assert_int_equal(gfx_circle(gs, 1, 1, 5, 1, -1.0, RED, -1), GFX_OK);
    assert_int_equal(gfx_circle(gs, 1, 1, 5, 101, 1.0, RED, -1), GFX_ERR_RANGE);
}

static void circles_clip_at_the_edges_and_survive_huge_values(void **state)
{
    gfx_state *gs = *state;
    assert_int_equal(gfx_circle(gs, 0, 0, 10, 100, 1.0, RED, -1), GFX_OK);
    long quarter = count_px(gs, 8);
    gfx_cls(gs, 0);
    assert_int_equal(gfx_circle(gs, 319, 239, 10, 100, 1.0, RED, -1), GFX_OK);
    assert_int_equal(count_px(gs, 8), quarter);
    assert_int_equal(gfx_circle(gs, INT_MAX, INT_MIN, INT_MAX, 100, 1e300,
                                RED, WHITE), GFX_OK);
    assert_int_equal(gfx_circle(gs, 160, 120, INT_MAX, 1, 1.0, RED, WHITE),
                     GFX_OK);
    assert_int_equal(count_px(gs, 15), 320L * 240); /* all inside the fill */
}

static void drawing_in_mode_1_sets_bits(void **state)
{
    (void)state;
    gfx_state gs;
    assert_int_equal(gfx_init(&gs, NULL), GFX_OK);
    assert_int_equal(gfx_box(&gs, 3, 0, 10, 1, 0, 0, RED), GFX_OK);
    assert_int_equal(gs.buf[GFX_BUF_N][0], 0xF8);
    assert_int_equal(gs.buf[GFX_BUF_N][1], 0x1F);
    assert_int_equal(gs.buf[GFX_BUF_N][2], 0x00);
    /* CLS of the MODE 1 display clears every pixel and colours the tiles:
     * the COLOUR foreground (white) on the CLS colour */
    gfx_cls(&gs, RED);
    assert_int_equal(count_px(&gs, 0), 640L * 480);
    assert_int_equal(gs.tile_fg[0], 15);
    assert_int_equal(gs.tile_bg[79 * 40 - 1], 8);
    uint32_t rgb = 0;
    assert_int_equal(gfx_pixel_get(&gs, 639, 479, &rgb), GFX_OK);
    assert_int_equal(rgb, 0xFF0000);
    /* in a framebuffer it is a rectangle: set, as the colour is not 0 */
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_F), GFX_OK);
    gfx_cls(&gs, 0x7F0000); /* RGB121 index 0, but not 0 */
    assert_int_equal(count_px(&gs, 1), 640L * 480);
    gfx_free(&gs);
}

int main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
    const struct CMUnitTest tests[] = {
        T(pixel_packs_even_x_low_and_odd_x_high),
        T(line_includes_both_endpoints_and_rounds_halves_up),
        T(line_widths_follow_the_horizontal_vertical_rules),
        T(short_runs_off_the_screen_clamp_onto_the_edge),
        T(lines_with_extreme_coordinates_clip_and_finish),
        T(box_outline_inside_the_rectangle),
        T(box_width_is_limited_and_thin_boxes_need_a_fill),
        T(boxes_clip_at_all_four_edges),
        T(odd_coordinates_and_widths_pack_nibbles),
        T(circle_small_ring_and_fill_are_exact),
        T(circles_are_symmetric_in_both_axes_and_the_diagonal),
        T(circles_clip_at_the_edges_and_survive_huge_values),
        cmocka_unit_test(drawing_in_mode_1_sets_bits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
