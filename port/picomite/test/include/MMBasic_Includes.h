/* Stand-in of the PicoMite firmware's MMBasic interface as a command module
 * sees it, for host builds of port/picomite only: the declarations of the
 * firmware's core/MMBasic.h, core/MATHS.h and core/Memory.h that
 * Raycaster.c uses (UKTailwind/PicoMite 6.03, rp2350 builds), each with the
 * behaviour of the firmware function it stands for; test/standin*.c
 * implement it. Build with STRUCTENABLED, as the firmware's CMakeLists.txt
 * does for every RP2350 variant. */
#ifndef MMBASIC_INCLUDES_H
#define MMBASIC_INCLUDES_H

#include <stdbool.h>
#include <stdint.h>

/* RP2350 builds: MMFLOAT is double. */
typedef double MMFLOAT;

/* Value types: evaluate()'s *ta, g_vartbl[].type and targ (MMBasic.h). */
#define T_NOTYPE 0x00
#define T_NBR 0x01
#define T_STR 0x02
#define T_INT 0x04
#define T_CONST 0x20
#ifdef STRUCTENABLED
/* g_vartbl[].type of a structure variable; when findvar resolved a member
 * (s.m, s().m) g_StructMemberType holds the member's type, else 0. */
#define T_STRUCT 0x80
extern int g_StructMemberType;
#else
#error "the stand-in is the rp2350 interface: build with -DSTRUCTENABLED"
#endif

/* Array dimensions on rp2350 (configuration.h). */
#define MAXDIM 5

/* findvar() actions. */
#define V_FIND 0x0000
#define V_NOFIND_ERR 0x0200
#define V_EMPTY_OK 0x2000

/* The text after the command keyword (RAY), NUL-terminated. [stand-in] plain
 * text: the firmware tokenises operators and function names inside it (bytes
 * >= 0x80), which a module never looks at itself; the sub-command keywords
 * of RAY are no tokens and stay text. */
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
 * [stand-in] only .type and val.s are declared; the firmware's entry (struct
 * s_vartbl, MMBasic.h) has more fields and g_vartbl is an array there. */
struct s_vartbl {
    unsigned char type;
    union {
        unsigned char *s; /* an array's (or structure's) data */
    } val;
};
extern struct s_vartbl *g_vartbl;
extern int g_VarIndex;

/* If p (after spaces) starts with keyword, case-insensitively and followed by
 * a non-name character (not a letter, digit, '_', '.' or 0x1e), returns the
 * text after it and its spaces; else NULL (MMBasic.c checkstring). */
unsigned char *checkstring(unsigned char *p, unsigned char *keyword);

/* getcsargs(&p, N) declares argbuf, argv[N] and argc in the calling scope and
 * splits *p with MakeCommaSeparatedArgs (the rp2350 form, MMBasic.h and
 * MMBasic.c): spaces outside arguments are dropped, text in quotes or in
 * brackets is kept whole, a ' ends the text. Each argument takes one slot
 * and each comma a slot of its own holding ","; k arguments give argc ==
 * 2k - 1. An empty argument between two commas is an empty string, but none
 * is made before a leading comma or after a trailing one ("5," gives argv
 * "5", "," and argc 2). A slot beyond N raises "Invalid syntax", as does an
 * unclosed quote. Once per scope. */
#define STRINGSIZE 256
void MakeCommaSeparatedArgs(unsigned char **p, int maxargs, unsigned char *argbuf,
                            unsigned char *argv[], int *argc);
#define getcsargs(x, y)                                                        \
    unsigned char argbuf[STRINGSIZE + STRINGSIZE / 2];                         \
    unsigned char *argv[y];                                                    \
    int argc;                                                                  \
    MakeCommaSeparatedArgs(x, y, argbuf, argv, &argc)

/* Evaluates an integer expression (a float is rounded half away from zero,
 * beyond the int64 range "Number too large"); outside min..max raises
 * "~ is invalid (valid is ~ to ~)" with the 64-bit value and bounds
 * (MMBasic.c getint). */
long long int getint(unsigned char *p, long long int min, long long int max);
/* Evaluates a numeric expression; a string raises "Expected a number". */
MMFLOAT getnumber(unsigned char *p);
/* Evaluates an expression (MMBasic.c evaluate). *ta on entry: T_NOTYPE
 * accepts any type; T_NBR or T_INT asks for a number ("Expected a number"
 * for a string) and converts to that type; T_STR asks for a string
 * ("Expected a string"). On return *ta is the type and the value is in *fa,
 * *ia or *sa (length-prefixed string). `flags`: unless it has E_NOERROR the
 * expression must end the text or be followed by ',', ')' or '\''
 * ("Expression syntax"); the type checks are made either way. Returns the
 * text after the expression. */
#define E_NOERROR 1
#define E_ERROR 0
unsigned char *evaluate(unsigned char *p, MMFLOAT *fa, long long int *ia,
                        unsigned char **sa, int *ta, int flags);

/* Finds the variable named at p (an array with empty brackets under
 * V_EMPTY_OK, or one element a(i); a structure member as s.m, s().m or
 * s(i).m), sets g_VarIndex and g_StructMemberType and returns its data:
 * for s().m the member inside element 0, for s(i).m inside element i. With V_NOFIND_ERR an unknown name raises "Cannot find NAME";
 * an array named without brackets or a scalar with them "Array
 * dimensions" (MMBasic.c findvar). */
void *findvar(unsigned char *p, int action);
/* The integer array named at tp (core/MATHS.c parseintegerarray): returns
 * its element count and sets *a1int to element 0; element i is at byte
 * (char *)*a1int + i * *stride. A plain INTEGER array has *stride ==
 * sizeof(int64_t) and dims receives its MAXDIM upper bounds; then a wrong
 * number of dimensions raises "Argument % must be a 1D integer point array"
 * (dimensions 1) and a scalar "Invalid syntax". An INTEGER member of a
 * structure array (s().m) has *stride == the structure's total size, dims is
 * not written and the dimension count is not checked; with stride == NULL it
 * raises "Struct member arrays not supported for this command". Anything
 * else: "Argument % must be an integer array". */
int parseintegerarray(unsigned char *tp, int64_t **a1int, int argno,
                      int dimensions, int *dims, bool ConstantNotAllowed,
                      int *stride);
/* The string array named at tp (core/MATHS.c parsestringarray): returns its
 * element count, sets *a1str and *length (the declared LENGTH); element i
 * starts at a1str + i * (length + 1) and is length-prefixed. Not a STRING
 * array (a structure's string member included): "Argument % must be a
 * string array"; wrong dimensions "Argument % must be a 1D string array". */
int parsestringarray(unsigned char *tp, unsigned char **a1str, int argno,
                     int dimensions, int *dims, bool ConstantNotAllowed,
                     unsigned char *length);

/* Raises a BASIC error and never returns (MMBasic.c error). Format language
 * (not printf): `%` int, `~` int64_t, `\\` int64_t in hex, `$` C string, `@`
 * character, `&` double, `|` a pin name; every other character is literal.
 * The message is cut at 63 characters and at the first byte >= 127.
 * [stand-in] `&` is printed with %g (the firmware's FloatToStr differs) and
 * `|` aborts the test (no pin table); the adapter uses neither. */
void error(char *msg, ...);
/* Raises "Invalid syntax". */
void SyntaxError(void);

/* BASIC heap (core/Memory.c GetMemory): zeroed memory; raises "Not enough
 * Heap memory" instead of returning NULL. FreeMemory(NULL) is ignored.
 * [stand-in] freeing a block twice or one not from GetMemory aborts the test
 * (the firmware ignores it), so such a bug in the adapter is seen. */
void *GetMemory(int size);
void FreeMemory(void *addr);

#endif
