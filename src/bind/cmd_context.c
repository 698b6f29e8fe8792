/* cmd_context.c - the SAVE and LOAD forms that move memory and variables
 * to and from files (misc/FileIO.c's cmd_save / cmd_load): SAVE DATA f$,
 * addr%, n% / LOAD DATA f$, addr% over the memory model (bas.h's
 * bas_mem_span: only bytes inside a variable can be read or written),
 * SAVE CONTEXT [CLEAR] / LOAD CONTEXT [KEEP] (the global variables in
 * A:/.vars, bas_context_save / bas_context_load), SAVE PERSISTENT n% and
 * MM.PERSISTENT / MM.INFO(PERSISTENT) (a value kept while raymite runs:
 * the device keeps it across a reset, not a power cycle). */
#include "bind_files.h"
#include "bind_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CONTEXT_FILE "A:/.vars"

static void write_all(bind_ctx *b, const char *name, size_t nlen, const void *d, size_t n,
                      const char *ext)
{
    int drive;
    FILE *f = bind_file_create(b, name, nlen, ext, (int64_t)n, &drive);
    size_t w = n ? fwrite(d, 1, n, f) : 0;
    int bad = fclose(f) != 0 || w != n;
    if (bad) /* a full disk, ulimit -f: the drive's write error */
        bind_fs_fail(b, FS_ERR_IO, drive);
}

/* SAVE CONTEXT [CLEAR]: the variables into A:/.vars, the old one replaced;
 * CLEAR then removes them. */
static void save_context(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    int clear = bas_arg_word(a, "CLEAR");
    if (!bas_arg_empty(a))
        bas_error(vm, "Invalid syntax");
    if (clear && bas_in_sub(vm))
        bas_error(vm, "SAVE CONTEXT CLEAR is not valid in a subroutine");
    size_t len;
    char *buf = bas_context_save(vm, &len);
    if (!buf)
        bas_error(vm, "Not enough memory");
    int64_t total, free_b;
    fs_err e = fs_space(&b->fs, 0, &total, &free_b);
    if (e) {
        free(buf);
        bind_fs_fail(b, e, 0);
    }
    fs_path p;
    fs_info st;
    bind_file_parse(b, CONTEXT_FILE, strlen(CONTEXT_FILE), NULL, &p);
    if (fs_stat(&b->fs, &p, &st) == FS_OK && !st.is_dir) /* replaced: its blocks free */
        free_b += (st.size + FS_A_BLOCK - 1) / FS_A_BLOCK * FS_A_BLOCK;
    if ((int64_t)len >= free_b) {
        free(buf);
        bas_error(vm, "Not enough free space on A: drive: %zu needed", len);
    }
    FILE *f = fs_open(&b->fs, &p, "w", &e);
    if (!f) {
        free(buf);
        bind_fs_fail(b, e, 0);
    }
    size_t w = fwrite(buf, 1, len, f);
    free(buf);
    if (fclose(f) != 0 || w != len)
        bind_fs_fail(b, FS_ERR_IO, 0);
    if (clear)
        bas_clear_vars(vm);
}

/* LOAD CONTEXT [KEEP]: the variables of A:/.vars replace the program's;
 * the file is removed unless KEEP. A missing file is the firmware's
 * "Internal error"; [compat] so is a file that is not one SAVE CONTEXT
 * wrote (the firmware would read it into its tables as it is). */
static void load_context(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    int keep = bas_arg_word(a, "KEEP");
    if (!bas_arg_empty(a))
        bas_error(vm, "Invalid syntax");
    if (bas_in_sub(vm))
        bas_error(vm, "LOAD CONTEXT is not valid in a subroutine");
    fs_path p;
    bind_file_parse(b, CONTEXT_FILE, strlen(CONTEXT_FILE), NULL, &p);
    fs_info st;
    if (fs_stat(&b->fs, &p, &st) != FS_OK || st.is_dir)
        bas_error(vm, "Internal error");
    size_t len;
    char *buf = bind_file_read_all(b, CONTEXT_FILE, strlen(CONTEXT_FILE), NULL, &len);
    int bad = bas_context_load(vm, buf, len);
    free(buf);
    if (bad)
        bas_error(vm, "Internal error");
    if (!keep)
        fs_remove(&b->fs, &p);
}

/* SAVE DATA f$, addr%, n%: n bytes of memory from addr into the file. */
static void save_data(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bas_arg_count(a) != 3)
        bas_error(vm, "Invalid syntax");
    size_t nlen;
    const char *name = bas_arg_str(a, 0, &nlen);
    int64_t addr = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    int64_t n = bas_arg_int(a, 2, 1, 0x7FFFFFFF);
    const uint8_t *src = bas_mem_span(vm, addr, (size_t)n);
    write_all(b, name, nlen, src, (size_t)n, NULL);
}

/* LOAD DATA f$, addr%: the whole file into memory from addr. All of it
 * must fit inside the variable addr is in (the firmware writes on past
 * it): the memory model's error else, and nothing is written. */
static void load_data(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bas_arg_count(a) != 2)
        bas_error(vm, "Invalid syntax");
    size_t nlen, len;
    const char *name = bas_arg_str(a, 0, &nlen);
    int64_t addr = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    fs_path p;
    fs_info st;
    bind_file_parse(b, name, nlen, NULL, &p);
    fs_err e = fs_stat(&b->fs, &p, &st);
    if (e)
        bind_fs_fail(b, e, p.drive);
    if (st.is_dir)
        bind_fs_fail(b, FS_ERR_IS_DIR, p.drive);
    uint8_t *dst = st.size > 0 ? bas_mem_span(vm, addr, (size_t)st.size) : NULL;
    char *buf = bind_file_read_all(b, name, nlen, NULL, &len);
    if (len > (size_t)st.size) /* grown since: what was checked */
        len = (size_t)st.size;
    if (len)
        memcpy(dst, buf, len);
    free(buf);
}

int bind_save_forms(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bas_arg_word(a, "PERSISTENT")) {
        bas_arg_check(a, 1, 1);
        b->persistent = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
    } else if (bas_arg_word(a, "CONTEXT")) {
        save_context(b, vm, a);
    } else if (bas_arg_word(a, "DATA")) {
        save_data(b, vm, a);
    } else {
        return 0;
    }
    return 1;
}

int bind_load_forms(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bas_arg_word(a, "CONTEXT"))
        load_context(b, vm, a);
    else if (bas_arg_word(a, "DATA"))
        load_data(b, vm, a);
    else
        return 0;
    return 1;
}

static bas_value fun_persistent(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_int(((bind_ctx *)ud)->persistent);
}

int bind_context_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_function(vm, "MM.PERSISTENT", fun_persistent, b, BAS_FN_BARE) ||
           bas_add_info(vm, "PERSISTENT", fun_persistent, b);
}
