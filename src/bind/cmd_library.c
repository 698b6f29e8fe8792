/* cmd_library.c - LIBRARY SAVE / DELETE / LIST [ALL] / DISK SAVE f$ /
 * DISK LOAD f$ (cmd_library in the firmware's core/MM_Misc.c). The library
 * is program text kept in flash slot 3 of the per-user store (flash.c,
 * slot3.lib); the interpreter loads it before every program
 * (bas_set_library), so its SUBs, FUNCTIONs and CONSTs are every program's
 * and its code outside SUBs runs first at each RUN. Every form is for the
 * prompt only, as on the device. docs/drives.md. */
#include "bind_files.h"
#include "bind_int.h"
#include "flash_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LIB_SLOT BIND_FLASH_SLOTS

static bind_ctx *ctx(void *ud)
{
    return ud;
}

static void say(bind_ctx *b, const char *s)
{
    bas_channel_write(b->vm, 0, s, strlen(s));
}

/* The library's text (malloc'd, *len bytes), NULL when there is none. */
static char *library_text(size_t *len)
{
    int kind;
    char *t = flash_read(LIB_SLOT, &kind, len);
    if (t && kind != SLOT_LIBRARY) {
        free(t);
        t = NULL;
    }
    return t;
}

/* Growable output text; a failed growth sets oom and drops the rest. */
typedef struct text {
    char *p;
    size_t n, cap;
    int oom;
} text;

static void put(text *o, const char *s, size_t n)
{
    if (o->oom || n == 0)
        return;
    if (o->n + n > o->cap) {
        size_t c = o->cap ? o->cap * 2 : 4096;
        while (c < o->n + n)
            c *= 2;
        char *q = realloc(o->p, c);
        if (!q) {
            o->oom = 1;
            return;
        }
        o->p = q;
        o->cap = c;
    }
    memcpy(o->p + o->n, s, n);
    o->n += n;
}

/* 1 if s[i..n) starts with the word REM (any case) ending there. */
static int is_rem(const char *s, size_t i, size_t n)
{
    if (i + 3 > n)
        return 0;
    if ((s[i] | 32) != 'r' || (s[i + 1] | 32) != 'e' || (s[i + 2] | 32) != 'm')
        return 0;
    return i + 3 == n || s[i + 3] == ' ' || s[i + 3] == ':';
}

/* One program line as LIBRARY SAVE compresses it into o: blanks at the
 * ends dropped, runs of blanks outside strings made one, a ' comment and
 * a REM statement cut off; a line left empty is dropped. */
static void compress_line(text *o, const char *s, size_t n)
{
    char buf[512];
    size_t k = 0, i = 0;
    int quote = 0, stmt_start = 1;
    while (i < n && s[i] == ' ')
        i++;
    for (; i < n && k < sizeof buf - 1; i++) {
        char c = s[i];
        if (c == '\t')
            c = ' ';
        if (c == '"')
            quote = !quote;
        if (!quote) {
            if (c == '\'')
                break;
            if (stmt_start && is_rem(s, i, n))
                break;
            if (c == ' ' && k && buf[k - 1] == ' ')
                continue;
            if (c == ':')
                stmt_start = 1;
            else if (c != ' ')
                stmt_start = 0;
        }
        buf[k++] = c;
    }
    while (k && buf[k - 1] == ' ')
        k--;
    while (k && buf[k - 1] == ':') { /* "x = 1 : ' note" leaves a bare ':' */
        k--;
        while (k && buf[k - 1] == ' ')
            k--;
    }
    if (k == 0)
        return;
    put(o, buf, k);
    put(o, "\n", 1);
}

/* The library and the interpreter's copy become t (len bytes). */
static void set_library(bind_ctx *b, const char *t, size_t len)
{
    if (bas_set_library(b->vm, t, len))
        bas_error(b->vm, "Not enough memory");
}

/* LIBRARY SAVE: the program in memory, compressed, appended to the
 * library; then the program is gone (the firmware's NEW). */
static void lib_save(bind_ctx *b, bas_vm *vm)
{
    bind_flash *fl = flash_of(b);
    if (!fl->has_pm) /* no prompt: cannot be reached (prompt only) */
        bas_error(vm, "Invalid in a program");
    size_t plen;
    const char *prog = fl->pm.get(fl->pm.ctx, &plen);
    if (plen == 0)
        return; /* no program: nothing happens */
    int kind = flash_kind(LIB_SLOT);
    if (kind != SLOT_EMPTY && kind != SLOT_LIBRARY)
        bas_error(vm, "Flash Slot %d already in use", LIB_SLOT);
    text o = {0};
    size_t olen = 0;
    char *old = library_text(&olen);
    put(&o, old, olen);
    free(old);
    for (size_t i = 0; i < plen;) {
        size_t j = i;
        while (j < plen && prog[j] != '\n')
            j++;
        size_t e = j;
        if (e > i && prog[e - 1] == '\r')
            e--;
        compress_line(&o, prog + i, e - i);
        i = j + 1;
    }
    if (o.oom) {
        free(o.p);
        bas_error(vm, "Not enough memory");
    }
    if (o.n > BIND_FLASH_SLOT_BYTES) {
        free(o.p);
        bas_error(vm, "Library too big");
    }
    const char *msg = o.n ? flash_write(b, LIB_SLOT, SLOT_LIBRARY, o.p, o.n) : NULL;
    if (msg) {
        free(o.p);
        bas_error(vm, "%s", msg);
    }
    if (bas_set_library(vm, o.p, o.n)) {
        free(o.p);
        bas_error(vm, "Not enough memory");
    }
    free(o.p);
    char line[64];
    snprintf(line, sizeof line, "Library Saved %zu bytes\n", o.n);
    say(b, line);
    if (fl->pm.set(fl->pm.ctx, vm, "", 0)) /* NEW */
        bas_error(vm, "Not enough memory");
}

/* LIBRARY LIST [ALL]: the library as LIST shows it. [compat] without page
 * breaks, as FLASH LIST n. */
static void lib_list(bind_ctx *b)
{
    size_t len;
    char *t = library_text(&len);
    if (!t)
        return;
    flash_list_text(b, t, len);
}

/* LIBRARY DISK SAVE f$: the library into a file (".lib" added). */
static void lib_disk_save(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    size_t nlen, len;
    const char *name = bas_arg_str(a, 0, &nlen);
    char *t = library_text(&len);
    if (!t)
        bas_error(vm, "No library to store");
    fs_path p;
    bind_file_parse(b, name, nlen, ".lib", &p);
    fs_err e = fs_room(&b->fs, &p, (int64_t)len);
    FILE *f = e ? NULL : fs_open(&b->fs, &p, "w", &e);
    if (!f) {
        free(t);
        bind_fs_fail(b, e, p.drive);
    }
    size_t w = fwrite(t, 1, len, f);
    free(t);
    if (fclose(f) != 0 || w != len)
        bind_fs_fail(b, FS_ERR_IO, p.drive);
}

/* LIBRARY DISK LOAD f$: a file (".lib" added) becomes the library,
 * whatever slot 3 held, as on the device. */
static void lib_disk_load(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    size_t nlen, len;
    const char *name = bas_arg_str(a, 0, &nlen);
    char *d = bind_file_read_all(b, name, nlen, ".lib", &len);
    if (len > BIND_FLASH_SLOT_BYTES) {
        free(d);
        bas_error(vm, "File size %zu should be %d or less", len, BIND_FLASH_SLOT_BYTES);
    }
    const char *msg = flash_write(b, LIB_SLOT, SLOT_LIBRARY, d, len);
    if (msg) {
        free(d);
        bas_error(vm, "%s", msg);
    }
    int bad = bas_set_library(vm, d, len);
    free(d);
    if (bad)
        bas_error(vm, "Not enough memory");
}

static void prompt_only(bas_vm *vm)
{
    if (!bas_at_prompt(vm))
        bas_error(vm, "Invalid in a program");
}

static void cmd_library(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    flash_of(b);
    if (bas_arg_word(a, "SAVE")) {
        prompt_only(vm);
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid syntax");
        lib_save(b, vm);
    } else if (bas_arg_word(a, "DELETE")) {
        prompt_only(vm);
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid syntax");
        if (flash_kind(LIB_SLOT) != SLOT_LIBRARY)
            return;
        const char *msg = flash_erase(b, LIB_SLOT);
        if (msg)
            bas_error(vm, "%s", msg);
        set_library(b, NULL, 0);
    } else if (bas_arg_word(a, "LIST")) {
        bas_arg_word(a, "ALL"); /* ALL: no page breaks, which LIST here never makes */
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid syntax");
        prompt_only(vm);
        lib_list(b);
    } else if (bas_arg_words(a, "DISK SAVE")) {
        if (bas_arg_count(a) != 1)
            bas_error(vm, "Invalid syntax");
        prompt_only(vm);
        lib_disk_save(b, vm, a);
    } else if (bas_arg_words(a, "DISK LOAD")) {
        if (bas_arg_count(a) != 1)
            bas_error(vm, "Invalid syntax");
        prompt_only(vm);
        lib_disk_load(b, vm, a);
    } else {
        bas_error(vm, "Invalid syntax");
    }
}

int bind_library_register(bind_ctx *b, bas_vm *vm)
{
    size_t len;
    char *t = library_text(&len);
    int bad = t && bas_set_library(vm, t, len);
    free(t);
    return bad || bas_add_command(vm, "LIBRARY", cmd_library, b) ? -1 : 0;
}
