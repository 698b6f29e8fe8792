/* raymite platform: the host side of a running program — clock, pauses,
 * presentation of the display, keyboard, break — behind one small
 * interface with two implementations: an SDL2 window (sdl.c) and a
 * headless run with a virtual clock, scripted keys and PNG/GIF capture
 * (headless.c). Nothing here prints except F12's screenshot notice. */
#ifndef RAYMITE_PLAT_H
#define RAYMITE_PLAT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "gfx.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct plat plat;

typedef enum plat_kind {
    PLAT_AUTO = 0,  /* the window when a display is available, else headless */
    PLAT_WINDOW,    /* the window; plat_create fails without a display */
    PLAT_HEADLESS,
} plat_kind;

/* Why the program should stop (checked by the interpreter between
 * statements). */
typedef enum plat_stop {
    PLAT_RUNNING = 0,
    PLAT_STOP_BREAK,  /* Ctrl-C (window or SIGINT) or the window was closed:
                         end the program as a break */
    PLAT_STOP_FRAMES, /* headless: the requested number of frames has been
                         presented; end normally, exit status 0 */
    PLAT_STOP_TIME,   /* headless: the virtual clock reached max_seconds;
                         end normally, exit status 0 */
} plat_stop;

/* The number of BASIC statements executed so far (monotonic). */
typedef uint64_t (*plat_count_fn)(void *ctx);

typedef struct plat_config {
    plat_kind kind;
    /* Window: pixels per display pixel (default 3 when 0). Headless: the
     * GIF's pixel size (default 1 when 0). */
    int scale;
    /* Headless options (ignored by the window). */
    const char *keys;       /* key script, "T:KEY[*N] ..." (NULL: none) */
    long max_frames;        /* stop after this many presented frames (0: no
                               limit) */
    double max_seconds;     /* stop when the virtual clock reaches this many
                               seconds (0: no limit) */
    const char *screenshot; /* PNG of the last presented frame, written by
                               plat_finish (NULL: none) */
    int screenshot_scale;   /* its pixel size (default 1 when 0) */
    const char *record;     /* animated GIF of every presented frame (NULL:
                               none) */
    const char *record_audio; /* WAV of every audio frame on the virtual
                               clock, PLAT_AUDIO_RATE a second (NULL: none) */
    /* The statement counter for the headless clock (5 us a statement);
     * NULL counts nothing. */
    plat_count_fn statements;
    void *statements_ctx;
} plat_config;

/* Whether an SDL window can be opened here (a display is reachable). */
bool plat_display_available(void);

/* Opens the platform for `gfx` (not owned; it must outlive the plat). The
 * config's strings are copied. Returns NULL with a one-line reason in err
 * (may be NULL): a malformed key script names the bad item ("bad key
 * script item '30:xyz': unknown key"), an output path that is a directory
 * or cannot be created is refused, PLAT_WINDOW without a display fails.
 * Installs a SIGINT handler (restored by plat_destroy). */
plat *plat_create(const plat_config *cfg, gfx_state *gfx, char *err,
                  size_t err_len);

/* Finishes the outputs: the headless screenshot and GIF are completed and
 * renamed into place. Returns 0, or -1 with one line per the first failure
 * ("cannot write shot.png: No space left on device"). Call once, before
 * plat_destroy; without it the outputs are discarded. */
int plat_finish(plat *p, char *err, size_t err_len);

/* Closes the window / frees everything; temporary files left by an
 * unfinished recording are removed. NULL is allowed. */
void plat_destroy(plat *p);

/* Which implementation runs (PLAT_WINDOW or PLAT_HEADLESS). */
plat_kind plat_kind_of(const plat *p);

/* TIMER: milliseconds since plat_create (window: real time with
 * microsecond resolution; headless: the virtual clock). */
double plat_now_ms(plat *p);

/* PAUSE ms (ms >= 0; the caller range-checks): returns after ms, or
 * earlier when a break or window close becomes pending. Presents frames
 * that fall due meanwhile. */
void plat_pause(plat *p, double ms);

/* Called every few hundred statements: pumps window events, presents when
 * a frame is due, advances the headless clock's frame and key events. */
void plat_poll(plat *p);

/* FRAMEBUFFER WAIT and COPY ..., B: waits until the next 1/60 s refresh
 * starts (headless: the clock moves to the next tick boundary). */
void plat_frame_wait(plat *p);

/* Tells the platform that FRAMEBUFFER COPY just wrote N (gfx_fb_copy's
 * to_n). Headless: presents the frame now. */
void plat_copy_to_n(plat *p);

/* INKEY$: the next key code of spec 11.1 (1..255), or -1 when none. */
int plat_key_pop(plat *p);

/* Whether a key can still arrive: the window always; headless while keys
 * are queued or the key script has presses left. */
bool plat_keys_to_come(plat *p);

/* Empties the INKEY$ queue (every KEYDOWN call does this). */
void plat_key_flush(plat *p);

/* Game controllers on the USB HID channels 1..4 (Game_Input_Devices_Manual
 * "USB Gamepads"): the window maps SDL game controllers to channels 3, 4,
 * 1, 2 in the order they are plugged in; headless runs take them from the
 * key script (`T:PADn.BUTTON[*N]`, `T:PADn.LX=V`, `T:PADn.OFF`). A channel
 * with nothing on it reads all zero, as the firmware's table does. */
#define PLAT_PADS 4
#define PLAT_PAD_TYPE 131 /* "Xbox-style": SDL's controller layout */
typedef struct plat_pad {
    bool connected;
    int type;          /* DEVICE(GAMEPAD n, "T"); 0 when not connected */
    unsigned buttons;  /* the firmware's 16-bit button bitmap */
    int lx, ly, rx, ry; /* sticks 0..255, 128 = centre */
    int l, r;          /* analog triggers 0..255 */
} plat_pad;
/* Channel n (1..4; else all zero) as it is now. */
void plat_pad_get(plat *p, int n, plat_pad *out);

/* The mouse (DEVICE(MOUSE 2, ...), MOUSE): the window's pointer over the
 * picture, in display pixels; headless, the key script's MOUSE items
 * (`T:MOUSE.X=V`, `T:MOUSE.Y=V`, `T:MOUSE.W=V`, `T:MOUSE.L[*N]`, R, M). */
typedef struct plat_mouse {
    bool connected;   /* the window: always; headless: the script names MOUSE */
    int x, y;         /* display pixels (the window: clamped to the picture) */
    unsigned buttons; /* bit 0 left, 1 right, 2 middle */
    int wheel;        /* notches turned since the start, away from the user + */
} plat_mouse;
/* The mouse as it is now (all zero without one). */
void plat_mouse_get(plat *p, plat_mouse *out);

/* KEYDOWN(n), n 0..8 (else 0): 0 = number of held keys (up to six), 1..6 =
 * the n-th held key's code in press order (0 if none), 7 = modifier bits
 * (1 left Alt, 2 left Ctrl, 4 left GUI, 8 left Shift, 16/32/64/128 the
 * right ones), 8 = lock bits (1 Caps, 2 Num, 4 Scroll). */
int plat_keydown(plat *p, int n);

/* Whether the program should stop, and why. */
plat_stop plat_stop_reason(plat *p);

/* OPTION BREAK: the key code that stops the program when typed (3, Ctrl-C,
 * at start; 0 or less: none). That key is then not queued for INKEY$; any
 * other code is an ordinary key, Ctrl-C (3) included. A terminal's Ctrl-C
 * (SIGINT) always breaks. */
void plat_set_break_key(plat *p, int code);

/* The prompt, after a program stopped: forgets a pending Ctrl-C break
 * (SIGINT or the window's Ctrl-C) so the next command runs. A closed
 * window stays closed (PLAT_STOP_BREAK again at the next check). */
void plat_clear_break(plat *p);

/* Whether the window was closed (the prompt then ends). */
bool plat_window_closed(const plat *p);

/* Frames presented so far (headless: COPY-to-N events plus ticks in which
 * N was drawn on; window: refreshes that showed a changed display). */
long plat_frames(const plat *p);

/* ---- audio --------------------------------------------------------------
 * The platform pulls 16-bit stereo frames at PLAT_AUDIO_RATE from one
 * source (the mixer, behind this callback so the platform knows nothing of
 * it). Headless: frames are made as the virtual clock passes them (frame
 * k covers k / PLAT_AUDIO_RATE s) and go to --record-audio's WAV, so a run
 * records exactly what would have played. Window: SDL's audio device pulls
 * them on its own thread; a machine without an audio device stays silent,
 * with no error. */
#define PLAT_AUDIO_RATE 44100

/* Fills `frames` frames (left, right interleaved) and advances. */
typedef void (*plat_audio_fn)(void *ctx, int16_t *lr, size_t frames);

/* Sets the source (fn NULL: silence). The window opens the audio device
 * here. */
void plat_audio_source(plat *p, plat_audio_fn fn, void *ctx);

/* Brackets every change of the source's state: headless, lock first makes
 * the frames up to the clock's present with the old state; in a window it
 * keeps the audio thread out. Not nested; never held across a BASIC
 * error. */
void plat_audio_lock(plat *p);
void plat_audio_unlock(plat *p);

#ifdef __cplusplus
}
#endif
#endif
