/* console_int.h - the prompt's state shared by its files: the program in
 * memory, the terminal, the command a BASIC command handler asked the
 * prompt to carry out. Not for use outside src/console. */
#ifndef RAYMITE_CONSOLE_INT_H
#define RAYMITE_CONSOLE_INT_H

#include "console.h"

#include <stddef.h>
#include <termios.h>

#define CON_LINE_MAX 255   /* the firmware's input line (STRINGSIZE - 1) */
#define CON_HISTORY 50     /* command lines kept for Up / Down */
#define CON_PATH_MAX 4096

/* What a handler (RUN, NEW, LOAD, AUTOSAVE) left for the prompt to do once
 * the interpreter has stopped (the handler stops it with bas_break). */
typedef enum con_action {
    ACT_NONE = 0,
    ACT_RUN,      /* run the program in memory from its start */
    ACT_CLEARED,  /* the program was replaced (NEW, LOAD): fresh state */
    ACT_AUTOSAVE, /* read a program from the console */
    ACT_EDIT,     /* the full-screen editor on the program */
    ACT_EDIT_FILE, /* the editor on the file edit_path */
    ACT_FM        /* the file manager (fm.c) */
} con_action;

/* Result of reading a key or a line. */
enum { CON_EOF = -1, CON_INTR = -2, CON_CLEAR = -4 /* F5: clear the screen */,
       CON_TIMEOUT = -5 };

/* Special keys, as the firmware's console codes them (manual Appendix H). */
enum {
    KEY_UP = 128, KEY_DOWN = 129, KEY_LEFT = 130, KEY_RIGHT = 131,
    KEY_INSERT = 132, KEY_DEL = 127, KEY_HOME = 134, KEY_END = 135,
    KEY_PGUP = 136, KEY_PGDN = 137, KEY_F1 = 145, KEY_F2 = 146,
    KEY_F3 = 147, KEY_F4 = 148, KEY_F5 = 149, KEY_F6 = 150, KEY_F7 = 151, KEY_F8 = 152,
    KEY_F9 = 153, KEY_F10 = 154, KEY_F11 = 155, KEY_F12 = 156, KEY_SF3 = 179
};

/* The saved options (options.c). */
typedef struct con_options {
    int listcase;   /* 0 Title, 1 lower, 2 UPPER: LIST's keywords */
    int tab;        /* 2, 3, 4 or 8: the editor's Tab */
    int colourcode; /* OPTION COLOURCODE: the editor colours the syntax */
    int autorun;    /* OPTION AUTORUN: 0 off, 1..3 flash slot n, 4 ON (the program
                       in memory): the firmware's values (MAXFLASHSLOTS + 1 = ON) */
    int noreset;    /* OPTION AUTORUN ..., NORESET */
    int defmode;    /* OPTION DEFAULT MODE: the screen mode the prompt starts in */
    char fkey[10][64]; /* OPTION F1, F5..F9: the text the key types ("" none) */
} con_options;

typedef struct console {
    console_cfg cfg;
    /* the program in memory, as text (lines end in "\n") */
    char *prog;
    size_t prog_len, prog_cap;
    char cmdline[CON_LINE_MAX + 1]; /* MM.CMDLINE$ of the current run */
    con_action action;
    con_options opt;
    int dirty;               /* the program changed since it was kept */
    int running;             /* the program runs (not a line typed at the prompt) */
    int autosave_append;     /* AUTOSAVE APPEND: add to the program */
    int autosave_crunch;     /* AUTOSAVE CRUNCH: comments, indents, blank lines go */
    int autosave_noecho;     /* AUTOSAVE NOECHO: nothing echoed (until a pause) */
    /* input */
    int tty;                 /* stdin and stdout are a terminal */
    int raw;                 /* 0 untouched, 1 running, 2 editing */
    struct termios saved;
    unsigned char ibuf[4096];
    size_t ipos, ilen;
    int eof;
    int ended;               /* the prompt saw the end of input */
    char *hist[CON_HISTORY];
    int nhist;
    int insert;              /* insert (1) or overtype (0) at the prompt */
    int decode;              /* decode key sequences also from a pipe (EDIT) */
    int win_key;             /* the last rd() result was a window key code */
    int line_x, line_y;      /* where the edited line starts on the screen */
    int line_shown;          /* its length drawn there last */
    char inject[256];        /* keys a function key typed, still to come */
    int inj_pos, inj_len;
    size_t edit_line, edit_col; /* where EDIT opens next (0-based) */
    char edit_path[CON_PATH_MAX]; /* EDIT FILE's host file */
    int edit_clear;          /* EDIT f$ (not EDIT FILE): the variables go, as at EDIT */
    int edit_plain;          /* the file edited is no .bas: no colours, no line limit */
    struct con_fm *fm;       /* FM's panels, kept for the next FM (fm.c) */
} console;

/* ---- output (console.c) ---------------------------------------------- */
void con_print(console *c, const char *s);
void con_write(console *c, const char *s, size_t n);

/* ---- the program in memory (program.c) -------------------------------- */
/* Registers RUN, NEW, LIST, LOAD, SAVE, AUTOSAVE and MM.CMDLINE$. */
int con_register(console *c);
/* Replaces the program text (copied); -1 when out of memory. */
int con_set_program(console *c, const char *text, size_t len);
/* LIST's Title-case form of one line into out (cap >= 2 * n + 1). */
size_t con_list_line(const char *s, size_t n, char *out, int listcase);
/* text (lines ending "\n") on the console as it is, a page at a time in a
 * terminal (PRESS ANY KEY ...). */
void con_list_paged(console *c, const char *text, size_t len);
/* LIST COMMANDS (functions = 0) and LIST FUNCTIONS (listcmd.c). */
void con_list_names(console *c, int functions);
/* LIST VARIABLES [s%()] (vars.c). */
void con_list_vars(console *c, bas_args *a);
/* The whole program as LIST shows it (malloc'd), NULL when out of memory. */
char *con_list_text(console *c, size_t *len);
/* Carries out c->action after the interpreter stopped with BAS_BREAK. */
void con_do_action(console *c);

/* ---- FLASH's view of the program in memory (flashmem.c) --------------- */
void con_flash_install(console *c);

/* ---- the full-screen editor (editor.c) -------------------------------- */
/* Edits a copy of text (len bytes), the cursor at start_line, start_col
 * (0-based, clamped).
 * Returns 0 when abandoned (ESC), 1 to save (F1), 2 to save and run (F2)
 * with the new text in *out_text (malloc'd) / *out_len, -1 out of memory.
 * Leaves c->edit_line / edit_col at the cursor. */
int con_edit(console *c, const char *text, size_t len, size_t start_line, size_t start_col,
             char **out_text,
             size_t *out_len);

/* ---- CALC and the calculator prompt (calc.c) ---------------------------- */
int con_calc_register(console *c);
/* The typed line with CALC put before each statement that can only be an
 * expression (into out, cap bytes): 1 when it changed, else 0 (out is then
 * not to be used). */
int con_calc_implied(console *c, const char *in, char *out, size_t cap);
/* Is there a program file of that name (or with .bas) on the drives? */
int con_prog_file_exists(console *c, const char *name, size_t n);

/* ---- F12 / Ctrl-A in the editor (beautify.c) ---------------------------- */
/* The text re-indented by its block structure (malloc'd, *out_len bytes),
 * NULL when out of memory; keep_blanks: runs of blank lines become one,
 * else they go. */
char *con_beautify(const char *t, size_t n, int keep_blanks, size_t *out_len);
/* Has the text a blank line that is not the one after an END SUB / END
 * FUNCTION (the editor then asks whether to keep them)? */
int con_beautify_stray_blanks(const char *t, size_t n);

/* ---- colour coding (colour.c) and the editor's screen (edscreen.c) ---- */
/* Colour classes: the editor's colours (OPTION COLOURCODE). */
enum { CC_NORMAL, CC_COMMENT, CC_KEYWORD, CC_QUOTE, CC_NUMBER, CC_STATUS, CC_ERROR, CC_LINE,
       /* FM's: always in colour, each with its own background */
       CC_FM_TITLE, CC_FM_ACTIVE, CC_FM_INACTIVE, CC_FM_STATUS };
/* The colour class of each of the n characters of line s into cls[n];
 * *block: inside a block comment (carried from line to line, 0 at the
 * program's start). */
void con_colour_line(const char *s, size_t n, unsigned char *cls, int *block);

enum { ED_MARK = 1, ED_RULE = 2, ED_MSG = 4 }; /* cell marks */
typedef struct ed_cell {
    char ch;
    unsigned char cls, attr;
} ed_cell;
typedef struct ed_screen {
    console *c;
    int rows, cols;         /* cells; the window's: the screen in the current font */
    int term, win;          /* drawn on the terminal (VT100), on the window */
    int colour;             /* OPTION COLOURCODE */
    int fm;                 /* FM's screen: white on black, its own classes */
    ed_cell *cell, *shown;  /* what to show, what is shown */
    int drawn;              /* shown is on the screen */
    int cx, cy;             /* the cursor's cell */
    int old_cx, old_cy;     /* where the window's cursor was drawn */
    int fw, fh;             /* the window's cell in pixels */
    int32_t fg, bg;         /* the window's colours while editing */
    int32_t save_fg, save_bg;
    int save_mode, save_font, save_scale; /* restored on close when switched */
    int switched;           /* the window's mode or font changed for the editor */
} ed_screen;
/* Sizes the grid (the window's screen, else the terminal), clears the
 * screen(s). -1 when out of memory. */
int ed_screen_open(ed_screen *s, console *c);
void ed_screen_clear(ed_screen *s);
/* n characters of t at (row, col), clipped; colour classes from cls[] or,
 * when cls is NULL, one_cls for all; attr the marks. */
void ed_screen_put(ed_screen *s, int row, int col, const char *t, size_t n,
                   const unsigned char *cls, int one_cls, int attr);
/* Sets the marks (and the class when cls >= 0) of n cells. */
void ed_screen_attr(ed_screen *s, int row, int col, int n, int cls, int attr);
/* Draws what changed since the last show and puts the cursor at cx, cy. */
void ed_screen_show(ed_screen *s);
/* Clears the screen(s) (the window's colours as they were) and frees. */
void ed_screen_close(ed_screen *s);

/* ---- FM, the file manager (fm.c) --------------------------------------- */
/* Runs FM until ESC; BAS_OK, or BAS_ERROR when it cannot start. */
bas_status con_fm(console *c);
void con_fm_free(console *c);
/* The program in memory loaded afresh (no run), and run (console.c). */
void con_fresh(console *c);
bas_status con_run_program(console *c);

/* ---- saved options (options.c) ------------------------------------------ */
void con_options_load(console *c);
int con_options_register(console *c);
/* OPTION LIST / LIST OPTIONS: the banner line and the options that differ
 * from the defaults. */
void con_option_list(console *c);
/* OPTION DEFAULT MODE's mode on the screen (at the start); 0, or -1 when
 * the edition or resolution has not that mode (MODE 1 stays). */
int con_apply_default_mode(console *c);
/* OPTION AUTORUN cancelled (the firmware does so when the program to run
 * is empty or cannot be prepared), and saved. */
void con_autorun_off(console *c);
/* The first banner line of the edition ("PicoMiteVGA MMBasic ... V6.03.00\n"). */
const char *con_banner_line(const console *c);

/* ---- kept across restarts (state.c) ----------------------------------- */
void con_state_save(console *c); /* after every change of the program */
void con_state_load(console *c); /* at the start */
/* $XDG_STATE_HOME/raymite into dir (made when make); -1 when there is none. */
int con_state_dir(char *dir, size_t cap, int make);

/* ---- HELP (help.c) ------------------------------------------------------ */
int con_help_register(console *c);

/* ---- VAR SAVE / RESTORE / CLEAR (vars.c) -------------------------------- */
int con_vars_register(console *c);
/* Erases the saved variables (VAR CLEAR, NEW, a program loaded). */
void con_saved_vars_clear(void);

/* ---- keywords (keywords.c) ------------------------------------------- */
/* The firmware's Title-case spelling of keyword w (len bytes, any case,
 * with its '$' if any), or NULL if w is not a keyword. */
const char *con_keyword(const char *w, size_t len);

/* ---- files (files.c): names on the drives, through bind_files.h -------- */
/* Reads a program file (".bas" added when the name has no extension).
 * Raises the BASIC error itself. Returns malloc'd text. */
char *con_read_program(console *c, const char *name, size_t nlen, size_t *len);
/* SAVE: writes the program as LIST shows it (".bas" added as above). */
void con_write_program(console *c, const char *name, size_t nlen);
/* The sandboxed host path of a file to edit into out (CON_PATH_MAX). */
void con_file_name(console *c, const char *name, size_t nlen, char *out, size_t cap);
/* EDIT FILE's file now, from the handler (EDIT FILE in a program: the
 * program goes on afterwards with its variables, as the firmware's
 * SaveContext / RestoreContext keep them); BAS_OK or BAS_ERROR. */
bas_status con_edit_file(console *c);
/* Writes text to a host path already resolved; NULL, or the firmware's
 * message for the failure. */
const char *con_write_file(const char *path, const char *text, size_t len);

/* ---- input (lineedit.c) ------------------------------------------------- */
void con_term_open(console *c);
void con_term_raw(console *c, int on);
/* The terminal as it was before the prompt started. */
void con_term_restore(console *c);
/* One key: a byte, a KEY_* code, CON_EOF. Waits, pumping the window. */
int con_key(console *c);
/* The same, or CON_TIMEOUT when no key came in timeout_ms (< 0: wait). */
int con_key_timeout(console *c, int timeout_ms);
/* One command line into buf (NUL-terminated, at most CON_LINE_MAX bytes)
 * after the prompt has been printed: edited with the keys of "Editing the
 * Command Line" in a terminal, read plainly otherwise. The function keys
 * type their text (F2 "RUN" Enter, ..., F1 and F5-F9 OPTION F1 ...).
 * Returns the length, CON_EOF at the end of input, CON_INTR for Ctrl-C in
 * a terminal, CON_CLEAR for F5 without text (the caller clears). */
int con_readline(console *c, char *buf, int promptlen);

#endif
