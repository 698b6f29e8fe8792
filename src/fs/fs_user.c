/* fs_user.c - see fs_user.h */
#define _POSIX_C_SOURCE 200809L
#include "fs_user.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int fs_user_dir(fs_user_kind kind, const char *sub, char *out, size_t cap)
{
    const char *x = getenv(kind == FS_USER_STATE ? "XDG_STATE_HOME" : "XDG_DATA_HOME");
    const char *h = getenv("HOME");
    int n;
    if (x && x[0] == '/')
        n = snprintf(out, cap, "%s/raymite%s", x, sub);
    else if (h && h[0] == '/')
        n = snprintf(out, cap, "%s/%s/raymite%s", h,
                     kind == FS_USER_STATE ? ".local/state" : ".local/share", sub);
    else
        return -1;
    return n > 0 && (size_t)n < cap ? 0 : -1;
}

int fs_make_dirs(const char *path, mode_t mode)
{
    char *p = strdup(path);
    if (!p)
        return -1;
    int r = 0;
    for (char *s = p + 1; *s && r == 0; s++) {
        if (*s != '/')
            continue;
        *s = 0;
        r = mkdir(p, mode) != 0 && errno != EEXIST ? -1 : 0;
        *s = '/';
    }
    if (r == 0)
        r = mkdir(p, mode) != 0 && errno != EEXIST ? -1 : 0;
    free(p);
    return r;
}
