/* mixer.c - the PLAY state and the only code that makes samples; see
 * audio.h for the levels and the contract. Phase arithmetic is in float,
 * as in the firmware, so pitch and phase drift match the device's. */
#include "audio.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TABLE 4096
#define CENTRE 2000
#define TONE_FOREVER UINT64_MAX
#define VOL_STEP_FRAMES 11   /* PLAY VOLUME: one curve step per 11 frames */
#define SOUND_STEP_FRAMES 44 /* PLAY SOUND volumes: one step per 44 frames */

/* PLAY SAMPLE above 22,050 Hz: the device raises its output rate to 2.5 x
 * the pitch (the manual: "raised automatically if the requested frequency
 * exceeds the Nyquist limit"). raymite makes those samples at that rate
 * and band-limits them to 44.1 kHz with a Kaiser-windowed sinc low-pass:
 * cut at 20 kHz, 0.5 ms either side (so the sound comes 0.5 ms late),
 * beta 6.2: flat to 18 kHz, 65 dB down from 22 kHz, so what the device's
 * DAC would put above 22 kHz is not folded into the audible band. */
#define LP_CUT 20000.0
#define LP_HALF 0.0005 /* s */
#define LP_BETA 6.2
#define LP_TAB 2048    /* kernel samples over 0..LP_HALF */
#define HIST 256       /* device samples kept (2 x LP_HALF x 120 kHz < 256) */

/* PLAY VOLUME's logarithmic curve, 0-100 -> 0-2000 (the firmware's table). */
static const short curve[101] = {
    0,    4,    11,   18,   25,   33,   41,   49,   57,   66,   75,
    84,   93,   103,  113,  123,  134,  145,  156,  167,  179,  191,
    203,  216,  228,  241,  255,  268,  282,  296,  311,  325,  340,
    355,  371,  387,  403,  419,  436,  453,  470,  487,  505,  523,
    541,  560,  578,  597,  617,  636,  656,  676,  697,  718,  738,
    760,  781,  803,  825,  847,  870,  893,  916,  940,  963,  987,
    1012, 1036, 1061, 1086, 1111, 1137, 1163, 1189, 1216, 1242, 1269,
    1297, 1324, 1352, 1380, 1408, 1437, 1466, 1495, 1525, 1554, 1584,
    1615, 1645, 1676, 1707, 1739, 1770, 1802, 1834, 1867, 1900, 1933,
    1966, 2000};

typedef struct side {
    au_wave wave;
    float phase, inc; /* table steps; for NOISE inc is the dwell count */
    int vol, target;  /* curve index 0-41 */
    int dwell;        /* NOISE: frames left on the current level */
    int level;        /* NOISE: the current random level */
} side;

typedef enum { ENV_IDLE, ENV_ATTACK, ENV_DECAY, ENV_SUSTAIN, ENV_RELEASE } env_phase;

/* One side's ADSR envelope: levels 0-2000 in 16.16 fixed point. */
typedef struct env_state {
    env_phase phase;
    int32_t level, attack_inc, decay_dec, sustain, release_dec;
} env_state;

struct au_mixer {
    au_mode mode;
    bool paused;
    uint64_t ended;
    int vol[2], vol_target[2];
    int vol_tick, sound_tick;
    /* tone */
    float tone_phase[2], tone_inc[2];
    bool mono;
    uint64_t tone_left; /* frames still to play */
    /* sounds */
    side snd[AU_SOUNDS][2];
    uint32_t rng;
    bool noise_made, user_loaded;
    /* the file modes and ARRAY: a stream held by sample-and-hold */
    au_stream stream;
    bool has_stream, stream_eof;
    int16_t sbuf[2 * 512];
    size_t sbuf_n, sbuf_pos;
    uint64_t hold_acc, hold_step; /* 32.32 source frames per output frame */
    /* SAMPLE */
    int16_t *cycle[2];
    size_t cycle_n;
    uint64_t sphase[2], sinc[2]; /* 16.16 positions in the cycle */
    env_state env[2];
    /* SAMPLE above 22,050 Hz: the device's samples at srate, filtered */
    bool hires;
    double srate;
    uint64_t dev_n, out_n; /* device samples made, output frames made */
    bool dev_done;         /* the envelopes died after dev_n samples */
    int16_t hist[2][HIST];
    float lp[LP_TAB + 2];  /* the low-pass kernel, lp[0] at 0 s */
    uint16_t sine[TABLE], tri[TABLE], noise[TABLE], user[TABLE];
};

static void drop_sources(au_mixer *m);

int au_volume_curve(int level)
{
    return curve[level < 0 ? 0 : level > 100 ? 100 : level];
}

/* xorshift32: the mixer's own noise, so every run is the same. */
static uint32_t next_random(au_mixer *m)
{
    uint32_t x = m->rng;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    m->rng = x;
    return x;
}

static int random_level(au_mixer *m)
{
    return (int)(next_random(m) % 3800) + 100; /* 100..3899, as the device */
}

/* The triangle rises 0..1023 and falls to its trough at 3071 with the
 * firmware's rounding (floor going up, ceiling going down), mirrored at
 * the peak (1023) and the trough (3071). */
static int triangle(int k)
{
    if (k <= 1023)
        return CENTRE + k * 1900 / 1024;
    if (k <= 2046)
        return triangle(2046 - k);
    if (k <= 3071)
        return CENTRE - ((k - 2046) * 1900 + 1023) / 1024;
    return triangle(6142 - k);
}

/* The zeroth modified Bessel function (its power series), for the
 * Kaiser window. */
static double bessel_i0(double x)
{
    double sum = 1.0, term = 1.0;
    for (int k = 1; k < 40; k++) {
        term *= (x / (2.0 * k)) * (x / (2.0 * k));
        sum += term;
    }
    return sum;
}

/* lp[i]: the kernel at i / LP_TAB x LP_HALF seconds (any scale: the
 * filter divides by the sum of the weights it used). */
static void make_lowpass(float *lp)
{
    const double pi = 3.141592653589793;
    double i0b = bessel_i0(LP_BETA);
    for (int i = 0; i <= LP_TAB; i++) {
        double u = (double)i / LP_TAB, t = u * LP_HALF;
        double x = 2.0 * pi * LP_CUT * t;
        double sinc = i == 0 ? 1.0 : sin(x) / x;
        lp[i] = (float)(sinc * bessel_i0(LP_BETA * sqrt(1.0 - u * u)) / i0b);
    }
    lp[LP_TAB + 1] = 0.0f;
}

au_mixer *au_new(void)
{
    au_mixer *m = calloc(1, sizeof *m);
    if (!m)
        return NULL;
    const double two_pi = 6.283185307179586;
    for (int k = 0; k < TABLE; k++) {
        m->sine[k] = (uint16_t)lround(CENTRE + 1900.0 * sin(two_pi * k / TABLE));
        m->tri[k] = (uint16_t)triangle(k);
    }
    make_lowpass(m->lp);
    au_reset(m);
    return m;
}

void au_free(au_mixer *m)
{
    if (m)
        drop_sources(m);
    free(m);
}

static void sounds_off(au_mixer *m)
{
    for (int i = 0; i < AU_SOUNDS; i++)
        for (int s = 0; s < 2; s++) {
            side *d = &m->snd[i][s];
            d->wave = AU_WAVE_OFF;
            d->phase = d->inc = 0;
            d->target = d->vol;
        }
}

void au_reset(au_mixer *m)
{
    drop_sources(m);
    m->mode = AU_NOTHING;
    m->paused = false;
    m->vol[0] = m->vol[1] = m->vol_target[0] = m->vol_target[1] = 100;
    m->tone_left = 0;
    for (int i = 0; i < AU_SOUNDS; i++)
        for (int s = 0; s < 2; s++) {
            memset(&m->snd[i][s], 0, sizeof m->snd[i][s]);
            m->snd[i][s].vol = m->snd[i][s].target = 25; /* the boot value */
        }
    m->rng = 0x2545F491u;
    m->noise_made = false;
    m->user_loaded = false;
}

au_mode au_mode_of(const au_mixer *m)
{
    return m->mode;
}

bool au_paused(const au_mixer *m)
{
    return m->paused;
}

uint64_t au_ended(const au_mixer *m)
{
    return m->ended;
}

int64_t au_frames_left(const au_mixer *m)
{
    if (m->paused)
        return -1;
    if (m->mode == AU_TONE)
        return m->tone_left == TONE_FOREVER ? -1 : (int64_t)m->tone_left;
    if (m->mode == AU_NOTHING || !m->has_stream || !m->stream.frames_left ||
        m->hold_step == 0)
        return -1;
    int64_t unread = m->stream_eof ? 0 : m->stream.frames_left(m->stream.ctx);
    if (unread < 0)
        return -1;
    /* source frames left (read and unread); each output frame moves the
     * 32.32 position by hold_step, and the frame after the last one ends
     * the play */
    uint64_t r = (uint64_t)unread + (m->sbuf_n > m->sbuf_pos ? m->sbuf_n - m->sbuf_pos : 0);
    if (r == 0)
        return 0;
    uint64_t need = (r << 32) - m->hold_acc;
    return (int64_t)((need + m->hold_step - 1) / m->hold_step);
}

static void drop_sources(au_mixer *m)
{
    if (m->has_stream && m->stream.close)
        m->stream.close(m->stream.ctx);
    m->has_stream = false;
    free(m->cycle[0]);
    free(m->cycle[1]);
    m->cycle[0] = m->cycle[1] = NULL;
    m->cycle_n = 0;
}

void au_stop(au_mixer *m)
{
    drop_sources(m);
    m->mode = AU_NOTHING;
    m->paused = false;
    m->tone_left = 0;
    /* the device jumps the volume to its target when it closes the output */
    m->vol[0] = m->vol_target[0];
    m->vol[1] = m->vol_target[1];
    sounds_off(m);
}

int au_pause(au_mixer *m)
{
    if (m->paused)
        return 0;
    if (m->mode == AU_NOTHING)
        return -1;
    m->paused = true;
    return 0;
}

int au_resume(au_mixer *m)
{
    if (!m->paused)
        return -1;
    m->paused = false;
    return 0;
}

void au_volume(au_mixer *m, int left, int right)
{
    if (left >= 0)
        m->vol_target[0] = left > 100 ? 100 : left;
    if (right >= 0)
        m->vol_target[1] = right > 100 ? 100 : right;
    if (m->mode == AU_TONE && m->vol_target[0] != m->vol_target[1])
        m->mono = false;
}

/* A new mode replaces the old one: its sources go, the volume ramp
 * restarts. */
static void start_mode(au_mixer *m, au_mode mode)
{
    if (m->mode != AU_NOTHING)
        au_stop(m);
    m->mode = mode;
    m->paused = false;
    m->vol_tick = 0;
}

void au_play_stream(au_mixer *m, au_mode mode, const au_stream *s)
{
    start_mode(m, mode);
    m->stream = *s;
    m->has_stream = true;
    m->stream_eof = false;
    m->sbuf_n = m->sbuf_pos = 0;
    m->hold_acc = 0;
    double r = s->rate > 0 ? s->rate : AU_RATE;
    m->hold_step = (uint64_t)(r / AU_RATE * 4294967296.0);
}

void *au_stream_ctx(const au_mixer *m, au_mode mode)
{
    return m->mode == mode && m->has_stream ? m->stream.ctx : NULL;
}

void au_stream_jumped(au_mixer *m)
{
    m->sbuf_n = m->sbuf_pos = 0;
    m->hold_acc = 0;
    m->stream_eof = false;
}

/* PLAY ARRAY's samples, as a stream over the mixer's own copy. */
typedef struct array_src {
    int16_t *lr;
    size_t n, pos;
} array_src;

static size_t array_read(void *ctx, int16_t *lr, size_t frames)
{
    array_src *a = ctx;
    size_t k = a->n - a->pos < frames ? a->n - a->pos : frames;
    memcpy(lr, a->lr + 2 * a->pos, k * 4);
    a->pos += k;
    return k;
}

static int64_t array_left(void *ctx)
{
    const array_src *a = ctx;
    return (int64_t)(a->n - a->pos);
}

static void array_close(void *ctx)
{
    array_src *a = ctx;
    free(a->lr);
    free(a);
}

int au_play_array(au_mixer *m, const int16_t *left, const int16_t *right,
                  size_t n, double rate)
{
    array_src *a = malloc(sizeof *a);
    int16_t *lr = n ? malloc(n * 4) : NULL;
    if (!a || (n && !lr)) {
        free(a);
        free(lr);
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        lr[2 * i] = left[i];
        lr[2 * i + 1] = right[i];
    }
    a->lr = lr;
    a->n = n;
    a->pos = 0;
    au_stream s = {array_read, array_close, a, rate, NULL, array_left};
    au_play_stream(m, AU_ARRAY, &s);
    return 0;
}

/* The firmware's envelope rates for one side at per_ms samples a
 * millisecond (44 at 44.1 kHz). */
static void env_setup(env_state *e, const au_adsr *a, int per_ms)
{
    int32_t sustain = curve[a->sustain_pct < 0 ? 0 : a->sustain_pct > 100 ? 100 : a->sustain_pct];
    e->attack_inc = a->attack_ms > 0 ? (2000 << 16) / (a->attack_ms * per_ms) : (2000 << 16);
    e->decay_dec = a->decay_ms > 0 ? ((2000 - sustain) << 16) / (a->decay_ms * per_ms)
                                   : ((2000 - sustain) << 16);
    e->sustain = sustain << 16;
    e->release_dec = a->release_ms > 0 && e->sustain > 0
                         ? e->sustain / (a->release_ms * per_ms)
                         : (2000 << 16);
    if (e->attack_inc < 1)
        e->attack_inc = 1;
    if (e->decay_dec < 1 && 2000 - sustain > 0)
        e->decay_dec = 1;
    if (e->release_dec < 1 && sustain > 0)
        e->release_dec = 1;
    e->phase = ENV_ATTACK;
    e->level = 0;
}

int au_play_sample(au_mixer *m, const int16_t *left, const int16_t *right,
                   size_t n, const au_adsr env[2])
{
    if (n == 0)
        return -1;
    int16_t *c0 = malloc(n * 2), *c1 = malloc(n * 2);
    if (!c0 || !c1) {
        free(c0);
        free(c1);
        return -1;
    }
    memcpy(c0, left, n * 2);
    memcpy(c1, right, n * 2);
    start_mode(m, AU_SAMPLE);
    m->cycle[0] = c0;
    m->cycle[1] = c1;
    m->cycle_n = n;
    /* the device's rate, in float32 as the firmware computes it */
    float top = (float)(env[0].hz > env[1].hz ? env[0].hz : env[1].hz);
    float rate = (float)AU_RATE;
    if (top > rate / 2.0f)
        rate = top * 2.5f;
    m->hires = rate != (float)AU_RATE;
    m->srate = rate;
    m->dev_n = m->out_n = 0;
    m->dev_done = false;
    memset(m->hist, 0, sizeof m->hist);
    int per_ms = (int)(rate / 1000.0f);
    for (int s = 0; s < 2; s++) {
        m->sphase[s] = 0;
        m->sinc[s] = (uint64_t)((float)n * (float)env[s].hz / rate * 65536.0f);
        env_setup(&m->env[s], &env[s], per_ms < 1 ? 1 : per_ms);
    }
    return 0;
}

int au_release(au_mixer *m)
{
    if (m->mode != AU_SAMPLE)
        return -1;
    m->env[0].phase = m->env[1].phase = ENV_RELEASE;
    return 0;
}

void au_tone(au_mixer *m, double left_hz, double right_hz, int64_t duration_ms)
{
    bool playing = m->mode == AU_TONE;
    float fl = (float)left_hz, fr = (float)right_hz;
    if (duration_ms == 0) {
        if (playing)
            m->tone_left = 1000;
        return;
    }
    uint64_t frames = TONE_FOREVER;
    if (duration_ms > 0) {
        /* whole cycles of the left tone, computed in float as the device
         * does (so the count can differ from the exact value by a frame) */
        float seconds = (float)((float)duration_ms / 1000.0);
        float total = seconds * (float)AU_RATE;
        if (fl >= 10.0f) {
            float per_cycle = (float)AU_RATE / fl;
            frames = (uint64_t)((float)(uint64_t)(total / per_cycle) * per_cycle);
        } else {
            frames = (uint64_t)total;
        }
    }
    if (!playing) {
        start_mode(m, AU_TONE);
        m->tone_phase[0] = m->tone_phase[1] = 0;
    }
    m->mono = fl == fr && m->vol_target[0] == m->vol_target[1];
    m->tone_inc[0] = fl / (float)AU_RATE * 4096.0f;
    m->tone_inc[1] = fr / (float)AU_RATE * 4096.0f;
    m->tone_left = frames;
}

static const uint16_t *table_of(au_mixer *m, au_wave w)
{
    switch (w) {
    case AU_WAVE_SINE:
        return m->sine;
    case AU_WAVE_TRIANGLE:
        return m->tri;
    case AU_WAVE_PERIODIC:
        return m->noise;
    case AU_WAVE_USER:
        return m->user;
    default:
        return NULL;
    }
}

int au_sound(au_mixer *m, int n, bool left, bool right, au_wave wave,
             double hz, int volume)
{
    if (wave == AU_WAVE_USER && !m->user_loaded)
        return -1;
    if (n < 0 || n >= AU_SOUNDS)
        return 0;
    if (wave == AU_WAVE_PERIODIC && !m->noise_made) {
        for (int k = 0; k < TABLE; k++)
            m->noise[k] = (uint16_t)random_level(m);
        m->noise_made = true;
    }
    if (m->mode != AU_SOUND) {
        start_mode(m, AU_SOUND);
        m->sound_tick = 0;
    }
    int target = (volume < 0 ? 0 : volume > 25 ? 25 : volume) * 41 / 25;
    for (int s = 0; s < 2; s++) {
        if (!(s == 0 ? left : right))
            continue;
        side *d = &m->snd[n][s];
        /* [compat] the device picks the step from the wave that played
         * before: only a NOISE sound that follows NOISE takes `hz` as its
         * dwell count; after another wave it is hz/44100*4096 frames. */
        d->inc = d->wave == AU_WAVE_NOISE ? (float)hz
                                          : (float)hz / (float)AU_RATE * 4096.0f;
        if (d->wave != wave)
            d->phase = 0;
        d->target = target;
        d->wave = wave;
    }
    return 0;
}

int au_load_user(au_mixer *m, const uint16_t table[4096])
{
    if (m->user_loaded)
        return -1;
    memcpy(m->user, table, sizeof m->user);
    m->user_loaded = true;
    return 0;
}

static void step_toward(int *v, int target)
{
    if (*v < target)
        (*v)++;
    else if (*v > target)
        (*v)--;
}

/* The table's value at the side's phase, at 16-bit scale. */
static int16_t tone_raw(const au_mixer *m, int s)
{
    return (int16_t)((m->sine[(int)m->tone_phase[s]] - CENTRE) * 16);
}

/* PLAY VOLUME on a frame of the tone, file and array modes: the curve
 * moves one step every 11 frames. */
static void volume_stage(au_mixer *m, int16_t *lr, int16_t l, int16_t r)
{
    if (++m->vol_tick >= VOL_STEP_FRAMES) {
        m->vol_tick = 0;
        step_toward(&m->vol[0], m->vol_target[0]);
        step_toward(&m->vol[1], m->vol_target[1]);
    }
    lr[0] = (int16_t)(l * curve[m->vol[0]] / 2048);
    lr[1] = (int16_t)(r * curve[m->vol[1]] / 2048);
}

static void tone_frame(au_mixer *m, int16_t *lr)
{
    m->tone_left--;
    /* a mono tone reads the left phase for both sides and leaves the
     * right phase where it was, as the device does */
    volume_stage(m, lr, tone_raw(m, 0), tone_raw(m, m->mono ? 0 : 1));
    for (int s = 0; s < (m->mono ? 1 : 2); s++) {
        m->tone_phase[s] += m->tone_inc[s];
        if (m->tone_phase[s] >= 4096.0f)
            m->tone_phase[s] -= 4096.0f;
    }
}

static int side_value(au_mixer *m, side *d)
{
    if (d->wave == AU_WAVE_NOISE) {
        if (d->dwell <= 0) {
            d->dwell = (int)d->inc;
            d->level = random_level(m);
        }
        if (d->dwell)
            d->dwell--;
        return (d->level - CENTRE) * curve[d->vol] / 2000;
    }
    d->phase += d->inc;
    if (d->phase >= 4096.0f)
        d->phase -= 4096.0f;
    int k = (int)d->phase;
    int v;
    switch (d->wave) {
    case AU_WAVE_SQUARE:
        v = k > 2047 ? 3900 : 100;
        break;
    case AU_WAVE_SAW:
        v = k * 3800 / 4096 + 100;
        break;
    default:
        v = table_of(m, d->wave)[k];
        break;
    }
    return (v - CENTRE) * curve[d->vol] / 2000;
}

static void sound_frame(au_mixer *m, int16_t *lr)
{
    if (++m->sound_tick >= SOUND_STEP_FRAMES) {
        m->sound_tick = 0;
        for (int i = 0; i < AU_SOUNDS; i++)
            for (int s = 0; s < 2; s++)
                step_toward(&m->snd[i][s].vol, m->snd[i][s].target);
    }
    for (int s = 0; s < 2; s++) {
        int sum = 0;
        for (int i = 0; i < AU_SOUNDS; i++)
            if (m->snd[i][s].wave != AU_WAVE_OFF)
                sum += side_value(m, &m->snd[i][s]);
        lr[s] = (int16_t)(sum * 16);
    }
}

/* A play that ended by itself. */
static void finish(au_mixer *m)
{
    au_stop(m);
    m->ended++;
}

/* The next frame of the stream, held for 44100 / rate output frames.
 * Returns false (and makes nothing) once the stream has ended. */
static bool stream_frame(au_mixer *m, int16_t *lr)
{
    while (m->sbuf_pos >= m->sbuf_n) {
        if (m->stream_eof)
            return false;
        m->sbuf_pos -= m->sbuf_n;
        size_t want = sizeof m->sbuf / sizeof m->sbuf[0] / 2;
        if (m->stream.rate_now) {
            double r = m->stream.rate_now(m->stream.ctx);
            m->hold_step = (uint64_t)((r > 0 ? r : AU_RATE) / AU_RATE * 4294967296.0);
        }
        m->sbuf_n = m->stream.read(m->stream.ctx, m->sbuf, want);
        if (m->sbuf_n == 0) {
            m->stream_eof = true;
            return false;
        }
    }
    const int16_t *f = &m->sbuf[2 * m->sbuf_pos];
    volume_stage(m, lr, f[0], f[1]);
    m->hold_acc += m->hold_step;
    m->sbuf_pos += (size_t)(m->hold_acc >> 32);
    m->hold_acc &= 0xFFFFFFFFu;
    return true;
}

static void env_tick(env_state *e)
{
    switch (e->phase) {
    case ENV_ATTACK:
        e->level += e->attack_inc;
        if (e->level >= (2000 << 16)) {
            e->level = 2000 << 16;
            e->phase = ENV_DECAY;
        }
        break;
    case ENV_DECAY:
        e->level -= e->decay_dec;
        if (e->level <= e->sustain) {
            e->level = e->sustain;
            e->phase = e->sustain > 0 ? ENV_SUSTAIN : ENV_IDLE;
        }
        break;
    case ENV_RELEASE:
        e->level -= e->release_dec;
        if (e->level <= 0) {
            e->level = 0;
            e->phase = ENV_IDLE;
        }
        break;
    default:
        break;
    }
}

/* One sample of PLAY SAMPLE at the device's rate; false once both
 * envelopes have died (that sample is still made, as on the device). */
static bool sample_dev(au_mixer *m, int16_t v[2])
{
    uint64_t wrap = (uint64_t)m->cycle_n << 16;
    for (int s = 0; s < 2; s++) {
        size_t k = (size_t)(m->sphase[s] >> 16) % m->cycle_n;
        v[s] = (int16_t)(m->cycle[s][k] * (m->env[s].level >> 16) / 2000);
        m->sphase[s] += m->sinc[s];
        if (m->sphase[s] >= wrap)
            m->sphase[s] -= wrap;
    }
    env_tick(&m->env[0]);
    env_tick(&m->env[1]);
    return !(m->env[0].phase == ENV_IDLE && m->env[0].level <= 0 &&
             m->env[1].phase == ENV_IDLE && m->env[1].level <= 0);
}

/* Output frame out_n of a SAMPLE above 22,050 Hz: the device's samples
 * made up to this frame's time, then the low-pass centred LP_HALF
 * earlier. False once the last device sample has passed the kernel. */
static bool sample_hires(au_mixer *m, int16_t *lr)
{
    double now = (double)m->out_n * m->srate / AU_RATE; /* in device samples */
    uint64_t need = (uint64_t)floor(now) + 1;
    while (m->dev_n < need && !m->dev_done) {
        int16_t v[2];
        if (!sample_dev(m, v))
            m->dev_done = true;
        m->hist[0][m->dev_n % HIST] = v[0];
        m->hist[1][m->dev_n % HIST] = v[1];
        m->dev_n++;
    }
    double half = LP_HALF * m->srate, centre = now - half;
    double lo = ceil(centre - half);
    if (m->dev_done && lo >= (double)m->dev_n)
        return false;
    /* taps lo..hi; each one's distance from the centre in kernel-table
     * steps goes down by `scale` a tap until the centre, then up */
    int64_t k0 = (int64_t)lo, hi = (int64_t)floor(now);
    double scale = LP_TAB / half, pos = (centre - (double)k0) * scale;
    float acc0 = 0.0f, acc1 = 0.0f, wsum = 0.0f;
    for (int64_t k = k0; k <= hi; k++, pos -= scale) {
        double a = pos < 0 ? -pos : pos;
        int i = (int)a;
        if (i >= LP_TAB)
            continue;
        float f = (float)(a - i), w = m->lp[i] + (m->lp[i + 1] - m->lp[i]) * f;
        wsum += w;
        if (k < 0 || k >= (int64_t)m->dev_n)
            continue;
        size_t at = (size_t)k % HIST;
        acc0 += w * m->hist[0][at];
        acc1 += w * m->hist[1][at];
    }
    double acc[2] = {acc0, acc1};
    m->out_n++;
    int16_t v[2];
    for (int s = 0; s < 2; s++) {
        double y = wsum > 0 ? acc[s] / wsum : 0.0;
        y = y > 32767.0 ? 32767.0 : y < -32768.0 ? -32768.0 : y;
        v[s] = (int16_t)lround(y);
    }
    volume_stage(m, lr, v[0], v[1]);
    return true;
}

/* One frame of PLAY SAMPLE; false once both envelopes have died (that
 * frame is still made, as on the device). */
static bool sample_frame(au_mixer *m, int16_t *lr)
{
    if (m->hires)
        return sample_hires(m, lr);
    int16_t v[2];
    bool alive = sample_dev(m, v);
    volume_stage(m, lr, v[0], v[1]);
    return alive;
}

void au_render(au_mixer *m, int16_t *lr, size_t frames)
{
    for (size_t f = 0; f < frames; f++, lr += 2) {
        lr[0] = lr[1] = 0;
        if (m->paused)
            continue;
        switch (m->mode) {
        case AU_TONE:
            if (m->tone_left == 0) {
                au_stop(m);
                m->ended++;
                break;
            }
            tone_frame(m, lr);
            break;
        case AU_SOUND:
            sound_frame(m, lr);
            break;
        case AU_SAMPLE:
            if (!sample_frame(m, lr))
                finish(m);
            break;
        case AU_NOTHING:
            break;
        default:
            if (!stream_frame(m, lr))
                finish(m);
            break;
        }
    }
}

au_wave au_sound_wave(const au_mixer *m, int n, int lr)
{
    if (n < 0 || n >= AU_SOUNDS || lr < 0 || lr > 1)
        return AU_WAVE_OFF;
    return m->snd[n][lr].wave;
}

bool au_user_loaded(const au_mixer *m)
{
    return m->user_loaded;
}

/* `steps` ramp steps toward the target at once. */
static void ramp_by(int *v, int target, uint64_t steps)
{
    uint64_t gap = (uint64_t)(*v < target ? target - *v : *v - target);
    if (steps >= gap)
        *v = target;
    else
        *v += *v < target ? (int)steps : -(int)steps;
}

static float advance_phase(float phase, float inc, uint64_t frames)
{
    return (float)fmod((double)phase + (double)inc * (double)frames, 4096.0);
}

void au_skip(au_mixer *m, uint64_t frames)
{
    if (frames == 0 || m->paused)
        return;
    if (m->mode == AU_TONE) {
        if (frames > m->tone_left) {
            au_stop(m);
            m->ended++;
            return;
        }
        m->tone_left -= frames;
        uint64_t steps = (m->vol_tick + frames) / VOL_STEP_FRAMES;
        m->vol_tick = (int)((m->vol_tick + frames) % VOL_STEP_FRAMES);
        for (int s = 0; s < 2; s++) {
            ramp_by(&m->vol[s], m->vol_target[s], steps);
            if (s == 0 || !m->mono)
                m->tone_phase[s] = advance_phase(m->tone_phase[s], m->tone_inc[s], frames);
        }
    } else if (m->mode != AU_SOUND && m->mode != AU_NOTHING) {
        /* a play whose end is known and falls inside the skip just ends
         * (nothing of it needs making: the interrupt posted for that end
         * finds the output free however long the file) */
        int64_t to_end = au_frames_left(m);
        if (to_end >= 0 && (uint64_t)to_end < frames) {
            finish(m);
            return;
        }
        /* files, arrays and samples are made and dropped, so their ends
         * come on time. A play that will end (a file, an array) is made
         * all through the skip, so its posted end stays true; one that
         * may never end (a looping MOD, a held SAMPLE) at most a minute a
         * skip, the rest unplayed (bounded work for an hour's PAUSE) */
        int16_t scratch[2 * 1024];
        uint64_t cap = (uint64_t)AU_RATE * 60;
        uint64_t left = to_end >= 0 || frames < cap ? frames : cap;
        while (left > 0 && m->mode != AU_NOTHING) {
            size_t k = left > 1024 ? 1024 : (size_t)left;
            au_render(m, scratch, k);
            left -= k;
        }
    } else if (m->mode == AU_SOUND) {
        uint64_t steps = (m->sound_tick + frames) / SOUND_STEP_FRAMES;
        m->sound_tick = (int)((m->sound_tick + frames) % SOUND_STEP_FRAMES);
        for (int i = 0; i < AU_SOUNDS; i++)
            for (int s = 0; s < 2; s++) {
                side *d = &m->snd[i][s];
                ramp_by(&d->vol, d->target, steps);
                if (d->wave == AU_WAVE_NOISE)
                    d->dwell = 0;
                else if (d->wave != AU_WAVE_OFF)
                    d->phase = advance_phase(d->phase, d->inc, frames);
            }
    }
}
