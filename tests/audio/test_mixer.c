/* test_mixer.c - the mixer alone (src/audio): ends exact to the frame,
 * au_skip lands where au_render does, silence when idle, the same samples
 * on every run. Levels and pitch are checked on WAV files by
 * play_test.py; these are the properties that need the C interface. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "audio.h"

/* Frames until the play in m ends, by rendering one frame at a time. */
static uint64_t frames_to_end(au_mixer *m, uint64_t limit)
{
    int16_t lr[2];
    uint64_t start = au_ended(m);
    for (uint64_t f = 0; f < limit; f++) {
        au_render(m, lr, 1);
        if (au_ended(m) != start)
            return f;
    }
    return limit;
}

static void tone_of_250_ms_at_1_khz_lasts_11025_frames(void **state)
{
    (void)state;
    au_mixer *m = au_new();
    assert_non_null(m);
    au_tone(m, 1000, 1000, 250);
    /* 250 whole cycles of 44.1 frames */
    assert_int_equal(frames_to_end(m, 100000), 11025);
    assert_int_equal(au_mode_of(m), AU_NOTHING);
    au_free(m);
}

static void skip_ends_a_tone_on_the_same_frame_as_render(void **state)
{
    (void)state;
    au_mixer *a = au_new(), *b = au_new();
    au_tone(a, 440, 440, 100);
    au_tone(b, 440, 440, 100);
    uint64_t n = frames_to_end(a, 100000);
    au_skip(b, n); /* exactly the played frames: still playing */
    assert_int_equal(au_mode_of(b), AU_TONE);
    au_skip(b, 1);
    assert_int_equal(au_mode_of(b), AU_NOTHING);
    assert_int_equal(au_ended(b), 1);
    au_free(a);
    au_free(b);
}

static void skip_keeps_a_paused_tone(void **state)
{
    (void)state;
    au_mixer *m = au_new();
    au_tone(m, 440, 440, 10);
    assert_int_equal(au_pause(m), 0);
    au_skip(m, 1000000);
    assert_int_equal(au_mode_of(m), AU_TONE);
    assert_int_equal(au_resume(m), 0);
    assert_int_equal(au_resume(m), -1);
    au_skip(m, 1000000);
    assert_int_equal(au_mode_of(m), AU_NOTHING);
    au_free(m);
}

static void idle_mixer_renders_silence(void **state)
{
    (void)state;
    au_mixer *m = au_new();
    int16_t lr[512];
    memset(lr, 0x55, sizeof lr);
    au_render(m, lr, 256);
    for (int i = 0; i < 512; i++)
        assert_int_equal(lr[i], 0);
    assert_int_equal(au_pause(m), -1);
    au_free(m);
}

static void noise_is_the_same_after_reset(void **state)
{
    (void)state;
    au_mixer *m = au_new();
    static int16_t a[2 * 4096], b[2 * 4096];
    au_sound(m, 0, true, true, AU_WAVE_NOISE, 3, 25);
    au_render(m, a, 4096);
    au_reset(m);
    au_sound(m, 0, true, true, AU_WAVE_NOISE, 3, 25);
    au_render(m, b, 4096);
    assert_memory_equal(a, b, sizeof a);
    au_free(m);
}

static void user_wave_needs_a_table_and_loads_once(void **state)
{
    (void)state;
    au_mixer *m = au_new();
    static uint16_t t[4096];
    assert_int_equal(au_sound(m, 0, true, true, AU_WAVE_USER, 1, 25), -1);
    for (int k = 0; k < 4096; k++)
        t[k] = k < 2048 ? 4000 : 0;
    assert_int_equal(au_load_user(m, t), 0);
    assert_int_equal(au_load_user(m, t), -1);
    assert_int_equal(au_sound(m, 0, true, false, AU_WAVE_USER, 100, 25), 0);
    int16_t lr[2 * 2000];
    au_render(m, lr, 2000);
    /* after the ramp (16 steps of 44 frames): (4000-2000)*487/2000*16 */
    assert_int_equal(lr[2 * 1000], 487 * 16);
    assert_int_equal(lr[2 * 1000 + 1], 0);
    au_free(m);
}

static void volume_curve_is_logarithmic_0_to_2000(void **state)
{
    (void)state;
    assert_int_equal(au_volume_curve(0), 0);
    assert_int_equal(au_volume_curve(100), 2000);
    assert_int_equal(au_volume_curve(200), 2000);
    for (int v = 1; v <= 100; v++)
        assert_true(au_volume_curve(v) > au_volume_curve(v - 1));
}

/* A stream of n frames that says how many are left (as decode.c's do). */
typedef struct fake_src {
    size_t n, pos;
} fake_src;

static size_t fake_read(void *ctx, int16_t *lr, size_t frames)
{
    fake_src *f = ctx;
    size_t k = f->n - f->pos < frames ? f->n - f->pos : frames;
    for (size_t i = 0; i < k; i++)
        lr[2 * i] = lr[2 * i + 1] = 1000;
    f->pos += k;
    return k;
}

static int64_t fake_left(void *ctx)
{
    fake_src *f = ctx;
    return (int64_t)(f->n - f->pos);
}

static void fake_close(void *ctx)
{
    (void)ctx;
}

/* au_frames_left of a file's stream is the frame the play really ends
 * on, at every rate the sample-and-hold meets, from the start and part
 * way through (the interrupt is posted from it). */
static void stream_frames_left_is_the_end(void **state)
{
    (void)state;
    static const double rates[] = {44100, 22050, 11025, 32000, 48000, 8000, 88200};
    static const size_t sizes[] = {1, 100, 1000, 4097};
    for (size_t r = 0; r < sizeof rates / sizeof rates[0]; r++)
        for (size_t z = 0; z < sizeof sizes / sizeof sizes[0]; z++)
            for (int skip = 0; skip < 2; skip++) {
                au_mixer *m = au_new();
                assert_non_null(m);
                fake_src f = {sizes[z], 0};
                au_stream s = {fake_read, fake_close, &f, rates[r], NULL, fake_left};
                au_play_stream(m, AU_WAV, &s);
                if (skip) {
                    int16_t lr[2 * 7];
                    au_render(m, lr, 7);
                }
                int64_t left = au_frames_left(m);
                if (au_mode_of(m) != AU_WAV) { /* ended within the 7 */
                    au_free(m);
                    continue;
                }
                assert_true(left >= 0);
                assert_int_equal((uint64_t)left, frames_to_end(m, 1000000));
                au_free(m);
            }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(tone_of_250_ms_at_1_khz_lasts_11025_frames),
        cmocka_unit_test(stream_frames_left_is_the_end),
        cmocka_unit_test(skip_ends_a_tone_on_the_same_frame_as_render),
        cmocka_unit_test(skip_keeps_a_paused_tone),
        cmocka_unit_test(idle_mixer_renders_silence),
        cmocka_unit_test(noise_is_the_same_after_reset),
        cmocka_unit_test(user_wave_needs_a_table_and_loads_once),
        cmocka_unit_test(volume_curve_is_logarithmic_0_to_2000),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
