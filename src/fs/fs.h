/* fs.h - the PicoMite's drives on the desktop: A: and B: mapped to host
 * folders, the current drive and directory, the firmware's path rules and
 * the sandbox that keeps every name inside its drive's folder. The one
 * place that turns a BASIC file name into a host path; no BASIC in here:
 * every call returns an fs_err, and fs_message gives the firmware's text.
 * Rules and the error table: docs/drives.md. */
#ifndef RAYMITE_FS_H
#define RAYMITE_FS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define FS_DRIVES 2     /* 0 = A: (flash, case-sensitive), 1 = B: (SD card) */
#define FS_NAME_MAX 127 /* FF_MAX_LFN of the RP2350 firmware: a file name
                           string, a directory path and a whole path */

typedef enum fs_err {
    FS_OK = 0,
    FS_ERR_NO_FILE,    /* "Could not find the file" */
    FS_ERR_NO_PATH,    /* "Could not find the path" */
    FS_ERR_EXISTS,     /* the target of MKDIR / RENAME exists */
    FS_ERR_NOT_DIR,    /* a directory was wanted */
    FS_ERR_IS_DIR,     /* a file was wanted */
    FS_ERR_NOT_EMPTY,  /* RMDIR of a directory with entries */
    FS_ERR_DENIED,     /* the sandbox refused (link out, device, FIFO) or
                          the host said EACCES/EPERM/EROFS */
    FS_ERR_NO_SPACE,   /* ENOSPC, EDQUOT */
    FS_ERR_TOO_BIG,    /* EFBIG (ulimit -f) */
    FS_ERR_IO,         /* any other host failure */
    FS_ERR_NAME_CHAR,  /* : " < > | or a NUL byte in a name */
    FS_ERR_NAME_LONG,  /* "Filename > 127 characters" */
    FS_ERR_PATH_LONG,  /* "Pathname > 127 characters" */
    FS_ERR_BAD_DISK,   /* a drive letter other than A: or B: */
    FS_ERR_NO_DRIVE,   /* the drive has no folder, or it is missing */
    FS_ERR_BAD_NAME,   /* B: wildcards or an empty name where a file is made */
    FS_ERR_SAME,       /* "Source and destination are the same" */
    FS_ERR_NOMEM
} fs_err;

/* The firmware's text for e on drive d (A: speaks littlefs, B: FatFS, so
 * some texts differ). Static storage except FS_ERR_NO_DRIVE's, which is
 * built in the ctx and valid until the next call. */
struct fs_ctx;
const char *fs_message(struct fs_ctx *fs, fs_err e, int drive);

typedef struct fs_drive {
    char *root;  /* host folder as configured (owned), NULL = none */
    char *real;  /* its realpath once it exists (owned), the sandbox root */
    int create;  /* make the folder (and parents) on first use */
    int nocase;  /* lookups ignore letter case (B:, FAT) */
} fs_drive;

typedef struct fs_ctx {
    fs_drive drive[FS_DRIVES];
    int cur;                             /* current drive */
    char cwd[FS_DRIVES][FS_NAME_MAX + 2]; /* "/" or "/DIR/SUB" per drive */
    char msg[96];                        /* FS_ERR_NO_DRIVE's text */
} fs_ctx;

/* A name resolved inside a drive: rel is "/" or "/a/b" (no "." or "..",
 * no doubled or trailing slash), at most FS_NAME_MAX + 1 characters, its
 * folder part at most FS_NAME_MAX - 2 (with "A:" the firmware's limit). */
typedef struct fs_path {
    int drive;
    char rel[FS_NAME_MAX + 2];
} fs_path;

/* B: current, both cwds "/", no folders. */
void fs_init(fs_ctx *fs);
void fs_free(fs_ctx *fs);
/* Sets drive d's folder (copied). create: made on first use. Returns 0 or
 * -1 when out of memory. */
int fs_set_root(fs_ctx *fs, int d, const char *dir, int create);

/* ---- names (no host access) -------------------------------------------- */

/* Normalises a BASIC file name of len bytes into *out, as the firmware's
 * getFstring + fullpath do: '\' is '/', "A:x" is "A:/x", a drive prefix
 * selects the drive, a relative name starts at that drive's cwd, "." and
 * ".." are resolved, and ".." at the root stays at the root. Errors:
 * NAME_CHAR, NAME_LONG (the string beyond 127), PATH_LONG, BAD_DISK. */
fs_err fs_parse(const fs_ctx *fs, const char *name, size_t len, fs_path *out);

/* As fs_parse, but the part after the last '/' is a pattern (FILES, KILL,
 * DIR$, COPY): *dir gets the folder, pat (FS_NAME_MAX + 1 bytes) the
 * pattern, "*" when empty. */
fs_err fs_parse_pattern(const fs_ctx *fs, const char *name, size_t len,
                        fs_path *dir, char *pat);

/* FatFS wildcard matching: '?' one character, '*' any run; letters
 * compared without case. 1 on a match. */
int fs_match(const char *pat, const char *name);

/* 1 if the name has '*' or '?'. */
int fs_has_wild(const char *s, size_t len);

/* "A:/" or "B:/DIR/SUB" for CWD$ into buf (FS_NAME_MAX + 4 bytes). */
void fs_cwd_text(const fs_ctx *fs, char *buf);

/* The last component of p ("" for the root). */
const char *fs_basename(const fs_path *p);

/* ---- host access (every one goes through the sandbox) ------------------ */

typedef struct fs_info {
    int is_dir;
    int64_t size;  /* bytes; 0 for a directory */
    int64_t mtime; /* seconds since 1970 (host time) */
} fs_info;

/* Stat p. NO_FILE / NO_PATH when it is not there. */
fs_err fs_stat(fs_ctx *fs, const fs_path *p, fs_info *out);

/* Opens a regular file. mode: "r" read, "w" create/truncate, "a" append
 * (created), "r+" read/write created if missing, positioned at the end
 * (the firmware's RANDOM). Devices, FIFOs and directories are refused. */
FILE *fs_open(fs_ctx *fs, const fs_path *p, const char *mode, fs_err *err);

/* The rest of the open stream f (not closed), malloc'd, *len bytes, no
 * terminator. NULL when out of memory or when a read fails (ferror(f) then
 * says which). The one whole-file reader of program files and loaders. */
char *fs_read_stream(FILE *f, size_t *len);

/* The sandboxed host path of p (malloc'd, caller frees), for libraries that
 * open by name (libpng, the sprite loader). must_exist: 1 the entry must
 * exist, 0 only its folder. */
char *fs_host_path(fs_ctx *fs, const fs_path *p, int must_exist, fs_err *err);

fs_err fs_mkdir(fs_ctx *fs, const fs_path *p);
fs_err fs_rmdir(fs_ctx *fs, const fs_path *p);
fs_err fs_remove(fs_ctx *fs, const fs_path *p); /* files only */
fs_err fs_rename(fs_ctx *fs, const fs_path *from, const fs_path *to);
/* Copies a file; to is written to a temporary beside it and renamed, so a
 * failed copy leaves an old to intact. */
fs_err fs_copy(fs_ctx *fs, const fs_path *from, const fs_path *to);
/* CHDIR: p must be a directory; it becomes its drive's cwd. */
fs_err fs_chdir(fs_ctx *fs, const fs_path *p);
/* Empties drive d's folder (DRIVE "A:/FORMAT"): everything inside it, links
 * removed not followed; the folder itself stays. */
fs_err fs_format(fs_ctx *fs, int d);

/* A: as the RP2350 VGA edition's flash file system on a 4 MB Pico 2: the
 * flash less the firmware, saved variables, the three program slots and
 * the program (TOP_OF_SYSTEM_FLASH = 1008K + 4K + 16K + 4 x 168K), in
 * littlefs blocks of 4096 bytes. */
#define FS_A_SIZE ((int64_t)4194304 - 1740800)
#define FS_A_BLOCK 4096

/* Capacity and free bytes of drive d. B: is the file system holding its
 * folder. A: is FS_A_SIZE with the blocks its folder's tree would take on
 * littlefs counted off (two a folder, a file's bytes in whole blocks; an
 * estimate: littlefs keeps small files inside the folder's blocks), and no
 * more free than the host has. */
fs_err fs_space(fs_ctx *fs, int d, int64_t *total, int64_t *free_bytes);

/* Room for a write on A: (littlefs full): FS_ERR_IO, the firmware's
 * "Error during device operation" (FilePutData makes a short littlefs
 * write LFS_ERR_IO), when the file p, grown to new_size bytes, needs more
 * blocks than fs_space's count leaves; FS_OK otherwise and always on B:
 * (the host's disk, whose own limits apply). Checked before anything is
 * written, so a refused write changes nothing. MKDIR and fs_copy onto a
 * full A: give FS_ERR_NO_SPACE instead (LFS_ERR_NOSPC, as the firmware's
 * lfs_mkdir and A2A / B2A pass it on). */
fs_err fs_room(fs_ctx *fs, const fs_path *p, int64_t new_size);

/* A directory listing: entries matching pat, "." and ".." left out, in
 * name order (byte order on A:, case-insensitive on B:). */
typedef struct fs_entry {
    char *name;
    fs_info info;
} fs_entry;
typedef struct fs_list {
    fs_entry *e;
    size_t n;
} fs_list;
#define FS_LIST_FILES 1
#define FS_LIST_DIRS 2
fs_err fs_list_dir(fs_ctx *fs, const fs_path *dir, const char *pat, int what,
                   fs_list *out);
void fs_list_free(fs_list *l);

/* Maps an errno value to an fs_err. */
fs_err fs_from_errno(int e);

#endif
