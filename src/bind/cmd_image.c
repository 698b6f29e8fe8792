/* cmd_image.c - SAVE IMAGE: the display as the firmware's 4-bit BMP
 * (src/gfx/gfx_bmp.h), named on the drives (bind_files.h). The prompt owns
 * SAVE f$ (src/console/program.c) and hands SAVE IMAGE here; a program run
 * without the prompt gets this SAVE. */
#include "bind_files.h"
#include "bind_int.h"

#include <stdio.h>
#include <stdlib.h>

#include "gfx_bmp.h"

int bind_save_image(bind_ctx *b, bas_vm *vm, bas_args *a)
{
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

static void cmd_save(bas_vm *vm, bas_args *a, void *ud)
{
    if (!bind_save_image(ud, vm, a))
        bas_error(vm, "SAVE of the program works at the prompt (raymite --prompt)");
}

int bind_image_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "SAVE", cmd_save, b);
}
