/* decode_web.c - decode.h in the browser build (make web): libsndfile,
 * libmpg123 and libxmp have no emscripten packages (emscripten's ports
 * download and cannot be used), so PLAY WAV, FLAC, MP3 and MODFILE refuse
 * every file with AU_DECODE_UNAVAILABLE, which PLAY reports as an error
 * that says so. Tones, SOUND and ARRAY play (the mixer needs no files). */
#include "decode.h"

#include <stdlib.h>

au_decode_status au_decode_open(const char *path, au_mode kind, int loop,
                                au_stream *out)
{
    (void)path;
    (void)kind;
    (void)loop;
    (void)out;
    return AU_DECODE_UNAVAILABLE;
}

au_decode_status au_decode_open_list(char **paths, char **names, size_t n,
                                     au_mode kind, au_stream *out)
{
    (void)kind;
    (void)out;
    for (size_t i = 0; i < n; i++) { /* the arrays are ours whatever happens */
        free(paths ? paths[i] : NULL);
        free(names ? names[i] : NULL);
    }
    free(paths);
    free(names);
    return AU_DECODE_UNAVAILABLE;
}

int au_decode_list_step(void *ctx, int delta)
{
    (void)ctx;
    (void)delta;
    return -1;
}

const char *au_decode_list_name(void *ctx)
{
    (void)ctx;
    return "";
}

int au_decode_mod_effect(void *ctx, int ins, int chn, int vol)
{
    (void)ctx;
    (void)ins;
    (void)chn;
    (void)vol;
    return -1;
}
