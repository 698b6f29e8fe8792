/* audio.h - the raymite mixer: the state the PLAY commands set, turned into
 * 16-bit stereo PCM at AU_RATE frames a second. Pure C: no SDL, no files,
 * no clock, no globals; the same calls give the same samples on every run
 * (noise comes from the mixer's own seeded generator). The caller decides
 * when samples are made (the headless clock, or SDL's audio callback) and
 * serialises calls (the window's audio thread holds a lock).
 *
 * The levels are those of the firmware's I2S output (io/Audio.c), the
 * PicoMite's one digital path: a tone is a 4096-step sine table of
 * amplitude 1900 around 2000 scaled by 16 (30,400 = 0.928 of 16-bit full
 * scale), times PLAY VOLUME's logarithmic curve (au_volume_curve, 2000 at
 * 100) / 2048; the volume moves one step every 11 frames towards a new
 * setting. PLAY SOUND's four sounds are summed, each scaled by the curve at
 * its own volume (0-25 mapped to 0-41), and are not touched by PLAY VOLUME
 * (as on the device); a sound's volume moves one step every 44 frames. */
#ifndef RAYMITE_AUDIO_H
#define RAYMITE_AUDIO_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define AU_RATE 44100 /* frames a second (the firmware's PWM_FREQ) */
#define AU_SOUNDS 4   /* PLAY SOUND 1-4 */

typedef struct au_mixer au_mixer;

/* What the output is used for (the firmware plays one mode at a time). */
typedef enum au_mode {
    AU_NOTHING = 0,
    AU_TONE,
    AU_SOUND,
    AU_ARRAY,
    AU_SAMPLE,
    AU_WAV,
    AU_FLAC,
    AU_MP3,
    AU_MOD,
} au_mode;

/* A source of PCM for the file modes (decode.h makes them): read fills up
 * to `frames` stereo frames (left, right) at `rate` frames a second and
 * returns how many it made (0: the source has ended); close frees it.
 * The mixer owns a stream from au_play_stream on and closes it when the
 * play ends or stops, inside au_render / au_stop (so under the caller's
 * lock). */
typedef struct au_stream {
    size_t (*read)(void *ctx, int16_t *lr, size_t frames);
    void (*close)(void *ctx);
    void *ctx;
    double rate;
    /* The rate of the frames the next read makes, for a stream whose rate
     * changes (a folder of files); NULL: `rate` throughout. */
    double (*rate_now)(void *ctx);
    /* Source frames still to come, all at the current rate, so the end of
     * the play (and its interrupt) can be timed to the frame; -1 when that
     * is not known ahead (a MOD, a folder whose later files change the
     * rate). NULL: never known. */
    int64_t (*frames_left)(void *ctx);
} au_stream;

/* One side's PLAY SAMPLE envelope and pitch. */
typedef struct au_adsr {
    double hz;          /* 10-48000 */
    int attack_ms;      /* 0-30000 */
    int decay_ms;       /* 0-30000 */
    int sustain_pct;    /* 0-100 (on the volume curve) */
    int release_ms;     /* 0-30000 */
} au_adsr;

/* PLAY SOUND wave forms, by the manual's letters. */
typedef enum au_wave {
    AU_WAVE_OFF = 0, /* O */
    AU_WAVE_SINE,    /* S */
    AU_WAVE_SQUARE,  /* Q */
    AU_WAVE_TRIANGLE,/* T */
    AU_WAVE_SAW,     /* W */
    AU_WAVE_PERIODIC,/* P: a fixed random table played as a wave */
    AU_WAVE_NOISE,   /* N: a new random level every `freq` frames */
    AU_WAVE_USER,    /* U: the table of PLAY LOAD SOUND */
} au_wave;

/* A new mixer in RUN's state (au_reset); NULL when out of memory. */
au_mixer *au_new(void);
void au_free(au_mixer *m);

/* RUN's state: nothing playing, PLAY VOLUME 100,100, no user wave, the
 * noise generator reseeded (so each run gives the same samples). */
void au_reset(au_mixer *m);

/* Writes `frames` stereo frames (left, right interleaved) of what plays
 * next and advances the state by as much. Silence when nothing plays or
 * when paused. */
void au_render(au_mixer *m, int16_t *lr, size_t frames);

/* The current mode and whether it is paused. */
au_mode au_mode_of(const au_mixer *m);
bool au_paused(const au_mixer *m);

/* How many plays have ended by themselves (a tone's duration, an array's
 * last frame) since au_new: a caller can tell that an end-of-play
 * interrupt is due by watching this grow. */
uint64_t au_ended(const au_mixer *m);

/* Output frames until the current play ends by itself (a timed tone,
 * ARRAY, a WAV, FLAC or MP3 whose stream knows its frames_left), so an
 * end-of-play interrupt can be timed exactly; -1 when that is not known
 * ahead (a MOD, SAMPLE, a tone without duration, SOUND, nothing playing,
 * paused). */
int64_t au_frames_left(const au_mixer *m);

/* PLAY STOP / PLAY CLOSE: everything stops (sounds switched off). */
void au_stop(au_mixer *m);

/* PLAY PAUSE: returns 0, or -1 when nothing plays ("Nothing playing"). A
 * paused play stays paused. */
int au_pause(au_mixer *m);
/* PLAY RESUME: returns 0, or -1 when nothing is paused ("Nothing to
 * resume"). */
int au_resume(au_mixer *m);

/* PLAY VOLUME: targets 0-100 for the two sides (a negative value keeps
 * that side). */
void au_volume(au_mixer *m, int left, int right);

/* PLAY TONE: left/right frequencies 0-22050 Hz (the caller checks),
 * duration in ms or a negative value for "until stopped". Starting from
 * another mode is the caller's error to raise (au_mode_of); a tone that
 * plays already keeps its phase and takes the new frequencies at once.
 * duration_ms 0 changes nothing, except that a tone already playing ends
 * 1000 frames later (the firmware's behaviour). */
void au_tone(au_mixer *m, double left_hz, double right_hz, int64_t duration_ms);

/* PLAY SOUND n (0-based), on the left and/or right side, wave, frequency
 * 1-20000 Hz (for AU_WAVE_NOISE see the manual note in docs), volume 0-25.
 * Returns 0, or -1 for AU_WAVE_USER without a loaded table. */
int au_sound(au_mixer *m, int n, bool left, bool right, au_wave wave,
             double hz, int volume);

/* Starts a file mode (AU_WAV, AU_FLAC, AU_MP3, AU_MOD) on stream s (copied;
 * the mixer owns s->ctx from now on), replacing whatever played. The
 * stream's frames are held for 44100 / rate output frames each (the
 * device's sample-and-hold; a 44.1 kHz source is played frame for frame),
 * then scaled by PLAY VOLUME as a tone is. */
void au_play_stream(au_mixer *m, au_mode mode, const au_stream *s);

/* The running stream's ctx when `mode` plays (paused or not), else NULL;
 * valid until the caller's lock is released. */
void *au_stream_ctx(const au_mixer *m, au_mode mode);

/* The running stream's source jumped (NEXT / PREVIOUS): the frames the
 * mixer read ahead (up to 512) are dropped, so the jump is heard at once. */
void au_stream_jumped(au_mixer *m);

/* PLAY ARRAY: n 16-bit samples for each side (copied), played once at
 * `rate` (10-48000) frames a second, replacing whatever played. Returns 0,
 * or -1 when out of memory. */
int au_play_array(au_mixer *m, const int16_t *left, const int16_t *right,
                  size_t n, double rate);

/* PLAY SAMPLE: one cycle of n samples a side (copied), looped at each
 * side's pitch under its ADSR envelope (levels 0-2000 on PLAY VOLUME's
 * curve, linear ramps in whole output frames, as the firmware computes
 * them at 44.1 kHz). Replaces whatever played. Returns 0, or -1 when out of
 * memory. */
int au_play_sample(au_mixer *m, const int16_t *left, const int16_t *right,
                   size_t n, const au_adsr env[2]);

/* PLAY RELEASE: both envelopes go to their release. Returns 0, or -1 when
 * no sample plays. */
int au_release(au_mixer *m);

/* PLAY LOAD SOUND: 4096 values 0-4095 (the centre is 2000). Returns 0, or
 * -1 if a table is loaded already ("Already loaded"). */
int au_load_user(au_mixer *m, const uint16_t table[4096]);

/* The wave sound n (0-based) plays on side 0 (left) or 1 (right). */
au_wave au_sound_wave(const au_mixer *m, int n, int lr);

/* Whether PLAY LOAD SOUND has given a table since the last reset. */
bool au_user_loaded(const au_mixer *m);

/* Advances the state by `frames` as au_render would, without making the
 * samples (the headless clock uses it when nothing records). A tone or
 * SOUND is skipped in time independent of `frames`, so an hour's PAUSE
 * stays instant; a file or array whose end falls inside the skip just
 * ends, one that ends later is decoded through the skip (so its posted
 * end stays true), a looping MOD or a held SAMPLE at most a minute of
 * it (the rest unplayed). Durations and ends are exact; phases and volume
 * ramps land where they would within float rounding; noise levels are
 * not the ones au_render would draw. */
void au_skip(au_mixer *m, uint64_t frames);

/* PLAY VOLUME's curve: level 0-100 -> 0-2000 (logarithmic, so 50 sounds
 * half as loud as 100). */
int au_volume_curve(int level);

#endif
