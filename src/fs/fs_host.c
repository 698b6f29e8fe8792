/* fs_host.c - drive paths to host paths, and the file operations on them.
 * The sandbox lives here: every operation maps its path with map(), which
 * finds each component (without case on B:), and refuses any entry whose
 * real location (symbolic links followed) is outside the drive's folder.
 * Devices and FIFOs are never opened. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include "fs.h"
#include "fs_user.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

fs_err fs_from_errno(int e)
{
    switch (e) {
    case ENOENT:
        return FS_ERR_NO_FILE;
    case ENOTDIR:
        return FS_ERR_NO_PATH;
    case EEXIST:
        return FS_ERR_EXISTS;
    case EISDIR:
        return FS_ERR_IS_DIR;
    case ENOTEMPTY:
        return FS_ERR_NOT_EMPTY;
    case EACCES:
    case EPERM:
    case EROFS:
    case ELOOP:
    case ENXIO:
        return FS_ERR_DENIED;
    case ENOSPC:
#ifdef EDQUOT
    case EDQUOT:
#endif
        return FS_ERR_NO_SPACE;
    case EFBIG:
        return FS_ERR_TOO_BIG;
    case ENAMETOOLONG:
        return FS_ERR_NAME_LONG;
    case ENOMEM:
        return FS_ERR_NOMEM;
    default:
        return FS_ERR_IO;
    }
}

void fs_free(fs_ctx *fs)
{
    for (int d = 0; d < FS_DRIVES; d++) {
        free(fs->drive[d].root);
        free(fs->drive[d].real);
        fs->drive[d].root = fs->drive[d].real = NULL;
    }
}

int fs_set_root(fs_ctx *fs, int d, const char *dir, int create)
{
    char *copy = strdup(dir);
    if (!copy)
        return -1;
    free(fs->drive[d].root);
    free(fs->drive[d].real);
    fs->drive[d].root = copy;
    fs->drive[d].real = NULL;
    fs->drive[d].create = create;
    strcpy(fs->cwd[d], "/");
    return 0;
}

/* The drive's real folder, made when it is to be made on first use. */
static fs_err root_of(fs_ctx *fs, int d, const char **real)
{
    fs_drive *dr = &fs->drive[d];
    if (!dr->root || !dr->root[0])
        return FS_ERR_NO_DRIVE;
    struct stat st;
    if (dr->real && stat(dr->real, &st) == 0 && S_ISDIR(st.st_mode)) {
        *real = dr->real;
        return FS_OK;
    }
    if (dr->create && fs_make_dirs(dr->root, 0777) != 0)
        return FS_ERR_NO_DRIVE;
    char *r = realpath(dr->root, NULL);
    if (!r || stat(r, &st) != 0 || !S_ISDIR(st.st_mode)) {
        free(r);
        return FS_ERR_NO_DRIVE;
    }
    free(dr->real);
    dr->real = r;
    *real = r;
    return FS_OK;
}

/* 1 if host path h (which exists) really lies in the folder root. */
static int inside(const char *root, const char *h)
{
    char *r = realpath(h, NULL);
    if (!r)
        return 0;
    size_t n = strlen(root);
    int ok = strncmp(r, root, n) == 0 && (r[n] == 0 || r[n] == '/' || n == 1);
    free(r);
    return ok;
}

/* Replaces the last component of h (after the final '/') by the entry of
 * that folder whose name matches without case, the byte-smallest if there
 * are several. 1 if one was found. */
static int find_nocase(char *h)
{
    char *slash = strrchr(h, '/');
    const char *want = slash + 1;
    *slash = 0;
    DIR *dir = opendir(h[0] ? h : "/");
    *slash = '/';
    if (!dir)
        return 0;
    char best[NAME_MAX + 1];
    best[0] = 0;
    struct dirent *de;
    while ((de = readdir(dir)) != NULL) {
        if (strcasecmp(de->d_name, want) == 0 && strlen(de->d_name) == strlen(want) &&
            (!best[0] || strcmp(de->d_name, best) < 0))
            strcpy(best, de->d_name);
    }
    closedir(dir);
    if (!best[0])
        return 0;
    strcpy(slash + 1, best);
    return 1;
}

/* The host path of p in *out (malloc'd). *exists: the final entry is
 * there (as a name: a dangling link counts). Every folder on the way must
 * exist (NO_PATH), and whatever exists must lie inside the drive. */
static fs_err map(fs_ctx *fs, const fs_path *p, char **out, int *exists)
{
    const char *root;
    fs_err e = root_of(fs, p->drive, &root);
    if (e)
        return e;
    size_t rl = strlen(root);
    char *h = malloc(rl + strlen(p->rel) + 2);
    if (!h)
        return FS_ERR_NOMEM;
    strcpy(h, root);
    if (rl == 1)
        h[0] = 0; /* a drive at "/" itself */
    *exists = 1;
    const char *c = p->rel;
    while (*c == '/') {
        c++;
        if (!*c)
            break;
        const char *end = strchr(c, '/');
        size_t cl = end ? (size_t)(end - c) : strlen(c);
        size_t hl = strlen(h);
        h[hl] = '/';
        memcpy(h + hl + 1, c, cl);
        h[hl + 1 + cl] = 0;
        c += cl;
        struct stat st;
        int found = lstat(h, &st) == 0;
        if (!found && fs->drive[p->drive].nocase)
            found = find_nocase(h);
        if (!found) {
            if (*c) {
                free(h);
                return FS_ERR_NO_PATH;
            }
            *exists = 0;
            break;
        }
        if (*c && (stat(h, &st) != 0 || !S_ISDIR(st.st_mode))) {
            free(h);
            return FS_ERR_NO_PATH;
        }
    }
    if (!h[0])
        strcpy(h, "/");
    /* the check: the entry, or for a new one its folder, resolved */
    int ok;
    if (*exists)
        ok = inside(root, h);
    else {
        char *slash = strrchr(h, '/');
        *slash = 0;
        ok = inside(root, h[0] ? h : "/");
        *slash = '/';
    }
    if (!ok) {
        free(h);
        return FS_ERR_DENIED;
    }
    *out = h;
    return FS_OK;
}

char *fs_host_path(fs_ctx *fs, const fs_path *p, int must_exist, fs_err *err)
{
    char *h = NULL;
    int ex;
    fs_err e = map(fs, p, &h, &ex);
    if (!e && must_exist && !ex)
        e = FS_ERR_NO_FILE;
    if (!e && ex) {
        struct stat st;
        if (stat(h, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
            e = FS_ERR_DENIED;
    }
    if (e) {
        free(h);
        h = NULL;
    }
    *err = e;
    return h;
}

fs_err fs_stat(fs_ctx *fs, const fs_path *p, fs_info *out)
{
    char *h;
    int ex;
    fs_err e = map(fs, p, &h, &ex);
    if (e)
        return e;
    struct stat st;
    if (!ex || stat(h, &st) != 0) {
        free(h);
        return FS_ERR_NO_FILE;
    }
    free(h);
    out->is_dir = S_ISDIR(st.st_mode);
    out->size = out->is_dir ? 0 : (int64_t)st.st_size;
    out->mtime = (int64_t)st.st_mtime;
    return FS_OK;
}

FILE *fs_open(fs_ctx *fs, const fs_path *p, const char *mode, fs_err *err)
{
    int flags;
    const char *fmode;
    if (strcmp(mode, "r") == 0) {
        flags = O_RDONLY;
        fmode = "rb";
    } else if (strcmp(mode, "w") == 0) {
        flags = O_WRONLY | O_CREAT | O_TRUNC;
        fmode = "wb";
    } else if (strcmp(mode, "a") == 0) {
        flags = O_WRONLY | O_CREAT | O_APPEND;
        fmode = "ab";
    } else {
        flags = O_RDWR | O_CREAT;
        fmode = "r+b";
    }
    *err = FS_OK;
    if (p->rel[1] == 0) {
        *err = flags == O_RDONLY ? FS_ERR_NO_FILE : FS_ERR_BAD_NAME;
        return NULL;
    }
    char *h;
    int ex;
    fs_err e = map(fs, p, &h, &ex);
    if (e) {
        *err = e;
        return NULL;
    }
    if (!ex && flags == O_RDONLY) {
        free(h);
        *err = FS_ERR_NO_FILE;
        return NULL;
    }
    if (!ex && fs->drive[p->drive].nocase && fs_has_wild(p->rel, strlen(p->rel))) {
        free(h); /* FatFS will not make a name with wildcards */
        *err = FS_ERR_BAD_NAME;
        return NULL;
    }
    if (ex) {
        struct stat st;
        if (stat(h, &st) != 0) {
            *err = FS_ERR_DENIED; /* a dangling link (its target is outside
                                     or missing): never created through */
            free(h);
            return NULL;
        }
        if (S_ISDIR(st.st_mode)) {
            *err = flags == O_RDONLY && p->drive == 1 ? FS_ERR_NO_FILE : FS_ERR_IS_DIR;
            free(h);
            return NULL;
        }
        if (!S_ISREG(st.st_mode)) {
            *err = FS_ERR_DENIED;
            free(h);
            return NULL;
        }
    } else {
        flags |= O_EXCL | O_NOFOLLOW; /* a name that appears meanwhile is not followed */
    }
    /* O_NONBLOCK: a FIFO swapped in after the check cannot hang the open */
    int fd = open(h, flags | O_NONBLOCK | O_CLOEXEC, 0666);
    free(h);
    if (fd < 0) {
        *err = fs_from_errno(errno);
        if (*err == FS_ERR_NO_FILE && !ex && flags != O_RDONLY)
            *err = FS_ERR_NO_PATH;
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        *err = FS_ERR_DENIED;
        return NULL;
    }
    int fl = fcntl(fd, F_GETFL);
    if (fl >= 0)
        fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    FILE *f = fdopen(fd, fmode);
    if (!f) {
        close(fd);
        *err = FS_ERR_NOMEM;
        return NULL;
    }
    return f;
}

static int a_full(fs_ctx *fs, int64_t add);

fs_err fs_mkdir(fs_ctx *fs, const fs_path *p)
{
    char *h;
    int ex;
    fs_err e = map(fs, p, &h, &ex);
    if (e)
        return e;
    if (p->rel[1] == 0 || ex)
        e = FS_ERR_EXISTS;
    else if (fs->drive[p->drive].nocase && fs_has_wild(p->rel, strlen(p->rel)))
        e = FS_ERR_BAD_NAME;
    else if (p->drive == 0 && a_full(fs, 2))
        e = FS_ERR_NO_SPACE; /* littlefs's LFS_ERR_NOSPC */
    else if (mkdir(h, 0777) != 0)
        e = fs_from_errno(errno);
    free(h);
    return e;
}

/* RMDIR and KILL share the firmware's remove (f_unlink / lfs_remove):
 * a file or an empty folder goes; a link is removed, not followed. */
static fs_err remove_entry(fs_ctx *fs, const fs_path *p, int want_dir)
{
    if (p->rel[1] == 0)
        return FS_ERR_DENIED;
    char *h;
    int ex;
    fs_err e = map(fs, p, &h, &ex);
    if (e)
        return e;
    struct stat st;
    if (!ex || lstat(h, &st) != 0)
        e = want_dir ? FS_ERR_NO_PATH : FS_ERR_NO_FILE;
    else if (S_ISDIR(st.st_mode)) {
        if (rmdir(h) != 0)
            e = errno == EEXIST ? FS_ERR_NOT_EMPTY : fs_from_errno(errno);
    } else if (unlink(h) != 0)
        e = fs_from_errno(errno);
    free(h);
    return e;
}

fs_err fs_rmdir(fs_ctx *fs, const fs_path *p)
{
    return remove_entry(fs, p, 1);
}

fs_err fs_remove(fs_ctx *fs, const fs_path *p)
{
    return remove_entry(fs, p, 0);
}

fs_err fs_rename(fs_ctx *fs, const fs_path *from, const fs_path *to)
{
    char *hf, *ht;
    int exf, ext;
    fs_err e = map(fs, from, &hf, &exf);
    if (e)
        return e;
    if (!exf || from->rel[1] == 0) {
        free(hf);
        return FS_ERR_NO_FILE;
    }
    e = map(fs, to, &ht, &ext);
    if (e) {
        free(hf);
        return e;
    }
    if (to->rel[1] == 0)
        e = FS_ERR_EXISTS;
    else if (from->drive != to->drive)
        e = FS_ERR_BAD_NAME;
    else if (ext && strcmp(hf, ht) != 0)
        e = FS_ERR_EXISTS;
    else {
        if (ext) {
            /* the same entry found without case (B:): RENAME "a" AS "A"
             * gives it the case the program asked for */
            char *slash = strrchr(ht, '/');
            strcpy(slash + 1, fs_basename(to));
        }
        if (rename(hf, ht) != 0)
            e = fs_from_errno(errno);
    }
    free(hf);
    free(ht);
    return e;
}

fs_err fs_copy(fs_ctx *fs, const fs_path *from, const fs_path *to)
{
    fs_err e;
    FILE *in = fs_open(fs, from, "r", &e);
    if (!in)
        return e;
    char *ht;
    int ext;
    e = map(fs, to, &ht, &ext);
    if (!e && to->rel[1] == 0)
        e = FS_ERR_BAD_NAME;
    if (!e && ext) {
        struct stat st;
        char *hf;
        int exf;
        if (stat(ht, &st) != 0)
            e = FS_ERR_DENIED;
        else if (!S_ISREG(st.st_mode))
            e = S_ISDIR(st.st_mode) ? FS_ERR_IS_DIR : FS_ERR_DENIED;
        else if (map(fs, from, &hf, &exf) == FS_OK) {
            char *a = realpath(hf, NULL), *b = realpath(ht, NULL);
            if (a && b && strcmp(a, b) == 0)
                e = FS_ERR_SAME;
            free(a);
            free(b);
            free(hf);
        }
    }
    if (!e) { /* a full A: refuses the copy before the old target is touched */
        struct stat ss;
        e = fstat(fileno(in), &ss) != 0 ? FS_ERR_IO : fs_room(fs, to, (int64_t)ss.st_size);
        if (e == FS_ERR_IO && ss.st_size > 0)
            e = FS_ERR_NO_SPACE; /* A2A / B2A pass lfs_file_write's LFS_ERR_NOSPC on */
    }
    if (e) {
        fclose(in);
        free(ht);
        return e;
    }
    if (ext) {
        /* the real name of an existing target (a link inside the drive) */
        char *r = realpath(ht, NULL);
        if (!r) {
            fclose(in);
            free(ht);
            return FS_ERR_DENIED;
        }
        free(ht);
        ht = r;
    }
    size_t n = strlen(ht);
    char *tmp = malloc(n + 16);
    if (!tmp) {
        fclose(in);
        free(ht);
        return FS_ERR_NOMEM;
    }
    char *slash = strrchr(ht, '/');
    memcpy(tmp, ht, (size_t)(slash - ht) + 1);
    strcpy(tmp + (slash - ht) + 1, ".rmcopyXXXXXX");
    int fd = mkstemp(tmp);
    if (fd < 0) {
        e = fs_from_errno(errno);
        fclose(in);
        free(ht);
        free(tmp);
        return e;
    }
    char buf[8192];
    size_t r;
    while (!e && (r = fread(buf, 1, sizeof buf, in)) > 0) {
        size_t off = 0;
        while (off < r) {
            ssize_t w = write(fd, buf + off, r - off);
            if (w < 0) {
                if (errno == EINTR)
                    continue;
                e = fs_from_errno(errno);
                break;
            }
            off += (size_t)w;
        }
    }
    if (!e && ferror(in))
        e = FS_ERR_IO;
    fclose(in);
    if (!e && fchmod(fd, 0666 & ~0022) != 0)
        e = FS_ERR_IO;
    if (close(fd) != 0 && !e)
        e = fs_from_errno(errno);
    if (!e && rename(tmp, ht) != 0)
        e = fs_from_errno(errno);
    if (e)
        unlink(tmp);
    free(tmp);
    free(ht);
    return e;
}

fs_err fs_chdir(fs_ctx *fs, const fs_path *p)
{
    fs_info st;
    fs_err e = fs_stat(fs, p, &st);
    if (e == FS_ERR_NO_FILE)
        e = FS_ERR_NO_PATH;
    if (!e && !st.is_dir)
        e = FS_ERR_NO_PATH;
    if (e)
        return e;
    strcpy(fs->cwd[p->drive], p->rel);
    return FS_OK;
}

/* Removes everything inside folder h; links are unlinked, never followed. */
static int empty_tree(const char *h)
{
    DIR *dir = opendir(h);
    if (!dir)
        return -1;
    int r = 0;
    struct dirent *de;
    while ((de = readdir(dir)) != NULL) {
        if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
            continue;
        size_t n = strlen(h) + strlen(de->d_name) + 2;
        char *c = malloc(n);
        if (!c) {
            r = -1;
            break;
        }
        snprintf(c, n, "%s/%s", h, de->d_name);
        struct stat st;
        if (lstat(c, &st) == 0 && S_ISDIR(st.st_mode)) {
            if (empty_tree(c) != 0 || rmdir(c) != 0)
                r = -1;
        } else if (unlink(c) != 0)
            r = -1;
        free(c);
    }
    closedir(dir);
    return r;
}

fs_err fs_format(fs_ctx *fs, int d)
{
    const char *root;
    fs_err e = root_of(fs, d, &root);
    if (e)
        return e;
    if (strcmp(root, "/") == 0)
        return FS_ERR_DENIED; /* never the host's whole tree */
    if (empty_tree(root) != 0)
        return fs_from_errno(errno);
    strcpy(fs->cwd[d], "/");
    return FS_OK;
}

/* littlefs blocks the A: folder's tree would take: a metadata pair (two
 * blocks) for each folder, the root's included, and each file's bytes in
 * whole 4096-byte blocks. Links are not followed; the walk stops at
 * FS_A_WALK_MAX entries so a huge folder cannot stall a statement. */
#define FS_A_WALK_MAX 100000
static int64_t a_blocks(const char *h, int depth, long *budget)
{
    int64_t blocks = 2;
    DIR *dir = depth < 64 ? opendir(h) : NULL;
    if (!dir)
        return blocks;
    struct dirent *de;
    while ((de = readdir(dir)) != NULL && --*budget > 0) {
        if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
            continue;
        size_t n = strlen(h) + strlen(de->d_name) + 2;
        char *c = malloc(n);
        if (!c)
            break;
        snprintf(c, n, "%s/%s", h, de->d_name);
        struct stat st;
        if (lstat(c, &st) == 0) {
            if (S_ISDIR(st.st_mode))
                blocks += a_blocks(c, depth + 1, budget);
            else if (S_ISREG(st.st_mode))
                blocks += ((int64_t)st.st_size + FS_A_BLOCK - 1) / FS_A_BLOCK;
        }
        free(c);
    }
    closedir(dir);
    return blocks;
}

fs_err fs_space(fs_ctx *fs, int d, int64_t *total, int64_t *free_bytes)
{
    const char *root;
    fs_err e = root_of(fs, d, &root);
    if (e)
        return e;
    struct statvfs sv;
    if (statvfs(root, &sv) != 0)
        return fs_from_errno(errno);
    *total = (int64_t)sv.f_blocks * (int64_t)sv.f_frsize;
    *free_bytes = (int64_t)sv.f_bavail * (int64_t)sv.f_frsize;
    if (d == 0) { /* the RP2350's flash file system, not the host's disk */
        long budget = FS_A_WALK_MAX;
        int64_t used = a_blocks(root, 0, &budget) * FS_A_BLOCK;
        int64_t left = used < FS_A_SIZE ? FS_A_SIZE - used : 0;
        *total = FS_A_SIZE;
        if (left < *free_bytes)
            *free_bytes = left;
    }
    return FS_OK;
}

/* 1 when add more littlefs blocks do not fit in A: beside what its
 * folder's tree takes now. */
static int a_full(fs_ctx *fs, int64_t add)
{
    const char *root;
    if (root_of(fs, 0, &root))
        return 0; /* the use that follows reports the missing folder */
    long budget = FS_A_WALK_MAX;
    return a_blocks(root, 0, &budget) + add > FS_A_SIZE / FS_A_BLOCK;
}

fs_err fs_room(fs_ctx *fs, const fs_path *p, int64_t new_size)
{
    if (p->drive != 0)
        return FS_OK; /* B: is the host's disk: its own limits apply */
    const char *root;
    fs_err e = root_of(fs, 0, &root);
    if (e)
        return e;
    fs_info st;
    int64_t old = fs_stat(fs, p, &st) == FS_OK && !st.is_dir ? st.size : 0;
    int64_t add = (new_size + FS_A_BLOCK - 1) / FS_A_BLOCK - (old + FS_A_BLOCK - 1) / FS_A_BLOCK;
    if (add <= 0)
        return FS_OK;
    return a_full(fs, add) ? FS_ERR_IO : FS_OK;
}

static int cmp_exact(const void *a, const void *b)
{
    const fs_entry *x = a, *y = b;
    return strcmp(x->name, y->name);
}

static int cmp_nocase(const void *a, const void *b)
{
    const fs_entry *x = a, *y = b;
    int c = strcasecmp(x->name, y->name);
    return c ? c : strcmp(x->name, y->name);
}

fs_err fs_list_dir(fs_ctx *fs, const fs_path *dir, const char *pat, int what,
                   fs_list *out)
{
    out->e = NULL;
    out->n = 0;
    char *h;
    int ex;
    fs_err e = map(fs, dir, &h, &ex);
    if (e)
        return e;
    struct stat st;
    if (!ex || stat(h, &st) != 0 || !S_ISDIR(st.st_mode)) {
        free(h);
        return FS_ERR_NO_PATH;
    }
    DIR *dd = opendir(h);
    if (!dd) {
        e = fs_from_errno(errno);
        free(h);
        return e;
    }
    size_t cap = 0;
    struct dirent *de;
    const char *root = fs->drive[dir->drive].real;
    while (!e && (de = readdir(dd)) != NULL) {
        if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
            continue;
        if (!fs_match(pat, de->d_name))
            continue;
        size_t n = strlen(h) + strlen(de->d_name) + 2;
        char *c = malloc(n);
        if (!c) {
            e = FS_ERR_NOMEM;
            break;
        }
        snprintf(c, n, "%s/%s", strcmp(h, "/") ? h : "", de->d_name);
        /* entries that lead outside, and devices, are not shown */
        int show = stat(c, &st) == 0 && (S_ISREG(st.st_mode) || S_ISDIR(st.st_mode)) &&
                   inside(root, c);
        free(c);
        if (!show || strlen(de->d_name) > FS_NAME_MAX)
            continue;
        int isdir = S_ISDIR(st.st_mode);
        if (!(what & (isdir ? FS_LIST_DIRS : FS_LIST_FILES)))
            continue;
        if (out->n == cap) {
            size_t nc = cap ? cap * 2 : 16;
            fs_entry *ne = realloc(out->e, nc * sizeof *ne);
            if (!ne) {
                e = FS_ERR_NOMEM;
                break;
            }
            out->e = ne;
            cap = nc;
        }
        fs_entry *en = &out->e[out->n];
        en->name = strdup(de->d_name);
        if (!en->name) {
            e = FS_ERR_NOMEM;
            break;
        }
        en->info.is_dir = isdir;
        en->info.size = isdir ? 0 : (int64_t)st.st_size;
        en->info.mtime = (int64_t)st.st_mtime;
        out->n++;
    }
    closedir(dd);
    free(h);
    if (e) {
        fs_list_free(out);
        return e;
    }
    if (out->n > 1)
        qsort(out->e, out->n, sizeof *out->e,
              fs->drive[dir->drive].nocase ? cmp_nocase : cmp_exact);
    return FS_OK;
}

void fs_list_free(fs_list *l)
{
    for (size_t i = 0; i < l->n; i++)
        free(l->e[i].name);
    free(l->e);
    l->e = NULL;
    l->n = 0;
}

char *fs_read_stream(FILE *f, size_t *len)
{
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap)
            break;
        char *nb = realloc(buf, cap * 2);
        if (!nb) {
            free(buf);
            return NULL;
        }
        buf = nb;
        cap *= 2;
    }
    if (buf && ferror(f)) {
        free(buf);
        return NULL;
    }
    *len = n;
    return buf;
}
