/* cmd_image.c - SAVE IMAGE and LOAD BMP / LOAD IMAGE: the display as the firmware's 4-bit BMP
 * (src/gfx/gfx_bmp.h), named on the drives (bind_files.h). The prompt owns
 * SAVE f$ and LOAD f$ (src/console/program.c) and hands SAVE IMAGE and
 * LOAD BMP / IMAGE here; a program run without the prompt gets these. */
#include "bind_files.h"
#include "bind_int.h"

#include <stdio.h>
#include <stdlib.h>

#include "gfx_bmp.h"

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
    uint8_t *bytes = malloc(gfx_bmp_save_bytes(w, h));
    if (!bytes)
        bas_error(vm, "Not enough memory");
    size_t nb = gfx_bmp_save(gs, x, y, w, h, bytes);
    FILE *f = bind_file_open(b, name, len, "w", ".bmp");
    size_t put = fwrite(bytes, 1, nb, f);
    free(bytes);
    int bad = fclose(f) != 0 || put != nb;
    if (bad)
        bind_fs_fail(b, FS_ERR_IO, b->fs.cur);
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

int bind_load_image(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bind_load_forms(b, vm, a)) /* DATA, CONTEXT */
        return 1;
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
    if (dither != -1)
        bas_error(vm, "LOAD BMP dithering is not supported yet");
    int xr = (int)bind_arg_int_or(a, 4, 0, 1919, 0);
    int yr = (int)bind_arg_int_or(a, 5, 0, 1079, 0);
    FILE *f = bind_file_open(b, name, len, "r", ".bmp");
    size_t n = 0;
    uint8_t *d = read_all(f, (size_t)32 << 20, &n);
    fclose(f);
    if (!d)
        bas_error(vm, "Not enough memory");
    const char *msg = gfx_bmp_load(&b->gfx, d, n, x, y, xr, yr);
    free(d);
    if (msg)
        bas_error(vm, "%s", msg);
    return 1;
}

static void cmd_load(bas_vm *vm, bas_args *a, void *ud)
{
    if (!bind_load_image(ud, vm, a))
        bas_error(vm, "LOAD of a program works at the prompt (raymite --prompt)");
}

static void cmd_save(bas_vm *vm, bas_args *a, void *ud)
{
    if (!bind_save_image(ud, vm, a))
        bas_error(vm, "SAVE of the program works at the prompt (raymite --prompt)");
}

int bind_image_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "SAVE", cmd_save, b) ||
           bas_add_command(vm, "LOAD", cmd_load, b);
}
