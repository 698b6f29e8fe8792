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
    short *buf; /* frames * channels */
    size_t cap;  /* frames */
} snd_src;

static size_t snd_read(void *ctx, int16_t *lr, size_t frames)
{
    snd_src *s = ctx;
    if (s->channels == 2)
        return (size_t)sf_readf_short(s->sf, lr, (sf_count_t)frames);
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
    return done;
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
    return AU_DECODE_OK;
}

typedef struct mp3_src {
    mpg123_handle *mh;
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
    out->read = mp3_read;
    out->close = mp3_close;
    out->ctx = s;
    out->rate = (double)rate;
    out->rate_now = NULL;
    return AU_DECODE_OK;
}

typedef struct mod_src {
    xmp_context x;
    int loop;
    bool ended;
} mod_src;

static size_t mod_read(void *ctx, int16_t *lr, size_t frames)
{
    mod_src *s = ctx;
    if (s->ended)
        return 0;
    /* loop 0: libxmp does not stop at the end (the MOD repeats); 1: the
     * first time the sequence comes round, it ends */
    int rc = xmp_play_buffer(s->x, lr, (int)(frames * 4), s->loop ? 0 : 1);
    if (rc != 0) {
        s->ended = true;
        return 0;
    }
    return frames;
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

/* ---- lists of files ------------------------------------------------------ */

typedef struct list_src {
    char **paths, **names;
    size_t n, cur;
    au_mode kind;
    au_stream track; /* the current file's stream; track.ctx NULL when ended */
} list_src;

static void free_list(char **v, size_t n)
{
    for (size_t i = 0; v && i < n; i++)
        free(v[i]);
    free(v);
}

static void list_drop_track(list_src *l)
{
    if (l->track.ctx)
        l->track.close(l->track.ctx);
    l->track.ctx = NULL;
}

static au_decode_status list_open_track(list_src *l, size_t i)
{
    list_drop_track(l);
    l->cur = i;
    au_stream t;
    au_decode_status st = au_decode_open(l->paths[i], l->kind, 0, &t);
    if (st == AU_DECODE_OK)
        l->track = t;
    return st;
}

static size_t list_read(void *ctx, int16_t *lr, size_t frames)
{
    list_src *l = ctx;
    size_t done = 0;
    while (done < frames && l->track.ctx) {
        size_t got = l->track.read(l->track.ctx, lr + 2 * done, frames - done);
        done += got;
        if (done < frames) {
            /* this file has ended: the next one goes on in the same read
             * only when its rate is the same (else at the next read, so
             * the mixer's hold follows the new rate) */
            double old = l->track.rate;
            if (l->cur + 1 >= l->n || list_open_track(l, l->cur + 1) != AU_DECODE_OK) {
                list_drop_track(l);
                break;
            }
            if (l->track.rate != old)
                return done > 0 ? done : list_read(ctx, lr, frames);
        }
    }
    return done;
}

static double list_rate(void *ctx)
{
    list_src *l = ctx;
    return l->track.ctx ? l->track.rate : 44100;
}

static void list_close(void *ctx)
{
    list_src *l = ctx;
    list_drop_track(l);
    free_list(l->paths, l->n);
    free_list(l->names, l->n);
    free(l);
}

au_decode_status au_decode_open_list(char **paths, char **names, size_t n,
                                     au_mode kind, au_stream *out)
{
    list_src *l = n ? calloc(1, sizeof *l) : NULL;
    if (!l) {
        free_list(paths, n);
        free_list(names, n);
        return n ? AU_DECODE_NO_MEMORY : AU_DECODE_NOT_FOUND;
    }
    l->paths = paths;
    l->names = names;
    l->n = n;
    l->kind = kind;
    au_decode_status st = list_open_track(l, 0);
    if (st != AU_DECODE_OK) {
        list_close(l);
        return st;
    }
    out->read = list_read;
    out->close = list_close;
    out->ctx = l;
    out->rate = l->track.rate;
    out->rate_now = list_rate;
    return AU_DECODE_OK;
}

int au_decode_list_step(void *ctx, int delta)
{
    list_src *l = ctx;
    if ((delta > 0 && l->cur + 1 >= l->n) || (delta < 0 && l->cur == 0))
        return 1;
    size_t i = delta > 0 ? l->cur + 1 : l->cur - 1;
    if (list_open_track(l, i) != AU_DECODE_OK) {
        list_drop_track(l);
        return -1;
    }
    return 0;
}

const char *au_decode_list_name(void *ctx)
{
    list_src *l = ctx;
    return l->names[l->cur];
}
