/* The PNG writer: decoded with libpng, pixels of an odd-width image with
 * scaling, the palette, and refusals. */
#define _POSIX_C_SOURCE 200809L
#include "helpers.h"

#include <png.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "png_out.h"

static void odd_width_image_scales_and_keeps_indexes(void **state)
{
    (void)state;
    char dir[] = "/tmp/raymite-png-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[128];
    snprintf(path, sizeof path, "%s/a.png", dir);
    /* 3 x 2, stride 2: row 0 = 8 6 1, row 1 = 15 0 2 */
    const uint8_t px[4] = {0x68, 0x01, 0x0F, 0x02};
    char err[256];
    assert_int_equal(plat_png_write_4bpp(path, px, 3, 2, 2,
                                         plat_palette_display, 2, err,
                                         sizeof err), 0);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL,
                                             NULL);
    png_infop info = png_create_info_struct(png);
    assert_non_null(info);
    png_init_io(png, f);
    png_read_info(png, info);
    assert_int_equal(png_get_image_width(png, info), 6);
    assert_int_equal(png_get_image_height(png, info), 4);
    assert_int_equal(png_get_color_type(png, info), PNG_COLOR_TYPE_PALETTE);
    png_colorp pal;
    int n;
    assert_true(png_get_PLTE(png, info, &pal, &n));
    assert_int_equal(n, 16);
    assert_int_equal(pal[4].green, 0xAA);
    assert_int_equal(pal[10].red, 0xFF);
    assert_int_equal(pal[10].green, 0x55);
    const int want[2][3] = {{8, 6, 1}, {15, 0, 2}};
    uint8_t row[6];
    for (int y = 0; y < 4; y++) {
        png_read_row(png, row, NULL);
        for (int x = 0; x < 6; x++)
            assert_int_equal(row[x], want[y / 2][x / 2]);
    }
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    /* a directory and a bad size are refused without leaving files */
    assert_int_equal(plat_png_write_4bpp(dir, px, 3, 2, 2, plat_palette_display,
                                         1, err, sizeof err), -1);
    char want_err[256];
    snprintf(want_err, sizeof want_err, "cannot write %s: it is a directory",
             dir);
    assert_string_equal(err, want_err);
    assert_int_equal(plat_png_write_4bpp(path, px, 3, 2, 1,
                                         plat_palette_display, 1, err,
                                         sizeof err), -1);
    unlink(path);
    assert_int_equal(rmdir(dir), 0); /* empty: no temporary left */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(odd_width_image_scales_and_keeps_indexes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
