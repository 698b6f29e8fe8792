/* Shared helpers of the adapter's tests (see fixture.h). */
#include "fixture.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char text[512];

static const char *run(void (*fn)(void), const char *fmt, va_list ap)
{
    vsnprintf(text, sizeof text, fmt, ap);
    return fn == cmd_ray ? standin_cmd(cmd_ray, text) : standin_fun(fun_ray, text);
}

const char *ray_cmd(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const char *r = run(cmd_ray, fmt, ap);
    va_end(ap);
    return r;
}

const char *ray_fun(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const char *r = run(fun_ray, fmt, ap);
    va_end(ap);
    return r;
}

void fixture_cmd_ok(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const char *r = run(cmd_ray, fmt, ap);
    va_end(ap);
    if (r)
        fail_msg("%s:%d: RAY %s raised \"%s\"", file, line, text, r);
}

static void expect(const char *file, int line, const char *what,
                   const char *expected, const char *got)
{
    if (!got)
        fail_msg("%s:%d: %s succeeded, expected \"%s\"", file, line, what, expected);
    if (strcmp(got, expected) != 0)
        fail_msg("%s:%d: %s raised \"%s\", expected \"%s\"", file, line, what,
                 got, expected);
}

void fixture_cmd_fails(const char *file, int line, const char *expected,
                       const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const char *r = run(cmd_ray, fmt, ap);
    va_end(ap);
    char what[600];
    snprintf(what, sizeof what, "RAY %s", text);
    expect(file, line, what, expected, r);
}

void fixture_fun_fails(const char *file, int line, const char *expected,
                       const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const char *r = run(fun_ray, fmt, ap);
    va_end(ap);
    char what[600];
    snprintf(what, sizeof what, "RAY(%s)", text);
    expect(file, line, what, expected, r);
}

long long fixture_fun_int(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const char *r = run(fun_ray, fmt, ap);
    va_end(ap);
    if (r)
        fail_msg("%s:%d: RAY(%s) raised \"%s\"", file, line, text, r);
    if (targ != T_INT)
        fail_msg("%s:%d: RAY(%s) returned type %d, not an integer", file, line,
                 text, targ);
    return iret;
}

double fixture_fun_float(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const char *r = run(fun_ray, fmt, ap);
    va_end(ap);
    if (r)
        fail_msg("%s:%d: RAY(%s) raised \"%s\"", file, line, text, r);
    if (targ != T_NBR)
        fail_msg("%s:%d: RAY(%s) returned type %d, not a float", file, line,
                 text, targ);
    return fret;
}

/* ---- the direct engine ---------------------------------------------------- */
static void *direct_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    return malloc(bytes);
}

static void direct_release(void *ctx, void *block)
{
    (void)ctx;
    free(block);
}

void direct_open(ray_state *st)
{
    ray_alloc mem = {direct_alloc, direct_release, NULL};
    ray_init(st, &mem);
}

void direct_close(ray_state *st)
{
    ray_shutdown(st);
}

typedef struct image {
    int w, h;
    uint8_t *pixels;
} image;

static image images[MAXBLITBUF + 1];

void fixture_sprite_free(int n)
{
    free(images[n].pixels);
    memset(&images[n], 0, sizeof images[n]);
    standin_sprite_free(n);
}

void fixture_sprite(int n, int w, int h, const uint8_t *indexes)
{
    fixture_sprite_free(n);
    size_t count = (size_t)w * (size_t)h;
    uint8_t *packed = calloc(1, (count + 1) / 2);
    assert_non_null(packed);
    for (size_t i = 0; i < count; i++)
        packed[i / 2] |= (uint8_t)((indexes[i] & 15u) << (i & 1 ? 4 : 0));
    images[n] = (image){w, h, packed};
    standin_sprite_load(n, w, h, indexes);
}

static bool direct_image(void *ctx, int n, ray_image *img)
{
    (void)ctx;
    if (n < 1 || n > MAXBLITBUF || !images[n].pixels)
        return false;
    img->w = images[n].w;
    img->h = images[n].h;
    img->pixels = images[n].pixels;
    return true;
}

ray_sprite_src direct_sprites(int transparent)
{
    ray_sprite_src src = {direct_image, NULL, transparent};
    return src;
}

/* ---- setup and teardown -------------------------------------------------------- */
int fixture_setup(void **state)
{
    (void)state;
    ray_close();
    for (int n = 1; n <= MAXBLITBUF; n++)
        fixture_sprite_free(n);
    standin_reset();
    return 0;
}

int fixture_teardown(void **state)
{
    (void)state;
    ray_close();
    for (int n = 1; n <= MAXBLITBUF; n++)
        fixture_sprite_free(n);
    standin_reset();
    if (standin_heap_blocks() != 0) {
        print_error("ray_close left %d heap blocks (%zu bytes)\n",
                    standin_heap_blocks(), standin_heap_bytes());
        return -1;
    }
    return 0;
}
