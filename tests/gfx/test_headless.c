/* The headless platform: virtual clock, frame rules, frame limit, scripted
 * keys and KEYDOWN, break on SIGINT, screenshot (decoded with libpng),
 * recording (decoded with giflib: frames and delays) and output errors. */
#define _POSIX_C_SOURCE 200809L
#include "helpers.h"

#include <dirent.h>
#include <gif_lib.h>
#include <math.h>
#include <png.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "gif_out.h"
#include "plat.h"
#include "png_out.h"

static uint64_t counter;

static uint64_t count_statements(void *ctx)
{
    (void)ctx;
    return counter;
}

typedef struct fixture {
    gfx_state gs;
    plat *p;
    char dir[64];
} fixture;

static plat *open_headless(gfx_state *gs, plat_config *cfg)
{
    cfg->kind = PLAT_HEADLESS;
    char err[256] = "";
    plat *p = plat_create(cfg, gs, err, sizeof err);
    if (!p)
        fail_msg("plat_create: %s", err);
    assert_int_equal(plat_kind_of(p), PLAT_HEADLESS);
    return p;
}

static int setup(void **state)
{
    fixture *f = calloc(1, sizeof *f);
    if (!f)
        return -1;
    mode2(&f->gs);
    strcpy(f->dir, "/tmp/raymite-hl-XXXXXX");
    if (!mkdtemp(f->dir))
        return -1;
    counter = 0;
    *state = f;
    return 0;
}

static void remove_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    char path[512];
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            unlink(path);
        }
    closedir(d);
    rmdir(dir);
}

static int files_in(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        n += e->d_name[0] != '.';
    if (d)
        closedir(d);
    return n;
}

static int teardown(void **state)
{
    fixture *f = *state;
    plat_destroy(f->p);
    gfx_free(&f->gs);
    remove_dir(f->dir);
    free(f);
    return 0;
}

static void clock_counts_pauses_frame_waits_and_statements(void **state)
{
    fixture *f = *state;
    plat_config cfg = {0};
    cfg.statements = count_statements;
    counter = 1000; /* statements before the platform existed do not count */
    f->p = open_headless(&f->gs, &cfg);
    assert_true(plat_now_ms(f->p) == 0.0);
    counter += 1000;
    assert_true(fabs(plat_now_ms(f->p) - 5.0) < 1e-9);
    plat_pause(f->p, 10);
    assert_true(fabs(plat_now_ms(f->p) - 15.0) < 1e-9);
    plat_frame_wait(f->p);
    assert_true(fabs(plat_now_ms(f->p) - 1000.0 / 60) < 1e-9);
    plat_frame_wait(f->p); /* exactly on a boundary: a whole tick */
    assert_true(fabs(plat_now_ms(f->p) - 2000.0 / 60) < 1e-9);
    plat_pause(f->p, 0.2);
    assert_true(fabs(plat_now_ms(f->p) - (2000.0 / 60 + 0.2)) < 1e-9);
    plat_pause(f->p, -5); /* the caller range-checks; nothing happens */
    assert_true(fabs(plat_now_ms(f->p) - (2000.0 / 60 + 0.2)) < 1e-9);
    plat_pause(f->p, 1e300); /* saturates instead of overflowing */
    assert_true(plat_now_ms(f->p) > 1e12);
    assert_int_equal(plat_stop_reason(f->p), PLAT_RUNNING);
}

static void frames_are_copies_to_n_and_ticks_that_drew_on_n(void **state)
{
    fixture *f = *state;
    plat_config cfg = {0};
    f->p = open_headless(&f->gs, &cfg);
    gfx_take_n_drawn(&f->gs); /* forget MODE's clear */
    plat_pause(f->p, 100);
    assert_int_equal(plat_frames(f->p), 0); /* nothing drawn */
    gfx_pixel(&f->gs, 1, 1, 0xFF0000);
    plat_poll(f->p);
    assert_int_equal(plat_frames(f->p), 0); /* the tick has not ended */
    plat_pause(f->p, 20);
    assert_int_equal(plat_frames(f->p), 1);
    plat_pause(f->p, 100);
    assert_int_equal(plat_frames(f->p), 1);
    assert_int_equal(gfx_fb_create(&f->gs, GFX_BUF_F), GFX_OK);
    assert_int_equal(gfx_fb_write(&f->gs, GFX_BUF_F), GFX_OK);
    gfx_cls(&f->gs, 0x00FF00);
    plat_pause(f->p, 100);
    assert_int_equal(plat_frames(f->p), 1); /* F is not shown */
    bool to_n;
    assert_int_equal(gfx_fb_copy(&f->gs, GFX_BUF_F, GFX_BUF_N, &to_n), GFX_OK);
    assert_true(to_n);
    plat_copy_to_n(f->p);
    assert_int_equal(plat_frames(f->p), 2);
    plat_pause(f->p, 100); /* the copy's tick does not count again */
    assert_int_equal(plat_frames(f->p), 2);
    for (int i = 0; i < 5; i++) { /* several copies in one tick: each counts */
        gfx_fb_copy(&f->gs, GFX_BUF_F, GFX_BUF_N, NULL);
        plat_copy_to_n(f->p);
    }
    assert_int_equal(plat_frames(f->p), 7);
}

static void frame_limit_stops_the_program_normally(void **state)
{
    fixture *f = *state;
    plat_config cfg = {0};
    cfg.max_frames = 2;
    f->p = open_headless(&f->gs, &cfg);
    plat_copy_to_n(f->p);
    assert_int_equal(plat_stop_reason(f->p), PLAT_RUNNING);
    plat_copy_to_n(f->p);
    assert_int_equal(plat_stop_reason(f->p), PLAT_STOP_FRAMES);
    plat_copy_to_n(f->p);
    assert_int_equal(plat_frames(f->p), 2);
}

static void scripted_keys_arrive_at_their_tick_and_are_held(void **state)
{
    fixture *f = *state;
    plat_config cfg = {0};
    cfg.keys = "2:a 3:b*3 5:ESC";
    f->p = open_headless(&f->gs, &cfg);
    assert_int_equal(plat_key_pop(f->p), -1);
    assert_int_equal(plat_keydown(f->p, 0), 0);
    plat_pause(f->p, 2000.0 / 60);
    assert_int_equal(plat_keydown(f->p, 0), 1);
    assert_int_equal(plat_keydown(f->p, 1), 'a');
    assert_int_equal(plat_key_pop(f->p), 'a');
    assert_int_equal(plat_key_pop(f->p), -1); /* queued once */
    plat_pause(f->p, 1000.0 / 60);            /* tick 3 */
    assert_int_equal(plat_keydown(f->p, 0), 1);
    assert_int_equal(plat_keydown(f->p, 1), 'b');
    assert_int_equal(plat_keydown(f->p, 2), 0);
    plat_pause(f->p, 2000.0 / 60); /* tick 5 */
    assert_int_equal(plat_keydown(f->p, 0), 2);
    assert_int_equal(plat_keydown(f->p, 1), 'b');
    assert_int_equal(plat_keydown(f->p, 2), 27);
    assert_int_equal(plat_keydown(f->p, 7), 0);
    assert_int_equal(plat_keydown(f->p, 8), 0);
    assert_int_equal(plat_keydown(f->p, 9), 0);
    plat_key_flush(f->p); /* what KEYDOWN does to the queue */
    assert_int_equal(plat_key_pop(f->p), -1);
    plat_pause(f->p, 1000.0 / 60); /* tick 6: b let go, ESC moves up */
    assert_int_equal(plat_keydown(f->p, 0), 0);
    plat_pause(f->p, 1000);
    assert_int_equal(plat_key_pop(f->p), -1);
}

static void a_long_pause_still_delivers_every_key(void **state)
{
    fixture *f = *state;
    plat_config cfg = {0};
    cfg.keys = "10:x 20:y 30:z*100";
    f->p = open_headless(&f->gs, &cfg);
    plat_pause(f->p, 1000); /* tick 60 */
    assert_int_equal(plat_key_pop(f->p), 'x');
    assert_int_equal(plat_key_pop(f->p), 'y');
    assert_int_equal(plat_key_pop(f->p), 'z');
    assert_int_equal(plat_keydown(f->p, 0), 1); /* z held until tick 130 */
    assert_int_equal(plat_keydown(f->p, 1), 'z');
}

static void sigint_is_a_break(void **state)
{
    fixture *f = *state;
    plat_config cfg = {0};
    f->p = open_headless(&f->gs, &cfg);
    assert_int_equal(plat_stop_reason(f->p), PLAT_RUNNING);
    raise(SIGINT);
    assert_int_equal(plat_stop_reason(f->p), PLAT_STOP_BREAK);
}

static void malformed_key_script_fails_create_with_one_line(void **state)
{
    fixture *f = *state;
    plat_config cfg = {0};
    cfg.kind = PLAT_HEADLESS;
    cfg.keys = "1:a 2:bogus";
    char err[128];
    assert_null(plat_create(&cfg, &f->gs, err, sizeof err));
    assert_string_equal(err, "bad key script item '2:bogus': unknown key");
}

/* Reads a PNG back as RGB. */
static uint8_t *read_png(const char *path, int *w, int *h)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path))
        return NULL;
    img.format = PNG_FORMAT_RGB;
    uint8_t *buf = malloc(PNG_IMAGE_SIZE(img));
    if (!buf || !png_image_finish_read(&img, NULL, buf, 0, NULL)) {
        free(buf);
        return NULL;
    }
    *w = (int)img.width;
    *h = (int)img.height;
    return buf;
}

static void screenshot_is_the_last_presented_frame(void **state)
{
    fixture *f = *state;
    char path[128];
    snprintf(path, sizeof path, "%s/shot.png", f->dir);
    plat_config cfg = {0};
    cfg.screenshot = path;
    f->p = open_headless(&f->gs, &cfg);
    gfx_cls(&f->gs, 0xFF0000);
    gfx_pixel(&f->gs, 5, 7, 0x00AA00); /* MIDGREEN, shown as 00AA00 */
    plat_copy_to_n(f->p);
    gfx_cls(&f->gs, 0x0000FF); /* drawn after the frame, in the same tick */
    assert_int_equal(files_in(f->dir), 0);
    char err[256];
    assert_int_equal(plat_finish(f->p, err, sizeof err), 0);
    int w, h;
    uint8_t *rgb = read_png(path, &w, &h);
    assert_non_null(rgb);
    assert_int_equal(w, 320);
    assert_int_equal(h, 240);
    assert_int_equal(rgb[0], 0xFF);
    assert_int_equal(rgb[2], 0x00);
    const uint8_t *p57 = rgb + (7 * 320 + 5) * 3;
    assert_int_equal(p57[0], 0x00);
    assert_int_equal(p57[1], 0xAA);
    assert_int_equal(p57[2], 0x00);
    free(rgb);
    assert_int_equal(files_in(f->dir), 1); /* no temporary left */
}

typedef struct decoded_gif {
    GifFileType *gif;
    int w, h;
} decoded_gif;

static int gif_delay(GifFileType *g, int i)
{
    GraphicsControlBlock gcb;
    assert_int_equal(DGifSavedExtensionToGCB(g, i, &gcb), GIF_OK);
    assert_int_equal(gcb.DisposalMode, DISPOSE_DO_NOT);
    return gcb.DelayTime;
}

/* Paints image i of g onto canvas (w x h indexes). */
static void gif_paint(GifFileType *g, int i, uint8_t *canvas)
{
    SavedImage *im = &g->SavedImages[i];
    GifImageDesc *d = &im->ImageDesc;
    for (int y = 0; y < d->Height; y++)
        for (int x = 0; x < d->Width; x++)
            canvas[(d->Top + y) * g->SWidth + d->Left + x] =
                im->RasterBits[y * d->Width + x];
}

static void recording_keeps_the_program_pace_in_centiseconds(void **state)
{
    fixture *f = *state;
    char path[128];
    snprintf(path, sizeof path, "%s/rec.gif", f->dir);
    plat_config cfg = {0};
    cfg.record = path;
    f->p = open_headless(&f->gs, &cfg);
    gfx_cls(&f->gs, 0xFF0000);
    plat_copy_to_n(f->p);           /* frame 0 at 0 ms */
    plat_pause(f->p, 100);
    gfx_cls(&f->gs, 0x00FF00);
    plat_pause(f->p, 50);           /* frame 1 at the tick end 116.7 ms */
    plat_pause(f->p, 200);          /* 350 ms */
    gfx_box(&f->gs, 10, 20, 3, 2, 0, 0, 0x0000FF);
    plat_copy_to_n(f->p);           /* frame 2 at 350 ms */
    gfx_cls(&f->gs, 0xFFFFFF);
    plat_copy_to_n(f->p);           /* same centisecond: replaces frame 2 */
    gfx_box(&f->gs, 10, 20, 3, 2, 0, 0, 0x0000FF);
    gfx_cls(&f->gs, 0xFFFFFF);
    plat_pause(f->p, 10);
    plat_copy_to_n(f->p);           /* identical: extends it */
    assert_int_equal(files_in(f->dir), 1); /* only the temporary */
    char err[256];
    assert_int_equal(plat_finish(f->p, err, sizeof err), 0);
    assert_int_equal(files_in(f->dir), 1);
    int e;
    GifFileType *g = DGifOpenFileName(path, &e);
    assert_non_null(g);
    assert_int_equal(DGifSlurp(g), GIF_OK);
    assert_int_equal(g->SWidth, 320);
    assert_int_equal(g->SHeight, 240);
    assert_int_equal(g->ImageCount, 3);
    /* 0 -> 12 -> 35 -> end 38 (360 ms + a tick = 376.7 ms) */
    assert_int_equal(gif_delay(g, 0), 12);
    assert_int_equal(gif_delay(g, 1), 23);
    assert_int_equal(gif_delay(g, 2), 3);
    ColorMapObject *map = g->SColorMap;
    assert_non_null(map);
    assert_int_equal(map->Colors[2].Green, 0x55);
    uint8_t *canvas = calloc(320 * 240, 1);
    assert_non_null(canvas);
    gif_paint(g, 0, canvas);
    assert_int_equal(canvas[0], 8);
    assert_int_equal(canvas[320 * 240 - 1], 8);
    gif_paint(g, 1, canvas);
    assert_int_equal(canvas[1234], 6);
    gif_paint(g, 2, canvas);
    assert_int_equal(canvas[20 * 320 + 10], 15);
    assert_int_equal(canvas[0], 15);
    free(canvas);
    DGifCloseFile(g, &e);
}

static void recording_scales_and_splits_nothing_short(void **state)
{
    fixture *f = *state;
    char path[128];
    snprintf(path, sizeof path, "%s/big.gif", f->dir);
    plat_config cfg = {0};
    cfg.record = path;
    cfg.scale = 2;
    f->p = open_headless(&f->gs, &cfg);
    gfx_pixel(&f->gs, 1, 0, 0xFFFFFF);
    plat_copy_to_n(f->p);
    gfx_pixel(&f->gs, 319, 239, 0xFFFFFF);
    plat_pause(f->p, 1000.0 / 60 * 3); /* drawn in tick 0: frame at 1/60 s */
    char err[256];
    assert_int_equal(plat_finish(f->p, err, sizeof err), 0);
    int e;
    GifFileType *g = DGifOpenFileName(path, &e);
    assert_non_null(g);
    assert_int_equal(DGifSlurp(g), GIF_OK);
    assert_int_equal(g->SWidth, 640);
    assert_int_equal(g->SHeight, 480);
    assert_int_equal(g->ImageCount, 2);
    SavedImage *im0 = &g->SavedImages[0];
    assert_int_equal(im0->RasterBits[2], 15); /* (1,0) scaled: x 2..3 */
    assert_int_equal(im0->RasterBits[3], 15);
    assert_int_equal(im0->RasterBits[640 + 3], 15);
    assert_int_equal(im0->RasterBits[4], 0);
    /* the second frame is just the changed 1-pixel area, scaled */
    GifImageDesc *d = &g->SavedImages[1].ImageDesc;
    assert_int_equal(d->Left, 638);
    assert_int_equal(d->Top, 478);
    assert_int_equal(d->Width, 2);
    assert_int_equal(d->Height, 2);
    assert_int_equal(gif_delay(g, 0), 2);  /* 0 -> 1.67 cs rounds to 2 */
    assert_int_equal(gif_delay(g, 1), 3);  /* 2 -> end 50 ms = 5 */
    DGifCloseFile(g, &e);
}

static void outputs_that_cannot_be_written_are_refused(void **state)
{
    fixture *f = *state;
    plat_config cfg = {0};
    cfg.kind = PLAT_HEADLESS;
    char err[256];
    cfg.record = f->dir;
    assert_null(plat_create(&cfg, &f->gs, err, sizeof err));
    char want[256];
    snprintf(want, sizeof want, "cannot write %s: it is a directory", f->dir);
    assert_string_equal(err, want);
    cfg.record = NULL;
    cfg.screenshot = f->dir;
    assert_null(plat_create(&cfg, &f->gs, err, sizeof err));
    assert_string_equal(err, want);
    cfg.screenshot = "/nonexistent-raymite/x.png";
    assert_null(plat_create(&cfg, &f->gs, err, sizeof err));
    assert_string_equal(err, "cannot write /nonexistent-raymite/x.png: "
                             "No such file or directory");
    cfg.screenshot = NULL;
    cfg.record = "/nonexistent-raymite/x.gif";
    assert_null(plat_create(&cfg, &f->gs, err, sizeof err));
    assert_string_equal(err, "cannot write /nonexistent-raymite/x.gif: "
                             "No such file or directory");
}

static void unfinished_recording_leaves_no_file(void **state)
{
    fixture *f = *state;
    char path[128];
    snprintf(path, sizeof path, "%s/rec.gif", f->dir);
    plat_config cfg = {0};
    cfg.record = path;
    f->p = open_headless(&f->gs, &cfg);
    plat_copy_to_n(f->p);
    assert_int_equal(files_in(f->dir), 1);
    plat_destroy(f->p);
    f->p = NULL;
    assert_int_equal(files_in(f->dir), 0);
}

static void gif_write_failure_is_one_clear_line(void **state)
{
    (void)state;
    char buf[200];
    FILE *mem = fmemopen(buf, sizeof buf, "w");
    assert_non_null(mem);
    setvbuf(mem, NULL, _IONBF, 0);
    char err[256];
    plat_gif *g = plat_gif_open_stream(mem, 1, err, sizeof err);
    assert_non_null(g);
    uint8_t frame[160 * 100];
    for (size_t i = 0; i < sizeof frame; i++)
        frame[i] = (uint8_t)(i * 37 + (i >> 5)); /* does not compress */
    plat_gif_frame(g, frame, 320, 100, 160, 0);
    plat_gif_frame(g, frame + 1, 320, 90, 160, 10);
    assert_int_equal(plat_gif_close(g, 20, err, sizeof err), -1);
    assert_memory_equal(err, "cannot write stream: ", 21);
    assert_true(strlen(err) > 21);
    fclose(mem);
}

int main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
    const struct CMUnitTest tests[] = {
        T(clock_counts_pauses_frame_waits_and_statements),
        T(frames_are_copies_to_n_and_ticks_that_drew_on_n),
        T(frame_limit_stops_the_program_normally),
        T(scripted_keys_arrive_at_their_tick_and_are_held),
        T(a_long_pause_still_delivers_every_key),
        T(sigint_is_a_break),
        T(malformed_key_script_fails_create_with_one_line),
        T(screenshot_is_the_last_presented_frame),
        T(recording_keeps_the_program_pace_in_centiseconds),
        T(recording_scales_and_splits_nothing_short),
        T(outputs_that_cannot_be_written_are_refused),
        T(unfinished_recording_leaves_no_file),
        cmocka_unit_test(gif_write_failure_is_one_clear_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
