/* decode.c - libsndfile, libmpg123 and libxmp behind the mixer's stream
 * interface; see decode.h. libsndfile reads WAV and FLAC; MP3 goes to
 * libmpg123 directly (libsndfile would use it too, but cannot silence the
 * notes it prints on stderr about a bad stream); libxmp renders tracker
 * modules at 44.1 kHz itself. */
#include "decode.h"

#include <errno.h>
#include <mpg123.h>
#include <stdbool.h>
#include <sndfile.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <xmp.h>

#define MOD_EFFECT_CHANNELS 4

typedef struct snd_src {
    SNDFILE *sf;
    int channels;
    int64_t frames, pos; /* the file's frames (-1: not known), frames read */
    short *buf; /* frames * channels */
    size_t cap;  /* frames */
} snd_src;

static size_t snd_read(void *ctx, int16_t *lr, size_t frames)
{
    snd_src *s = ctx;
    if (s->channels == 2) {
        sf_count_t got = sf_readf_short(s->sf, lr, (sf_count_t)frames);
        got = got < 0 ? 0 : got;
        s->pos += got;
        return (size_t)got;
    }
    size_t done = 0;
    while (done < frames) {
        size_t want = frames - done < s->cap ? frames - done : s->cap;
        sf_count_t got = sf_readf_short(s->sf, s->buf, (sf_count_t)want);
        if (got <= 0)
            break;
        for (sf_count_t i = 0; i < got; i++) {
            const short *f = s->buf + i * s->channels;
            lr[2 * (done + (size_t)i)] = f[0];
            lr[2 * (done + (size_t)i) + 1] = s->channels > 1 ? f[1] : f[0];
        }
        done += (size_t)got;
        if ((size_t)got < want)
            break;
    }
    s->pos += (int64_t)done;
    return done;
}

static int64_t snd_left(void *ctx)
{
    snd_src *s = ctx;
    return s->frames < 0 ? -1 : s->frames > s->pos ? s->frames - s->pos : 0;
}

static void snd_close(void *ctx)
{
    snd_src *s = ctx;
    sf_close(s->sf);
    free(s->buf);
    free(s);
}

static int kind_matches(int format, au_mode kind)
{
    int major = format & SF_FORMAT_TYPEMASK;
    switch (kind) {
    case AU_WAV:
        return major == SF_FORMAT_WAV || major == SF_FORMAT_WAVEX ||
               major == SF_FORMAT_RF64;
    case AU_FLAC:
        return major == SF_FORMAT_FLAC;
    default:
        return 0;
    }
}

static au_decode_status open_sndfile(const char *path, au_mode kind, au_stream *out)
{
    SF_INFO info;
    memset(&info, 0, sizeof info);
    SNDFILE *sf = sf_open(path, SFM_READ, &info);
    if (!sf)
        return AU_DECODE_BAD;
    if (!kind_matches(info.format, kind) || info.channels < 1 || info.samplerate < 1) {
        sf_close(sf);
        return AU_DECODE_BAD;
    }
    if (info.samplerate > AU_DECODE_MAX_RATE) {
        sf_close(sf);
        return AU_DECODE_RATE;
    }
    snd_src *s = calloc(1, sizeof *s);
    if (s) {
        s->sf = sf;
        s->channels = info.channels;
        /* libsndfile's count (SF_COUNT_MAX when a header does not say) */
        s->frames = info.frames >= 0 && info.frames < SF_COUNT_MAX ? (int64_t)info.frames : -1;
        s->cap = 1024;
        if (info.channels != 2)
            s->buf = malloc(s->cap * (size_t)info.channels * sizeof(short));
    }
    if (!s || (info.channels != 2 && !s->buf)) {
        free(s);
        sf_close(sf);
        return AU_DECODE_NO_MEMORY;
    }
    out->read = snd_read;
    out->close = snd_close;
    out->ctx = s;
    out->rate = info.samplerate;
    out->rate_now = NULL;
    out->frames_left = snd_left;
    return AU_DECODE_OK;
}

typedef struct mp3_src {
    mpg123_handle *mh;
    bool scanned;
} mp3_src;

static size_t mp3_read(void *ctx, int16_t *lr, size_t frames)
{
    mp3_src *s = ctx;
    size_t done = 0;
    while (done < frames) {
        size_t got = 0;
        int rc = mpg123_read(s->mh, (unsigned char *)(lr + 2 * done), (frames - done) * 4, &got);
        done += got / 4;
        if (rc == MPG123_NEW_FORMAT)
            continue;
        if (rc != MPG123_OK || got == 0)
            break;
    }
    return done;
}

/* The exact length needs a scan of every frame header (libmpg123 keeps
 * the read position); done once, when a play with an interrupt asks. */
static int64_t mp3_left(void *ctx)
{
    mp3_src *s = ctx;
    if (!s->scanned) {
        s->scanned = true;
        if (mpg123_scan(s->mh) != MPG123_OK)
            return -1;
    }
    off_t len = mpg123_length(s->mh), at = mpg123_tell(s->mh);
    if (len < 0 || at < 0)
        return -1;
    return len > at ? (int64_t)(len - at) : 0;
}

static void mp3_close(void *ctx)
{
    mp3_src *s = ctx;
    mpg123_close(s->mh);
    mpg123_delete(s->mh);
    free(s);
}

/* Every rate libmpg123 decodes, as 16-bit stereo (mono doubled). */
static au_decode_status open_mp3(const char *path, au_stream *out)
{
    int err = 0;
    mpg123_handle *mh = mpg123_new(NULL, &err);
    if (!mh)
        return AU_DECODE_NO_MEMORY;
    mpg123_param(mh, MPG123_ADD_FLAGS, MPG123_QUIET | MPG123_FORCE_STEREO, 0);
    mpg123_format_none(mh);
    const long *rates;
    size_t nrates;
    mpg123_rates(&rates, &nrates);
    for (size_t i = 0; i < nrates; i++)
        mpg123_format(mh, rates[i], MPG123_STEREO, MPG123_ENC_SIGNED_16);
    long rate = 0;
    int channels = 0, enc = 0;
    if (mpg123_open(mh, path) != MPG123_OK) {
        mpg123_delete(mh);
        return AU_DECODE_BAD;
    }
    if (mpg123_getformat(mh, &rate, &channels, &enc) != MPG123_OK || rate <= 0 ||
        channels != 2 || enc != MPG123_ENC_SIGNED_16) {
        mpg123_close(mh);
        mpg123_delete(mh);
        return AU_DECODE_BAD;
    }
    mp3_src *s = malloc(sizeof *s);
    if (!s) {
        mpg123_close(mh);
        mpg123_delete(mh);
        return AU_DECODE_NO_MEMORY;
    }
    s->mh = mh;
    s->scanned = false;
    out->read = mp3_read;
    out->close = mp3_close;
    out->ctx = s;
    out->rate = (double)rate;
    out->rate_now = NULL;
    out->frames_left = mp3_left;
    return AU_DECODE_OK;
}

typedef struct mod_src {
    xmp_context x;
    int loop;
    bool ended;
    const int16_t *tick; /* the rest of the last tick libxmp rendered */
    size_t tick_left;    /* frames */
} mod_src;

/* One tick (xmp_play_frame) at a time, so a module played once ends on
 * the tick where its sequence ends: libxmp counts a pass when the next
 * tick would start the sequence again, and that tick is not played. */
static size_t mod_read(void *ctx, int16_t *lr, size_t frames)
{
    mod_src *s = ctx;
    size_t done = 0;
    while (done < frames) {
        if (s->tick_left == 0) {
            if (s->ended)
                break;
            struct xmp_frame_info fi;
            if (xmp_play_frame(s->x) != 0) {
                s->ended = true;
                break;
            }
            xmp_get_frame_info(s->x, &fi);
            if (!s->loop && fi.loop_count > 0) {
                s->ended = true;
                break;
            }
            s->tick = fi.buffer;
            s->tick_left = fi.buffer_size > 0 ? (size_t)fi.buffer_size / 4 : 0;
            continue;
        }
        size_t k = frames - done < s->tick_left ? frames - done : s->tick_left;
        memcpy(lr + 2 * done, s->tick, k * 4);
        s->tick += 2 * k;
        s->tick_left -= k;
        done += k;
    }
    return done;
}

static void mod_close(void *ctx)
{
    mod_src *s = ctx;
    xmp_end_smix(s->x);
    xmp_end_player(s->x);
    xmp_release_module(s->x);
    xmp_free_context(s->x);
    free(s);
}

static au_decode_status open_mod(const char *path, int loop, au_stream *out)
{
    mod_src *s = calloc(1, sizeof *s);
    if (!s)
        return AU_DECODE_NO_MEMORY;
    s->x = xmp_create_context();
    if (!s->x) {
        free(s);
        return AU_DECODE_NO_MEMORY;
    }
    if (xmp_load_module(s->x, path) != 0) {
        xmp_free_context(s->x);
        free(s);
        return AU_DECODE_BAD;
    }
    xmp_start_smix(s->x, MOD_EFFECT_CHANNELS, 0);
    if (xmp_start_player(s->x, 44100, 0) != 0) {
        xmp_release_module(s->x);
        xmp_free_context(s->x);
        free(s);
        return AU_DECODE_BAD;
    }
    s->loop = loop;
    out->read = mod_read;
    out->close = mod_close;
    out->ctx = s;
    out->rate = 44100;
    out->rate_now = NULL;
    out->frames_left = NULL; /* libxmp knows a module's length in ms only */
    return AU_DECODE_OK;
}

au_decode_status au_decode_open(const char *path, au_mode kind, int loop,
                                au_stream *out)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return errno == ENOENT || errno == ENOTDIR ? AU_DECODE_NOT_FOUND : AU_DECODE_BAD;
    if (!S_ISREG(st.st_mode))
        return AU_DECODE_BAD;
    if (kind == AU_MOD)
        return open_mod(path, loop, out);
    if (kind == AU_MP3)
        return open_mp3(path, out);
    return open_sndfile(path, kind, out);
}

int au_decode_mod_effect(void *ctx, int ins, int chn, int vol)
{
    mod_src *s = ctx;
    struct xmp_module_info mi;
    xmp_get_module_info(s->x, &mi);
    if (!mi.mod || ins < 0 || ins >= mi.mod->ins)
        return -1;
    /* [compat] the firmware plays effects at Amiga period 223 (about
     * 16 kHz); libxmp's note 71 is the nearest (period 226) */
    return xmp_smix_play_instrument(s->x, ins, 71, vol, chn) == 0 ? 0 : -1;
}
