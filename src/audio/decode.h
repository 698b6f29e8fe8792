/* decode.h - sound files to mixer streams (audio.h's au_stream): WAV, FLAC
 * and MP3 through libsndfile, MOD (and XM/S3M/IT) through libxmp. The only
 * code that calls either library; the mixer itself reads no files. */
#ifndef RAYMITE_DECODE_H
#define RAYMITE_DECODE_H

#include <stddef.h>

#include "audio.h"

typedef enum au_decode_status {
    AU_DECODE_OK = 0,
    AU_DECODE_NOT_FOUND, /* no such file */
    AU_DECODE_BAD,       /* unreadable, a directory, or not of the kind asked */
    AU_DECODE_RATE,      /* sample rate above AU_DECODE_MAX_RATE */
    AU_DECODE_NO_MEMORY,
    AU_DECODE_UNAVAILABLE, /* the browser build: no decoders (decode_web.c) */
} au_decode_status;

/* The highest file sample rate PLAY WAV / FLAC accept (the firmware's
 * limit at the RP2350 VGA editions' 252 MHz clock: 2 x 44100). */
#define AU_DECODE_MAX_RATE 88200

/* Opens `path` as `kind` (AU_WAV, AU_FLAC, AU_MP3 or AU_MOD) and fills *out.
 * A WAV must be a RIFF/WAVE file, a FLAC a FLAC stream, an MP3 an MPEG
 * audio stream; mono is played on both sides, more than two channels
 * give their first two. A MOD plays in a loop for ever when `loop` is
 * true, else once. */
au_decode_status au_decode_open(const char *path, au_mode kind, int loop,
                                au_stream *out);

/* A list of files of one kind played in turn (PLAY WAV/FLAC/MP3 of a file
 * or of a folder): paths[i] is opened, names[i] is what MM.INFO(TRACK)
 * says while it plays. Takes both arrays and their strings (malloc'd)
 * whatever the outcome. The first file must open (its status is
 * returned); a later one that does not ends the list. */
au_decode_status au_decode_open_list(char **paths, char **names, size_t n,
                                     au_mode kind, au_stream *out);

/* NEXT (+1) / PREVIOUS (-1) on a list stream's ctx: the other file starts
 * at once. Returns 0, 1 when there is none that way (the first or last
 * plays), or -1 when it does not open (the list then ends). */
int au_decode_list_step(void *ctx, int delta);

/* The name of the list's current file. */
const char *au_decode_list_name(void *ctx);

/* MODSAMPLE: plays instrument `ins` (0-based) of the MOD behind ctx (an
 * au_stream_ctx of AU_MOD) on effect channel chn (0-3) at volume 0-64,
 * pitched to play the sample at about 16 kHz, as the firmware does.
 * Returns 0, or -1 when the module has no such instrument. */
int au_decode_mod_effect(void *ctx, int ins, int chn, int vol);

#endif
