/* editor.c - EDIT and EDIT FILE f$: the full-screen editor of the manual's
 * "Full Screen Editor" chapter, on the VT100 terminal and on the window's
 * screen (edscreen.c draws both). The text is one buffer of lines ending in
 * "\n" with the cursor as an offset into it (cut, paste and find work on
 * offsets); every key fills the screen grid again and what changed is
 * drawn. */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct ed {
    console *c;
    char *t;            /* the text; every line ends in "\n" */
    size_t n, cap;
    size_t cur;         /* cursor offset */
    size_t top;         /* first line shown */
    size_t hx;          /* the cursor's line is shown from this column (the
                           firmware's edx: only that line scrolls sideways) */
    size_t want;        /* the screen column Up / Down aim for (tempx) */
    ed_screen scr;      /* the terminal and/or the window; rows - 2 lines of text */
    int insert;
    int changed;
    int mark;           /* mark mode */
    size_t mark_at;
    char *clip;
    size_t nclip;
    char find[CON_LINE_MAX + 1];
    char msg[80];       /* shown on the status line until the next key */
    int last_key;
    int foundit;        /* the last key found the search text: F8 may replace it */
} ed;

static int grow(ed *e, size_t need)
{
    if (need <= e->cap)
        return 0;
    size_t cap = e->cap ? e->cap : 4096;
    while (cap < need)
        cap *= 2;
    char *t = realloc(e->t, cap);
    if (!t)
        return -1;
    e->t = t;
    e->cap = cap;
    return 0;
}

static size_t line_start(const ed *e, size_t p)
{
    while (p > 0 && e->t[p - 1] != '\n')
        p--;
    return p;
}

static size_t line_end(const ed *e, size_t p)
{
    while (p < e->n && e->t[p] != '\n')
        p++;
    return p;
}

static size_t line_no(const ed *e, size_t p)
{
    size_t l = 0;
    for (size_t i = 0; i < p && i < e->n; i++)
        l += e->t[i] == '\n';
    return l;
}

static size_t lines(const ed *e)
{
    return line_no(e, e->n);
}

/* Offset of line l, column col (clamped to the line). */
static size_t pos_of(const ed *e, size_t l, size_t col)
{
    size_t p = 0;
    while (l > 0 && p < e->n) {
        if (e->t[p++] == '\n')
            l--;
    }
    size_t end = line_end(e, p);
    return p + col < end ? p + col : end;
}

static int insert_text(ed *e, size_t at, const char *s, size_t len)
{
    if (grow(e, e->n + len + 1))
        return -1;
    memmove(e->t + at + len, e->t + at, e->n - at);
    memcpy(e->t + at, s, len);
    e->n += len;
    e->changed = 1;
    return 0;
}

static void delete_text(ed *e, size_t at, size_t len)
{
    memmove(e->t + at, e->t + at + len, e->n - at - len);
    e->n -= len;
    e->changed = 1;
}

/* ---- drawing: the text, the rule and the status line into the grid ---- */

/* The legend of the function keys that fits beside the status (the widest
 * of the firmware's that leaves room for it). */
static const char *legend(const ed *e, int avail)
{
    static const char *const edit_keys[] = {
        "ESC:Exit F1:Save F2:Run F3/6:Find/r F4:Mrk F5:Paste F7/8:Rpl/r F9:In F10:Out F12/^A:Beautify",
        "F1:Save F2:Run F3:Find F4:Mark F5:Paste F7:Repl F7/8:Rpl/r F12/^A:Btfy",
        "F1:Save F2:Run F3:Find F4:Mrk F5:Pst F9:In F10:Out ^A:Btfy",
        "F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy", "EDIT MODE"};
    static const char *const mark_keys[] = {
        "MARK MODE  ESC=Exit DEL:Delete F4:Cut F5:Copy F10:Export",
        "MARK MODE  ESC:Exit DEL:Del F4:Cut F5:Cpy F10:Out", "MARK MODE"};
    const char *const *list = e->mark ? mark_keys : edit_keys;
    int nl = e->mark ? 3 : 5;
    for (int i = 0; i < nl; i++)
        if ((int)strlen(list[i]) <= avail)
            return list[i];
    return list[nl - 1];
}

static void status_line(ed *e)
{
    ed_screen *s = &e->scr;
    char st[48];
    size_t ls = line_start(e, e->cur);
    snprintf(st, sizeof st, "L:%zu C:%zu %s", line_no(e, e->cur) + 1, e->cur - ls + 1,
             e->insert ? "INS" : "OVR");
    ed_screen_attr(s, s->rows - 2, 0, s->cols, -1, ED_RULE);
    if (e->msg[0]) {
        ed_screen_put(s, s->rows - 1, 0, e->msg, strlen(e->msg), NULL, CC_ERROR, ED_MSG);
        return;
    }
    const char *l = legend(e, s->cols - (int)strlen(st) - 1);
    ed_screen_put(s, s->rows - 1, 0, l, strlen(l), NULL, CC_STATUS, 0);
    ed_screen_put(s, s->rows - 1, s->cols - (int)strlen(st), st, strlen(st), NULL, CC_STATUS,
                  0);
}

/* The block-comment state at the start of line l (colour coding). */
static int block_at(const ed *e, size_t l, unsigned char *cls)
{
    int block = 0;
    size_t p = 0;
    for (size_t i = 0; i < l && p < e->n; i++) {
        size_t end = line_end(e, p);
        size_t w = end - p > CON_LINE_MAX ? CON_LINE_MAX : end - p;
        con_colour_line(e->t + p, w, cls, &block);
        p = end < e->n ? end + 1 : end;
    }
    return block;
}

enum { ED_SCROLLCHARS = 3 }; /* the firmware's SCROLLCHARS (below) */

/* Whatever moved the cursor (a find, a paste, Tab, a page, a cut), its
 * column stays on the screen: End's rule when it is off it. */
static void hx_keep(ed *e)
{
    size_t col = e->cur - line_start(e, e->cur), w = (size_t)e->scr.cols;
    if (col < e->hx || col - e->hx > w - 1)
        e->hx = col > w - 1 ? col - (w - 1 - ED_SCROLLCHARS) : 0;
}

static void draw(ed *e)
{
    ed_screen *s = &e->scr;
    hx_keep(e);
    int text_rows = s->rows - 2;
    size_t cl = line_no(e, e->cur);
    if (cl < e->top)
        e->top = cl;
    if (cl >= e->top + (size_t)text_rows)
        e->top = cl - (size_t)text_rows + 1;
    size_t lo = e->mark_at < e->cur ? e->mark_at : e->cur;
    size_t hi = e->mark_at < e->cur ? e->cur : e->mark_at;
    unsigned char cls[CON_LINE_MAX + 1];
    int block = s->colour ? block_at(e, e->top, cls) : 0;
    ed_screen_clear(s);
    size_t p = pos_of(e, e->top, 0);
    for (int r = 0; r < text_rows && p < e->n; r++) {
        size_t end = line_end(e, p);
        size_t len = end - p;
        if (s->colour) /* classes of the whole line, so the shown part is right */
            con_colour_line(e->t + p, len > CON_LINE_MAX ? CON_LINE_MAX : len, cls, &block);
        size_t off = (size_t)r == cl - e->top ? e->hx : 0; /* the cursor's line scrolls */
        if (off > len)
            off = len;
        size_t w = len - off > (size_t)s->cols ? (size_t)s->cols : len - off;
        /* classes exist for the first CON_LINE_MAX characters only */
        const unsigned char *c0 = s->colour && off + w <= CON_LINE_MAX ? cls + off : NULL;
        ed_screen_put(s, r, 0, e->t + p + off, w, c0, CC_NORMAL, 0);
        if (e->mark && lo < hi) {
            size_t a = lo > p + off ? lo : p + off, b = hi < p + off + w ? hi : p + off + w;
            for (size_t i = a; i < b; i++)
                ed_screen_attr(s, r, (int)(i - p - off), 1, -1, ED_MARK);
        }
        p = end < e->n ? end + 1 : end;
    }
    status_line(e);
    size_t col = e->cur - line_start(e, e->cur);
    col = col >= e->hx ? col - e->hx : 0;
    s->cx = col >= (size_t)s->cols ? s->cols - 1 : (int)col;
    s->cy = (int)(cl - e->top);
    ed_screen_show(s);
}

/* A line typed on the status line (F3's search text, ESC's question). */
static int ask(ed *e, const char *prompt, char *buf, int cap)
{
    ed_screen *s = &e->scr;
    int n = 0;
    buf[0] = 0;
    for (;;) {
        for (int i = 0; i < s->cols; i++)
            ed_screen_put(s, s->rows - 1, i, " ", 1, NULL, CC_STATUS, 0);
        int pl = (int)strlen(prompt);
        ed_screen_put(s, s->rows - 1, 0, prompt, (size_t)pl, NULL, CC_STATUS, 0);
        ed_screen_put(s, s->rows - 1, pl, buf, (size_t)n, NULL, CC_STATUS, 0);
        s->cx = pl + n;
        s->cy = s->rows - 1;
        ed_screen_show(s);
        int k = con_key(e->c);
        if (k == CON_EOF || k == 27)
            return -1;
        if (k == '\r' || k == '\n')
            return n;
        if (k == 8 && n > 0)
            buf[--n] = 0;
        else if (k >= 32 && k < 127 && n < cap - 1) {
            buf[n++] = (char)k;
            buf[n] = 0;
        } else if (k == KEY_F3 || k == KEY_SF3) {
            return -2; /* F3 again: the last search */
        }
    }
}

/* ---- keys ---------------------------------------------------------------- */

/* d lines up (< 0) or down, at column col of the new line (clamped). */
static void move_vert(ed *e, long d, size_t col)
{
    size_t l = line_no(e, e->cur);
    long nl = (long)l + d;
    long last = (long)lines(e) - 1;
    if (last < 0)
        last = 0;
    if (nl < 0)
        nl = 0;
    if (nl > last)
        nl = last;
    e->cur = pos_of(e, (size_t)nl, col);
}

static void do_find(ed *e)
{
    size_t len = strlen(e->find);
    if (!len)
        return;
    for (size_t k = 1; k <= e->n; k++) {
        size_t p = (e->cur + k) % (e->n ? e->n : 1);
        if (p + len <= e->n) {
            size_t i = 0;
            while (i < len && toupper((unsigned char)e->t[p + i]) ==
                                  toupper((unsigned char)e->find[i]))
                i++;
            if (i == len) {
                e->cur = p;
                e->foundit = 1;
                return;
            }
        }
    }
    snprintf(e->msg, sizeof e->msg, " NOT FOUND ");
}

/* Mark mode's end: cut (F4), copy (F5) or delete (DEL) the marked text. */
static void mark_end(ed *e, int k)
{
    size_t lo = e->mark_at < e->cur ? e->mark_at : e->cur;
    size_t hi = e->mark_at < e->cur ? e->cur : e->mark_at;
    if (k == KEY_F4 || k == KEY_F5) {
        char *nc = malloc(hi - lo + 1);
        if (nc) {
            memcpy(nc, e->t + lo, hi - lo);
            free(e->clip);
            e->clip = nc;
            e->nclip = hi - lo;
        }
    }
    if (k == KEY_F4 || k == KEY_DEL) {
        delete_text(e, lo, hi - lo);
        e->cur = lo;
    }
    e->mark = 0;
}

/* The manual's control-key equivalents of the editor's keys. */
static int ctrl_key(int k)
{
    switch (k) {
    case 19: return KEY_LEFT;   /* Ctrl-S */
    case 4: return KEY_RIGHT;   /* Ctrl-D */
    case 5: return KEY_UP;      /* Ctrl-E */
    case 24: return KEY_DOWN;   /* Ctrl-X */
    case 21: return KEY_HOME;   /* Ctrl-U */
    case 11: return KEY_END;    /* Ctrl-K */
    case 16: return KEY_PGUP;   /* Ctrl-P */
    case 12: return KEY_PGDN;   /* Ctrl-L */
    case 29: return KEY_DEL;    /* Ctrl-] */
    case 14: return KEY_INSERT; /* Ctrl-N */
    case 17: return KEY_F1;     /* Ctrl-Q */
    case 23: return KEY_F2;     /* Ctrl-W */
    case 18: return KEY_F3;     /* Ctrl-R */
    case 7: return KEY_SF3;     /* Ctrl-G */
    case 20: return KEY_F4;     /* Ctrl-T */
    case 25: return KEY_F5;     /* Ctrl-Y */
    case 22: return KEY_F5;     /* Ctrl-V */
    case 6: return KEY_F7;      /* Ctrl-F */
    case 15: return KEY_F9;     /* Ctrl-O */
    case 2: return KEY_F10;     /* Ctrl-B */
    case 1: return KEY_F12;     /* Ctrl-A */
    default: return k;
    }
}

/* Longest line over 255 characters (1-based number), or 0. */
static size_t long_line(const ed *e)
{
    size_t l = 0, p = 0;
    while (p < e->n) {
        size_t end = line_end(e, p);
        l++;
        if (end - p > CON_LINE_MAX)
            return l;
        p = end + 1;
    }
    return 0;
}

/* ---- import, export, beautify (F9, F10, F12) ---------------------------- */

/* A file name typed on the status line, on the drives (src/fs): 0 and the
 * path, or -1 (cancelled or a bad name: the message is set). ext: ".bas"
 * appended when the name has no extension (always, or only when the file
 * is not there: import). */
static int ask_file(ed *e, const char *prompt, int only_if_missing, fs_path *out)
{
    char buf[CON_LINE_MAX + 8];
    int r = ask(e, prompt, buf, CON_LINE_MAX + 1);
    if (r <= 0)
        return -1;
    fs_ctx *fs = &e->c->cfg.bind->fs;
    if (fs_parse(fs, buf, (size_t)r, out) != FS_OK) {
        snprintf(e->msg, sizeof e->msg, " FILE NOT FOUND ");
        return -1;
    }
    const char *base = fs_basename(out);
    fs_info inf;
    if (!strchr(base, '.') && (!only_if_missing || fs_stat(fs, out, &inf) != FS_OK)) {
        size_t l = strlen(out->rel);
        if (l + 4 <= FS_NAME_MAX)
            memcpy(out->rel + l, ".bas", 5);
    }
    return 0;
}

static void import_file(ed *e)
{
    fs_path p;
    if (ask_file(e, "Import file: ", 1, &p))
        return;
    fs_ctx *fs = &e->c->cfg.bind->fs;
    fs_err err;
    fs_info inf;
    if (fs_stat(fs, &p, &inf) != FS_OK || inf.is_dir) {
        snprintf(e->msg, sizeof e->msg, " FILE NOT FOUND ");
        return;
    }
    FILE *f = fs_open(fs, &p, "r", &err);
    size_t len = 0;
    char *t = f ? fs_read_stream(f, &len) : NULL;
    if (f)
        fclose(f);
    if (!t) {
        snprintf(e->msg, sizeof e->msg, " CANNOT OPEN FILE ");
        return;
    }
    size_t k = 0; /* carriage returns are left out */
    for (size_t i = 0; i < len; i++)
        if (t[i] != '\r')
            t[k++] = t[i];
    if (k && insert_text(e, e->cur, t, k)) {
        free(t);
        snprintf(e->msg, sizeof e->msg, " OUT OF MEMORY ");
        return;
    }
    free(t);
    snprintf(e->msg, sizeof e->msg, " IMPORTED %zu CHARS ", k);
}

/* n characters of s to a file, lines ending CR LF */
static void export_text(ed *e, const char *s, size_t n)
{
    fs_path p;
    if (ask_file(e, "Export to file: ", 0, &p))
        return;
    fs_err err;
    FILE *f = fs_open(&e->c->cfg.bind->fs, &p, "w", &err);
    if (!f) {
        snprintf(e->msg, sizeof e->msg, " CANNOT CREATE FILE ");
        return;
    }
    int bad = 0;
    for (size_t i = 0; i < n && !bad; i++)
        bad = (s[i] == '\n' && fputc('\r', f) == EOF) || fputc(s[i], f) == EOF;
    if (fclose(f) != 0 || bad) {
        snprintf(e->msg, sizeof e->msg, " CANNOT CREATE FILE ");
        return;
    }
    snprintf(e->msg, sizeof e->msg, " EXPORTED %zu CHARS ", n);
}

static void beautify(ed *e)
{
    int keep = 0;
    if (con_beautify_stray_blanks(e->t, e->n)) {
        snprintf(e->msg, sizeof e->msg, " KEEP BLANK LINES? (Y/N) ");
        draw(e);
        for (;;) {
            int k = con_key(e->c);
            if (k == 'y' || k == 'Y' || k == '\r' || k == '\n') {
                keep = 1;
                break;
            }
            if (k == 'n' || k == 'N')
                break;
            if (k == 27 || k == CON_EOF) {
                e->msg[0] = 0;
                return;
            }
        }
        e->msg[0] = 0;
    }
    size_t len;
    char *t = con_beautify(e->t, e->n, keep, &len);
    if (!t) {
        snprintf(e->msg, sizeof e->msg, " OUT OF MEMORY ");
        return;
    }
    if (grow(e, len + 2)) {
        free(t);
        snprintf(e->msg, sizeof e->msg, " OUT OF MEMORY ");
        return;
    }
    memcpy(e->t, t, len);
    e->n = len;
    free(t);
    if (e->n == 0 || e->t[e->n - 1] != '\n')
        e->t[e->n++] = '\n';
    e->changed = 1;
    e->cur = e->top = 0; /* the cursor at the start, as on the device */
}

/* ---- the sideways scroll of the cursor's line (the firmware's edx) ------
 * A line longer than the screen scrolls one column at a time: moving right
 * or typing with the cursor at the fourth column from the right edge
 * (SCROLLCHARS 3), moving left or deleting back at the fourth from the
 * left; End (and a join) puts the end of the line there at once; Home,
 * Enter, Up and Down show the line from its start again. */
static size_t edge(const ed *e)
{
    return (size_t)e->scr.cols - 1 - ED_SCROLLCHARS;
}

/* End's rule: the column at the edge when it is off the screen, else 0. */
static void hx_end(ed *e)
{
    size_t col = e->cur - line_start(e, e->cur);
    e->hx = col > (size_t)e->scr.cols - 1 ? col - edge(e) : 0;
}

/* Leading blanks of the line at p (Enter's indent). */
static size_t indent_of(const ed *e, size_t p)
{
    size_t ls = line_start(e, p), i = ls;
    while (i < e->n && e->t[i] == ' ')
        i++;
    return i - ls;
}

/* Returns the exit key: KEY_F1 (save), KEY_F2 (save and run), 27 (abandon). */
static int edit_loop(ed *e)
{
    for (;;) {
        draw(e);
        int k = con_key(e->c);
        e->msg[0] = 0;
        if (k == CON_EOF)
            return 27;
        k = ctrl_key(k);
        if (k != KEY_F7 && k != KEY_F8)
            e->foundit = 0; /* a replace must follow the find at once */
        int twice = k == e->last_key;
        e->last_key = k;
        size_t ls = line_start(e, e->cur), le = line_end(e, e->cur);
        int page = e->scr.rows - 2;
        /* the cursor's screen column before the key (the firmware's curx) */
        const size_t oldx = e->cur - ls >= e->hx ? e->cur - ls - e->hx : 0;
        if (e->mark) {
            switch (k) {
            case 27: e->mark = 0; continue;
            case KEY_F4: case KEY_F5: case KEY_DEL: mark_end(e, k); continue;
            case KEY_F10: { /* the marked text to a file, the clipboard untouched */
                size_t lo = e->mark_at < e->cur ? e->mark_at : e->cur;
                size_t hi = e->mark_at < e->cur ? e->cur : e->mark_at;
                export_text(e, e->t + lo, hi - lo);
                e->mark = 0;
                continue;
            }
            default: break;
            }
        }
        switch (k) {
        case KEY_LEFT:
            if (e->cur > 0 && e->cur == ls) { /* to the end of the line above */
                e->cur--;
                hx_end(e);
            } else if (e->cur > 0) {
                e->cur--;
                if (e->hx > 0 && oldx <= ED_SCROLLCHARS)
                    e->hx--;
            }
            break;
        case KEY_RIGHT:
            if (e->cur < e->n && e->cur == le) { /* to the start of the next */
                e->cur++;
                e->hx = 0;
            } else if (e->cur < e->n) {
                e->cur++;
                if (oldx >= edge(e))
                    e->hx++;
            }
            break;
        case KEY_UP: /* to the screen column of the last sideways move */
            if (line_no(e, e->cur) > 0) {
                e->hx = 0;
                move_vert(e, -1, e->want);
            }
            break;
        case KEY_DOWN:
            if (line_no(e, e->cur) + 1 < lines(e)) {
                e->hx = 0;
                move_vert(e, 1, e->want);
            }
            break;
        case KEY_PGUP: move_vert(e, -page, e->cur - ls); break;
        case KEY_PGDN: move_vert(e, page, e->cur - ls); break;
        case KEY_HOME: /* twice: the start of the program */
            e->cur = twice ? 0 : ls;
            e->hx = 0;
            break;
        case KEY_END: /* twice: the end of the program */
            e->cur = twice ? line_start(e, e->n ? e->n - 1 : 0) : le;
            if (twice)
                e->cur = line_end(e, e->cur);
            hx_end(e);
            break;
        case KEY_INSERT: e->insert = !e->insert; break;
        case KEY_F4:
            e->mark = 1;
            e->mark_at = e->cur;
            break;
        case KEY_F5:
            if (!e->clip || !e->nclip)
                snprintf(e->msg, sizeof e->msg, " CLIPBOARD IS EMPTY ");
            else if (!insert_text(e, e->cur, e->clip, e->nclip))
                e->cur += e->nclip;
            break;
        case KEY_F7: { /* the replacement text becomes the clipboard */
            char buf[CON_LINE_MAX + 1];
            int r = ask(e, "Replace: ", buf, sizeof buf);
            if (r <= 0)
                break;
            char *nc = malloc((size_t)r);
            if (!nc)
                break;
            memcpy(nc, buf, (size_t)r);
            free(e->clip);
            e->clip = nc;
            e->nclip = (size_t)r;
        }
            /* fall through */
        case KEY_F8: /* the text found replaced by the clipboard */
            if (!e->foundit) {
                snprintf(e->msg, sizeof e->msg, " NOTHING TO REPLACE ");
                break;
            }
            if (!e->clip || !e->nclip) {
                snprintf(e->msg, sizeof e->msg, " CLIPBOARD IS EMPTY ");
                break;
            }
            {
                size_t fl = strlen(e->find);
                if (e->cur + fl > e->n)
                    fl = e->n - e->cur;
                delete_text(e, e->cur, fl);
                if (!insert_text(e, e->cur, e->clip, e->nclip))
                    e->cur += e->nclip;
            }
            break;
        case KEY_F9: import_file(e); break;
        case KEY_F10:
            if (!e->clip || !e->nclip)
                snprintf(e->msg, sizeof e->msg, " CLIPBOARD IS EMPTY ");
            else
                export_text(e, e->clip, e->nclip);
            break;
        case KEY_F12: beautify(e); break;
        case KEY_F3: {
            char buf[CON_LINE_MAX + 1];
            int r = ask(e, "Find (Use SHIFT-F3 to repeat): ", buf, sizeof buf);
            if (r == -1 || (r == 0 && !buf[0]))
                break;
            if (r > 0)
                memcpy(e->find, buf, sizeof buf);
            do_find(e);
            break;
        }
        case KEY_SF3: case KEY_F6: do_find(e); break;
        case KEY_DEL:
            if (e->mark)
                break;
            if (e->cur < e->n && !(e->t[e->cur] == '\n' && e->cur + 1 >= e->n)) {
                int join = e->t[e->cur] == '\n';
                delete_text(e, e->cur, 1);
                if (join)
                    hx_end(e);
            }
            break;
        case 8: { /* Backspace */
            size_t sp = 0; /* only blanks before the cursor: back to a tab stop */
            while (ls + sp < e->cur && e->t[ls + sp] == ' ')
                sp++;
            if (sp && ls + sp == e->cur) {
                size_t tab = (size_t)e->c->opt.tab, back = sp % tab ? sp % tab : tab;
                e->cur -= back;
                delete_text(e, e->cur, back);
            } else if (e->cur > 0 && e->cur == ls) { /* joins the line above */
                e->cur--;
                delete_text(e, e->cur, 1);
                hx_end(e);
            } else if (e->cur > 0) {
                e->cur--;
                delete_text(e, e->cur, 1);
                if (e->hx > 0 && oldx <= ED_SCROLLCHARS)
                    e->hx--;
            }
            break;
        }
        case '\r': case '\n': {
            /* at the end of a line the new one is indented as this one,
             * unless more keys are already waiting (a paste) */
            size_t ind = e->cur == le && e->cur > 0 && e->c->ipos >= e->c->ilen
                             ? indent_of(e, e->cur) : 0;
            char nl[1 + CON_LINE_MAX];
            nl[0] = '\n';
            if (ind > CON_LINE_MAX)
                ind = CON_LINE_MAX;
            memset(nl + 1, ' ', ind);
            if (!insert_text(e, e->cur, nl, 1 + ind))
                e->cur += 1 + ind;
            e->hx = 0;
            break;
        }
        case '\t': { /* spaces to the next tab stop (OPTION TAB) */
            size_t tab = (size_t)e->c->opt.tab, col = e->cur - ls;
            size_t nsp = tab - col % tab;
            if (!insert_text(e, e->cur, "        ", nsp))
                e->cur += nsp;
            break;
        }
        case 27: {
            if (e->changed) {
                char buf[8];
                if (ask(e, "Exit and discard all changes (Y/N): ", buf, sizeof buf) < 1 ||
                    toupper((unsigned char)buf[0]) != 'Y')
                    break;
            }
            return 27;
        }
        case KEY_F1:
        case KEY_F2: {
            size_t bad = e->c->edit_plain ? 0 : long_line(e);
            if (bad) {
                snprintf(e->msg, sizeof e->msg, " LINE %zu TOO LONG", bad);
                break;
            }
            return k;
        }
        default:
            if (k >= 32 && k < 127 && !e->mark) {
                char ch = (char)k;
                if (!e->insert && e->cur < e->n && e->t[e->cur] != '\n') {
                    e->t[e->cur] = ch;
                    e->changed = 1;
                    e->cur++;
                } else if (!insert_text(e, e->cur, &ch, 1)) {
                    e->cur++;
                }
                if (oldx >= edge(e))
                    e->hx++;
            }
            break;
        }
        size_t col = e->cur - line_start(e, e->cur);
        hx_keep(e);
        if (k != KEY_UP && k != KEY_DOWN)
            e->want = col - e->hx;
    }
}

int con_edit(console *c, const char *text, size_t len, size_t start_line, size_t start_col,
             char **out_text,
             size_t *out_len)
{
    ed e;
    memset(&e, 0, sizeof e);
    e.c = c;
    e.insert = 1;
    /* tabs become spaces to even columns, as the loader reads them */
    for (size_t i = 0; i < len; i++) {
        char ch = text[i];
        if (ch == '\r')
            continue;
        if (ch == '\t') {
            size_t col = e.n - line_start(&e, e.n);
            do {
                if (grow(&e, e.n + 2))
                    goto nomem;
                e.t[e.n++] = ' ';
            } while (++col % 2);
            continue;
        }
        if (grow(&e, e.n + 2))
            goto nomem;
        e.t[e.n++] = ch;
    }
    if (e.n == 0 || e.t[e.n - 1] != '\n') {
        if (grow(&e, e.n + 2))
            goto nomem;
        e.t[e.n++] = '\n';
    }
    e.cur = pos_of(&e, start_line, start_col);
    if (ed_screen_open(&e.scr, c))
        goto nomem;
    con_term_raw(c, 1);
    c->decode = 1;
    int k = edit_loop(&e);
    c->decode = 0;
    ed_screen_close(&e.scr);
    con_term_raw(c, 0);
    c->cfg.host->col = 0;
    c->edit_line = line_no(&e, e.cur);
    c->edit_col = e.cur - line_start(&e, e.cur);
    free(e.clip);
    if (k == 27) {
        free(e.t);
        return 0;
    }
    if (e.n == 1) /* only the empty line the editor keeps */
        e.n = 0;
    *out_text = e.t;
    *out_len = e.n;
    return k == KEY_F2 ? 2 : 1;
nomem:
    free(e.t);
    return -1;
}
