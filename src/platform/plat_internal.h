/* What the two platform implementations share: the plat struct with its
 * operation table, the key state (keys.c) and the common helpers (plat.c). */
#ifndef RAYMITE_PLAT_INTERNAL_H
#define RAYMITE_PLAT_INTERNAL_H

#include "plat.h"

#define PLAT_KEY_QUEUE 256 /* INKEY$ queue length (a full queue drops keys) */
#define PLAT_HELD_MAX 6    /* KEYDOWN reports up to six keys */

/* The key queue and held-key list. A held key has an identity `id` (SDL
 * scancode, or the key script item) so its release finds it. */
typedef struct plat_keys {
    int queue[PLAT_KEY_QUEUE];
    int head, count;
    int held_id[PLAT_HELD_MAX], held_code[PLAT_HELD_MAX];
    int held;
    int modifiers, locks;
} plat_keys;

void plat_keys_push(plat_keys *k, int code);
int plat_keys_pop(plat_keys *k);
void plat_keys_flush(plat_keys *k);
/* Adds a held key (ignored when the id is held already or six are). */
void plat_keys_press(plat_keys *k, int id, int code);
/* Removes a held key; the later ones move up. */
void plat_keys_release(plat_keys *k, int id);
int plat_keys_down(const plat_keys *k, int n);

typedef struct plat_ops {
    double (*now_ms)(plat *p);
    void (*pause)(plat *p, double ms);
    void (*poll)(plat *p);
    void (*frame_wait)(plat *p);
    void (*copy_to_n)(plat *p);
    void (*sync_keys)(plat *p); /* before key reads; may be NULL */
    bool (*keys_to_come)(plat *p); /* NULL: always */
    int (*finish)(plat *p, char *err, size_t err_len);
    void (*destroy)(plat *p);
    void (*audio_source)(plat *p); /* p->audio_fn changed; may be NULL */
    void (*audio_lock)(plat *p);   /* may be NULL */
    void (*audio_unlock)(plat *p); /* may be NULL */
} plat_ops;

struct plat {
    const plat_ops *ops;
    plat_kind kind;
    gfx_state *gfx;
    plat_keys keys;
    plat_pad pads[PLAT_PADS + 1]; /* [1..4]: the HID channels */
    plat_mouse mouse;
    plat_stop stop;
    int break_key;  /* plat_set_break_key: the code typed to break, 0 none */
    bool closed;    /* the window was closed: a break the prompt cannot clear */
    long frames;
    void *impl; /* the implementation's own state */
    plat_audio_fn audio_fn; /* the audio source, or NULL */
    void *audio_ctx;
};

/* Implementations: each fills p->ops and p->impl, or returns -1 with a
 * reason. */
int plat_headless_open(plat *p, const plat_config *cfg, char *err,
                       size_t err_len);
int plat_sdl_open(plat *p, const plat_config *cfg, char *err, size_t err_len);
int plat_web_open(plat *p, const plat_config *cfg, char *err, size_t err_len);

/* True once SIGINT has arrived since plat_create (cleared by nothing: a
 * break ends the program). */
bool plat_sigint_seen(void);

/* Writes "what path: why" into err. */
void plat_say(char *err, size_t err_len, const char *fmt, ...);

/* A typed key code: true (and the run is stopped, the queue flushed) when
 * it is the break key of plat_set_break_key; the caller then drops it. */
bool plat_key_breaks(plat *p, int code);

#endif
