/* program.c - the program in memory and the commands that work on it:
 * RUN [f$][, cmdline$], NEW, LIST (Title case), LOAD f$[, R], SAVE f$,
 * AUTOSAVE, EDIT [FILE f$], and MM.CMDLINE$. A handler that must restart the interpreter
 * (RUN, NEW, LOAD, AUTOSAVE) records the action and stops the VM with
 * bas_break; the prompt carries the action out (con_do_action). */
#include "console_int.h"

#include "bind_files.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int con_set_program(console *c, const char *text, size_t len)
{
    /* one "\n" after every line, "\r" dropped, so LIST and SAVE see lines */
    size_t need = len + 2;
    if (need > c->prog_cap) {
        char *p = realloc(c->prog, need);
        if (!p)
            return -1;
        c->prog = p;
        c->prog_cap = need;
    }
    size_t n = 0;
    for (size_t i = 0; i < len; i++)
        if (text[i] != '\r')
            c->prog[n++] = text[i];
    if (n && c->prog[n - 1] != '\n')
        c->prog[n++] = '\n';
    c->prog_len = n;
    c->dirty = 1;
    return 0;
}

size_t con_list_line(const char *s, size_t n, char *out, int listcase)
{
    size_t o = 0, i = 0;
    while (i < n) {
        char ch = s[i];
        if (ch == '"') { /* a string literal as written */
            size_t j = i + 1;
            while (j < n && s[j] != '"')
                j++;
            if (j < n)
                j++;
            memcpy(out + o, s + i, j - i);
            o += j - i;
            i = j;
            continue;
        }
        if (ch == '\'') { /* a comment as written */
            memcpy(out + o, s + i, n - i);
            o += n - i;
            break;
        }
        if (isalpha((unsigned char)ch) || ch == '_') {
            size_t j = i;
            while (j < n && (isalnum((unsigned char)s[j]) || s[j] == '_' || s[j] == '.'))
                j++;
            if (j < n && s[j] == '$')
                j++;
            /* a number's exponent (1e5) is not a word */
            int in_number = i > 0 && isdigit((unsigned char)s[i - 1]);
            const char *kw = in_number ? NULL : con_keyword(s + i, j - i);
            if (kw) {
                for (size_t k = 0; k < j - i; k++) /* OPTION CASE */
                    out[o + k] = listcase == 1   ? (char)tolower((unsigned char)kw[k])
                                 : listcase == 2 ? (char)toupper((unsigned char)kw[k])
                                                 : kw[k];
            } else {
                memcpy(out + o, s + i, j - i);
            }
            o += j - i;
            int rem = kw && strcmp(kw, "Rem") == 0;
            i = j;
            if (rem) { /* the rest of a REM line as written */
                memcpy(out + o, s + i, n - i);
                o += n - i;
                break;
            }
            continue;
        }
        out[o++] = ch;
        i++;
    }
    while (o > 0 && (out[o - 1] == ' ' || out[o - 1] == '\t'))
        o--; /* the firmware's tokeniser trims a line's trailing blanks */
    out[o] = 0;
    return o;
}

char *con_list_text(console *c, size_t *len)
{
    char *out = malloc(c->prog_len * 2 + 2 * CON_LINE_MAX + 2);
    if (!out)
        return NULL;
    size_t o = 0, i = 0;
    while (i < c->prog_len) {
        size_t j = i;
        while (j < c->prog_len && c->prog[j] != '\n')
            j++;
        size_t n = j - i;
        if (n > CON_LINE_MAX) { /* a line LIST could not show: kept as is */
            memcpy(out + o, c->prog + i, n);
            o += n;
        } else {
            o += con_list_line(c->prog + i, n, out + o, c->opt.listcase);
        }
        out[o++] = '\n';
        i = j + 1;
    }
    *len = o;
    return out;
}

/* ---- LIST ---------------------------------------------------------------- */

/* Waits for a key at a full screen (a terminal only). 0: go on, 1: stop. */
static int page_pause(console *c)
{
    con_print(c, "PRESS ANY KEY ...");
    fflush(stdout);
    con_term_raw(c, 1);
    int k = con_key(c);
    con_term_raw(c, 0);
    con_print(c, "\r                 \r");
    return k == 3 || k == 27 || k == CON_EOF;
}

static void list_text(console *c, const char *text, size_t len, int paged, int title)
{
    int rows = 24, shown = 0;
    const char *e = getenv("LINES");
    if (e && atoi(e) > 2)
        rows = atoi(e);
    char *out = malloc(2 * CON_LINE_MAX + 2);
    if (!out)
        return;
    size_t i = 0;
    while (i < len) {
        size_t j = i;
        while (j < len && text[j] != '\n')
            j++;
        size_t n = j - i;
        if (n > 2 * CON_LINE_MAX)
            n = 2 * CON_LINE_MAX;
        size_t o;
        if (title) {
            o = con_list_line(text + i, n > CON_LINE_MAX ? CON_LINE_MAX : n, out, c->opt.listcase);
        } else {
            memcpy(out, text + i, n);
            o = n;
        }
        con_write(c, out, o);
        con_write(c, "\n", 1);
        i = j < len ? j + 1 : len;
        if (paged && c->tty && ++shown >= rows - 1 && i < len) {
            if (page_pause(c))
                break;
            shown = 0;
        }
    }
    free(out);
}

void con_list_paged(console *c, const char *text, size_t len)
{
    list_text(c, text, len, 1, 0);
}

static void cmd_list(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    int all = bas_arg_word(a, "ALL");
    if (!all) {
        int cmds = bas_arg_word(a, "COMMANDS"), funs = !cmds && bas_arg_word(a, "FUNCTIONS");
        if (cmds || funs) {
            if (!bas_arg_empty(a))
                bas_error(vm, "Syntax");
            con_list_names(c, funs);
            return;
        }
        if (bas_arg_word(a, "VARIABLES")) {
            con_list_vars(c, a);
            return;
        }
        if (bas_arg_word(a, "OPTIONS")) {
            con_option_list(c);
            return;
        }
        if (bas_arg_word(a, "TYPE")) {
            size_t l = 0;
            const char *t = bas_arg_empty(a) ? NULL : bas_arg_text(a, 0, &l);
            bas_list_types(vm, t ? t : "", t ? l : 0);
            return;
        }
        if (bas_arg_word(a, "COLLISIONS"))
            bas_error(vm, "LIST COLLISIONS: not simulated (no variable hash table)");
        if (bas_arg_word(a, "PINS") || bas_arg_word(a, "SYSTEM"))
            bas_error(vm, "LIST PINS and LIST SYSTEM need PicoMite hardware");
    }
    if (bas_arg_empty(a)) {
        list_text(c, c->prog, c->prog_len, !all, 1);
        return;
    }
    bas_arg_check(a, 1, 1);
    size_t nlen, len;
    const char *name = bas_arg_str(a, 0, &nlen);
    char *text = con_read_program(c, name, nlen, &len);
    list_text(c, text, len, !all, 0);
    free(text);
}

/* ---- RUN, NEW, LOAD, SAVE, AUTOSAVE --------------------------------------- */

static void load_file(console *c, bas_vm *vm, bas_args *a)
{
    size_t nlen, len;
    const char *name = bas_arg_str(a, 0, &nlen);
    char *text = con_read_program(c, name, nlen, &len);
    int bad = con_set_program(c, text, len);
    free(text);
    if (bad)
        bas_error(vm, "Not enough memory");
    bind_set_current(c->cfg.bind, name, nlen, ".bas");
    con_saved_vars_clear(); /* a new program: the saved variables go */
}

static void stop_for(console *c, bas_vm *vm, con_action act)
{
    c->action = act;
    bas_break(vm); /* the interpreter stops right after this command */
}

static void cmd_run(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    char cmd[CON_LINE_MAX + 1] = "";
    if (!bas_arg_empty(a)) {
        int n = bas_arg_check(a, 1, 2);
        if (n == 2 && bas_arg_present(a, 1)) {
            size_t l;
            const char *s = bas_arg_str(a, 1, &l);
            snprintf(cmd, sizeof cmd, "%.*s", (int)l, s);
        }
        if (bas_arg_present(a, 0))
            load_file(c, vm, a);
    }
    memcpy(c->cmdline, cmd, sizeof cmd);
    stop_for(c, vm, ACT_RUN);
}

static void cmd_new(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    if (!bas_arg_empty(a)) {
        size_t l;
        const char *t = bas_arg_text(a, 0, &l);
        bas_error(vm, "Unexpected text: %.*s", (int)l, t ? t : "");
    }
    c->prog_len = 0;
    c->dirty = 1;
    bind_set_current(c->cfg.bind, NULL, 0, NULL);
    con_saved_vars_clear();
    stop_for(c, vm, ACT_CLEARED);
}

static void cmd_load(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    if (bind_load_image(c->cfg.bind, vm, a)) /* LOAD BMP / IMAGE: the display */
        return;
    int n = bas_arg_check(a, 1, 2);
    int run = 0;
    if (n == 2) {
        size_t l;
        const char *t = bas_arg_text(a, 1, &l);
        if (!(l == 1 && toupper((unsigned char)t[0]) == 'R'))
            bas_error(vm, "Invalid syntax"); /* the firmware's SyntaxError() */
        run = 1;
    } else if (!bas_at_prompt(vm)) {
        bas_error(vm, "Invalid in a program"); /* only LOAD f$, R runs on */
    }
    load_file(c, vm, a);
    c->cmdline[0] = 0;
    stop_for(c, vm, run ? ACT_RUN : ACT_CLEARED);
}

static void cmd_save(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    if (bind_save_image(c->cfg.bind, vm, a)) /* SAVE IMAGE: the display */
        return;
    bas_arg_check(a, 1, 1);
    size_t nlen;
    const char *name = bas_arg_str(a, 0, &nlen);
    con_write_program(c, name, nlen);
}

static void cmd_autosave(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    c->autosave_append = bas_arg_word(a, "APPEND");
    c->autosave_crunch = c->autosave_noecho = 0;
    if (!c->autosave_append && !bas_arg_empty(a)) {
        /* the firmware looks at the first letter only: C[RUNCH], N[OECHO] */
        size_t l;
        const char *t = bas_arg_text(a, 0, &l);
        int k = t && l ? toupper((unsigned char)t[0]) : 0;
        if (k == 'C')
            c->autosave_crunch = 1;
        else if (k == 'N')
            c->autosave_noecho = 1;
        else
            bas_error(vm, "Invalid syntax");
    } /* after APPEND the firmware reads nothing more of the line */
    bind_set_current(c->cfg.bind, NULL, 0, NULL);
    stop_for(c, vm, ACT_AUTOSAVE);
}

/* EDIT, or EDIT FILE f$ (the file is read when the editor starts). */
static void cmd_edit(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    if (bas_arg_word(a, "FILE")) { /* also in a program, which goes on after it */
        bas_arg_check(a, 1, 1);
        size_t nlen;
        const char *name = bas_arg_str(a, 0, &nlen);
        con_file_name(c, name, nlen, c->edit_path, sizeof c->edit_path);
        c->edit_clear = 0;
        if (c->running) {
            if (con_edit_file(c) != BAS_OK)
                bas_error(vm, "Not enough memory");
            return;
        }
        stop_for(c, vm, ACT_EDIT_FILE);
        return;
    }
    if (c->running) /* EDIT and EDIT f$: at the prompt only (manual) */
        bas_error(vm, "Invalid in a program");
    if (!bas_arg_empty(a)) { /* EDIT f$: the file, the variables cleared */
        bas_arg_check(a, 1, 1);
        size_t nlen;
        const char *name = bas_arg_str(a, 0, &nlen);
        con_file_name(c, name, nlen, c->edit_path, sizeof c->edit_path);
        c->edit_clear = 1;
        stop_for(c, vm, ACT_EDIT_FILE);
        return;
    }
    bind_set_current(c->cfg.bind, NULL, 0, NULL);
    stop_for(c, vm, ACT_EDIT);
}

/* CMM2 LOAD f$ [, R] and CMM2 RUN [f$] [, cmdline$]: the file prepared by
 * the CMM2 loader (bind_cmm2_read) becomes the program in memory; LOAD
 * says "Importing NAME" for each #INCLUDE; R and RUN run it. */
static void cmd_cmm2(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    char cmd[CON_LINE_MAX + 1] = "";
    int load = bas_arg_word(a, "LOAD");
    if (!load && !bas_arg_word(a, "RUN"))
        bas_error(vm, "Unknown command");
    int run = !load, file = 0;
    if (load) {
        int n = bas_arg_check(a, 1, 2);
        if (n == 2) {
            size_t l;
            const char *t = bas_arg_text(a, 1, &l);
            if (!t || toupper((unsigned char)t[0]) != 'R')
                bas_error(vm, "Invalid syntax");
            run = 1;
        } else if (!bas_at_prompt(vm)) {
            bas_error(vm, "Invalid in a program");
        }
        file = 1;
    } else if (!bas_arg_empty(a)) {
        int n = bas_arg_check(a, 1, 2);
        size_t l0 = 0, l1 = 0;
        if (bas_arg_present(a, 0))
            bas_arg_str(a, 0, &l0), file = 1;
        if (n == 2 && bas_arg_present(a, 1)) {
            const char *s = bas_arg_str(a, 1, &l1);
            snprintf(cmd, sizeof cmd, "%.*s", (int)l1, s);
        }
        if (l0 + l1 + 3 > 255) /* "\"name\",cmdline" in one string */
            bas_error(vm, "RUN command line too long");
    }
    if (file) {
        size_t nlen, len;
        const char *name = bas_arg_str(a, 0, &nlen);
        char *text = bind_cmm2_read(c->cfg.bind, name, nlen, load, &len);
        int bad = con_set_program(c, text, len);
        free(text);
        if (bad)
            bas_error(vm, "Not enough memory");
        con_saved_vars_clear(); /* a new program: the saved variables go */
    }
    memcpy(c->cmdline, cmd, sizeof cmd);
    stop_for(c, vm, run ? ACT_RUN : ACT_CLEARED);
}

/* FM: the file manager, at the prompt only. */
static void cmd_fm(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    if (c->running)
        bas_error(vm, "Invalid in a program");
    if (!bas_arg_empty(a))
        bas_error(vm, "Syntax");
    stop_for(c, vm, ACT_FM);
}

static bas_value fun_cmdline(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    console *c = ud;
    return bas_string(c->cmdline, strlen(c->cmdline));
}

int con_register(console *c)
{
    bas_vm *vm = c->cfg.vm;
    con_flash_install(c);
    return bas_add_command(vm, "RUN", cmd_run, c) ||
           bas_add_command(vm, "NEW", cmd_new, c) ||
           bas_add_command(vm, "LIST", cmd_list, c) ||
           bas_add_command(vm, "LOAD", cmd_load, c) ||
           bas_add_command(vm, "CMM2", cmd_cmm2, c) ||
           bas_add_command(vm, "SAVE", cmd_save, c) ||
           bas_add_command(vm, "AUTOSAVE", cmd_autosave, c) ||
           bas_add_command(vm, "EDIT", cmd_edit, c) ||
           bas_add_command(vm, "FM", cmd_fm, c) ||
           bas_add_function(vm, "MM.CMDLINE$", fun_cmdline, c, BAS_FN_BARE) ||
           con_vars_register(c) || con_help_register(c) || con_options_register(c) ||
           con_calc_register(c);
}
