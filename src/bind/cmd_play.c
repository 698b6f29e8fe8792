/* cmd_play.c - PLAY: the argument checks and error texts of the firmware's
 * cmd_play (io/Audio.c) over the mixer (src/audio). Every check runs
 * before the platform's audio lock is taken, so a BASIC error never leaves
 * the audio thread locked out. */
#include "bind_int.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>

#include "audio.h"
#include "bind_files.h"
#include "decode.h"

/* What the output is used for, in the words of "Sound output in use for". */
static const char *mode_name(const au_mixer *m)
{
    static const char *const playing[] = {"OFF", "TONE", "SOUND", "ARRAY", "SAMPLE",
                                          "WAV", "FLAC", "MP3", "MOD"};
    static const char *const paused[] = {"OFF", "PAUSED TONE", "PAUSED SOUND",
                                         "PAUSED ARRAY", "PAUSED SAMPLE", "PAUSED WAV",
                                         "PAUSED FLAC", "PAUSED MP3", "PAUSED MOD"};
    au_mode mode = au_mode_of(m);
    return au_paused(m) ? paused[mode] : playing[mode];
}

static au_mixer *lock(bind_ctx *b)
{
    if (b->plat)
        plat_audio_lock(b->plat);
    return b->audio;
}

static void unlock(bind_ctx *b)
{
    if (b->plat)
        plat_audio_unlock(b->plat);
}

/* The mode under the lock (the audio thread may end a play meanwhile). */
static au_mode current_mode(bind_ctx *b, const char **name)
{
    au_mixer *m = lock(b);
    au_mode mode = au_mode_of(m);
    *name = mode_name(m);
    unlock(b);
    return mode;
}

/* Raises "Sound output in use for ..." unless the output is free or in
 * the mode `mine`. */
static void need_output(bas_vm *vm, bind_ctx *b, au_mode mine)
{
    const char *name;
    au_mode mode = current_mode(b, &name);
    if (mode != AU_NOTHING && mode != mine)
        bas_error(vm, "Sound output in use for %s", name);
}

/* The letter of argument i when it is written as one of `letters` bare
 * (PLAY SOUND 1, L, S), else 0. */
static int literal_of(bas_args *a, int i, const char *letters)
{
    size_t len;
    const char *t = bas_arg_text(a, i, &len);
    if (!bas_arg_is_word(a, i) || len != 1)
        return 0;
    int c = toupper((unsigned char)t[0]);
    return strchr(letters, c) ? c : 0;
}

/* Argument i as one letter: one of `letters` written bare, or else a
 * string expression (a number raises "Expected a string"). Returns the
 * upper-case letter, or 0 when the string is not one character. */
static int letter_arg(bas_args *a, int i, const char *letters)
{
    int c = literal_of(a, i, letters);
    if (c)
        return c;
    size_t len;
    const char *s = bas_arg_str(a, i, &len);
    return len == 1 ? toupper((unsigned char)s[0]) : 0;
}

/* ---- the end-of-play interrupt ------------------------------------------
 * The firmware keeps one PLAY interrupt and runs it when the play ends by
 * itself (a tone's duration, an array's or file's last sample) or is
 * stopped by PLAY STOP. A tone or array's end is known ahead, so it is
 * posted for that time on the clock (a PAUSE is cut there, on the
 * headless virtual clock exactly); a file's end is noticed after the next
 * PAUSE or poll. [compat] a new play without an interrupt drops the
 * previous one (the firmware would keep it). */

/* The clock time frames from now, rounded up to a microsecond (a clock
 * that counts in steps must reach it). */
static double due_in(bas_vm *vm, int64_t frames)
{
    double t = bas_clock_ms(vm) + (double)frames * 1000.0 / AU_RATE;
    return ceil(t * 1000.0) / 1000.0;
}

/* Posts the interrupt for the play's end when the mixer knows it ahead
 * (au_frames_left), so a PAUSE is cut there; returns whether it did. */
static bool post_end(bind_ctx *b, bas_vm *vm, au_mixer *m)
{
    int64_t frames = au_frames_left(m);
    b->play_timed = frames >= 0;
    if (b->play_timed) {
        b->play_due = due_in(vm, frames);
        bas_post_interrupt(vm, b->play_irq - 1, b->play_due);
    }
    return b->play_timed;
}

/* Called under the audio lock, right after a play started. handle: from
 * bas_arg_interrupt, or -1 for a play without one. */
static void arm(bind_ctx *b, bas_vm *vm, au_mixer *m, int handle)
{
    if (b->play_irq)
        bas_cancel_interrupt(vm, b->play_irq - 1);
    b->play_irq = handle + 1;
    if (handle < 0)
        return;
    b->play_ended = au_ended(m);
    post_end(b, vm, m);
}

/* PLAY PAUSE / RESUME move a timed end (under the lock); a paused play's
 * end is not known, so its post is taken back and made again on RESUME. */
static void rearm(bind_ctx *b, bas_vm *vm, au_mixer *m)
{
    if (!b->play_irq || !b->play_timed)
        return;
    int h = b->play_irq - 1;
    int64_t frames = au_frames_left(m);
    if (frames < 0) {
        bas_cancel_interrupt(vm, h);
        return;
    }
    b->play_due = due_in(vm, frames);
    bas_post_interrupt(vm, h, b->play_due);
}

/* PLAY NEXT / PREVIOUS change a folder's end (under the lock): timed
 * again when it is known, else noticed by the poll. */
static void retime(bind_ctx *b, bas_vm *vm, au_mixer *m)
{
    if (!b->play_irq)
        return;
    bool was = b->play_timed;
    if (!post_end(b, vm, m) && was) {
        bas_cancel_interrupt(vm, b->play_irq - 1);
        b->play_ended = au_ended(m);
    }
}

/* PLAY STOP runs the interrupt of a play that had not ended yet. */
static void stopped(bind_ctx *b, bas_vm *vm, au_mode was, bool paused)
{
    if (!b->play_irq)
        return;
    int h = b->play_irq - 1;
    b->play_irq = 0;
    if (was != AU_NOTHING && (!b->play_timed || paused || bas_clock_ms(vm) < b->play_due))
        bas_post_interrupt(vm, h, 0.0);
}

/* An end not known ahead is noticed here (after a PAUSE, at a poll); a
 * folder's end becomes known once its later files are all at one rate. */
void bind_play_poll(bind_ctx *b)
{
    if (!b->play_irq || b->play_timed || !b->vm || !b->audio)
        return;
    au_mixer *m = lock(b);
    bool ended = au_ended(m) != b->play_ended;
    if (!ended && !au_paused(m))
        post_end(b, b->vm, m);
    unlock(b);
    if (ended) {
        bas_post_interrupt(b->vm, b->play_irq - 1, 0.0);
        b->play_irq = 0;
    }
}

/* PLAY TONE left [, right [, ms [, interrupt]]] */
static void play_tone(bas_vm *vm, bind_ctx *b, bas_args *a)
{
    /* [compat] the firmware needs `right`; the manual shows it optional,
     * and raymite follows the manual (right = left). */
    int n = bas_arg_check(a, 1, 4);
    need_output(vm, b, AU_TONE);
    double fl = bas_arg_float(a, 0);
    double fr = n >= 2 && bas_arg_present(a, 1) ? bas_arg_float(a, 1) : fl;
    if (!(fl >= 0.0 && fl <= 22050.0) || !(fr >= 0.0 && fr <= 22050.0))
        bas_error(vm, "Valid is 0Hz to 20KHz");
    int64_t ms = -1;
    if (n >= 3 && bas_arg_present(a, 2))
        ms = bas_arg_int(a, 2, 0, 2147483647);
    int h = n == 4 ? bas_arg_interrupt(a, 3) : -1;
    au_mixer *m = lock(b);
    au_tone(m, fl, fr, ms);
    arm(b, vm, m, h);
    unlock(b);
}

static au_wave wave_of(int c)
{
    switch (c) {
    case 'O':
        return AU_WAVE_OFF;
    case 'S':
        return AU_WAVE_SINE;
    case 'Q':
        return AU_WAVE_SQUARE;
    case 'T':
        return AU_WAVE_TRIANGLE;
    case 'W':
        return AU_WAVE_SAW;
    case 'P':
        return AU_WAVE_PERIODIC;
    case 'N':
        return AU_WAVE_NOISE;
    case 'U':
        return AU_WAVE_USER;
    default:
        return (au_wave)-1;
    }
}

/* PLAY SOUND n, L|R|B, type [, freq [, volume]] */
static void play_sound(bas_vm *vm, bind_ctx *b, bas_args *a)
{
    int n = bas_arg_check(a, 3, 5);
    if (n == 3 && !literal_of(a, 2, "O"))
        bas_error(vm, "Argument count");
    int which = (int)bas_arg_int(a, 0, 1, AU_SOUNDS) - 1;
    bool left = false, right = false;
    int pos = letter_arg(a, 1, "LRB");
    if (pos == 'L')
        left = true;
    else if (pos == 'R')
        right = true;
    else if (pos == 'B' || pos == 'M') /* "M" only as a string */
        left = right = true;
    else
        bas_error(vm, "Position must be L, R, or B");
    need_output(vm, b, AU_SOUND);
    bool literal = literal_of(a, 2, "OQTWSPNU") != 0;
    int type = letter_arg(a, 2, "OQTWSPNU");
    au_wave wave = wave_of(type);
    if (!literal && wave == (au_wave)-1) {
        /* [compat] the firmware keeps the sound's wave for a string it does
         * not know (it names no error); so does raymite */
        au_mixer *m = lock(b);
        wave = au_sound_wave(m, which, left ? 0 : 1);
        unlock(b);
    }
    if (wave == AU_WAVE_USER && !au_user_loaded(b->audio))
        bas_error(vm, literal ? "Not loaded" : "Invalid type");
    double hz = 10.0;
    if (n >= 4 && bas_arg_present(a, 3))
        hz = bas_arg_float(a, 3);
    if (!(hz >= 1.0 && hz <= 20000.0))
        bas_error(vm, "Valid is 1Hz to 20KHz");
    int vol = 25;
    if (n == 5 && bas_arg_present(a, 4))
        vol = (int)bas_arg_int(a, 4, 0, 25);
    au_sound(lock(b), which, left, right, wave, hz, vol);
    unlock(b);
}

/* An integer array argument i, one dimension, as the firmware's
 * parseintegerarray checks it; returns its element count. */
static size_t int_array_arg(bas_vm *vm, bas_args *a, int i, bas_array *arr)
{
    if (!bas_arg_array(a, i, arr) || arr->type != BAS_INTEGER)
        bas_error(vm, "Argument %d must be an integer array", i + 1);
    if (arr->ndim != 1)
        bas_error(vm, "Argument %d must be a 1D integer point array", i + 1);
    return arr->count;
}

/* PLAY LOAD SOUND array%(): 1024 integers = 4096 16-bit values, four to
 * an element, lowest bits first (as MEMORY PACK makes them). */
static void play_load_sound(bas_vm *vm, bind_ctx *b, bas_args *a)
{
    bas_arg_check(a, 1, 1);
    if (au_user_loaded(b->audio))
        bas_error(vm, "Already loaded");
    bas_array arr;
    if (int_array_arg(vm, a, 0, &arr) != 1024)
        bas_error(vm, "Array size");
    uint16_t table[4096];
    for (int k = 0; k < 4096; k++)
        table[k] = (uint16_t)((uint64_t)arr.ints[k / 4] >> (16 * (k % 4)));
    au_load_user(lock(b), table);
    unlock(b);
}

static void play_volume(bas_vm *vm, bind_ctx *b, bas_args *a)
{
    (void)vm;
    int n = bas_arg_check(a, 1, 2);
    int l = -1, r = -1;
    if (bas_arg_present(a, 0))
        l = (int)bas_arg_int(a, 0, 0, 100);
    /* [compat] one value sets the left side only, as on the device */
    if (n == 2)
        r = (int)bas_arg_int(a, 1, 0, 100);
    au_volume(lock(b), l, r);
    unlock(b);
}

/* 16-bit sample k of an integer array read as packed samples, four to an
 * element, lowest bits first (the firmware reads the array's memory). */
static int16_t packed(const bas_array *arr, size_t k)
{
    return (int16_t)((uint64_t)arr->ints[k / 4] >> (16 * (k % 4)));
}

/* The two same-sized integer arrays of PLAY ARRAY and PLAY SAMPLE. */
static size_t two_arrays(bas_vm *vm, bas_args *a, bas_array *l, bas_array *r)
{
    size_t n = int_array_arg(vm, a, 0, l);
    if (int_array_arg(vm, a, 1, r) != n)
        bas_error(vm, "Array size mismatch");
    return n;
}

static double freq_10_48000(bas_vm *vm, bas_args *a, int i)
{
    double f = bas_arg_float(a, i);
    if (!(f >= 10.0 && f <= 48000.0))
        bas_error(vm, "Invalid frequency 10.0 - 48000.0");
    return f;
}

/* PLAY ARRAY left%(), right%(), rate [, start [, end [, interrupt]]]: the
 * arrays' packed 16-bit samples from start to end - 1, once. As on the
 * device, it takes the output from whatever played. */
static void play_array(bas_vm *vm, bind_ctx *b, bas_args *a)
{
    int n = bas_arg_check(a, 3, 6);
    bas_array l, r;
    size_t size = two_arrays(vm, a, &l, &r) * 4;
    double rate = freq_10_48000(vm, a, 2);
    size_t start = 0, end = size;
    if (n >= 4 && bas_arg_present(a, 3))
        start = (size_t)bas_arg_int(a, 3, 0, (int64_t)size - 1);
    if (n >= 5 && bas_arg_present(a, 4))
        end = (size_t)bas_arg_int(a, 4, (int64_t)start, (int64_t)size);
    int h = n == 6 ? bas_arg_interrupt(a, 5) : -1;
    size_t count = end - start;
    int16_t *lr = malloc(count * 4 + 4);
    if (!lr)
        bas_error(vm, "Not enough memory");
    for (size_t k = 0; k < count; k++) {
        lr[k] = packed(&l, start + k);
        lr[count + k] = packed(&r, start + k);
    }
    au_mixer *m = lock(b);
    int rc = au_play_array(m, lr, lr + count, count, rate);
    if (!rc)
        arm(b, vm, m, h);
    unlock(b);
    free(lr);
    if (rc)
        bas_error(vm, "Not enough memory");
}

/* One side's pitch and ADSR from five arguments starting at i. */
static void adsr_args(bas_vm *vm, bas_args *a, int i, au_adsr *e)
{
    e->hz = freq_10_48000(vm, a, i);
    e->attack_ms = (int)bas_arg_int(a, i + 1, 0, 30000);
    e->decay_ms = (int)bas_arg_int(a, i + 2, 0, 30000);
    e->sustain_pct = (int)bas_arg_int(a, i + 3, 0, 100);
    e->release_ms = (int)bas_arg_int(a, i + 4, 0, 30000);
}

/* PLAY SAMPLE l%(), r%(), freq, A, D, S, R [, freqR, AR, DR, SR, RR]
 * [, interrupt] (docs/PLAY_SAMPLE_User_Manual.md): one waveform cycle an
 * array, one sample an element (its low 16 bits). */
static void play_sample(bas_vm *vm, bind_ctx *b, bas_args *a)
{
    int n = bas_arg_count(a);
    if (!(n == 7 || n == 8 || n == 12 || n == 13))
        bas_error(vm, "Argument count");
    need_output(vm, b, AU_SAMPLE);
    bas_array l, r;
    size_t size = two_arrays(vm, a, &l, &r);
    au_adsr env[2];
    adsr_args(vm, a, 2, &env[0]);
    env[1] = env[0];
    if (n >= 12)
        adsr_args(vm, a, 7, &env[1]);
    int h = n == 8 || n == 13 ? bas_arg_interrupt(a, n - 1) : -1;
    int16_t *c = malloc(size * 4 + 4);
    if (!c)
        bas_error(vm, "Not enough memory");
    for (size_t k = 0; k < size; k++) {
        c[k] = (int16_t)(uint16_t)(uint64_t)l.ints[k];
        c[size + k] = (int16_t)(uint16_t)(uint64_t)r.ints[k];
    }
    au_mixer *m = lock(b);
    int rc = au_play_sample(m, c, c + size, size, env);
    if (!rc)
        arm(b, vm, m, h);
    unlock(b);
    free(c);
    if (rc)
        bas_error(vm, "Not enough memory");
}

/* MODSAMPLE n, channel [, volume]: an instrument of the playing MOD as a
 * sound effect on one of four effect channels. */
static void play_modsample(bas_vm *vm, bind_ctx *b, bas_args *a)
{
    int n = bas_arg_check(a, 2, 3);
    au_mixer *m = lock(b);
    bool mod = au_stream_ctx(m, AU_MOD) && !au_paused(m);
    unlock(b);
    if (!mod)
        bas_error(vm, "Samples play over MOD file");
    int ins = (int)bas_arg_int(a, 0, 1, 32) - 1;
    int chn = (int)bas_arg_int(a, 1, 1, 4) - 1;
    int vol = 63;
    if (n == 3 && bas_arg_present(a, 2)) {
        vol = (int)bas_arg_int(a, 2, 0, 64) - 1;
        vol = vol < 0 ? 0 : vol;
    }
    m = lock(b);
    void *ctx = au_stream_ctx(m, AU_MOD);
    if (ctx)
        au_decode_mod_effect(ctx, ins, chn, vol);
    unlock(b);
}

#define ALBUM_MAX 20 /* the firmware's MAXALBUM: files of a folder */

/* "B:/DIR/NAME" for MM.INFO(TRACK) (malloc'd). */
static char *shown_name(const fs_path *p)
{
    char *n = malloc(strlen(p->rel) + 3);
    if (n)
        sprintf(n, "%c:%s", p->drive == 0 ? 'A' : 'B', p->rel);
    return n;
}

/* The files to play for name: the folder's files of the kind (B: only,
 * up to 20, in name order) when it names a folder, else the one file
 * (the extension added when it has none). Fills paths/names (malloc'd)
 * and returns their count; raises the drive code's errors. */
static size_t play_list(bas_vm *vm, bind_ctx *b, const char *name, size_t len,
                        const char *ext, char ***paths, char ***names)
{
    fs_path dir;
    bind_file_parse(b, name, len, NULL, &dir);
    fs_info info;
    size_t n = 0;
    *paths = calloc(ALBUM_MAX, sizeof **paths);
    *names = calloc(ALBUM_MAX, sizeof **names);
    if (!*paths || !*names) {
        free(*paths);
        free(*names);
        bas_error(vm, "Not enough memory");
    }
    if (dir.drive == 1 && fs_stat(&b->fs, &dir, &info) == FS_OK && info.is_dir) {
        char pat[8];
        snprintf(pat, sizeof pat, "*%s", ext);
        fs_list l;
        fs_err e = fs_list_dir(&b->fs, &dir, pat, FS_LIST_FILES, &l);
        if (e == FS_OK) {
            for (size_t i = 0; i < l.n && n < ALBUM_MAX; i++) {
                fs_path f = dir;
                size_t dl = strlen(f.rel);
                if (dl + 1 + strlen(l.e[i].name) > FS_NAME_MAX + 1)
                    continue;
                snprintf(f.rel + dl, sizeof f.rel - dl, "%s%s", dl > 1 ? "/" : "",
                         l.e[i].name);
                char *h = fs_host_path(&b->fs, &f, 1, &e);
                char *shown = shown_name(&f);
                if (!h || !shown) {
                    free(h);
                    free(shown);
                    continue;
                }
                (*paths)[n] = h;
                (*names)[n] = shown;
                n++;
            }
            fs_list_free(&l);
        }
        return n;
    }
    fs_path f;
    bind_file_parse(b, name, len, ext, &f);
    fs_err e;
    char *h = fs_host_path(&b->fs, &f, 1, &e);
    if (!h) {
        free(*paths);
        free(*names);
        bind_fs_fail(b, e, f.drive);
    }
    (*paths)[0] = h;
    (*names)[0] = shown_name(&f);
    if (!(*names)[0])
        (*names)[0] = calloc(1, 1);
    return 1;
}

/* Raises the text of a decoder's refusal. */
static void decode_check(bas_vm *vm, au_decode_status st, au_mode mode)
{
    switch (st) {
    case AU_DECODE_OK:
        return;
    case AU_DECODE_NOT_FOUND:
        bas_error(vm, "Could not find the file");
    case AU_DECODE_RATE:
        bas_error(vm, "Max %dKHz sample rate", AU_DECODE_MAX_RATE);
    case AU_DECODE_NO_MEMORY:
        bas_error(vm, "Not enough memory");
    case AU_DECODE_UNAVAILABLE:
        /* the browser build: no MOD decoder, or a browser without Web Audio */
        bas_error(vm, "%s", mode == AU_MOD ? "MOD files cannot be played in the browser version"
                                           : "This browser cannot decode sound files");
    default:
        bas_error(vm, "%s", mode == AU_MP3 ? "Mp3 init" : "Load failed");
    }
}

/* PLAY WAV / FLAC / MP3 / MODFILE file$ [, interrupt]: names go through
 * the drives (bind_files.h); a folder on B: plays its files in turn. */
static void play_file(bas_vm *vm, bind_ctx *b, bas_args *a, au_mode mode, const char *ext)
{
    int n = bas_arg_check(a, 1, 2);
    const char *name;
    au_mode now = current_mode(b, &name);
    if (now != AU_NOTHING) {
        if (mode == AU_MOD)
            bas_error(vm, "Sound output in use");
        bas_error(vm, "Sound output in use for %s", name);
    }
    size_t len;
    const char *file = bas_arg_str(a, 0, &len);
    int h = n == 2 ? bas_arg_interrupt(a, 1) : -1;
    au_stream s;
    au_decode_status st;
    if (mode == AU_MOD) {
        /* with an interrupt the module plays once through, then ends
         * (the manual); without one it loops for ever */
        char *path = bind_file_path(b, file, len, 1, ext);
        st = au_decode_open(path, mode, h < 0, &s);
        free(path);
        fs_path f;
        bind_file_parse(b, file, len, ext, &f);
        snprintf(b->play_mod, sizeof b->play_mod, "%c:%s", f.drive == 0 ? 'A' : 'B', f.rel);
    } else {
        char **paths, **names;
        size_t count = play_list(vm, b, file, len, ext, &paths, &names);
        if (count == 0) {
            free(paths);
            free(names);
            bas_error(vm, "Could not find the file");
        }
        st = au_decode_open_list(paths, names, count, mode, &s);
    }
    decode_check(vm, st, mode);
    au_mixer *m = lock(b);
    au_play_stream(m, mode, &s);
    arm(b, vm, m, h);
    unlock(b);
}

/* PLAY NEXT / PREVIOUS: the folder's next or previous file. */
static void play_step(bas_vm *vm, bind_ctx *b, int delta)
{
    au_mixer *m = lock(b);
    au_mode mode = au_mode_of(m);
    void *ctx = mode == AU_WAV || mode == AU_FLAC || mode == AU_MP3 ? au_stream_ctx(m, mode) : NULL;
    int rc = ctx ? au_decode_list_step(ctx, delta) : 2;
    if (rc == 0) {
        au_stream_jumped(m);
        retime(b, vm, m);
    }
    unlock(b);
    /* at the first or last file the device says so at the prompt only */
    if (rc == 2)
        bas_error(vm, "Nothing to play");
    if (rc < 0)
        bas_error(vm, "%s", mode == AU_MP3 ? "Mp3 init" : "Load failed");
}

static void cmd_play(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ud;
    if (bas_arg_word(a, "STOP") || bas_arg_word(a, "CLOSE")) {
        au_mixer *m = lock(b);
        au_mode was = au_mode_of(m);
        bool paused = au_paused(m);
        au_stop(m);
        unlock(b);
        stopped(b, vm, was, paused);
        return;
    }
    if (bas_arg_word(a, "LOAD")) {
        if (!bas_arg_word(a, "SOUND"))
            bas_error(vm, "Unknown command");
        play_load_sound(vm, b, a);
        return;
    }
    if (bas_arg_word(a, "PAUSE")) {
        au_mixer *m = lock(b);
        int rc = au_pause(m);
        rearm(b, vm, m);
        unlock(b);
        if (rc)
            bas_error(vm, "Nothing playing");
        return;
    }
    if (bas_arg_word(a, "RESUME")) {
        au_mixer *m = lock(b);
        int rc = au_resume(m);
        rearm(b, vm, m);
        unlock(b);
        if (rc)
            bas_error(vm, "Nothing to resume");
        return;
    }
    if (bas_arg_word(a, "VOLUME")) {
        play_volume(vm, b, a);
        return;
    }
    if (bas_arg_word(a, "TONE")) {
        play_tone(vm, b, a);
        return;
    }
    if (bas_arg_word(a, "SOUND")) {
        play_sound(vm, b, a);
        return;
    }
    if (bas_arg_word(a, "NEXT")) {
        play_step(vm, b, 1);
        return;
    }
    if (bas_arg_word(a, "PREVIOUS")) {
        play_step(vm, b, -1);
        return;
    }
    if (bas_arg_word(a, "RELEASE")) {
        int rc = au_release(lock(b));
        unlock(b);
        if (rc)
            bas_error(vm, "Not playing a sample");
        return;
    }
    if (bas_arg_word(a, "ARRAY")) {
        play_array(vm, b, a);
        return;
    }
    if (bas_arg_word(a, "SAMPLE")) {
        play_sample(vm, b, a);
        return;
    }
    if (bas_arg_word(a, "MODSAMPLE")) {
        play_modsample(vm, b, a);
        return;
    }
    static const struct {
        const char *word, *ext;
        au_mode mode;
    } files[] = {{"WAV", ".wav", AU_WAV}, {"FLAC", ".flac", AU_FLAC},
                 {"MP3", ".mp3", AU_MP3}, {"MODFILE", ".MOD", AU_MOD}};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        if (bas_arg_word(a, files[i].word)) {
            play_file(vm, b, a, files[i].mode, files[i].ext);
            return;
        }
    /* The forms for the VS1053 codec chip, which a desktop does not have. */
    static const char *const vs1053[] = {"MIDIFILE", "MIDI", "NOTE", "HALT",
                                         "CONTINUE", "STREAM"};
    for (size_t i = 0; i < sizeof vs1053 / sizeof vs1053[0]; i++)
        if (bas_arg_word(a, vs1053[i]))
            bas_error(vm, "Only available with VS1053 audio");
    bas_error(vm, "Unknown command");
}

/* The platform's audio thread (or the headless clock) pulls from here. */
static void pull(void *ctx, int16_t *lr, size_t frames)
{
    bind_ctx *b = ctx;
    if (lr)
        au_render(b->audio, lr, frames);
    else
        au_skip(b->audio, frames);
}

void bind_audio_attach(bind_ctx *b)
{
    if (b->plat && b->audio)
        plat_audio_source(b->plat, pull, b);
}

/* MM.INFO(SOUND): what the output is used for, in the firmware's words
 * ("OFF", "TONE", "PAUSED SOUND", "WAV", "MOD", ...). */
static bas_value info_sound(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    bind_ctx *b = ud;
    const char *name;
    current_mode(b, &name);
    snprintf(b->play_text, sizeof b->play_text, "%s", name);
    return bas_string(b->play_text, strlen(b->play_text));
}

/* MM.INFO(TRACK): the file playing ("B:/MUSIC/ONE.WAV" as given, with its
 * drive), or "OFF" (also while paused, as on the device). */
static bas_value info_track(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    bind_ctx *b = ud;
    au_mixer *m = lock(b);
    au_mode mode = au_mode_of(m);
    const char *t = "OFF";
    if (!au_paused(m) && mode == AU_MOD)
        t = b->play_mod;
    else if (!au_paused(m) && (mode == AU_WAV || mode == AU_FLAC || mode == AU_MP3))
        t = au_decode_list_name(au_stream_ctx(m, mode));
    snprintf(b->play_text, sizeof b->play_text, "%s", t);
    unlock(b);
    return bas_string(b->play_text, strlen(b->play_text));
}

int bind_play_register(bind_ctx *b, bas_vm *vm)
{
    if (bas_add_command(vm, "PLAY", cmd_play, b) ||
        bas_add_info(vm, "SOUND", info_sound, b) || bas_add_info(vm, "TRACK", info_track, b))
        return -1;
    return 0;
}
