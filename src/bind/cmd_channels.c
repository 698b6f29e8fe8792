/* cmd_channels.c - the files behind channels #1-#10: OPEN ... FOR INPUT /
 * OUTPUT / APPEND / RANDOM AS #n, CLOSE, FLUSH, SEEK, LOC(), LOF(), and the
 * core's channel hook (bas_channels) that PRINT #, INPUT #, LINE INPUT #,
 * INPUT$(n, #n) and EOF(#n) use. misc/FileIO.c's order of checks and texts;
 * docs/drives.md. */
#define _POSIX_C_SOURCE 200809L
#include "bind_int.h"
#include "files_int.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* The open file #n; "File number is not open" when it is not. */
static bind_file *open_file(bind_ctx *b, int n)
{
    bind_file *f = &bind_files_of(b)->ch[n];
    if (!f->f)
        bas_error(b->vm, "File number is not open");
    return f;
}

/* Raises the host's failure on file f as its drive says it. */
static _Noreturn void io_fail(bind_ctx *b, bind_file *f, int err)
{
    /* A: FilePutData turns any short littlefs write into LFS_ERR_IO, a full
     * flash too; B: FatFS's FR_DENIED covers a full card */
    fs_err e = f->drive == 0 ? FS_ERR_IO : fs_from_errno(err);
    bind_fs_fail(b, e, f->drive);
}

/* stdio needs a seek between reading and writing the same stream */
static void turn(bind_file *f, char op)
{
    if (f->last && f->last != op)
        fseek(f->f, 0, SEEK_CUR);
    f->last = op;
}

void bind_files_flush_a(bind_ctx *b)
{
    bind_files *t = b->files;
    for (int i = 1; t && i <= BIND_MAX_FILES; i++)
        if (t->ch[i].f && t->ch[i].drive == 0 && t->ch[i].last == 'w' &&
            fflush(t->ch[i].f) != 0)
            io_fail(b, &t->ch[i], errno);
}

/* A full A:: a write to f that would end at byte end needs blocks the
 * flash file system does not have. As the firmware's ErrorCheck, the file
 * is closed first (what was written before stays in it) and the write's
 * error raised; nothing of this write reaches the file. */
static void a_room(bind_ctx *b, bind_file *f, int64_t end)
{
    bind_files_flush_a(b); /* the tree's sizes as written so far */
    fs_err e = fs_room(&b->fs, &f->path, end);
    if (e) {
        FILE *fp = f->f;
        f->f = NULL;
        fclose(fp);
        bind_fs_fail(b, e, 0);
    }
    f->room = (end + FS_A_BLOCK - 1) / FS_A_BLOCK * FS_A_BLOCK;
}

static void ch_write(void *c, bas_vm *vm, int ch, const char *s, size_t n)
{
    (void)vm;
    bind_ctx *b = c;
    bind_file *f = open_file(b, ch);
    if (f->mode == 'I') /* FA_READ: FatFS FR_DENIED; littlefs LFS_ERR_IO */
        bind_fs_fail(b, f->drive ? FS_ERR_DENIED : FS_ERR_IO, f->drive);
    turn(f, 'w');
    if (f->drive == 0) {
        long pos = ftell(f->f);
        if (pos >= 0 && (int64_t)pos + (int64_t)n > f->room)
            a_room(b, f, (int64_t)pos + (int64_t)n);
    }
    errno = 0;
    if (fwrite(s, 1, n, f->f) != n || ferror(f->f)) {
        int e = errno ? errno : EIO;
        clearerr(f->f);
        io_fail(b, f, e);
    }
}

static int ch_read(void *c, bas_vm *vm, int ch)
{
    (void)vm;
    bind_ctx *b = c;
    bind_file *f = open_file(b, ch);
    if (f->mode == 'O' || f->mode == 'A') {
        if (f->drive == 0)
            bas_error(b->vm, "Bad file number"); /* LFS_ERR_BADF */
        bind_fs_fail(b, FS_ERR_DENIED, f->drive);
    }
    turn(f, 'r');
    int k = getc(f->f);
    if (k == EOF) {
        if (ferror(f->f)) {
            clearerr(f->f);
            io_fail(b, f, EIO);
        }
        return BAS_IN_EOF;
    }
    return k;
}

/* Size and position of f (writes flushed first). */
static void where(bind_ctx *b, bind_file *f, long *pos, long *size)
{
    if (f->last == 'w' && fflush(f->f) != 0)
        io_fail(b, f, errno);
    struct stat st;
    *pos = ftell(f->f);
    *size = fstat(fileno(f->f), &st) == 0 ? (long)st.st_size : 0;
}

static int ch_eof(void *c, bas_vm *vm, int ch)
{
    (void)vm;
    bind_ctx *b = c;
    bind_file *f = open_file(b, ch);
    long pos, size;
    where(b, f, &pos, &size);
    return pos >= size;
}

/* OPEN fname$ FOR INPUT | OUTPUT | APPEND | RANDOM AS [#]n */
static void cmd_open(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    int for_at = bas_arg_split_at(a, "FOR");
    int as_at = bas_arg_split_at(a, "AS");
    int n = bas_arg_count(a);
    if (!(n == 2 || n == 3 || n == 4))
        bas_error(vm, "Invalid syntax");
    size_t len;
    const char *name = bas_arg_str(a, 0, &len);
    if (len >= 5 && strncasecmp(name, "COM", 3) == 0 && name[3] >= '1' && name[3] <= '6' &&
        name[4] == ':')
        bas_error(vm, "Serial ports are not available on this computer");
    if (n != 3 || for_at != 1 || as_at != 2)
        bas_error(vm, "Invalid COM port"); /* what the firmware says to any other form */
    size_t wl;
    const char *w = bas_arg_text(a, 1, &wl);
    char mode = 0;
    const char *fmode = NULL;
    if (w) { /* one word: INPUT is a keyword token, not a name */
        if (wl == 5 && strncasecmp(w, "INPUT", 5) == 0)
            mode = 'I', fmode = "r";
        else if (wl == 6 && strncasecmp(w, "OUTPUT", 6) == 0)
            mode = 'O', fmode = "w";
        else if (wl == 6 && strncasecmp(w, "APPEND", 6) == 0)
            mode = 'A', fmode = "a";
        else if (wl == 6 && strncasecmp(w, "RANDOM", 6) == 0)
            mode = 'R', fmode = "r+";
    }
    if (!mode)
        bas_error(vm, "File access mode");
    int64_t fn = bas_arg_int(a, 2, INT64_MIN, INT64_MAX);
    if (fn < 1 || fn > BIND_MAX_FILES)
        bas_error(vm, "File number");
    bind_files *t = bind_files_of(b);
    if (t->ch[fn].f)
        bas_error(vm, "File number already open");
    fs_path p;
    bind_file_parse(b, name, len, NULL, &p);
    fs_err e;
    FILE *f = fs_open(&b->fs, &p, fmode, &e);
    if (!f)
        bind_fs_fail(b, e, p.drive);
    if (mode == 'A' || mode == 'R')
        fseek(f, 0, SEEK_END); /* both start at the end (the firmware seeks there) */
    t->ch[fn].f = f;
    t->ch[fn].mode = mode;
    t->ch[fn].drive = p.drive;
    t->ch[fn].last = 0;
    t->ch[fn].path = p;
    t->ch[fn].room = 0; /* the first write checks A:'s room */
}

/* Closes #n, raising a failed final write. */
static void close_one(bind_ctx *b, int n)
{
    bind_file *f = open_file(b, n);
    FILE *fp = f->f;
    f->f = NULL;
    errno = 0;
    if (fclose(fp) != 0) {
        bind_file copy = *f;
        io_fail(b, &copy, errno ? errno : EIO);
    }
}

/* CLOSE [#]n [, [#]n ...] */
static void cmd_close(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    int n = bas_arg_count(a);
    if (n == 0)
        bas_error(vm, "Invalid syntax");
    for (int i = 0; i < n; i++) {
        if (!bas_arg_present(a, i))
            bas_error(vm, "Invalid syntax");
        close_one(b, (int)bas_arg_int(a, i, 1, BIND_MAX_FILES));
    }
}

/* a [#]n of FLUSH, LOC, LOF: 0 the console, else 1..10 and open */
static int channel_arg(bind_ctx *b, bas_args *a)
{
    if (bas_arg_count(a) != 1)
        bas_error(b->vm, "Invalid syntax");
    int64_t n = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
    if (n == 0)
        return 0;
    if (n < 1 || n > BIND_MAX_FILES)
        bas_error(b->vm, "File number");
    open_file(b, (int)n);
    return (int)n;
}

/* FLUSH [#]n */
static void cmd_flush(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    bind_ctx *b = ctx(ud);
    int n = channel_arg(b, a);
    if (n == 0)
        return;
    bind_file *f = open_file(b, n);
    if (fflush(f->f) != 0)
        io_fail(b, f, errno);
}

/* SEEK [#]n, pos: pos 1 is the first byte */
static void cmd_seek(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (bas_arg_count(a) != 2)
        bas_error(vm, "Invalid syntax");
    int64_t n = bas_arg_int(a, 0, INT64_MIN, INT64_MAX);
    /* [compat] the firmware checks "open" with the range: "File number" */
    if (n < 1 || n > BIND_MAX_FILES || !bind_files_of(b)->ch[n].f)
        bas_error(vm, "File number");
    int64_t pos = bas_arg_int(a, 1, 1, 0x7FFFFFFF) - 1;
    bind_file *f = open_file(b, (int)n);
    if (f->last == 'w' && fflush(f->f) != 0)
        io_fail(b, f, errno);
    if (fseek(f->f, (long)pos, SEEK_SET) != 0)
        io_fail(b, f, errno);
    f->last = 0;
}

/* LOC(#n): the position, 1 for the first byte; LOC(#0) is 0 here */
static bas_value fun_loc(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    bind_ctx *b = ctx(ud);
    int n = channel_arg(b, a);
    if (n == 0)
        return bas_int(0);
    long pos, size;
    where(b, open_file(b, n), &pos, &size);
    return bas_int((int64_t)pos + 1);
}

/* LOF(#n): the size in bytes */
static bas_value fun_lof(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    bind_ctx *b = ctx(ud);
    int n = channel_arg(b, a);
    if (n == 0)
        return bas_int(0);
    long pos, size;
    where(b, open_file(b, n), &pos, &size);
    return bas_int((int64_t)size);
}

int bind_channels_register(bind_ctx *b, bas_vm *vm)
{
    bas_channels hook = {b, ch_write, ch_read, ch_eof};
    bas_set_channels(vm, &hook);
    if (bas_add_command(vm, "OPEN", cmd_open, b) || bas_add_command(vm, "CLOSE", cmd_close, b) ||
        bas_add_command(vm, "FLUSH", cmd_flush, b) || bas_add_command(vm, "SEEK", cmd_seek, b) ||
        bas_add_function(vm, "LOC", fun_loc, b, BAS_FN_BRACKETS) ||
        bas_add_function(vm, "LOF", fun_lof, b, BAS_FN_BRACKETS))
        return -1;
    return 0;
}
