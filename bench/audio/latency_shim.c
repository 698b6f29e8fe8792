/* latency_shim.c - an LD_PRELOAD library for bench/audio/latency.sh: it
 * wraps SDL2's audio callback and SDL_UnlockAudioDevice and logs, on the
 * monotonic clock, when each PLAY released the audio lock (the mixer has
 * the new state then) and when each callback had filled SDL's buffer,
 * with the first frame in it that is not silent. raymite itself is not
 * changed for the measurement. */
#define _GNU_SOURCE
#include <SDL.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static SDL_AudioCallback real_cb;
static FILE *out;

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

static void logged_cb(void *ud, Uint8 *stream, int len)
{
    real_cb(ud, stream, len);
    const Sint16 *v = (const Sint16 *)(void *)stream;
    int first = -1;
    for (int i = 0; i < len / 2; i++)
        if (v[i]) {
            first = i / 2;
            break;
        }
    fprintf(out, "cb %.3f %d %d\n", now_ms(), first, len / 4);
}

SDL_AudioDeviceID SDL_OpenAudioDevice(const char *device, int iscapture,
                                      const SDL_AudioSpec *desired,
                                      SDL_AudioSpec *obtained, int allowed)
{
    SDL_AudioDeviceID (*real)(const char *, int, const SDL_AudioSpec *, SDL_AudioSpec *, int) =
        (SDL_AudioDeviceID(*)(const char *, int, const SDL_AudioSpec *, SDL_AudioSpec *, int))
            dlsym(RTLD_NEXT, "SDL_OpenAudioDevice");
    SDL_AudioSpec want = *desired;
    real_cb = want.callback;
    want.callback = logged_cb;
    const char *path = getenv("LATENCY_LOG");
    out = fopen(path ? path : "/dev/stderr", "w");
    setvbuf(out, NULL, _IOLBF, 0);
    return real(device, iscapture, &want, obtained, allowed);
}

void SDL_UnlockAudioDevice(SDL_AudioDeviceID dev)
{
    void (*real)(SDL_AudioDeviceID) =
        (void (*)(SDL_AudioDeviceID))dlsym(RTLD_NEXT, "SDL_UnlockAudioDevice");
    if (out)
        fprintf(out, "unlock %.3f\n", now_ms());
    real(dev);
}
