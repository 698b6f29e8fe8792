/* main.c - the raymite executable: parse the command line, set up the
 * display, engine and platform (bind), load the program, run it, finish
 * the captures, map the end status to an exit code (0 end, --frames or
 * --seconds reached or console input used up, 1 BASIC error, 124 timeout, 130 Ctrl-C or window closed). */
#define _POSIX_C_SOURCE 200809L
#include "bas.h"
#include "bind.h"
#include "bind_files.h"
#include "console.h"
#include "console_host.h"
#include "options.h"
#include "plat.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef RAYMITE_VERSION
#define RAYMITE_VERSION "0.0.0"
#endif

static uint64_t count_statements(void *ctx)
{
    return bas_statements(ctx);
}

/* --report: one line on stderr saying how much ran and why it ended, so a
 * test can tell a run that reached --frames from a program that ended by
 * itself (both exit 0). */
static void report(plat *p, bas_vm *vm, bas_status st, plat_stop stop)
{
    const char *why = st == BAS_OK        ? "the program ended"
                      : st == BAS_NOINPUT ? "console input used up"
                      : st != BAS_BREAK   ? "an error"
                      : stop == PLAT_STOP_FRAMES ? "--frames reached"
                      : stop == PLAT_STOP_TIME   ? "--seconds reached"
                                                 : "a break";
    fprintf(stderr, "raymite: report: %ld frames, %llu statements, %.3f s clock, %s\n",
            plat_frames(p), (unsigned long long)bas_statements(vm),
            plat_now_ms(p) / 1000.0, why);
}

/* The window when asked for, headless when asked for or when a headless
 * option was given, otherwise whichever the machine allows. */
static plat_kind kind_of(const cli_opts *o)
{
    if (o->headless || o->frames || o->keys || o->screenshot || o->record ||
        o->record_audio || o->seconds > 0)
        return PLAT_HEADLESS;
    return o->window ? PLAT_WINDOW : PLAT_AUTO;
}

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = fs_read_stream(f, len);
    int e = errno;
    fclose(f);
    errno = e;
    return buf;
}

static void print_name(void *ctx, const char *name, char kind)
{
    (void)ctx;
    printf("%c %s\n", kind, name);
}

static int run_cli(int argc, char **argv, cli_opts *o)
{
    char msg[256];
    if (cli_parse(argc, argv, o, msg, sizeof msg)) {
        fprintf(stderr, "raymite: %s\n", msg);
        return 2;
    }
    if (o->help) {
        fputs(cli_usage(), stdout);
        return 0;
    }
    if (o->has_display)
        return plat_display_available() ? 0 : 1;
    if (o->version) {
        printf("raymite %s\n", RAYMITE_VERSION);
        return 0;
    }
    int prompt = o->prompt || !o->prog;
    size_t len = 0;
    errno = 0;
    char *src = prompt ? NULL : read_file(o->prog, &len);
    if (!src && !prompt) {
        fprintf(stderr, "raymite: cannot read '%s': %s\n", o->prog,
                strerror(errno ? errno : EIO));
        return 1;
    }
    bind_ctx b;
    if (bind_init(&b) || bind_set_program_path(&b, o->prog ? o->prog : "./prompt") ||
        bind_files_set_drives(&b, o->prog, o->drive[0], o->drive[1])) {
        free(src);
        bind_free(&b);
        fprintf(stderr, "raymite: out of memory\n");
        return 1;
    }
    if (!o->prog)
        b.prog_dir[0] = 0; /* the prompt: MM.INFO$(PATH) is NONE until a LOAD */
    if (bind_configure_display(&b, (gfx_edition)o->edition, o->res_w, o->res_h)) {
        free(src);
        bind_free(&b);
        fprintf(stderr, "raymite: --resolution %dx%d is not a resolution of the %s edition\n",
                o->res_w, o->res_h, o->edition == 1 ? "hdmi" : o->edition == 2 ? "lcd" : "vga");
        return 2;
    }
    console_host ch = {0};
    bas_host host;
    console_host_init(&ch, &host);
    ch.timeout_s = o->timeout_s;
    ch.have_seed = o->have_seed;
    ch.seed = o->seed;
    ch.bind = &b;
    b.serial = console_host_serial;
    b.serial_ctx = &ch;
    if (!o->prog)
        b.fs.cur = 0; /* the prompt starts on A:, as the device does */
    bas_vm *vm = bas_new(&host);
    if (!vm) {
        free(src);
        bind_free(&b);
        fprintf(stderr, "raymite: out of memory\n");
        return 1;
    }
    ch.vm = vm;
    plat_config cfg = {0};
    cfg.kind = kind_of(o);
    cfg.scale = o->scale;
    cfg.screenshot_scale = o->scale;
    cfg.keys = o->keys;
    cfg.max_frames = o->frames;
    cfg.max_seconds = o->seconds;
    cfg.screenshot = o->screenshot;
    cfg.record = o->record;
    cfg.record_audio = o->record_audio;
    cfg.statements = count_statements;
    cfg.statements_ctx = vm;
    plat *p = plat_create(&cfg, &b.gfx, msg, sizeof msg);
    if (!p || bind_register(&b, vm)) {
        fprintf(stderr, "raymite: %s\n", p ? "out of memory" : msg);
        plat_destroy(p);
        free(src);
        bas_free(vm);
        bind_free(&b);
        return p ? 1 : 2;
    }
    ch.plat = p;
    bind_set_platform(&b, p);
    if (o->list_names) {
        /* the names a program can use (the prompt's own commands, which
         * src/console adds at the prompt only, are not among them) */
        bas_list_names(vm, print_name, NULL);
        plat_destroy(p);
        free(src);
        bas_free(vm);
        bind_free(&b);
        return 0;
    }
    bas_set_option(vm, BAS_OPT_CONTINUATION, o->continuation);
    bas_set_option(vm, BAS_OPT_STRICT, o->strict);
    if (prompt) {
        console_cfg cc = {vm, &b, p, &ch, o->prog, o->nargs, o->args};
        int pc = console_run(&cc);
        fflush(stdout);
        if (plat_finish(p, msg, sizeof msg) != 0) {
            fprintf(stderr, "raymite: %s\n", msg);
            pc = pc ? pc : 1;
        }
        plat_destroy(p);
        bas_free(vm);
        bind_free(&b);
        return pc;
    }
    char lerr[128];
    size_t tlen = 0;
    char *text = bind_files_load_text(&b, src, len, &tlen, lerr, sizeof lerr);
    free(src);
    bas_status st = BAS_ERROR;
    if (!text) {
        /* as the firmware's loader reports it: no program line yet */
        fflush(stdout);
        fprintf(stderr, "Error : %s\n", lerr);
    } else {
        char args[256] = "";
        size_t ao = 0;
        for (int i = 0; i < o->nargs && ao + 1 < sizeof args; i++)
            ao += (size_t)snprintf(args + ao, sizeof args - ao, "%s%s", i ? " " : "",
                                   o->args[i]);
        st = bas_load(vm, text, tlen, o->prog);
        if (st == BAS_OK && bind_set_program_text(&b, text, tlen, args))
            st = BAS_NOMEM;
        free(text);
    }
    if (st == BAS_OK) {
        bind_program_start(&b);
        st = bas_run(vm);
        char *end_cmd = st == BAS_OK ? bas_take_end_command(vm) : NULL;
        if (end_cmd) /* END cmd$: as though typed at the prompt */
            st = bas_exec_line(vm, end_cmd, strlen(end_cmd));
        free(end_cmd);
        bind_program_end(&b);
    }
    plat_stop stop = plat_stop_reason(p);
    fflush(stdout);
    int code = 0;
    switch (st) {
    case BAS_OK:
        code = 0;
        break;
    case BAS_NOINPUT:
        fflush(stdout);
        fprintf(stderr, "raymite: no more console input\n");
        code = 0;
        break;
    case BAS_BREAK:
        if (stop == PLAT_STOP_FRAMES || stop == PLAT_STOP_TIME) {
            code = 0;
        } else if (ch.timed_out) {
            fprintf(stderr, "raymite: stopped after the %g s timeout\n", o->timeout_s);
            code = 124;
        } else {
            code = 130;
        }
        break;
    case BAS_NOMEM:
        fprintf(stderr, "raymite: out of memory\n");
        code = 1;
        break;
    default:
        code = 1;
        break;
    }
    if (o->report)
        report(p, vm, st, stop);
    if (plat_finish(p, msg, sizeof msg) != 0) {
        fprintf(stderr, "raymite: %s\n", msg);
        if (code == 0)
            code = 1;
    }
    plat_destroy(p);
    bas_free(vm);
    bind_free(&b);
    return code;
}

int main(int argc, char **argv)
{
    /* a file past `ulimit -f` is a BASIC error (EFBIG), not a killed run */
    signal(SIGXFSZ, SIG_IGN);
    cli_opts o;
    int code = run_cli(argc, argv, &o);
    cli_free(&o);
    return code;
}
