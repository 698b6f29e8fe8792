/* bas_int.h - the interpreter's internal types: tokens, symbols, variables,
 * frames and the bas_vm instance that holds all state (the core has no
 * global or static mutable data). Not for use outside src/basic. */
#ifndef RAYMITE_BAS_INT_H
#define RAYMITE_BAS_INT_H

#include "bas.h"

#include <setjmp.h>
#include <signal.h>
#include <stdint.h>
#include <string.h>

/* ---- limits (firmware values for the RP2350 VGA/HDMI builds) ---------- */
#define MAXSTR 255          /* string length */
#define MAXNAME 32          /* identifier length */
#define MAXDIM 5            /* array dimensions */
#define MAXFOR 20           /* nested FOR loops */
#define MAXDO 20            /* nested DO loops */
#define MAXGOSUB 50         /* nested GOSUB */
#define MAXCALL 50          /* nested SUB/FUNCTION calls */
#define MAXARGS 80          /* arguments of one command */
#define MAXPARAMS 40        /* parameters of one SUB/FUNCTION */
#define MAXLOCALS 2048      /* local variables alive at once */
#define MAXLINE 255         /* physical line length after tab expansion */
#define MAXDEPTH 400        /* expression nesting (brackets, unary ops, calls) */
#define MAXLINENO 65001     /* largest line number */
#define MAXERRMSG 63        /* error message length */
/* [compat] array and string storage alive at once, all variables together:
 * the firmware's heap is a few hundred KB; this is far beyond what any
 * PicoMite program can hold, and keeps a program that allocates without
 * end (LOCAL arrays in a recursion) on "Not enough memory" instead of
 * taking the host's memory. */
#define MAXVARMEM ((size_t)256 << 20)

/* ---- value types: bit flags so masks can be tested in one AND ---------- */
enum { T_NONE = 0, T_INT = 1, T_FLT = 2, T_STR = 4, T_STRUCT = 8 };

/* ---- user-defined structures (struct.c): the firmware's limits ---------- */
#define MAXTYPES 32         /* TYPE definitions in one program */
#define MAXMEMBERS 16       /* members of one TYPE */
#define MAXNEST 8           /* member path depth a.b.c... */

typedef struct val {
    int t;
    int64_t i;
    double f;
    const uint8_t *s; /* T_STR: n bytes, in the statement arena or a pool */
    int n;
} val;

/* ---- tokens ------------------------------------------------------------ */
enum {
    TK_END,   /* after the last line */
    TK_EOL,   /* end of one program line */
    TK_COLON, /* statement separator */
    TK_INT,   /* v.i */
    TK_FLT,   /* v.f */
    TK_STR,   /* x = offset in vm->strpool, v.j[0] = length */
    TK_NAME,  /* x = symbol, sub = suffix type (T_*) or 0 */
    TK_KW,    /* x = KW_*, v.j[] = cached jump targets */
    TK_FN,    /* x = FN_* (built-in function; '(' consumed if it takes one) */
    TK_OP,    /* x = OP_* */
    TK_LP,
    TK_RP,
    TK_COMMA,
    TK_SEMI,
    TK_HASH,
    TK_AT,
    TK_CHAR, /* any other character: x = the character */
    TK_BAD   /* a lexical error: x = BADTOK_* raised when evaluated */
};

/* BADTOK_NO_END: a multi-line comment opened and never closed (raised when it runs) */
enum { BADTOK_NAME_LONG = 1, BADTOK_TYPE_PREFIX, BADTOK_LINENO, BADTOK_NO_END };
/* the error message of a TK_BAD token's x */
const char *bas_badtok_text(int x);

typedef struct tok {
    uint8_t k;
    uint8_t sub;
    uint16_t col; /* byte offset of the token in its line's text */
    uint16_t len; /* length of the token's source text */
    uint16_t flags;
    int32_t x;
    union {
        int64_t i;
        double f;
        int32_t j[2];
    } v;
} tok;

/* TRACE LIST remembers this many lines (the firmware's TRACE_BUFF_SIZE) */
#define BAS_TRACE_LINES 128

/* tok.flags */
#define TF_PAREN 1 /* TK_NAME directly followed by '(' (spaces allowed) */
#define TF_DONE 2  /* v.j[0] cache filled */
#define TF_DONE2 4 /* v.j[1] cache filled */
#define TF_LSTART 8 /* the first token of a program line (TRACE, lib_trace.c) */

/* Whether a token opens a bracket: '(' itself, or a built-in function
 * token that swallowed its '(' (TK_FN with TF_PAREN, "ABS("), whose ')'
 * is still a separate token. Every bracket matcher must count both. */
#define TOK_OPENS(t) ((t)->k == TK_LP || ((t)->k == TK_FN && ((t)->flags & TF_PAREN)))

/* Keywords: commands first, then words that only appear inside statements. */
enum {
    KW_NONE,
    KW_PRINT, KW_LET, KW_DIM, KW_LOCAL, KW_STATIC, KW_CONST, KW_ERASE,
    KW_OPTION, KW_IF, KW_ELSEIF, KW_ELSE, KW_ENDIF, KW_DO, KW_LOOP,
    KW_EXITDO, KW_EXITFOR, KW_EXITSUB, KW_EXITFUNCTION, KW_CONTINUEDO,
    KW_CONTINUEFOR, KW_FOR, KW_NEXT, KW_SELECT, KW_CASE, KW_CASEELSE,
    KW_ENDSELECT, KW_GOTO, KW_GOSUB, KW_RETURN, KW_ON, KW_SUB, KW_ENDSUB,
    KW_FUNCTION, KW_ENDFUNCTION, KW_CALL, KW_END, KW_INC, KW_DATA, KW_READ,
    KW_RESTORE, KW_RANDOMIZE, KW_PAUSE, KW_ERROR, KW_REM, KW_EXIT,
    KW_CONTINUE, KW_WHILE, KW_UNTIL, KW_INPUT, KW_LINEINPUT, KW_REDIM, KW_SETTICK, KW_IRETURN,
    KW_THEN, KW_TO, KW_STEP, KW_AS,
    KW_COUNT
};

/* Operators. Binding power: higher binds tighter. */
enum {
    OP_POW, OP_MUL, OP_DIV, OP_IDIV, OP_MOD, OP_ADD, OP_SUB, OP_SHL, OP_SHR,
    OP_NE, OP_LT, OP_GT, OP_LE, OP_GE, OP_EQ, OP_AND, OP_OR, OP_XOR,
    OP_NOT, OP_INV
};

/* Built-in functions. */
enum {
    FN_ABS, FN_INT, FN_FIX, FN_CINT, FN_SGN, FN_SQR, FN_SIN, FN_COS, FN_TAN,
    FN_ATN, FN_ATAN2, FN_ASIN, FN_ACOS, FN_RAD, FN_DEG, FN_PI, FN_EXP,
    FN_LOG, FN_RND, FN_MAX, FN_MIN, FN_CHOICE, FN_BOUND,
    FN_LEN, FN_LEFT, FN_RIGHT, FN_MID, FN_INSTR, FN_UCASE, FN_LCASE, FN_VAL,
    FN_STR, FN_CHR, FN_ASC, FN_HEX, FN_OCT, FN_BIN, FN_SPACE, FN_STRING,
    FN_FORMAT, FN_TAB,
    FN_TIMER, FN_DATE, FN_TIME, FN_POS, FN_ERRNO, FN_ERRMSG,
    FN_COUNT
};

/* Words matched inside statements; interned first so that their symbol
 * number is the enum value (compare t->x == W_SKIP, no string compare). */
enum {
    W_INTEGER, W_FLOAT, W_STRING, W_LENGTH, W_BYVAL, W_BYREF, W_IS,
    W_NOEND, W_SKIP, W_ABORT, W_IGNORE, W_CLEAR, W_EXPLICIT, W_DEFAULT,
    W_BASE, W_ANGLE, W_DEGREES, W_RADIANS, W_NONE, W_ESCAPE,
    W_CONTINUATION, W_LINES, W_ON, W_OFF, W_ENABLE, W_DISABLE, W_SAVE,
    W_CONSOLE, W_BOTH, W_SERIAL, W_SCREEN, W_PRESERVE, W_TYPE, W_INT, W_BREAK,
    W_COUNT
};

/* ---- symbols, variables, routines -------------------------------------- */
typedef struct var var;

typedef struct sym {
    char name[MAXNAME + 1]; /* upper case, no suffix */
    uint8_t len;
    int32_t hnext;    /* hash chain */
    var *global;      /* global variable of this name, or NULL */
    var *local;       /* innermost local binding, or NULL */
    int32_t sub;      /* index in vm->subs, or -1 */
    int32_t label;    /* line index of the label, or -1 */
    int32_t ext_cmd;  /* index in vm->exts, or -1 */
    int32_t ext_fn;   /* index in vm->exts, or -1 */
    int32_t statics;  /* first STATIC var keyed on this routine, or -1 */
    int32_t base;     /* a dotted name "P.X.Y": the symbol "P", else -1 */
    uint8_t dot;      /* ... and the offset of its first '.', else 0 */
} sym;

#define V_CONST 1
#define V_ARRAY 2
#define V_SUFFIX 4  /* created with a type suffix */
#define V_REF 8     /* data belongs to another variable (by-reference) */

struct var {
    uint8_t type;
    uint8_t flags;
    uint8_t ndim;
    uint8_t cap;    /* string capacity (LENGTH), 1..255 */
    int32_t sym;
    int32_t level;  /* 0 for globals */
    var *prev;      /* binding hidden by this local */
    int32_t dim[MAXDIM];
    int32_t count;
    void *data;     /* int64_t*, double* or strings of cap + 1 bytes */
    size_t bytes;   /* of data owned here, counted in bas_vm.var_bytes */
    union {
        int64_t i;
        double f;
    } inl;          /* storage of a numeric scalar */
    var *gnext;     /* all globals (or all statics), for cleanup */
    int32_t owner;  /* STATIC: the routine's sub index */
    int16_t stype;  /* T_STRUCT: index in vm->types */
};

/* A TYPE member: its place in the structure's one block of memory. */
typedef struct smember {
    char name[MAXNAME + 1];
    uint8_t type;             /* T_INT, T_FLT, T_STR or T_STRUCT */
    uint8_t cap;              /* T_STR: LENGTH */
    uint8_t ndim;             /* 0: not an array */
    int16_t stype;            /* T_STRUCT: the nested type */
    int32_t off;              /* bytes from the start of the structure */
    int32_t ub[MAXDIM];       /* upper bounds as written */
    int32_t count;            /* elements (1 when not an array) */
    int32_t esize;            /* bytes of one element */
} smember;

typedef struct stype {
    char name[MAXNAME + 1];
    int32_t nmem;
    smember m[MAXMEMBERS];
    int32_t size;             /* with the end padding */
    int32_t def_line;         /* line index of the TYPE statement */
} stype;

typedef struct param {
    int32_t sym;
    int16_t stype;  /* type T_STRUCT: its TYPE */
    uint8_t type;   /* T_* or T_NONE (use OPTION DEFAULT at call time) */
    uint8_t suffix; /* written with a suffix */
    uint8_t array;
    uint8_t mode;   /* 0 normal, 1 BYVAL, 2 BYREF */
} param;

typedef struct sub {
    int32_t sym;
    uint8_t is_fn;
    uint8_t type;      /* FUNCTION return type, T_NONE = OPTION DEFAULT */
    uint8_t suffix;
    int16_t stype;     /* FUNCTION ... AS a TYPE: its index */
    int32_t def_pc;    /* the SUB/FUNCTION token */
    int32_t body_pc;   /* first token after the definition line */
    int32_t end_pc;    /* the END SUB / END FUNCTION token */
    int32_t after_pc;  /* first token after the END line's statement */
    int32_t nparams;   /* -1 until the parameter list is parsed */
    param *params;
} sub;

typedef struct ext {
    bas_cmd_fn cmd;
    bas_fun_fn fun;
    void *cmd_ud;
    void *fun_ud;
    unsigned flags;
    uint8_t suffix;
} ext;

/* Whether name token t, whose symbol s has the extension function e, is
 * spelt as that function: the same type suffix, or `$` on MM.INFO. */
static inline int bas_ext_suffix_fits(const sym *s, const ext *e, const tok *t)
{
    return e->suffix == t->sub ||
           (e->suffix == 0 && t->sub == T_STR && s->len == 7 && !memcmp(s->name, "MM.INFO", 7));
}

typedef struct line {
    int32_t src_no;   /* 1-based line number in the file; -1 in the
                         library, 0 on a prompt / EVAL line */
    int32_t first;    /* first token */
    int32_t text;     /* offset of the processed text in vm->text */
    int32_t text_len;
    int32_t number;   /* BASIC line number or 0 */
} line;

/* ---- run-time stacks ---------------------------------------------------- */
typedef struct forent {
    void *p;        /* the loop variable's storage */
    uint8_t type;   /* T_INT or T_FLT */
    int32_t sym;
    int32_t for_pc;
    int32_t body_pc;
    int64_t ilim, istep;
    double flim, fstep;
} forent;

typedef struct doent {
    int32_t do_pc;
    int32_t loop_pc; /* the LOOP token */
    uint8_t top_cond;
} doent;

enum { FR_GOSUB, FR_SUB, FR_FN };

typedef struct frame {
    uint8_t kind;
    int32_t sub;
    int32_t ret_pc;
    int32_t local_base;
    int32_t for_base;
    int32_t do_base;
    int32_t level_save;
} frame;

/* Statement-lifetime string memory: a bump allocator over chained blocks,
 * reset to a mark after each statement. */
typedef struct ablock {
    struct ablock *next;
    size_t used, size;
    uint8_t mem[];
} ablock;

typedef struct amark {
    ablock *b;
    size_t used;
} amark;

typedef struct catcher {
    jmp_buf jb;
    struct catcher *outer;
} catcher;

enum { THROW_ERROR = 1, THROW_END, THROW_BREAK, THROW_BUDGET, THROW_TRAP,
       THROW_NOINPUT, THROW_REPLACE,
       THROW_SUSPEND, /* to the innermost block: a stop kept resumable (susp.c) */
       THROW_ABANDON  /* to the top: a kept stop was given up at its prompt */ };

struct bas_vm {
    bas_host host;
    void *user;

    /* program */
    tok *toks;
    int32_t ntoks, captoks;
    line *lines;
    int32_t nlines, caplines;
    char *text;          /* processed line texts */
    size_t ntext, captext;
    uint8_t *strpool;    /* string literals */
    size_t nstrpool, capstrpool;
    int32_t *datas;      /* pc of each DATA keyword, program order */
    int32_t ndatas, capdatas;
    char *lib;           /* bas_set_library's text (owned), NULL: none */
    size_t lib_len;
    int lib_off;         /* bas_use_library(vm, 0) */
    int32_t lib_end;     /* the library's lines come first: the pc after
                            them (0 without a library) */
    int32_t lib_datas;   /* DATA statements among them: READ starts after */
    int loaded;
    char *repl;          /* bas_replace_program: the next program's text */
    size_t repl_len;
    int repl_keep;       /* 1: CHAIN (keep the variables), 0: RUN */

    /* symbols */
    sym *syms;
    int32_t nsyms, capsyms;
    int32_t *hash;       /* 1024 buckets */
    sub *subs;
    int32_t nsubs, capsubs;
    stype *types;        /* TYPE definitions (struct.c), MAXTYPES slots */
    int32_t ntypes;
    ext *exts;
    int32_t nexts, capexts;

    /* variables */
    var *globals;        /* chain of all globals */
    var *locals;         /* MAXLOCALS slots */
    int32_t nlocals;
    int32_t level;       /* current call level (0 = main program) */
    var *statics;        /* STATIC variables (globals keyed per routine) */
    size_t var_bytes;    /* array and string storage alive, <= MAXVARMEM */

    /* options (reset at RUN) */
    uint8_t opt_explicit, opt_default, opt_base, opt_degrees, opt_escape;
    uint8_t opt_nocheck; /* OPTION NOCHECK ON: no interrupt checks (kept over RUN, as there) */
    int opt_break; /* OPTION BREAK: the key code that stops a run (0 none) */
    uint8_t opt_continuation, opt_strict;
    uint8_t array_made;  /* an array was dimensioned (OPTION BASE check) */

    /* stacks */
    forent fors[MAXFOR];
    int32_t nfors, for_base;
    doent dos[MAXDO];
    int32_t ndos, do_base;
    frame frames[MAXCALL + MAXGOSUB + 1];
    int32_t nframes, ncalls, ngosubs;
    int32_t depth;       /* expression nesting */

    /* execution */
    int32_t stmt_pc;     /* first token of the running statement */
    int32_t err_pc;      /* >= 0: report errors at this line instead */
    int32_t then_else;   /* set by a true single-line IF that has an ELSE */
    int noend;           /* END NOEND: do not run MM.END */
    char *end_cmd;       /* END cmd$: run at the prompt afterwards (malloc'd) */
    /* the statement loop calls slow_check when nstmt reaches check_at:
     * at poll_at (break key, budget, host poll: every BAS_POLL_INTERVAL
     * statements), or at every statement while interrupts may be due */
    uint64_t nstmt, budget, check_at, poll_at;
    volatile sig_atomic_t brk;
    catcher *catch;      /* innermost catch point */
    catcher *top_catch;

    /* error trapping */
    int on_error;        /* 0 abort, 1 ignore */
    int64_t skip;        /* ON ERROR SKIP statements left (+1) */
    int64_t errno_;
    char errmsg[MAXERRMSG + 1];
    char lasterr[MAXERRMSG + 1];
    int lasterr_line;

    /* DATA pointer: index in datas and token pc of the next item */
    int32_t data_idx, data_pc;
    int32_t data_save_idx[8], data_save_pc[8];
    int nsave;

    /* channels: the files layer's hook, and one byte of console input
     * read ahead by EOF(#0) (-1: none) */
    bas_channels chans;
    int have_chans;
    int in_peek;
    int skip_lf;         /* the last console line ended at CR */
    char in_char;        /* INKEY$'s result until the core copies it */
    int out_ch;          /* PRINT #n running: obuf holds channel n's bytes */
    int out_col_save;    /* the console column meanwhile */

    /* output */
    int col;             /* tracked 0-based output column */
    char obuf[512];
    int nobuf;

    /* the library's state (lib_*.c) */
    uint64_t lib_flags;  /* FLAG() / FLAGS / MM.FLAGS, cleared by RUN/CHAIN */
    uint32_t lib_mt[624]; /* MATH RAND's Mersenne Twister (lib_marr.c) */
    int lib_mt_index, lib_mt_seeded;
    uint8_t lib_pin_mode[30], lib_pin_level[30], lib_pin_pull[30]; /* GP0-29 */

    /* clocks, rng */
    double timer_base;
    int64_t clock_offset_s; /* DATE$= / TIME$= adjustment */
    uint64_t rng[4];

    /* SETTICK timers (st_event.c): ticks_on counts the enabled ones, so
     * the statement loop tests one word when none is */
    struct tick {
        double period_ms, next_ms;
        int32_t sub;       /* SUB index, or -1 for a label target */
        int32_t target_pc; /* label / line number target */
        uint8_t on, paused;
    } ticks[4];
    int ticks_on;        /* + the posted embedder interrupts (irqs) */
    /* embedder interrupts (bas_arg_interrupt / bas_post_interrupt) */
    struct irq {
        int32_t sub, target_pc;
        double due_ms;   /* when posted: runs once the clock is there */
        double every_ms; /* > 0: posted again this long after each run */
        uint8_t posted;
    } irqs[8];
    int nirqs;
    int in_int;          /* an interrupt routine runs (never nested) */
    /* ON KEY target (any key waiting) and ON KEY ascii, target (that key,
     * taken out of the input stream, st_input.c) */
    struct onkey {
        int32_t sub, target_pc;
        uint8_t on;
    } onkey_any, onkey_one;
    int key_select;      /* ON KEY ascii's code, 1..255 */
    int ps2_irq;         /* ON PS2's routine: its irq handle + 1, 0 = off */
    int key_hit;         /* that key arrived and its routine has not run */

    /* the simulated address space of PEEK / POKE / MEMORY (memmap.c):
     * blocks sorted by base, placed when a program first takes an address */
    struct memblk {
        uint32_t base, size;
        uint8_t *host;
    } *mem;
    int32_t nmem, capmem;
    bas_mem_ext_fn mem_ext; /* the embedder's blocks (bas_set_mem_ext) */
    bas_mem_flash_fn mem_flash; /* the flash, read-only (bas_set_mem_flash) */
    void *mem_flash_ctx;
    /* PEEK(VARHEADER v): the variables given a 64-byte header in the
     * firmware's variable-table layout, by their storage (memmap.c) */
    const void *vh_data[1024];
    int vh_next;
    uint8_t vh_buf[64];
    void *mem_ext_ctx;

    /* NAME().member arguments of the running command (struct.c): contiguous
     * copies in the statement's memory, written back when it returns */
    struct mview {
        var *v;
        size_t off, stride, es;
        int32_t count;
        uint8_t *tmp;
    } mviews[16];
    int nmviews;
    /* EVAL / EXECUTE (eval.c): their text is tokenised after the program
     * into room kept free (frozen: the token, text, string and line
     * buffers must not move while an expression holds pointers into them) */
    int frozen;
    int tmp_depth;       /* EVAL / EXECUTE lines alive */
    int32_t tmp_ntoks, tmp_nlines;
    size_t tmp_ntext, tmp_nstrpool;

    /* MM.INFO properties (info.c) */
    struct info_prop *infos;
    int32_t ninfos, capinfos;

    /* temporaries */
    ablock *arena;
    amark amk;

    /* immediate mode (immediate.c) */
    int32_t imm_first;   /* first token of the line typed at the prompt
                            (INT32_MAX when none is being run) */
    int32_t cont_pc;     /* where CONTINUE resumes, -1 when it cannot */
    int32_t brk_pc;      /* the statement a break stopped before, or -1 */

    /* TRACE (lib_trace.c): the last program lines entered, as pc + 1 of
     * their first token (0: none yet), as the firmware logs them */
    int32_t trace_ring[BAS_TRACE_LINES];
    int trace_at;
    int trace_on;
    int trace_prompt; /* a prompt line has run on this VM (lib_trace.c) */
    /* INTERRUPT (lib_trace.c): the routine's bas_arg_interrupt handle or -1 */
    int soft_int;
    /* MATH PID channels 1..8 (lib_mpid.c); cleared by RUN */
    struct pidchan {
        char name[40];  /* the global parameter array (names are <= 32) */
        int handle;               /* the callback's interrupt handle */
        uint8_t init, active;
    } pid[9];
    /* MATH SENSORFUSION's orientation (lib_mfusion.c); reset by RUN */
    struct {
        double q[4], eint[3];
        int64_t last_ms; /* the clock's whole ms at the previous call */
    } ahrs;
    /* stops kept resumable inside a routine (susp.c) */
    catcher *blk_catch;  /* the innermost bas_exec_block's catcher, or NULL */
    int (*suspend)(void *ctx, bas_status why);
    void *suspend_ctx;
    int susp_depth;      /* kept stops the embedder's prompt is inside */
    int susp_code;       /* the THROW_ code being kept */
    int frame_floor;     /* frames below belong to a kept stop: not unwound */
    uint32_t load_gen;   /* bumped by every bas_load */
    /* DEFINEFONT (defont.c): the program's fonts by number, NULL = none */
    uint8_t *fonts[BAS_FONT_SLOTS + 1];
    size_t font_len[BAS_FONT_SLOTS + 1];
    bas_font_fn font_hook;
    void *font_ctx;
};

/* ---- lib_trace.c ----------------------------------------------------------- */
/* Execution entered a program line at pc (its first token, TF_LSTART):
 * logs it for TRACE LIST and, with TRACE ON, prints "[N]". Inline so the
 * statement loop pays one store a line while tracing is off. */
void bas_trace_print(bas_vm *vm, int pc);
static inline void bas_trace_line(bas_vm *vm, int pc)
{
    vm->trace_ring[vm->trace_at] = pc + 1;
    vm->trace_at = (vm->trace_at + 1) & (BAS_TRACE_LINES - 1);
    if (vm->trace_on)
        bas_trace_print(vm, pc);
}
/* A new program: the logged lines belong to the old one. Returns whether
 * the new one's lines are to be logged (bas_load marks them TF_LSTART): when
 * its text mentions TRACE or it runs under the prompt, where TRACE LIST can
 * be typed after it stops; other runs skip the log's cost. */
int bas_trace_forget(bas_vm *vm, const char *src, size_t len);

/* ---- vm.c ---------------------------------------------------------------- */
_Noreturn void bas_raise(bas_vm *vm, const char *msg);
_Noreturn void bas_raisef(bas_vm *vm, const char *fmt, ...) BAS_PRINTF(2, 3);
_Noreturn void bas_throw(bas_vm *vm, int code);
_Noreturn void bas_range(bas_vm *vm, int64_t v, int64_t lo, int64_t hi);
uint8_t *bas_alloc(bas_vm *vm, size_t n); /* statement arena */
void *bas_xmalloc(bas_vm *vm, size_t n);  /* raises Not enough memory */
void *bas_xcalloc(bas_vm *vm, size_t n);
void bas_exec_block(bas_vm *vm, int pc); /* run until the frame returns */
/* susp.c: may the stop code (THROW_*) be kept resumable where it is? */
int bas_can_suspend(bas_vm *vm, int code);
/* susp.c: in the innermost block's handler: keep the stop, run the
 * embedder's prompt; returns where the block resumes (CONTINUE), or does
 * not return (the stop was given up). */
int bas_suspend_here(bas_vm *vm);
void bas_report(bas_vm *vm); /* the error report of the last error */
bas_status bas_run_at(bas_vm *vm, int pc); /* the protected top level */
int bas_stmt_end(const tok *t);          /* COLON, EOL, END or ELSE */
void bas_expect_end(bas_vm *vm, int pc);
void bas_output(bas_vm *vm, const char *s, size_t n);
void bas_flush(bas_vm *vm);
int bas_line_of(const bas_vm *vm, int pc);
void bas_srand(bas_vm *vm, uint64_t seed);
double bas_rnd(bas_vm *vm);
double bas_now_ms(bas_vm *vm);

/* ---- load.c ------------------------------------------------------------- */
int bas_clean_line(const char *s, size_t n, char *buf, int cap);
int bas_add_line(bas_vm *vm, int src_no, const char *s, int n);
/* A program error found before it runs, reported at line index li. */
bas_status bas_prerun_error(bas_vm *vm, int li, const char *msg);

/* ---- defont.c: DEFINEFONT blocks while the loader reads the lines ---- */
#define BAS_FONT_MAX_BYTES (1u << 20) /* far above any font a program holds */
typedef struct bas_font_block {
    int active, slot, line; /* inside DEFINEFONT #slot, opened at line */
    uint8_t *data;
    size_t len, cap;
} bas_font_block;
/* Line li's statement text s (n bytes) opens a block: 1 (the line has no
 * statements), 0 not DEFINEFONT, -1 after a pre-run error (reported). */
int bas_font_start(bas_vm *vm, int li, const char *s, int n, bas_font_block *fb);
/* A line inside the block (whole text): its hex words, or END DEFINEFONT
 * which stores the font; 0, or -1 after a pre-run error. */
int bas_font_data(bas_vm *vm, int li, const char *s, int n, bas_font_block *fb);
/* After the last line: -1 ("Missing END declaration") if a block is open;
 * frees the block's buffer either way. */
int bas_font_end_of_program(bas_vm *vm, bas_font_block *fb);
/* bas_load's start: the hook hears n = 0, the fonts are freed. */
void bas_fonts_clear(bas_vm *vm);
/* bas_load's success: the hook hears each font. */
void bas_fonts_publish(bas_vm *vm);

/* ---- lex.c ------------------------------------------------------------- */
int bas_lex_line(bas_vm *vm, const char *s, int n, int first_stmt);
int bas_intern(bas_vm *vm, const char *name, int len);
int bas_find_sym(const bas_vm *vm, const char *name, int len);
extern const char *const bas_kw_names[KW_COUNT];
extern const char *const bas_fn_names[FN_COUNT];

/* ---- scan.c: static structure, cached in the tokens --------------------- */
int bas_next_stmt(const bas_vm *vm, int pc);     /* next statement start */
int bas_skip_stmt(const bas_vm *vm, int pc);     /* the terminator of pc's */
int bas_find_loop(bas_vm *vm, int do_pc);        /* LOOP token */
void bas_find_next(bas_vm *vm, int for_pc, int32_t *next_pc, int32_t *name_pc);
int bas_find_endif(bas_vm *vm, int pc, int *kind);
int bas_find_endselect(bas_vm *vm, int pc);
int bas_find_case(bas_vm *vm, int pc);
int bas_find_else(bas_vm *vm, int then_pc);      /* single-line ELSE or -1 */
int bas_line_target(bas_vm *vm, int pc);         /* GOTO/GOSUB target at pc */
int bas_label_pc(bas_vm *vm, const char *name, int len);
int bas_number_pc(bas_vm *vm, int64_t n);

/* ---- expr.c -------------------------------------------------------------- */
void bas_eval(bas_vm *vm, int *pc, val *out);
int64_t bas_eval_int(bas_vm *vm, int *pc);
/* An integer expression that ends before a top-level `=` (and the looser
 * AND / OR / XOR): DIM's `LENGTH n = value`, where the firmware cuts the
 * variable's text at the `=` before it reads LENGTH. */
int64_t bas_eval_int_before_eq(bas_vm *vm, int *pc);
/* An expression that stops before a top-level '=' (any type). */
void bas_eval_before_eq(bas_vm *vm, int *pc, val *out);
double bas_eval_num(bas_vm *vm, int *pc);
void bas_eval_str(bas_vm *vm, int *pc, val *out);
int bas_eval_cond(bas_vm *vm, int *pc);
int64_t bas_f2i(bas_vm *vm, double f);
double bas_tonum(bas_vm *vm, const val *v);
int64_t bas_toint(bas_vm *vm, const val *v);
int bas_strcmp(const val *a, const val *b);
val bas_mkstr(bas_vm *vm, const uint8_t *s, int n);
void bas_operand_fn(bas_vm *vm, int *pc, const tok *t, val *out);

/* ---- var.c --------------------------------------------------------------- */
typedef struct lval {
    uint8_t type;
    uint8_t cap;
    void *p;    /* int64_t*, double*, or uint8_t* (length byte, then bytes) */
    var *v;
    int16_t stype; /* T_STRUCT: the structure's TYPE (p: its block) */
} lval;

var *bas_lookup(bas_vm *vm, const tok *t, int create);
var *bas_find_var(bas_vm *vm, int sym);
void bas_lvalue(bas_vm *vm, int *pc, lval *out);
void bas_store(bas_vm *vm, const lval *lv, const val *v);
void bas_load_lval(bas_vm *vm, const lval *lv, val *out);
void *bas_element(bas_vm *vm, var *v, int *pc);
var *bas_new_global(bas_vm *vm, int sym, int type, int suffix);
var *bas_new_local(bas_vm *vm, int sym, int type, int suffix);
void bas_var_storage(bas_vm *vm, var *v, int cap);
void bas_pop_locals(bas_vm *vm, int base);
void bas_free_var(bas_vm *vm, var *v);
void bas_erase_global(bas_vm *vm, var *v);
void bas_free_globals(bas_vm *vm);
_Noreturn void bas_raise_name(bas_vm *vm, int sym, const char *suffix_msg);

/* ---- struct.c: TYPE ... END TYPE and member access ------------------------ */
int bas_types_scan(bas_vm *vm);      /* at load: BAS_OK or a pre-run error */
void bas_types_free(bas_vm *vm);
int bas_find_type(const bas_vm *vm, const char *name, int len); /* -1 */
size_t bas_var_esize(const bas_vm *vm, const var *v);           /* one element */
/* A name token at *pc that is a structure or a member path of one
 * (p, p.x, ps(i).x.y, p.a(2).b): fill *out (type T_STRUCT for a whole
 * structure), move *pc past it and return 1; 0 (nothing consumed) when the
 * name is an ordinary variable. */
int bas_struct_place(bas_vm *vm, int *pc, lval *out);
/* The same after the base variable v is known and its name token consumed;
 * path: the member path that followed a dot in the name token, or NULL. */
void bas_struct_resolve(bas_vm *vm, var *v, const char *path, int *pc, lval *out);
/* A structure written as a command argument: a whole array NAME(), a
 * member across a whole array NAME().m (lv: element 0's member, off: its
 * offset in an element), or what bas_struct_place gives (count 1). */
typedef struct sref {
    var *v;
    lval lv;         /* T_STRUCT (lv.p the first element) or the member */
    int whole;       /* NAME() */
    int member;      /* a member, not a whole structure */
    int32_t count;   /* elements */
    size_t stride;   /* bytes from one element to the next */
    size_t off;      /* whole && member: the member's offset in an element */
} sref;
/* At *pc: 1 and *out filled, *pc moved past, or 0 when no structure is
 * written there (nothing consumed). */
int bas_struct_ref(bas_vm *vm, int *pc, sref *out);
/* An argument [pc, end) written NAME().member (a member across a whole
 * array of structures) as a plain 1-D array for commands that take arrays:
 * a contiguous copy of the member values, which bas_struct_views_done
 * writes back into the structures when the command returns. 1 and *out
 * filled, or 0 when the argument has another form. */
int bas_struct_view(bas_vm *vm, int pc, int end, bas_array *out);
void bas_struct_views_done(bas_vm *vm, int base);
/* Whole-structure assignment dst = <expression at *pc> (a structure or a
 * FUNCTION returning one). */
void bas_struct_assign(bas_vm *vm, const lval *dst, int *pc);
/* The TYPE a name token t names (after AS), or -1 when it is none. */
int bas_type_word(bas_vm *vm, const tok *t);
/* A TYPE statement met while running: the pc after its END TYPE. */
int bas_struct_skip_type(bas_vm *vm, int pc);

/* ---- statements -------------------------------------------------------- */
typedef int (*stmt_fn)(bas_vm *vm, int pc);
int bas_exec_stmt(bas_vm *vm, int pc);
int bas_st_flow(bas_vm *vm, int kw, int pc);  /* st_flow.c */
int bas_st_decl(bas_vm *vm, int kw, int pc);  /* st_decl.c */
int bas_st_io(bas_vm *vm, int kw, int pc);    /* st_io.c */
int bas_st_assign(bas_vm *vm, int pc);
int bas_st_name(bas_vm *vm, int pc);
void bas_call_sub(bas_vm *vm, int subi, int pc, int end);
void bas_call_fn(bas_vm *vm, int subi, int *pc, val *out);
/* CALL(name$ [, args]) at *pc (the CALL keyword): the FUNCTION named by
 * the string; *pc moves past the closing bracket */
void bas_call_fn_named(bas_vm *vm, int *pc, val *out);
int bas_match_rp(bas_vm *vm, int lp);
void bas_gosub(bas_vm *vm, int target);
void bas_parse_params(bas_vm *vm, sub *s);
int bas_st_next(bas_vm *vm, int pc);
void bas_unwind_frames(bas_vm *vm, int nframes);
void bas_restore_data(bas_vm *vm, int pc);
size_t bas_data_ints(bas_vm *vm, int target, int64_t *out, size_t n);

/* ---- functions ----------------------------------------------------------- */
void bas_fn_math(bas_vm *vm, int fn, int *pc, val *out);   /* fn_math.c */
void bas_fn_str(bas_vm *vm, int fn, int *pc, val *out);    /* fn_str.c */
void bas_fn_misc(bas_vm *vm, int fn, int *pc, val *out);   /* fn_misc.c */
void bas_fn_args(bas_vm *vm, int *pc, val *argv, int min, int max, int *argc);
void bas_expect_rp(bas_vm *vm, int *pc);
void bas_date_text(bas_vm *vm, char *out, int date);       /* fn_misc.c */
void bas_set_clock(bas_vm *vm, const val *v, int date);
int bas_parse_date(bas_vm *vm, const uint8_t *s, int n, int *y, int *m, int *d);

/* ---- st_input.c: channels and console input ------------------------------ */
int bas_st_input(bas_vm *vm, int kw, int pc);   /* INPUT, LINE INPUT */
int bas_print_channel(bas_vm *vm, int *pc);     /* after PRINT: #n, -> n or 0 */
int bas_channel_getc(bas_vm *vm, int ch);       /* a byte of file ch, or BAS_IN_EOF */
void bas_chan_out(bas_vm *vm, int ch, const char *s, size_t n);
int bas_input_register(bas_vm *vm);             /* INKEY$, INPUT$, EOF */

/* ---- st_event.c: SETTICK, IRETURN, running interrupt routines ----------- */
int bas_st_event(bas_vm *vm, int kw, int pc);
/* Do tokens [pc, end) start with the blank-separated words (ext.c)? */
int bas_words_at(bas_vm *vm, int pc, int end, const char *words);
/* OPTION names the core does not keep (option_fw.c): raises the firmware's
 * answer, or returns 0 to leave the name to the embedder's OPTION. */
int bas_option_fw(bas_vm *vm, int p, int end, int have_embedder);
int bas_check_ticks(bas_vm *vm);          /* before a statement: 1 if one ran */
int bas_st_onkey(bas_vm *vm, int pc);     /* ON KEY ...; pc at KEY */
int bas_st_onps2(bas_vm *vm, int pc);     /* ON PS2 ...; pc at PS2 */
void bas_key_count(bas_vm *vm);           /* ticks_on after a change */
int bas_con_pending(bas_vm *vm);          /* st_input.c: a key waits */
void bas_attend(bas_vm *vm);              /* slow_check at the next statement */
double bas_next_tick_ms(const bas_vm *vm); /* earliest due time, or -1 */
int bas_irq_register(bas_vm *vm, int start, int end); /* bas_arg_interrupt */
/* bas_post_interrupt, and after each run posted again every_ms later
 * (measured from the run, as the firmware's PID timer); cancel stops it */
void bas_post_interrupt_every(bas_vm *vm, int handle, double due_ms, double every_ms);

/* ---- info.c: MM.INFO, MM.DEVICE$, MM.VER ---------------------------------- */
int bas_info_register(bas_vm *vm);
void bas_info_free(bas_vm *vm);

/* ---- memmap.c: the address space of PEEK, POKE, VARADDR, MEMORY ---------- */
/* The simulated address of host byte p of a live variable's storage (its
 * block gets an address the first time); raises "Invalid variable" when p
 * is in no variable. */
uint32_t bas_mem_addr(bas_vm *vm, const void *p);
/* PEEK(VARHEADER v): the address of v's 64-byte header in the firmware's
 * variable-table layout, read-only, made afresh from v at every read */
uint32_t bas_mem_var_header(bas_vm *vm, var *v);
/* The live variable that owns storage data (not a by-reference alias of
 * it), or NULL (st_decl.c). */
var *bas_data_owner(bas_vm *vm, const void *data);
/* The host bytes [a, a + n) of one block, or the error naming the first
 * address that is not in a variable (hardware ranges say so). */
uint8_t *bas_mem_host(bas_vm *vm, uint32_t a, size_t n);
_Noreturn void bas_mem_bad(bas_vm *vm, uint32_t a);
/* Storage [p, p + n) is freed: its blocks lose their addresses. */
void bas_mem_forget(bas_vm *vm, const void *p, size_t n);
void bas_mem_free(bas_vm *vm);

/* ---- eval.c: EVAL and EXECUTE ------------------------------------------ */
/* Keep room after the program for EVAL / EXECUTE lines (after a load and
 * after a prompt line is tokenised); 0 or -1 when out of memory. */
int bas_eval_reserve(bas_vm *vm);
/* At the end of a run: drop EVAL / EXECUTE lines an error left behind. */
void bas_eval_cleanup(bas_vm *vm);
int bas_eval_register(bas_vm *vm);

/* ---- regular expressions (regex_posix.c) -------------------------------------- */
/* The first match of the POSIX basic regular expression pat (pn bytes; a
 * NUL ends it) in s (n bytes): its 0-based index, *mlen its length; -1 and
 * *mlen = 0 when none. A bad pattern raises "Regular expression: why". */
int64_t bas_regex_find(bas_vm *vm, const uint8_t *s, size_t n, const uint8_t *pat,
                       size_t pn, int64_t *mlen);
/* Store size in the numeric variable named by tokens [pc, end), creating
 * it if it does not exist ("Invalid variable" for a string or no name). */
void bas_regex_size(bas_vm *vm, int pc, int end, int64_t size);

/* ---- format.c ---------------------------------------------------------- */
int bas_fmt_float(double f, char *out);  /* PRINT / STR$(x); returns length */
int bas_fmt_int(int64_t i, char *out);
int bas_fmt_str(bas_vm *vm, const val *x, int m, int d, int pad, int have_d,
                char *out);
int bas_fmt_format(bas_vm *vm, double x, const uint8_t *fmt, int n, char *out);

/* ---- ext.c --------------------------------------------------------------- */
void bas_ext_command(bas_vm *vm, int exti, int pc, int end);
void bas_ext_function(bas_vm *vm, int exti, int *pc, int bracket, val *out);
int bas_array_arg(bas_vm *vm, int pc, int end, var **out);
int bas_args_match(const bas_args *a, const char *words); /* no consuming */

/* ---- host.c: defaults for absent host callbacks ------------------------- */
double bas_default_now_ms(void);
void bas_default_pause(bas_vm *vm, double ms);
void bas_default_calendar(bas_datetime *now);
uint64_t bas_default_seed(void);

/* ---- entry points used across files ------------------------------------- */
int bas_intern_words(bas_vm *vm);
int bas_call_mm_end(bas_vm *vm);
int bas_st_call(bas_vm *vm, int pc);
int bas_st_clear(bas_vm *vm, int pc); /* st_decl.c */

/* Token helpers. */
static inline int bas_is_word(const tok *t, int w)
{
    return t->k == TK_NAME && t->x == w && t->sub == 0;
}
static inline int bas_is_kw(const tok *t, int kw)
{
    return t->k == TK_KW && t->x == kw;
}

#endif
