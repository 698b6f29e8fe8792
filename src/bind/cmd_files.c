/* cmd_files.c - the file commands without channels: DRIVE, CWD$, CHDIR,
 * MKDIR, RMDIR, DIR$, FILES, KILL, RENAME, COPY (misc/FileIO.c's
 * behaviour and texts; docs/drives.md). Every name goes through src/fs. */
#define _POSIX_C_SOURCE 200809L
#include "bind_int.h"
#include "files_int.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* Console output of a command (FILES, COPY's "Copying ..."). */
static void say(bind_ctx *b, const char *s)
{
    bas_channel_write(b->vm, 0, s, strlen(s));
}

/* Argument i as a file name string; *len gets its length. */
static const char *name_arg(bas_args *a, int i, size_t *len)
{
    return bas_arg_str(a, i, len);
}

/* The drive a name's prefix selects ("A:..." / "B:..."), else the current
 * one: the firmware's drivecheck, for its "Only valid on current drive". */
static int drive_named(bind_ctx *b, const char *s, size_t len)
{
    if (len >= 2 && s[1] == ':' && (len == 2 || s[2] == '/' || s[2] == '\\')) {
        int c = toupper((unsigned char)s[0]);
        if (c == 'A')
            return 0;
        if (c == 'B')
            return 1;
        if (c == 'C')
            bas_error(b->vm, "Invalid disk");
    }
    return b->fs.cur;
}

static void current_drive_only(bind_ctx *b, const char *s, size_t len)
{
    if (drive_named(b, s, len) != b->fs.cur)
        bas_error(b->vm, "Only valid on current drive");
}

static void parse_or_fail(bind_ctx *b, const char *s, size_t len, fs_path *p)
{
    bind_file_parse(b, s, len, NULL, p);
}

static void check(bind_ctx *b, fs_err e, int drive)
{
    if (e)
        bind_fs_fail(b, e, drive);
}

/* DRIVE "A:" | "B:" | "A:/FORMAT" */
static void cmd_drive(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    bas_arg_check(a, 1, 1);
    size_t len;
    const char *s = bas_arg_str(a, 0, &len);
    char up[16];
    if (len >= sizeof up)
        bas_error(vm, "Invalid syntax");
    for (size_t i = 0; i < len; i++)
        up[i] = (char)toupper((unsigned char)s[i]);
    up[len] = 0;
    int64_t t, f;
    if (strcmp(up, "A:/FORMAT") == 0) {
        b->fs.cur = 0;
        check(b, fs_format(&b->fs, 0), 0);
    } else if (strcmp(up, "A:") == 0 || strcmp(up, "B:") == 0) {
        int d = up[0] - 'A';
        check(b, fs_space(&b->fs, d, &t, &f), d); /* the folder is there */
        b->fs.cur = d;
    } else
        bas_error(vm, "Invalid syntax");
}

static bas_value fun_cwd(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    bind_ctx *b = ctx(ud);
    char *buf = bind_files_of(b)->sbuf;
    fs_cwd_text(&b->fs, buf);
    return bas_string(buf, strlen(buf));
}

/* CHDIR, MKDIR, RMDIR dir$: on the current drive only */
static void dir_cmd(bas_args *a, bind_ctx *b, fs_err (*op)(fs_ctx *, const fs_path *))
{
    bas_arg_check(a, 1, 1);
    size_t len;
    const char *s = name_arg(a, 0, &len);
    current_drive_only(b, s, len);
    if (len == 0 && op == fs_chdir)
        return; /* the firmware: nothing to do */
    fs_path p;
    parse_or_fail(b, s, len, &p);
    check(b, op(&b->fs, &p), p.drive);
}

static void cmd_chdir(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    dir_cmd(a, ctx(ud), fs_chdir);
}

static void cmd_mkdir(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    dir_cmd(a, ctx(ud), fs_mkdir);
}

static void cmd_rmdir(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    dir_cmd(a, ctx(ud), fs_rmdir);
}

/* DIR$(fspec [, FILE | DIR | ALL]) starts a search, DIR$() continues it */
static bas_value fun_dir(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    bind_files *t = bind_files_of(b);
    int n = bas_arg_check(a, 0, 2);
    if (n > 0) {
        int what = FS_LIST_FILES;
        if (n == 2) {
            size_t wl;
            const char *w = bas_arg_text(a, 1, &wl);
            if (bas_arg_is_word(a, 1) && wl == 3 && strncasecmp(w, "DIR", 3) == 0)
                what = FS_LIST_DIRS;
            else if (bas_arg_is_word(a, 1) && wl == 4 && strncasecmp(w, "FILE", 4) == 0)
                what = FS_LIST_FILES;
            else if (bas_arg_is_word(a, 1) && wl == 3 && strncasecmp(w, "ALL", 3) == 0)
                what = FS_LIST_FILES | FS_LIST_DIRS;
            else
                bas_error(vm, "Invalid flag specification");
        }
        size_t len;
        const char *s = name_arg(a, 0, &len);
        fs_path dir;
        char pat[FS_NAME_MAX + 2];
        fs_err e = fs_parse_pattern(&b->fs, s, len, &dir, pat);
        if (e)
            bind_fs_fail(b, e, b->fs.cur);
        fs_list_free(&t->dir);
        t->dir_next = 0;
        check(b, fs_list_dir(&b->fs, &dir, pat, what, &t->dir), dir.drive);
    }
    if (t->dir_next >= t->dir.n) {
        fs_list_free(&t->dir);
        t->dir_next = 0;
        return bas_string("", 0);
    }
    const char *name = t->dir.e[t->dir_next++].name;
    return bas_string(name, strlen(name));
}

/* FILES's sort orders (the firmware's comparators) */
static int by_name(const void *x, const void *y)
{
    const fs_entry *p = x, *q = y;
    if (p->info.is_dir != q->info.is_dir)
        return q->info.is_dir - p->info.is_dir; /* 'D' before 'F' */
    return strcasecmp(p->name, q->name);
}

static int by_time(const void *x, const void *y)
{
    const fs_entry *p = x, *q = y;
    int64_t a = p->info.is_dir ? INT64_MAX : p->info.mtime;
    int64_t c = q->info.is_dir ? INT64_MAX : q->info.mtime;
    return a < c ? 1 : a > c ? -1 : by_name(x, y); /* newest first */
}

static int by_size(const void *x, const void *y)
{
    const fs_entry *p = x, *q = y;
    return p->info.size < q->info.size ? -1 : p->info.size > q->info.size ? 1 : by_name(x, y);
}

static int by_type(const void *x, const void *y)
{
    const fs_entry *p = x, *q = y;
    if (p->info.is_dir != q->info.is_dir)
        return q->info.is_dir - p->info.is_dir;
    const char *ea = strrchr(p->name, '.'), *eb = strrchr(q->name, '.');
    if (!ea && !eb)
        return strcasecmp(p->name, q->name);
    if (!ea)
        return -1;
    if (!eb)
        return 1;
    int r = strcasecmp(ea, eb);
    return r ? r : strcasecmp(p->name, q->name);
}

#define FILES_PAGE_LINES 23

/* FILES [fspec$] [, NAME | TIME | SIZE | TYPE] */
static void cmd_files(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    int n = bas_arg_count(a);
    if (n != 0 && n != 1 && n != 2)
        bas_error(vm, "Invalid syntax");
    int (*order)(const void *, const void *) = by_name;
    if (n == 2) {
        size_t wl;
        const char *w = bas_arg_text(a, 1, &wl);
        if (!bas_arg_is_word(a, 1))
            bas_error(vm, "Invalid syntax");
        if (wl == 4 && strncasecmp(w, "NAME", 4) == 0)
            order = by_name;
        else if (wl == 4 && strncasecmp(w, "TIME", 4) == 0)
            order = by_time;
        else if (wl == 4 && strncasecmp(w, "SIZE", 4) == 0)
            order = by_size;
        else if (wl == 4 && strncasecmp(w, "TYPE", 4) == 0)
            order = by_type;
        else
            bas_error(vm, "Invalid syntax");
    }
    fs_path dir;
    char pat[FS_NAME_MAX + 2];
    fs_err e;
    if (n == 0 || !bas_arg_present(a, 0)) {
        e = fs_parse_pattern(&b->fs, "", 0, &dir, pat);
    } else {
        size_t len;
        const char *s = name_arg(a, 0, &len);
        e = fs_parse_pattern(&b->fs, s, len, &dir, pat);
    }
    if (e)
        bind_fs_fail(b, e, b->fs.cur);
    fs_list l;
    check(b, fs_list_dir(&b->fs, &dir, pat, FS_LIST_FILES | FS_LIST_DIRS, &l), dir.drive);
    if (l.n > 1)
        qsort(l.e, l.n, sizeof *l.e, order);
    char line[FS_NAME_MAX + 64];
    snprintf(line, sizeof line, "%c:%s\n", 'A' + dir.drive, dir.rel);
    say(b, line);
    size_t dirs = 0;
    int shown = 3, paging = 1; /* the firmware's ListCnt after the heading */
    for (size_t i = 0; i < l.n; i++) {
        const fs_entry *en = &l.e[i];
        if (en->info.is_dir) {
            dirs++;
            snprintf(line, sizeof line, "   <DIR>  %s\n", en->name);
        } else {
            time_t tt = (time_t)en->info.mtime;
            struct tm tm;
            localtime_r(&tt, &tm);
            snprintf(line, sizeof line, "%02d:%02d %02d-%02d-%04d %10lld  %s\n", tm.tm_hour,
                     tm.tm_min, tm.tm_mday, tm.tm_mon + 1, tm.tm_year + 1900,
                     (long long)en->info.size, en->name);
        }
        say(b, line);
        /* a pause every screen full: OPTION DISPLAY's 24 lines less the
         * one the 480-line screen's whole rows of font 1 leave */
        if (paging && ++shown >= FILES_PAGE_LINES) {
            say(b, "PRESS ANY KEY ...");
            int k = bas_console_key(vm);
            say(b, "\r                 \r");
            if (k == 3) { /* Ctrl-C: the listing ends there */
                fs_list_free(&l);
                return;
            }
            paging = k != BAS_IN_EOF; /* [compat] no key can come: no more pauses */
            shown = 2;
        }
    }
    size_t files = l.n - dirs;
    int drive = dir.drive;
    fs_list_free(&l);
    snprintf(line, sizeof line, "%zu director%s, %zu file%s", dirs, dirs == 1 ? "y" : "ies",
             files, files == 1 ? "" : "s");
    say(b, line);
    if (drive == 0) {
        int64_t total, free_b;
        bind_files_flush_a(b);
        if (fs_space(&b->fs, 0, &total, &free_b) == FS_OK) {
            snprintf(line, sizeof line, ", %lld bytes free", (long long)free_b);
            say(b, line);
        }
    }
    say(b, "\n");
}

/* A Y or N from the console, echoed (the firmware ignores other keys). No
 * key left to come counts as N: nothing is removed that was not agreed. */
static int ask_yes(bind_ctx *b)
{
    for (;;) {
        int k = bas_console_key(b->vm);
        if (k == BAS_IN_EOF) {
            say(b, "\n");
            return 0;
        }
        k = toupper(k);
        if (k == 'Y' || k == 'N') {
            char e[2] = {(char)k, 0};
            say(b, e);
            return k == 'Y';
        }
    }
}

/* "/dir" of a folder path (the firmware's fromdir) into out. */
static void dir_text(const fs_path *p, char *out, size_t cap)
{
    snprintf(out, cap, "%s", p->rel);
}

/* KILL pattern [, ALL] at the prompt: each matching file (folders never)
 * asked for with Y/N, or all of them after one question. In a program:
 * "Invalid in a program" (the firmware's order: the pattern is parsed
 * first). */
static void bulk_kill(bind_ctx *b, bas_vm *vm, bas_args *a, const char *s, size_t len,
                      int n)
{
    fs_path dir;
    char pat[FS_NAME_MAX + 2];
    fs_err e = fs_parse_pattern(&b->fs, s, len, &dir, pat);
    if (e)
        bind_fs_fail(b, e, b->fs.cur);
    if (!bas_at_prompt(vm))
        bas_error(vm, "Invalid in a program");
    fs_info st;
    char where[FS_NAME_MAX + 8];
    dir_text(&dir, where, sizeof where);
    if (dir.rel[1] && (fs_stat(&b->fs, &dir, &st) != FS_OK || !st.is_dir))
        bas_error(vm, "%s not a directory", where);
    int all = 0;
    if (n == 2) {
        size_t wl;
        const char *w = bas_arg_text(a, 1, &wl);
        all = bas_arg_is_word(a, 1) && wl == 3 && strncasecmp(w, "ALL", 3) == 0;
    }
    char line[3 * FS_NAME_MAX];
    if (all) {
        snprintf(line, sizeof line, "Deleting %s from %c:%s\nAre you sure ? (Y/N) ", pat,
                 'A' + dir.drive, where);
        say(b, line);
        int yes = ask_yes(b);
        say(b, "\n");
        if (!yes)
            return;
    }
    fs_list l;
    check(b, fs_list_dir(&b->fs, &dir, pat, FS_LIST_FILES, &l), dir.drive);
    for (size_t i = 0; i < l.n; i++) {
        snprintf(line, sizeof line, "Deleting %s%s", l.e[i].name, all ? "" : " ? (Y/N) ");
        say(b, line);
        int yes = all || ask_yes(b);
        say(b, "\n");
        if (!yes)
            continue;
        fs_path f;
        char full[2 * FS_NAME_MAX + 8];
        snprintf(full, sizeof full, "%c:%s/%s", 'A' + dir.drive, dir.rel[1] ? dir.rel : "",
                 l.e[i].name);
        e = fs_parse(&b->fs, full, strlen(full), &f);
        if (!e)
            e = fs_remove(&b->fs, &f);
        if (e) {
            fs_list_free(&l);
            bind_fs_fail(b, e, dir.drive);
        }
    }
    fs_list_free(&l);
}

/* KILL file$ [, ALL] */
static void cmd_kill(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    int n = bas_arg_check(a, 1, 2);
    size_t len;
    const char *s = name_arg(a, 0, &len);
    if (fs_has_wild(s, len)) {
        bulk_kill(b, vm, a, s, len, n);
        return;
    }
    fs_path p;
    parse_or_fail(b, s, len, &p);
    check(b, fs_remove(&b->fs, &p), p.drive);
}

/* RENAME old$ AS new$: both on the current drive */
static void cmd_rename(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (bas_arg_split_at(a, "AS") != 1 || bas_arg_count(a) != 2)
        bas_error(vm, "Invalid syntax");
    size_t l1, l2;
    const char *s1 = name_arg(a, 0, &l1);
    current_drive_only(b, s1, l1);
    fs_path from, to;
    parse_or_fail(b, s1, l1, &from);
    const char *s2 = name_arg(a, 1, &l2);
    current_drive_only(b, s2, l2);
    parse_or_fail(b, s2, l2, &to);
    check(b, fs_rename(&b->fs, &from, &to), from.drive);
}

/* COPY pattern TO dir$ at the prompt: every matching file (folders never)
 * into the folder dir$, "Copying NAME" for each, as the firmware's bulk
 * copy (no question asked). Its order of checks: dir$ is a folder, the
 * pattern parses, not in a program, the source folder exists, the two
 * folders differ. */
static void bulk_copy(bind_ctx *b, bas_vm *vm, const char *s1, size_t l1, const char *s2,
                      size_t l2)
{
    fs_path to, dir;
    fs_info st;
    fs_err e = fs_parse(&b->fs, s2, l2, &to);
    if (e)
        bind_fs_fail(b, e, b->fs.cur);
    if (to.rel[1] && (fs_stat(&b->fs, &to, &st) != FS_OK || !st.is_dir))
        bas_error(vm, "%.*s not a directory", (int)l2, s2);
    char pat[FS_NAME_MAX + 2];
    if ((e = fs_parse_pattern(&b->fs, s1, l1, &dir, pat)) != FS_OK)
        bind_fs_fail(b, e, b->fs.cur);
    if (!bas_at_prompt(vm))
        bas_error(vm, "Invalid in a program");
    if (dir.rel[1] && (fs_stat(&b->fs, &dir, &st) != FS_OK || !st.is_dir))
        bas_error(vm, "%s not a directory", dir.rel);
    if (dir.drive == to.drive && strcasecmp(dir.rel, to.rel) == 0)
        bas_error(vm, "Source and destination are the same");
    fs_list l;
    check(b, fs_list_dir(&b->fs, &dir, pat, FS_LIST_FILES, &l), dir.drive);
    char line[FS_NAME_MAX + 16];
    for (size_t i = 0; i < l.n; i++) {
        snprintf(line, sizeof line, "Copying %s\n", l.e[i].name);
        say(b, line);
        char full[2 * FS_NAME_MAX + 8];
        fs_path f, t;
        snprintf(full, sizeof full, "%c:%s/%s", 'A' + dir.drive, dir.rel[1] ? dir.rel : "",
                 l.e[i].name);
        e = fs_parse(&b->fs, full, strlen(full), &f);
        int bad_drive = dir.drive;
        if (!e) {
            snprintf(full, sizeof full, "%c:%s/%s", 'A' + to.drive, to.rel[1] ? to.rel : "",
                     l.e[i].name);
            e = fs_parse(&b->fs, full, strlen(full), &t);
        }
        if (!e) {
            e = fs_copy(&b->fs, &f, &t);
            bad_drive = e == FS_ERR_NO_FILE ? f.drive : t.drive;
        }
        if (e) {
            fs_list_free(&l);
            bind_fs_fail(b, e, bad_drive);
        }
    }
    fs_list_free(&l);
}

/* COPY [A2A | A2B | B2A | B2B] from$ TO to$ ; to$ ending in "/" is a folder */
static void cmd_copy(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    int df = -1, dt = -1;
    static const char *const modes[] = {"A2A", "A2B", "B2A", "B2B"};
    for (int m = 0; m < 4; m++)
        if (bas_arg_word(a, modes[m])) {
            df = modes[m][0] - 'A';
            dt = modes[m][2] - 'A';
            break;
        }
    if (bas_arg_split_at(a, "TO") != 1 || bas_arg_count(a) != 2)
        bas_error(vm, "Invalid syntax");
    size_t l1, l2;
    const char *s1 = name_arg(a, 0, &l1);
    const char *s2 = name_arg(a, 1, &l2);
    if (df < 0 && fs_has_wild(s1, l1)) {
        bulk_copy(b, vm, s1, l1, s2, l2);
        return;
    }
    fs_ctx view = b->fs; /* the mode word picks the drive of unprefixed names */
    fs_path from, to;
    fs_err e;
    if (df >= 0)
        view.cur = df;
    if ((e = fs_parse(&view, s1, l1, &from)) != FS_OK)
        bind_fs_fail(b, e, view.cur);
    if (dt >= 0)
        view.cur = dt;
    else
        view.cur = b->fs.cur;
    if (l2 > 0 && (s2[l2 - 1] == '/' || s2[l2 - 1] == '\\')) {
        fs_path dir;
        fs_info st;
        if ((e = fs_parse(&view, s2, l2, &dir)) != FS_OK)
            bind_fs_fail(b, e, view.cur);
        if (fs_stat(&b->fs, &dir, &st) != FS_OK || !st.is_dir)
            bas_error(vm, "%.*s not a directory", (int)l2, s2);
        const char *base = fs_basename(&from);
        if (!*base)
            bas_error(vm, "No filename specified");
        char full[2 * FS_NAME_MAX + 8];
        snprintf(full, sizeof full, "%c:%s/%s", 'A' + dir.drive,
                 strcmp(dir.rel, "/") ? dir.rel : "", base);
        if ((e = fs_parse(&view, full, strlen(full), &to)) != FS_OK)
            bind_fs_fail(b, e, view.cur);
    } else if ((e = fs_parse(&view, s2, l2, &to)) != FS_OK)
        bind_fs_fail(b, e, view.cur);
    if (from.drive == to.drive && strcasecmp(from.rel, to.rel) == 0)
        bas_error(vm, "Source and destination are the same");
    e = fs_copy(&b->fs, &from, &to);
    if (e)
        bind_fs_fail(b, e, e == FS_ERR_NO_FILE ? from.drive : to.drive);
}

/* The entry a name of MM.INFO(EXISTS ... / FILESIZE ...) stands for: 0 when
 * it is not there (or the sandbox refuses it: nothing is told about what
 * lies outside); a bad name raises as everywhere. */
static int info_stat(bind_ctx *b, bas_args *a, fs_info *st)
{
    size_t len;
    const char *s = bas_arg_str(a, 0, &len);
    fs_path p;
    parse_or_fail(b, s, len, &p);
    if (p.rel[1] == 0) {
        st->is_dir = 1;
        st->size = 0;
        return 1;
    }
    return fs_stat(&b->fs, &p, st) == FS_OK;
}

/* MM.INFO(EXISTS FILE f$): 1 a file, -1 a folder, 0 nothing */
static bas_value info_exists_file(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    fs_info st;
    if (!info_stat(ctx(ud), a, &st))
        return bas_int(0);
    return bas_int(st.is_dir ? -1 : 1);
}

/* MM.INFO(EXISTS DIR d$) */
static bas_value info_exists_dir(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    fs_info st;
    return bas_int(info_stat(ctx(ud), a, &st) && st.is_dir);
}

/* MM.INFO(FILESIZE f$): the size, 0 for a folder or nothing */
static bas_value info_filesize(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    fs_info st;
    if (!info_stat(ctx(ud), a, &st) || st.is_dir)
        return bas_int(0);
    return bas_int(st.size);
}

/* MM.INFO(FREE SPACE) / MM.INFO(DISK SIZE): of the current drive's host
 * file system */
static bas_value space(bind_ctx *b, int want_free)
{
    int64_t total, free_b;
    if (b->fs.cur == 0) /* littlefs counts the blocks open files hold */
        bind_files_flush_a(b);
    check(b, fs_space(&b->fs, b->fs.cur, &total, &free_b), b->fs.cur);
    return bas_int(want_free ? free_b : total);
}

static bas_value info_free_space(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return space(ctx(ud), 1);
}

static bas_value info_disk_size(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return space(ctx(ud), 0);
}

/* MM.INFO$(PATH): the folder of the program's file ("B:/GAMES/"), NONE
 * for a program typed at the prompt, as the firmware */
static bas_value info_path(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    const char *d = ctx(ud)->prog_dir;
    return *d ? bas_string(d, strlen(d)) : bas_string("NONE", 4);
}

/* MM.INFO$(DRIVE): "A:" or "B:" */
static bas_value info_drive(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    return bas_string(ctx(ud)->fs.cur ? "B:" : "A:", 2);
}

/* MM.INFO$(CURRENT): the program's file, "NONE" when it came from none */
static bas_value info_current(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    bind_ctx *b = ctx(ud);
    if (!b->current[0])
        return bas_string("NONE", 4);
    return bas_string(b->current, strlen(b->current));
}

/* MM.INFO$(MODIFIED f$): "YYYY-MM-DD HH:MM:SS" of the last change, local
 * time, seconds rounded down to even as FAT and the firmware's littlefs
 * attribute keep them; "" when there is no such file (or f$ is a root) */
static bas_value info_modified(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    bind_ctx *b = ctx(ud);
    size_t len;
    const char *s = bas_arg_str(a, 0, &len);
    fs_path p;
    parse_or_fail(b, s, len, &p);
    fs_info st;
    if (p.rel[1] == 0 || fs_stat(&b->fs, &p, &st) != FS_OK)
        return bas_string("", 0);
    time_t tt = (time_t)st.mtime;
    struct tm tm;
    localtime_r(&tt, &tm);
    char out[48];
    int n = snprintf(out, sizeof out, "%04d-%02d-%02d %02d:%02d:%02d", tm.tm_year + 1900,
                     tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec & ~1);
    return bas_string(out, (size_t)n);
}

/* MM.INFO$(SDCARD): B: is the card; the firmware says "Ready" or, when
 * it cannot be used, "Not present" (the manual's upper-case list is not
 * what 6.03 returns) */
static bas_value info_sdcard(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    bind_ctx *b = ctx(ud);
    fs_path root = {1, "/"};
    fs_info st;
    if (fs_stat(&b->fs, &root, &st) == FS_OK && st.is_dir)
        return bas_string("Ready", 5);
    return bas_string("Not present", 11);
}

int bind_files_register(bind_ctx *b, bas_vm *vm)
{
    if (bas_add_info(vm, "EXISTS FILE", info_exists_file, b) ||
        bas_add_info(vm, "EXISTS DIR", info_exists_dir, b) ||
        bas_add_info(vm, "FILESIZE", info_filesize, b) ||
        bas_add_info(vm, "FREE SPACE", info_free_space, b) ||
        bas_add_info(vm, "DISK SIZE", info_disk_size, b) ||
        bas_add_info(vm, "DRIVE", info_drive, b) ||
        bas_add_info(vm, "CURRENT", info_current, b) ||
        bas_add_info(vm, "PATH", info_path, b) ||
        bas_add_info(vm, "SDCARD", info_sdcard, b) ||
        bas_add_info(vm, "MODIFIED", info_modified, b))
        return -1;
    if (bas_add_command(vm, "DRIVE", cmd_drive, b) ||
        bas_add_function(vm, "CWD$", fun_cwd, b, BAS_FN_BARE) ||
        bas_add_command(vm, "CHDIR", cmd_chdir, b) ||
        bas_add_command(vm, "MKDIR", cmd_mkdir, b) ||
        bas_add_command(vm, "RMDIR", cmd_rmdir, b) ||
        bas_add_function(vm, "DIR$", fun_dir, b, BAS_FN_BRACKETS) ||
        bas_add_command(vm, "FILES", cmd_files, b) ||
        bas_add_command(vm, "KILL", cmd_kill, b) ||
        bas_add_command(vm, "RENAME", cmd_rename, b) ||
        bas_add_command(vm, "COPY", cmd_copy, b))
        return -1;
    return bind_channels_register(b, vm);
}
