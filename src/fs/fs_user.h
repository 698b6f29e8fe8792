/* fs_user.h - raymite's own per-user folders (outside every drive): the
 * XDG base directories with their usual fallbacks under $HOME. */
#ifndef RAYMITE_FS_USER_H
#define RAYMITE_FS_USER_H

#include <stddef.h>
#include <sys/types.h>

typedef enum fs_user_kind {
    FS_USER_STATE, /* $XDG_STATE_HOME, else ~/.local/state */
    FS_USER_DATA,  /* $XDG_DATA_HOME, else ~/.local/share */
} fs_user_kind;

/* "<base>/raymite<sub>" into out (sub "" or "/name"); -1 when neither the
 * variable nor HOME is an absolute path, or out is too small. */
int fs_user_dir(fs_user_kind kind, const char *sub, char *out, size_t cap);

/* mkdir -p path with mode for every folder it makes; 0 when it exists. */
int fs_make_dirs(const char *path, mode_t mode);

#endif
