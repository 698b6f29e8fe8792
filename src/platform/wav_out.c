/* The WAV writer of --record-audio; see wav_out.h. The data chunk's size is
 * only known at the end, so the header is written twice: a placeholder
 * first, the real sizes when the recording closes. A device or pipe that
 * cannot seek keeps the placeholder (0xFFFFFFFF, "until the end", which
 * players accept for streams). */
#include "wav_out.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "out_file.h"

struct plat_wav {
    plat_out out;
    int rate;
    uint64_t frames;
    int error; /* errno of the first failed write, or 0 */
    char *path;
};

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

static void header(unsigned char h[44], int rate, uint64_t frames)
{
    uint64_t bytes = frames * 4;
    uint32_t data = bytes > 0xFFFFFFFFu - 36 ? 0xFFFFFFFFu - 36 : (uint32_t)bytes;
    if (frames == UINT64_MAX)
        data = 0xFFFFFFFFu - 36;
    memcpy(h, "RIFF", 4);
    put32(h + 4, data + 36);
    memcpy(h + 8, "WAVEfmt ", 8);
    put32(h + 16, 16);
    h[20] = 1, h[21] = 0; /* PCM */
    h[22] = 2, h[23] = 0; /* stereo */
    put32(h + 24, (uint32_t)rate);
    put32(h + 28, (uint32_t)rate * 4);
    h[32] = 4, h[33] = 0;  /* bytes a frame */
    h[34] = 16, h[35] = 0; /* bits a sample */
    memcpy(h + 36, "data", 4);
    put32(h + 40, data);
}

plat_wav *plat_wav_open(const char *path, int rate, char *err, size_t err_len)
{
    plat_wav *w = calloc(1, sizeof *w);
    char *copy = path ? malloc(strlen(path) + 1) : NULL;
    if (!w || (path && !copy)) {
        free(w);
        free(copy);
        if (err && err_len)
            snprintf(err, err_len, "cannot write %s: out of memory", path ? path : "");
        return NULL;
    }
    if (plat_out_open(&w->out, path, err, err_len) != 0) {
        free(w);
        free(copy);
        return NULL;
    }
    strcpy(copy, path);
    w->path = copy;
    w->rate = rate;
    unsigned char h[44];
    header(h, rate, UINT64_MAX);
    if (fwrite(h, 1, sizeof h, w->out.f) != sizeof h)
        w->error = errno ? errno : EIO;
    return w;
}

void plat_wav_write(plat_wav *w, const int16_t *lr, size_t frames)
{
    if (!w || w->error)
        return;
    unsigned char buf[4096];
    while (frames > 0) {
        size_t n = frames > sizeof buf / 4 ? sizeof buf / 4 : frames;
        for (size_t i = 0; i < n * 2; i++) {
            uint16_t v = (uint16_t)lr[i];
            buf[2 * i] = (unsigned char)v;
            buf[2 * i + 1] = (unsigned char)(v >> 8);
        }
        if (fwrite(buf, 4, n, w->out.f) != n) {
            w->error = errno ? errno : EIO;
            return;
        }
        w->frames += n;
        lr += n * 2;
        frames -= n;
    }
}

int plat_wav_close(plat_wav *w, char *err, size_t err_len)
{
    int e = w->error;
    if (!e && fseek(w->out.f, 0, SEEK_SET) == 0) {
        unsigned char h[44];
        header(h, w->rate, w->frames);
        if (fwrite(h, 1, sizeof h, w->out.f) != sizeof h)
            e = errno ? errno : EIO;
    }
    int c = plat_out_commit(&w->out, !e);
    if (!e && c > 0)
        e = c;
    if (e && err && err_len)
        snprintf(err, err_len, "cannot write %s: %s", w->path, strerror(e));
    free(w->path);
    free(w);
    return e ? -1 : 0;
}

void plat_wav_abort(plat_wav *w)
{
    if (!w)
        return;
    plat_out_commit(&w->out, 0);
    free(w->path);
    free(w);
}
