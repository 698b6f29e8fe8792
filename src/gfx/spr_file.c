/* SPRITE LOAD file$: the thin file-reading wrapper over the .spr parser.
 * The only gfx code that touches files. */
#define _POSIX_C_SOURCE 200809L
#include "gfx_sprite.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* path, plus ".spr" when its last component has no '.'; NULL on no memory. */
static char *with_extension(const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    bool has_ext = strchr(base, '.') != NULL;
    size_t n = strlen(path);
    char *out = malloc(n + 5);
    if (!out)
        return NULL;
    memcpy(out, path, n + 1);
    if (!has_ext)
        memcpy(out + n, ".spr", 5);
    return out;
}

gfx_status gfx_sprite_load_file(gfx_sprites *sp, const char *path, int start,
                                int mode, int max_w, int max_h,
                                gfx_spr_error *err)
{
    if (err)
        memset(err, 0, sizeof *err);
    char *name = with_extension(path);
    if (!name)
        return GFX_ERR_NO_MEMORY;
    struct stat st;
    if (stat(name, &st) != 0) {
        int e = errno;
        free(name);
        return e == ENOENT || e == ENOTDIR ? GFX_ERR_FILE_NOT_FOUND
                                           : GFX_ERR_FILE_READ;
    }
    if (!S_ISREG(st.st_mode) || st.st_size > (off_t)GFX_SPR_MAX_BYTES) {
        free(name);
        return GFX_ERR_FILE_READ;
    }
    FILE *f = fopen(name, "rb");
    free(name);
    if (!f)
        return GFX_ERR_FILE_READ;
    size_t cap = (size_t)st.st_size + 1, len = 0;
    char *text = malloc(cap);
    if (!text) {
        fclose(f);
        return GFX_ERR_NO_MEMORY;
    }
    /* Read to the end (the file may have changed size since stat). */
    for (;;) {
        size_t got = fread(text + len, 1, cap - len, f);
        len += got;
        if (len < cap)
            break;
        if (cap > GFX_SPR_MAX_BYTES) {
            free(text);
            fclose(f);
            return GFX_ERR_FILE_READ;
        }
        char *bigger = realloc(text, cap * 2);
        if (!bigger) {
            free(text);
            fclose(f);
            return GFX_ERR_NO_MEMORY;
        }
        text = bigger;
        cap *= 2;
    }
    bool bad = ferror(f) != 0;
    fclose(f);
    if (bad) {
        free(text);
        return GFX_ERR_FILE_READ;
    }
    gfx_status s = gfx_sprite_load_spr(sp, text, len, start, mode, max_w,
                                       max_h, err);
    free(text);
    return s;
}
