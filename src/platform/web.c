/* The browser platform (the emscripten build, make web): the page's canvas
 * shows N (composited with L and T), the page's key events feed the key
 * queue and the held list, the clock is performance.now(), and every wait
 * gives the browser its main thread back.
 *
 * The interpreter runs on the page's main thread and is suspended with
 * Asyncify (see docs/web.md for why not a Worker): plat_poll, which the
 * interpreter calls every BAS_POLL_INTERVAL statements, yields to the
 * browser once SLICE_MS of running have passed, so a program that never
 * waits (DO : LOOP) still lets the page draw, take keys and press Stop.
 * PAUSE and the frame waits yield until their time (requestAnimationFrame
 * paces the frame waits at the device's 60 Hz).
 *
 * The page's side is the object Module.raymite (src/web/page/raymite.js):
 * present(), events (a queue this file drains), yieldNow(), nextFrame(),
 * sleep(). */
#include "plat_internal.h"

#include <emscripten.h>
#include <stdlib.h>
#include <string.h>

#include "png_out.h" /* plat_palette_display */

#define FRAME_MS (1000.0 / 60.0)
/* Running time between two yields to the browser: short enough that key
 * events and the Stop button are handled within a frame, long enough that
 * the cost of a yield (an Asyncify unwind and rewind of a few frames and a
 * task switch, a small fraction of a millisecond) stays small. */
#define SLICE_MS 8.0
/* A frame wait accepts a refresh this much early (rAF timestamps jitter). */
#define FRAME_SLACK_MS 4.0

/* Audio: the mixer's frames are made on this thread as the page clock
 * passes them, AUDIO_LEAD_MS ahead, and queued into Web Audio; between two
 * makings at most AUDIO_CHUNK frames (a longer gap is skipped, silently). */
#define AUDIO_LEAD_MS 100.0
#define AUDIO_EVERY_MS 10.0
#define AUDIO_CHUNK 8192

/* Event kinds in the page's queue: {kind, code, held, id, bits}. */
enum { EV_KEY_DOWN = 1, EV_KEY_UP = 2, EV_STOP = 3 };

typedef struct webplat {
    double t0;
    double last_yield;  /* when the running slice began */
    double last_show;   /* when the canvas was last drawn */
    double next_show;   /* the next 60 Hz boundary for a refresh */
    double next_wake;   /* the 60 Hz grid point the next frame wait aims at */
    bool pending;       /* N changed (COPY) since the canvas was drawn */
    bool reads_keys;    /* the program has read the keyboard */
    long max_frames;    /* stop after this many frames (0: never) */
    uint8_t *frame;     /* composited 4 bpp display */
    size_t frame_cap;
    uint32_t *rgba;     /* the frame in display colours, canvas order */
    size_t rgba_cap;
    bool audio_on;      /* a source is set and its clock runs */
    double audio_t0;    /* page clock when the audio source was set */
    uint64_t audio_done; /* frames made since then */
    double last_audio;  /* when audio was last made */
    int16_t audio_buf[2 * AUDIO_CHUNK];
} webplat;

/* ---- the page's side ---------------------------------------------------- */

EM_JS(double, js_now, (void), { return performance.now(); });

EM_JS(void, js_present, (const uint32_t *rgba, int w, int h, double frames), {
    Module.raymite.present(rgba, w, h, frames);
});

/* Takes the oldest page event into ev[0..4]; 0 when there is none. */
EM_JS(int, js_event, (int *ev), {
    var q = Module.raymite.events;
    if (!q.length)
        return 0;
    var e = q.shift();
    for (var i = 0; i < 5; i++)
        HEAP32[(ev >> 2) + i] = e[i] | 0;
    return 1;
});

EM_JS(void, js_clear_events, (void), { Module.raymite.events.length = 0; });

#ifndef RAYMITE_WEB_BLOCKING
/* A zero-delay task switch: the browser handles input and draws. */
EM_ASYNC_JS(void, js_yield, (void), { await Module.raymite.yieldNow(); });

/* Until the next requestAnimationFrame (or an event that stops). */
EM_ASYNC_JS(void, js_next_frame, (void), { await Module.raymite.nextFrame(); });

/* ms milliseconds, cut short by a Stop. */
EM_ASYNC_JS(void, js_sleep, (double ms), { await Module.raymite.sleep(ms); });
#else
/* The measuring build without Asyncify (-DRAYMITE_WEB_ASYNCIFY=OFF, see
 * docs/web.md): what a Worker would run. Nothing yields; PAUSE spins. */
static void js_yield(void) {}
static void js_next_frame(void) {}
static void js_sleep(double ms) { (void)ms; }
#endif

/* Queues frames (left, right interleaved) after those queued before;
 * returns 0 when the page has no running audio (they are dropped). */
EM_JS(int, js_audio_play, (const int16_t *lr, int frames, int rate), {
    return Module.raymite.audioPlay(lr, frames, rate);
});

/* ---- presentation -------------------------------------------------------- */

static webplat *WP(plat *p)
{
    return p->impl;
}

static void audio_pump(plat *p);

static double now_ms(const webplat *w)
{
    return js_now() - w->t0;
}

/* Draws the display on the canvas now. */
static void show(plat *p)
{
    webplat *w = WP(p);
    int dw = p->gfx->hres, dh = p->gfx->vres;
    size_t need = gfx_composite_bytes(p->gfx);
    size_t px = (size_t)dw * (size_t)dh;
    if (need > w->frame_cap) {
        uint8_t *f = realloc(w->frame, need);
        if (!f)
            return;
        w->frame = f;
        w->frame_cap = need;
    }
    if (px > w->rgba_cap) {
        uint32_t *a = realloc(w->rgba, px * sizeof *a);
        if (!a)
            return;
        w->rgba = a;
        w->rgba_cap = px;
    }
    if (gfx_deep(p->gfx)) { /* ImageData bytes: R, G, B, A */
        gfx_composite_rgb(p->gfx, plat_palette_display, w->rgba);
        for (size_t i = 0; i < px; i++) {
            uint32_t c = w->rgba[i];
            w->rgba[i] = 0xFF000000u | (c & 0xFF) << 16 | (c & 0xFF00) | (c >> 16 & 0xFF);
        }
        js_present(w->rgba, dw, dh, (double)p->frames);
        w->pending = false;
        w->last_show = now_ms(w);
        return;
    }
    gfx_composite(p->gfx, w->frame);
    uint32_t lut[16];
    for (int i = 0; i < 16; i++) { /* ImageData bytes: R, G, B, A */
        const uint8_t *c = plat_palette_display[i];
        lut[i] = 0xFF000000u | (uint32_t)c[2] << 16 | (uint32_t)c[1] << 8 | c[0];
    }
    for (int y = 0; y < dh; y++) {
        const uint8_t *row = w->frame + (size_t)y * (size_t)(dw / 2);
        uint32_t *out = w->rgba + (size_t)y * (size_t)dw;
        for (int x = 0; x < dw; x++)
            out[x] = lut[(x & 1) ? row[x / 2] >> 4 : row[x / 2] & 15];
    }
    js_present(w->rgba, dw, dh, (double)p->frames);
    w->pending = false;
    w->last_show = now_ms(w);
}

/* One more presented frame; the frame limit ends the run there, showing
 * exactly that frame. */
static void count_frame(plat *p)
{
    webplat *w = WP(p);
    p->frames++;
    if (w->max_frames > 0 && p->frames >= w->max_frames &&
        p->stop == PLAT_RUNNING) {
        p->stop = PLAT_STOP_FRAMES;
        show(p);
    }
}

/* A 60 Hz refresh when one is due: a frame when N was drawn on directly
 * (as the window counts them), and the latest COPY shown. */
static void refresh(plat *p)
{
    webplat *w = WP(p);
    audio_pump(p);
    double t = now_ms(w);
    if (t < w->next_show || p->stop == PLAT_STOP_FRAMES)
        return;
    w->next_show = (double)((long long)(t / FRAME_MS) + 1) * FRAME_MS;
    if (gfx_take_n_drawn(p->gfx)) {
        count_frame(p);
        if (p->stop == PLAT_STOP_FRAMES)
            return; /* shown by count_frame */
        w->pending = true;
    }
    if (w->pending)
        show(p);
}

/* ---- audio ---------------------------------------------------------------- */

/* Makes the mixer's frames up to AUDIO_LEAD_MS past the page clock and
 * hands them to Web Audio. */
static void audio_pump(plat *p)
{
    webplat *w = WP(p);
    if (!p->audio_fn || !w->audio_on)
        return;
    double t = now_ms(w);
    if (t - w->last_audio < AUDIO_EVERY_MS)
        return;
    w->last_audio = t;
    uint64_t want = (uint64_t)((t - w->audio_t0 + AUDIO_LEAD_MS) *
                               (PLAT_AUDIO_RATE / 1000.0));
    if (want <= w->audio_done)
        return;
    uint64_t n = want - w->audio_done;
    w->audio_done = want;
    if (n > AUDIO_CHUNK) { /* a long stall: those frames are in the past */
        p->audio_fn(p->audio_ctx, NULL, (size_t)(n - AUDIO_CHUNK));
        n = AUDIO_CHUNK;
    }
    p->audio_fn(p->audio_ctx, w->audio_buf, (size_t)n);
    js_audio_play(w->audio_buf, (int)n, PLAT_AUDIO_RATE);
}

/* Before a PLAY changes the mixer: a stall (the browser decoding a file
 * for PLAY WAV, a long statement) has left the mixer behind the page
 * clock; those frames are in the past and are skipped now, so the new
 * play starts at the present instead of losing its start to the next
 * pump's skip. */
static void web_audio_lock(plat *p)
{
    webplat *w = WP(p);
    if (!p->audio_fn || !w->audio_on)
        return;
    uint64_t want = (uint64_t)((now_ms(w) - w->audio_t0) * (PLAT_AUDIO_RATE / 1000.0));
    if (want > w->audio_done + AUDIO_CHUNK) {
        p->audio_fn(p->audio_ctx, NULL, (size_t)(want - w->audio_done));
        w->audio_done = want;
    }
}

static void web_audio_source(plat *p)
{
    webplat *w = WP(p);
    if (!p->audio_fn) {
        w->audio_on = false;
        return;
    }
    if (!w->audio_on) { /* the page clock's present is the mixer's 0 */
        w->audio_on = true;
        w->audio_t0 = now_ms(w);
        w->audio_done = 0;
        w->last_audio = -AUDIO_EVERY_MS;
        audio_pump(p);
    }
}

/* ---- keys and stop ------------------------------------------------------- */

static void pump(plat *p)
{
    webplat *w = WP(p);
    int ev[5];
    while (js_event(ev)) {
        switch (ev[0]) {
        case EV_KEY_DOWN:
            p->keys.modifiers = ev[4] & 255;
            p->keys.locks = (ev[4] >> 8) & 7;
            if (ev[1] == 27 && !w->reads_keys) {
                /* Esc stops a program that does not read the keyboard (a
                 * program that does gets code 27, as on the device) */
                p->stop = PLAT_STOP_BREAK;
                break;
            }
            if (ev[1] && plat_key_breaks(p, ev[1]))
                break;
            if (ev[1])
                plat_keys_push(&p->keys, ev[1]);
            if (ev[2] && !(ev[4] & 0x10000)) /* not an auto-repeat */
                plat_keys_press(&p->keys, ev[3], ev[2]);
            break;
        case EV_KEY_UP:
            p->keys.modifiers = ev[4] & 255;
            plat_keys_release(&p->keys, ev[3]);
            break;
        case EV_STOP:
            p->stop = PLAT_STOP_BREAK;
            break;
        default:
            break;
        }
    }
    if (p->stop == PLAT_STOP_BREAK)
        plat_keys_flush(&p->keys);
}

/* ---- the operations ------------------------------------------------------ */

static double web_now_ms(plat *p)
{
    return now_ms(WP(p));
}

/* Gives the browser its thread until `until` (page clock, ms), refreshing
 * at 60 Hz meanwhile; returns early on a stop. */
static void wait_until(plat *p, double until)
{
    webplat *w = WP(p);
    for (;;) {
        pump(p);
        refresh(p);
        if (p->stop != PLAT_RUNNING)
            break;
        double left = until - now_ms(w);
        if (left <= 0)
            break;
        if (left > FRAME_MS)
            js_next_frame();
        else
            js_sleep(left);
    }
    w->last_yield = now_ms(w);
}

static void web_pause(plat *p, double ms)
{
    webplat *w = WP(p);
    if (ms <= 0)
        return;
    wait_until(p, now_ms(w) + ms);
}

static void web_poll(plat *p)
{
    webplat *w = WP(p);
    pump(p);
    refresh(p);
    if (now_ms(w) - w->last_yield >= SLICE_MS) {
        js_yield();
        w->last_yield = now_ms(w);
        pump(p);
    }
}

/* The first requestAnimationFrame at or after the next point of a 60 Hz
 * grid (less a slack for the timestamps' jitter): on a 60 Hz display every
 * refresh, on a faster one every second or so. A program that fell more
 * than a period behind restarts the grid at the present. */
static void web_frame_wait(plat *p)
{
    webplat *w = WP(p);
    double t = now_ms(w);
    double target = w->next_wake;
    if (target < t - FRAME_MS || target > t + 2 * FRAME_MS)
        target = t;
    do {
        pump(p);
        if (p->stop != PLAT_RUNNING)
            break;
        js_next_frame();
    } while (now_ms(w) < target - FRAME_SLACK_MS);
    w->next_wake = target + FRAME_MS;
    w->last_yield = now_ms(w);
    pump(p);
    refresh(p);
}

static void web_copy_to_n(plat *p)
{
    webplat *w = WP(p);
    gfx_take_n_drawn(p->gfx); /* this copy is the frame */
    count_frame(p);
    if (p->stop == PLAT_STOP_FRAMES)
        return;
    /* drawn at once, unless copies come faster than the display shows
     * them: then the next refresh draws the latest */
    if (now_ms(w) - w->last_show >= FRAME_MS / 2)
        show(p);
    else
        w->pending = true;
}

static void web_sync_keys(plat *p)
{
    WP(p)->reads_keys = true;
    pump(p);
}

static int web_finish(plat *p, char *err, size_t err_len)
{
    (void)err;
    (void)err_len;
    webplat *w = WP(p);
    if (p->stop != PLAT_STOP_FRAMES && (w->pending || gfx_take_n_drawn(p->gfx)))
        show(p); /* the end of the program is on the screen */
    return 0;
}

static void web_destroy(plat *p)
{
    webplat *w = WP(p);
    free(w->frame);
    free(w->rgba);
    free(w);
}

static const plat_ops web_ops = {
    .now_ms = web_now_ms,
    .pause = web_pause,
    .poll = web_poll,
    .frame_wait = web_frame_wait,
    .copy_to_n = web_copy_to_n,
    .sync_keys = web_sync_keys,
    .finish = web_finish,
    .destroy = web_destroy,
    .audio_source = web_audio_source,
    .audio_lock = web_audio_lock,
};

bool plat_display_available(void)
{
    return true;
}

int plat_web_open(plat *p, const plat_config *cfg, char *err, size_t err_len)
{
    webplat *w = calloc(1, sizeof *w);
    if (!w) {
        plat_say(err, err_len, "out of memory");
        return -1;
    }
    w->t0 = js_now();
    w->max_frames = cfg->max_frames;
    w->next_wake = 0;
    p->impl = w;
    p->ops = &web_ops;
    js_clear_events();
    show(p); /* the boot screen */
    return 0;
}
