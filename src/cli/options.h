/* options.h - the raymite command line, parsed from one table of options so
 * that new ones (--frames, --keys, --screenshot, ...) are one entry each. */
#ifndef RAYMITE_CLI_OPTIONS_H
#define RAYMITE_CLI_OPTIONS_H

#include <stddef.h>
#include <stdint.h>

typedef struct cli_opts {
    const char *prog;     /* the .bas file, NULL if none given */
    int nargs;            /* program arguments after PROG.bas */
    char **args;
    int headless;         /* --headless: no window, the virtual clock */
    int window;           /* --window: the window or fail (no fallback) */
    int scale;            /* --scale N: window pixel size (default 3);
                             headless: GIF and PNG pixel size (default 1) */
    long frames;          /* --frames N: end after N presented frames */
    const char *keys;     /* --keys SCRIPT: headless key presses (all the
                             --keys options joined with blanks) */
    char *keys_buf;       /* owns keys; cli_free releases it */
    const char *screenshot; /* --screenshot FILE.png: the last frame */
    const char *record;   /* --record FILE.gif: every presented frame */
    const char *record_audio; /* --record-audio FILE.wav: every audio frame */
    double timeout_s;     /* --timeout S: wall-clock limit, 0 = none */
    double seconds;       /* --seconds S: virtual-clock limit, 0 = none */
    int have_seed;        /* --seed N: deterministic RND */
    uint64_t seed;
    int report;           /* --report: one line on stderr at the end (frames
                             presented, statements run, clock, how it ended) */
    int continuation;     /* --continuation: OPTION CONTINUATION LINES ON */
    int strict;           /* --strict: reject raymite language extensions */
    int edition;          /* --edition: 0 vga (default), 1 hdmi, 2 lcd
                             (gfx_edition); picocalc = lcd 320x320 */
    int res_w, res_h;     /* --resolution WxH (0 x 0: the edition's default) */
    int prompt;           /* --prompt (or no PROG given): the console */
    int has_display;      /* --has-display: exit 0 when a window can open */
    const char *drive[2]; /* --drive A=DIR / B=DIR: the folders of A: and B:
                             (NULL: the defaults, docs/drives.md) */
    int version;          /* --version */
    int list_names;       /* --list-names */
    int help;             /* --help */
} cli_opts;

/* Parse argv into *o (zeroed first). Accepts "raymite run [options] PROG
 * [args]" and "raymite [options] PROG [args]". Returns 0, or -1 with a
 * one-line message in err. */
int cli_parse(int argc, char **argv, cli_opts *o, char *err, size_t errlen);

/* Frees what cli_parse allocated (also after it failed). */
void cli_free(cli_opts *o);

/* The --help text. */
const char *cli_usage(void);

#endif
