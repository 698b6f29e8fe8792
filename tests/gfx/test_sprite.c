/* Sprite buffers: LOADARRAY packing (odd widths), CLOSE, TRANSPARENT, the
 * engine source, .spr parsing (good files and each kind of bad file) and
 * the file wrapper. */
#define _POSIX_C_SOURCE 200809L
#include "helpers.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gfx_sprite.h"

static int nib(const gfx_sprites *sp, int n, long i)
{
    const uint8_t *p = sp->buf[n].pixels;
    return (i & 1) ? p[i >> 1] >> 4 : p[i >> 1] & 15;
}

static void loadarray_packs_pixels_continuously_for_odd_widths(void **state)
{
    (void)state;
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    const int64_t v[9] = {0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF, -1,
                          0,        0xFF0000, 5,        0x0080FF};
    assert_int_equal(gfx_sprite_loadarray(&sp, 7, 3, 3, 320, 240, v), GFX_OK);
    const uint8_t want[5] = {0x68, 0xF1, 0x0F, 0x08, 0x05};
    assert_memory_equal(sp.buf[7].pixels, want, 5);
    ray_image img;
    assert_true(gfx_sprite_get(&sp, 7, &img));
    assert_int_equal(img.w, 3);
    assert_int_equal(img.h, 3);
    assert_ptr_equal(img.pixels, sp.buf[7].pixels);
    assert_false(gfx_sprite_get(&sp, 8, &img));
    assert_false(gfx_sprite_get(&sp, 0, &img));
    assert_false(gfx_sprite_get(&sp, 65, &img));
    gfx_sprites_reset(&sp);
}

static void loadarray_truncates_values_to_32_bits(void **state)
{
    (void)state;
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    const int64_t v[3] = {0x100FF0000LL, (int64_t)0xFFFFFFFF00000000ULL,
                          0x7FFFFFFF00808080LL};
    assert_int_equal(gfx_sprite_loadarray(&sp, 1, 3, 1, 320, 240, v), GFX_OK);
    assert_int_equal(nib(&sp, 1, 0), 8);
    assert_int_equal(nib(&sp, 1, 1), 0);
    assert_int_equal(nib(&sp, 1, 2), 8 | 4 | 1);
    const double f[5] = {16711680.9, NAN, 1e300, -1.0, -1e300};
    assert_int_equal(gfx_sprite_loadarray_f(&sp, 2, 5, 1, 320, 240, f), GFX_OK);
    assert_int_equal(nib(&sp, 2, 0), 8);
    assert_int_equal(nib(&sp, 2, 1), 0);
    assert_int_equal(nib(&sp, 2, 2), 15); /* INT64_MAX: low bits all set */
    assert_int_equal(nib(&sp, 2, 3), 15);
    assert_int_equal(nib(&sp, 2, 4), 0);  /* INT64_MIN: low bits clear */
    gfx_sprites_reset(&sp);
}

static void loadarray_checks_ranges_and_a_free_buffer(void **state)
{
    (void)state;
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    const int64_t v[4] = {0};
    assert_int_equal(gfx_sprite_loadarray(&sp, 0, 1, 1, 320, 240, v),
                     GFX_ERR_RANGE);
    assert_int_equal(gfx_sprite_loadarray(&sp, 65, 1, 1, 320, 240, v),
                     GFX_ERR_RANGE);
    assert_int_equal(gfx_sprite_loadarray(&sp, 1, 0, 1, 320, 240, v),
                     GFX_ERR_RANGE);
    assert_int_equal(gfx_sprite_loadarray(&sp, 1, 321, 1, 320, 240, v),
                     GFX_ERR_RANGE);
    assert_int_equal(gfx_sprite_loadarray(&sp, 1, 1, 241, 320, 240, v),
                     GFX_ERR_RANGE);
    assert_int_equal(gfx_sprite_loadarray(&sp, 64, 2, 2, 320, 240, v), GFX_OK);
    assert_int_equal(gfx_sprite_loadarray(&sp, 64, 2, 2, 320, 240, v),
                     GFX_ERR_SPRITE_IN_USE);
    assert_int_equal(gfx_sprite_close(&sp, 64), GFX_OK);
    assert_int_equal(gfx_sprite_close(&sp, 64), GFX_ERR_SPRITE_NOT_IN_USE);
    assert_int_equal(gfx_sprite_close(&sp, 0), GFX_ERR_RANGE);
    assert_int_equal(gfx_sprite_loadarray(&sp, 64, 2, 2, 320, 240, v), GFX_OK);
    fail_alloc fa = {0, 0};
    ray_alloc mem = {fa_alloc, fa_release, &fa};
    gfx_sprites sp2;
    gfx_sprites_init(&sp2, &mem);
    assert_int_equal(gfx_sprite_loadarray(&sp2, 1, 2, 2, 320, 240, v),
                     GFX_ERR_NO_MEMORY);
    assert_null(sp2.buf[1].pixels);
    gfx_sprites_reset(&sp);
}

static void transparent_index_reaches_the_engine_source(void **state)
{
    (void)state;
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    assert_int_equal(gfx_sprite_set_transparent(&sp, 16), GFX_ERR_RANGE);
    assert_int_equal(gfx_sprite_set_transparent(&sp, -1), GFX_ERR_RANGE);
    assert_int_equal(gfx_sprite_set_transparent(&sp, 9), GFX_OK);
    const int64_t v[2] = {0xFF0000, 0xFFFFFF};
    assert_int_equal(gfx_sprite_loadarray(&sp, 5, 2, 1, 320, 240, v), GFX_OK);
    ray_sprite_src src = gfx_sprite_source(&sp);
    assert_int_equal(src.transparent, 9);
    ray_image img;
    assert_true(src.get(src.ctx, 5, &img));
    assert_int_equal(img.w, 2);
    assert_int_equal(img.pixels[0], 0xF8);
    assert_false(src.get(src.ctx, 6, &img));
    gfx_sprite_close_all(&sp);
    assert_false(src.get(src.ctx, 5, &img));
    assert_int_equal(sp.transparent, 9); /* CLOSE ALL keeps it */
    gfx_sprites_reset(&sp);
    assert_int_equal(sp.transparent, 0);
}

static gfx_status load(gfx_sprites *sp, const char *text, int start, int mode,
                       gfx_spr_error *err)
{
    return gfx_sprite_load_spr(sp, text, strlen(text), start, mode, 320, 240,
                               err);
}

static void spr_file_of_the_manual_loads_two_images(void **state)
{
    (void)state;
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    const char *f = "' arrow and block\n4,2\n  4\n 444\n4444\n  4\n"
                    "7777\n7  7\n7  7\n7777\n";
    gfx_spr_error err;
    assert_int_equal(load(&sp, f, 1, 0, &err), GFX_OK);
    const char *arrow = "..R..RRRRRRR..R."; /* row-major, '.' = 0 */
    for (int i = 0; i < 16; i++)
        assert_int_equal(nib(&sp, 1, i), arrow[i] == 'R' ? 8 : 0);
    const char *block = "WWWWW..WW..WWWWW";
    for (int i = 0; i < 16; i++)
        assert_int_equal(nib(&sp, 2, i), block[i] == 'W' ? 15 : 0);
    assert_null(sp.buf[3].pixels);
    gfx_sprites_reset(&sp);
}

static void spr_header_accepts_commas_and_blanks_and_crlf(void **state)
{
    (void)state;
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    const char *f = "3 , 1 ,2\r\n123\r\n' a comment inside the image\r\n"
                    "89A\r\n";
    assert_int_equal(load(&sp, f, 10, 0, NULL), GFX_OK);
    assert_int_equal(sp.buf[10].w, 3);
    assert_int_equal(sp.buf[10].h, 2);
    const int want0[6] = {1, 6, 7, 2, 3, 4}; /* mode 0 colours */
    for (int i = 0; i < 6; i++)
        assert_int_equal(nib(&sp, 10, i), want0[i]);
    const char *g = "\n  \n3  1  2\n123\n89A"; /* leading blank lines, no LF */
    assert_int_equal(load(&sp, g, 11, 1, NULL), GFX_OK);
    const int want1[6] = {1, 2, 3, 8, 9, 10}; /* mode 1: hex digits */
    for (int i = 0; i < 6; i++)
        assert_int_equal(nib(&sp, 11, i), want1[i]);
    const char *h = "2,1\nfF\nx \n";
    assert_int_equal(load(&sp, h, 12, 1, NULL), GFX_OK);
    assert_int_equal(nib(&sp, 12, 0), 15);
    assert_int_equal(nib(&sp, 12, 1), 15);
    assert_int_equal(nib(&sp, 12, 2), 0); /* other characters are 0 */
    assert_int_equal(nib(&sp, 12, 3), 0);
    gfx_sprites_reset(&sp);
}

static void spr_load_replaces_buffers_and_honours_64(void **state)
{
    (void)state;
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    const int64_t v[1] = {0xFF0000};
    assert_int_equal(gfx_sprite_loadarray(&sp, 63, 1, 1, 320, 240, v), GFX_OK);
    const char *f = "2,2\n77\n77\n11\n11\n";
    assert_int_equal(load(&sp, f, 63, 0, NULL), GFX_OK);
    assert_int_equal(sp.buf[63].w, 2);
    assert_int_equal(nib(&sp, 63, 3), 15);
    assert_int_equal(nib(&sp, 64, 3), 1);
    gfx_spr_error err;
    const char *g = "\n'x\n2,2\n77\n77\n11\n11\n11\n11\n";
    assert_int_equal(load(&sp, g, 64, 0, &err), GFX_ERR_SPRITE_MAX);
    assert_int_equal(err.line, 3);
    assert_int_equal(load(&sp, "1,64\n", 2, 0, &err), GFX_ERR_SPRITE_MAX);
    assert_int_equal(nib(&sp, 63, 3), 15); /* unchanged */
    gfx_sprites_reset(&sp);
}

static void bad_spr_files_get_a_status_and_a_line(void **state)
{
    (void)state;
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    gfx_spr_error err;
    assert_int_equal(load(&sp, "", 1, 0, &err), GFX_ERR_SPR_SYNTAX);
    assert_int_equal(err.line, 1);
    assert_int_equal(load(&sp, "' only\n' comments\n", 1, 0, &err),
                     GFX_ERR_SPR_SYNTAX);
    assert_int_equal(load(&sp, "'c\nw,2\n", 1, 0, &err), GFX_ERR_SPR_SYNTAX);
    assert_int_equal(err.line, 2);
    assert_int_equal(load(&sp, "4\n", 1, 0, &err), GFX_ERR_SPR_SYNTAX);
    assert_int_equal(load(&sp, "4,1,4,4\n", 1, 0, &err), GFX_ERR_SPR_SYNTAX);
    assert_int_equal(load(&sp, "4x,1\n", 1, 0, &err), GFX_ERR_SPR_SYNTAX);
    assert_int_equal(load(&sp, "-4,1\n", 1, 0, &err), GFX_ERR_SPR_SYNTAX);
    assert_int_equal(load(&sp, "0,1\n", 1, 0, &err), GFX_ERR_SPR_SIZE);
    assert_int_equal(err.value, 0);
    assert_int_equal(err.lo, 1);
    assert_int_equal(err.hi, 320);
    assert_int_equal(load(&sp, "321,1\n", 1, 0, &err), GFX_ERR_SPR_SIZE);
    assert_int_equal(load(&sp, "8,1,241\n", 1, 0, &err), GFX_ERR_SPR_SIZE);
    assert_int_equal(err.value, 241);
    assert_int_equal(err.hi, 240);
    assert_int_equal(load(&sp, "99999999999999999999,1\n", 1, 0, &err),
                     GFX_ERR_SPR_SIZE);
    assert_int_equal(load(&sp, "4,0\n", 1, 0, &err), GFX_ERR_SPR_SIZE);
    assert_int_equal(load(&sp, "2,2\n11\n11\n'c\n11\n", 1, 0, &err),
                     GFX_ERR_SPR_SHORT);
    assert_int_equal(err.line, 6);
    assert_int_equal(load(&sp, "2,1\n11\n", 0, 0, &err), GFX_ERR_RANGE);
    assert_int_equal(load(&sp, "2,1\n11\n", 1, 2, &err), GFX_ERR_RANGE);
    for (int n = 1; n <= GFX_SPRITES; n++)
        assert_null(sp.buf[n].pixels);
    /* running out of memory half way frees what was taken */
    fail_alloc fa = {1, 0};
    ray_alloc mem = {fa_alloc, fa_release, &fa};
    gfx_sprites sp2;
    gfx_sprites_init(&sp2, &mem);
    assert_int_equal(load(&sp2, "1,2\n1\n1\n", 1, 0, &err), GFX_ERR_NO_MEMORY);
    assert_int_equal(fa.live, 0);
    assert_null(sp2.buf[1].pixels);
}

static void spr_file_wrapper_adds_the_extension(void **state)
{
    (void)state;
    char dir[] = "/tmp/raymite-spr-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[256];
    snprintf(path, sizeof path, "%s/ship.spr", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("1,1\n4\n", f);
    fclose(f);
    gfx_sprites sp;
    gfx_sprites_init(&sp, NULL);
    char base[256];
    snprintf(base, sizeof base, "%s/ship", dir);
    gfx_spr_error err;
    assert_int_equal(gfx_sprite_load_file(&sp, base, 3, 0, 320, 240, &err),
                     GFX_OK);
    assert_int_equal(nib(&sp, 3, 0), 8);
    assert_int_equal(gfx_sprite_load_file(&sp, path, 4, 0, 320, 240, &err),
                     GFX_OK);
    snprintf(base, sizeof base, "%s/none", dir);
    assert_int_equal(gfx_sprite_load_file(&sp, base, 1, 0, 320, 240, &err),
                     GFX_ERR_FILE_NOT_FOUND);
    char sub[256];
    snprintf(sub, sizeof sub, "%s/d.spr", dir);
    assert_int_equal(mkdir(sub, 0700), 0);
    assert_int_equal(gfx_sprite_load_file(&sp, sub, 1, 0, 320, 240, &err),
                     GFX_ERR_FILE_READ);
    rmdir(sub);
    unlink(path);
    rmdir(dir);
    gfx_sprites_reset(&sp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(loadarray_packs_pixels_continuously_for_odd_widths),
        cmocka_unit_test(loadarray_truncates_values_to_32_bits),
        cmocka_unit_test(loadarray_checks_ranges_and_a_free_buffer),
        cmocka_unit_test(transparent_index_reaches_the_engine_source),
        cmocka_unit_test(spr_file_of_the_manual_loads_two_images),
        cmocka_unit_test(spr_header_accepts_commas_and_blanks_and_crlf),
        cmocka_unit_test(spr_load_replaces_buffers_and_honours_64),
        cmocka_unit_test(bad_spr_files_get_a_status_and_a_line),
        cmocka_unit_test(spr_file_wrapper_adds_the_extension),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
