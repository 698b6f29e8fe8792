/* files.c - the program files LOAD, SAVE, RUN f$, LIST f$ and EDIT FILE
 * read and write, named on the drives A: and B: through bind_files.h (the
 * sandbox of src/fs: one place resolves every file name). */
#include "console_int.h"

#include "bind_files.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

char *con_read_program(console *c, const char *name, size_t nlen, size_t *len)
{
    char *text = bind_file_read_all(c->cfg.bind, name, nlen, ".bas", len);
    bind_note_program_file(c->cfg.bind, name, nlen);
    return text;
}

void con_write_program(console *c, const char *name, size_t nlen)
{
    bas_vm *vm = c->cfg.vm;
    fs_path p; /* a bad name raises before the text is made */
    bind_file_parse(c->cfg.bind, name, nlen, ".bas", &p);
    size_t len;
    /* saved as LIST shows it: keywords in the firmware's spelling */
    char *text = con_list_text(c, &len);
    if (!text)
        bas_error(vm, "Not enough memory");
    fs_err e = fs_room(&c->cfg.bind->fs, &p, (int64_t)len);
    FILE *f = e ? NULL : fs_open(&c->cfg.bind->fs, &p, "w", &e);
    if (!f) {
        free(text);
        bind_fs_fail(c->cfg.bind, e, p.drive);
    }
    size_t w = fwrite(text, 1, len, f);
    free(text);
    if (fclose(f) != 0 || w != len)
        bind_fs_fail(c->cfg.bind, FS_ERR_IO, p.drive);
}

void con_file_name(console *c, const char *name, size_t nlen, char *out, size_t cap)
{
    char *p = bind_file_path(c->cfg.bind, name, nlen, 0, NULL);
    size_t l = strlen(p);
    int fits = l + 4 < cap;
    if (fits) {
        memcpy(out, p, l + 1);
        /* a file that is not there and has no extension is NAME.bas, as
         * the firmware's edit() appends its default extension */
        const char *base = strrchr(out, '/');
        base = base ? base + 1 : out;
        if (access(out, F_OK) != 0 && !strchr(base, '.'))
            memcpy(out + l, ".bas", 5);
    }
    free(p);
    if (!fits)
        bas_error(c->cfg.vm, "Pathname > 127 characters");
}

const char *con_write_file(const char *path, const char *text, size_t len)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return errno == ENOENT ? "Could not find the path"
                               : "Access denied due to prohibited access";
    size_t w = fwrite(text, 1, len, f);
    if (fclose(f) != 0 || w != len)
        return "A hard error occurred in the low level disk I/O layer";
    return NULL;
}
