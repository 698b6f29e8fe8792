/* lib.h - the MMBasic function library that plugs into the core through the
 * registration table (bas_add_command / bas_add_function), as every other
 * command family does: strings and conversions (lib_str.c), calendar
 * (lib_time.c), MATH (lib_math*.c), SORT and ARRAY (lib_array.c), long
 * strings (lib_long.c). Internal to src/basic. */
#ifndef RAYMITE_LIB_H
#define RAYMITE_LIB_H

#include "bas_int.h"

/* Registers every library name in a new VM; 0 or -1 when out of memory.
 * Called by bas_new. */
int bas_lib_register(bas_vm *vm);

int bas_lib_str_register(bas_vm *vm);
int bas_lib_time_register(bas_vm *vm);
int bas_lib_astro_register(bas_vm *vm); /* LOCATION (lib_astro.c) */
int bas_lib_pins_register(bas_vm *vm);
int bas_lib_mem_register(bas_vm *vm);   /* PEEK, POKE, MEMORY (lib_mem.c) */
int bas_lib_struct_register(bas_vm *vm); /* STRUCT, STRUCT( (lib_struct.c) */
int bas_lib_trace_register(bas_vm *vm);  /* TRACE (lib_trace.c) */
/* RUN's fresh state for the library (the simulated pins). */
void bas_lib_pins_reset(bas_vm *vm);

/* ---- helpers shared by the library files (ext.c) ----------------------- */
/* The tokens [*pc, *end) of the arguments not yet consumed by bas_arg_word:
 * for handlers that parse a variable or an '=' themselves. */
void bas_args_range(bas_args *a, int *pc, int *end);
/* The tokens [*pc, *end) of argument i ("Argument count" if absent). */
void bas_arg_span(bas_args *a, int i, int *pc, int *end);
/* Arguments over the tokens [pc, end) of the same statement (for the
 * inside of a bracket); lives until the end of the statement. */
bas_args *bas_args_sub(bas_args *a, int pc, int end);
/* A string result copied into the statement's memory (a handler's local
 * buffer does not outlive its return). */
bas_value bas_lib_string(bas_vm *vm, const void *s, size_t n);
/* The firmware's "Invalid syntax" (its SyntaxError()). */
_Noreturn void bas_lib_syntax(bas_vm *vm);
/* 1 if argument i is exactly the bare word w (case-insensitive), as the
 * firmware's checkstring() tests a sub-command or option word. */
int bas_arg_is(bas_args *a, int i, const char *w);

/* ---- calendar (fn_misc.c) ---------------------------------------------- */
/* Seconds since 1970-01-01 00:00:00 of the program's clock (the host's
 * calendar plus what DATE$ = / TIME$ = changed). */
int64_t bas_clock_seconds(bas_vm *vm);
int64_t bas_days_from_civil(int64_t y, int m, int d);
void bas_civil_from_days(int64_t z, int *y, int *m, int *d);

#endif
