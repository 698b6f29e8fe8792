/* The platform front door: picks the implementation, dispatches through
 * its operation table, owns the SIGINT flag (the one global the platform
 * needs: a signal handler cannot reach anything else). */
#define _POSIX_C_SOURCE 200809L
#include "plat_internal.h"

#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static volatile sig_atomic_t sigint_flag;
static struct sigaction old_sigint;
static int sigint_users;

static void on_sigint(int sig)
{
    (void)sig;
    sigint_flag = 1;
}

bool plat_sigint_seen(void)
{
    return sigint_flag != 0;
}

void plat_say(char *err, size_t err_len, const char *fmt, ...)
{
    if (!err || !err_len)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_len, fmt, ap);
    va_end(ap);
}

plat *plat_create(const plat_config *cfg, gfx_state *gfx, char *err,
                  size_t err_len)
{
    plat *p = calloc(1, sizeof *p);
    if (!p) {
        plat_say(err, err_len, "out of memory");
        return NULL;
    }
    p->gfx = gfx;
    p->break_key = 3;
    plat_kind kind = cfg->kind;
    if (kind == PLAT_AUTO)
        kind = plat_display_available() ? PLAT_WINDOW : PLAT_HEADLESS;
#ifdef __EMSCRIPTEN__
    /* the browser build has one platform: the page (web.c) */
    kind = PLAT_WINDOW;
    int rc = plat_web_open(p, cfg, err, err_len);
#else
    int rc = kind == PLAT_WINDOW ? plat_sdl_open(p, cfg, err, err_len)
                                 : plat_headless_open(p, cfg, err, err_len);
    if (rc != 0 && cfg->kind == PLAT_AUTO && kind == PLAT_WINDOW) {
        kind = PLAT_HEADLESS; /* a display that will not open a window */
        rc = plat_headless_open(p, cfg, err, err_len);
    }
#endif
    if (rc != 0) {
        free(p);
        return NULL;
    }
    p->kind = kind;
    if (sigint_users++ == 0) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_sigint;
        sigemptyset(&sa.sa_mask);
        sigint_flag = 0;
        sigaction(SIGINT, &sa, &old_sigint);
    }
    return p;
}

int plat_finish(plat *p, char *err, size_t err_len)
{
    return p->ops->finish(p, err, err_len);
}

void plat_destroy(plat *p)
{
    if (!p)
        return;
    p->ops->destroy(p);
    if (--sigint_users == 0)
        sigaction(SIGINT, &old_sigint, NULL);
    free(p);
}

plat_kind plat_kind_of(const plat *p)
{
    return p->kind;
}

double plat_now_ms(plat *p)
{
    return p->ops->now_ms(p);
}

void plat_pause(plat *p, double ms)
{
    p->ops->pause(p, ms > 0 ? ms : 0);
}

void plat_poll(plat *p)
{
    p->ops->poll(p);
}

void plat_frame_wait(plat *p)
{
    p->ops->frame_wait(p);
}

void plat_copy_to_n(plat *p)
{
    p->ops->copy_to_n(p);
}

int plat_key_pop(plat *p)
{
    if (p->ops->sync_keys)
        p->ops->sync_keys(p);
    return plat_keys_pop(&p->keys);
}

bool plat_keys_to_come(plat *p)
{
    if (p->ops->sync_keys)
        p->ops->sync_keys(p);
    return p->keys.count > 0 || !p->ops->keys_to_come || p->ops->keys_to_come(p);
}

void plat_key_flush(plat *p)
{
    plat_keys_flush(&p->keys);
}

int plat_keydown(plat *p, int n)
{
    if (p->ops->sync_keys)
        p->ops->sync_keys(p);
    return plat_keys_down(&p->keys, n);
}

plat_stop plat_stop_reason(plat *p)
{
    if (p->stop == PLAT_RUNNING && plat_sigint_seen()) {
        p->stop = PLAT_STOP_BREAK;
        plat_keys_flush(&p->keys);
    }
    return p->stop;
}

void plat_set_break_key(plat *p, int code)
{
    if (p)
        p->break_key = code;
}

bool plat_key_breaks(plat *p, int code)
{
    if (p->break_key <= 0 || code != p->break_key)
        return false;
    p->stop = PLAT_STOP_BREAK;
    plat_keys_flush(&p->keys);
    return true;
}

void plat_clear_break(plat *p)
{
    if (!p)
        return;
    sigint_flag = 0;
    if (p->stop == PLAT_STOP_BREAK && !p->closed)
        p->stop = PLAT_RUNNING;
}

bool plat_window_closed(const plat *p)
{
    return p && p->closed;
}

long plat_frames(const plat *p)
{
    return p->frames;
}

void plat_audio_source(plat *p, plat_audio_fn fn, void *ctx)
{
    plat_audio_lock(p);
    p->audio_fn = fn;
    p->audio_ctx = ctx;
    plat_audio_unlock(p);
    if (p->ops->audio_source)
        p->ops->audio_source(p);
}

void plat_audio_lock(plat *p)
{
    if (p->ops->audio_lock)
        p->ops->audio_lock(p);
}

void plat_audio_unlock(plat *p)
{
    if (p->ops->audio_unlock)
        p->ops->audio_unlock(p);
}

void plat_mouse_get(plat *p, plat_mouse *out)
{
    memset(out, 0, sizeof *out);
    if (!p)
        return;
    if (p->ops->sync_keys)
        p->ops->sync_keys(p);
    *out = p->mouse;
}

void plat_pad_get(plat *p, int n, plat_pad *out)
{
    memset(out, 0, sizeof *out);
    if (!p || n < 1 || n > PLAT_PADS)
        return;
    if (p->ops->sync_keys)
        p->ops->sync_keys(p);
    *out = p->pads[n];
}
