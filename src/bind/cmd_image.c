/* cmd_image.c - SAVE IMAGE and LOAD BMP / LOAD IMAGE: the display as the firmware's 4-bit BMP
 * (src/gfx/gfx_bmp.h), named on the drives (bind_files.h). The prompt owns
 * SAVE f$ and LOAD f$ (src/console/program.c) and hands SAVE IMAGE and
 * LOAD BMP / IMAGE here; a program run without the prompt gets these. */
#include "bind_files.h"
#include "bind_int.h"
#include "gfx_dither.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>

#include "gfx_bmp.h"
#ifndef __EMSCRIPTEN__
#include "jpg_in.h"
#include "png_in.h"
#endif
#include <stdbool.h>

int bind_save_image(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bind_save_forms(b, vm, a)) /* DATA, CONTEXT, PERSISTENT */
        return 1;
    if (bas_arg_word(a, "COMPRESSED")) {
        if (!bas_arg_word(a, "IMAGE"))
            bas_error(vm, "Invalid syntax");
        bas_error(vm, "SAVE COMPRESSED IMAGE is not supported yet (use SAVE IMAGE)");
    }
    if (!bas_arg_word(a, "IMAGE"))
        return 0;
    int n = bas_arg_check(a, 1, 5);
    size_t len = 0;
    const char *name = bas_arg_str(a, 0, &len);
    if (n != 1 && n != 5)
        bas_error(vm, "Invalid syntax");
    const gfx_state *gs = &b->gfx;
    int x = 0, y = 0, w = gs->hres, h = gs->vres;
    if (n == 5) {
        /* [compat] checked before the file is made; the firmware has
         * already created it (empty) when one of these is out of range */
        x = (int)bas_arg_int(a, 1, 0, gs->hres - 1);
        y = (int)bas_arg_int(a, 2, 0, gs->vres - 1);
        w = (int)bas_arg_int(a, 3, 1, gs->hres - x);
        h = (int)bas_arg_int(a, 4, 1, gs->vres - y);
    }
    /* the name is checked before anything is allocated */
    fs_path p;
    bind_file_parse(b, name, len, ".bmp", &p);
    uint8_t *bytes = malloc(gfx_bmp_save_bytes(w, h));
    if (!bytes)
        bas_error(vm, "Not enough memory");
    size_t nb = gfx_bmp_save(gs, x, y, w, h, bytes);
    fs_err e = fs_room(&b->fs, &p, (int64_t)nb);
    FILE *f = e ? NULL : fs_open(&b->fs, &p, "w", &e);
    if (!f) {
        free(bytes);
        bind_fs_fail(b, e, p.drive);
    }
    size_t put = fwrite(bytes, 1, nb, f);
    free(bytes);
    int bad = fclose(f) != 0 || put != nb;
    if (bad)
        bind_fs_fail(b, FS_ERR_IO, p.drive);
    return 1;
}

/* The first bytes of f, at most cap (a valid BMP of 3840 x 2160 fits). */
static uint8_t *read_all(FILE *f, size_t cap, size_t *n)
{
    size_t size = 0, have = 65536;
    uint8_t *buf = malloc(have);
    while (buf) {
        size += fread(buf + size, 1, have - size, f);
        if (size < have || have >= cap)
            break;
        size_t more = have * 2 > cap ? cap : have * 2;
        uint8_t *nb = realloc(buf, more);
        if (!nb) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = nb;
        have = more;
    }
    *n = size;
    return buf;
}

/* LOAD PNG f$ [, x] [, y] [, transparent] [, alphacut] (the firmware's
 * LoadPNG in misc/FileIO.c): the file must fit on the screen from (x, y)
 * (`Image too large`) and be 8-bit RGBA or indexed (`Invalid format, must
 * be RGBA8888 or indexed PNG`, also for a file that is no PNG); a pixel
 * whose alpha is above alphacut (1..254, default 20) is drawn in its
 * colour, the others in colour code `transparent` (0..15, default 0) or,
 * with -1, not at all. [compat] as the firmware, the transparent code's
 * colour goes out with red and blue swapped (its bytes are written in the
 * wrong order: code 1, blue, draws red). */
static void load_png(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bas_arg_check(a, 1, 5) < 1)
        bas_error(vm, "Argument count");
    size_t len = 0;
    const char *name = bas_arg_str(a, 0, &len);
    int x = (int)bind_arg_int_or(a, 1, -1000000000, 1000000000, 0);
    int y = (int)bind_arg_int_or(a, 2, -1000000000, 1000000000, 0);
    int tr = (int)bind_arg_int_or(a, 3, -1, 15, 0);
    int cut = (int)bind_arg_int_or(a, 4, 1, 254, 20);
#ifdef __EMSCRIPTEN__
    (void)b, (void)name, (void)x, (void)y, (void)tr, (void)cut;
    bas_error(vm, "LOAD PNG is not in the browser build (no libpng)");
#else
    FILE *f = bind_file_open(b, name, len, "r", ".png");
    size_t n = 0;
    uint8_t *d = read_all(f, (size_t)64 << 20, &n);
    fclose(f);
    if (!d)
        bas_error(vm, "Not enough memory");
    int w = 0, h = 0;
    bool ok = false;
    if (plat_png_read_header(d, n, &w, &h, &ok) != 0)
        w = h = 0, ok = false;
    if ((long long)w + x > b->gfx.hres || (long long)h + y > b->gfx.vres) {
        free(d);
        bas_error(vm, "Image too large");
    }
    uint8_t *px = ok && w > 0 && h > 0 ? plat_png_read_rgba(d, n, w, h) : NULL;
    free(d);
    if (!px)
        bas_error(vm, "Invalid format, must be RGBA8888 or indexed PNG");
    uint32_t *rgb = malloc((size_t)w * (size_t)h * sizeof *rgb);
    if (!rgb) {
        free(px);
        bas_error(vm, "Not enough memory");
    }
    uint32_t trc = 0;
    if (tr >= 0) { /* the nominal colour with red and blue exchanged */
        uint32_t c = gfx_palette_nominal[tr];
        trc = (c & 0xFF) << 16 | (c & 0xFF00) | (c >> 16 & 0xFF);
    }
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
        const uint8_t *p = px + 4 * i;
        rgb[i] = p[3] > cut ? (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2]
                 : tr < 0 ? GFX_IMG_SKIP : trc;
    }
    free(px);
    gfx_image_draw(&b->gfx, x, y, w, h, rgb);
    free(rgb);
#endif
}


#ifndef __EMSCRIPTEN__
/* One decoded row of LOAD JPG, binned by `scale` (rows r0..r0+scale-1 of
 * rows[], each w RGB triples) into out[]: each output pixel the rounded
 * mean of the scale x scale block from column x0 + k * scale, cut at the
 * image's right and bottom edges. */
/* one decoded row (w RGB byte triples) dithered in place; tmp: w entries */
static void jpg_dither(gfx_dither *dt, uint8_t *p, int w, uint32_t *tmp)
{
    for (int k = 0; k < w; k++)
        tmp[k] = (uint32_t)p[3 * k] << 16 | (uint32_t)p[3 * k + 1] << 8 | p[3 * k + 2];
    gfx_dither_row(dt, tmp);
    for (int k = 0; k < w; k++) {
        p[3 * k] = (uint8_t)(tmp[k] >> 16);
        p[3 * k + 1] = (uint8_t)(tmp[k] >> 8);
        p[3 * k + 2] = (uint8_t)tmp[k];
    }
}

static void jpg_bin(const uint8_t *rows, int nrows, int w, int x0, int scale, int nout,
                    uint32_t *out)
{
    for (int k = 0; k < nout; k++) {
        unsigned sum[3] = {0, 0, 0}, cnt = 0;
        int sx = x0 + k * scale;
        for (int dy = 0; dy < scale && dy < nrows; dy++)
            for (int dx = 0; dx < scale && sx + dx < w; dx++) {
                const uint8_t *p = rows + ((size_t)dy * (size_t)w + (size_t)(sx + dx)) * 3;
                sum[0] += p[0], sum[1] += p[1], sum[2] += p[2];
                cnt++;
            }
        uint32_t c = 0;
        for (int i = 0; i < 3; i++)
            c = c << 8 | ((sum[i] + cnt / 2) / cnt & 255);
        out[k] = c;
    }
}
#endif

/* LOAD JPG f$ [, x [, y [, dither [, xoff [, yoff [, scale]]]]]] (the
 * firmware's cmd_LoadJPGImage in misc/FileIO.c): the image from its pixel
 * (xoff, yoff) with the top-left at (x, y), rows cut at the screen's
 * right edge and bottom; scale 2, 4 or 8 shows each scale x scale block
 * as its rounded mean. Decoded by libjpeg-turbo (src/platform/jpg_in.c);
 * what the firmware's picojpeg refuses is refused with its status. */
static void load_jpg(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    gfx_state *gs = &b->gfx;
    if (bas_arg_check(a, 1, 7) < 1)
        bas_error(vm, "Argument count");
    size_t len = 0;
    const char *name = bas_arg_str(a, 0, &len);
    int x = (int)bind_arg_int_or(a, 1, 0, gs->hres - 1, 0);
    int y = (int)bind_arg_int_or(a, 2, 0, gs->vres - 1, 0);
    int dither = (int)bind_arg_int_or(a, 3, -1, 7, -1);
    if (dither == 3 || dither == 7)
        bas_error(vm, "RGB565 dithering not yet supported");
#ifdef __EMSCRIPTEN__
    (void)b, (void)name, (void)x, (void)y, (void)dither;
    bas_error(vm, "LOAD JPG is not in the browser build (no libjpeg)");
#else
    /* read as numbers now: nothing is open yet if one is not a number */
    int64_t v4 = bas_arg_present(a, 4) ? bas_arg_int(a, 4, INT64_MIN, INT64_MAX) : 0;
    int64_t v5 = bas_arg_present(a, 5) ? bas_arg_int(a, 5, INT64_MIN, INT64_MAX) : 0;
    int64_t v6 = bas_arg_present(a, 6) ? bas_arg_int(a, 6, INT64_MIN, INT64_MAX) : 1;
    FILE *f = bind_file_open(b, name, len, "r", ".jpg");
    size_t n = 0;
    uint8_t *d = read_all(f, (size_t)64 << 20, &n);
    fclose(f);
    if (!d)
        bas_error(vm, "Not enough memory");
    plat_jpg *j = NULL;
    int w = 0, h = 0;
    int st = plat_jpg_open(d, n, &j, &w, &h);
    if (st) {
        free(d);
        if (st == 37)
            bas_error(vm, "Progressive JPEG files are not supported");
        if (st == 34)
            bas_error(vm, "Not enough memory");
        bas_error(vm, "pjpeg_decode_init() failed with status %d", st);
    }
    /* checked against the image's size once it is known, in the
     * firmware's order; a range error closes the decoder first */
    const char *why = NULL;
    char text[96];
    if (bas_arg_present(a, 4) && (v4 < 0 || v4 > w - 1))
        snprintf(text, sizeof text, "%lld is invalid (valid is 0 to %d)", (long long)v4, w - 1),
            why = text;
    else if (bas_arg_present(a, 5) && (v5 < 0 || v5 > h - 1))
        snprintf(text, sizeof text, "%lld is invalid (valid is 0 to %d)", (long long)v5, h - 1),
            why = text;
    else if (v6 < 1 || v6 > 8)
        snprintf(text, sizeof text, "%lld is invalid (valid is 1 to 8)", (long long)v6), why = text;
    else if (v6 != 1 && v6 != 2 && v6 != 4 && v6 != 8)
        why = "Scale must be 1, 2, 4 or 8";
    if (why) {
        plat_jpg_close(j);
        free(d);
        bas_error(vm, "%s", why);
    }
    int xo = (int)v4, yo = (int)v5, scale = (int)v6;
    size_t row = (size_t)w * 3;
    uint8_t *rows = malloc(row * (size_t)scale);
    uint32_t *line = malloc((size_t)w * sizeof *line);
    int bad = !rows || !line ? 34 : 0;
    /* dither modes: every image row in turn, whole, before cropping and
     * binning (the firmware's dither_image_row over each MCU row) */
    gfx_dither dt;
    bool dith = false;
    if (!bad && dither >= 0) {
        if (gfx_dither_init(&dt, &gs->mem, dither, w))
            bad = 34;
        else
            dith = true;
    }
    int nout = (w - xo) / scale;
    if (nout > gs->hres - x)
        nout = gs->hres - x;
    /* image rows in bins of `scale` from 0 (the firmware's bins start at
     * multiples of scale); rows past the screen's bottom are not decoded */
    for (int iy = 0; !bad && iy < h; iy += scale) {
        int nr = 0;
        for (; nr < scale && iy + nr < h && !bad; nr++) {
            bad = plat_jpg_row(j, rows + row * (size_t)nr);
            if (!bad && dith)
                jpg_dither(&dt, rows + row * (size_t)nr, w, line);
        }
        if (bad || iy < yo)
            continue;
        int sy = y + (iy - yo) / scale;
        if (sy >= gs->vres)
            break;
        if (nout > 0) {
            jpg_bin(rows, nr, w, xo, scale, nout, line);
            gfx_image_draw(gs, x, sy, nout, 1, line);
        }
    }
    if (dith)
        gfx_dither_free(&dt);
    free(rows);
    free(line);
    plat_jpg_close(j);
    free(d);
    if (bad == 34)
        bas_error(vm, "Not enough memory");
    if (bad)
        bas_error(vm, "pjpeg_decode_mcu() failed with status %d", bad);
#endif
}

int bind_load_image(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bind_load_forms(b, vm, a)) /* DATA, CONTEXT */
        return 1;
    if (bas_arg_word(a, "PNG")) {
        load_png(b, vm, a);
        return 1;
    }
    if (bas_arg_word(a, "JPG")) {
        load_jpg(b, vm, a);
        return 1;
    }
    if (!bas_arg_word(a, "BMP") && !bas_arg_word(a, "IMAGE"))
        return 0;
    bas_arg_check(a, 1, 6);
    size_t len = 0;
    const char *name = bas_arg_str(a, 0, &len);
    int x = (int)bind_arg_int_or(a, 1, -1000000000, 1000000000, 0);
    int y = (int)bind_arg_int_or(a, 2, -1000000000, 1000000000, 0);
    int dither = (int)bind_arg_int_or(a, 3, -1, 7, -1);
    if (dither == 3 || dither == 7)
        bas_error(vm, "RGB565 dithering not yet supported");
    int xr = (int)bind_arg_int_or(a, 4, 0, 1919, 0);
    int yr = (int)bind_arg_int_or(a, 5, 0, 1079, 0);
    FILE *f = bind_file_open(b, name, len, "r", ".bmp");
    size_t n = 0;
    uint8_t *d = read_all(f, (size_t)32 << 20, &n);
    fclose(f);
    if (!d)
        bas_error(vm, "Not enough memory");
    const char *msg = gfx_bmp_load_dither(&b->gfx, d, n, x, y, dither, xr, yr);
    free(d);
    if (msg)
        bas_error(vm, "%s", msg);
    return 1;
}

/* LOAD f$ [, R] in a program run without the prompt: only with R (the
 * firmware's "Invalid in a program" without), which runs f$ as RUN f$. */
static void cmd_load(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ud;
    if (bind_load_image(b, vm, a))
        return;
    int n = bas_arg_check(a, 1, 2);
    if (n == 2) {
        size_t l;
        const char *t = bas_arg_text(a, 1, &l);
        if (!t || toupper((unsigned char)t[0]) != 'R')
            bas_error(vm, "Invalid syntax");
    } else if (!bas_at_prompt(vm)) {
        bas_error(vm, "Invalid in a program");
    }
    size_t nlen;
    const char *name = bas_arg_str(a, 0, &nlen);
    if (n == 1) /* at a prompt without the prompt's own LOAD (a test rig) */
        bas_error(vm, "LOAD of a program works at the prompt (raymite --prompt)");
    bind_run_file(b, vm, name, nlen);
}

/* SAVE f$ in a program run without the prompt: the program in memory,
 * the one running, as its text (".bas" added). */
static void cmd_save(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ud;
    if (bind_save_image(b, vm, a))
        return;
    bas_arg_check(a, 1, 1);
    size_t nlen;
    const char *name = bas_arg_str(a, 0, &nlen);
    int drive;
    FILE *f = bind_file_create(b, name, nlen, ".bas", (int64_t)b->prog_len, &drive);
    size_t w = b->prog_len ? fwrite(b->prog_text, 1, b->prog_len, f) : 0;
    if (fclose(f) != 0 || w != b->prog_len)
        bind_fs_fail(b, FS_ERR_IO, drive);
}

int bind_image_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "SAVE", cmd_save, b) ||
           bas_add_command(vm, "LOAD", cmd_load, b);
}
