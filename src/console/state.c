/* state.c - the program in memory kept across restarts, as the firmware
 * keeps it in flash: $XDG_STATE_HOME/raymite/program.bas (default
 * ~/.local/state/raymite), written whole through a temporary and a rename
 * whenever the program changes, read when the prompt starts. Not a file on
 * a drive: LOAD and SAVE never see it. */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"
#include "fs_user.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The folder into dir (cap bytes); -1 when there is no home to keep it in. */

static int state_dir(char *dir, size_t cap)
{
    return fs_user_dir(FS_USER_STATE, "", dir, cap);
}

static int make_dirs(const char *dir)
{
    return fs_make_dirs(dir, 0700);
}

int con_state_dir(char *dir, size_t cap, int make)
{
    if (state_dir(dir, cap))
        return -1;
    return make ? make_dirs(dir) : 0;
}


void con_state_save(console *c)
{
    char dir[4096], path[4200], tmp[4200];
    if (state_dir(dir, sizeof dir) || make_dirs(dir))
        return;
    snprintf(path, sizeof path, "%s/program.bas", dir);
    snprintf(tmp, sizeof tmp, "%s/program.bas.%ld.tmp", dir, (long)getpid());
    const char *msg = con_write_file(tmp, c->prog ? c->prog : "", c->prog_len);
    if (msg || rename(tmp, path) != 0) {
        unlink(tmp);
        con_print(c, "raymite: the program could not be kept for the next start\n");
    }
}

void con_state_load(console *c)
{
    char dir[4096], path[4200];
    if (state_dir(dir, sizeof dir))
        return;
    snprintf(path, sizeof path, "%s/program.bas", dir);
    FILE *f = fopen(path, "rb");
    if (!f)
        return;
    char *buf = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (n == cap) {
            char *nb = cap < ((size_t)64 << 20) ? realloc(buf, cap ? cap * 2 : 65536) : NULL;
            if (!nb)
                break;
            buf = nb;
            cap = cap ? cap * 2 : 65536;
        }
        size_t r = fread(buf + n, 1, cap - n, f);
        n += r;
        if (r == 0)
            break;
    }
    fclose(f);
    if (buf)
        con_set_program(c, buf, n);
    free(buf);
}
