/* decode_list.c - a list of sound files played in turn (PLAY WAV, FLAC
 * and MP3 of a file or of a folder), over au_decode_open: the same code in
 * the desktop build (decode.c's libraries) and the browser's (decode_web.c,
 * the browser's own decoders). See decode.h. */
#include "decode.h"

#include <stdbool.h>
#include <stdlib.h>

/* ---- lists of files ------------------------------------------------------ */

typedef struct list_src {
    char **paths, **names;
    size_t n, cur;
    au_mode kind;
    au_stream track; /* the current file's stream; track.ctx NULL when ended */
    double read_rate; /* the rate of the frames the last read returned */
    int64_t *len;     /* each file's frames, -2 until asked, -1 unknown */
    double *rate;     /* and its rate */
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
    if (l->track.ctx)
        l->read_rate = l->track.rate;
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

/* The frames and rate of file i, opened once to ask (only when a play
 * with an interrupt wants its end). */
static void list_measure(list_src *l, size_t i)
{
    if (l->len[i] != -2)
        return;
    l->len[i] = -1;
    au_stream t;
    if (au_decode_open(l->paths[i], l->kind, 0, &t) != AU_DECODE_OK)
        return;
    l->len[i] = t.frames_left ? t.frames_left(t.ctx) : -1;
    l->rate[i] = t.rate;
    t.close(t.ctx);
}

/* The current file's rest and every later file's frames, when all are at
 * the rate of the frames the last read gave (the mixer holds them at that
 * rate); else -1. A later file that does not open ends the list, so its
 * frames are not counted. */
static int64_t list_left(void *ctx)
{
    list_src *l = ctx;
    if (!l->track.ctx)
        return 0;
    if (l->track.rate != l->read_rate || !l->track.frames_left)
        return -1;
    int64_t n = l->track.frames_left(l->track.ctx);
    for (size_t i = l->cur + 1; n >= 0 && i < l->n; i++) {
        list_measure(l, i);
        if (l->len[i] == -1 && l->rate[i] == 0)
            break; /* does not open: the list ends there */
        if (l->len[i] < 0 || l->rate[i] != l->read_rate)
            return -1;
        n += l->len[i];
    }
    return n;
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
    free(l->len);
    free(l->rate);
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
    l->len = malloc(n * sizeof *l->len);
    l->rate = calloc(n, sizeof *l->rate);
    if (!l->len || !l->rate) {
        list_close(l);
        return AU_DECODE_NO_MEMORY;
    }
    for (size_t i = 0; i < n; i++)
        l->len[i] = -2;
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
    out->frames_left = list_left;
    l->read_rate = l->track.rate;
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
    l->read_rate = l->track.rate; /* the mixer drops what it read ahead */
    return 0;
}

const char *au_decode_list_name(void *ctx)
{
    list_src *l = ctx;
    return l->names[l->cur];
}
