/* Fuzz target 5: sound files through the decoders (src/audio/decode.h)
 * and the mixer. Byte 0 picks the kind (WAV, FLAC, MP3, MOD), the rest is
 * the file. Each accepted file is played for at most two seconds of audio
 * (a MOD loops for ever) and closed; a refused one must leave nothing
 * open. The inputs are bounded by -max_len (scripts/fuzz: 64 KB). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "audio.h"
#include "decode.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond))                                                       \
            __builtin_trap();                                              \
    } while (0)

static char path[64];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    snprintf(path, sizeof path, "/tmp/raymite-fuzz-sound-%ld", (long)getpid());
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const au_mode kinds[4] = {AU_WAV, AU_FLAC, AU_MP3, AU_MOD};
    if (size < 1)
        return 0;
    if (!path[0])
        LLVMFuzzerInitialize(NULL, NULL);
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data + 1, 1, size - 1, f);
    fclose(f);
    au_mode kind = kinds[data[0] % 4];
    au_stream s;
    au_decode_status st = au_decode_open(path, kind, data[0] & 4, &s);
    if (st == AU_DECODE_OK) {
        CHECK(s.read && s.close && s.rate > 0);
        au_mixer *m = au_new();
        CHECK(m != NULL);
        au_play_stream(m, kind, &s);
        /* the frames left (an MP3's scan of its frame headers): -1 or a
         * count, the same when asked twice */
        int64_t left = au_frames_left(m);
        CHECK(left >= -1 && left == au_frames_left(m));
        static int16_t buf[2 * 4096];
        for (int i = 0; i < 22 && au_mode_of(m) == kind; i++)
            au_render(m, buf, 4096);
        if (kind == AU_MOD && au_mode_of(m) == AU_MOD)
            au_decode_mod_effect(au_stream_ctx(m, AU_MOD), data[0] % 32, 0, 64);
        au_render(m, buf, 1024);
        au_free(m); /* closes the stream */
    }
    unlink(path);
    return 0;
}
