/* options.c - command-line parsing for raymite: a table of options, each
 * with its own small setter. Knows nothing of the interpreter. */
#include "options.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef int (*opt_set)(cli_opts *o, const char *arg, char *err, size_t errlen);

typedef struct opt_def {
    const char *name;
    const char *arg_name; /* NULL: the option takes no value */
    opt_set set;
    const char *help;
} opt_def;

static int set_headless(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->headless = 1;
    return 0;
}

static int set_window(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->window = 1;
    return 0;
}

/* A decimal integer lo..hi for option `name`. */
static int whole(const char *name, const char *arg, long lo, long hi, long *out,
                 char *err, size_t errlen)
{
    char *end;
    errno = 0;
    long v = strtol(arg, &end, 10);
    if (errno || end == arg || *end || v < lo || v > hi) {
        snprintf(err, errlen, "%s needs a whole number from %ld to %ld, not '%s'", name,
                 lo, hi, arg);
        return -1;
    }
    *out = v;
    return 0;
}

static int set_scale(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    long v;
    if (whole("--scale", arg, 1, 16, &v, err, errlen))
        return -1;
    o->scale = (int)v;
    return 0;
}

/* --edition vga | hdmi | picocalc | lcd */
static int set_edition(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    static const char *const names[] = {"vga", "hdmi", "lcd", "picocalc"};
    for (int i = 0; i < 4; i++)
        if (strcmp(arg, names[i]) == 0) {
            o->edition = i == 3 ? 2 : i;
            if (i == 3 && !o->res_w) {
                o->res_w = 320;
                o->res_h = 320;
            }
            return 0;
        }
    snprintf(err, errlen, "--edition needs vga, hdmi, picocalc or lcd, not '%s'", arg);
    return -1;
}

/* --resolution WxH (checked against the edition once all options are read) */
static int set_resolution(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    int w = 0, h = 0, n = 0;
    if (sscanf(arg, "%5dx%5d%n", &w, &h, &n) != 2 || arg[n] || w < 1 || h < 1) {
        snprintf(err, errlen, "--resolution needs WIDTHxHEIGHT such as 800x600, not '%s'", arg);
        return -1;
    }
    o->res_w = w;
    o->res_h = h;
    return 0;
}

static int set_frames(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    return whole("--frames", arg, 1, 1000000000L, &o->frames, err, errlen);
}

/* --keys may be given more than once; the scripts are joined, so a test
 * runner that splits its options at blanks can still pass several keys. */
static int set_keys(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    size_t had = o->keys ? strlen(o->keys) : 0;
    char *k = realloc(o->keys_buf, had + strlen(arg) + 2);
    if (!k) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (!o->keys_buf)
        k[0] = 0;
    if (had)
        strcat(k, " ");
    strcat(k, arg);
    o->keys_buf = k;
    o->keys = k;
    return 0;
}

static int set_screenshot(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)err, (void)errlen;
    o->screenshot = arg;
    return 0;
}

static int set_record(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)err, (void)errlen;
    o->record = arg;
    return 0;
}

static int set_record_audio(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)err, (void)errlen;
    o->record_audio = arg;
    return 0;
}

static int set_timeout(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    char *end;
    errno = 0;
    double s = strtod(arg, &end);
    if (errno || end == arg || *end || !(s > 0)) {
        snprintf(err, errlen, "--timeout needs a positive number of seconds, not '%s'", arg);
        return -1;
    }
    o->timeout_s = s;
    return 0;
}

static int set_seconds(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    char *end;
    errno = 0;
    double s = strtod(arg, &end);
    if (errno || end == arg || *end || !(s > 0) || s > 1e9) {
        snprintf(err, errlen, "--seconds needs a positive number of seconds, not '%s'", arg);
        return -1;
    }
    o->seconds = s;
    return 0;
}

static int set_seed(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(arg, &end, 10);
    if (errno || end == arg || *end || arg[0] == '-') {
        snprintf(err, errlen, "--seed needs a non-negative integer, not '%s'", arg);
        return -1;
    }
    o->have_seed = 1;
    o->seed = v;
    return 0;
}

static int set_report(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->report = 1;
    return 0;
}

static int set_continuation(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->continuation = 1;
    return 0;
}

static int set_strict(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->strict = 1;
    return 0;
}

static int set_prompt(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->prompt = 1;
    return 0;
}

static int set_has_display(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->has_display = 1;
    return 0;
}

/* --drive A=DIR or B=DIR (the letter in either case) */
static int set_drive(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    int d = (arg[0] == 'A' || arg[0] == 'a') ? 0 : (arg[0] == 'B' || arg[0] == 'b') ? 1 : -1;
    if (d < 0 || arg[1] != '=' || !arg[2]) {
        snprintf(err, errlen, "--drive needs A=DIR or B=DIR, not '%s'", arg);
        return -1;
    }
    o->drive[d] = arg + 2;
    return 0;
}

static int set_version(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->version = 1;
    return 0;
}

static int set_list_names(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->list_names = 1;
    return 0;
}

static int set_help(cli_opts *o, const char *arg, char *err, size_t errlen)
{
    (void)arg, (void)err, (void)errlen;
    o->help = 1;
    return 0;
}

static const opt_def options[] = {
    {"--headless", NULL, set_headless, "no window: virtual clock, scripted keys, captures"},
    {"--window", NULL, set_window, "open the window, fail without a display"},
    {"--scale", "N", set_scale, "window pixel size (default 3); headless PNG/GIF size (1)"},
    {"--edition", "E", set_edition, "the device: vga (default), hdmi, picocalc (320x320 LCD), lcd"},
    {"--resolution", "WxH", set_resolution, "OPTION RESOLUTION (vga/hdmi) or the LCD panel's size"},
    {"--frames", "N", set_frames, "headless: end after N presented frames (exit 0)"},
    {"--keys", "SCRIPT", set_keys, "headless keys and text \"T:KEY[*N] T:\\\"text\\n\\\" ...\", T in 1/60 s"},
    {"--seconds", "S", set_seconds, "headless: end when the virtual clock reaches S s (exit 0)"},
    {"--screenshot", "FILE", set_screenshot, "headless: write the last frame as a PNG"},
    {"--record", "FILE", set_record, "headless: write the presented frames as a GIF"},
    {"--record-audio", "FILE", set_record_audio, "headless: write the sound output as a 44.1 kHz WAV"},
    {"--timeout", "S", set_timeout, "stop after S seconds of wall time (exit 124)"},
    {"--seed", "N", set_seed, "seed RND with N for a repeatable run"},
    {"--report", NULL, set_report, "at the end: frames, statements, clock, why it ended (stderr)"},
    {"--continuation", NULL, set_continuation, "join lines ending in \" _\" (OPTION CONTINUATION LINES)"},
    {"--strict", NULL, set_strict, "reject raymite extensions to the firmware's language"},
    {"--drive", "A=DIR", set_drive, "the folder of drive A: or B: (repeatable; docs/drives.md)"},
    {"--prompt", NULL, set_prompt, "the PicoMite prompt (also with no PROG); PROG runs first"},
    {"--has-display", NULL, set_has_display, "exit 0 if a window can open here, else 1"},
    {"--version", NULL, set_version, "print the version and exit"},
    {"--list-names", NULL, set_list_names, "print every command and function name a program can use, and exit"},
    {"--help", NULL, set_help, "print this help and exit"},
};

const char *cli_usage(void)
{
    static char text[4096];
    if (text[0])
        return text;
    size_t n = (size_t)snprintf(text, sizeof text,
        "usage: raymite run [options] PROG.bas [args]\n"
        "       raymite [options] PROG.bas [args]\n"
        "       raymite [--prompt] [options] [PROG.bas [args]]   (the prompt)\n"
        "       raymite --version | --help\n\noptions:\n");
    for (size_t i = 0; i < sizeof options / sizeof options[0] && n < sizeof text; i++) {
        char head[40];
        snprintf(head, sizeof head, "%s%s%s", options[i].name,
                 options[i].arg_name ? " " : "",
                 options[i].arg_name ? options[i].arg_name : "");
        n += (size_t)snprintf(text + n, sizeof text - n, "  %-20s %s\n", head,
                              options[i].help);
    }
    return text;
}

void cli_free(cli_opts *o)
{
    free(o->keys_buf);
    o->keys_buf = NULL;
    o->keys = NULL;
}

int cli_parse(int argc, char **argv, cli_opts *o, char *err, size_t errlen)
{
    memset(o, 0, sizeof *o);
    int i = 1;
    if (i < argc && strcmp(argv[i], "run") == 0)
        i++;
    for (; i < argc; i++) {
        const char *a = argv[i];
        if (a[0] != '-' || a[1] == 0) {
            o->prog = a;
            o->nargs = argc - i - 1;
            o->args = argv + i + 1;
            return 0;
        }
        if (strcmp(a, "--") == 0) {
            if (i + 1 < argc) {
                o->prog = argv[i + 1];
                o->nargs = argc - i - 2;
                o->args = argv + i + 2;
            }
            return 0;
        }
        const char *eq = strchr(a, '=');
        size_t nl = eq ? (size_t)(eq - a) : strlen(a);
        const opt_def *d = NULL;
        for (size_t k = 0; k < sizeof options / sizeof options[0]; k++)
            if (strlen(options[k].name) == nl && strncmp(options[k].name, a, nl) == 0)
                d = &options[k];
        if (!d) {
            snprintf(err, errlen, "unknown option '%s' (see raymite --help)", a);
            return -1;
        }
        const char *arg = NULL;
        if (d->arg_name) {
            if (eq)
                arg = eq + 1;
            else if (i + 1 < argc)
                arg = argv[++i];
            else {
                snprintf(err, errlen, "%s needs a value", d->name);
                return -1;
            }
        } else if (eq) {
            snprintf(err, errlen, "%s takes no value", d->name);
            return -1;
        }
        if (d->set(o, arg, err, errlen))
            return -1;
    }
    return 0;
}
