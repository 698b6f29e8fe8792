/* Shared helpers of the adapter's tests: run RAY commands and functions
 * through the stand-in and assert on the outcome, and a directly driven
 * engine (heap-backed) to compare the adapter with. */
#ifndef PORT_FIXTURE_H
#define PORT_FIXTURE_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "MMBasic_Includes.h"
#include "Draw.h"
#include "Hardware_Includes.h"
#include "Raycaster.h"
#include "standin.h"

/* The engine under the name the port build gives its ray_close. */
#define ray_close ray_engine_close
#include "raymite/ray.h"
#undef ray_close

/* RAY <text> (printf-formatted): NULL on success or the error text. */
const char *ray_cmd(const char *fmt, ...);
/* RAY(<text>): NULL on success or the error text. */
const char *ray_fun(const char *fmt, ...);

/* Assert that RAY <text> succeeds / raises exactly `expected`. */
#define CMD_OK(...) fixture_cmd_ok(__FILE__, __LINE__, __VA_ARGS__)
#define CMD_FAILS(expected, ...)                                               \
    fixture_cmd_fails(__FILE__, __LINE__, expected, __VA_ARGS__)
#define FUN_FAILS(expected, ...)                                               \
    fixture_fun_fails(__FILE__, __LINE__, expected, __VA_ARGS__)
/* RAY(<text>) asserted to succeed with an integer / float result. */
#define FUN_INT(...) fixture_fun_int(__FILE__, __LINE__, __VA_ARGS__)
#define FUN_FLOAT(...) fixture_fun_float(__FILE__, __LINE__, __VA_ARGS__)

void fixture_cmd_ok(const char *file, int line, const char *fmt, ...);
void fixture_cmd_fails(const char *file, int line, const char *expected,
                       const char *fmt, ...);
void fixture_fun_fails(const char *file, int line, const char *expected,
                       const char *fmt, ...);
long long fixture_fun_int(const char *file, int line, const char *fmt, ...);
double fixture_fun_float(const char *file, int line, const char *fmt, ...);

/* cmocka setup/teardown: a clean stand-in and a closed raycaster; teardown
 * also checks that ray_close() returned every heap block. */
int fixture_setup(void **state);
int fixture_teardown(void **state);

/* A directly driven engine over malloc, for comparisons. */
void direct_open(ray_state *st);
void direct_close(ray_state *st);
/* Sprite buffer n for both sides: loaded into the stand-in's spritebuff and
 * kept (packed the same way) for direct_sprites(). */
void fixture_sprite(int n, int w, int h, const uint8_t *indexes);
void fixture_sprite_free(int n);
ray_sprite_src direct_sprites(int transparent);

#endif
