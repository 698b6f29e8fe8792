/* Smoke test of the SDL window under Xvfb: it opens, presents, turns key
 * events into INKEY$ codes and held keys, saves an F12 screenshot, and
 * reports Ctrl-C and closing as a break. Skipped without a display. */
#define _POSIX_C_SOURCE 200809L
#include "helpers.h"

#include <SDL.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plat.h"

static void key(SDL_EventType type, SDL_Keycode sym, SDL_Scancode sc,
                Uint16 mod)
{
    SDL_Event e;
    memset(&e, 0, sizeof e);
    e.type = type;
    e.key.type = type;
    e.key.state = type == SDL_KEYDOWN ? SDL_PRESSED : SDL_RELEASED;
    e.key.keysym.sym = sym;
    e.key.keysym.scancode = sc;
    e.key.keysym.mod = mod;
    SDL_PushEvent(&e);
}

static void text(const char *s)
{
    SDL_Event e;
    memset(&e, 0, sizeof e);
    e.type = SDL_TEXTINPUT;
    snprintf(e.text.text, sizeof e.text.text, "%s", s);
    SDL_PushEvent(&e);
}

static void window_shows_frames_and_reads_keys(void **state)
{
    (void)state;
    if (!plat_display_available())
        skip();
    char dir[] = "/tmp/raymite-sdl-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char old[512];
    assert_non_null(getcwd(old, sizeof old));
    assert_int_equal(chdir(dir), 0);

    gfx_state gs;
    mode2(&gs);
    plat_config cfg = {0};
    cfg.kind = PLAT_AUTO;
    cfg.scale = 2;
    char err[256];
    plat *p = plat_create(&cfg, &gs, err, sizeof err);
    assert_non_null(p);
    assert_int_equal(plat_kind_of(p), PLAT_WINDOW);
    double t0 = plat_now_ms(p);
    gfx_cls(&gs, 0xFF0000);
    plat_pause(p, 50);
    double t1 = plat_now_ms(p);
    assert_true(t1 - t0 >= 49.0); /* real time */
    assert_true(plat_frames(p) >= 1);
    plat_frame_wait(p);

    key(SDL_KEYDOWN, SDLK_w, SDL_SCANCODE_W, KMOD_NONE);
    text("w");
    key(SDL_KEYDOWN, SDLK_UP, SDL_SCANCODE_UP, KMOD_NONE);
    plat_poll(p);
    assert_int_equal(plat_key_pop(p), 'w');
    assert_int_equal(plat_key_pop(p), 128);
    assert_int_equal(plat_key_pop(p), -1);
    assert_int_equal(plat_keydown(p, 0), 2);
    assert_int_equal(plat_keydown(p, 1), 'w');
    assert_int_equal(plat_keydown(p, 2), 128);
    key(SDL_KEYUP, SDLK_w, SDL_SCANCODE_W, KMOD_NONE);
    key(SDL_KEYDOWN, SDLK_F3, SDL_SCANCODE_F3, KMOD_LSHIFT);
    key(SDL_KEYDOWN, SDLK_a, SDL_SCANCODE_A, KMOD_LCTRL);
    plat_poll(p);
    assert_int_equal(plat_keydown(p, 1), 128);
    assert_int_equal(plat_key_pop(p), 147 + 64);
    assert_int_equal(plat_key_pop(p), 1);

    key(SDL_KEYDOWN, SDLK_F12, SDL_SCANCODE_F12, KMOD_NONE);
    plat_poll(p);
    assert_int_equal(plat_key_pop(p), -1); /* F12 is not queued */
    struct stat st;
    assert_int_equal(stat("raymite-0001.png", &st), 0);
    assert_true(st.st_size > 0);

    assert_int_equal(plat_stop_reason(p), PLAT_RUNNING);
    key(SDL_KEYDOWN, SDLK_c, SDL_SCANCODE_C, KMOD_LCTRL);
    const double t2 = plat_now_ms(p);
    plat_pause(p, 1000); /* returns early on the break */
    assert_int_equal(plat_stop_reason(p), PLAT_STOP_BREAK);
    assert_true(plat_now_ms(p) - t2 < 900);
    assert_int_equal(plat_finish(p, err, sizeof err), 0);
    plat_destroy(p);

    /* closing the window is a break too; MODE 3 resizes it */
    p = plat_create(&cfg, &gs, err, sizeof err);
    assert_non_null(p);
    assert_int_equal(plat_kind_of(p), PLAT_WINDOW);
    assert_int_equal(gfx_mode(&gs, 3), GFX_OK);
    plat_pause(p, 40);
    SDL_Event q;
    memset(&q, 0, sizeof q);
    q.type = SDL_QUIT;
    SDL_PushEvent(&q);
    plat_poll(p);
    assert_int_equal(plat_stop_reason(p), PLAT_STOP_BREAK);
    plat_destroy(p);
    gfx_free(&gs);
    unlink("raymite-0001.png");
    assert_int_equal(chdir(old), 0);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(window_shows_frames_and_reads_keys),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
