/* flash.c - the flash slot store (bind_flash.h): one file a slot in use in
 * the per-user folder $XDG_STATE_HOME/raymite/flash, never inside a drive
 * (a program cannot name it: no drive path leads there). Written whole
 * through a temporary and a rename, so a failed write leaves the slot as
 * it was. */
#define _POSIX_C_SOURCE 200809L
#include "flash_int.h"
#include "fs_user.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define DIR_MAX 4096

/* The folder into dir; -1 when there is no home to keep it in. */
static int flash_dir(char *dir, size_t cap)
{
    return fs_user_dir(FS_USER_STATE, "/flash", dir, cap);
}

static int slot_path(int n, int kind, char *out, size_t cap)
{
    char dir[DIR_MAX];
    if (flash_dir(dir, sizeof dir))
        return -1;
    const char *ext = kind == SLOT_PROGRAM ? "bas" : kind == SLOT_LIBRARY ? "lib" : "bin";
    int k = snprintf(out, cap, "%s/slot%d.%s", dir, n, ext);
    return k > 0 && (size_t)k < cap ? 0 : -1;
}

/* 1 if path is a regular file (links not followed: the folder is the
 * user's, but a link there is not the store's). */
static int is_file(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0 && S_ISREG(st.st_mode);
}

bind_flash *flash_of(bind_ctx *b)
{
    if (!b->flash) {
        b->flash = calloc(1, sizeof *b->flash);
        if (!b->flash)
            bas_error(b->vm, "Not enough memory");
    }
    return b->flash;
}

int flash_kind(int n)
{
    char p[DIR_MAX + 32];
    if (slot_path(n, SLOT_PROGRAM, p, sizeof p) == 0 && is_file(p))
        return SLOT_PROGRAM;
    if (slot_path(n, SLOT_BINARY, p, sizeof p) == 0 && is_file(p))
        return SLOT_BINARY;
    if (slot_path(n, SLOT_LIBRARY, p, sizeof p) == 0 && is_file(p))
        return SLOT_LIBRARY;
    return SLOT_EMPTY;
}

int bind_flash_has_program(int n)
{
    return n >= 1 && n <= BIND_FLASH_SLOTS && flash_kind(n) == SLOT_PROGRAM;
}

char *flash_read(int n, int *kind, size_t *len)
{
    *kind = flash_kind(n);
    *len = 0;
    if (*kind == SLOT_EMPTY)
        return NULL;
    char p[DIR_MAX + 32];
    if (slot_path(n, *kind, p, sizeof p))
        return NULL;
    int fd = open(p, O_RDONLY | O_NOFOLLOW | O_NONBLOCK);
    FILE *f = fd >= 0 ? fdopen(fd, "rb") : NULL;
    if (!f) {
        if (fd >= 0)
            close(fd);
        return NULL;
    }
    char *buf = fs_read_stream(f, len);
    fclose(f);
    if (!buf)
        return NULL;
    char *t = realloc(buf, *len + 1);
    if (!t) {
        free(buf);
        return NULL;
    }
    t[*len] = 0;
    return t;
}

static void forget(bind_ctx *b, int n)
{
    if (b->flash) {
        free(b->flash->img[n]);
        b->flash->img[n] = NULL;
    }
}

const char *flash_write(bind_ctx *b, int n, int kind, const void *data, size_t len)
{
    char dir[DIR_MAX], path[DIR_MAX + 32], tmp[DIR_MAX + 64];
    if (flash_dir(dir, sizeof dir))
        return "Flash slots need a home folder ($XDG_STATE_HOME or $HOME)";
    if (fs_make_dirs(dir, 0700) || slot_path(n, kind, path, sizeof path))
        return "Flash slots cannot be kept: their folder cannot be made";
    snprintf(tmp, sizeof tmp, "%s/slot%d.%ld.tmp", dir, n, (long)getpid());
    unlink(tmp);
    int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0600);
    if (fd < 0)
        return "Flash write error";
    size_t done = 0;
    while (done < len) {
        ssize_t w = write(fd, (const char *)data + done, len - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            break;
        done += (size_t)w;
    }
    int bad = done != len;
    if (close(fd) != 0)
        bad = 1;
    if (bad || rename(tmp, path) != 0) {
        unlink(tmp);
        return "Flash write error";
    }
    for (int k = SLOT_PROGRAM; k <= SLOT_LIBRARY; k++) { /* one file a slot */
        char other[DIR_MAX + 32];
        if (k != kind && slot_path(n, k, other, sizeof other) == 0)
            unlink(other);
    }
    forget(b, n);
    return NULL;
}

const char *flash_erase(bind_ctx *b, int n)
{
    char p[DIR_MAX + 32];
    forget(b, n);
    for (int k = SLOT_PROGRAM; k <= SLOT_LIBRARY; k++)
        if (slot_path(n, k, p, sizeof p) == 0 && unlink(p) != 0 && errno != ENOENT)
            return "Flash erase problem";
    return NULL;
}

const uint8_t *bind_flash_slot(bind_ctx *b, int n)
{
    if (n < 1 || n > BIND_FLASH_SLOTS)
        return NULL;
    if (!b->flash) {
        b->flash = calloc(1, sizeof *b->flash);
        if (!b->flash)
            return NULL;
    }
    bind_flash *fl = b->flash;
    if (!fl->img[n]) {
        uint8_t *img = malloc(BIND_FLASH_SLOT_BYTES);
        if (!img)
            return NULL;
        memset(img, 0xFF, BIND_FLASH_SLOT_BYTES);
        int kind;
        size_t len;
        char *d = flash_read(n, &kind, &len);
        if (d)
            memcpy(img, d, len < BIND_FLASH_SLOT_BYTES ? len : BIND_FLASH_SLOT_BYTES);
        free(d);
        fl->img[n] = img;
    }
    return fl->img[n];
}

void bind_set_progmem(bind_ctx *b, const bind_progmem *pm)
{
    if (!b->flash) {
        b->flash = calloc(1, sizeof *b->flash);
        if (!b->flash)
            return; /* FLASH then says "Not enough memory" when used */
    }
    b->flash->has_pm = pm != NULL;
    if (pm)
        b->flash->pm = *pm;
}

void bind_flash_free(bind_ctx *b)
{
    if (!b->flash)
        return;
    for (int i = 1; i <= BIND_FLASH_SLOTS; i++)
        free(b->flash->img[i]);
    free(b->flash);
    b->flash = NULL;
}
