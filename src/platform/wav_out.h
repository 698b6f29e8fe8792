/* wav_out.h - --record-audio: a RIFF/WAVE file of 16-bit stereo PCM,
 * written as the samples come and given its sizes when it is closed.
 * Reaches its path through out_file.h (temporary and rename). */
#ifndef RAYMITE_WAV_OUT_H
#define RAYMITE_WAV_OUT_H

#include <stddef.h>
#include <stdint.h>

typedef struct plat_wav plat_wav;

/* Starts a recording at `rate` frames a second. NULL with "cannot write
 * PATH: reason" in err when the path is refused (out_file.h's rules). */
plat_wav *plat_wav_open(const char *path, int rate, char *err, size_t err_len);

/* Appends frames (left, right interleaved). A write error is kept and
 * reported by plat_wav_close. */
void plat_wav_write(plat_wav *w, const int16_t *lr, size_t frames);

/* Completes the header and renames the file into place. Returns 0, or -1
 * with "cannot write PATH: reason" in err. Frees w. */
int plat_wav_close(plat_wav *w, char *err, size_t err_len);

/* Discards an unfinished recording (NULL allowed). */
void plat_wav_abort(plat_wav *w);

#endif
