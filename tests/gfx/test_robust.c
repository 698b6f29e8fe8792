/* Seeded random abuse: every primitive with arbitrary ints, and the .spr
 * parser with mutated files. Under the sanitizer build any write outside a
 * buffer or undefined arithmetic fails the run; the checks here are that
 * nothing outside the target changes and that statuses stay in range. */
#include "helpers.h"

#include <limits.h>
#include <string.h>

#include "gfx_sprite.h"

static uint64_t rng = 0x9E3779B97F4A7C15ull;

static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)(rng >> 11);
}

/* Mostly small coordinates around the screen, sometimes extremes. */
static int coord(void)
{
    switch (next() % 8) {
    case 0: return INT_MIN;
    case 1: return INT_MAX;
    case 2: return (int)next();
    default: return (int)(next() % 1400) - 500;
    }
}

static void random_drawing_stays_inside_the_target(void **state)
{
    (void)state;
    gfx_state gs;
    mode2(&gs);
    assert_int_equal(gfx_fb_create(&gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_layer(&gs, false, 0), GFX_OK);
    assert_int_equal(gfx_fb_write(&gs, GFX_BUF_L), GFX_OK);
    uint8_t *f_copy = malloc(gs.bytes);
    assert_non_null(f_copy);
    gfx_cls(&gs, 0); /* leave F and N as they are */
    memcpy(f_copy, gs.buf[GFX_BUF_F], gs.bytes);
    uint8_t *n_copy = malloc(gs.bytes);
    assert_non_null(n_copy);
    memcpy(n_copy, gs.buf[GFX_BUF_N], gs.bytes);
    for (int i = 0; i < 4000; i++) {
        int32_t c = (int32_t)(next() & 0xFFFFFF);
        int lw = (int)(next() % 203) - 101;
        gfx_status st;
        switch (next() % 7) {
        case 0:
            gfx_pixel(&gs, coord(), coord(), c);
            break;
        case 1:
            st = gfx_line(&gs, coord(), coord(), coord(), coord(), lw, c);
            assert_true(st == GFX_OK || (st == GFX_ERR_RANGE && (lw < -100 || lw > 100)));
            break;
        case 2:
            gfx_box(&gs, coord(), coord(), coord(), coord(), lw, c,
                    next() % 2 ? c : -1);
            break;
        case 3:
            gfx_circle(&gs, coord(), coord(), (int)(next() % 700) - 100,
                       abs(lw) % 101, (double)(next() % 400) / 100.0, c,
                       next() % 2 ? c : -1);
            break;
        case 4: {
            gfx_text_style st2;
            gfx_text_style_default(&gs, &st2);
            st2.font = (int)(next() % 10);
            st2.scale = 1 + (int)(next() % 15);
            const char *j[6] = {"CMN", "RBI", "LTU", "CMD", "RTV", ""};
            const char *s = j[next() % 6];
            if (gfx_text_justify(&st2, s, strlen(s)) == GFX_OK)
                gfx_text(&gs, coord(), coord(), "Hello`~", 7, &st2);
            break;
        }
        case 5:
            gfx_print_at(&gs, coord(), coord());
            gfx_print(&gs, "wrap\tme\r\nnow\b", 14);
            break;
        default:
            gfx_blit(&gs, GFX_BUF_L, GFX_BUF_L, coord(), coord(), coord(),
                     coord(), coord(), coord(), (int)(next() % 17) - 1);
            break;
        }
    }
    assert_memory_equal(f_copy, gs.buf[GFX_BUF_F], gs.bytes);
    assert_memory_equal(n_copy, gs.buf[GFX_BUF_N], gs.bytes);
    free(f_copy);
    free(n_copy);
    gfx_free(&gs);
}

static void mutated_spr_files_never_break_the_parser(void **state)
{
    (void)state;
    const char *seed = "' sprites\n5, 3 ,4\n12345\n6789A\nBCDEF\n 0 0\n"
                       "'c\n77777\n7   7\n7   7\n77777\n11\n22\n33\n44\n";
    size_t n = strlen(seed);
    char buf[128];
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    int ok = 0;
    for (int i = 0; i < 20000; i++) {
        memcpy(buf, seed, n);
        size_t len = n;
        int edits = 1 + (int)(next() % 4);
        for (int e = 0; e < edits; e++) {
            size_t at = next() % len;
            switch (next() % 3) {
            case 0: buf[at] = (char)(next() & 0xFF); break;
            case 1: len = at; break;
            default: buf[at] = "\n,' 90\r"[next() % 7]; break;
            }
            if (len == 0)
                break;
        }
        gfx_spr_error err;
        gfx_status st = gfx_sprite_load_spr(&sp, buf, len,
                                            1 + (int)(next() % 64),
                                            (int)(next() % 2), 320, 240, &err);
        assert_true(st < GFX_STATUS_COUNT);
        if (st == GFX_OK)
            ok++;
        else if (st != GFX_ERR_NO_MEMORY)
            assert_true(err.line >= 1);
    }
    assert_true(ok > 0);
    for (int b = 1; b <= GFX_SPRITES; b++)
        if (sp.buf[b].pixels) {
            assert_true(sp.buf[b].w >= 1 && sp.buf[b].w <= 320);
            assert_true(sp.buf[b].h >= 1 && sp.buf[b].h <= 240);
        }
    gfx_sprites_reset(&sp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_drawing_stays_inside_the_target),
        cmocka_unit_test(mutated_spr_files_never_break_the_parser),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
