/* Stand-in of the PicoMite firmware's MMBasic interface as a command module
 * sees it (firmware-api.md), for host builds of port/picomite only. Declares
 * what the document lists, plus makeargs/STRINGSIZE that the getcsargs
 * expansion needs; test/standin*.c implement it. */
#ifndef MMBASIC_INCLUDES_H
#define MMBASIC_INCLUDES_H

#include <stdbool.h>
#include <stdint.h>

/* RP2350 builds: MMFLOAT is double. */
typedef double MMFLOAT;

/* Value types: evaluate()'s *ta, g_vartbl[].type and targ. Bit values as in
 * MMBasic; only their distinctness matters to a command module. */
#define T_NOTYPE 0x00
#define T_NBR 0x01
#define T_STR 0x02
#define T_INT 0x04

/* findvar() actions. */
#define V_FIND 0x0000
#define V_NOFIND_ERR 0x0200
#define V_EMPTY_OK 0x2000

/* The text after the command keyword (RAY), NUL-terminated. [stand-in] plain
 * text: the firmware tokenises operators and function names inside it, which
 * a module never looks at itself (it only hands the text on). */
extern unsigned char *cmdline;
/* The text inside RAY( ... ) while fun_ray() runs, NUL-terminated at the
 * closing bracket. */
extern unsigned char *ep;

/* A function's result: iret with targ = T_INT, fret with targ = T_NBR, sret
 * (length-prefixed) with targ = T_STR. */
extern long long int iret;
extern MMFLOAT fret;
extern unsigned char *sret;
extern int targ;

/* The variable table entry findvar() selected: g_vartbl[g_VarIndex].
 * [stand-in] only .type is declared; the firmware's entry has more fields. */
struct s_vartbl {
    unsigned char type;
};
extern struct s_vartbl *g_vartbl;
extern int g_VarIndex;

/* If p (after blanks) starts with keyword, case-insensitively and followed by
 * a non-name character, returns the text after it and its blanks; else NULL. */
unsigned char *checkstring(unsigned char *p, unsigned char *keyword);

/* getcsargs(&p, N) declares argbuf, argv[N] and argc in the calling scope and
 * splits *p at top-level commas: argument i is argv[2 * i], separators take
 * the odd slots, k arguments give argc == 2k - 1 (0 for none). An empty
 * argument (",,") is an empty string. Once per scope. */
#define STRINGSIZE 256
void makeargs(unsigned char **p, int maxargs, unsigned char *argbuf,
              unsigned char *argv[], int *argc, unsigned char *delim);
#define getcsargs(x, y)                                                        \
    unsigned char argbuf[STRINGSIZE + STRINGSIZE / 2];                         \
    unsigned char *argv[y];                                                    \
    int argc;                                                                  \
    makeargs(x, y, argbuf, argv, &argc, (unsigned char *)",")

/* Evaluates an integer expression; outside min..max raises
 * "% is invalid (valid is % to %)". A float is rounded. */
long long int getint(unsigned char *p, long long int min, long long int max);
/* Evaluates a numeric expression; a string raises "Expected a number". */
MMFLOAT getnumber(unsigned char *p);
/* Evaluates any expression. *ta on entry: T_NOTYPE accepts any type, T_NBR,
 * T_INT or T_STR asks for (and converts to) that type. On return *ta is the
 * type and the value is in *fa, *ia or *sa (length-prefixed string). Returns
 * the text after the expression. */
unsigned char *evaluate(unsigned char *p, MMFLOAT *fa, long long int *ia,
                        unsigned char **sa, int *ta, int noerror);

/* Finds the variable named at p (an array with empty brackets under
 * V_EMPTY_OK), sets g_VarIndex and returns its data; with V_NOFIND_ERR an
 * unknown name raises an error, else NULL is returned. */
void *findvar(unsigned char *p, int action);
/* The integer array named at tp: returns its element count and sets *a1int
 * to its data; element i is (*a1int)[i * *stride]. argno (1-based) is used
 * in error messages; dimensions is the number of dimensions required; dims
 * receives the upper bound of each dimension. [stand-in] 5 entries (the
 * firmware's MAXDIM) are written; a caller provides at least 8. */
int parseintegerarray(unsigned char *tp, int64_t **a1int, int argno,
                      int dimensions, int *dims, bool ConstantNotAllowed,
                      int *stride);
/* The string array named at tp: returns its element count, sets *a1str and
 * *length (the declared LENGTH); element i starts at a1str + i * (length + 1)
 * and is length-prefixed. */
int parsestringarray(unsigned char *tp, unsigned char **a1str, int argno,
                     int dimensions, int *dims, bool ConstantNotAllowed,
                     unsigned char *length);

/* Raises a BASIC error and never returns. Format language (not printf): `%`
 * int, `~` int64_t, `$` C string, `@` character, `&` double; every other
 * character is literal. The message is cut to 63 characters. */
void error(char *msg, ...);
/* Raises "Syntax error". */
void SyntaxError(void);

/* BASIC heap: zeroed memory; raises "Not enough memory" instead of returning
 * NULL. Blocks do not survive program end. */
void *GetMemory(int size);
void FreeMemory(void *addr);

#endif
