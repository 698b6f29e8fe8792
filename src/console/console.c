/* console.c - the prompt's loop: the firmware's banner, "> ", each line
 * run at once through bas_exec_line, CONTINUE, the shortcuts (*prog, A:),
 * and what RUN / NEW / LOAD / AUTOSAVE asked for once the interpreter has
 * stopped. */
#include "console_int.h"

#include "bind_flash.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The sign-on of the firmware this desktop stands in for (PicoMite.c's
 * MES_SIGNON with the chip letter of an RP2350A in place of the space
 * after "RP2350", Version.h 6.03.00): the VGA or HDMI build by --edition,
 * the LCD editions the plain PicoMite build, which has no "Edition"; then
 * COPYRIGHT and an empty line. */
static const char copyright[] = "Copyright 2011-2026 Geoff Graham\n"
                                "Copyright 2016-2026 Peter Mather\n"
                                "\n";

const char *con_banner_line(const console *c)
{
    switch (c->cfg.bind->gfx.edition) {
    case GFX_ED_HDMI: return "PicoMiteHDMI MMBasic RP2350A Edition V6.03.00\n";
    case GFX_ED_LCD: return "PicoMite MMBasic RP2350A V6.03.00\n";
    default: return "PicoMiteVGA MMBasic RP2350A Edition V6.03.00\n";
    }
}

void con_write(console *c, const char *s, size_t n)
{
    console_host_print(c->cfg.host, s, n);
}

void con_print(console *c, const char *s)
{
    con_write(c, s, strlen(s));
}

/* Errors of the prompt itself, in the firmware's form. */
static void con_error(console *c, const char *msg)
{
    if (c->cfg.host->col)
        con_print(c, "\n");
    con_print(c, "Error : ");
    con_print(c, msg);
    con_print(c, "\n");
}

/* Fresh state for a new or replaced program: variables gone, the program
 * loaded (without running it, its errors unreported until RUN) so that
 * typed lines can call its SUBs. */
/* The end of a run: a stop by an error or a break keeps the RAY engine
 * (bind_program_stopped), END and the end of the program close it. */
static void run_ended(console *c, bas_status st)
{
    if (st == BAS_ERROR || st == BAS_BREAK)
        bind_program_stopped(c->cfg.bind);
    else
        bind_program_end(c->cfg.bind);
}

void con_fresh(console *c)
{
    bas_vm *vm = c->cfg.vm;
    bind_program_end(c->cfg.bind); /* NEW, LOAD: the firmware's ClearRuntime */
    c->cfg.host->mute_errors = 1;
    bas_use_library(vm, 0); /* the library's code runs at RUN only */
    bas_load(vm, "", 0, NULL);
    bas_run(vm); /* an empty run frees every variable */
    bas_use_library(vm, 1);
    if (bas_load(vm, c->prog ? c->prog : "", c->prog_len, NULL) != BAS_OK)
        bas_load(vm, "", 0, NULL);
    c->cfg.host->mute_errors = 0;
}

bas_status con_run_program(console *c)
{
    bas_vm *vm = c->cfg.vm;
    bind_program_start(c->cfg.bind);
    bas_status st = bas_load(vm, c->prog ? c->prog : "", c->prog_len, NULL);
    c->running = 1;
    if (st == BAS_OK)
        st = bas_run(vm);
    c->running = 0;
    run_ended(c, st);
    return st;
}

/* OPTION AUTORUN ON: the program in memory runs; one that cannot be
 * prepared (loaded) prints its error and cancels the option, as the
 * firmware's PrepareProgram failure does. */
static bas_status autorun_program(console *c)
{
    bas_vm *vm = c->cfg.vm;
    bind_program_start(c->cfg.bind);
    bas_status st = bas_load(vm, c->prog ? c->prog : "", c->prog_len, NULL);
    if (st != BAS_OK) {
        con_autorun_off(c);
        bind_program_end(c->cfg.bind);
        return st;
    }
    c->running = 1;
    st = bas_run(vm);
    c->running = 0;
    run_ended(c, st);
    return st;
}

/* AUTOSAVE CRUNCH's filter, the firmware's rule one character at a time:
 * empty lines and the spaces that start a line go, so does everything
 * from a ' outside quotes to the end of the line (a line of only a
 * comment goes whole), a space after a space or a comma; text in quotes
 * stays as it is. REM is kept. */
typedef struct crunch {
    int inq, incomment;
    int last; /* the last character kept outside quotes ('\n' at the start) */
} crunch;

/* 1 when ch is kept, else 0. */
static int crunch_keep(crunch *s, int ch)
{
    if (ch == '\n') {
        s->inq = s->incomment = 0;
        if (s->last == '\n')
            return 0;
        s->last = '\n';
        return 1;
    }
    if (s->incomment || (ch == ' ' && s->last == '\n'))
        return 0;
    if (ch == '"')
        s->inq = !s->inq;
    if (s->inq)
        return 1;
    if (ch == '\'') {
        s->incomment = 1;
        return 0;
    }
    if (ch == ' ' && (s->last == ' ' || s->last == ',')) {
        s->last = ' ';
        return 0;
    }
    s->last = ch;
    return 1;
}

/* AUTOSAVE: program text from the console until Ctrl-Z or F1 (saved), F2
 * (saved and run), Ctrl-C (dropped, the program untouched) or the end of
 * input (saved). A Tab is a space, as the firmware stores it. CRUNCH
 * filters the text (crunch_keep; what is typed is echoed as typed);
 * NOECHO echoes nothing until input pauses for 100 ms, then says how to
 * end and echoes from then on (the firmware's rule). */
static bas_status autosave(console *c)
{
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap);
    if (!buf) {
        con_error(c, "Not enough memory");
        return BAS_ERROR;
    }
    if (c->autosave_append && c->prog_len) {
        while (cap < c->prog_len + 1)
            cap *= 2;
        char *nb = realloc(buf, cap);
        if (!nb) {
            free(buf);
            con_error(c, "Not enough memory");
            return BAS_ERROR;
        }
        buf = nb;
        memcpy(buf, c->prog, c->prog_len);
        n = c->prog_len;
    }
    con_term_raw(c, 1);
    int k, run = 0, keep = 1, prev = 0, first = 1;
    int cr = !c->autosave_append && c->autosave_crunch, echo = !c->autosave_noecho;
    crunch cs = {0, 0, '\n'};
    for (;;) {
        k = con_key_timeout(c, echo || first ? -1 : 100);
        if (k == CON_TIMEOUT) {
            con_print(c, "Enter ctrl-Z, F1, or F2 to exit\n");
            echo = 1;
            continue;
        }
        first = 0;
        if (k == CON_EOF || k == 26 || k == KEY_F1)
            break;
        if (k == KEY_F2) {
            run = 1;
            break;
        }
        if (k == 3) {
            keep = 0;
            break;
        }
        if (k == '\n' && prev == '\r') { /* "\r\n": one line end */
            prev = k;
            continue;
        }
        prev = k;
        if (k == '\r')
            k = '\n';
        if (k == 8 && c->tty && !cr) { /* Backspace while typing */
            if (n && buf[n - 1] != '\n') {
                n--;
                fputs("\b \b", stdout);
            }
            continue;
        }
        if (k != '\n' && k != '\t' && (k < 32 || k > 126))
            continue; /* other keys and control bytes are not program text */
        if (k == '\t')
            k = ' ';
        if (n + 1 >= cap) {
            char *nb = cap < ((size_t)64 << 20) ? realloc(buf, cap * 2) : NULL;
            if (!nb) {
                free(buf);
                con_term_raw(c, 0);
                con_error(c, "Not enough memory");
                return BAS_ERROR;
            }
            buf = nb;
            cap *= 2;
        }
        if (!cr || crunch_keep(&cs, k))
            buf[n++] = (char)k;
        if (echo) {
            char ch = (char)k;
            con_write(c, &ch, 1); /* echoed, as the firmware does */
        }
    }
    con_term_raw(c, 0);
    if (c->cfg.host->col)
        con_print(c, "\n");
    if (keep && con_set_program(c, buf, n) != 0) {
        keep = 0;
        con_error(c, "Not enough memory");
    }
    free(buf);
    if (!keep)
        return BAS_OK;
    con_saved_vars_clear(); /* a new program: the saved variables go */
    con_fresh(c);
    if (run) {
        c->cmdline[0] = 0;
        return con_run_program(c);
    }
    return BAS_OK;
}

/* EDIT: the program, opening at the line of the last error when the
 * program stopped with one, else where the last edit left the cursor. */
static bas_status edit_program(console *c)
{
    int eline = bas_error_line(c->cfg.vm);
    size_t start = eline > 0 ? (size_t)eline - 1 : c->edit_line;
    size_t col = eline > 0 ? 0 : c->edit_col;
    char *text;
    size_t len, llen;
    /* the editor shows the program as LIST does (the firmware edits its
     * listing of the tokenised program) */
    char *listed = con_list_text(c, &llen);
    int r = listed ? con_edit(c, listed, llen, start, col, &text, &len) : -1;
    free(listed);
    if (r < 0) {
        con_error(c, "Not enough memory");
        return BAS_ERROR;
    }
    if (r == 0)
        return BAS_OK;
    int bad = con_set_program(c, text, len);
    free(text);
    if (bad) {
        con_error(c, "Not enough memory");
        return BAS_ERROR;
    }
    con_fresh(c);
    if (r == 2) {
        c->cmdline[0] = 0;
        return con_run_program(c);
    }
    return BAS_OK;
}

/* EDIT FILE: the file named by c->edit_path (a new one when missing);
 * F1 and F2 write it back (the old contents kept as NAME.bak). */
/* ".bas" anywhere in the name, in any case */
static int has_bas(const char *s)
{
    for (; *s; s++)
        if (s[0] == '.' && tolower((unsigned char)s[1]) == 'b' &&
            tolower((unsigned char)s[2]) == 'a' && tolower((unsigned char)s[3]) == 's')
            return 1;
    return 0;
}

bas_status con_edit_file(console *c)
{
    if (c->edit_clear) /* EDIT f$ clears the variables as EDIT does */
        con_fresh(c);
    FILE *f = fopen(c->edit_path, "rb");
    char *old = NULL;
    size_t olen = 0, cap = 0;
    if (f) {
        int ch;
        while ((ch = fgetc(f)) != EOF) {
            if (olen + 1 >= cap) {
                char *n = realloc(old, cap ? cap * 2 : 4096);
                if (!n) {
                    fclose(f);
                    free(old);
                    con_error(c, "Not enough memory");
                    return BAS_ERROR;
                }
                old = n;
                cap = cap ? cap * 2 : 4096;
            }
            old[olen++] = (char)ch;
        }
        fclose(f);
    }
    char *text = NULL;
    size_t len = 0;
    /* a file that is no .bas is edited without colours and without the
     * 255-character line limit (the firmware's fstrstr(".bas") tests) */
    const char *base = strrchr(c->edit_path, '/');
    c->edit_plain = !has_bas(base ? base + 1 : c->edit_path);
    const int colour = c->opt.colourcode;
    if (c->edit_plain)
        c->opt.colourcode = 0;
    int r = con_edit(c, old ? old : "", olen, 0, 0, &text, &len);
    c->opt.colourcode = colour;
    c->edit_plain = 0;
    if (r > 0) {
        /* the firmware writes lines ending CR LF, without one after the
         * last line, and nothing (no backup) when the text is unchanged */
        size_t n = len && text[len - 1] == '\n' ? len - 1 : len, k = 0;
        char *crlf = malloc(2 * n + 1);
        if (!crlf) {
            free(text);
            free(old);
            con_error(c, "Not enough memory");
            return BAS_ERROR;
        }
        for (size_t i = 0; i < n; i++) {
            if (text[i] == '\n')
                crlf[k++] = '\r';
            crlf[k++] = text[i];
        }
        free(text);
        text = crlf;
        len = k;
        if (old && olen == len && memcmp(old, text, len) == 0)
            r = 0;
    }
    if (r > 0) {
        const char *msg = NULL;
        if (old) {
            char bak[CON_PATH_MAX + 8];
            snprintf(bak, sizeof bak, "%s.bak", c->edit_path);
            msg = con_write_file(bak, old, olen);
        }
        if (!msg)
            msg = con_write_file(c->edit_path, text, len);
        if (msg)
            con_error(c, msg);
    }
    free(text);
    free(old);
    return r < 0 ? BAS_ERROR : BAS_OK;
}

/* After the interpreter stopped: do what a command asked for, as often as
 * the program asks again (RUN inside a program). */
static void shortcut(console *c, const char *in, char *out, size_t cap);

static void after(console *c, bas_status st)
{
    /* at a kept stop (kept_stop) the actions wait: the stop is given up
     * first and the prompt outside carries them out */
    const int kept = bas_suspended(c->cfg.vm) > 0;
    for (;;) {
        while (st == BAS_BREAK && c->action != ACT_NONE && !kept) {
            con_action act = c->action;
            c->action = ACT_NONE;
            plat_clear_break(c->cfg.plat);
            switch (act) {
            case ACT_RUN:
                st = con_run_program(c);
                break;
            case ACT_CLEARED:
                con_fresh(c);
                st = BAS_OK;
                break;
            case ACT_AUTOSAVE:
                st = autosave(c);
                break;
            case ACT_EDIT:
                st = edit_program(c);
                break;
            case ACT_EDIT_FILE:
                st = con_edit_file(c);
                break;
            case ACT_FM:
                st = con_fm(c);
                break;
            default:
                st = BAS_OK;
                break;
            }
        }
        if (kept && c->action != ACT_NONE)
            break;
        char *end_cmd = st == BAS_OK ? bas_take_end_command(c->cfg.vm) : NULL;
        if (!end_cmd)
            break;
        /* END cmd$: the command runs as though typed at the prompt (and
         * may itself ask for an action, RUN say) */
        char cmd[CON_LINE_MAX + 64];
        shortcut(c, end_cmd, cmd, sizeof cmd);
        free(end_cmd);
        st = bas_exec_line(c->cfg.vm, cmd, strlen(cmd));
    }
    if (st == BAS_NOMEM)
        con_error(c, "Not enough memory");
    plat_clear_break(c->cfg.plat);
    if (c->dirty) {
        con_state_save(c);
        c->dirty = 0;
    }
}

/* The prompt's shortcuts: "*prog args" is RUN "prog", "args" (when there
 * is such a program file; else "*2" is MM.ANSWER * 2, calc.c); "A:" and
 * "B:" select the drive; a statement that can only be an expression is a
 * CALC. Writes the line to run into out. */
static void shortcut(console *c, const char *in, char *out, size_t cap)
{
    while (*in == ' ')
        in++;
    size_t n = strlen(in);
    while (n && in[n - 1] == ' ')
        n--;
    if (n == 2 && in[1] == ':' && strchr("aAbB", in[0])) {
        snprintf(out, cap, "DRIVE \"%c:\"", tolower((unsigned char)in[0]));
        return;
    }
    size_t fl = 1;
    while (fl < n && in[fl] != ' ')
        fl++;
    if (in[0] == '*' && in[1] != '(' && n > 1 && con_prog_file_exists(c, in + 1, fl - 1)) {
        size_t i = fl;
        size_t j = i;
        while (j < n && in[j] == ' ')
            j++;
        if (j < n)
            snprintf(out, cap, "RUN \"%.*s\", \"%.*s\"", (int)(i - 1), in + 1,
                     (int)(n - j), in + j);
        else
            snprintf(out, cap, "RUN \"%.*s\"", (int)(i - 1), in + 1);
        return;
    }
    char line[CON_LINE_MAX + 2];
    snprintf(line, sizeof line, "%.*s", (int)n, in);
    if (!con_calc_implied(c, line, out, cap))
        snprintf(out, cap, "%s", line);
}

static int is_continue(const char *s)
{
    while (*s == ' ')
        s++;
    if (strncasecmp(s, "CONTINUE", 8) != 0)
        return 0;
    s += 8;
    while (*s == ' ')
        s++;
    return *s == 0;
}

/* Does the program in memory define SUB name (MM.PROMPT, MM.STARTUP)? */
static int has_sub(const console *c, const char *name)
{
    size_t nl = strlen(name);
    for (size_t i = 0; i < c->prog_len;) {
        const char *p = c->prog + i, *e = memchr(p, '\n', c->prog_len - i);
        size_t n = e ? (size_t)(e - p) : c->prog_len - i;
        i += n + 1;
        while (n && *p == ' ')
            p++, n--;
        if (n < 4 || strncasecmp(p, "SUB", 3) != 0 || p[3] != ' ')
            continue;
        p += 3, n -= 3;
        while (n && *p == ' ')
            p++, n--;
        if (n >= nl && strncasecmp(p, name, nl) == 0 &&
            (n == nl || p[nl] == ' ' || p[nl] == '(' || p[nl] == '\''))
            return 1;
    }
    return 0;
}

/* The prompt: "> ", or what SUB MM.PROMPT prints (manual, "MM.PROMPT");
 * "> " after it when it fails, so that the prompt stays usable. Returns
 * the column the typed line starts at. */
static int show_prompt(console *c)
{
    if (c->cfg.host->col)
        con_print(c, "\n");
    if (has_sub(c, "MM.PROMPT")) {
        bas_status st = bas_exec_line(c->cfg.vm, "MM.PROMPT", 9);
        con_term_raw(c, 1);
        if (st == BAS_OK)
            return c->cfg.host->col;
        if (c->cfg.host->col)
            con_print(c, "\n");
    }
    con_print(c, "> ");
    return 2;
}

/* F5: the screen cleared, on the terminal and the window. */
static void clear_screen(console *c)
{
    if (c->tty) {
        fputs("\033[2J\033[H", stdout);
        fflush(stdout);
    }
    if (plat_kind_of(c->cfg.plat) == PLAT_WINDOW) {
        gfx_state *gs = &c->cfg.bind->gfx;
        gfx_cls(gs, gs->bg);
    }
    c->cfg.host->col = 0;
}

static char *read_host_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = fs_read_stream(f, len);
    fclose(f);
    return buf;
}

/* One line read at the prompt and run: 0 when done, 1 when it is CONTINUE
 * (the caller resumes), -1 at the end of input. */
static int prompt_line(console *c)
{
    char line[CON_LINE_MAX + 2], cmd[CON_LINE_MAX + 64];
    if (c->ended) /* the end of input came at a kept stop's prompt */
        return -1;
    con_term_raw(c, 1); /* before the prompt shows: keys typed now are the line's */
    int plen = show_prompt(c);
    fflush(stdout);
    int n = con_readline(c, line, plen);
    /* the typed line is on the terminal; the column is back at 0 */
    c->cfg.host->col = 0;
    int window = plat_kind_of(c->cfg.plat) == PLAT_WINDOW;
    if (!c->tty && !window && n >= 0) { /* echoed, as the firmware echoes what it is sent */
        for (int i = 0; i < n; i++)
            if (line[i] >= 32 && line[i] < 127)
                con_write(c, &line[i], 1);
        con_print(c, "\n");
    }
    if (n == CON_EOF) {
        if (!c->tty)
            con_print(c, "\n");
        c->ended = 1;
        return -1;
    }
    if (n == CON_CLEAR) {
        clear_screen(c);
        return 0;
    }
    if (n == CON_INTR || n == 0)
        return 0;
    if (is_continue(line))
        return 1;
    shortcut(c, line, cmd, sizeof cmd);
    after(c, bas_exec_line(c->cfg.vm, cmd, strlen(cmd)));
    return 0;
}

/* A stop inside a SUB, FUNCTION or GOSUB, kept by the interpreter with
 * the routine's frames (bas_set_suspend): the prompt runs right here until
 * CONTINUE (1: the run resumes) or something that ends the stopped run:
 * RUN, NEW, LOAD, EDIT, AUTOSAVE (their action is carried out by the
 * prompt outside once the run has ended), a program loaded, the end of
 * input (0). */
static int kept_stop(void *ctx, bas_status why)
{
    console *c = ctx;
    bas_vm *vm = c->cfg.vm;
    const uint32_t gen = bas_load_generation(vm);
    const int was_running = c->running;
    c->running = 0;
    if (was_running)
        run_ended(c, why); /* as when a run stops at its top level */
    plat_clear_break(c->cfg.plat);
    after(c, why); /* END cmd$ */
    for (;;) {
        if (c->action != ACT_NONE || !bas_suspend_alive(vm, gen))
            return 0;
        int r = prompt_line(c);
        if (r < 0)
            return 0;
        if (r == 1) {
            c->running = was_running;
            return 1;
        }
    }
}

int console_run(const console_cfg *cfg)
{
    console con;
    memset(&con, 0, sizeof con);
    console *c = &con;
    c->cfg = *cfg;
    con_term_open(c);
    con_term_raw(c, 0);
    c->cfg.host->errors_to_console = 1;
    int code = 0;
    if (con_register(c)) {
        fputs("raymite: out of memory\n", stderr);
        return 1;
    }
    con_options_load(c);
    if (c->opt.defmode != 1)
        con_apply_default_mode(c); /* the device boots in it (MODE 1 when it has not it) */
    con_state_load(c);
    c->dirty = 0;
    /* OPTION AUTORUN: the program in memory (ON) or flash slot n; with a
     * program to run the firmware starts without the banner */
    const int ar = c->opt.autorun;
    const int slot = ar >= 1 && ar <= BIND_FLASH_SLOTS ? ar : 0;
    const int ar_has = slot ? bind_flash_has_program(slot) : c->prog_len > 0;
    if (!(ar && ar_has)) {
        con_print(c, con_banner_line(c));
        con_print(c, copyright);
    }
    con_fresh(c);
    if (has_sub(c, "MM.STARTUP")) /* run once at power-up (manual, "MM.STARTUP") */
        after(c, bas_exec_line(c->cfg.vm, "MM.STARTUP", 10));
    if (ar && !cfg->prog_path) {
        if (!ar_has) {
            con_autorun_off(c); /* nothing to run: the firmware cancels the option */
        } else if (slot) {
            char line[16]; /* as though typed: the program in memory stays */
            snprintf(line, sizeof line, "FLASH RUN %d", slot);
            after(c, bas_exec_line(c->cfg.vm, line, strlen(line)));
        } else {
            after(c, autorun_program(c));
        }
    }
    if (cfg->prog_path) {
        size_t len;
        char *text = read_host_file(cfg->prog_path, &len);
        if (!text || con_set_program(c, text, len)) {
            con_error(c, text ? "Not enough memory" : "Could not find the file");
        } else {
            size_t o = 0;
            for (int i = 0; i < cfg->nargs && o + 1 < sizeof c->cmdline; i++)
                o += (size_t)snprintf(c->cmdline + o, sizeof c->cmdline - o, "%s%s",
                                      i ? " " : "", cfg->args[i]);
            after(c, con_run_program(c));
        }
        free(text);
    }
    bas_set_suspend(c->cfg.vm, kept_stop, c);
    for (;;) {
        int r = prompt_line(c);
        if (r < 0)
            break;
        if (r == 1) {
            c->running = 1;
            bas_status st = bas_continue(c->cfg.vm);
            c->running = 0;
            run_ended(c, st);
            after(c, st);
        }
    }
    bas_set_suspend(c->cfg.vm, NULL, NULL);
    for (int i = 0; i < c->nhist; i++)
        free(c->hist[i]);
    free(c->prog);
    con_fm_free(c);
    con_term_restore(c);
    return code;
}
