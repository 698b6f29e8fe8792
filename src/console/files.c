/* files.c - the program files LOAD, SAVE and RUN f$ read and write.
 * [interim] until the drives of src/fs are on main, a name is a plain file
 * in the current folder: absolute paths, drive letters and ".." are
 * refused, so nothing is read or written outside it. */
#include "console_int.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void con_file_name(bas_vm *vm, const char *name, size_t nlen, char *out, size_t cap)
{
    if (nlen == 0)
        bas_error(vm, "The path name format is invalid");
    if (nlen > 127)
        bas_error(vm, "Filename > 127 characters");
    for (size_t i = 0; i < nlen; i++) {
        unsigned char ch = (unsigned char)name[i];
        if (ch < 32 || ch == ':' || ch == '"' || ch == '<' || ch == '>' || ch == '|')
            bas_error(vm, "The path name format is invalid");
    }
    if (name[0] == '/' || name[0] == '\\')
        bas_error(vm, "The path name format is invalid");
    /* ".." as any component */
    for (size_t i = 0; i + 1 < nlen; i++)
        if (name[i] == '.' && name[i + 1] == '.' &&
            (i == 0 || name[i - 1] == '/' || name[i - 1] == '\\') &&
            (i + 2 == nlen || name[i + 2] == '/' || name[i + 2] == '\\'))
            bas_error(vm, "The path name format is invalid");
    size_t base = 0;
    for (size_t i = 0; i < nlen; i++)
        if (name[i] == '/' || name[i] == '\\')
            base = i + 1;
    int has_ext = memchr(name + base, '.', nlen - base) != NULL;
    snprintf(out, cap, "%.*s%s", (int)nlen, name, has_ext ? "" : ".bas");
    for (char *p = out; *p; p++)
        if (*p == '\\')
            *p = '/';
}

char *con_read_program(bas_vm *vm, const char *name, size_t nlen, size_t *len)
{
    char path[CON_PATH_MAX];
    con_file_name(vm, name, nlen, path, sizeof path);
    FILE *f = fopen(path, "rb");
    if (!f) {
        /* the firmware adds ".BAS" to the name; on a case-sensitive host
         * also try the upper-case extension */
        size_t pl = strlen(path);
        if (pl > 4 && strcmp(path + pl - 4, ".bas") == 0) {
            memcpy(path + pl - 4, ".BAS", 4);
            f = fopen(path, "rb");
        }
    }
    if (!f)
        bas_error(vm, "Could not find the file");
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap)
            break;
        char *nb = realloc(buf, cap * 2);
        if (!nb) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = nb;
        cap *= 2;
    }
    const char *msg = !buf ? "Not enough memory"
                    : ferror(f) ? "A hard error occurred in the low level disk I/O layer"
                    : NULL;
    fclose(f);
    if (msg) {
        free(buf);
        bas_error(vm, "%s", msg);
    }
    *len = n;
    return buf;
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
