/* The window platform over SDL2: shows N (composited with L and T) scaled
 * by an integer factor and letterboxed, refreshes at 60 Hz, real-time
 * clock, keyboard to the key queue and held list, F12 screenshots. The
 * only code that calls SDL. */
#define _POSIX_C_SOURCE 200809L
#include "plat_internal.h"

#include <SDL.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "png_out.h"

#define FRAME_US (1000000.0 / 60.0)

typedef struct window {
    SDL_Window *win;
    SDL_Renderer *ren;
    SDL_Texture *tex;
    int tex_w, tex_h;
    int scale;
    bool user_sized;   /* the user resized: keep their size on MODE */
    struct timespec t0;
    double next_frame_us;
    uint8_t *frame;    /* composited 4 bpp display */
    size_t frame_cap;
    uint32_t *argb;    /* the frame in display colours */
    size_t argb_cap;
    int shots;         /* last screenshot number tried */
    SDL_AudioDeviceID audio; /* 0: no device (silent) */
    bool audio_tried;
    bool pads_on;            /* SDL's game controller subsystem started */
    SDL_GameController *pad[PLAT_PADS + 1]; /* by HID channel */
    SDL_Rect pic;            /* where present() put the picture (output pixels) */
} window;

static window *W(plat *p)
{
    return p->impl;
}

static double now_us(const window *w)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - w->t0.tv_sec) * 1e6 +
           (double)(t.tv_nsec - w->t0.tv_nsec) / 1e3;
}

/* SDL's drivers that open no window anybody sees. */
static bool invisible_driver(const char *drv)
{
    return !drv || strcmp(drv, "dummy") == 0 || strcmp(drv, "offscreen") == 0;
}

/* Which display the environment names, on Unix desktops; elsewhere SDL
 * is left to find one. */
typedef enum { NAMED_NONE, NAMED_X11, NAMED_OTHER } display_named;

static display_named named_display(void)
{
#if defined(__unix__) && !defined(__APPLE__)
    if (getenv("SDL_VIDEODRIVER") || getenv("WAYLAND_DISPLAY"))
        return NAMED_OTHER;
    return getenv("DISPLAY") ? NAMED_X11 : NAMED_NONE;
#else
    return NAMED_OTHER;
#endif
}

/* Starts SDL's video (and events). With no display named it does not try:
 * SDL's probe of X11 and Wayland would only print complaints on stderr
 * (XDG_RUNTIME_DIR ...). With only an X display named, only X11 is tried:
 * otherwise, when the X server cannot be reached, SDL goes on to Wayland
 * (the same complaint) and then to its offscreen driver, which "opens" a
 * window nobody sees. A user's SDL_VIDEODRIVER is left alone. */
static int start_video(Uint32 subsystems)
{
    display_named named = named_display();
    if (named == NAMED_NONE)
        return SDL_SetError("no display (DISPLAY and WAYLAND_DISPLAY are not set)");
    /* Our SIGINT handler reports Ctrl-C as a break; SDL's would turn it
     * into a quit event only while events are pumped. */
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    if (named == NAMED_X11)
        SDL_SetHint(SDL_HINT_VIDEODRIVER, "x11");
    if (SDL_InitSubSystem(subsystems) != 0)
        return -1;
    const char *drv = SDL_GetCurrentVideoDriver();
    if (invisible_driver(drv) && !getenv("SDL_VIDEODRIVER")) {
        /* only when asked for by name: a test may want SDL's offscreen driver */
        SDL_QuitSubSystem(subsystems);
        return SDL_SetError("no display (SDL found only its %s driver)", drv ? drv : "null");
    }
    return 0;
}

bool plat_display_available(void)
{
    if (start_video(SDL_INIT_VIDEO) != 0)
        return false;
    /* start_video lets an invisible driver through when SDL_VIDEODRIVER
     * names it (for --window); automatic runs still go headless on it: the
     * headless run is the one that writes what it shows */
    bool ok = SDL_GetNumVideoDisplays() > 0 &&
              !invisible_driver(SDL_GetCurrentVideoDriver());
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    return ok;
}

/* The largest scale <= wanted at which a w x h picture fits the desktop. */
static int fitting_scale(int w, int h, int wanted)
{
    SDL_Rect r;
    int s = wanted;
    if (SDL_GetDisplayUsableBounds(0, &r) == 0)
        while (s > 1 && (w * s > r.w || h * s > r.h))
            s--;
    return s;
}

static int ensure_frame(plat *p)
{
    window *w = W(p);
    size_t need = gfx_composite_bytes(p->gfx);
    size_t px = (size_t)p->gfx->hres * (size_t)p->gfx->vres;
    if (need > w->frame_cap) {
        uint8_t *f = realloc(w->frame, need);
        if (!f)
            return -1;
        w->frame = f;
        w->frame_cap = need;
    }
    if (px > w->argb_cap) {
        uint32_t *a = realloc(w->argb, px * sizeof *a);
        if (!a)
            return -1;
        w->argb = a;
        w->argb_cap = px;
    }
    if (gfx_deep(p->gfx))
        gfx_composite_rgb(p->gfx, plat_palette_display, w->argb);
    else
        gfx_composite(p->gfx, w->frame);
    return 0;
}

/* Shows the display now. */
static void present(plat *p)
{
    window *w = W(p);
    int dw = p->gfx->hres, dh = p->gfx->vres;
    if (ensure_frame(p) != 0)
        return;
    if (!w->tex || w->tex_w != dw || w->tex_h != dh) {
        if (w->tex)
            SDL_DestroyTexture(w->tex);
        w->tex = SDL_CreateTexture(w->ren, SDL_PIXELFORMAT_ARGB8888,
                                   SDL_TEXTUREACCESS_STREAMING, dw, dh);
        if (!w->tex)
            return;
        if (w->tex_w && !w->user_sized) { /* MODE changed the size */
            int s = fitting_scale(dw, dh, w->scale);
            SDL_SetWindowSize(w->win, dw * s, dh * s);
        }
        w->tex_w = dw;
        w->tex_h = dh;
    }
    for (int y = 0; y < dh && !gfx_deep(p->gfx); y++)
        for (int x = 0; x < dw; x++) {
            uint8_t b = w->frame[(size_t)y * (size_t)(dw / 2) + (size_t)(x / 2)];
            int v = (x & 1) ? b >> 4 : b & 15;
            const uint8_t *c = plat_palette_display[v];
            w->argb[(size_t)y * (size_t)dw + (size_t)x] =
                0xFF000000u | (uint32_t)c[0] << 16 | (uint32_t)c[1] << 8 | c[2];
        }
    if (gfx_deep(p->gfx)) /* 0x00RRGGBB: opaque */
        for (size_t i = 0; i < (size_t)dw * (size_t)dh; i++)
            w->argb[i] |= 0xFF000000u;
    SDL_UpdateTexture(w->tex, NULL, w->argb, dw * 4);
    int ww, wh;
    SDL_GetRendererOutputSize(w->ren, &ww, &wh);
    /* Integer scale when it fits, otherwise the aspect-keeping fit. */
    int s = ww / dw < wh / dh ? ww / dw : wh / dh;
    SDL_Rect dst;
    if (s >= 1) {
        dst.w = dw * s;
        dst.h = dh * s;
    } else if ((long)ww * dh < (long)wh * dw) {
        dst.w = ww;
        dst.h = (int)((long)ww * dh / dw);
    } else {
        dst.h = wh;
        dst.w = (int)((long)wh * dw / dh);
    }
    dst.x = (ww - dst.w) / 2;
    dst.y = (wh - dst.h) / 2;
    w->pic = dst;
    SDL_SetRenderDrawColor(w->ren, 0, 0, 0, 255);
    SDL_RenderClear(w->ren);
    SDL_RenderCopy(w->ren, w->tex, NULL, &dst);
    SDL_RenderPresent(w->ren);
    if (gfx_take_n_drawn(p->gfx))
        p->frames++;
}

static void screenshot(plat *p)
{
    window *w = W(p);
    if (ensure_frame(p) != 0)
        return;
    char name[32];
    struct stat st;
    do {
        snprintf(name, sizeof name, "raymite-%04d.png", ++w->shots);
    } while (stat(name, &st) == 0 && w->shots < 9999);
    char err[256];
    int rc = gfx_deep(p->gfx)
                 ? plat_png_write_rgb(name, w->argb, p->gfx->hres, p->gfx->vres, 1,
                                      err, sizeof err)
                 : plat_png_write_4bpp(name, w->frame, p->gfx->hres, p->gfx->vres,
                                       p->gfx->hres / 2, plat_palette_display, 1,
                                       err, sizeof err);
    if (rc == 0)
        fprintf(stderr, "raymite: screenshot saved to ./%s\n", name);
    else
        fprintf(stderr, "raymite: %s\n", err);
}

/* Codes of spec 11.1 for keys that are not text. */
static int special_code(SDL_Keycode k, bool shift)
{
    switch (k) {
    case SDLK_BACKSPACE: return 8;
    case SDLK_TAB: return shift ? 159 : 9;
    case SDLK_RETURN: case SDLK_KP_ENTER: return 13;
    case SDLK_ESCAPE: return 27;
    case SDLK_DELETE: return shift ? 160 : 127;
    case SDLK_UP: return 128;
    case SDLK_DOWN: return shift ? 161 : 129;
    case SDLK_LEFT: return 130;
    case SDLK_RIGHT: return shift ? 163 : 131;
    case SDLK_INSERT: return 132;
    case SDLK_HOME: return 134;
    case SDLK_END: return 135;
    case SDLK_PAGEUP: return 136;
    case SDLK_PAGEDOWN: return 137;
    case SDLK_PRINTSCREEN: return 157;
    case SDLK_PAUSE: return 158;
    default: break;
    }
    if (k >= SDLK_F1 && k <= SDLK_F12)
        return 145 + (int)(k - SDLK_F1) + (shift ? 64 : 0);
    return 0;
}

/* US-layout shifted characters, for the held-key codes (INKEY$ gets the
 * real text from SDL_TEXTINPUT). */
static int shifted(int c)
{
    static const char from[] = "`1234567890-=[]\\;',./";
    static const char to[] = "~!@#$%^&*()_+{}|:\"<>?";
    if (c >= 'a' && c <= 'z')
        return c - 'a' + 'A';
    const char *f = strchr(from, c);
    return f && c ? to[f - from] : c;
}

static int modifier_bits(SDL_Keymod m)
{
    return (m & KMOD_LALT ? 1 : 0) | (m & KMOD_LCTRL ? 2 : 0) |
           (m & KMOD_LGUI ? 4 : 0) | (m & KMOD_LSHIFT ? 8 : 0) |
           (m & KMOD_RALT ? 16 : 0) | (m & KMOD_RCTRL ? 32 : 0) |
           (m & KMOD_RGUI ? 64 : 0) | (m & KMOD_RSHIFT ? 128 : 0);
}

static void key_event(plat *p, const SDL_KeyboardEvent *e)
{
    SDL_Keymod m = (SDL_Keymod)e->keysym.mod;
    bool shift = m & KMOD_SHIFT, ctrl = m & KMOD_CTRL;
    SDL_Keycode k = e->keysym.sym;
    p->keys.modifiers = modifier_bits(SDL_GetModState());
    p->keys.locks = (m & KMOD_CAPS ? 1 : 0) | (m & KMOD_NUM ? 2 : 0) |
                    (m & KMOD_SCROLL ? 4 : 0);
    if (e->type == SDL_KEYUP) {
        plat_keys_release(&p->keys, (int)e->keysym.scancode);
        return;
    }
    if (k == SDLK_F12 && !e->repeat) {
        screenshot(p); /* F12 is the screenshot key, not a code */
        return;
    }
    int code = special_code(k, shift);
    if (ctrl && k >= SDLK_a && k <= SDLK_z)
        code = (int)(k - SDLK_a) + 1;
    if (code > 0 && plat_key_breaks(p, code))
        return; /* the break key is never queued */
    if (code)
        plat_keys_push(&p->keys, code); /* text keys come as TEXTINPUT */
    if (e->repeat)
        return;
    int held = code;
    if (!held && k >= 32 && k < 127) {
        bool caps = (m & KMOD_CAPS) && k >= 'a' && k <= 'z';
        held = (shift != caps) ? shifted((int)k) : (int)k;
    }
    if (held)
        plat_keys_press(&p->keys, (int)e->keysym.scancode, held);
}

/* Game controllers: the channel a new one takes (3, 4, then 1, 2, as the
 * firmware prefers 3-4 for gamepads), its state read into p->pads. */
static const int pad_channels[PLAT_PADS] = {3, 4, 1, 2};

static void pad_added(plat *p, int device)
{
    window *w = W(p);
    if (!SDL_IsGameController(device))
        return;
    for (int i = 0; i < PLAT_PADS; i++) {
        int ch = pad_channels[i];
        if (!w->pad[ch]) {
            w->pad[ch] = SDL_GameControllerOpen(device);
            return;
        }
    }
}

static void pad_removed(plat *p, SDL_JoystickID id)
{
    window *w = W(p);
    for (int ch = 1; ch <= PLAT_PADS; ch++) {
        SDL_GameController *c = w->pad[ch];
        if (c && SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(c)) == id) {
            SDL_GameControllerClose(c);
            w->pad[ch] = NULL;
            memset(&p->pads[ch], 0, sizeof p->pads[ch]); /* unplugged: zeros */
        }
    }
}

static int stick(SDL_GameController *c, SDL_GameControllerAxis a)
{
    return (SDL_GameControllerGetAxis(c, a) + 32768) >> 8; /* 0..255 */
}

static int trigger(SDL_GameController *c, SDL_GameControllerAxis a)
{
    int v = SDL_GameControllerGetAxis(c, a);
    return v <= 0 ? 0 : v * 255 / 32767;
}

static void pads_read(plat *p)
{
    static const struct { int sdl, bit; } map[] = {
        {SDL_CONTROLLER_BUTTON_RIGHTSHOULDER, 0}, {SDL_CONTROLLER_BUTTON_START, 1},
        {SDL_CONTROLLER_BUTTON_GUIDE, 2},         {SDL_CONTROLLER_BUTTON_BACK, 3},
        {SDL_CONTROLLER_BUTTON_LEFTSHOULDER, 4},  {SDL_CONTROLLER_BUTTON_DPAD_DOWN, 5},
        {SDL_CONTROLLER_BUTTON_DPAD_RIGHT, 6},    {SDL_CONTROLLER_BUTTON_DPAD_UP, 7},
        {SDL_CONTROLLER_BUTTON_DPAD_LEFT, 8},     {SDL_CONTROLLER_BUTTON_Y, 10},
        {SDL_CONTROLLER_BUTTON_B, 11},            {SDL_CONTROLLER_BUTTON_X, 12},
        {SDL_CONTROLLER_BUTTON_A, 13},
#if SDL_VERSION_ATLEAST(2, 0, 14)
        {SDL_CONTROLLER_BUTTON_TOUCHPAD, 15},
#endif
    };
    window *w = W(p);
    for (int ch = 1; ch <= PLAT_PADS; ch++) {
        SDL_GameController *c = w->pad[ch];
        if (!c)
            continue;
        plat_pad *pd = &p->pads[ch];
        pd->connected = true;
        pd->type = PLAT_PAD_TYPE;
        unsigned b = 0;
        for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
            if (SDL_GameControllerGetButton(c, (SDL_GameControllerButton)map[i].sdl))
                b |= 1u << map[i].bit;
        pd->lx = stick(c, SDL_CONTROLLER_AXIS_LEFTX);
        pd->ly = stick(c, SDL_CONTROLLER_AXIS_LEFTY);
        pd->rx = stick(c, SDL_CONTROLLER_AXIS_RIGHTX);
        pd->ry = stick(c, SDL_CONTROLLER_AXIS_RIGHTY);
        pd->l = trigger(c, SDL_CONTROLLER_AXIS_TRIGGERLEFT);
        pd->r = trigger(c, SDL_CONTROLLER_AXIS_TRIGGERRIGHT);
        /* the digital L2 / R2 bits of an analog trigger: past a quarter */
        if (pd->r > 64)
            b |= 1u << 9;
        if (pd->l > 64)
            b |= 1u << 14;
        pd->buttons = b;
    }
}

/* The pointer at window point (wx, wy) as a display pixel, clamped to the
 * picture (HiDPI: window points and output pixels may differ). */
static void mouse_at(plat *p, int wx, int wy)
{
    window *w = W(p);
    int ww = 1, wh = 1, ow = 1, oh = 1;
    SDL_GetWindowSize(w->win, &ww, &wh);
    SDL_GetRendererOutputSize(w->ren, &ow, &oh);
    if (w->pic.w < 1 || w->pic.h < 1 || ww < 1 || wh < 1)
        return;
    long ox = (long)wx * ow / ww - w->pic.x, oy = (long)wy * oh / wh - w->pic.y;
    long x = ox * p->gfx->hres / w->pic.w, y = oy * p->gfx->vres / w->pic.h;
    p->mouse.x = (int)(x < 0 ? 0 : x >= p->gfx->hres ? p->gfx->hres - 1 : x);
    p->mouse.y = (int)(y < 0 ? 0 : y >= p->gfx->vres ? p->gfx->vres - 1 : y);
}

static void mouse_button(plat *p, const SDL_MouseButtonEvent *e)
{
    unsigned bit = e->button == SDL_BUTTON_LEFT     ? 1u
                   : e->button == SDL_BUTTON_RIGHT  ? 2u
                   : e->button == SDL_BUTTON_MIDDLE ? 4u : 0u;
    if (e->state == SDL_PRESSED)
        p->mouse.buttons |= bit;
    else
        p->mouse.buttons &= ~bit;
    mouse_at(p, e->x, e->y);
}

static void pump(plat *p)
{
    window *w = W(p);
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
        switch (e.type) {
        case SDL_QUIT:
            p->stop = PLAT_STOP_BREAK;
            p->closed = true;
            break;
        case SDL_WINDOWEVENT:
            if (e.window.event == SDL_WINDOWEVENT_CLOSE) {
                p->stop = PLAT_STOP_BREAK;
                p->closed = true;
            }
            else if (e.window.event == SDL_WINDOWEVENT_RESIZED)
                w->user_sized = true;
            else if (e.window.event == SDL_WINDOWEVENT_EXPOSED)
                present(p);
            break;
        case SDL_KEYDOWN:
        case SDL_KEYUP:
            key_event(p, &e.key);
            break;
        case SDL_CONTROLLERDEVICEADDED:
            pad_added(p, e.cdevice.which);
            break;
        case SDL_CONTROLLERDEVICEREMOVED:
            pad_removed(p, e.cdevice.which);
            break;
        case SDL_MOUSEMOTION:
            mouse_at(p, e.motion.x, e.motion.y);
            break;
        case SDL_MOUSEBUTTONDOWN:
        case SDL_MOUSEBUTTONUP:
            mouse_button(p, &e.button);
            break;
        case SDL_MOUSEWHEEL:
            p->mouse.wheel += e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -e.wheel.y
                                                                           : e.wheel.y;
            break;
        case SDL_TEXTINPUT:
            if (!(SDL_GetModState() & KMOD_CTRL))
                for (const char *c = e.text.text; *c; c++)
                    if ((unsigned char)*c >= 32 && (unsigned char)*c < 127 &&
                        !plat_key_breaks(p, (unsigned char)*c))
                        plat_keys_push(&p->keys, (unsigned char)*c);
            break;
        default:
            break;
        }
    }
    pads_read(p);
    if (plat_sigint_seen() && p->stop == PLAT_RUNNING)
        p->stop = PLAT_STOP_BREAK;
    if (p->stop == PLAT_STOP_BREAK)
        plat_keys_flush(&p->keys);
}

/* Presents when a 60 Hz refresh is due. */
static void refresh(plat *p)
{
    window *w = W(p);
    double t = now_us(w);
    if (t >= w->next_frame_us) {
        present(p);
        /* the next refresh boundary after now, on the 60 Hz grid */
        w->next_frame_us = (floor(t / FRAME_US) + 1) * FRAME_US;
    }
}

static double sdl_now_ms(plat *p)
{
    return now_us(W(p)) / 1000.0;
}

/* Waits until time `until_us`, pumping events and refreshing, or until a
 * break. */
static void wait_until(plat *p, double until_us)
{
    window *w = W(p);
    for (;;) {
        pump(p);
        refresh(p);
        if (p->stop != PLAT_RUNNING)
            return;
        double t = now_us(w);
        if (t >= until_us)
            return;
        double next = until_us < w->next_frame_us ? until_us : w->next_frame_us;
        double us = next - t;
        if (us >= 1000.0) {
            SDL_WaitEventTimeout(NULL, (int)(us / 1000.0));
        } else if (us > 0) {
            struct timespec ts = {0, (long)(us * 1000.0)};
            nanosleep(&ts, NULL);
        }
    }
}

static void sdl_pause(plat *p, double ms)
{
    if (ms < 0.002)
        return;
    wait_until(p, now_us(W(p)) + ms * 1000.0);
}

static void sdl_poll(plat *p)
{
    pump(p);
    refresh(p);
}

static void sdl_frame_wait(plat *p)
{
    window *w = W(p);
    double t = now_us(w);
    wait_until(p, (floor(t / FRAME_US) + 1) * FRAME_US);
}

static void sdl_copy_to_n(plat *p)
{
    (void)p; /* the 60 Hz refresh shows N */
}

static int sdl_finish(plat *p, char *err, size_t err_len)
{
    (void)p;
    (void)err;
    (void)err_len;
    return 0;
}

/* SDL's audio thread: the mixer's frames, or silence. */
static void audio_pull(void *ctx, Uint8 *stream, int len)
{
    plat *p = ctx;
    size_t frames = (size_t)len / 4;
    if (p->audio_fn)
        p->audio_fn(p->audio_ctx, (int16_t *)(void *)stream, frames);
    else
        memset(stream, 0, (size_t)len);
}

/* Opens the audio device on first use; without one the run is silent.
 * 512 frames a buffer: 11.6 ms from a PLAY to the device. */
static void sdl_audio_source(plat *p)
{
    window *w = W(p);
    if (w->audio_tried || !p->audio_fn)
        return;
    w->audio_tried = true;
    if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0)
        return;
    SDL_AudioSpec want, have;
    SDL_zero(want);
    want.freq = PLAT_AUDIO_RATE;
    want.format = AUDIO_S16SYS;
    want.channels = 2;
    want.samples = 512;
    want.callback = audio_pull;
    want.userdata = p;
    w->audio = SDL_OpenAudioDevice(NULL, 0, &want, &have, 0);
    if (w->audio == 0) {
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
        return;
    }
    SDL_PauseAudioDevice(w->audio, 0);
}

static void sdl_audio_lock(plat *p)
{
    if (W(p)->audio)
        SDL_LockAudioDevice(W(p)->audio);
}

static void sdl_audio_unlock(plat *p)
{
    if (W(p)->audio)
        SDL_UnlockAudioDevice(W(p)->audio);
}

static void sdl_destroy(plat *p)
{
    window *w = W(p);
    if (w->audio) {
        SDL_CloseAudioDevice(w->audio);
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
    }
    for (int ch = 1; ch <= PLAT_PADS; ch++)
        if (w->pad[ch])
            SDL_GameControllerClose(w->pad[ch]);
    if (w->pads_on)
        SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
    if (w->tex)
        SDL_DestroyTexture(w->tex);
    if (w->ren)
        SDL_DestroyRenderer(w->ren);
    if (w->win)
        SDL_DestroyWindow(w->win);
    SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
    free(w->frame);
    free(w->argb);
    free(w);
}

static const plat_ops sdl_ops = {
    sdl_now_ms, sdl_pause, sdl_poll, sdl_frame_wait, sdl_copy_to_n, NULL, NULL,
    sdl_finish, sdl_destroy, sdl_audio_source, sdl_audio_lock, sdl_audio_unlock,
};

int plat_sdl_open(plat *p, const plat_config *cfg, char *err, size_t err_len)
{
    window *w = calloc(1, sizeof *w);
    if (!w) {
        plat_say(err, err_len, "out of memory");
        return -1;
    }
    if (start_video(SDL_INIT_VIDEO | SDL_INIT_EVENTS) != 0) {
        if (named_display() == NAMED_X11)
            plat_say(err, err_len, "cannot open a window on DISPLAY=%s: %s",
                     getenv("DISPLAY"), SDL_GetError());
        else
            plat_say(err, err_len, "cannot open a window: %s", SDL_GetError());
        free(w);
        return -1;
    }
    w->scale = cfg->scale > 0 ? cfg->scale : 3;
    int dw = p->gfx->hres, dh = p->gfx->vres;
    int s = fitting_scale(dw, dh, w->scale);
    w->win = SDL_CreateWindow("raymite", SDL_WINDOWPOS_CENTERED,
                              SDL_WINDOWPOS_CENTERED, dw * s, dh * s,
                              SDL_WINDOW_RESIZABLE);
    if (w->win)
        w->ren = SDL_CreateRenderer(w->win, -1, SDL_RENDERER_ACCELERATED);
    if (w->win && !w->ren)
        w->ren = SDL_CreateRenderer(w->win, -1, SDL_RENDERER_SOFTWARE);
    if (!w->win || !w->ren) {
        plat_say(err, err_len, "cannot open a window: %s", SDL_GetError());
        if (w->win)
            SDL_DestroyWindow(w->win);
        SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
        free(w);
        return -1;
    }
    SDL_StartTextInput();
    /* gamepads are optional: without the subsystem every channel reads 0;
     * controllers already plugged in arrive as DEVICEADDED events */
    w->pads_on = SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) == 0;
    p->mouse.connected = true; /* the pointer is the mouse of channel 2 */
    clock_gettime(CLOCK_MONOTONIC, &w->t0);
    p->impl = w;
    p->ops = &sdl_ops;
    present(p);
    return 0;
}
