/* Test-side control of the firmware stand-in: catching error(), registering
 * BASIC variables and arrays, sprite buffers, the framebuffer and the heap.
 * Not part of the firmware interface; only the tests include it. */
#ifndef STANDIN_H
#define STANDIN_H

#include <stddef.h>
#include <stdint.h>

/* Runs fn(); returns NULL when it returned, or the text error() raised (as
 * the firmware's format language rendered it, at most 63 characters; valid
 * until the next call). Not reentrant. */
const char *standin_catch(void (*fn)(void));

/* Runs cmd_ray() on `text` (the part after RAY) or fun_ray() on `text` (the
 * part inside RAY( )); NULL or the error text. fun_ray's result is left in
 * iret / fret / targ (targ is T_INT | T_NBR on entry, as the firmware sets
 * it for "Ray("; a result type outside those aborts the test). */
const char *standin_cmd(void (*cmd)(void), const char *text);
const char *standin_fun(void (*fun)(void), const char *text);

/* Variables for evaluate(), findvar() and the array parsers. `name` is the
 * BASIC name with its suffix ("map%", "rows$", "x!"), matched without regard
 * to case. Values are copied. At most 32 variables. */
void standin_float_var(const char *name, double value);
void standin_int_var(const char *name, long long value);
void standin_str_var(const char *name, const char *value);
/* A 1-D INTEGER array of `count` elements, as DIM a%(count - 1) makes it:
 * parseintegerarray reports a stride of 8 bytes (sizeof(int64_t)). */
void standin_int_array(const char *name, const int64_t *values, int count);
/* A 2-D INTEGER array a%(n0 - 1, n1 - 1), values in memory order. */
void standin_int_array_2d(const char *name, const int64_t *values, int n0, int n1);
/* A 1-D array of `count` structures of `size` bytes each (the structure's
 * total_size), zeroed; returns its data for the test to fill. Members are
 * added with standin_struct_member (type T_INT, T_NBR or T_STR, byte offset
 * inside one element); `name().member` then names the member array, for
 * which parseintegerarray reports the structure's size as the stride. */
unsigned char *standin_struct_array(const char *name, int count, int size);
void standin_struct_member(const char *array, const char *name, int type,
                           int offset);
/* A 1-D STRING array of `count` elements declared LENGTH `length` (1..255). */
void standin_str_array(const char *name, const char *const *values, int count,
                       int length);
/* A 1-D FLOAT array of `count` elements. */
void standin_float_array(const char *name, const double *values, int count);

/* Sprite buffer n (1..64) loaded with a w x h image, one palette index a
 * pixel, packed as the firmware packs it (continuously across rows). */
void standin_sprite_load(int n, int w, int h, const uint8_t *indexes);
void standin_sprite_free(int n);

/* A w x h MODE 2 write framebuffer (zeroed) as WriteBuf, HRes, VRes; w even. */
void standin_display(int w, int h);
/* Only HRes and VRes, leaving WriteBuf NULL (no FRAMEBUFFER CREATE). */
void standin_display_none(int w, int h);

/* Heap: blocks outstanding, bytes outstanding, and a cap on the bytes that
 * may be outstanding (GetMemory raises "Not enough Heap memory" beyond it;
 * (size_t)-1 = no cap). */
int standin_heap_blocks(void);
size_t standin_heap_bytes(void);
void standin_heap_limit(size_t bytes);

/* Forgets every variable, sprite buffer and the framebuffer, lifts the heap
 * cap. Heap blocks stay (the tests check that ray_close freed them). */
void standin_reset(void);

#endif
