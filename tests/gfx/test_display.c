/* Modes, FRAMEBUFFER CREATE/LAYER/WRITE/COPY/CLOSE, compositing, CLS on
 * layers, BLIT FRAMEBUFFER, the engine view and the drawn-on flag. */
#include "helpers.h"

#include <string.h>

static void boot_mode_is_1_bit_640_by_480_with_font_1(void **state)
{
    (void)state;
    gfx_state gs;
    assert_int_equal(gfx_init(&gs, NULL), GFX_OK);
    assert_int_equal(gs.mode, 1);
    assert_int_equal(gs.hres, 640);
    assert_int_equal(gs.vres, 480);
    assert_int_equal(gs.bpp, 1);
    assert_int_equal(gs.bytes, 640 / 8 * 480);
    assert_int_equal(gs.font, 1);
    gfx_free(&gs);
    gfx_free(&gs);
}

static void mode_resets_buffers_colours_cursor_and_font(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    assert_int_equal(gs.hres, 320);
    assert_int_equal(gs.bytes, 38400);
    assert_int_equal(gs.font, 7);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_layer(&gs, false, 3), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_F), GFX_OK);
    gfx_colour(&gs, 0xFF0000, true, 0x0000FF);
    assert_int_equal(gfx_font(&gs, 1, 2), GFX_OK);
    gfx_print_at(&gs, 17, 9);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_N), GFX_OK);
    gfx_cls(&gs, 0xFFFFFF);
    assert_int_equal(gfx_mode(&gs, 3), GFX_OK);
    assert_null(gs.buf[GFX_BUF_F]);
    assert_null(gs.buf[GFX_BUF_L]);
    assert_int_equal(gs.target, GFX_BUF_N);
    assert_int_equal(gs.fg, 0xFFFFFF);
    assert_int_equal(gs.bg, 0);
    assert_int_equal(gs.font, 1);
    assert_int_equal(gs.font_scale, 1);
    assert_int_equal(gs.cursor_x, 0);
    assert_int_equal(gs.cursor_y, 0);
    assert_int_equal(gs.hres, 640);
    assert_int_equal(gs.bpp, 4);
    assert_int_equal(count_px(&gs, 0), 640L * 480);
    gfx_free(&gs);
}

static void mode_outside_1_to_3_is_refused_and_changes_nothing(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    gfx_cls(&gs, 0xFF0000);
    assert_int_equal(gfx_mode(&gs, 0), GFX_ERR_MODE);
    assert_int_equal(gfx_mode(&gs, 4), GFX_ERR_MODE);
    assert_int_equal(gs.mode, 2);
    assert_int_equal(px(&gs, 5, 5), 8);
    gfx_free(&gs);
}

static void mode_without_memory_keeps_the_old_display(void **state)
{
    (void)state;
    fail_alloc fa = {-1, 0};
    ray_alloc mem = {fa_alloc, fa_release, &fa};
    gfx_state gs;
    assert_int_equal(gfx_init(&gs, &mem), GFX_OK);
    assert_int_equal(gfx_mode(&gs, 2), GFX_OK);
    gfx_cls(&gs, 0x00FF00);
    fa.left = 0;
    assert_int_equal(gfx_mode(&gs, 3), GFX_ERR_NO_MEMORY);
    assert_int_equal(gs.mode, 2);
    assert_int_equal(px(&gs, 0, 0), 6);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_ERR_NO_MEMORY);
    assert_null(gs.buf[GFX_BUF_F]);
    assert_int_equal(gfx_fb_layer(&gs, true, 0), GFX_ERR_NO_MEMORY);
    gfx_free(&gs);
    assert_int_equal(fa.live, 0);
    fa.left = 0;
    assert_int_equal(gfx_init(&gs, &mem), GFX_ERR_NO_MEMORY);
    gfx_free(&gs);
}

static void create_twice_and_write_to_missing_buffers_fail(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_F), GFX_ERR_NO_F);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_L), GFX_ERR_NO_L);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_T), GFX_ERR_NO_T);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_2), GFX_ERR_NO_2);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_N), GFX_OK);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_ERR_FB_EXISTS);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_2), GFX_OK);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_2), GFX_ERR_FB2_EXISTS);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_L), GFX_ERR_BAD_BUFFER);
    assert_int_equal(gfx_fb_layer(&gs, false, 0), GFX_OK);
    assert_int_equal(gfx_fb_layer(&gs, false, 0), GFX_ERR_FB_EXISTS);
    assert_int_equal(gfx_fb_layer(&gs, true, 16), GFX_ERR_RANGE);
    assert_int_equal(gfx_fb_layer(&gs, true, -1), GFX_ERR_RANGE);
    assert_int_equal(gfx_fb_layer(&gs, true, 15), GFX_OK);
    assert_int_equal(gfx_fb_layer(&gs, true, 15), GFX_ERR_FB_EXISTS);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_T), GFX_OK);
    assert_int_equal(px(&gs, 100, 100), 15); /* filled with its colour */
    gfx_buf b;
    assert_int_equal(gfx_buf_from_char('f', &b), GFX_OK);
    assert_int_equal(b, GFX_BUF_F);
    assert_int_equal(gfx_buf_from_char('2', &b), GFX_OK);
    assert_int_equal(b, GFX_BUF_2);
    assert_int_equal(gfx_buf_from_char('X', &b), GFX_ERR_BAD_BUFFER);
    gfx_free(&gs);
}

static void copy_of_a_missing_buffer_uses_n_and_same_memory_fails(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    bool to_n = true;
    assert_int_equal(gfx_fb_copy(&gs, GFX_BUF_F, GFX_BUF_N, &to_n),
                     GFX_ERR_SAME_BUFFER);
    assert_false(to_n);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_F), GFX_OK);
    gfx_cls(&gs, 0xFF0000);
    /* no layer: F, L silently copies F onto the display */
    assert_int_equal(gfx_fb_copy(&gs, GFX_BUF_F, GFX_BUF_L, &to_n), GFX_OK);
    assert_true(to_n);
    assert_int_equal(buf_px(&gs, GFX_BUF_N, 319, 239), 8);
    assert_int_equal(gs.copies_to_n, 1);
    assert_int_equal(gs.target, GFX_BUF_F); /* unchanged */
    assert_int_equal(gfx_fb_copy(&gs, GFX_BUF_N, GFX_BUF_F, &to_n), GFX_OK);
    assert_false(to_n);
    assert_int_equal(gs.copies_to_n, 1);
    assert_int_equal(gfx_fb_copy(&gs, GFX_BUF_F, GFX_BUF_F, NULL),
                     GFX_ERR_SAME_BUFFER);
    gfx_free(&gs);
}

static void close_frees_the_named_buffer_and_reverts_the_target(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_layer(&gs, false, 0), GFX_OK);
    assert_int_equal(gfx_fb_layer(&gs, true, 0), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_L), GFX_OK);
    /* the documented meaning, not the firmware's L/T swap */
    assert_int_equal(gfx_fb_close(&gs, GFX_BUF_L), GFX_OK);
    assert_null(gs.buf[GFX_BUF_L]);
    assert_non_null(gs.buf[GFX_BUF_T]);
    assert_int_equal(gs.target, GFX_BUF_N);
    assert_int_equal(gfx_fb_close(&gs, GFX_BUF_L), GFX_OK); /* no error */
    assert_int_equal(gfx_fb_close(&gs, GFX_BUF_N), GFX_ERR_BAD_BUFFER);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_close(&gs, GFX_BUF_T), GFX_OK);
    assert_int_equal(gs.target, GFX_BUF_F);
    gfx_fb_close_all(&gs);
    assert_null(gs.buf[GFX_BUF_F]);
    assert_int_equal(gs.target, GFX_BUF_N);
    gfx_free(&gs);
}

static void composite_shows_t_over_l_over_n_by_transparent_index(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    gfx_cls(&gs, 0x0000FF); /* N blue (1) */
    assert_int_equal(gfx_fb_layer(&gs, false, 5), GFX_OK);
    assert_int_equal(gfx_fb_layer(&gs, true, 9), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_L), GFX_OK);
    gfx_pixel(&gs, 10, 0, 0xFF0000); /* L red at (10,0) and (11,0) */
    gfx_pixel(&gs, 11, 0, 0xFF0000);
    gfx_pixel(&gs, 13, 0, 0x000000); /* black is opaque on a layer */
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_T), GFX_OK);
    gfx_pixel(&gs, 11, 0, 0x00FF00); /* T green over L at x = 11 */
    gfx_pixel(&gs, 12, 0, 0xFFFF00);
    uint8_t *out = malloc(gfx_composite_bytes(&gs));
    assert_non_null(out);
    gfx_composite(&gs, out);
    assert_int_equal(out[4] & 15, 1);   /* x 8: N */
    assert_int_equal(out[5] & 15, 8);   /* x 10: L */
    assert_int_equal(out[5] >> 4, 6);   /* x 11: T */
    assert_int_equal(out[6] & 15, 14);  /* x 12: T */
    assert_int_equal(out[6] >> 4, 0);   /* x 13: L black */
    assert_int_equal(out[7] & 15, 1);
    /* N itself is untouched: COPY does not merge layers */
    assert_int_equal(buf_px(&gs, GFX_BUF_N, 11, 0), 1);
    free(out);
    gfx_free(&gs);
}

static void composite_in_mode_1_expands_bits_to_white(void **state)
{
    (void)state;
    gfx_state gs;
    assert_int_equal(gfx_init(&gs, NULL), GFX_OK);
    gfx_pixel(&gs, 3, 0, 0x0000FF);  /* any colour but 0 sets the bit, */
    gfx_pixel(&gs, 4, 0, 0x000001);  /* even one of RGB121 index 0 */
    gfx_pixel(&gs, 639, 479, 0xFF0000);
    assert_int_equal(gs.buf[GFX_BUF_N][0], 1 << 3 | 1 << 4);
    uint8_t *out = malloc(gfx_composite_bytes(&gs));
    assert_non_null(out);
    gfx_composite(&gs, out);
    assert_int_equal(out[1], 0xF0);
    assert_int_equal(out[2], 0x0F); /* x 4 set, shown in its tile's white */
    assert_int_equal(out[320 * 480 - 1], 0xF0);
    uint32_t rgb;
    assert_int_equal(gfx_pixel_get(&gs, 3, 0, &rgb), GFX_OK);
    assert_int_equal(rgb, 0xFFFFFF);
    ray_fb fb;
    assert_int_equal(gfx_target_view(&gs, &fb), GFX_ERR_MONO);
    free(out);
    gfx_free(&gs);
}

static void cls_on_a_layer_uses_its_transparent_colour(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    gfx_colour(&gs, 0xFFFFFF, true, 0xFF0000);
    gfx_cls(&gs, -1);
    assert_int_equal(px(&gs, 0, 0), 8); /* background */
    assert_int_equal(gfx_fb_layer(&gs, false, 7), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_L), GFX_OK);
    gfx_cls(&gs, 0x00FF00);
    assert_int_equal(px(&gs, 3, 3), 6);
    gfx_print_at(&gs, 40, 40);
    gfx_cls(&gs, -1);
    assert_int_equal(px(&gs, 3, 3), 7);
    assert_int_equal(count_px(&gs, 7), 320L * 240);
    assert_int_equal(gs.cursor_x, 0);
    assert_int_equal(gs.cursor_y, 0);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_F), GFX_OK);
    gfx_cls(&gs, -1);
    assert_int_equal(px(&gs, 3, 3), 8); /* F is not a layer */
    gfx_cls(&gs, 15);                   /* the trap: black */
    assert_int_equal(count_px(&gs, 0), 320L * 240);
    gfx_free(&gs);
}

static void blit_copies_clips_and_skips_the_transparent_index(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_F), GFX_OK);
    /* 3 x 2 source at (1,1): R G B / K R G (K = black) */
    gfx_pixel(&gs, 1, 1, 0xFF0000);
    gfx_pixel(&gs, 2, 1, 0x00FF00);
    gfx_pixel(&gs, 3, 1, 0x0000FF);
    gfx_pixel(&gs, 2, 2, 0xFF0000);
    gfx_pixel(&gs, 3, 2, 0x00FF00);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_N), GFX_OK);
    gfx_cls(&gs, 0xFFFFFF);
    assert_int_equal(gfx_blit(&gs, GFX_BUF_F, GFX_BUF_N, 1, 1, 10, 20, 3, 2, 0),
                     GFX_OK);
    assert_int_equal(px(&gs, 10, 20), 8);
    assert_int_equal(px(&gs, 11, 20), 6);
    assert_int_equal(px(&gs, 12, 20), 1);
    assert_int_equal(px(&gs, 10, 21), 15); /* black skipped */
    assert_int_equal(px(&gs, 11, 21), 8);
    assert_int_equal(px(&gs, 13, 20), 15);
    /* without a skip colour black is copied */
    assert_int_equal(gfx_blit(&gs, GFX_BUF_F, GFX_BUF_N, 1, 1, 10, 20, 3, 2, -1),
                     GFX_OK);
    assert_int_equal(px(&gs, 10, 21), 0);
    /* clipped at the left and top edges of the destination */
    gfx_cls(&gs, 0xFFFFFF);
    assert_int_equal(gfx_blit(&gs, GFX_BUF_F, GFX_BUF_N, 1, 1, -1, -1, 3, 2, -1),
                     GFX_OK);
    assert_int_equal(px(&gs, 0, 0), 8); /* source (2,2) lands on (0,0) */
    assert_int_equal(count_px(&gs, 15), 320L * 240 - 2);
    /* clipped at the source's edges; huge sizes are fine */
    assert_int_equal(gfx_blit(&gs, GFX_BUF_F, GFX_BUF_N, 318, 238, 0, 0,
                              2147483647, 2147483647, -1), GFX_OK);
    assert_int_equal(gfx_blit(&gs, GFX_BUF_F, GFX_BUF_N, -2147483647 - 1, 0,
                              2147483647, 0, 2147483647, 5, -1), GFX_OK);
    assert_int_equal(gfx_blit(&gs, GFX_BUF_F, GFX_BUF_N, 0, 0, 0, 0, 0, 5, -1),
                     GFX_OK);
    assert_int_equal(gfx_blit(&gs, GFX_BUF_F, GFX_BUF_N, 0, 0, 0, 0, 1, 1, 16),
                     GFX_ERR_RANGE);
    gfx_free(&gs);
}

static void blit_within_one_buffer_handles_overlap(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    for (int x = 0; x < 8; x++)
        gfx_pixel(&gs, x, 0, (int32_t)gfx_palette_nominal[x + 1]);
    assert_int_equal(gfx_blit(&gs, GFX_BUF_N, GFX_BUF_N, 0, 0, 2, 0, 8, 1, -1),
                     GFX_OK);
    for (int x = 0; x < 8; x++)
        assert_int_equal(px(&gs, x + 2, 0), x + 1);
    assert_int_equal(gfx_blit(&gs, GFX_BUF_N, GFX_BUF_N, 2, 0, 0, 0, 8, 1, -1),
                     GFX_OK);
    for (int x = 0; x < 8; x++)
        assert_int_equal(px(&gs, x, 0), x + 1);
    /* downward overlap */
    assert_int_equal(gfx_blit(&gs, GFX_BUF_N, GFX_BUF_N, 0, 0, 0, 1, 8, 3, -1),
                     GFX_OK);
    for (int x = 0; x < 8; x++)
        assert_int_equal(px(&gs, x, 1), x + 1);
    gfx_free(&gs);
}

/* Writes index v at (x, y) of buffer b directly (the test's own packing). */
static void buf_set(gfx_state *gs, gfx_buf b, int x, int y, int v)
{
    uint8_t *c = gs->buf[b] + (size_t)y * (size_t)gs->stride + (x >> 1);
    *c = (x & 1) ? (uint8_t)((*c & 0x0F) | (v << 4)) : (uint8_t)((*c & 0xF0) | v);
}

/* The whole-row copy (no skip colour) against a pixel-by-pixel model:
 * both parities of source and destination x, odd and even widths, clipped
 * at every edge, and within one buffer up and down. */
static void blit_rows_match_a_pixel_by_pixel_copy(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    static uint8_t want[240][320], src[240][320];
    const int cases[][6] = {
        {0, 0, 0, 0, 320, 240}, {1, 3, 1, 5, 17, 9},  {2, 3, 1, 5, 16, 9},
        {1, 2, 4, 7, 1, 4},     {3, 0, 6, 1, 2, 3},   {0, 0, 300, 230, 40, 40},
        {-5, -3, 7, 9, 20, 11}, {10, 10, -3, -4, 9, 7}, {5, 6, 5, 9, 30, 50},
        {5, 9, 6, 6, 31, 50},
    };
    for (int c = 0; c < (int)(sizeof cases / sizeof cases[0]); c++) {
        for (int same = 0; same < 2; same++) {
            gfx_buf from = same ? GFX_BUF_N : GFX_BUF_F;
            for (int y = 0; y < 240; y++)
                for (int x = 0; x < 320; x++) {
                    src[y][x] = (uint8_t)((x * 7 + y * 3 + c) & 15);
                    buf_set(&gs, GFX_BUF_F, x, y, src[y][x]);
                    int n = same ? src[y][x] : (x + 2 * y) & 15;
                    buf_set(&gs, GFX_BUF_N, x, y, n);
                    want[y][x] = (uint8_t)n;
                }
            const int *k = cases[c];
            for (int j = 0; j < k[5]; j++)
                for (int i = 0; i < k[4]; i++) {
                    int sx = k[0] + i, sy = k[1] + j, dx = k[2] + i, dy = k[3] + j;
                    if (sx >= 0 && sy >= 0 && sx < 320 && sy < 240 && dx >= 0 &&
                        dy >= 0 && dx < 320 && dy < 240)
                        want[dy][dx] = src[sy][sx];
                }
            assert_int_equal(gfx_blit(&gs, from, GFX_BUF_N, k[0], k[1], k[2], k[3],
                                      k[4], k[5], -1), GFX_OK);
            for (int y = 0; y < 240; y++)
                for (int x = 0; x < 320; x++)
                    if (buf_px(&gs, GFX_BUF_N, x, y) != want[y][x])
                        fail_msg("case %d%s: (%d, %d) is %d, expected %d", c,
                                 same ? " within N" : "", x, y,
                                 buf_px(&gs, GFX_BUF_N, x, y), want[y][x]);
        }
    }
    gfx_free(&gs);
}

/* The same in the HDMI edition's 8-bit MODE 5 and 16-bit MODE 4, where
 * a row copy is one memmove of bpp / 8 bytes a pixel. */
static void blit_rows_in_8_and_16_bit_modes(void **state)
{
    (void)state;
    for (int mode = 4; mode <= 5; mode++) {
        gfx_state gs;
        assert_int_equal(gfx_init(&gs, NULL), GFX_OK);
        assert_int_equal(gfx_configure(&gs, GFX_ED_HDMI, 640, 480), GFX_OK);
        assert_int_equal(gfx_mode(&gs, mode), GFX_OK);
        assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
        int bp = gs.bpp / 8, w = gs.hres, h = gs.vres;
        assert_true(bp == 1 || bp == 2);
        for (int y = 0; y < h; y++)
            for (int i = 0; i < w * bp; i++) {
                gs.buf[GFX_BUF_F][(size_t)y * (size_t)gs.stride + (size_t)i] =
                    (uint8_t)(i * 5 + y * 11 + 1);
                gs.buf[GFX_BUF_N][(size_t)y * (size_t)gs.stride + (size_t)i] = 0xA5;
            }
        /* 7 x 5 from (3, 2) to (w - 4, 10): clipped to 4 columns */
        assert_int_equal(gfx_blit(&gs, GFX_BUF_F, GFX_BUF_N, 3, 2, w - 4, 10, 7, 5, -1),
                         GFX_OK);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                for (int k = 0; k < bp; k++) {
                    bool in = x >= w - 4 && y >= 10 && y < 15;
                    int sx = x - (w - 4) + 3, sy = y - 10 + 2;
                    uint8_t want = in ? (uint8_t)((sx * bp + k) * 5 + sy * 11 + 1) : 0xA5;
                    uint8_t got = gs.buf[GFX_BUF_N][(size_t)y * (size_t)gs.stride +
                                                    (size_t)(x * bp + k)];
                    if (got != want)
                        fail_msg("MODE %d (%d, %d) byte %d: %d, expected %d", mode,
                                 x, y, k, got, want);
                }
        gfx_free(&gs);
    }
}

static void target_view_and_drawn_flag_follow_the_shown_buffers(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    assert_true(gfx_take_n_drawn(&gs)); /* MODE cleared the screen */
    assert_false(gfx_take_n_drawn(&gs));
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_F), GFX_OK);
    gfx_cls(&gs, 0xFF0000);
    gfx_pixel(&gs, 1, 1, 0xFFFFFF);
    ray_fb fb;
    assert_int_equal(gfx_target_view(&gs, &fb), GFX_OK);
    assert_ptr_equal(fb.pixels, gs.buf[GFX_BUF_F]);
    assert_int_equal(fb.width, 320);
    assert_int_equal(fb.height, 240);
    assert_int_equal(fb.stride, 160);
    assert_false(gfx_take_n_drawn(&gs)); /* F is not shown */
    assert_int_equal(gfx_fb_copy(&gs, GFX_BUF_F, GFX_BUF_N, NULL), GFX_OK);
    assert_true(gfx_take_n_drawn(&gs));
    assert_int_equal(gfx_fb_layer(&gs, false, 0), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_L), GFX_OK);
    gfx_pixel(&gs, 0, 0, 0xFFFFFF);
    assert_true(gfx_take_n_drawn(&gs)); /* a layer is shown */
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_N), GFX_OK);
    assert_int_equal(gfx_target_view(&gs, &fb), GFX_OK);
    assert_true(gfx_take_n_drawn(&gs));
    gfx_free(&gs);
}

static void status_texts_exist_for_every_status(void **state)
{
    (void)state;
    for (int s = 0; s < GFX_STATUS_COUNT; s++) {
        const char *t = gfx_status_text((gfx_status)s);
        assert_non_null(t);
        assert_true(strlen(t) > 1);
        assert_string_not_equal(t, "unknown status");
    }
    assert_string_equal(gfx_status_text(GFX_STATUS_COUNT), "unknown status");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(boot_mode_is_1_bit_640_by_480_with_font_1),
        cmocka_unit_test(blit_rows_match_a_pixel_by_pixel_copy),
        cmocka_unit_test(blit_rows_in_8_and_16_bit_modes),
        cmocka_unit_test(mode_resets_buffers_colours_cursor_and_font),
        cmocka_unit_test(mode_outside_1_to_3_is_refused_and_changes_nothing),
        cmocka_unit_test(mode_without_memory_keeps_the_old_display),
        cmocka_unit_test(create_twice_and_write_to_missing_buffers_fail),
        cmocka_unit_test(copy_of_a_missing_buffer_uses_n_and_same_memory_fails),
        cmocka_unit_test(close_frees_the_named_buffer_and_reverts_the_target),
        cmocka_unit_test(composite_shows_t_over_l_over_n_by_transparent_index),
        cmocka_unit_test(composite_in_mode_1_expands_bits_to_white),
        cmocka_unit_test(cls_on_a_layer_uses_its_transparent_colour),
        cmocka_unit_test(blit_copies_clips_and_skips_the_transparent_index),
        cmocka_unit_test(blit_within_one_buffer_handles_overlap),
        cmocka_unit_test(target_view_and_drawn_flag_follow_the_shown_buffers),
        cmocka_unit_test(status_texts_exist_for_every_status),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
