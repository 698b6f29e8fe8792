/* cmd_cmm2.c - CMM2 LOAD f$ [, R] and CMM2 RUN [f$] [, cmdline$] inside a
 * program (the firmware's cmd_loadCMM2 / cmd_RunCMM2): the file is always
 * prepared by the CMM2 loader (include.c), whether or not it has
 * directives, and its folder becomes its drive's current folder, as
 * FileLoadCMM2Program does. At the prompt src/console registers its own
 * CMM2 over this one (the program memory is the prompt's). */
#include "bind_files.h"
#include "bind_int.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

char *bind_cmm2_read(bind_ctx *b, const char *name, size_t nlen, int message, size_t *len)
{
    fs_path p;
    bind_file_parse(b, name, nlen, ".bas", &p);
    /* the device's chdir to the program's folder takes the current drive
     * only, so a program on the other drive is refused */
    if (p.drive != b->fs.cur)
        bas_error(b->vm, "Only valid on current drive");
    fs_err e;
    FILE *f = fs_open(&b->fs, &p, "r", &e);
    if (!f)
        bind_fs_fail(b, e, p.drive);
    size_t n = 0;
    char *src = fs_read_stream(f, &n);
    int bad = !src && ferror(f);
    fclose(f);
    if (!src)
        bas_error(b->vm, "%s", bad ? fs_message(&b->fs, FS_ERR_IO, p.drive) : "Not enough memory");
    /* chdir(pp): the program's folder is current on its drive, so its
     * #INCLUDEs and the files it opens are found beside it */
    fs_path dir = p;
    char *slash = strrchr(dir.rel, '/');
    if (slash == dir.rel)
        dir.rel[1] = 0;
    else if (slash)
        *slash = 0;
    e = fs_chdir(&b->fs, &dir);
    if (e) {
        free(src);
        bind_fs_fail(b, e, dir.drive);
    }
    char err[128];
    char *text = bind_files_cmm2_text(b, src, n, message, len, err, sizeof err);
    if (text) { /* named before the chdir: the current folder has moved */
        snprintf(b->current, sizeof b->current, "%c:%s", 'A' + p.drive, p.rel);
        const char *last = strrchr(p.rel, '/');
        int k = last ? (int)(last - p.rel) : 0;
        snprintf(b->prog_dir, sizeof b->prog_dir, "%c:%.*s/", 'A' + p.drive, k, p.rel);
    }
    free(src);
    if (!text)
        bas_error(b->vm, "%s", err);
    return text;
}

/* The program text becomes text and runs from a fresh start, with
 * cmdline (clen bytes) as MM.CMDLINE$. */
static _Noreturn void run_text(bind_ctx *b, bas_vm *vm, char *text, size_t len,
                               const char *cmd, size_t clen)
{
    free(b->prog_text);
    b->prog_text = text;
    b->prog_len = len;
    memcpy(b->cmdline, cmd, clen);
    b->cmdline[clen] = 0;
    bind_files_close_all(b);
    bind_program_start(b);
    bas_replace_program(vm, text, len, 0);
}

static void cmd_cmm2(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (bas_arg_word(a, "LOAD")) {
        int n = bas_arg_check(a, 1, 2);
        if (n == 2) {
            size_t l;
            const char *t = bas_arg_text(a, 1, &l);
            if (!t || toupper((unsigned char)t[0]) != 'R')
                bas_error(vm, "Invalid syntax");
        } else if (!bas_at_prompt(vm)) {
            bas_error(vm, "Invalid in a program");
        }
        size_t nlen, len;
        const char *name = bas_arg_str(a, 0, &nlen);
        char *text = bind_cmm2_read(b, name, nlen, 1, &len);
        if (n == 1) { /* at the prompt without the prompt's own CMM2 */
            free(b->prog_text);
            b->prog_text = text;
            b->prog_len = len;
            return;
        }
        run_text(b, vm, text, len, "", 0);
    } else if (bas_arg_word(a, "RUN")) {
        size_t nlen = 0, clen = 0;
        const char *name = NULL, *cmd = "";
        int n = bas_arg_empty(a) ? 0 : bas_arg_check(a, 1, 2);
        if (n >= 1 && bas_arg_present(a, 0))
            name = bas_arg_str(a, 0, &nlen);
        if (n == 2 && bas_arg_present(a, 1))
            cmd = bas_arg_str(a, 1, &clen);
        if (nlen + clen + 3 > 255) /* "\"name\",cmdline" in one string */
            bas_error(vm, "RUN command line too long");
        size_t len;
        char *text;
        if (name) {
            text = bind_cmm2_read(b, name, nlen, 0, &len);
        } else { /* the program in memory again */
            len = b->prog_len;
            text = malloc(len ? len : 1);
            if (!text)
                bas_error(vm, "Not enough memory");
            if (len)
                memcpy(text, b->prog_text, len);
        }
        run_text(b, vm, text, len, cmd, clen);
    } else {
        bas_error(vm, "Unknown command");
    }
}

int bind_cmm2_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "CMM2", cmd_cmm2, b);
}
