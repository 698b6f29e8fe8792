/* bas.h - public interface of the raymite MMBasic interpreter core.
 * The core knows nothing of graphics, files or the terminal: the embedder
 * supplies output, clocks and input through bas_host, and adds commands and
 * functions (RAY, FRAMEBUFFER, RGB(), INKEY$ ...) through the extension API. */
#ifndef RAYMITE_BAS_H
#define RAYMITE_BAS_H

#include <stddef.h>
#include <stdint.h>

#if defined(__GNUC__)
#define BAS_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define BAS_PRINTF(f, a)
#endif

typedef struct bas_vm bas_vm;
typedef struct bas_args bas_args;

/* Result of bas_load and bas_run. */
typedef enum bas_status {
    BAS_OK = 0,     /* loaded, or the program ended (END or last line) */
    BAS_ERROR = 1,  /* a BASIC error was reported through host->err */
    BAS_BREAK = 2,  /* stopped by bas_break (Ctrl-C) */
    BAS_BUDGET = 3, /* the statement budget ran out */
    BAS_NOMEM = 4,  /* the host ran out of memory outside any BASIC error */
    BAS_NOINPUT = 5 /* the program waited for console input and host->in
                       said none will ever come (BAS_IN_EOF): the run ended
                       as at END (MM.END is not called); the embedder says
                       so ("no more console input") */
} bas_status;

/* Results of a channel read besides a byte 0..255. */
#define BAS_IN_NONE (-1) /* no byte is available now */
#define BAS_IN_EOF (-2)  /* no byte will ever come (end of input / file) */

/* Channel numbers: 0 is the console, 1..BAS_MAX_CHANNEL the files (and, on
 * the firmware, serial ports) opened by OPEN ... AS #n. */
#define BAS_MAX_CHANNEL 10

/* Calendar time handed in by the host (local time, no time zone). */
typedef struct bas_datetime {
    int year;   /* e.g. 2024 */
    int month;  /* 1..12 */
    int day;    /* 1..31 */
    int hour;   /* 0..23 */
    int minute; /* 0..59 */
    int second; /* 0..59 */
} bas_datetime;

/* Everything the interpreter needs from the outside world. Every member is
 * optional: a NULL callback gets the default named beside it. ctx is passed
 * back unchanged. The struct is copied by bas_new. */
/* PRINT @(x): print_at's y when the row is kept. */
#define BAS_AT_KEEP_Y INT32_MIN

typedef struct bas_host {
    void *ctx;
    /* PRINT output, bytes as produced (lines end in "\n"). Default: dropped. */
    void (*out)(void *ctx, const char *text, size_t len);
    /* Error reports (two lines, each ending in "\n"). Default: dropped. */
    void (*err)(void *ctx, const char *text, size_t len);
    /* PRINT @(x, y): move the screen text cursor to pixel x, y before the
     * following text. Default: ignored (the text still goes to out). */
    void (*print_at)(void *ctx, int x_px, int y_px);
    /* PRINT @(x [, y] [, m]): the pixel mode m (0..7; 0 when m is not
     * given) for the text that follows in this PRINT; -1 when a PRINT
     * that used @ ends (back to normal text and line wrap). Default:
     * ignored. */
    void (*print_mode)(void *ctx, int mode);
    /* 0-based column where the next output byte lands, for TAB(); return
     * a negative number to let the core track columns itself (default). */
    int (*column)(void *ctx);
    /* Milliseconds on a monotonic clock, any origin, microsecond resolution
     * (TIMER). Default: the C library's real-time clock. */
    double (*now_ms)(void *ctx);
    /* PAUSE: wait or advance a virtual clock by ms (>= 0). Should return
     * early once bas_break was called. Default: real sleep in short slices. */
    void (*pause_ms)(void *ctx, double ms);
    /* Current calendar time for DATE$ / TIME$. Default: local time. */
    void (*calendar)(void *ctx, bas_datetime *now);
    /* A seed for RND, asked for at every RUN and by RANDOMIZE without an
     * argument. Default: derived from the real-time clock. */
    uint64_t (*seed)(void *ctx);
    /* Called every BAS_POLL_INTERVAL statements, so the embedder can pump
     * window events and present frames. It may call bas_break. */
    void (*poll)(void *ctx);
    /* Console input (channel 0: INPUT, LINE INPUT, INKEY$, INPUT$(n, #0),
     * EOF(#0)): the next byte typed, 0..255 (Enter is 13, the key codes of
     * INKEY$ above 127 included). wait = 0: return BAS_IN_NONE at once when
     * nothing is pending. wait = 1: wait for a byte, pumping events; return
     * BAS_IN_NONE early when bas_break was called, BAS_IN_EOF when no byte
     * can ever come (a key script or piped stdin is used up). Default (NULL):
     * BAS_IN_EOF. The core echoes what INPUT and LINE INPUT read through
     * out, as the firmware's console does. */
    int (*in)(void *ctx, int wait);
    /* OPTION CONSOLE: where PRINT's console output goes from now on, the
     * serial console (1: stdout) and/or the screen (2); 3 at every RUN.
     * Default: ignored (everything goes to out). */
    void (*console)(void *ctx, int where);
} bas_host;

#define BAS_POLL_INTERVAL 256

/* ---- lifecycle --------------------------------------------------------- */

/* A new interpreter; NULL when out of memory. host may be NULL (all
 * defaults). Each VM is independent: no state is shared between VMs. */
bas_vm *bas_new(const bas_host *host);
void bas_free(bas_vm *vm);

/* Load program text (any bytes; len bytes, no terminator needed). name is
 * used in messages only and may be NULL. Problems found before the first
 * statement runs (line too long, duplicate SUB names, a SUB without END)
 * are reported through host->err in the firmware's pre-run form and give
 * BAS_ERROR. Loading replaces any earlier program. */
bas_status bas_load(bas_vm *vm, const char *src, size_t len, const char *name);

/* The library (LIBRARY SAVE): program text (len bytes, copied; NULL or
 * len 0 removes it) loaded before the program by every later bas_load,
 * bas_replace_program and bas_exec_line's empty program. Its SUBs,
 * FUNCTIONs, labels and CONSTs are the program's; its code outside SUBs
 * runs first at every run; READ starts at the program's own DATA unless
 * a RESTORE in library code points it at the library's. Errors on its
 * lines are reported as "[LIBRARY] line", MM.INFO$(LINE) says LIBRARY
 * there. 0, or -1 when out of memory (the old library stays). */
int bas_set_library(bas_vm *vm, const char *src, size_t len);
/* on = 0: later loads leave the library out until it is 1 again (the
 * prompt's empty run that clears the variables must not run it). */
void bas_use_library(bas_vm *vm, int on);

/* Run the loaded program from its first line, with RUN's fresh state
 * (variables, options, DATA pointer, error trapping). Returns BAS_OK on END
 * or the last line, BAS_ERROR after an untrapped error (already reported
 * through host->err), BAS_BREAK after bas_break, BAS_BUDGET when the budget
 * ran out. May be called again to run the program again. */
bas_status bas_run(bas_vm *vm);

/* ---- immediate mode (the prompt) -------------------------------------- */

/* Run one line typed at the prompt: one or more statements separated by
 * ':' (len bytes, no terminator needed), at once, against the state the
 * program left when it last stopped: its variables, options, DATA pointer
 * and open FOR/DO loops stay, and the line may call the program's SUBs and
 * FUNCTIONs or GOTO one of its lines. Without a loaded program an empty
 * one is loaded first. An error is reported through host->err as the
 * firmware reports it at the prompt: "Error : message" alone when the
 * failing statement is on the typed line, the "[N] line" form when it is
 * in the program (in a SUB the line called, say). A line over 255
 * characters gives "Error : Line is too long". Returns as bas_run. The
 * program and its continue point are left as they were unless the line
 * ran into the program. */
bas_status bas_exec_line(bas_vm *vm, const char *line, size_t len);

/* The command of the END cmd$ that ended the last run (NUL-terminated,
 * the caller frees it), or NULL; taking it clears it. The embedder runs it
 * as though typed at the prompt. A run that ends in a SUB MM.END, an error
 * or a break leaves none. */
char *bas_take_end_command(bas_vm *vm);

/* CONTINUE: resume the program at the statement after the one where it
 * last stopped (END, an untrapped error, or before the statement a break
 * interrupted). Reports "Error : Cannot continue" (BAS_ERROR) when there
 * is no such point: never run, loaded anew, ran off its last line, or
 * stopped inside a SUB, FUNCTION or GOSUB without a suspend hook (below),
 * whose frames are gone after the stop. */
bas_status bas_continue(bas_vm *vm);

/* Stops inside a SUB, FUNCTION or GOSUB (a break, an untrapped error,
 * END) kept resumable. With a hook set, such a stop does not unwind the
 * run: the stopped statement is abandoned, the error (if any) reported,
 * SUB MM.END run (END), and fn(ctx, why) is called right there, on top of
 * the routine's frames, with why BAS_BREAK, BAS_ERROR or BAS_OK (END; the
 * END cmd$ is waiting in bas_take_end_command). fn is the embedder's
 * prompt: it may run bas_exec_line (the lines see the routine's LOCAL
 * variables) but not bas_run, bas_load or bas_continue. It returns 1 for
 * CONTINUE: the run goes on at the statement after the stopping one
 * (before the one a break interrupted); 0 to give the stop up: the run
 * ends there with BAS_BREAK and cannot be continued. A stop inside a line
 * run by fn is kept again inside it (up to 8 deep; deeper ones unwind as
 * without a hook). A program loaded by such a line (RUN f$, CHAIN) ends
 * every kept stop and then runs. fn NULL: no hook (the default). */
void bas_set_suspend(bas_vm *vm, int (*fn)(void *ctx, bas_status why), void *ctx);
/* How many kept stops the current code runs inside (0: none). */
int bas_suspended(const bas_vm *vm);
/* Counts bas_load calls (a program replaced); with it, is the kept stop
 * taken when the count was gen still resumable (no program loaded or
 * pending since)? The hook stops reading lines when it is not. */
uint32_t bas_load_generation(const bas_vm *vm);
int bas_suspend_alive(const bas_vm *vm, uint32_t gen);

/* RUN "file" and CHAIN: called from a command handler during a run, it
 * replaces the loaded program with src (len bytes, copied) and the run goes
 * on at the new program's first line; it does not return to the handler.
 * keep = 0 gives RUN's fresh state (as bas_run); keep = 1 (CHAIN) keeps the
 * global variables and constants with their values and OPTION BASE, and
 * resets the rest as RUN does: loops, GOSUBs, error trapping, MM.ERRNO /
 * MM.ERRMSG$, the DATA pointer, SETTICK, OPTION EXPLICIT / DEFAULT / ANGLE /
 * ESCAPE, STATIC variables (they belong to the old program's routines).
 * MM.END is not called. A problem found while loading the new program is
 * reported as bas_load reports it and ends the run with BAS_ERROR. The
 * embedder closes its own resources (open files) before calling this. */
_Noreturn void bas_replace_program(bas_vm *vm, const char *src, size_t len, int keep);

/* Stop after this many statements in total (0 = no limit, the default). */
void bas_set_budget(bas_vm *vm, uint64_t max_statements);
/* Statements executed since the current/last bas_run began. A headless
 * host advances its virtual clock 5 us per statement from this. */
uint64_t bas_statements(const bas_vm *vm);

/* The key code that breaks the running program (OPTION BREAK; 3, Ctrl-C,
 * at every RUN; 0 or -1: no key does). The host stops the run with
 * bas_break when that key is typed, instead of queueing it. */
int bas_break_key(const bas_vm *vm);

/* Ask the running program to stop at the next statement boundary (also
 * during PAUSE). Async-signal-safe: it only stores a flag. */
void bas_break(bas_vm *vm);

/* Interpreter switches, set before bas_load / bas_run. */
typedef enum bas_option {
    /* OPTION CONTINUATION LINES: join a line ending in " _" with the next
     * one at load time. Default off, as in the firmware. */
    BAS_OPT_CONTINUATION = 1,
    /* Reject raymite extensions (arr() = v, v, ...) as the firmware does
     * (with "Dimensions"). Default off. */
    BAS_OPT_STRICT = 2
} bas_option;
void bas_set_option(bas_vm *vm, bas_option opt, int on);

/* Text of the last error ("Index out of bounds") and the program line it was
 * reported at (1-based, 0 if none); valid until the next load/run. */
const char *bas_error_message(const bas_vm *vm);
int bas_error_line(const bas_vm *vm);

/* A pointer for the embedder, reachable from every handler. */
void bas_set_userdata(bas_vm *vm, void *user);
void *bas_userdata(const bas_vm *vm);

/* ---- channels 1..10 -----------------------------------------------------
 * PRINT #n, INPUT #n, LINE INPUT #n, INPUT$(k, #n) and EOF(#n) with n in
 * 1..BAS_MAX_CHANNEL go to this hook (the files layer installs it; channel
 * 0 is the console of bas_host). The core checks the number's range first
 * ("File number"); without a hook every such channel raises "File number
 * is not open". The hook raises its own errors with bas_error (a closed
 * channel: "File number is not open"). Line assembly (a line ends at "\n",
 * "\r" is dropped, at most 255 bytes), INPUT's field splitting and PRINT's
 * formatting are the core's: the hook moves bytes only. PRINT #n ends its
 * lines with "\r\n" as the firmware writes files. */
typedef struct bas_channels {
    void *ctx;
    /* write n bytes to channel ch */
    void (*write)(void *ctx, bas_vm *vm, int ch, const char *s, size_t n);
    /* the next byte of channel ch, 0..255, or BAS_IN_EOF at its end */
    int (*read)(void *ctx, bas_vm *vm, int ch);
    /* EOF(#ch): nonzero when no byte is left to read */
    int (*eof)(void *ctx, bas_vm *vm, int ch);
} bas_channels;

/* Install (copied) or remove (NULL) the channel hook; any time. */
void bas_set_channels(bas_vm *vm, const bas_channels *hook);

/* Write to a channel from a handler (0 = console, as PRINT): for commands
 * such as the files layer's own that print to #n. Raises as above. */
void bas_channel_write(bas_vm *vm, int ch, const char *s, size_t n);

/* 1 while the running statement is on a line typed at the prompt (the
 * firmware's CurrentLinePtr is NULL there; a SUB the line calls is in the
 * program): for commands that are "Invalid in a program" or "Invalid at
 * command prompt". */
int bas_at_prompt(const bas_vm *vm);

/* Waits for one console key as INPUT does (pending output flushed first),
 * for commands that ask (KILL's Y/N, FILES' PRESS ANY KEY). Returns the
 * byte 0..255, or BAS_IN_EOF when no key can ever come; a break stops the
 * program as it stops INPUT. */
int bas_console_key(bas_vm *vm);

/* INKEY$'s read for commands that poll the console themselves (FRAME(INKEY),
 * FRAME INPUT): wait = 0 gives the next byte 0..255 or BAS_IN_NONE at once;
 * wait = 1 waits as INPUT does (the run ends when no byte can come any
 * more, a break stops the program). */
int bas_console_getc(bas_vm *vm, int wait);

/* ---- values ------------------------------------------------------------ */

typedef enum bas_type {
    BAS_INTEGER = 1, /* int64_t */
    BAS_FLOAT = 2,   /* double */
    BAS_STRING = 4   /* up to 255 bytes, any values, no terminator */
} bas_type;

/* A BASIC value. For strings s points at len bytes that stay valid until the
 * end of the current statement (argument values) or that the handler owns
 * until it returns (return values: the core copies them). */
typedef struct bas_value {
    bas_type type;
    int64_t i;
    double f;
    const char *s;
    size_t len;
} bas_value;

/* LIST TYPE [name] (name n bytes, n = 0 for all): the program's TYPE
 * definitions as the firmware lists them ("TYPE P", "    X AS INTEGER  '
 * offset=0", "END TYPE  ' size=8 bytes", an empty line) through the
 * output; "No structure types defined" without any; raises "TYPE not
 * found" for an unknown name. From a command handler. */
void bas_list_types(bas_vm *vm, const char *name, size_t n);

/* A number as PRINT writes it (the firmware's automatic format, no
 * leading space) into out (at least 48 bytes); returns the length. */
int bas_format_number(bas_value v, char *out);

bas_value bas_int(int64_t v);
bas_value bas_float(double v);
bas_value bas_string(const char *s, size_t len);

/* ---- extensions -------------------------------------------------------- */

/* A command handler: runs "NAME arguments" (the arguments are in args).
 * Errors are raised with bas_error or the bas_arg_* helpers; a handler must
 * not hold resources across those calls, as they do not return. */
typedef void (*bas_cmd_fn)(bas_vm *vm, bas_args *args, void *ud);
/* A function handler: returns the value of NAME(arguments) or of a bare
 * NAME. A string result longer than 255 bytes raises "String too long". */
typedef bas_value (*bas_fun_fn)(bas_vm *vm, bas_args *args, void *ud);

/* Function flags. */
#define BAS_FN_BRACKETS 1u /* called as NAME(...), e.g. RGB(r, g, b), RAY(DIST 5) */
#define BAS_FN_BARE 2u     /* called as a bare word, e.g. INKEY$, MM.HRES */

/* Register NAME (case-insensitive; letters, digits, '_' and '.', optional
 * type suffix for functions such as "INKEY$"). A name may be both a command
 * and a function. Registering before or after bas_load works; registering a
 * name twice replaces the handler. Returns 0, or -1 for an invalid name or
 * when out of memory. A statement whose first word is not a known command,
 * SUB or assignment fails with "Unknown command" only when it runs.
 * A command registered as "OPTION" gets every OPTION statement whose
 * first word the core does not handle itself (EXPLICIT, DEFAULT, BASE,
 * ANGLE, ESCAPE, CONTINUATION LINES), its arguments starting at that word
 * (OPTION LIST, OPTION CASE UPPER); without one such a statement fails
 * with "Invalid syntax". */
int bas_add_command(bas_vm *vm, const char *name, bas_cmd_fn fn, void *ud);
int bas_add_function(bas_vm *vm, const char *name, bas_fun_fn fn, void *ud,
                     unsigned flags);

/* MM.INFO(NAME ...) and MM.INFO$(NAME ...) (one function, as on the
 * firmware: the "$" is optional) dispatch on registered properties. name is
 * one or more words separated by single blanks ("HEAP", "EXISTS FILE",
 * "FLASH ADDRESS"), matched case-insensitively against the first tokens
 * inside the brackets; the longest match wins. The handler gets the tokens
 * after the name's words (bas_arg_int(a, 0, ...) is the n of MM.INFO(FLASH
 * ADDRESS n)) and returns any type; like the firmware it may ignore tokens
 * it does not need. No match raises "Invalid syntax". The core registers
 * DEVICE, VERSION, UPTIME, HEAP, CPUSPEED, PLATFORM, ID, MAX GP, LINE,
 * ERRNO, ERRMSG, VARCNT and OPTION ...; other families add theirs (FONTWIDTH,
 * HPOS, SOUND, DRIVE, ...). Registering a name again replaces it. Returns 0,
 * or -1 for an invalid name or when out of memory. */
int bas_add_info(bas_vm *vm, const char *name, bas_fun_fn fn, void *ud);

/* ---- argument access for handlers --------------------------------------
 * args covers the tokens after the command word (or inside the brackets of a
 * function call). Arguments are comma separated at bracket depth 0; empty
 * ones count ("LINE 0,0,100,100,,RGB(RED)" has 6, the 5th empty). Index i
 * is 0-based and counts from the first argument after any words consumed
 * with bas_arg_word. Every helper that fails raises the BASIC error itself
 * and does not return. */

/* If the next token is the word (case-insensitive), consume it, return 1. */
int bas_arg_word(bas_args *a, const char *word);
/* If the next tokens are the blank-separated words (case-insensitive),
 * consume them and return how many; else 0 and nothing is consumed. */
int bas_arg_words(bas_args *a, const char *words);
/* Makes word (case-insensitive, at bracket depth 0) separate arguments
 * like a comma from now on in this statement (at most three words), as in
 * RENAME a$ AS b$, COPY a$ TO b$, OPEN f$ FOR mode AS #n. Returns the
 * index of the argument that follows the first such word, or -1 if the
 * word is not there. */
int bas_arg_split_at(bas_args *a, const char *word);
/* 1 if no tokens are left (after consumed words). */
int bas_arg_empty(bas_args *a);
/* Number of comma-separated arguments left (0 when nothing is left). */
int bas_arg_count(bas_args *a);
/* Raise "Argument count" unless min <= count <= max; returns the count. */
int bas_arg_check(bas_args *a, int min, int max);
/* 1 if argument i exists and is not empty. */
int bas_arg_present(bas_args *a, int i);
/* Argument i as an integer in lo..hi; a float is rounded half away from
 * zero first. Raises "Expected a number", "Number too large" (beyond int64)
 * or "V is invalid (valid is LO to HI)". An absent argument raises
 * "Argument count". A leading '#' is skipped. */
int64_t bas_arg_int(bas_args *a, int i, int64_t lo, int64_t hi);
/* Argument i as a float (integers converted). NaN and infinities are
 * returned as they are. */
double bas_arg_float(bas_args *a, int i);
/* Argument i as a string; *len gets its length. Valid until the end of the
 * statement. Raises "Expected a string". */
const char *bas_arg_str(bas_args *a, int i, size_t *len);
/* Argument i of any type. */
bas_value bas_arg_value(bas_args *a, int i);
/* 1 if argument i starts with '#' (SPRITE LOADARRAY #1, ...). */
int bas_arg_hash(bas_args *a, int i);
/* The source text of argument i as written (trimmed); NULL and *len = 0 if
 * absent. Not terminated; valid while the program is loaded. */
const char *bas_arg_text(bas_args *a, int i, size_t *len);
/* 1 if argument i is exactly one bare word (a name without brackets), as in
 * TEXT x, y, s$, CM or FRAMEBUFFER WRITE F or RGB(RED). */
int bas_arg_is_word(bas_args *a, int i);

/* Argument i as a variable to assign (a scalar, an array element or a
 * structure member, as INPUT takes it): its type, BAS_INTEGER, BAS_FLOAT or
 * BAS_STRING, raising what INPUT raises for anything else ("Invalid
 * variable", "Cannot change a constant", "... is not declared").
 * bas_arg_store assigns v to it as LET does (a number to a string or the
 * reverse: "Expected a ..."; a string past its LENGTH: "String too long"). */
int bas_arg_var_type(bas_args *a, int i);
void bas_arg_store(bas_args *a, int i, bas_value v);

/* Argument i names a label (a bare word: else "Expected label"; unknown:
 * "Cannot find label"): reads up to n integer DATA items from the first
 * DATA statement at or after it into out[] (floats rounded, an empty item
 * 0, a string "Expected a number") and returns how many there were (less
 * than n when the program's DATA ends first). The program's own READ
 * position is left where it was (TILEMAP CREATE / ATTR). */
size_t bas_arg_data_ints(bas_args *a, int i, int64_t *out, size_t n);

/* A whole array passed as NAME(). */
typedef struct bas_array {
    bas_type type;
    const char *name; /* upper case, without suffix; NUL-terminated */
    int ndim;         /* 1..5 */
    int dim[5];       /* elements in each dimension (first varies fastest) */
    int base;         /* OPTION BASE: subscript of the first element */
    size_t count;     /* total elements */
    int64_t *ints;    /* BAS_INTEGER: count elements */
    double *floats;   /* BAS_FLOAT: count elements */
    /* BAS_STRING: element k is at strings + k * stride; its byte 0 is the
     * length, then up to stride - 1 bytes (the LENGTH capacity). */
    unsigned char *strings;
    size_t stride;
} bas_array;

/* If argument i has the form NAME() fill *out (pointers into the live array,
 * valid until the array is erased) and return 1; return 0 if it is not of
 * that form. An undeclared NAME raises "NAME is not declared"; a scalar
 * raises "Array dimensions". */
int bas_arg_array(bas_args *a, int i, bas_array *out);
/* Read / write element k of a string array. Writing more than the capacity
 * raises "String too long". */
const char *bas_array_str(const bas_array *arr, size_t k, size_t *len);
void bas_array_set_str(bas_vm *vm, const bas_array *arr, size_t k,
                       const char *s, size_t len);

/* ---- interrupts posted by the embedder ---------------------------------
 * For events the core does not see (the end of a PLAY, ...). Argument i
 * names the routine as SETTICK's target does: a SUB without parameters,
 * or a label / line number whose code ends in IRETURN. bas_arg_interrupt
 * returns a handle (the same one for the same target) valid until the
 * next RUN; it raises "Cannot find label" or "Too many interrupts" (more
 * than 8 distinct targets). bas_post_interrupt makes the routine run at
 * the first statement boundary once the TIMER clock reaches due_ms (any
 * past time: the next boundary); a PAUSE is cut there, as for SETTICK.
 * Like SETTICK's routines it never nests inside another interrupt and
 * waits until that one's IRETURN / END SUB; posting again before it ran
 * just moves its due time. bas_cancel_interrupt takes a post back. Unknown
 * handles are ignored. */
int bas_arg_interrupt(bas_args *a, int i);
void bas_post_interrupt(bas_vm *vm, int handle, double due_ms);
void bas_cancel_interrupt(bas_vm *vm, int handle);
/* ON PS2's routine as an interrupt handle for bas_post_interrupt (the
 * embedder sees the keyboard's events), or -1 when ON PS2 is off. */
int bas_on_ps2(const bas_vm *vm);
/* The clock due_ms is on: host->now_ms's (ms, any origin). */
double bas_clock_ms(bas_vm *vm);

/* Every name a program may use as a command or function, one call of fn
 * each, for tools and for the test that keeps docs/commands.md true: the
 * core's statement keywords (kind 'k', e.g. "EXIT DO"), its built-in
 * functions ('f', "ABS(" with the bracket when it takes one, "PI"), and
 * every registered command ('c', "RAY") and function ('f': "RGB(" for
 * BAS_FN_BRACKETS, "INKEY$" for BAS_FN_BARE). name is valid during the
 * call only. */
void bas_list_names(bas_vm *vm, void (*fn)(void *ctx, const char *name, char kind),
                    void *ctx);

/* ---- variables seen from outside (LIST VARIABLES, VAR SAVE / RESTORE) --- */
typedef struct bas_var {
    const char *name;   /* upper case, without its suffix */
    char type;          /* 'i' INTEGER, 'f' FLOAT, 's' STRING */
    int suffix;         /* it was created with its type suffix (% ! $) */
    int local;          /* a LOCAL of a running SUB or FUNCTION */
    int is_const;
    int ndim;           /* 0 for a scalar */
    int ubound[5];      /* each dimension's upper bound, as DIM gave it */
    int cap;            /* a string's capacity (LENGTH), 1..255 */
    size_t count;       /* elements (1 for a scalar) */
    void *data;         /* count int64_t, double, or strings of cap + 1
                           bytes each (a length byte, then the text);
                           writable, valid until the program changes it */
} bas_var;

/* Calls fn once for every variable that exists now: the globals and
 * constants, then the locals of the running SUBs and FUNCTIONs. */
void bas_each_var(bas_vm *vm, void (*fn)(void *ctx, const bas_var *v), void *ctx);

/* The global variable name (len bytes, any case, no suffix) into *out:
 * 1, or 0 when there is none. */
int bas_global_var(bas_vm *vm, const char *name, size_t len, bas_var *out);

/* Creates the global scalar name of type 'i', 'f' or 's' (strings of 255),
 * made with its suffix when suffix is set, and fills *out. 0, or -1 when
 * the name is taken; raises "Not enough memory" (call it from a handler). */
int bas_new_global_var(bas_vm *vm, const char *name, size_t len, char type, int suffix,
                       bas_var *out);

/* ---- the variable space and memory for the files layer -----------------
 * SAVE CONTEXT: the global variables and constants (names, types,
 * dimensions, values) and OPTION BASE as one buffer (malloc'd, *len
 * bytes), NULL when out of memory. LOAD CONTEXT: every global variable is
 * replaced by those of such a buffer; -1, with nothing changed, when the
 * buffer is not one bas_context_save made (checked whole first); raises
 * "Not enough memory". Call both outside SUBs (bas_in_sub): a by-reference
 * parameter would point at a freed variable. */
char *bas_context_save(bas_vm *vm, size_t *len);
int bas_context_load(bas_vm *vm, const char *buf, size_t len);
/* SAVE CONTEXT CLEAR: every global variable and constant removed (FOR
 * loops over them dropped, their addresses forgotten). */
void bas_clear_vars(bas_vm *vm);
/* 1 while a SUB or FUNCTION runs. */
int bas_in_sub(const bas_vm *vm);
/* The host bytes [addr, addr + n) of the memory model (PEEK / POKE
 * addresses): all of them inside one variable's storage, else raises the
 * model's error for the first address outside ("Address &H... is not in a
 * variable"). */
uint8_t *bas_mem_span(bas_vm *vm, int64_t addr, size_t n);
/* The host byte at addr and in *avail how many bytes its block holds from
 * there on (at least 1), for readers that learn their length as they go
 * (BLIT COMPRESSED); raises the model's error when addr is in no block. */
uint8_t *bas_mem_block(bas_vm *vm, int64_t addr, size_t *avail);

/* The embedder's own memory in the address model (SPRITE(A): the sprite
 * buffers). Addresses from BAS_MEM_EXT_BASE to BAS_MEM_EXT_END, where the
 * VM never places variables, are handed to this hook at every access, so
 * a block the embedder frees between two accesses is never reached: it
 * returns the host byte at addr and in *avail the bytes of its block from
 * there on (>= 1), or NULL (the model's "not in a variable" error). */
#define BAS_MEM_EXT_BASE 0x30000000u
#define BAS_MEM_EXT_END 0x40000000u
typedef uint8_t *(*bas_mem_ext_fn)(void *ctx, uint32_t addr, size_t *avail);
/* Install (fn, ctx) or remove (NULL) the hook; any time. */
void bas_set_mem_ext(bas_vm *vm, bas_mem_ext_fn fn, void *ctx);

/* The flash in the address model, read-only (the embedder's flash slots:
 * FLASH DISK LOAD data that a program PEEKs or BLITs from). Addresses
 * from BAS_MEM_FLASH_BASE to BAS_MEM_FLASH_END are handed to this hook by
 * the readers (bas_mem_read, bas_mem_block_read); a write there stays the
 * model's "is flash" error. Same contract as bas_mem_ext_fn. */
#define BAS_MEM_FLASH_BASE 0x10000000u
#define BAS_MEM_FLASH_END 0x20000000u
typedef const uint8_t *(*bas_mem_flash_fn)(void *ctx, uint32_t addr, size_t *avail);
void bas_set_mem_flash(bas_vm *vm, bas_mem_flash_fn fn, void *ctx);
/* bas_mem_host / bas_mem_block for reading: the flash hook's range too. */
const uint8_t *bas_mem_read(bas_vm *vm, uint32_t addr, size_t n);
const uint8_t *bas_mem_block_read(bas_vm *vm, int64_t addr, size_t *avail);

/* ---- DEFINEFONT ----------------------------------------------------------
 * The loader reads DEFINEFONT #n ... END DEFINEFONT blocks (n 2..5, 8..16)
 * as data. At every bas_load the hook hears fn(ctx, 0, NULL, 0) first (the
 * old program's fonts are gone), then after a successful load fn(ctx, n,
 * data, len) for each font the program defines: the hex words as bytes,
 * each word little-endian (the firmware's font layout: width, height,
 * first code, count, glyph bits). data lives until the next bas_load or
 * bas_free. Setting the hook while a program is loaded reports its fonts. */
#define BAS_FONT_SLOTS 16
typedef void (*bas_font_fn)(void *ctx, int n, const uint8_t *data, size_t len);
void bas_set_font_hook(bas_vm *vm, bas_font_fn fn, void *ctx);

/* Raise a BASIC error with a printf-style message (cut to 63 characters). It
 * is trapped by ON ERROR like any other error and otherwise reported as
 * "[N] line" / "Error : message". Never returns. */
_Noreturn void bas_error(bas_vm *vm, const char *fmt, ...) BAS_PRINTF(2, 3);

#endif
