/* cmd_chain.c - RUN [f$][, cmdline$] and CHAIN f$[, cmdline$] inside a
 * program, and MM.CMDLINE$. The new program is read through the drives
 * (bind_file_open, the sandbox; ".bas" added to a name without an
 * extension as the firmware's FileLoadProgram does), prepared by the CMM2
 * loader when it has directives (#INCLUDE ...), and handed to the core with
 * bas_replace_program: RUN starts it fresh, CHAIN keeps the variables. As
 * the firmware's ClearRuntime, every open file is closed first. At the
 * prompt src/console registers its own RUN over this one. */
#include "bind_files.h"
#include "bind_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* The file's text as the loader prepares it (malloc'd). Raises the file's
 * error, or the loader's message, at the RUN / CHAIN line. */
static char *read_program(bind_ctx *b, const char *name, size_t nlen, size_t *len)
{
    size_t n;
    char *buf = bind_file_read_all(b, name, nlen, ".bas", &n);
    bind_note_program_file(b, name, nlen);
    char err[128];
    char *text = bind_files_load_text(b, buf, n, len, err, sizeof err);
    free(buf);
    if (!text)
        bas_error(b->vm, "%s", err);
    return text;
}

/* RUN and CHAIN: [f$][, cmdline$]. keep = 1 for CHAIN. */
static void replace(bind_ctx *b, bas_vm *vm, bas_args *a, int keep)
{
    size_t nlen = 0, clen = 0;
    const char *name = NULL, *cmd = "";
    int n = bas_arg_empty(a) ? 0 : bas_arg_check(a, 1, 2);
    if (n >= 1 && bas_arg_present(a, 0))
        name = bas_arg_str(a, 0, &nlen);
    if (n == 2 && bas_arg_present(a, 1))
        cmd = bas_arg_str(a, 1, &clen);
    /* the firmware builds "\"name\",cmdline" in one string of 255 */
    if (nlen + clen + 3 > 255)
        bas_error(vm, "RUN command line too long");
    if (!name && keep)
        bas_error(vm, "Argument count");
    char *text;
    size_t len;
    if (name) {
        text = read_program(b, name, nlen, &len);
        bind_set_current(b, name, nlen, ".bas");
    } else { /* RUN alone: the program in memory again */
        len = b->prog_len;
        text = malloc(len ? len : 1);
        if (!text)
            bas_error(vm, "Not enough memory");
        if (len)
            memcpy(text, b->prog_text, len);
    }
    free(b->prog_text);
    b->prog_text = text;
    b->prog_len = len;
    memcpy(b->cmdline, cmd, clen);
    b->cmdline[clen] = 0;
    bind_files_close_all(b);
    if (!keep)
        bind_program_start(b);
    bas_replace_program(vm, text, len, keep);
}

void bind_run_file(bind_ctx *b, bas_vm *vm, const char *name, size_t nlen)
{
    size_t len;
    char *text = read_program(b, name, nlen, &len);
    bind_set_current(b, name, nlen, ".bas");
    free(b->prog_text);
    b->prog_text = text;
    b->prog_len = len;
    b->cmdline[0] = 0;
    bind_files_close_all(b);
    bind_program_start(b);
    bas_replace_program(vm, text, len, 0);
}

static void cmd_run(bas_vm *vm, bas_args *a, void *ud)
{
    replace(ctx(ud), vm, a, 0);
}

static void cmd_chain(bas_vm *vm, bas_args *a, void *ud)
{
    replace(ctx(ud), vm, a, 1);
}

static bas_value fun_cmdline(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    bind_ctx *b = ctx(ud);
    return bas_string(b->cmdline, strlen(b->cmdline));
}

int bind_set_program_text(bind_ctx *b, const char *text, size_t len, const char *cmdline)
{
    char *copy = malloc(len ? len : 1);
    if (!copy)
        return -1;
    if (len)
        memcpy(copy, text, len);
    free(b->prog_text);
    b->prog_text = copy;
    b->prog_len = len;
    snprintf(b->cmdline, sizeof b->cmdline, "%s", cmdline ? cmdline : "");
    return 0;
}

int bind_chain_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "RUN", cmd_run, b) ||
           bas_add_command(vm, "CHAIN", cmd_chain, b) ||
           bas_add_function(vm, "MM.CMDLINE$", fun_cmdline, b, BAS_FN_BARE);
}
