/* Full frames: RAY RENDER / RAY MINIMAP through the adapter into a 320x240
 * MODE 2 WriteBuf, byte for byte against the engine rendering the same scene
 * directly, over several poses, both map forms and odd-width sprites. */
#include "fixture.h"

#include <stdio.h>
#include <string.h>

#define W 320
#define H 240
#define FB_BYTES (W * H / 2)

static const char *const rows[] = {
    "1111111111111111",
    "1000000000000001",
    "1022000003300001",
    "1020000000300001",
    "10000G0000000001",
    "1000010000044401",
    "1555510000000401",
    "100000000A000401",
    "1000000000000001",
    "1077000000000V01",
    "1000000000000001",
    "1111111111111111",
};
#define MAP_W 16
#define MAP_H 12

static uint8_t direct_fb[FB_BYTES];

static int row_of(void *ctx, int row, const char **chars)
{
    (void)ctx;
    *chars = rows[row];
    return MAP_W;
}

/* Sprite 1 is 7 x 9 (odd width: rows continue mid-byte), sprite 2 is 8 x 8;
 * index 5 is transparent. */
static void load_sprites(void)
{
    uint8_t a[7 * 9], b[8 * 8];
    for (int i = 0; i < 7 * 9; i++)
        a[i] = (uint8_t)((i * 7 + i / 7) % 16);
    for (int i = 0; i < 8 * 8; i++)
        b[i] = (uint8_t)(((i % 8) + (i / 8)) % 2 ? 9 : 5);
    fixture_sprite(1, 7, 9, a);
    fixture_sprite(2, 8, 8, b);
    sprite_transparent = 5;
}

static void adapter_scene(void)
{
    standin_str_array("world$", rows, MAP_H, MAP_W);
    CMD_OK("MAP %d, %d, world$()", MAP_W, MAP_H);
    CMD_OK("COLOUR 12, 3, 8, 1, 1, 3");
    CMD_OK("DEFINE 1, 8, 10, 3");
    CMD_OK("DEFINE \"A\", 1, 3, 6, 1");
    CMD_OK("DOOR 5, 4, 0.4");
    CMD_OK("DOOR 9, 7, 0.7");
    CMD_OK("SPRITE 0, 1, 6.5, 3.5");
    CMD_OK("SPRITE 1, 2, 8.5, 8.5");
    CMD_OK("SPRITE 5, 1, 3.25, 8.75");
}

static void direct_scene(ray_state *st)
{
    ray_map_error err;
    direct_open(st);
    assert_int_equal(ray_map_rows(st, MAP_W, MAP_H, MAP_H, row_of, NULL, &err), RAY_OK);
    assert_int_equal(ray_colour_pattern(st, 12, 3, 8, 1, 1, 3), RAY_OK);
    assert_int_equal(ray_define(st, 1, 8, 10, 3, 0), RAY_OK);
    assert_int_equal(ray_define(st, 10, 1, 3, 6, 1), RAY_OK);
    assert_int_equal(ray_door_set(st, 5, 4, 0.4), RAY_OK);
    assert_int_equal(ray_door_set(st, 9, 7, 0.7), RAY_OK);
    ray_sprite_src src = direct_sprites(5);
    assert_int_equal(ray_sprite_set(st, 0, 1, 6.5, 3.5, &src), RAY_OK);
    assert_int_equal(ray_sprite_set(st, 1, 2, 8.5, 8.5, &src), RAY_OK);
    assert_int_equal(ray_sprite_set(st, 5, 1, 3.25, 8.75, &src), RAY_OK);
}

static void direct_render(ray_state *st)
{
    ray_fb fb = {direct_fb, W, H, W / 2};
    ray_sprite_src src = direct_sprites(5);
    memset(direct_fb, 0, sizeof direct_fb);
    assert_int_equal(ray_reserve_columns(st, W), RAY_OK);
    assert_int_equal(ray_render(st, &fb, &src), RAY_OK);
}

static int colours_in(const uint8_t *fb)
{
    int seen[16] = {0}, n = 0;
    for (int i = 0; i < FB_BYTES; i++) {
        seen[fb[i] & 15] = 1;
        seen[fb[i] >> 4] = 1;
    }
    for (int c = 0; c < 16; c++)
        n += seen[c];
    return n;
}

static void assert_same_frame(const char *what)
{
    if (memcmp(WriteBuf, direct_fb, FB_BYTES) != 0) {
        for (int i = 0; i < FB_BYTES; i++)
            if (WriteBuf[i] != direct_fb[i])
                fail_msg("%s: byte %d (x %d, y %d) is %02x, engine %02x", what, i,
                         (i % (W / 2)) * 2, i / (W / 2), WriteBuf[i], direct_fb[i]);
    }
}

static void render_matches_the_engine_byte_for_byte(void **state)
{
    (void)state;
    load_sprites();
    standin_display(W, H);
    adapter_scene();
    ray_state st;
    direct_scene(&st);
    static const double poses[][4] = {
        {2.5, 1.5, 30, 66}, {7.5, 4.5, 120, 60}, {12.5, 8.5, 200, 90},
        {3.5, 8.5, 350, 45}, {1.2, 10.8, 300, 170}, {8.0, 6.5, 90, 10},
    };
    for (size_t i = 0; i < sizeof poses / sizeof poses[0]; i++) {
        const double *p = poses[i];
        CMD_OK("CAMERA %.17g, %.17g, %.17g, %.17g", p[0], p[1], p[2], p[3]);
        memset(WriteBuf, 0, FB_BYTES);
        CMD_OK("RENDER");
        assert_int_equal(ray_camera(&st, p[0], p[1], p[2], true, p[3]), RAY_OK);
        direct_render(&st);
        char what[32];
        snprintf(what, sizeof what, "pose %zu", i);
        assert_same_frame(what);
        /* never a blank or single-phase frame: floor, ceiling and walls */
        assert_true(colours_in(WriteBuf) >= 4);
    }
    direct_close(&st);
}

static void minimap_matches_the_engine_byte_for_byte(void **state)
{
    (void)state;
    load_sprites();
    standin_display(W, H);
    adapter_scene();
    ray_state st;
    direct_scene(&st);
    CMD_OK("CAMERA 4.5, 2.5, 45, 66");
    assert_int_equal(ray_camera(&st, 4.5, 2.5, 45, true, 66), RAY_OK);
    CMD_OK("RENDER");
    CMD_OK("MINIMAP 2, 2, 64");
    CMD_OK("MINIMAP 250, 200, 100"); /* clipped at the right and bottom */
    direct_render(&st);
    ray_fb fb = {direct_fb, W, H, W / 2};
    assert_int_equal(ray_minimap(&st, &fb, 2, 2, 64), RAY_OK);
    assert_int_equal(ray_minimap(&st, &fb, 250, 200, 100), RAY_OK);
    assert_same_frame("minimap");
    direct_close(&st);
}

static void moves_turns_and_cells_keep_both_sides_in_step(void **state)
{
    (void)state;
    load_sprites();
    standin_display(W, H);
    adapter_scene();
    ray_state st;
    direct_scene(&st);
    CMD_OK("CAMERA 2.5, 4.5, 0");
    assert_int_equal(ray_camera(&st, 2.5, 4.5, 0, false, 0), RAY_OK);
    for (int step = 0; step < 12; step++) {
        CMD_OK("MOVE 0.35, %g", step % 3 ? 0.0 : -0.1);
        CMD_OK("TURN 7.5");
        assert_int_equal(ray_move(&st, 0.35, step % 3 ? 0.0 : -0.1), RAY_OK);
        assert_int_equal(ray_turn(&st, 7.5), RAY_OK);
        if (step == 6) {
            CMD_OK("CELL 4, 4, \"V\"");
            CMD_OK("DOOR CLOSE 5, 4");
            assert_int_equal(ray_cell_set(&st, 4, 4, 31), RAY_OK);
            assert_int_equal(ray_door_close(&st, 5, 4), RAY_OK);
        }
        CMD_OK("RENDER");
        direct_render(&st);
        assert_same_frame("walk");
    }
    direct_close(&st);
}

static void integer_and_string_maps_render_the_same_frame(void **state)
{
    (void)state;
    standin_display(W, H);
    int64_t cells[MAP_W * MAP_H];
    for (int y = 0; y < MAP_H; y++)
        for (int x = 0; x < MAP_W; x++) {
            char c = rows[y][x];
            cells[y * MAP_W + x] = c <= '9' ? c - '0' : c - 'A' + 10;
        }
    standin_int_array("world%", cells, MAP_W * MAP_H);
    CMD_OK("MAP %d, %d, world%%()", MAP_W, MAP_H);
    CMD_OK("CAMERA 7.5, 4.5, 160, 66");
    CMD_OK("COLOR 2, 5");
    CMD_OK("RENDER");
    static uint8_t from_ints[FB_BYTES];
    memcpy(from_ints, WriteBuf, FB_BYTES);

    standin_str_array("world$", rows, MAP_H, MAP_W);
    CMD_OK("MAP %d, %d, world$()", MAP_W, MAP_H);
    memset(WriteBuf, 0, FB_BYTES);
    CMD_OK("RENDER");
    assert_memory_equal(from_ints, WriteBuf, FB_BYTES);

    ray_state st;
    ray_map_error err;
    direct_open(&st);
    assert_int_equal(ray_map_cells(&st, MAP_W, MAP_H, cells, MAP_W * MAP_H, &err), RAY_OK);
    assert_int_equal(ray_camera(&st, 7.5, 4.5, 160, true, 66), RAY_OK);
    assert_int_equal(ray_colour(&st, 2, 5), RAY_OK);
    direct_render(&st);
    assert_same_frame("integer map");
    direct_close(&st);
}

static void sprites_are_read_at_render_time(void **state)
{
    (void)state;
    load_sprites();
    standin_display(W, H);
    adapter_scene();
    ray_state st;
    direct_scene(&st);
    CMD_OK("CAMERA 2.5, 3.5, 0, 66");
    assert_int_equal(ray_camera(&st, 2.5, 3.5, 0, true, 66), RAY_OK);
    /* a new image in buffer 1 and a new transparent colour after RAY SPRITE */
    uint8_t c[3 * 5];
    for (int i = 0; i < 3 * 5; i++)
        c[i] = (uint8_t)(i % 4);
    fixture_sprite(1, 3, 5, c);
    sprite_transparent = 0;
    CMD_OK("RENDER");
    ray_fb fb = {direct_fb, W, H, W / 2};
    ray_sprite_src src = direct_sprites(0);
    memset(direct_fb, 0, sizeof direct_fb);
    assert_int_equal(ray_reserve_columns(&st, W), RAY_OK);
    assert_int_equal(ray_render(&st, &fb, &src), RAY_OK);
    assert_same_frame("reloaded sprite");
    direct_close(&st);
}

#define T(name) cmocka_unit_test_setup_teardown(name, fixture_setup, fixture_teardown)

int main(void)
{
    const struct CMUnitTest tests[] = {
        T(render_matches_the_engine_byte_for_byte),
        T(minimap_matches_the_engine_byte_for_byte),
        T(moves_turns_and_cells_keep_both_sides_in_step),
        T(integer_and_string_maps_render_the_same_frame),
        T(sprites_are_read_at_render_time),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
