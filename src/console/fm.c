/* fm.c - FM, the two-panel file manager of the firmware's
 * docs/FM_User_Manual.md, over the drives A: and B: (src/fs: every name
 * goes through the sandbox). Drawn with the editor's cell grid
 * (edscreen.c), so it runs on the VT100 terminal and on the window's
 * screen alike: row 0 the key line, row 1 the panel headers, the lists
 * below, the status line at the bottom, in the firmware's colours. The
 * panels' drives, paths, filters, sort modes and selections are kept for
 * the next FM of the session. */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"

#include "bind_files.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct fm_item {
    char *name;
    int is_dir;
    int64_t size, mtime;
} fm_item;

typedef struct fm_panel {
    int drive;                   /* 0 A:, 1 B: */
    char path[FS_NAME_MAX + 2];  /* "/" or "/a/b" */
    char filter[FS_NAME_MAX + 1];
    int sort;                    /* 0 name, 1 datetime, 2 type then name */
    fm_item *it;                 /* [..] first when not at the root */
    unsigned char *mark;
    int n, sel, top;
} fm_panel;

struct con_fm {
    fm_panel p[2];
    int active;
    int used;
};

typedef struct fm {
    console *c;
    fs_ctx *fs;
    struct con_fm *st;
    ed_screen scr;
    char status[CON_LINE_MAX + 1];
} fm;

#define FM_MIN_COLS 50
#define FM_MIN_ROWS 8

static void set_status(fm *f, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(f->status, sizeof f->status, fmt, ap);
    va_end(ap);
}

static char drive_letter(int d)
{
    return d ? 'B' : 'A';
}

static const char *err_text(fm *f, fs_err e, int d)
{
    return fs_message(f->fs, e, d);
}

/* ---- the lists ------------------------------------------------------------ */

static void free_items(fm_panel *p)
{
    for (int i = 0; i < p->n; i++)
        free(p->it[i].name);
    free(p->it);
    free(p->mark);
    p->it = NULL;
    p->mark = NULL;
    p->n = 0;
}

static const char *ext_of(const char *name)
{
    const char *d = strrchr(name, '.');
    return d && d != name ? d + 1 : "";
}

static int sort_mode;
static int cmp_items(const void *a, const void *b)
{
    const fm_item *x = a, *y = b;
    if (!strcmp(x->name, ".."))
        return -1;
    if (!strcmp(y->name, ".."))
        return 1;
    if (x->is_dir != y->is_dir)
        return x->is_dir ? -1 : 1; /* directories first */
    if (sort_mode == 1 && x->mtime != y->mtime)
        return x->mtime > y->mtime ? -1 : 1; /* newest first */
    if (sort_mode == 2 && !x->is_dir) {
        int e = strcasecmp(ext_of(x->name), ext_of(y->name));
        if (e)
            return e;
    }
    int r = strcasecmp(x->name, y->name);
    return r ? r : strcmp(x->name, y->name);
}

static int at_root(const fm_panel *p)
{
    return !strcmp(p->path, "/");
}

static fs_path dir_path(const fm_panel *p)
{
    fs_path d;
    d.drive = p->drive;
    snprintf(d.rel, sizeof d.rel, "%s", p->path);
    return d;
}

/* path/name into out; -1 when too long for the drive's names. */
static int child(const char *path, const char *name, fs_path *out, int drive)
{
    out->drive = drive;
    int n = snprintf(out->rel, sizeof out->rel, "%s%s%s", path, strcmp(path, "/") ? "/" : "",
                     name);
    return n < 0 || n > FS_NAME_MAX ? -1 : 0;
}

/* Reads the panel's folder again; the selection stays on the same name
 * when it is still there. */
static void load_panel(fm *f, fm_panel *p, const char *keep)
{
    char was[FS_NAME_MAX + 1] = "";
    if (keep)
        snprintf(was, sizeof was, "%s", keep);
    else if (p->sel >= 0 && p->sel < p->n)
        snprintf(was, sizeof was, "%s", p->it[p->sel].name);
    free_items(p);
    fs_path d = dir_path(p);
    fs_list l = {0};
    fs_err e = fs_list_dir(f->fs, &d, "*", FS_LIST_FILES | FS_LIST_DIRS, &l);
    if (e != FS_OK && !at_root(p)) { /* the folder went away: the drive's root */
        snprintf(p->path, sizeof p->path, "/");
        d = dir_path(p);
        e = fs_list_dir(f->fs, &d, "*", FS_LIST_FILES | FS_LIST_DIRS, &l);
    }
    if (e != FS_OK) {
        set_status(f, "Cannot open %c:%s", drive_letter(p->drive), p->path);
        return;
    }
    size_t cap = l.n + 1;
    p->it = calloc(cap, sizeof *p->it);
    p->mark = calloc(cap, 1);
    if (!p->it || !p->mark) {
        fs_list_free(&l);
        free(p->it);
        free(p->mark);
        p->it = NULL;
        p->mark = NULL;
        set_status(f, "Not enough memory for FM list");
        return;
    }
    int n = 0;
    if (!at_root(p)) {
        p->it[n].name = strdup("..");
        p->it[n].is_dir = 1;
        if (p->it[n].name)
            n++;
    }
    for (size_t i = 0; i < l.n; i++) {
        const fs_entry *x = &l.e[i];
        if (!x->info.is_dir && !fs_match(p->filter, x->name))
            continue; /* the filter is for files: folders always show */
        fm_item *it = &p->it[n];
        it->name = strdup(x->name);
        if (!it->name)
            break;
        it->is_dir = x->info.is_dir;
        it->size = x->info.size;
        it->mtime = x->info.mtime;
        n++;
    }
    fs_list_free(&l);
    p->n = n;
    sort_mode = p->sort;
    qsort(p->it, (size_t)n, sizeof *p->it, cmp_items);
    p->sel = 0;
    for (int i = 0; was[0] && i < n; i++)
        if (!strcmp(p->it[i].name, was))
            p->sel = i;
}

/* After a change on a drive: both panels read again (the other one may
 * show the same folder). */
static void reload_all(fm *f, const char *keep)
{
    fm_panel *p = &f->st->p[f->st->active], *o = &f->st->p[!f->st->active];
    load_panel(f, o, NULL);
    load_panel(f, p, keep);
}

static fm_item *selected(fm_panel *p)
{
    return p->sel >= 0 && p->sel < p->n ? &p->it[p->sel] : NULL;
}

static int marked_count(const fm_panel *p)
{
    int k = 0;
    for (int i = 0; i < p->n; i++)
        k += p->mark[i] != 0;
    return k;
}

/* ---- the screen --------------------------------------------------------- */

static const char *help_line(int width)
{
    if (width >= 78)
        return "F1:Help  A/B/C:Drive  S:Sort  F3:List  SPACE:Mark  /:Type-select";
    if (width >= 64)
        return "F1:Help  A/B/C:Drive  S:Sort  F3:List  SPACE:Mark";
    if (width >= 50)
        return "F1:Help  A/B/C:Drv  S:Sort  F3:List";
    return "F1:Help  S:Sort  F3:List";
}

/* text padded (or cut) to width cells at row, col in class cls */
static void field(fm *f, int row, int col, int width, const char *text, int cls)
{
    ed_screen *s = &f->scr;
    size_t n = strlen(text);
    for (int i = 0; i < width; i++)
        ed_screen_put(s, row, col + i, (size_t)i < n ? text + i : " ", 1, NULL, cls, 0);
}

static void entry_text(const fm_panel *p, int i, char *out, size_t cap)
{
    const fm_item *it = &p->it[i];
    char mk = p->mark[i] ? '*' : ' ';
    if (it->is_dir && !strcmp(it->name, ".."))
        snprintf(out, cap, "%c [..]", mk);
    else if (it->is_dir)
        snprintf(out, cap, "%c <DIR> %s", mk, it->name);
    else
        snprintf(out, cap, "%c %10u %s", mk, (unsigned)it->size, it->name);
}

static int list_rows(const fm *f)
{
    return f->scr.rows - 4;
}

static void clamp(fm_panel *p, int rows)
{
    if (p->sel >= p->n)
        p->sel = p->n - 1;
    if (p->sel < 0)
        p->sel = 0;
    if (p->sel < p->top)
        p->top = p->sel;
    if (p->sel >= p->top + rows)
        p->top = p->sel - rows + 1;
    if (p->top < 0)
        p->top = 0;
}

static void draw(fm *f)
{
    ed_screen *s = &f->scr;
    int w = s->cols, h = s->rows, lw = (w - 1) / 2, rx = lw + 1, rows = list_rows(f);
    ed_screen_clear(s);
    field(f, 0, 0, w, help_line(w), CC_FM_TITLE);
    for (int k = 0; k < 2; k++) {
        fm_panel *p = &f->st->p[k];
        clamp(p, rows);
        char line[2 * FS_NAME_MAX + 16];
        snprintf(line, sizeof line, "%c:%s [%s]", drive_letter(p->drive), p->path, p->filter);
        int x = k ? rx : 0, pw = k ? w - rx : lw;
        int act = f->st->active == k;
        field(f, 1, x, pw, line, act ? CC_FM_ACTIVE : CC_FM_INACTIVE);
        for (int r = 0; r < rows; r++) {
            int i = p->top + r;
            if (i >= p->n)
                break;
            entry_text(p, i, line, sizeof line);
            field(f, 2 + r, x, pw, line,
                  i == p->sel ? (act ? CC_FM_ACTIVE : CC_FM_INACTIVE) : CC_NORMAL);
        }
        if (!p->n)
            field(f, 2, x, pw, "<empty>", CC_NORMAL);
    }
    for (int r = 1; r < h - 1; r++)
        field(f, r, lw, 1, "|", CC_FM_TITLE);
    field(f, h - 1, 0, w, f->status, CC_FM_STATUS);
    fm_panel *p = &f->st->p[f->st->active];
    s->cx = f->st->active ? rx : 0;
    s->cy = 2 + (p->sel - p->top);
    ed_screen_show(s);
}

/* A line typed on the status line; -1 on ESC (or the end of input). */
static int ask(fm *f, const char *prompt, char *buf, int cap)
{
    ed_screen *s = &f->scr;
    int n = (int)strlen(buf);
    for (;;) {
        char line[CON_LINE_MAX * 2 + 2];
        snprintf(line, sizeof line, "%s%s", prompt, buf);
        field(f, s->rows - 1, 0, s->cols, line, CC_FM_STATUS);
        s->cx = (int)strlen(line) < s->cols ? (int)strlen(line) : s->cols - 1;
        s->cy = s->rows - 1;
        ed_screen_show(s);
        int k = con_key(f->c);
        if (k == CON_EOF || k == 27)
            return -1;
        if (k == '\r' || k == '\n')
            return n;
        if ((k == 8 || k == KEY_DEL) && n > 0)
            buf[--n] = 0;
        else if (k >= 32 && k < 127 && n < cap - 1) {
            buf[n++] = (char)k;
            buf[n] = 0;
        }
    }
}

static int confirm(fm *f, const char *question)
{
    char q[CON_LINE_MAX + 8], b[4] = "";
    snprintf(q, sizeof q, "%s [Y/N] ", question);
    return ask(f, q, b, sizeof b) > 0 && toupper((unsigned char)b[0]) == 'Y';
}

static void any_key(fm *f)
{
    int k;
    do
        k = con_key(f->c);
    while (k == 0);
}

static void help_screen(fm *f)
{
    static const char *const rows[][4] = {
        {"Enter F2", "Open / run", "L  F3", "List file"},
        {"E  F4", "Edit file", "Y  F5", "Copy"},
        {"D", "Duplicate", "M", "Move"},
        {"N", "New file", "R", "Rename"},
        {"DEL", "Delete", "X", "Recursive del"},
        {"K  F11", "Make dir", "G", "Go to path"},
        {"A B C", "Change drive", "S", "Sort"},
        {"F  F9", "Set filter", "W  F10", "Clear filter"},
        {"/", "Type-select", "H  ?", "Help"},
        {"T  F6", "Stop audio", "- +", "Volume up/dn"},
        {"Space", "Mark/unmark", "* \\", "Mark all/clr"},
        {"ESC", "Exit FM", "", ""},
        {NULL, NULL, NULL, NULL},
        {"Up/Dn", "Move  ^E ^X", "PgUp/Dn", "Page  ^P ^L"},
        {"Home/End", "Ends  ^U ^K", "Tab L/R", "Panel ^S ^D"},
        {"Bksp", "Parent dir", "", ""},
    };
    ed_screen *s = &f->scr;
    int half = s->cols / 2, kw = 9, bottom = s->rows - 1, y = 2, clipped = 0;
    ed_screen_clear(s);
    field(f, 0, 0, s->cols, "FM HELP", CC_FM_TITLE);
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        if (y >= bottom) {
            clipped = 1;
            break;
        }
        if (!rows[i][0]) { /* the navigation block */
            y++;
            if (y >= bottom) {
                clipped = 1;
                break;
            }
            field(f, y++, 0, s->cols, "Move / panel (no arrow or function keys needed)",
                  CC_FM_TITLE);
            continue;
        }
        field(f, y, 0, kw, rows[i][0], CC_FM_STATUS);
        field(f, y, kw, half - kw, rows[i][1], CC_NORMAL);
        field(f, y, half, kw, rows[i][2], CC_FM_STATUS);
        field(f, y, half + kw, s->cols - half - kw, rows[i][3], CC_NORMAL);
        y++;
    }
    field(f, bottom, 0, s->cols,
          clipped ? "Press any key to return to FM (help truncated)"
                  : "Press any key to return to FM",
          CC_FM_STATUS);
    s->cx = 0;
    s->cy = bottom;
    ed_screen_show(s);
    any_key(f);
}

/* ---- operations ------------------------------------------------------------ */

static fs_err copy_tree(fm *f, const fs_path *from, const fs_path *to, int *files, int *dirs);

static fs_err copy_any(fm *f, const fs_path *from, const fs_path *to, int is_dir, int *files,
                       int *dirs)
{
    if (from->drive == to->drive && !strcmp(from->rel, to->rel))
        return FS_ERR_SAME;
    if (!is_dir) {
        fs_err e = fs_copy(f->fs, from, to);
        *files += e == FS_OK;
        return e;
    }
    /* a folder into itself would never end */
    size_t n = strlen(from->rel);
    if (from->drive == to->drive && !strncasecmp(from->rel, to->rel, n) &&
        (to->rel[n] == '/' || to->rel[n] == 0))
        return FS_ERR_SAME;
    return copy_tree(f, from, to, files, dirs);
}

static fs_err copy_tree(fm *f, const fs_path *from, const fs_path *to, int *files, int *dirs)
{
    fs_err e = fs_mkdir(f->fs, to);
    if (e != FS_OK && e != FS_ERR_EXISTS)
        return e;
    (*dirs)++;
    fs_list l = {0};
    e = fs_list_dir(f->fs, from, "*", FS_LIST_FILES | FS_LIST_DIRS, &l);
    for (size_t i = 0; e == FS_OK && i < l.n; i++) {
        fs_path a, b;
        if (child(from->rel, l.e[i].name, &a, from->drive) ||
            child(to->rel, l.e[i].name, &b, to->drive))
            e = FS_ERR_PATH_LONG;
        else
            e = copy_any(f, &a, &b, l.e[i].info.is_dir, files, dirs);
    }
    fs_list_free(&l);
    return e;
}

static fs_err delete_tree(fm *f, const fs_path *p, int is_dir, int *files, int *dirs)
{
    if (!is_dir) {
        fs_err e = fs_remove(f->fs, p);
        *files += e == FS_OK;
        return e;
    }
    fs_list l = {0};
    fs_err e = fs_list_dir(f->fs, p, "*", FS_LIST_FILES | FS_LIST_DIRS, &l);
    for (size_t i = 0; e == FS_OK && i < l.n; i++) {
        fs_path a;
        e = child(p->rel, l.e[i].name, &a, p->drive) ? FS_ERR_PATH_LONG
                                                       : delete_tree(f, &a, l.e[i].info.is_dir,
                                                                     files, dirs);
    }
    fs_list_free(&l);
    if (e == FS_OK && (e = fs_rmdir(f->fs, p)) == FS_OK)
        (*dirs)++;
    return e;
}

/* The items an operation works on: the marked ones, else the selected one
 * (not [..]). Returns how many, their indexes into idx. */
static int targets(fm_panel *p, int *idx)
{
    int k = 0;
    for (int i = 0; i < p->n; i++)
        if (p->mark[i])
            idx[k++] = i;
    if (!k && p->n && strcmp(p->it[p->sel].name, ".."))
        idx[k++] = p->sel;
    return k;
}

static void op_copy(fm *f)
{
    fm_panel *p = &f->st->p[f->st->active], *o = &f->st->p[!f->st->active];
    int *idx = malloc(sizeof(int) * (size_t)(p->n + 1));
    if (!idx)
        return;
    int k = targets(p, idx), files = 0, dirs = 0, done = 0;
    fs_err e = FS_OK;
    if (!k)
        set_status(f, "No file selected");
    for (int j = 0; j < k && e == FS_OK; j++) {
        fm_item *it = &p->it[idx[j]];
        fs_path a, b;
        if (child(p->path, it->name, &a, p->drive) || child(o->path, it->name, &b, o->drive)) {
            e = FS_ERR_PATH_LONG;
            break;
        }
        e = copy_any(f, &a, &b, it->is_dir, &files, &dirs);
        if (e == FS_OK) {
            done++;
            if (k == 1)
                set_status(f, it->is_dir ? "Copied directory %s (%d files, %d dirs)"
                                         : "Copied %s",
                           it->name, files, dirs);
        }
    }
    if (e == FS_ERR_SAME)
        set_status(f, "Source and destination are the same");
    else if (e != FS_OK)
        set_status(f, "Copy failed: %s", err_text(f, e, o->drive));
    else if (k > 1)
        set_status(f, "Copied %d marked item%s", done, done == 1 ? "" : "s");
    free(idx);
    reload_all(f, NULL);
}

static void op_delete(fm *f, int recursive)
{
    fm_panel *p = &f->st->p[f->st->active];
    int *idx = malloc(sizeof(int) * (size_t)(p->n + 1));
    if (!idx)
        return;
    int k = targets(p, idx), files = 0, dirs = 0, done = 0;
    char q[CON_LINE_MAX + 1];
    if (!k) {
        set_status(f, "Cannot delete this entry");
        free(idx);
        return;
    }
    const char *one = p->it[idx[0]].name;
    if (recursive) {
        if (k > 1)
            snprintf(q, sizeof q, "Recursive delete %d marked item%s and contents?", k,
                     k == 1 ? "" : "s");
        else
            snprintf(q, sizeof q, "Recursive delete %s and contents?", one);
        int ok = confirm(f, q);
        if (ok) {
            if (k > 1)
                snprintf(q, sizeof q, "Final confirmation: permanently delete %d marked item%s?",
                         k, k == 1 ? "" : "s");
            else
                snprintf(q, sizeof q, "Final confirmation: permanently delete %s?", one);
            ok = confirm(f, q);
        }
        if (!ok) {
            set_status(f, "Recursive delete cancelled");
            free(idx);
            return;
        }
    } else {
        if (k > 1)
            snprintf(q, sizeof q, "Delete %d marked item%s?", k, k == 1 ? "" : "s");
        else
            snprintf(q, sizeof q, "Delete %s?", one);
        if (!confirm(f, q)) {
            set_status(f, "Delete cancelled");
            free(idx);
            return;
        }
    }
    fs_err e = FS_OK;
    char name1[FS_NAME_MAX + 1];
    snprintf(name1, sizeof name1, "%s", one);
    for (int j = 0; j < k && e == FS_OK; j++) {
        fm_item *it = &p->it[idx[j]];
        fs_path a;
        if (child(p->path, it->name, &a, p->drive)) {
            e = FS_ERR_PATH_LONG;
            break;
        }
        if (recursive)
            e = delete_tree(f, &a, it->is_dir, &files, &dirs);
        else
            e = it->is_dir ? fs_rmdir(f->fs, &a) : fs_remove(f->fs, &a);
        done += e == FS_OK;
    }
    if (e == FS_ERR_NOT_EMPTY)
        set_status(f, "Directory not empty");
    else if (e != FS_OK)
        set_status(f, "Delete failed: %s", err_text(f, e, p->drive));
    else if (recursive && k > 1)
        set_status(f, "Deleted %d marked (%d files, %d dirs)", done, files, dirs);
    else if (recursive)
        set_status(f, "Deleted %s (%d files, %d dirs)", name1, files, dirs);
    else if (k > 1)
        set_status(f, "Deleted %d marked item%s", done, done == 1 ? "" : "s");
    else
        set_status(f, "Deleted %s", name1);
    free(idx);
    reload_all(f, NULL);
}

static int valid_leaf(const char *s)
{
    if (!s[0] || !strcmp(s, ".") || !strcmp(s, ".."))
        return 0;
    for (; *s; s++)
        if (strchr("/\\:\"<>|*?", *s))
            return 0;
    return 1;
}

/* Rename (dup 0) or duplicate (dup 1) the selected item in its folder. */
static void op_rename(fm *f, int dup)
{
    fm_panel *p = &f->st->p[f->st->active];
    fm_item *it = selected(p);
    if (!it || !strcmp(it->name, "..")) {
        set_status(f, "Select a file or directory");
        return;
    }
    char old[FS_NAME_MAX + 1], buf[FS_NAME_MAX + 1], q[CON_LINE_MAX + 1];
    snprintf(old, sizeof old, "%s", it->name);
    snprintf(buf, sizeof buf, "%s", it->name);
    if (dup)
        snprintf(q, sizeof q, "Duplicate as: ");
    else
        snprintf(q, sizeof q, "Rename %s to: ", old);
    if (ask(f, q, buf, sizeof buf) < 0) {
        set_status(f, dup ? "Duplicate cancelled" : "Rename cancelled");
        return;
    }
    if (!strcmp(buf, old)) {
        set_status(f, dup ? "Source and destination are the same" : "Name unchanged");
        return;
    }
    if (!valid_leaf(buf)) {
        set_status(f, "Invalid name");
        return;
    }
    fs_path a, b;
    fs_info inf;
    if (child(p->path, old, &a, p->drive) || child(p->path, buf, &b, p->drive)) {
        set_status(f, "Path too long");
        return;
    }
    if (fs_stat(f->fs, &b, &inf) == FS_OK) {
        set_status(f, "Target already exists");
        return;
    }
    int files = 0, dirs = 0;
    fs_err e = dup ? copy_any(f, &a, &b, it->is_dir, &files, &dirs) : fs_rename(f->fs, &a, &b);
    if (e != FS_OK)
        set_status(f, "%s failed: %s", dup ? "Duplicate" : "Rename", err_text(f, e, p->drive));
    else if (dup)
        set_status(f, it->is_dir ? "Duplicated directory %s" : "Duplicated %s", buf);
    else
        set_status(f, "Renamed %s -> %s", old, buf);
    reload_all(f, e == FS_OK ? buf : NULL);
}

static void op_move(fm *f)
{
    fm_panel *p = &f->st->p[f->st->active], *o = &f->st->p[!f->st->active];
    fm_item *it = selected(p);
    if (!it || !strcmp(it->name, "..")) {
        set_status(f, "Select a file or directory");
        return;
    }
    fs_path a, b;
    if (child(p->path, it->name, &a, p->drive) || child(o->path, it->name, &b, o->drive)) {
        set_status(f, "Path too long");
        return;
    }
    if (a.drive == b.drive && !strcmp(a.rel, b.rel)) {
        set_status(f, "Source and destination are the same");
        return;
    }
    fs_err e;
    if (a.drive == b.drive) {
        size_t n = strlen(a.rel);
        if (it->is_dir && !strncmp(a.rel, b.rel, n) && b.rel[n] == '/') {
            set_status(f, "Destination inside source not allowed");
            return;
        }
        e = fs_rename(f->fs, &a, &b);
    } else if (it->is_dir) {
        set_status(f, "Cross-drive move for directories not supported");
        return;
    } else if ((e = fs_copy(f->fs, &a, &b)) == FS_OK) {
        e = fs_remove(f->fs, &a);
    }
    if (e != FS_OK)
        set_status(f, "Move failed: %s", err_text(f, e, o->drive));
    else
        set_status(f, "Moved %s", it->name);
    reload_all(f, NULL);
}

static void op_mkdir(fm *f)
{
    fm_panel *p = &f->st->p[f->st->active];
    char buf[FS_NAME_MAX + 1] = "";
    if (ask(f, "New directory name: ", buf, sizeof buf) < 0 || !buf[0]) {
        set_status(f, "Create directory cancelled");
        return;
    }
    fs_path a;
    if (!valid_leaf(buf) || child(p->path, buf, &a, p->drive)) {
        set_status(f, "Invalid directory name");
        return;
    }
    fs_err e = fs_mkdir(f->fs, &a);
    if (e == FS_ERR_EXISTS)
        set_status(f, "Directory already exists");
    else if (e != FS_OK)
        set_status(f, "Create directory failed: %s", err_text(f, e, p->drive));
    else
        set_status(f, "Created directory %s", buf);
    reload_all(f, e == FS_OK ? buf : NULL);
}

static void go_path(fm *f)
{
    fm_panel *p = &f->st->p[f->st->active];
    char buf[FS_NAME_MAX + 1] = "";
    if (ask(f, "Go to path: ", buf, sizeof buf) < 0 || !buf[0]) {
        set_status(f, "Go to path cancelled");
        return;
    }
    /* relative to the panel's folder: the drives' own rules (fs_parse) */
    fs_ctx tmp = *f->fs;
    tmp.cur = p->drive;
    snprintf(tmp.cwd[p->drive], sizeof tmp.cwd[p->drive], "%s", p->path);
    fs_path d;
    fs_info inf;
    fs_err e = fs_parse(&tmp, buf, strlen(buf), &d);
    if (e == FS_OK)
        e = fs_stat(f->fs, &d, &inf);
    if (e != FS_OK || !inf.is_dir) {
        set_status(f, "Path not found");
        return;
    }
    p->drive = d.drive;
    snprintf(p->path, sizeof p->path, "%s", d.rel);
    p->sel = p->top = 0;
    load_panel(f, p, "");
    set_status(f, "%c:%s", drive_letter(p->drive), p->path);
}

static void set_filter(fm *f)
{
    fm_panel *p = &f->st->p[f->st->active];
    char buf[FS_NAME_MAX + 1], q[16];
    snprintf(buf, sizeof buf, "%s", strcmp(p->filter, "*") ? p->filter : "");
    snprintf(q, sizeof q, "Filter %c: ", drive_letter(p->drive));
    if (ask(f, q, buf, sizeof buf) < 0) {
        set_status(f, "Filter unchanged");
        return;
    }
    snprintf(p->filter, sizeof p->filter, "%s", buf[0] ? buf : "*");
    set_status(f, "Filter set to %s", p->filter);
    load_panel(f, p, NULL);
}

/* The screen given back for a while (LIST, the editor, a run) and taken
 * again. */
static void leave_screen(fm *f)
{
    ed_screen_close(&f->scr);
    f->c->decode = 0;
    con_term_raw(f->c, 0);
}

static int take_screen(fm *f)
{
    if (ed_screen_open(&f->scr, f->c))
        return -1;
    f->scr.fm = 1;
    con_term_raw(f->c, 1);
    f->c->decode = 1;
    return 0;
}

static char *read_file(fm *f, const fs_path *a, size_t *len, fs_err *e)
{
    FILE *fp = fs_open(f->fs, a, "r", e);
    if (!fp)
        return NULL;
    char *t = fs_read_stream(fp, len);
    fclose(fp);
    if (!t)
        *e = FS_ERR_NOMEM;
    return t;
}

static void list_file(fm *f)
{
    fm_panel *p = &f->st->p[f->st->active];
    fm_item *it = selected(p);
    fs_path a;
    if (!it || it->is_dir || child(p->path, it->name, &a, p->drive)) {
        set_status(f, "Select a file to list");
        return;
    }
    size_t len;
    fs_err e;
    char *t = read_file(f, &a, &len, &e);
    if (!t) {
        set_status(f, "Read error on %c:%s", drive_letter(a.drive), a.rel);
        return;
    }
    leave_screen(f);
    con_list_paged(f->c, t, len);
    free(t);
    con_print(f->c, "Press any key to return to FM");
    fflush(stdout);
    con_term_raw(f->c, 1);
    any_key(f);
    con_print(f->c, "\n");
    f->c->cfg.host->col = 0;
    take_screen(f);
    set_status(f, "%s", it->name);
}

/* The panel's drive and folder become the current ones (for a run or the
 * editor, as the firmware does). */
static void enter_cwd(fm *f, const fm_panel *p)
{
    fs_path d = dir_path(p);
    if (fs_chdir(f->fs, &d) == FS_OK)
        f->fs->cur = p->drive;
}

static int is_bas(const char *name)
{
    return !strcasecmp(ext_of(name), "bas");
}

/* Runs program file a; FM comes back afterwards with the run's error, if
 * any, on the status line. */
static void run_file(fm *f, const fs_path *a, const char *name)
{
    size_t len;
    fs_err e;
    char *t = read_file(f, a, &len, &e);
    if (!t) {
        set_status(f, "Read error on %c:%s", drive_letter(a->drive), a->rel);
        return;
    }
    console *c = f->c;
    int bad = con_set_program(c, t, len);
    free(t);
    if (bad) {
        set_status(f, "Not enough memory");
        return;
    }
    leave_screen(f);
    con_saved_vars_clear();
    con_fresh(c);
    c->cmdline[0] = 0;
    bas_status st = con_run_program(c);
    if (c->cfg.host->col)
        con_print(c, "\n");
    c->cfg.host->col = 0;
    /* a command the program asked for (RUN, EDIT ...) is dropped: FM
     * comes back as on the device */
    c->action = ACT_NONE;
    plat_clear_break(c->cfg.plat);
    if (c->dirty) {
        con_state_save(c);
        c->dirty = 0;
    }
    take_screen(f);
    if (st == BAS_ERROR)
        set_status(f, "Error: %s", bas_error_message(c->cfg.vm));
    else
        set_status(f, "Launching %s: done", name);
}

static void edit_file(fm *f, const fs_path *a, const char *name)
{
    size_t len = 0;
    fs_err e = FS_OK;
    char *old = read_file(f, a, &len, &e);
    if (!old && e != FS_ERR_NO_FILE) {
        set_status(f, "Read error on %c:%s", drive_letter(a->drive), a->rel);
        return;
    }
    char *host = fs_host_path(f->fs, a, 0, &e);
    if (!host) {
        free(old);
        set_status(f, "Cannot open %c:%s", drive_letter(a->drive), a->rel);
        return;
    }
    leave_screen(f);
    char *text;
    size_t tlen;
    int r = con_edit(f->c, old ? old : "", old ? len : 0, 0, 0, &text, &tlen);
    const char *msg = NULL;
    if (r > 0) {
        msg = con_write_file(host, text, tlen);
        free(text);
    }
    free(host);
    free(old);
    if (take_screen(f))
        return;
    if (msg)
        set_status(f, "%s", msg);
    else
        set_status(f, "Editing %s", name);
    reload_all(f, name);
    if (r == 2 && !msg && is_bas(name))
        run_file(f, a, name);
}

static void open_item(fm *f)
{
    fm_panel *p = &f->st->p[f->st->active];
    fm_item *it = selected(p);
    if (!it) {
        set_status(f, "No file selected");
        return;
    }
    if (it->is_dir) {
        char name[FS_NAME_MAX + 1] = "";
        if (!strcmp(it->name, "..")) {
            char *s = strrchr(p->path, '/');
            snprintf(name, sizeof name, "%s", s ? s + 1 : "");
            if (s == p->path)
                p->path[1] = 0;
            else if (s)
                *s = 0;
        } else {
            fs_path d;
            if (child(p->path, it->name, &d, p->drive)) {
                set_status(f, "Path too long");
                return;
            }
            snprintf(p->path, sizeof p->path, "%s", d.rel);
        }
        p->top = 0;
        load_panel(f, p, name);
        set_status(f, "%c:%s", drive_letter(p->drive), p->path);
        return;
    }
    fs_path a;
    if (child(p->path, it->name, &a, p->drive)) {
        set_status(f, "Path too long");
        return;
    }
    char name[FS_NAME_MAX + 1];
    snprintf(name, sizeof name, "%s", it->name);
    if (is_bas(name)) {
        enter_cwd(f, p);
        run_file(f, &a, name);
        load_panel(f, &f->st->p[0], NULL);
        load_panel(f, &f->st->p[1], NULL);
        return;
    }
    const char *x = ext_of(name);
    if (!strcasecmp(x, "wav") || !strcasecmp(x, "flac") || !strcasecmp(x, "mp3") ||
        !strcasecmp(x, "mod") || !strcasecmp(x, "mid") || !strcasecmp(x, "midi") ||
        !strcasecmp(x, "bmp") || !strcasecmp(x, "jpg") || !strcasecmp(x, "png")) {
        /* raymite's FM does not play or show files yet: said, not faked */
        set_status(f, "%s: FM cannot play or show this file here", name);
        return;
    }
    set_status(f, "%s", name);
}

static void edit_selected(fm *f, int make_new)
{
    fm_panel *p = &f->st->p[f->st->active];
    char name[FS_NAME_MAX + 1] = "";
    if (make_new) {
        if (ask(f, "New file name: ", name, sizeof name) < 0 || !name[0]) {
            set_status(f, "Create file cancelled");
            return;
        }
        if (!valid_leaf(name)) {
            set_status(f, "Invalid file name");
            return;
        }
    } else {
        fm_item *it = selected(p);
        if (!it || it->is_dir) {
            set_status(f, "Select a file to edit");
            return;
        }
        snprintf(name, sizeof name, "%s", it->name);
    }
    fs_path a;
    if (child(p->path, name, &a, p->drive)) {
        set_status(f, "Path too long");
        return;
    }
    if (make_new) {
        fs_info inf;
        if (fs_stat(f->fs, &a, &inf) == FS_OK) {
            set_status(f, "Target already exists");
            return;
        }
        fs_err e;
        FILE *fp = fs_open(f->fs, &a, "w", &e);
        if (!fp) {
            set_status(f, "Cannot create %c:%s", drive_letter(a.drive), a.rel);
            return;
        }
        fclose(fp);
        reload_all(f, name);
    }
    enter_cwd(f, p);
    edit_file(f, &a, name);
}

static void change_drive(fm *f, int d)
{
    fm_panel *p = &f->st->p[f->st->active];
    fs_path root = {d, "/"};
    fs_info inf;
    if (fs_stat(f->fs, &root, &inf) != FS_OK) {
        set_status(f, "Drive %c: not ready", drive_letter(d));
        return;
    }
    p->drive = d;
    snprintf(p->path, sizeof p->path, "/");
    p->top = 0;
    load_panel(f, p, "");
    set_status(f, "Switched to %c:", drive_letter(d));
}

/* "/" then a prefix: the selection jumps to the first name that starts
 * with it (name sort). */
static int type_select(fm *f)
{
    fm_panel *p = &f->st->p[f->st->active];
    if (p->sort != 0) {
        p->sort = 0;
        load_panel(f, p, NULL);
    }
    char pre[FS_NAME_MAX + 1] = "";
    int n = 0;
    for (;;) {
        if (n)
            set_status(f, "Type-select: %s", pre);
        else
            set_status(f, "Type-select: type filename prefix (ENTER=open, ESC=cancel)");
        draw(f);
        int k = con_key(f->c);
        if (k == CON_EOF || k == 27) {
            set_status(f, "Type-select cancelled");
            return 0;
        }
        if (k == '\r' || k == '\n') {
            open_item(f);
            return 0;
        }
        if (k == 8) {
            if (n)
                pre[--n] = 0;
        } else if (k >= 32 && k < 127 && n < FS_NAME_MAX) {
            pre[n++] = (char)k;
            pre[n] = 0;
        } else {
            return k; /* handled as a normal key */
        }
        int i;
        for (i = 0; i < p->n; i++)
            if (!strncasecmp(p->it[i].name, pre, (size_t)n))
                break;
        if (i < p->n)
            p->sel = i;
        else if (n)
            set_status(f, "No match: %s", pre);
    }
}

/* ---- the loop ---------------------------------------------------------- */

static int fm_loop(fm *f)
{
    int pending = 0;
    for (;;) {
        fm_panel *p = &f->st->p[f->st->active];
        int rows = list_rows(f);
        int k;
        if (pending) {
            k = pending;
            pending = 0;
        } else {
            draw(f);
            k = con_key(f->c);
        }
        if (k == CON_EOF)
            return 0;
        if (k >= 'a' && k <= 'z')
            k -= 32; /* the letters are case-insensitive */
        switch (k) {
        case 27: return 0;
        case '\t': case KEY_LEFT: case KEY_RIGHT:
            f->st->active = !f->st->active;
            break;
        case 19: f->st->active = 0; break; /* Ctrl-S */
        case 4: f->st->active = 1; break;  /* Ctrl-D */
        case KEY_UP: case 5: p->sel--; break;
        case KEY_DOWN: case 24: p->sel++; break;
        case KEY_PGUP: case 16: p->sel -= rows; break;
        case KEY_PGDN: case 12: p->sel += rows; break;
        case KEY_HOME: case 21: /* the root of the drive */
            if (!at_root(p)) {
                snprintf(p->path, sizeof p->path, "/");
                load_panel(f, p, "");
            }
            p->sel = p->top = 0;
            break;
        case KEY_END: case 11: p->sel = p->n - 1; break;
        case 8: /* Backspace: the parent folder */
            if (!at_root(p) && p->n && !strcmp(p->it[0].name, "..")) {
                p->sel = 0;
                open_item(f);
            }
            break;
        case '\r': case '\n': case KEY_F2: open_item(f); break;
        case KEY_F1: case 'H': case '?': help_screen(f); break;
        case KEY_F3: case 'L': list_file(f); break;
        case KEY_F4: case 'E': edit_selected(f, 0); break;
        case 'N': edit_selected(f, 1); break;
        case KEY_F5: case 'Y': op_copy(f); break;
        case KEY_DEL: op_delete(f, 0); break;
        case 'X': op_delete(f, 1); break;
        case 'R': op_rename(f, 0); break;
        case 'D': op_rename(f, 1); break;
        case 'M': op_move(f); break;
        case KEY_F11: case 'K': op_mkdir(f); break;
        case 'G': go_path(f); break;
        case KEY_F9: case 'F': set_filter(f); break;
        case KEY_F10: case 'W':
            snprintf(p->filter, sizeof p->filter, "*");
            load_panel(f, p, NULL);
            set_status(f, "Filter cleared");
            break;
        case 'A': change_drive(f, 0); break;
        case 'B': change_drive(f, 1); break;
        case 'C': set_status(f, "C: is only available on RP2350 USB builds"); break;
        case 'S': {
            static const char *const names[] = {"name", "datetime", "type then name"};
            p->sort = (p->sort + 1) % 3;
            load_panel(f, p, NULL);
            set_status(f, "Sort: %s", names[p->sort]);
            break;
        }
        case ' ':
            if (p->n && strcmp(p->it[p->sel].name, "..")) {
                p->mark[p->sel] = !p->mark[p->sel];
                p->sel++;
                set_status(f, "Marked: %d", marked_count(p));
            } else {
                set_status(f, "Select a file or directory to mark");
            }
            break;
        case '*':
            for (int i = 0; i < p->n; i++)
                p->mark[i] = strcmp(p->it[i].name, "..") != 0;
            set_status(f, "Marked: %d", marked_count(p));
            break;
        case '\\':
            memset(p->mark, 0, (size_t)p->n);
            set_status(f, "Marks cleared");
            break;
        case '/': pending = type_select(f); break;
        case KEY_F6: case 'T': case KEY_F7: case KEY_F8: case '-': case '+': case '=':
            set_status(f, "No audio playing");
            break;
        default: break;
        }
    }
}

static void init_panel(fm_panel *p, int drive, const char *path)
{
    memset(p, 0, sizeof *p);
    p->drive = drive;
    snprintf(p->path, sizeof p->path, "%s", path);
    snprintf(p->filter, sizeof p->filter, "*");
}

bas_status con_fm(console *c)
{
    fm f;
    memset(&f, 0, sizeof f);
    f.c = c;
    f.fs = &c->cfg.bind->fs;
    if (!c->fm) {
        c->fm = calloc(1, sizeof *c->fm);
        if (!c->fm) {
            con_print(c, "Error : Not enough memory\n");
            return BAS_ERROR;
        }
    }
    f.st = c->fm;
    if (!f.st->used) { /* both panels start in the current folder */
        for (int k = 0; k < 2; k++)
            init_panel(&f.st->p[k], f.fs->cur, f.fs->cwd[f.fs->cur]);
        f.st->used = 1;
        set_status(&f, "FM ready");
    } else {
        set_status(&f, "FM context restored");
    }
    if (take_screen(&f)) {
        con_print(c, "Error : Not enough memory\n");
        return BAS_ERROR;
    }
    if (f.scr.cols < FM_MIN_COLS || f.scr.rows < FM_MIN_ROWS) {
        leave_screen(&f);
        con_print(c, f.scr.cols < FM_MIN_COLS ? "Error : FM needs at least 50 columns\n"
                                               : "Error : FM needs at least 8 rows\n");
        return BAS_ERROR;
    }
    load_panel(&f, &f.st->p[0], NULL);
    load_panel(&f, &f.st->p[1], NULL);
    fm_loop(&f);
    for (int k = 0; k < 2; k++)
        free_items(&f.st->p[k]);
    leave_screen(&f);
    c->cfg.host->col = 0;
    return BAS_OK;
}

void con_fm_free(console *c)
{
    if (c->fm)
        for (int k = 0; k < 2; k++)
            free_items(&c->fm->p[k]);
    free(c->fm);
    c->fm = NULL;
}
