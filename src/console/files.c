/* files.c - the program files LOAD, SAVE, RUN f$, LIST f$ and EDIT FILE
 * read and write, named on the drives A: and B: through bind_files.h (the
 * sandbox of src/fs: one place resolves every file name). */
#include "console_int.h"

#include "bind_files.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *con_read_program(console *c, const char *name, size_t nlen, size_t *len)
{
    return bind_file_read_all(c->cfg.bind, name, nlen, ".bas", len);
}

void con_write_program(console *c, const char *name, size_t nlen)
{
    bas_vm *vm = c->cfg.vm;
    FILE *f = bind_file_open(c->cfg.bind, name, nlen, "w", ".bas");
    size_t len;
    /* saved as LIST shows it: keywords in the firmware's spelling */
    char *text = con_list_text(c, &len);
    size_t w = text ? fwrite(text, 1, len, f) : 0;
    free(text);
    int bad = fclose(f) != 0 || w != len;
    if (!text)
        bas_error(vm, "Not enough memory");
    if (bad)
        bas_error(vm, "A hard error occurred in the low level disk I/O layer");
}

void con_file_name(console *c, const char *name, size_t nlen, char *out, size_t cap)
{
    char *p = bind_file_path(c->cfg.bind, name, nlen, 0, NULL);
    int fits = strlen(p) < cap;
    if (fits)
        memcpy(out, p, strlen(p) + 1);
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
