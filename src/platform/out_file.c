/* Capture files written to a temporary and renamed into place; see
 * out_file.h. */
#define _XOPEN_SOURCE 700 /* realpath is XSI; this also gives POSIX 2008 */
#include "out_file.h"

#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int refuse(plat_out *o, char *err, size_t err_len, const char *path,
                  const char *why)
{
    if (err && err_len)
        snprintf(err, err_len, "cannot write %s: %s", path, why);
    free(o->final);
    free(o->tmp);
    o->final = o->tmp = NULL;
    o->f = NULL;
    return -1;
}

static char *copy_of(const char *s)
{
    size_t n = strlen(s) + 1;
    char *c = malloc(n);
    if (c)
        memcpy(c, s, n);
    return c;
}

/* What a link that names no file yet points at, relative targets taken
 * from the link's folder (as the shell's > would create it), or NULL. */
static char *link_target(const char *path)
{
    char buf[PATH_MAX];
    ssize_t n = readlink(path, buf, sizeof buf - 1);
    if (n <= 0)
        return NULL;
    buf[n] = 0;
    const char *slash = strrchr(path, '/');
    if (buf[0] == '/' || !slash)
        return copy_of(buf);
    size_t dir = (size_t)(slash - path) + 1;
    char *t = malloc(dir + (size_t)n + 1);
    if (t) {
        memcpy(t, path, dir);
        memcpy(t + dir, buf, (size_t)n + 1);
    }
    return t;
}

int plat_out_open(plat_out *o, const char *path, char *err, size_t err_len)
{
    o->f = NULL;
    o->final = o->tmp = NULL;
    if (!path || !*path) {
        if (err && err_len)
            snprintf(err, err_len, "cannot write an empty file name");
        return -1;
    }
    struct stat st;
    if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode)) {
        o->final = realpath(path, NULL);
        if (!o->final)
            o->final = link_target(path); /* names no file yet */
    }
    if (!o->final)
        o->final = copy_of(path);
    if (!o->final)
        return refuse(o, err, err_len, path, "out of memory");
    int exists = stat(o->final, &st) == 0;
    if (exists && S_ISDIR(st.st_mode))
        return refuse(o, err, err_len, path, "it is a directory");
    if (exists && !S_ISREG(st.st_mode)) {
        o->f = fopen(o->final, "wb");
        if (!o->f)
            return refuse(o, err, err_len, path, strerror(errno));
        return 0;
    }
    size_t tmp_len = strlen(o->final) + 16;
    o->tmp = malloc(tmp_len);
    if (!o->tmp)
        return refuse(o, err, err_len, path, "out of memory");
    snprintf(o->tmp, tmp_len, "%s.tmpXXXXXX", o->final);
    int fd = mkstemp(o->tmp);
    if (fd < 0)
        return refuse(o, err, err_len, path, strerror(errno));
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask); /* mkstemp makes 0600; give the usual mode */
    o->f = fdopen(fd, "wb");
    if (!o->f) {
        int e = errno;
        close(fd);
        unlink(o->tmp);
        return refuse(o, err, err_len, path, strerror(e));
    }
    return 0;
}

int plat_out_commit(plat_out *o, int ok)
{
    int e = 0;
    if (o->f) {
        errno = 0;
        if ((fflush(o->f) != 0 || ferror(o->f)) && !e)
            e = errno ? errno : EIO;
        errno = 0;
        if (fclose(o->f) != 0 && !e)
            e = errno ? errno : EIO;
        o->f = NULL;
    }
    if (ok && !e && o->tmp && rename(o->tmp, o->final) != 0)
        e = errno ? errno : EIO;
    if ((!ok || e) && o->tmp)
        unlink(o->tmp);
    free(o->final);
    free(o->tmp);
    o->final = o->tmp = NULL;
    if (!ok)
        return -1;
    return e;
}

int plat_out_probe(const char *path, char *err, size_t err_len)
{
    struct stat st;
    if (path && *path && stat(path, &st) == 0 && !S_ISREG(st.st_mode) &&
        !S_ISDIR(st.st_mode))
        return 0;
    plat_out o;
    if (plat_out_open(&o, path, err, err_len) != 0)
        return -1;
    plat_out_commit(&o, 0);
    return 0;
}
