/* How a capture file (PNG screenshot, GIF recording) reaches its path: the
 * only code that picks a capture's temporary name and renames it into
 * place, so a failed or interrupted write never leaves a partial file
 * under the final name, and never replaces what the path names when that
 * is not a plain file. */
#ifndef RAYMITE_OUT_FILE_H
#define RAYMITE_OUT_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct plat_out {
    FILE *f;     /* write here (binary); owned until commit or abort */
    char *final; /* the file that will hold the result (malloc) */
    char *tmp;   /* the temporary beside it (malloc), or NULL in place */
} plat_out;

/* Opens a capture for `path`:
 *  - a directory is refused ("it is a directory");
 *  - a symbolic link stands for the file it names: the temporary goes
 *    beside that file and replaces it, the link stays;
 *  - an existing path that is not a plain file (a device such as
 *    /dev/null or /dev/full, a pipe) is written in place: renaming over it
 *    would replace the device node itself;
 *  - anything else is written to PATH.tmpXXXXXX in the same folder (mode
 *    0666 less the umask, as fopen would create it).
 * Returns 0, or -1 with "cannot write PATH: reason" in err (may be NULL);
 * nothing is left behind on failure. */
int plat_out_open(plat_out *o, const char *path, char *err, size_t err_len);

/* Whether a capture of `path` could be started now, without keeping
 * anything: opens it as plat_out_open would (so the same refusals: an
 * empty name, a directory, a missing folder, a folder that will not take
 * a new file) and removes the temporary again, so a capture written only
 * at the end is refused before the run rather than after it. A path naming a device or a pipe is not opened (opening
 * a pipe waits for its reader). Returns 0, or -1 with plat_out_open's
 * message in err. */
int plat_out_probe(const char *path, char *err, size_t err_len);

/* Ends the capture: flushes and closes the stream; when ok is nonzero and
 * everything was written, renames the temporary into place. Otherwise
 * (or when the flush, close or rename fails) removes the temporary.
 * Returns 0, or the errno of the first failure (EIO when there was none)
 * when ok was given and the file could not be completed, or -1 when ok was
 * 0 (the caller already knows why). Frees o's strings. */
int plat_out_commit(plat_out *o, int ok);

#endif
