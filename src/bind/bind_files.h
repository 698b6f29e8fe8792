/* bind_files.h - how every command that touches a file names it: a BASIC
 * file name resolved on the drives A: and B: (src/fs, the sandbox), with
 * the firmware's error raised when that fails. Sound, images, sprites and
 * the prompt open their files through these, so one place resolves every
 * name (docs/drives.md). Every function that fails raises the BASIC error
 * and does not return; b->vm must be set (bind_register). */
#ifndef RAYMITE_BIND_FILES_H
#define RAYMITE_BIND_FILES_H

#include <stddef.h>
#include <stdio.h>

#include "bind.h"

/* Raises the firmware's text for e on drive d. */
_Noreturn void bind_fs_fail(bind_ctx *b, fs_err e, int drive);

/* name (len bytes, a BASIC string) as a drive path. ext (".bmp", or NULL):
 * appended when the last component has no '.', as the firmware's
 * AppendDefaultExtension does. */
/* The program now in memory came from file `name` (".bas" added as LOAD
 * and RUN do): MM.INFO$(PATH) is its folder from then on. */
void bind_note_program_file(bind_ctx *b, const char *name, size_t len);

void bind_file_parse(bind_ctx *b, const char *name, size_t len, const char *ext,
                     fs_path *out);

/* Opens name for reading ("r"), writing ("w", truncated), appending ("a")
 * or both ("r+", created when missing). Never returns NULL. The caller
 * owns the FILE and must fclose it before raising any error of its own. */
FILE *bind_file_open(bind_ctx *b, const char *name, size_t len, const char *mode,
                     const char *ext);

/* Opens name for writing a whole file of size bytes ("w", truncated), as
 * bind_file_open, after checking that size bytes fit on its drive (a
 * full A: raises the firmware's "Error during device operation" before
 * the old file is touched: fs_room). *drive (may be NULL) gets the drive,
 * for the caller's own write error. */
FILE *bind_file_create(bind_ctx *b, const char *name, size_t len, const char *ext,
                       int64_t size, int *drive);

/* The whole of file name (ext appended as bind_file_open does), malloc'd,
 * *out_len bytes, no terminator. Raises the file's error, "Not enough
 * memory", or the disk I/O error on a failed read. */
char *bind_file_read_all(bind_ctx *b, const char *name, size_t len, const char *ext,
                         size_t *out_len);

/* The sandboxed host path for loaders that open by name (malloc'd; free it
 * before raising anything). must_exist: 1 to raise "Could not find the
 * file" when it is not there; 0 when it is to be made (its folder must
 * exist). */
char *bind_file_path(bind_ctx *b, const char *name, size_t len, int must_exist,
                     const char *ext);

/* MM.INFO$(CURRENT) / MM.INFO$(PATH): the program in memory came from
 * file name (len bytes, ext appended as bind_file_open does; already
 * resolved when this is called after reading it); NULL: from no file
 * (NEW, AUTOSAVE, EDIT, a flash slot), NONE. Never raises. */
void bind_set_current(bind_ctx *b, const char *name, size_t len, const char *ext);

/* ---- the file table (files.c) ------------------------------------------ */

/* Registers DRIVE, CWD$, CHDIR, MKDIR, RMDIR, DIR$, FILES, KILL, RENAME,
 * COPY and the file channels; 0 or -1 (out of memory). */
int bind_files_register(bind_ctx *b, bas_vm *vm);

/* Flushes and closes every open file (program end, error or Ctrl-C). */
void bind_files_close_all(bind_ctx *b);

/* Sets the drive folders for a run of prog_path: B: is dir_b (NULL: the
 * program's folder), A: is dir_a (NULL: $XDG_DATA_HOME/raymite/A, or
 * ~/.local/share/raymite/A, made on first use). B: becomes current.
 * Returns 0, or -1 when out of memory. */
int bind_files_set_drives(bind_ctx *b, const char *prog_path, const char *dir_a,
                          const char *dir_b);

/* The program text to load (malloc'd, *out_len bytes, NUL-terminated):
 * src itself when it uses no loader directive, else what the firmware's
 * CMM2 loader makes of it (include.c: #INCLUDE, #DEFINE, #COMMENT,
 * #MMDEBUG; comment-only lines dropped as the device drops them, so error
 * line numbers count the merged program as the device counts them).
 * Included names are relative to the current folder of the current drive
 * (the program's folder at a run's start). NULL with the firmware's
 * message in err when it fails. */
char *bind_files_load_text(bind_ctx *b, const char *src, size_t len, size_t *out_len,
                           char *err, size_t errlen);

/* As bind_files_load_text, but the loader always runs, directives or not
 * (CMM2 LOAD / CMM2 RUN: comment-only lines dropped, comments cut), and
 * message = 1 prints "Importing NAME" for each #INCLUDE as CMM2 LOAD does
 * (NAME: the drive, the program's folder, "/", the name as written; the
 * root's folder is "/", so the device says "A://x.inc" there). */
char *bind_files_cmm2_text(bind_ctx *b, const char *src, size_t len, int message,
                           size_t *out_len, char *err, size_t errlen);

/* ---- CMM2 LOAD / CMM2 RUN (cmd_cmm2.c) --------------------------------- */

/* File name (".bas" added) read and prepared by the CMM2 loader
 * (malloc'd, *len bytes); its folder becomes its drive's current folder
 * (the firmware's FileLoadCMM2Program). message as above. Raises the
 * file's or the loader's error. */
char *bind_cmm2_read(bind_ctx *b, const char *name, size_t nlen, int message, size_t *len);

/* Registers CMM2 LOAD / CMM2 RUN for programs; 0 or -1. */
int bind_cmm2_register(bind_ctx *b, bas_vm *vm);

#endif
