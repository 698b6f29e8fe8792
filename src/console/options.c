/* options.c - the OPTIONs the firmware keeps in flash and the prompt
 * uses: CASE (LIST's keyword case), TAB (the editor's tab stops),
 * COLOURCODE, AUTORUN (ON, a flash slot, NORESET), DEFAULT MODE (the
 * screen mode at the start), F1 and F5-F9 (the function keys' text);
 * OPTION LIST prints the non-default ones as the firmware does, OPTION
 * RESET restores the defaults. Kept across restarts
 * in $XDG_CONFIG_HOME/raymite/options (default ~/.config/raymite), one
 * "NAME VALUE" line each. Options that select the device's hardware raise
 * "OPTION X needs PicoMite hardware". */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"

#include "bind_files.h"
#include "bind_flash.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *const case_names[] = {"TITLE", "LOWER", "UPPER"};

static void defaults(con_options *o)
{
    o->listcase = 0;
    o->tab = 2;
    o->colourcode = 0;
    o->autorun = 0;
    o->noreset = 0;
    o->defmode = 1;
    memset(o->fkey, 0, sizeof o->fkey);
}

/* The function keys OPTION Fn programs. */
static int fkey_no(const char *name)
{
    if ((name[0] == 'F' || name[0] == 'f') && name[2] == 0 &&
        (name[1] == '1' || (name[1] >= '5' && name[1] <= '9')))
        return name[1] - '0';
    return 0;
}

static int options_path(char *path, size_t cap, int make)
{
    const char *x = getenv("XDG_CONFIG_HOME"), *h = getenv("HOME");
    char dir[4096];
    if (x && x[0] == '/')
        snprintf(dir, sizeof dir, "%s/raymite", x);
    else if (h && h[0] == '/')
        snprintf(dir, sizeof dir, "%s/.config/raymite", h);
    else
        return -1;
    if (make) {
        for (char *p = dir + 1; *p; p++)
            if (*p == '/') {
                *p = 0;
                mkdir(dir, 0700);
                *p = '/';
            }
        if (mkdir(dir, 0700) != 0 && errno != EEXIST)
            return -1;
    }
    int n = snprintf(path, cap, "%s/options", dir);
    return n > 0 && (size_t)n < cap ? 0 : -1;
}

/* The saved lines: what OPTION LIST shows, without "OPTION ". */
static size_t option_lines(const con_options *o, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = 0;
    if (o->autorun) { /* the slot, or ON for the program in memory */
        if (o->autorun >= 1 && o->autorun <= BIND_FLASH_SLOTS)
            n += (size_t)snprintf(buf + n, cap - n, "AUTORUN %d", o->autorun);
        else
            n += (size_t)snprintf(buf + n, cap - n, "AUTORUN ON");
        n += (size_t)snprintf(buf + n, cap - n, "%s\n", o->noreset ? ",NORESET" : "");
    }
    if (o->colourcode)
        n += (size_t)snprintf(buf + n, cap - n, "COLOURCODE ON\n");
    if (o->listcase)
        n += (size_t)snprintf(buf + n, cap - n, "CASE %s\n", case_names[o->listcase]);
    if (o->tab != 2)
        n += (size_t)snprintf(buf + n, cap - n, "TAB %d\n", o->tab);
    if (o->defmode != 1)
        n += (size_t)snprintf(buf + n, cap - n, "DEFAULT MODE %d\n", o->defmode);
    for (int k = 1; k <= 9; k++)
        if (o->fkey[k][0])
            n += (size_t)snprintf(buf + n, cap - n, "F%d %s\n", k, o->fkey[k]);
    return n;
}

/* The settings file: one "NAME VALUE" line for each option that differs
 * from the defaults (AUTORUN 0..4 as the firmware numbers it, NORESET ON,
 * DEFAULTMODE n, COLOURCODE ON, CASE, TAB), then each key's text in hex
 * ("F8 HEX 52554E0D"), which keeps any byte. */
static size_t file_lines(const con_options *o, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = 0;
    if (o->autorun)
        n += (size_t)snprintf(buf + n, cap - n, "AUTORUN %d\n", o->autorun);
    if (o->noreset)
        n += (size_t)snprintf(buf + n, cap - n, "NORESET ON\n");
    if (o->defmode != 1)
        n += (size_t)snprintf(buf + n, cap - n, "DEFAULTMODE %d\n", o->defmode);
    if (o->colourcode)
        n += (size_t)snprintf(buf + n, cap - n, "COLOURCODE ON\n");
    if (o->listcase)
        n += (size_t)snprintf(buf + n, cap - n, "CASE %s\n", case_names[o->listcase]);
    if (o->tab != 2)
        n += (size_t)snprintf(buf + n, cap - n, "TAB %d\n", o->tab);
    for (int k = 1; k <= 9; k++) {
        if (!o->fkey[k][0])
            continue;
        n += (size_t)snprintf(buf + n, cap - n, "F%d HEX ", k);
        for (const char *p = o->fkey[k]; *p; p++)
            n += (size_t)snprintf(buf + n, cap - n, "%02X", (unsigned char)*p);
        n += (size_t)snprintf(buf + n, cap - n, "\n");
    }
    return n;
}

static void save(console *c)
{
    char path[4200], tmp[4300], buf[1024];
    if (options_path(path, sizeof path, 1))
        return;
    snprintf(tmp, sizeof tmp, "%s.%ld.tmp", path, (long)getpid());
    size_t n = file_lines(&c->opt, buf, sizeof buf);
    if (con_write_file(tmp, buf, n) || rename(tmp, path) != 0)
        unlink(tmp);
}

/* One "NAME VALUE" setting; 0, or -1 when it is not one of these. */
static int apply(con_options *o, const char *name, const char *value)
{
    if (strcasecmp(name, "CASE") == 0) {
        for (int i = 0; i < 3; i++)
            if (strcasecmp(value, case_names[i]) == 0) {
                o->listcase = i;
                return 0;
            }
    } else if (strcasecmp(name, "TAB") == 0) {
        int t = atoi(value);
        if ((t == 2 || t == 3 || t == 4 || t == 8) && value[1] == 0) {
            o->tab = t;
            return 0;
        }
    } else if (strcasecmp(name, "COLOURCODE") == 0 || strcasecmp(name, "COLORCODE") == 0) {
        if (strcasecmp(value, "ON") == 0 || strcasecmp(value, "OFF") == 0) {
            o->colourcode = strcasecmp(value, "ON") == 0;
            return 0;
        }
    } else if (fkey_no(name)) { /* the file's "F8 HEX 52554E0D" */
        char *d = o->fkey[fkey_no(name)];
        size_t n = strlen(value);
        if (n % 2 || n / 2 >= sizeof o->fkey[0])
            return -1;
        for (size_t i = 0; i < n; i += 2) {
            unsigned v;
            if (!isxdigit((unsigned char)value[i]) || !isxdigit((unsigned char)value[i + 1]) ||
                sscanf(value + i, "%2x", &v) != 1 || v == 0)
                return -1;
            d[i / 2] = (char)v;
        }
        d[n / 2] = 0;
        return 0;
    } else if (strcasecmp(name, "AUTORUN") == 0) { /* "ON" / "OFF": older files */
        if (strcasecmp(value, "ON") == 0 || strcasecmp(value, "OFF") == 0) {
            o->autorun = strcasecmp(value, "ON") == 0 ? BIND_FLASH_SLOTS + 1 : 0;
            return 0;
        }
        if (value[0] >= '0' && value[0] <= '0' + BIND_FLASH_SLOTS + 1 && value[1] == 0) {
            o->autorun = value[0] - '0';
            return 0;
        }
    } else if (strcasecmp(name, "NORESET") == 0) {
        o->noreset = strcasecmp(value, "ON") == 0;
        return 0;
    } else if (strcasecmp(name, "DEFAULTMODE") == 0) {
        if (value[0] >= '1' && value[0] <= '5' && value[1] == 0) {
            o->defmode = value[0] - '0';
            return 0;
        }
    }
    return -1;
}

void con_options_load(console *c)
{
    defaults(&c->opt);
    char path[4200], line[256];
    if (options_path(path, sizeof path, 0))
        return;
    FILE *f = fopen(path, "r");
    if (!f)
        return;
    while (fgets(line, sizeof line, f)) {
        char name[32], value[160];
        if (sscanf(line, "%31s HEX %159s", name, value) == 2 && fkey_no(name))
            apply(&c->opt, name, value);
        else if (sscanf(line, "%31s %31s", name, value) == 2 && !fkey_no(name))
            apply(&c->opt, name, value); /* a line it does not know is skipped */
    }
    fclose(f);
}

/* The option words that select the device's hardware (manual, "Options"). */
static const char *const hardware[] = {
    "AUDIO", "BAUDRATE", "COUNT", "CPUSPEED", "DISPLAY", "FLASH", "GPS", "HDMI",
    "KEYBOARD", "LCDPANEL", "LIBRARY_FLASH_SIZE", "MOUSE", "PICO", "PIN", "PLATFORM",
    "POWER", "PSRAM", "RESOLUTION", "RTC", "SDCARD", "SERIAL", "SYSTEM", "TOUCH",
    "VGA", "WIFI", "WEB", "HEARTBEAT", "GUI", "LCD320", "MODBUFF", "SPLASH"};

static void word_arg(bas_vm *vm, bas_args *a, int i, char *out, size_t cap)
{
    size_t l;
    const char *t = bas_arg_text(a, i, &l);
    if (!t || l == 0 || l >= cap)
        bas_error(vm, "Invalid Option");
    memcpy(out, t, l);
    out[l] = 0;
}

/* ---- OPTION DISK SAVE / LOAD f$ ------------------------------------------
 * The firmware's portable option file (".opt" added when the name has no
 * extension): two "#" comment lines, then NAME=VALUE for each option that
 * differs from the defaults, by the firmware's option names and values
 * (Autorun 4 = ON, Listcase 0 Title / 1 lower / 2 UPPER, a string quoted
 * with \" \\ \r \n \t \xHH escapes), lines ending CR LF. LOAD starts from
 * the defaults and applies the names it knows; others are reported. */

static void escape(char *d, const char *s)
{
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        const char *e = ch == '"' ? "\\\"" : ch == '\\' ? "\\\\" : ch == '\r' ? "\\r"
                        : ch == '\n' ? "\\n" : ch == '\t' ? "\\t" : NULL;
        if (e)
            d += sprintf(d, "%s", e);
        else if (ch < 0x20 || ch >= 0x7f)
            d += sprintf(d, "\\x%02X", ch);
        else
            *d++ = (char)ch;
    }
    *d = 0;
}

/* The firmware's Option.DefaultFont for a default mode: font 7 scale 1,
 * (6 << 4) | 1, in the half-size modes 2, 4 and 5, else font 1. */
static int default_font(int mode)
{
    return mode == 2 || mode == 4 || mode == 5 ? (6 << 4) | 1 : 1;
}

static void disk_save(console *c, const char *name, size_t nlen)
{
    const con_options *o = &c->opt;
    char buf[2048], esc[4 * 64 + 1];
    size_t n = 0;
    n += (size_t)snprintf(buf + n, sizeof buf - n,
                          "# PicoMite option configuration\r\n"
                          "# Restored by name onto factory defaults; safe across firmware "
                          "versions.\r\n");
    /* in the order of the firmware's option table */
    if (o->autorun)
        n += (size_t)snprintf(buf + n, sizeof buf - n, "Autorun=%d\r\n", o->autorun);
    if (o->tab != 2)
        n += (size_t)snprintf(buf + n, sizeof buf - n, "Tab=%d\r\n", o->tab);
    if (o->listcase)
        n += (size_t)snprintf(buf + n, sizeof buf - n, "Listcase=%d\r\n", o->listcase);
    if (o->defmode != 1) /* SCREENMODE1 is 30 */
        n += (size_t)snprintf(buf + n, sizeof buf - n, "DISPLAY_TYPE=%d\r\n", 29 + o->defmode);
    if (o->colourcode)
        n += (size_t)snprintf(buf + n, sizeof buf - n, "ColourCode=1\r\n");
    if (default_font(o->defmode) != 1)
        n += (size_t)snprintf(buf + n, sizeof buf - n, "DefaultFont=%d\r\n",
                              default_font(o->defmode));
    if (o->noreset)
        n += (size_t)snprintf(buf + n, sizeof buf - n, "NoReset=1\r\n");
    for (int k = 1; k <= 9; k++)
        if (o->fkey[k][0]) {
            escape(esc, o->fkey[k]);
            n += (size_t)snprintf(buf + n, sizeof buf - n, "F%dkey=\"%s\"\r\n", k, esc);
        }
    int drive;
    FILE *f = bind_file_create(c->cfg.bind, name, nlen, ".opt", (int64_t)n, &drive);
    size_t w = fwrite(buf, 1, n, f);
    if (fclose(f) != 0 || w != n)
        bind_fs_fail(c->cfg.bind, FS_ERR_IO, drive);
}

static int hexval(int ch)
{
    return isdigit(ch) ? ch - '0' : isxdigit(ch) ? toupper(ch) - 'A' + 10 : -1;
}

/* One NAME=VALUE line onto *o: 0 applied (or a comment), 1 a name this
 * build does not keep. */
static int disk_line(con_options *o, char *line)
{
    while (*line == ' ' || *line == '\t')
        line++;
    char *eq = strchr(line, '=');
    if (*line == '#' || !eq)
        return 0;
    char *e = eq;
    while (e > line && (e[-1] == ' ' || e[-1] == '\t'))
        e--;
    *e = 0;
    char *v = eq + 1;
    while (*v == ' ' || *v == '\t')
        v++;
    long iv = strtol(v, NULL, 0);
    if (strcmp(line, "Autorun") == 0)
        o->autorun = iv >= 0 && iv <= BIND_FLASH_SLOTS + 1 ? (int)iv : 0;
    else if (strcmp(line, "NoReset") == 0)
        o->noreset = iv != 0;
    else if (strcmp(line, "DISPLAY_TYPE") == 0 && iv >= 30 && iv <= 34)
        o->defmode = (int)iv - 29; /* SCREENMODE1..5; other values are LCD panels */
    else if (strcmp(line, "DefaultFont") == 0)
        ; /* follows from DISPLAY_TYPE here */
    else if (strcmp(line, "Tab") == 0)
        o->tab = iv == 3 || iv == 4 || iv == 8 ? (int)iv : 2;
    else if (strcmp(line, "Listcase") == 0)
        o->listcase = iv >= 0 && iv <= 2 ? (int)iv : 0;
    else if (strcmp(line, "ColourCode") == 0)
        o->colourcode = iv != 0;
    else if (line[0] == 'F' && fkey_no((char[]){'F', line[1], 0}) && strcmp(line + 2, "key") == 0) {
        char *d = o->fkey[line[1] - '0'];
        size_t n = 0;
        if (*v == '"')
            v++;
        char *q = strrchr(v, '"');
        if (q)
            *q = 0;
        for (char *p = v; *p && n + 1 < sizeof o->fkey[0]; p++) {
            int ch = (unsigned char)*p;
            if (ch == '\\' && p[1]) {
                p++;
                ch = *p == 'r' ? '\r' : *p == 'n' ? '\n' : *p == 't' ? '\t' : (unsigned char)*p;
                if (*p == 'x' && hexval((unsigned char)p[1]) >= 0 && hexval((unsigned char)p[2]) >= 0) {
                    ch = hexval((unsigned char)p[1]) * 16 + hexval((unsigned char)p[2]);
                    p += 2;
                }
            }
            if (ch)
                d[n++] = (char)ch;
        }
        d[n] = 0;
    } else
        return 1;
    return 0;
}

static void disk_load(console *c, const char *name, size_t nlen)
{
    size_t len;
    char *text = bind_file_read_all(c->cfg.bind, name, nlen, ".opt", &len);
    con_options o;
    defaults(&o);
    int unknown = 0;
    for (size_t i = 0; i < len;) {
        size_t j = i;
        while (j < len && text[j] != '\n')
            j++;
        char line[512];
        size_t n = j - i < sizeof line - 1 ? j - i : sizeof line - 1;
        memcpy(line, text + i, n);
        while (n && (line[n - 1] == '\r'))
            n--;
        line[n] = 0;
        unknown += disk_line(&o, line);
        i = j + 1;
    }
    free(text);
    c->opt = o;
    save(c);
    if (unknown)
        con_print(c, "Warning: some saved options are not used by this firmware and were "
                     "ignored\n");
}

/* OPTION LIST and LIST OPTIONS: the banner line, then the options that
 * differ from the defaults. */
void con_option_list(console *c)
{
    char buf[1024];
    con_print(c, con_banner_line(c));
    option_lines(&c->opt, buf, sizeof buf);
    for (char *p = buf; *p;) {
        char *e = strchr(p, '\n');
        con_print(c, "OPTION ");
        con_write(c, p, (size_t)(e - p) + 1);
        p = e + 1;
    }
}

static int is_text(bas_args *a, int i, const char *w)
{
    size_t l;
    const char *t = bas_arg_text(a, i, &l);
    return t && l == strlen(w) && strncasecmp(t, w, l) == 0;
}

/* OPTION AUTORUN ON | OFF | n [, NORESET]: n 0 (off) to 3, a flash slot;
 * NORESET is cleared unless given again, as the firmware does. */
static void autorun_cmd(console *c, bas_vm *vm, bas_args *a)
{
    int n = bas_arg_check(a, 1, 2);
    int noreset = 0;
    if (n == 2) {
        if (!is_text(a, 1, "NORESET"))
            bas_error(vm, "Invalid syntax");
        noreset = 1;
    }
    int v;
    if (is_text(a, 0, "OFF"))
        v = 0;
    else if (is_text(a, 0, "ON"))
        v = BIND_FLASH_SLOTS + 1;
    else
        v = (int)bas_arg_int(a, 0, 0, BIND_FLASH_SLOTS);
    c->opt.autorun = v;
    c->opt.noreset = noreset;
    save(c);
}

int con_apply_default_mode(console *c)
{
    gfx_state *gs = &c->cfg.bind->gfx;
    if (gs->edition == GFX_ED_LCD || c->opt.defmode < 1 || gfx_mode(gs, c->opt.defmode) != GFX_OK)
        return -1;
    c->cfg.host->col = 0;
    return 0;
}

/* OPTION DEFAULT MODE n (VGA 1-3, HDMI 1-5 as MODE allows them at the
 * resolution): saved, and the screen changes to it at once (cleared, the
 * cursor at the top, the mode's font), as the firmware does. The manual
 * says it must be run at the prompt. An LCD edition has no modes: its
 * firmware reads OPTION DEFAULT as the type option. */
static void default_mode_cmd(console *c, bas_vm *vm, bas_args *a)
{
    gfx_state *gs = &c->cfg.bind->gfx;
    if (gs->edition == GFX_ED_LCD)
        bas_error(vm, "Invalid syntax");
    bas_arg_check(a, 1, 1);
    if (c->running)
        bas_error(vm, "Invalid in a program");
    int n = (int)bas_arg_int(a, 0, 1, gfx_mode_max(gs->edition));
    int w, h;
    gfx_fmt fmt;
    if (gfx_mode_geometry(gs->edition, gs->res_w, gs->res_h, n, &w, &h, &fmt) != GFX_OK)
        bas_error(vm, "Mode not available in this resolution");
    c->opt.defmode = n;
    save(c);
    if (con_apply_default_mode(c))
        bas_error(vm, "Not enough memory");
}

void con_autorun_off(console *c)
{
    c->opt.autorun = 0;
    save(c);
}

/* MM.INFO(OPTION AUTORUN): Off, On or the slot; MM.INFO$(AUTORUN): Off or
 * On (the firmware's two answers). */
static bas_value info_option_autorun(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    (void)a;
    const console *c = ud;
    static const char *const v[] = {"Off", "1", "2", "3", "On"};
    int k = c->opt.autorun >= 0 && c->opt.autorun <= BIND_FLASH_SLOTS + 1 ? c->opt.autorun : 0;
    return bas_string(v[k], strlen(v[k]));
}

static bas_value info_autorun(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    (void)a;
    const console *c = ud;
    return c->opt.autorun ? bas_string("On", 2) : bas_string("Off", 3);
}

static void cmd_option(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    if (bas_arg_word(a, "DISK")) {
        int sv = bas_arg_word(a, "SAVE"), ld = !sv && bas_arg_word(a, "LOAD");
        if (!sv && !ld)
            bas_error(vm, "Syntax");
        if (bas_arg_count(a) != 1)
            bas_error(vm, "Syntax");
        if (c->running)
            bas_error(vm, "Invalid in a program");
        size_t nlen;
        const char *name = bas_arg_str(a, 0, &nlen);
        if (sv)
            disk_save(c, name, nlen);
        else
            disk_load(c, name, nlen);
        return;
    }
    if (bas_arg_word(a, "LIST")) {
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid Option");
        con_option_list(c);
        return;
    }
    if (bas_arg_word(a, "RESET")) {
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid Option");
        defaults(&c->opt);
        save(c);
        return;
    }
    static const char *const keys[] = {"F1", "F5", "F6", "F7", "F8", "F9"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        if (!bas_arg_word(a, keys[i]))
            continue;
        bas_arg_check(a, 1, 1);
        size_t l;
        const char *t = bas_arg_str(a, 0, &l);
        if (l >= sizeof c->opt.fkey[0])
            bas_error(vm, "Maximum %d characters", (int)sizeof c->opt.fkey[0] - 1);
        if (memchr(t, 0, l))
            bas_error(vm, "Invalid Option"); /* kept as a C string, as the firmware keeps it */
        char *d = c->opt.fkey[fkey_no(keys[i])];
        memcpy(d, t, l);
        d[l] = 0;
        save(c);
        return;
    }
    if (bas_arg_word(a, "AUTORUN")) {
        autorun_cmd(c, vm, a);
        return;
    }
    if (bas_arg_words(a, "DEFAULT MODE")) {
        default_mode_cmd(c, vm, a);
        return;
    }
    static const char *const mine[] = {"CASE", "TAB", "COLOURCODE", "COLORCODE"};
    for (size_t i = 0; i < sizeof mine / sizeof mine[0]; i++) {
        if (!bas_arg_word(a, mine[i]))
            continue;
        char value[32];
        bas_arg_check(a, 1, 1);
        word_arg(vm, a, 0, value, sizeof value);
        con_options o = c->opt;
        if (apply(&o, mine[i], value))
            bas_error(vm, "Invalid Option");
        c->opt = o;
        save(c);
        return;
    }
    for (size_t i = 0; i < sizeof hardware / sizeof hardware[0]; i++)
        if (bas_arg_word(a, hardware[i]))
            bas_error(vm, "OPTION %s needs PicoMite hardware", hardware[i]);
    bas_error(vm, "Invalid Option");
}

int con_options_register(console *c)
{
    return bas_add_command(c->cfg.vm, "OPTION", cmd_option, c) ||
           bas_add_info(c->cfg.vm, "OPTION AUTORUN", info_option_autorun, c) ||
           bas_add_info(c->cfg.vm, "AUTORUN", info_autorun, c);
}
