/* fs_path.c - BASIC file names to drive paths, without touching the host:
 * the firmware's normalisation (getFstring, drivecheck, fullpath), its
 * length limits, wildcard matching, CWD$ text and the error texts. */
#include "fs.h"

#include <ctype.h>
#include <string.h>

const char *fs_message(fs_ctx *fs, fs_err e, int drive)
{
    (void)fs;
    int b = drive == 1; /* B: speaks FatFS, A: littlefs (misc/FileIO.c) */
    static const char fat_denied[] =
        "FAccess denied due to prohibited access or directory full";
    switch (e) {
    case FS_OK:
        return "";
    case FS_ERR_NO_FILE:
        return "Could not find the file";
    case FS_ERR_NO_PATH:
        return "Could not find the path";
    case FS_ERR_EXISTS:
        return b ? "Access denied due to prohibited access" : "Entry already exists";
    case FS_ERR_NOT_DIR:
        return b ? "Could not find the path" : "Entry is not a dir";
    case FS_ERR_IS_DIR:
        return b ? fat_denied : "Entry is a dir";
    case FS_ERR_NOT_EMPTY:
        return b ? fat_denied : "Dir is not empty";
    case FS_ERR_DENIED:
        return b ? fat_denied : "Access denied due to prohibited access";
    case FS_ERR_NO_SPACE:
        return b ? fat_denied : "No space left on device";
    case FS_ERR_TOO_BIG:
        return b ? fat_denied : "File too large";
    case FS_ERR_IO:
        return b ? "A hard error occurred in the low level disk I/O layer"
                 : "Error during device operation";
    case FS_ERR_NAME_CHAR:
        return "Invalid character in filename";
    case FS_ERR_NAME_LONG:
        return "Filename > 127 characters";
    case FS_ERR_PATH_LONG:
        return "Pathname > 127 characters";
    case FS_ERR_BAD_DISK:
        return "Invalid disk";
    case FS_ERR_NO_DRIVE:
        return b ? "B: drive folder not found" : "A: drive folder not found";
    case FS_ERR_BAD_NAME:
        return b ? "The path name format is invalid" : "Invalid parameter";
    case FS_ERR_SAME:
        return "Source and destination are the same";
    case FS_ERR_NOMEM:
        return "Not enough memory";
    }
    return "Error during device operation";
}

void fs_init(fs_ctx *fs)
{
    memset(fs, 0, sizeof *fs);
    fs->cur = 1;
    fs->drive[1].nocase = 1;
    strcpy(fs->cwd[0], "/");
    strcpy(fs->cwd[1], "/");
}

static int drive_letter(char c)
{
    c = (char)toupper((unsigned char)c);
    return c == 'A' ? 0 : c == 'B' ? 1 : c == 'C' ? 2 : -1;
}

/* getFstring's part: '\' to '/', "X:name" to "X:/name", refused
 * characters, the 127 limit. buf gets a C string (FS_NAME_MAX + 2 bytes). */
static fs_err clean(const char *name, size_t len, char *buf)
{
    if (memchr(name, 0, len))
        return FS_ERR_NAME_CHAR; /* [compat] the firmware cuts the name at a NUL */
    if (len > 255)
        return FS_ERR_NAME_LONG;
    char tmp[260];
    size_t n = 0;
    for (size_t i = 0; i < len; i++)
        tmp[n++] = name[i] == '\\' ? '/' : name[i];
    tmp[n] = 0;
    if (n >= 2 && drive_letter(tmp[0]) >= 0 && tmp[1] == ':' && tmp[2] != '/') {
        memmove(tmp + 3, tmp + 2, n - 1);
        tmp[2] = '/';
        n++;
    }
    const char *q = tmp;
    if (n >= 2 && drive_letter(tmp[0]) >= 0 && tmp[1] == ':')
        q += 2;
    for (; *q; q++)
        if (strchr(":\"<>|", *q))
            return FS_ERR_NAME_CHAR;
    if (n > FS_NAME_MAX)
        return FS_ERR_NAME_LONG;
    memcpy(buf, tmp, n + 1);
    return FS_OK;
}

/* fullpath's part on a cleaned name: the drive, the join with the cwd, "."
 * and "..". The drive path may be 128 characters ("/" and a name of 127). */
static fs_err resolve(const fs_ctx *fs, const char *s, fs_path *out)
{
    int d = fs->cur;
    if (s[0] && s[1] == ':') {
        d = drive_letter(s[0]);
        if (d < 0 || d >= FS_DRIVES)
            return FS_ERR_BAD_DISK;
        s += 2;
    }
    char joined[2 * FS_NAME_MAX + 8];
    if (s[0] == '/')
        strcpy(joined, s);
    else {
        strcpy(joined, fs->cwd[d]);
        if (s[0]) {
            if (strcmp(joined, "/") != 0)
                strcat(joined, "/");
            strcat(joined, s);
        }
    }
    /* components onto a stack; ".." at the root stays at the root: the
     * sandbox's first wall is that no name can say "above the drive" */
    char res[FS_NAME_MAX + 2];
    size_t rl = 0;
    char *save = joined;
    for (;;) {
        while (*save == '/')
            save++;
        if (!*save)
            break;
        char *end = strchr(save, '/');
        size_t cl = end ? (size_t)(end - save) : strlen(save);
        if (cl == 1 && save[0] == '.') {
            /* nothing */
        } else if (cl == 2 && save[0] == '.' && save[1] == '.') {
            while (rl > 0 && res[rl - 1] != '/')
                rl--;
            if (rl > 0)
                rl--;
        } else {
            if (rl + 1 + cl > FS_NAME_MAX + 1)
                return FS_ERR_PATH_LONG;
            res[rl++] = '/';
            memcpy(res + rl, save, cl);
            rl += cl;
        }
        save += cl;
    }
    if (rl == 0)
        res[rl++] = '/';
    res[rl] = 0;
    /* fullpath's limit: the folder with its "X:" within 127 characters;
     * the name itself was limited by clean() */
    size_t dl = (size_t)(strrchr(res, '/') - res);
    if ((dl ? dl : 1) + 2 > FS_NAME_MAX)
        return FS_ERR_PATH_LONG;
    out->drive = d;
    memcpy(out->rel, res, rl + 1);
    return FS_OK;
}

fs_err fs_parse(const fs_ctx *fs, const char *name, size_t len, fs_path *out)
{
    char buf[FS_NAME_MAX + 2];
    fs_err e = clean(name, len, buf);
    return e ? e : resolve(fs, buf, out);
}

int fs_has_wild(const char *s, size_t len)
{
    return memchr(s, '*', len) || memchr(s, '?', len);
}

fs_err fs_parse_pattern(const fs_ctx *fs, const char *name, size_t len,
                        fs_path *dir, char *pat)
{
    char buf[FS_NAME_MAX + 2];
    fs_err e = clean(name, len, buf);
    if (e)
        return e;
    char *slash = strrchr(buf, '/');
    if (!slash) {
        strcpy(pat, buf);
        buf[0] = 0;
    } else {
        strcpy(pat, slash + 1);
        slash[slash == buf || (slash == buf + 2 && buf[1] == ':')] = 0;
    }
    if (!pat[0])
        strcpy(pat, "*");
    if (fs_has_wild(buf, strlen(buf)))
        return FS_ERR_BAD_NAME; /* the manual: no wildcards in the path */
    return resolve(fs, buf, dir);
}

/* One character of a name, upper-cased as FatFS's get_achar does. */
static int up(const char **p)
{
    int c = (unsigned char)**p;
    if (c)
        (*p)++;
    return toupper(c);
}

/* The FatFS algorithm: skip `skip` characters, then match; with inf the
 * match may start at any later position. */
static int match_from(const char *pat, const char *nam, int skip, int inf)
{
    while (skip--)
        if (!up(&nam))
            return 0;
    if (!*pat && inf)
        return 1;
    int nc;
    do {
        const char *pp = pat, *np = nam;
        for (;;) {
            if (*pp == '?' || *pp == '*') {
                int nm = 0, nx = 0;
                do {
                    if (*pp++ == '?')
                        nm++;
                    else
                        nx = 1;
                } while (*pp == '?' || *pp == '*');
                if (match_from(pp, np, nm, nx))
                    return 1;
                nc = (unsigned char)*np;
                break;
            }
            int pc = up(&pp);
            nc = up(&np);
            if (pc != nc)
                break;
            if (pc == 0)
                return 1;
        }
        up(&nam);
    } while (inf && nc);
    return 0;
}

int fs_match(const char *pat, const char *name)
{
    return match_from(pat, name, 0, 0);
}

void fs_cwd_text(const fs_ctx *fs, char *buf)
{
    buf[0] = (char)('A' + fs->cur);
    buf[1] = ':';
    strcpy(buf + 2, fs->cwd[fs->cur]);
}

const char *fs_basename(const fs_path *p)
{
    return strrchr(p->rel, '/') + 1;
}
