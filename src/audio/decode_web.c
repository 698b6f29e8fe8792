/* decode_web.c - decode.h in the browser build (make web). libsndfile,
 * libmpg123 and libxmp have no emscripten packages (emscripten's ports
 * download and cannot be used), but every browser carries well-kept WAV,
 * FLAC and MP3 decoders of its own: Web Audio's decodeAudioData. A file
 * is read from the page's file system and decoded whole, in an
 * OfflineAudioContext at the file's own rate for WAV and FLAC (read from
 * the header, so the samples come out unresampled and the mixer holds
 * them at that rate as on the desktop) and at 44.1 kHz for MP3. The wait
 * for the decoder goes back to the browser (Asyncify), so the page stays
 * responsive. MOD files have no browser decoder: AU_DECODE_UNAVAILABLE.
 * Only the first bytes are looked at here (the kind of file and its
 * rate), never the audio data. */
#include "decode.h"

#include <emscripten.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* Decodes `len` bytes at `data` at `rate` frames a second (0: 44.1 kHz)
 * and keeps the result in the page; returns its frames, or -1 when the
 * browser cannot decode it, -2 when the page has no Web Audio. */
EM_ASYNC_JS(int, js_decode, (const uint8_t *data, int len, int rate), {
    var Ctx = self.OfflineAudioContext || self.webkitOfflineAudioContext;
    if (!Ctx)
        return -2;
    var bytes = HEAPU8.slice(data, data + len).buffer;
    try {
        var ctx = new Ctx(2, 1, rate > 0 ? rate : 44100);
        var buf = await new Promise(function(ok, fail) {
            var p = ctx.decodeAudioData(bytes, ok, fail);
            if (p && p.catch) p.catch(fail);
        });
        Module.raymiteDecoded = buf;
        return buf.length;
    } catch (e) {
        return -1;
    }
});

/* Copies the decoded frames into lr as 16-bit stereo (mono on both
 * sides) and lets the page's copy go. */
EM_JS(void, js_decoded_copy, (int16_t *lr, int frames), {
    var buf = Module.raymiteDecoded;
    Module.raymiteDecoded = null;
    var l = buf.getChannelData(0), r = buf.numberOfChannels > 1 ? buf.getChannelData(1) : l;
    var out = HEAP16.subarray(lr >> 1, (lr >> 1) + 2 * frames);
    for (var i = 0; i < frames; i++) {
        var a = Math.round(l[i] * 32768), b = Math.round(r[i] * 32768);
        out[2 * i] = a > 32767 ? 32767 : a < -32768 ? -32768 : a;
        out[2 * i + 1] = b > 32767 ? 32767 : b < -32768 ? -32768 : b;
    }
});

static uint32_t le32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* The file's kind from its first bytes, and a WAV's or FLAC's rate (0 when
 * the header does not say). False when it is not of the kind asked. */
static bool sniff(const uint8_t *d, size_t n, au_mode kind, uint32_t *rate)
{
    *rate = 0;
    if (kind == AU_WAV) {
        if (n < 12 || memcmp(d, "RIFF", 4) || memcmp(d + 8, "WAVE", 4))
            return false;
        for (size_t at = 12; at + 8 <= n;) { /* the chunks, to 'fmt ' */
            uint32_t size = le32(d + at + 4);
            if (!memcmp(d + at, "fmt ", 4)) {
                if (at + 16 <= n)
                    *rate = le32(d + at + 12);
                return true;
            }
            if (size > n - at - 8)
                break;
            at += 8 + size + (size & 1);
        }
        return true;
    }
    if (kind == AU_FLAC) {
        if (n < 4 || memcmp(d, "fLaC", 4))
            return false;
        if (n >= 21) /* STREAMINFO: 20 bits of rate after 10 bytes */
            *rate = (uint32_t)d[18] << 12 | (uint32_t)d[19] << 4 | d[20] >> 4;
        return true;
    }
    /* MP3: an ID3 tag or an MPEG audio frame's sync bits */
    return n >= 3 && (!memcmp(d, "ID3", 3) || (d[0] == 0xFF && (d[1] & 0xE0) == 0xE0));
}

/* The decoded frames, played once. */
typedef struct mem_src {
    int16_t *lr;
    size_t n, pos;
} mem_src;

static size_t mem_read(void *ctx, int16_t *lr, size_t frames)
{
    mem_src *s = ctx;
    size_t k = s->n - s->pos < frames ? s->n - s->pos : frames;
    memcpy(lr, s->lr + 2 * s->pos, k * 4);
    s->pos += k;
    return k;
}

static int64_t mem_left(void *ctx)
{
    mem_src *s = ctx;
    return (int64_t)(s->n - s->pos);
}

static void mem_close(void *ctx)
{
    mem_src *s = ctx;
    free(s->lr);
    free(s);
}

static au_decode_status read_file(const char *path, uint8_t **data, size_t *len)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return AU_DECODE_NOT_FOUND;
    if (!S_ISREG(st.st_mode) || st.st_size > 0x7FFFFFFF)
        return AU_DECODE_BAD;
    FILE *f = fopen(path, "rb");
    if (!f)
        return AU_DECODE_BAD;
    *len = (size_t)st.st_size;
    *data = malloc(*len + 1);
    if (!*data) {
        fclose(f);
        return AU_DECODE_NO_MEMORY;
    }
    size_t got = fread(*data, 1, *len, f);
    fclose(f);
    if (got != *len) {
        free(*data);
        return AU_DECODE_BAD;
    }
    return AU_DECODE_OK;
}

au_decode_status au_decode_open(const char *path, au_mode kind, int loop,
                                au_stream *out)
{
    (void)loop;
    if (kind == AU_MOD)
        return AU_DECODE_UNAVAILABLE;
    uint8_t *data;
    size_t len;
    au_decode_status st = read_file(path, &data, &len);
    if (st != AU_DECODE_OK)
        return st;
    uint32_t rate;
    if (!sniff(data, len, kind, &rate)) {
        free(data);
        return AU_DECODE_BAD;
    }
    if (rate > AU_DECODE_MAX_RATE) {
        free(data);
        return AU_DECODE_RATE;
    }
    /* the browsers' OfflineAudioContext takes 8-96 kHz at least; outside
     * that the file is decoded at 44.1 kHz (resampled by the browser) */
    if (rate < 8000)
        rate = 0;
    int frames = js_decode(data, (int)len, (int)rate);
    free(data);
    if (frames == -2)
        return AU_DECODE_UNAVAILABLE;
    if (frames < 0)
        return AU_DECODE_BAD;
    mem_src *s = malloc(sizeof *s);
    int16_t *lr = malloc((size_t)frames * 4 + 4);
    if (!s || !lr) {
        free(s);
        free(lr);
        js_decoded_copy(NULL, 0);
        return AU_DECODE_NO_MEMORY;
    }
    js_decoded_copy(lr, frames);
    s->lr = lr;
    s->n = (size_t)frames;
    s->pos = 0;
    out->read = mem_read;
    out->close = mem_close;
    out->ctx = s;
    out->rate = rate ? (double)rate : 44100.0;
    out->rate_now = NULL;
    out->frames_left = mem_left;
    return AU_DECODE_OK;
}

int au_decode_mod_effect(void *ctx, int ins, int chn, int vol)
{
    (void)ctx;
    (void)ins;
    (void)chn;
    (void)vol;
    return -1;
}
