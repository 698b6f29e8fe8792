/* The headless platform: a virtual clock (PAUSE, frame waits and 5 us a
 * statement), the key script, the frame rules (a COPY to N, or the end of
 * a 1/60 s tick in which N was drawn on) and PNG/GIF capture. */
#define _POSIX_C_SOURCE 200809L
#include "plat_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gif_out.h"
#include "keyscript.h"
#include "out_file.h"
#include "png_out.h"
#include "wav_out.h"

/* The clock counts thirds of a microsecond, so a 1/60 s tick (16 666.67
 * us) is a whole number and no rounding ever drifts. */
#define T_PER_MS 3000
#define T_PER_TICK 50000   /* 1e6 / 60 * 3 */
#define T_PER_STMT 15      /* 5 us */
#define T_PER_CS 30000     /* GIF's 1/100 s */
#define T_MAX (INT64_MAX / 4)

typedef struct held_key {
    int id;
    long release; /* tick at which it is let go */
} held_key;

typedef struct headless {
    int64_t explicit_t; /* from PAUSE and frame waits */
    plat_count_fn stmts;
    void *stmts_ctx;
    uint64_t stmt0;
    int64_t tick_done;  /* ticks [0, tick_done) have ended */
    plat_key_script script;
    size_t next_event;
    held_key holds[PLAT_HELD_MAX];
    int nholds;
    /* gamepad buttons of the script still held: pad, bit, release tick */
    struct { int pad, bit; long release; } pad_holds[64];
    int npad_holds;
    long max_frames;
    int64_t max_t;      /* --seconds as clock units, 0 = no limit */
    char *shot;
    int shot_scale;
    plat_gif *gif;
    uint8_t *frame;     /* last presented frame (4 bpp, or 0xRRGGBB words
                           when frame_deep: the 8- and 16-bit modes) */
    size_t frame_cap;
    bool frame_deep;
    int fw, fh;
    bool has_frame;
    int64_t last_frame_t;
    plat_wav *wav;       /* --record-audio, or NULL */
    uint64_t audio_done; /* audio frames [0, audio_done) have been made */
    uint64_t wav_room;   /* frames the WAV can still take (4 GB limit) */
} headless;

static headless *H(plat *p)
{
    return p->impl;
}

static int64_t now_t(plat *p)
{
    headless *h = H(p);
    uint64_t n = h->stmts ? h->stmts(h->stmts_ctx) - h->stmt0 : 0;
    if (n > (uint64_t)(T_MAX / T_PER_STMT))
        n = (uint64_t)(T_MAX / T_PER_STMT);
    int64_t t = h->explicit_t + (int64_t)n * T_PER_STMT;
    return t > T_MAX ? T_MAX : t;
}

static int64_t cs_of(int64_t t)
{
    return (t + T_PER_CS / 2) / T_PER_CS;
}

/* Copies what the screen shows into h->frame; false when out of memory
 * (the previous frame is kept). */
static bool grab(plat *p)
{
    headless *h = H(p);
    bool deep = gfx_deep(p->gfx);
    size_t need = deep ? (size_t)p->gfx->hres * (size_t)p->gfx->vres * 4
                       : gfx_composite_bytes(p->gfx);
    if (need > h->frame_cap) {
        uint8_t *f = realloc(h->frame, need);
        if (!f)
            return false;
        h->frame = f;
        h->frame_cap = need;
    }
    if (deep)
        gfx_composite_rgb(p->gfx, plat_palette_display, (uint32_t *)(void *)h->frame);
    else
        gfx_composite(p->gfx, h->frame);
    h->frame_deep = deep;
    h->fw = p->gfx->hres;
    h->fh = p->gfx->vres;
    return true;
}

/* Takes the current display as a presented frame at time t. */
static void present(plat *p, int64_t t)
{
    headless *h = H(p);
    if (p->stop == PLAT_STOP_FRAMES)
        return; /* the requested frames are complete */
    /* with nothing recording frames, a present only counts (a copy of the
     * whole screen costs ~10 M instructions at 640 x 480) */
    if ((h->gif || h->shot) && !grab(p))
        return; /* keeps the previous frame; nothing else to do */
    h->has_frame = true;
    h->last_frame_t = t;
    if (h->gif && h->frame_deep)
        plat_gif_frame_rgb(h->gif, (const uint32_t *)(void *)h->frame, h->fw, h->fh, cs_of(t));
    else if (h->gif)
        plat_gif_frame(h->gif, h->frame, h->fw, h->fh, h->fw / 2, cs_of(t));
    p->frames++;
    if (h->max_frames > 0 && p->frames >= h->max_frames)
        p->stop = PLAT_STOP_FRAMES;
}

/* Audio frames in [0, t): frame k starts at k / PLAT_AUDIO_RATE s. */
static uint64_t audio_frames_at(int64_t t)
{
    /* t * 44100 / 3e6 = t * 147 / 10000, split so it cannot overflow */
    return (uint64_t)(t / 10000) * 147 + (uint64_t)(t % 10000) * 147 / 10000;
}

/* Makes the audio frames up to time t: into the WAV while it has room,
 * otherwise only advanced (the source's NULL buffer), which costs nothing
 * per frame, so a long PAUSE stays instant. */
static void audio_to(plat *p, int64_t t)
{
    headless *h = H(p);
    uint64_t want = audio_frames_at(t);
    if (want <= h->audio_done)
        return;
    uint64_t n = want - h->audio_done;
    h->audio_done = want;
    uint64_t rec = h->wav ? (n < h->wav_room ? n : h->wav_room) : 0;
    int16_t buf[2 * 1024];
    for (uint64_t left = rec; left > 0;) {
        size_t k = left > 1024 ? 1024 : (size_t)left;
        if (p->audio_fn)
            p->audio_fn(p->audio_ctx, buf, k);
        else
            memset(buf, 0, k * 4);
        plat_wav_write(h->wav, buf, k);
        left -= k;
    }
    h->wav_room -= rec;
    if (n > rec && p->audio_fn)
        p->audio_fn(p->audio_ctx, NULL, (size_t)(n - rec));
}

static void pad_plug(plat_pad *pd, bool on)
{
    memset(pd, 0, sizeof *pd);
    if (on) {
        pd->connected = true;
        pd->type = PLAT_PAD_TYPE;
        pd->lx = pd->ly = pd->rx = pd->ry = 128;
    }
}

/* A pad or mouse button of the key script held until ev's tick + hold (a
 * press while it is held extends the hold); at most 64 holds at once. */
static void hold_button(headless *h, const plat_key_event *ev)
{
    for (int i = 0; i < h->npad_holds; i++)
        if (h->pad_holds[i].pad == ev->pad && h->pad_holds[i].bit == ev->pad_what) {
            if (h->pad_holds[i].release < ev->tick + ev->hold)
                h->pad_holds[i].release = ev->tick + ev->hold;
            return;
        }
    if (h->npad_holds < 64) {
        h->pad_holds[h->npad_holds].pad = ev->pad;
        h->pad_holds[h->npad_holds].bit = ev->pad_what;
        h->pad_holds[h->npad_holds].release = ev->tick + ev->hold;
        h->npad_holds++;
    }
}

/* A gamepad item of the key script takes effect. */
static void pad_event(plat *p, const plat_key_event *ev)
{
    headless *h = H(p);
    plat_pad *pd = &p->pads[ev->pad];
    switch (ev->pad_kind) {
    case PLAT_PAD_ON:
    case PLAT_PAD_OFF:
        pad_plug(pd, ev->pad_kind == PLAT_PAD_ON);
        for (int i = 0; i < h->npad_holds;)
            if (h->pad_holds[i].pad == ev->pad)
                h->pad_holds[i] = h->pad_holds[--h->npad_holds];
            else
                i++;
        break;
    case PLAT_PAD_AXIS: {
        int *ax[6] = {&pd->lx, &pd->ly, &pd->rx, &pd->ry, &pd->l, &pd->r};
        if (pd->connected)
            *ax[ev->pad_what] = ev->pad_value;
        break;
    }
    default:
        if (!pd->connected)
            break;
        pd->buttons |= 1u << ev->pad_what;
        hold_button(h, ev);
    }
}

/* A mouse item of the key script takes effect (buttons held as a pad's,
 * in pad_holds with pad PLAT_EV_MOUSE). */
static void mouse_event(plat *p, const plat_key_event *ev)
{
    headless *h = H(p);
    plat_mouse *m = &p->mouse;
    if (ev->pad_kind == PLAT_PAD_AXIS) {
        if (ev->pad_what == 0)
            m->x = ev->pad_value;
        else if (ev->pad_what == 1)
            m->y = ev->pad_value;
        else
            m->wheel += ev->pad_value;
        return;
    }
    m->buttons |= 1u << ev->pad_what;
    hold_button(h, ev);
}

/* Brings frames, audio and keys up to the clock. */
static void sync(plat *p)
{
    headless *h = H(p);
    int64_t t = now_t(p);
    audio_to(p, t);
    int64_t tick_now = t / T_PER_TICK;
    if (h->tick_done < tick_now) {
        /* Only the first boundary crossed can follow drawing: nothing ran
         * between the later ones. */
        if (gfx_take_n_drawn(p->gfx))
            present(p, (h->tick_done + 1) * T_PER_TICK);
        h->tick_done = tick_now;
    }
    while (h->next_event < h->script.count &&
           h->script.events[h->next_event].tick <= tick_now) {
        const plat_key_event *ev = &h->script.events[h->next_event];
        int id = (int)h->next_event++;
        if (ev->pad == PLAT_EV_MOUSE) {
            mouse_event(p, ev);
            continue;
        }
        if (ev->pad) {
            pad_event(p, ev);
            continue;
        }
        if (plat_key_breaks(p, ev->code))
            continue; /* OPTION BREAK's key (Ctrl-C: the key script's CTRL-C) */
        plat_keys_push(&p->keys, ev->code);
        if (ev->hold > 0 && h->nholds < PLAT_HELD_MAX) {
            plat_keys_press(&p->keys, id, ev->code);
            h->holds[h->nholds].id = id;
            h->holds[h->nholds].release = ev->tick + ev->hold;
            h->nholds++;
        }
    }
    for (int i = 0; i < h->npad_holds;) {
        if (h->pad_holds[i].release <= tick_now) {
            unsigned *bits = h->pad_holds[i].pad == PLAT_EV_MOUSE
                                 ? &p->mouse.buttons
                                 : &p->pads[h->pad_holds[i].pad].buttons;
            *bits &= ~(1u << h->pad_holds[i].bit);
            h->pad_holds[i] = h->pad_holds[--h->npad_holds];
        } else {
            i++;
        }
    }
    for (int i = 0; i < h->nholds;) {
        if (h->holds[i].release <= tick_now) {
            plat_keys_release(&p->keys, h->holds[i].id);
            h->holds[i] = h->holds[--h->nholds];
        } else {
            i++;
        }
    }
    if (plat_sigint_seen() && p->stop == PLAT_RUNNING)
        p->stop = PLAT_STOP_BREAK;
    if (h->max_t > 0 && t >= h->max_t && p->stop == PLAT_RUNNING)
        p->stop = PLAT_STOP_TIME;
}

static double hl_now_ms(plat *p)
{
    sync(p);
    return (double)now_t(p) / T_PER_MS;
}

static void hl_pause(plat *p, double ms)
{
    headless *h = H(p);
    double t = ms * T_PER_MS;
    int64_t add = t >= (double)T_MAX ? T_MAX : (int64_t)llround(t);
    h->explicit_t = h->explicit_t > T_MAX - add ? T_MAX : h->explicit_t + add;
    sync(p);
}

static void hl_poll(plat *p)
{
    sync(p);
}

static void hl_frame_wait(plat *p)
{
    headless *h = H(p);
    int64_t t = now_t(p);
    int64_t next = (t / T_PER_TICK + 1) * T_PER_TICK;
    if (next <= T_MAX)
        h->explicit_t += next - t;
    sync(p);
}

static void hl_copy_to_n(plat *p)
{
    /* The copy is this frame: a tick that ends now must not present the
     * same picture a second time. */
    gfx_take_n_drawn(p->gfx);
    sync(p);
    present(p, now_t(p));
}

static int hl_finish(plat *p, char *err, size_t err_len)
{
    headless *h = H(p);
    sync(p);
    int rc = 0;
    if (h->gif) {
        int64_t end = now_t(p);
        if (h->has_frame && end < h->last_frame_t + T_PER_TICK)
            end = h->last_frame_t + T_PER_TICK; /* the last frame shows a tick */
        rc = plat_gif_close(h->gif, cs_of(end), err, err_len);
        h->gif = NULL;
    }
    if (h->wav) {
        int wrc = plat_wav_close(h->wav, rc == 0 ? err : NULL, err_len);
        h->wav = NULL;
        if (rc == 0)
            rc = wrc;
    }
    if (h->shot && rc == 0) {
        if (!h->has_frame && !grab(p)) { /* nothing presented: what the screen shows */
            plat_say(err, err_len, "cannot write %s: out of memory", h->shot);
            return -1;
        }
        if (h->frame_deep)
            rc = plat_png_write_rgb(h->shot, (const uint32_t *)(void *)h->frame,
                                    h->fw, h->fh, h->shot_scale, err, err_len);
        else
            rc = plat_png_write_4bpp(h->shot, h->frame, h->fw, h->fh, h->fw / 2,
                                     plat_palette_display, h->shot_scale, err,
                                     err_len);
    }
    return rc;
}

static void hl_destroy(plat *p)
{
    headless *h = H(p);
    plat_gif_abort(h->gif);
    plat_wav_abort(h->wav);
    plat_key_script_free(&h->script);
    free(h->shot);
    free(h->frame);
    free(h);
}

static void hl_sync_keys(plat *p)
{
    sync(p);
}

static bool hl_keys_to_come(plat *p)
{
    headless *h = H(p);
    return h->next_event < h->script.count;
}

/* A change of the audio state takes effect at the clock's present: the
 * frames before it are made with the state they had. */
static void hl_audio_lock(plat *p)
{
    audio_to(p, now_t(p));
}

static const plat_ops headless_ops = {
    hl_now_ms, hl_pause, hl_poll, hl_frame_wait, hl_copy_to_n, hl_sync_keys,
    hl_keys_to_come, hl_finish, hl_destroy, NULL, hl_audio_lock, NULL,
};

int plat_headless_open(plat *p, const plat_config *cfg, char *err,
                       size_t err_len)
{
    headless *h = calloc(1, sizeof *h);
    if (!h) {
        plat_say(err, err_len, "out of memory");
        return -1;
    }
    if (plat_key_script_parse(cfg->keys, &h->script, err, err_len) != 0) {
        free(h);
        return -1;
    }
    /* a pad the script names is plugged in from the start */
    for (size_t i = 0; i < h->script.count; i++)
        if (h->script.events[i].pad == PLAT_EV_MOUSE)
            p->mouse.connected = true; /* so is a mouse */
        else if (h->script.events[i].pad)
            pad_plug(&p->pads[h->script.events[i].pad], true);
    h->stmts = cfg->statements;
    h->stmts_ctx = cfg->statements_ctx;
    h->stmt0 = h->stmts ? h->stmts(h->stmts_ctx) : 0;
    h->max_frames = cfg->max_frames;
    if (cfg->max_seconds > 0)
        h->max_t = cfg->max_seconds * 1000.0 * T_PER_MS >= (double)T_MAX
                       ? T_MAX
                       : (int64_t)llround(cfg->max_seconds * 1000.0 * T_PER_MS);
    h->shot_scale = cfg->screenshot_scale > 0 ? cfg->screenshot_scale : 1;
    if (cfg->screenshot) {
        if (plat_out_probe(cfg->screenshot, err, err_len) != 0)
            goto fail;
        h->shot = malloc(strlen(cfg->screenshot) + 1);
        if (!h->shot) {
            plat_say(err, err_len, "out of memory");
            goto fail;
        }
        strcpy(h->shot, cfg->screenshot);
    }
    if (cfg->record) {
        h->gif = plat_gif_open(cfg->record, cfg->scale > 0 ? cfg->scale : 1,
                               err, err_len);
        if (!h->gif)
            goto fail;
    }
    if (cfg->record_audio) {
        h->wav = plat_wav_open(cfg->record_audio, PLAT_AUDIO_RATE, err, err_len);
        if (!h->wav)
            goto fail;
        h->wav_room = (0xFFFFFFFFu - 36) / 4;
    }
    p->impl = h;
    p->ops = &headless_ops;
    return 0;
fail:
    plat_gif_abort(h->gif);
    plat_key_script_free(&h->script);
    free(h->shot);
    free(h);
    return -1;
}
