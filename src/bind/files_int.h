/* files_int.h - what the file commands of src/bind share: the table of
 * open files #1-#10 and the DIR$ listing in progress. */
#ifndef RAYMITE_FILES_INT_H
#define RAYMITE_FILES_INT_H

#include "bind_files.h"

#define BIND_MAX_FILES 10 /* MAXOPENFILES */

typedef struct bind_file {
    FILE *f;   /* NULL: not open */
    char mode; /* 'I' INPUT, 'O' OUTPUT, 'A' APPEND, 'R' RANDOM */
    char last; /* 'r' / 'w': the last transfer (stdio turns need a seek) */
    int drive; /* 0 A:, 1 B: (the error texts) */
    fs_path path;  /* the name it was opened as (A:'s room check) */
    int64_t room;  /* A:: writes ending at or before this byte are known
                      to fit (whole littlefs blocks, checked with fs_room) */
} bind_file;

typedef struct bind_files {
    bind_file ch[BIND_MAX_FILES + 1]; /* [0] unused: 0 is the console */
    fs_list dir;                      /* DIR$'s entries */
    size_t dir_next;                  /* the next one DIR$() returns */
    char sbuf[256];                   /* a string result until the core copies it */
} bind_files;

/* The table (allocated on first use; "Not enough memory" raised). */
bind_files *bind_files_of(bind_ctx *b);
/* OPEN, CLOSE, FLUSH, SEEK, LOC(), LOF() and the core's channel hook. */
int bind_channels_register(bind_ctx *b, bas_vm *vm);
/* Writes what the files open on A: hold in their buffers, so the A:
 * folder's tree shows what littlefs would count (FREE SPACE, room checks);
 * a failed write raises the drive's error. */
void bind_files_flush_a(bind_ctx *b);
/* bind_free's part. */
void bind_files_free(bind_ctx *b);

#endif
