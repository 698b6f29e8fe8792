/* files.c - the bind side of src/fs: BASIC names to drive paths with the
 * firmware's errors raised (bind_files.h), the drive folders of a run, and
 * the table of open files that program end flushes and closes. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "bind_files.h"
#include "files_int.h"

#include <stdlib.h>
#include <string.h>

_Noreturn void bind_fs_fail(bind_ctx *b, fs_err e, int drive)
{
    bas_error(b->vm, "%s", fs_message(&b->fs, e, drive));
}

/* The firmware's AppendDefaultExtension: ext added to name when there is
 * no '.' after its last separator; *name and *len then point at buf
 * (FS_NAME_MAX + 16 bytes). */
static void default_ext(const char **name, size_t *len, const char *ext, char *buf)
{
    if (!ext || *len > FS_NAME_MAX || memchr(*name, 0, *len))
        return;
    size_t i = *len;
    const char *n = *name;
    while (i > 0 && n[i - 1] != '/' && n[i - 1] != '\\' && n[i - 1] != '.')
        i--;
    if (i == 0 || n[i - 1] != '.') {
        memcpy(buf, n, *len);
        strcpy(buf + *len, ext);
        *name = buf;
        *len += strlen(ext);
    }
}

void bind_file_parse(bind_ctx *b, const char *name, size_t len, const char *ext,
                     fs_path *out)
{
    char buf[FS_NAME_MAX + 16];
    default_ext(&name, &len, ext, buf);
    fs_err e = fs_parse(&b->fs, name, len, out);
    if (e)
        bind_fs_fail(b, e, b->fs.cur);
}

FILE *bind_file_open(bind_ctx *b, const char *name, size_t len, const char *mode,
                     const char *ext)
{
    fs_path p;
    bind_file_parse(b, name, len, ext, &p);
    fs_err e;
    FILE *f = fs_open(&b->fs, &p, mode, &e);
    if (!f)
        bind_fs_fail(b, e, p.drive);
    return f;
}

FILE *bind_file_create(bind_ctx *b, const char *name, size_t len, const char *ext,
                       int64_t size, int *drive)
{
    fs_path p;
    bind_file_parse(b, name, len, ext, &p);
    fs_err e = fs_room(&b->fs, &p, size);
    FILE *f = e ? NULL : fs_open(&b->fs, &p, "w", &e);
    if (!f)
        bind_fs_fail(b, e, p.drive);
    if (drive)
        *drive = p.drive;
    return f;
}

char *bind_file_read_all(bind_ctx *b, const char *name, size_t len, const char *ext,
                         size_t *out_len)
{
    FILE *f = bind_file_open(b, name, len, "r", ext);
    size_t n = 0;
    char *buf = fs_read_stream(f, &n);
    const char *msg = buf ? NULL
                    : ferror(f) ? "A hard error occurred in the low level disk I/O layer"
                    : "Not enough memory";
    fclose(f); /* before any error: bas_error does not return */
    if (msg)
        bas_error(b->vm, "%s", msg);
    *out_len = n;
    return buf;
}

void bind_note_program_file(bind_ctx *b, const char *name, size_t len)
{
    fs_path p;
    bind_file_parse(b, name, len, ".bas", &p);
    const char *slash = strrchr(p.rel, '/');
    int n = slash ? (int)(slash - p.rel) : 0;
    snprintf(b->prog_dir, sizeof b->prog_dir, "%c:%.*s/", p.drive ? 'B' : 'A', n, p.rel);
}

char *bind_file_path(bind_ctx *b, const char *name, size_t len, int must_exist,
                     const char *ext)
{
    fs_path p;
    bind_file_parse(b, name, len, ext, &p);
    fs_err e;
    char *h = fs_host_path(&b->fs, &p, must_exist, &e);
    if (!h)
        bind_fs_fail(b, e, p.drive);
    return h;
}

void bind_set_current(bind_ctx *b, const char *name, size_t len, const char *ext)
{
    b->current[0] = 0;
    if (!name)
        return;
    char buf[FS_NAME_MAX + 16];
    default_ext(&name, &len, ext, buf);
    fs_path p;
    if (fs_parse(&b->fs, name, len, &p) == FS_OK)
        snprintf(b->current, sizeof b->current, "%c:%s", 'A' + p.drive, p.rel);
}

bind_files *bind_files_of(bind_ctx *b)
{
    if (!b->files) {
        b->files = calloc(1, sizeof *b->files);
        if (!b->files)
            bas_error(b->vm, "Not enough memory");
    }
    return b->files;
}

void bind_files_close_all(bind_ctx *b)
{
    bind_files *t = b->files;
    if (!t)
        return;
    for (int i = 1; i <= BIND_MAX_FILES; i++)
        if (t->ch[i].f) {
            fclose(t->ch[i].f);
            t->ch[i].f = NULL;
        }
    fs_list_free(&t->dir);
    t->dir_next = 0;
}

void bind_files_free(bind_ctx *b)
{
    bind_files_close_all(b);
    free(b->files);
    b->files = NULL;
}

/* MM.INFO$(PATH) of the program started from the host: "B:/" + its folder
 * inside B:'s folder dir_b, "" when it lies outside B: */
static void start_dir(bind_ctx *b, const char *prog_path, const char *dir_b)
{
    b->prog_dir[0] = 0;
    if (!prog_path)
        return;
    if (!dir_b) {
        snprintf(b->prog_dir, sizeof b->prog_dir, "B:/");
        return;
    }
    char *full = realpath(prog_path, NULL), *root = realpath(dir_b, NULL);
    size_t n = root ? strlen(root) : 0;
    if (full && root && strncmp(full, root, n) == 0 && full[n] == '/') {
        const char *rel = full + n, *slash = strrchr(rel, '/');
        int k = (int)(slash - rel);
        if (k + 4 < (int)sizeof b->prog_dir)
            snprintf(b->prog_dir, sizeof b->prog_dir, "B:%.*s/", k, rel);
    }
    free(full);
    free(root);
}

int bind_files_set_drives(bind_ctx *b, const char *prog_path, const char *dir_a,
                          const char *dir_b)
{
    int r = 0;
    start_dir(b, prog_path, dir_b);
    if (dir_b)
        r |= fs_set_root(&b->fs, 1, dir_b, 0);
    else {
        const char *slash = prog_path ? strrchr(prog_path, '/') : NULL;
        if (!slash)
            r |= fs_set_root(&b->fs, 1, ".", 0);
        else {
            size_t n = (size_t)(slash - prog_path);
            char *d = malloc(n + 2);
            if (!d)
                return -1;
            memcpy(d, prog_path, n);
            d[n] = 0;
            if (n == 0)
                strcpy(d, "/");
            r |= fs_set_root(&b->fs, 1, d, 0);
            free(d);
        }
    }
    if (dir_a)
        r |= fs_set_root(&b->fs, 0, dir_a, 0);
    else {
        const char *xdg = getenv("XDG_DATA_HOME");
        const char *home = getenv("HOME");
        char *d = NULL;
        if (xdg && xdg[0] == '/') {
            d = malloc(strlen(xdg) + 16);
            if (d)
                sprintf(d, "%s/raymite/A", xdg);
        } else if (home && home[0] == '/') {
            d = malloc(strlen(home) + 32);
            if (d)
                sprintf(d, "%s/.local/share/raymite/A", home);
        }
        if (d) {
            r |= fs_set_root(&b->fs, 0, d, 1);
            free(d);
        } /* else A: has no folder: using it says so */
    }
    b->fs.cur = 1;
    /* a program inside a B: given with --drive starts in its own folder, as
     * after CHDIR there and RUN: its includes and data files are beside it */
    size_t pd = strlen(b->prog_dir);
    if (dir_b && pd > 4 && pd - 3 <= FS_NAME_MAX) {
        memcpy(b->fs.cwd[1], b->prog_dir + 2, pd - 3);
        b->fs.cwd[1][pd - 3] = 0;
    }
    b->current[0] = 0;
    if (prog_path && !r) { /* MM.INFO$(CURRENT): the program's name on B: */
        char *hp = realpath(prog_path, NULL);
        char *hb = realpath(dir_b ? dir_b : ".", NULL);
        if (hp && !dir_b) { /* B: is the program's folder */
            free(hb);
            hb = strdup(hp);
            char *s = hb ? strrchr(hb, '/') : NULL;
            if (s)
                s == hb ? (void)(s[1] = 0) : (void)(*s = 0);
        }
        size_t n = hb ? strlen(hb) : 0;
        if (hp && hb && strncmp(hp, hb, n) == 0 && (hp[n] == '/' || (n == 1 && hb[0] == '/')))
            if (strlen(hp + n) <= FS_NAME_MAX)
                snprintf(b->current, sizeof b->current, "B:%s%s", n == 1 ? "/" : "", hp + n);
        free(hp);
        free(hb);
    }
    return r ? -1 : 0;
}
