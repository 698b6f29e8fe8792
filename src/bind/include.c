/* include.c - program text as the firmware's CMM2 loader (misc/FileIO.c
 * FileLoadCMM2Program / importfile) prepares it once a program uses a
 * loader directive: #INCLUDE "file" (".INC" added, only .inc files, no
 * include inside an include), #DEFINE "from", "to", #COMMENT START / END,
 * #MMDEBUG ON / OFF. Included files are read through the drives (src/fs).
 * A program without directives is left exactly as it is. */
#define _POSIX_C_SOURCE 200809L
#include "bind_files.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define MAX_DEFINES 32 /* the firmware's MAXDEFINES on the RP2350 */

typedef struct buf {
    char *p;
    size_t n, cap;
    int oom;
} buf;

typedef struct loader {
    bind_ctx *b;
    buf out;
    char from[MAX_DEFINES][32], to[MAX_DEFINES][32];
    int ndef;
    int debug_on; /* #MMDEBUG ON: MMDEBUG lines are kept */
    int message;  /* CMM2 LOAD: "Importing NAME" for each #INCLUDE */
    char *err;
    size_t errlen;
} loader;

static void put(buf *o, const char *s, size_t n)
{
    if (o->oom)
        return;
    if (o->n + n + 1 > o->cap) {
        size_t c = o->cap ? o->cap * 2 : 4096;
        while (c < o->n + n + 1)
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
    o->p[o->n] = 0;
}

static int fail(loader *L, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(L->err, L->errlen, fmt, ap);
    va_end(ap);
    return -1;
}

/* cmpstr: word is a case-insensitive prefix of s */
static int starts(const char *s, const char *word)
{
    return strncasecmp(s, word, strlen(word)) == 0;
}

/* The next "..." string at *s into out (at most cap - 1 bytes). */
static int quoted(const char **s, char *out, size_t cap)
{
    const char *p = strchr(*s, '"');
    if (!p)
        return -1;
    const char *e = strchr(p + 1, '"');
    if (!e || (size_t)(e - p - 1) >= cap)
        return -1;
    memcpy(out, p + 1, (size_t)(e - p - 1));
    out[e - p - 1] = 0;
    *s = e + 1;
    return 0;
}

/* One program line made as the loader makes it: the comment cut off, the
 * #DEFINEs and "=<" / "=>" replaced outside strings; kept when anything
 * is left. */
static void code_line(loader *L, const char *s, size_t n)
{
    char line[1024];
    size_t k = 0;
    int inq = 0;
    for (size_t i = 0; i < n && k < sizeof line - 40; i++) {
        char c = s[i];
        if (c == '"')
            inq = !inq;
        if (!inq && c == '\'')
            break;
        if (!inq) {
            int hit = 0;
            for (int d = 0; d < L->ndef && !hit; d++) {
                size_t fl = strlen(L->from[d]);
                if (fl && i + fl <= n && strncasecmp(s + i, L->from[d], fl) == 0) {
                    size_t tl = strlen(L->to[d]);
                    if (k + tl < sizeof line - 40) {
                        memcpy(line + k, L->to[d], tl);
                        k += tl;
                    }
                    i += fl - 1;
                    hit = 1;
                }
            }
            if (hit)
                continue;
            if (c == '=' && i + 1 < n && (s[i + 1] == '<' || s[i + 1] == '>')) {
                line[k++] = s[i + 1];
                line[k++] = '=';
                i++;
                continue;
            }
        }
        line[k++] = c;
    }
    while (k > 0 && (line[k - 1] == ' ' || line[k - 1] == '\t'))
        k--;
    if (k == 0)
        return;
    put(&L->out, line, k);
    put(&L->out, "\n", 1);
}

static int run_text(loader *L, const char *src, size_t len, int nested, const fs_path *dir);

/* #INCLUDE "name": the file's lines after a "'#X:/path" marker line */
static int include(loader *L, const char *arg, const fs_path *dir)
{
    char name[FS_NAME_MAX + 8];
    const char *s = arg;
    if (quoted(&s, name, FS_NAME_MAX + 1) != 0)
        return fail(L, "Invalid syntax");
    size_t nl = strlen(name);
    const char *slash = strrchr(name, '/');
    const char *bslash = strrchr(name, '\\');
    const char *last = slash > bslash ? slash : bslash;
    if (!strchr(last ? last : name, '.'))
        strcat(name, ".INC"), nl += 4;
    if (nl < 4 || strcasecmp(name + nl - 4, ".inc") != 0)
        return fail(L, "must be a .inc file");
    /* a name without a drive is relative to the program's folder */
    fs_ctx view = L->b->fs;
    view.cur = dir->drive;
    strcpy(view.cwd[dir->drive], dir->rel);
    fs_path p;
    fs_err e = fs_parse(&view, name, nl, &p);
    if (e)
        return fail(L, "%s", fs_message(&L->b->fs, e, view.cur));
    if (L->message) { /* the firmware's text: drive, folder, "/", the name as written */
        char line[2 * FS_NAME_MAX + 32];
        int drive_given = nl >= 2 && name[1] == ':';
        snprintf(line, sizeof line, "Importing %s%s%s%s\n", drive_given ? "" : (dir->drive ? "B:" : "A:"),
                 drive_given ? "" : dir->rel, drive_given ? "" : "/", name);
        bas_channel_write(L->b->vm, 0, line, strlen(line));
    }
    FILE *f = fs_open(&L->b->fs, &p, "r", &e);
    if (!f)
        return fail(L, "%s", fs_message(&L->b->fs, e, p.drive));
    buf text = {0};
    char chunk[4096];
    size_t r;
    while ((r = fread(chunk, 1, sizeof chunk, f)) > 0)
        put(&text, chunk, r);
    fclose(f);
    if (text.oom) {
        free(text.p);
        return fail(L, "Not enough memory");
    }
    char marker[FS_NAME_MAX + 16];
    int mn = snprintf(marker, sizeof marker, "'#%c:%s\n", 'A' + p.drive, p.rel);
    put(&L->out, marker, (size_t)mn);
    int rc = run_text(L, text.p ? text.p : "", text.n, 1, dir);
    free(text.p);
    return rc;
}

static int run_text(loader *L, const char *src, size_t len, int nested, const fs_path *dir)
{
    int ignore = 0;
    size_t i = 0;
    while (i < len) {
        size_t e = i;
        while (e < len && src[e] != '\n')
            e++;
        size_t n = e - i;
        const char *s = src + i;
        i = e + 1;
        if (n && s[n - 1] == '\r')
            n--;
        while (n && (*s == ' ' || *s == '\t'))
            s++, n--;
        char line[1024];
        if (n >= sizeof line)
            n = sizeof line - 1;
        memcpy(line, s, n);
        line[n] = 0;
        if (line[0] == '#') {
            const char *d = line + 1;
            if (starts(d, "DEFINE")) {
                if (L->ndef >= MAX_DEFINES)
                    return fail(L, "Too many #DEFINE statements");
                const char *q = d + 6;
                if (quoted(&q, L->from[L->ndef], 32) || quoted(&q, L->to[L->ndef], 32))
                    return fail(L, "Invalid syntax");
                L->ndef++;
            } else if (starts(d, "COMMENT END"))
                ignore = 0;
            else if (starts(d, "COMMENT START"))
                ignore = 1;
            else if (starts(d, "MMDEBUG ON"))
                L->debug_on = 1;
            else if (starts(d, "MMDEBUG OFF"))
                L->debug_on = 0;
            else if (starts(d, "INCLUDE")) {
                if (nested)
                    return fail(L, "Can't import from an import");
                if (include(L, d + 7, dir))
                    return -1;
            }
            continue; /* every # line is the loader's, none reaches the program */
        }
        if (ignore)
            continue;
        if ((n >= 4 && strncasecmp(line, "rem ", 4) == 0) || strcasecmp(line, "rem") == 0)
            continue;
        if (!L->debug_on && starts(line, "MMDEBUG ") && !nested)
            continue;
        code_line(L, line, n);
    }
    return 0;
}

/* 1 if some line starts with a loader directive */
static int has_directives(const char *src, size_t len)
{
    size_t i = 0;
    while (i < len) {
        while (i < len && (src[i] == ' ' || src[i] == '\t'))
            i++;
        if (i < len && src[i] == '#') {
            const char *d = src + i + 1;
            size_t left = len - i - 1;
            static const char *const words[] = {"INCLUDE", "DEFINE", "COMMENT", "MMDEBUG"};
            for (int w = 0; w < 4; w++)
                if (left >= strlen(words[w]) && strncasecmp(d, words[w], strlen(words[w])) == 0)
                    return 1;
        }
        while (i < len && src[i] != '\n')
            i++;
        i++;
    }
    return 0;
}

/* The loader over src; message: CMM2 LOAD's "Importing" lines. */
static char *prepare(bind_ctx *b, const char *src, size_t len, int message, int beside,
                     size_t *out_len, char *err, size_t errlen);

char *bind_files_load_text(bind_ctx *b, const char *src, size_t len, size_t *out_len,
                           char *err, size_t errlen)
{
    err[0] = 0;
    char *copy;
    if (!has_directives(src, len)) {
        copy = malloc(len + 1);
        if (!copy) {
            snprintf(err, errlen, "Not enough memory");
            return NULL;
        }
        memcpy(copy, src, len);
        copy[len] = 0;
        *out_len = len;
        return copy;
    }
    return prepare(b, src, len, 0, 1, out_len, err, errlen);
}

char *bind_files_cmm2_text(bind_ctx *b, const char *src, size_t len, int message,
                           size_t *out_len, char *err, size_t errlen)
{
    err[0] = 0;
    return prepare(b, src, len, message, 0, out_len, err, errlen);
}

/* beside: includes are relative to the program's folder (b->prog_dir,
 * RUN and CHAIN), else to the current folder (CMM2 LOAD / RUN, which has
 * made the program's folder current) */
static char *prepare(bind_ctx *b, const char *src, size_t len, int message, int beside,
                     size_t *out_len, char *err, size_t errlen)
{
    char *copy;
    loader *L = calloc(1, sizeof *L);
    if (!L) {
        snprintf(err, errlen, "Not enough memory");
        return NULL;
    }
    L->b = b;
    L->message = message;
    L->err = err;
    L->errlen = errlen;
    fs_path dir = {b->fs.cur, ""};
    strcpy(dir.rel, b->fs.cwd[b->fs.cur]);
    size_t pd = strlen(b->prog_dir);
    if (beside && pd >= 3 && b->prog_dir[1] == ':' && b->prog_dir[2] == '/' && pd - 2 < sizeof dir.rel) {
        dir.drive = b->prog_dir[0] == 'A' ? 0 : 1;
        memcpy(dir.rel, b->prog_dir + 2, pd - 2);
        dir.rel[pd - 2 > 1 ? pd - 3 : 1] = 0; /* "/src/" -> "/src", "/" stays */
    }
    put(&L->out, "", 0);
    int rc = run_text(L, src, len, 0, &dir);
    if (!rc && L->out.oom)
        rc = fail(L, "Not enough memory");
    copy = rc ? NULL : L->out.p;
    *out_len = rc ? 0 : L->out.n;
    if (rc)
        free(L->out.p);
    free(L);
    return copy;
}
