/* main.c (web) - the embedder of the browser build: the same interpreter,
 * bindings, engine and gfx as the raymite executable, wired as
 * src/cli/main.c wires them, with the page as the platform (web.c) and
 * the page's console panel as stdout and stderr. The page calls
 * raymite_web_run(path, frames) (asynchronously: the program's waits
 * suspend it) and reads the returned status. */
#include "bas.h"
#include "bind.h"
#include "bind_files.h"
#include "console_host.h"
#include "plat.h"

#include <emscripten.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Text for the console panel; err marks an error report. */
EM_JS(void, js_console, (const char *text, size_t len, int err), {
    Module.raymite.console(UTF8ToString(text, len), err);
});

static void out(void *ctx, const char *text, size_t len)
{
    console_host *ch = ctx;
    js_console(text, len, 0);
    bind_print(ch->bind, text, len);
}

static void err(void *ctx, const char *text, size_t len)
{
    (void)ctx;
    js_console(text, len, 1);
}

/* Console input (INPUT, LINE INPUT, INPUT$): the keys typed on the page,
 * the same queue as INKEY$; a wait gives the browser its thread (plat_pause)
 * and ends at Stop. There is no stdin in a page. */
static int in(void *ctx, int wait)
{
    console_host *ch = ctx;
    return bind_console_in(ch->bind, wait);
}

static void say(const char *msg)
{
    js_console(msg, strlen(msg), 1);
}

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) != 0) {
        fclose(f);
        return NULL;
    }
    long n = ftell(f);
    rewind(f);
    char *buf = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    *len = (size_t)n;
    return buf;
}

static uint64_t count_statements(void *ctx)
{
    return bas_statements(ctx);
}

/* Runs the program file `path` (in the page's file system) to its end.
 * frames > 0 ends it normally after that many presented frames (the test
 * hook ?frames=N, like --frames). Returns 0 (END, last line, frame limit),
 * 1 (a BASIC error or a file that cannot be read), 130 (Stop, Esc,
 * Ctrl-C). */
int raymite_web_run(const char *path, int frames);
EMSCRIPTEN_KEEPALIVE int raymite_web_run(const char *path, int frames)
{
    char msg[256];
    size_t len = 0;
    errno = 0;
    char *src = read_file(path, &len);
    if (!src) {
        snprintf(msg, sizeof msg, "raymite: cannot read '%s': %s\n", path,
                 strerror(errno ? errno : EIO));
        say(msg);
        return 1;
    }
    bind_ctx b;
    /* B: is the program's folder (the page's /sd, kept in IndexedDB), A:
     * its A folder there: both survive a reload */
    if (bind_init(&b) || bind_set_program_path(&b, path) ||
        bind_files_set_drives(&b, path, "/sd/A", NULL)) {
        free(src);
        bind_free(&b);
        say("raymite: out of memory\n");
        return 1;
    }
    console_host ch = {0};
    bas_host host;
    console_host_init(&ch, &host);
    host.out = out;
    host.err = err;
    host.in = in;
    ch.bind = &b;
    bas_vm *vm = bas_new(&host);
    if (!vm) {
        free(src);
        bind_free(&b);
        say("raymite: out of memory\n");
        return 1;
    }
    ch.vm = vm;
    plat_config cfg = {0};
    cfg.kind = PLAT_WINDOW;
    cfg.max_frames = frames > 0 ? frames : 0;
    cfg.statements = count_statements;
    cfg.statements_ctx = vm;
    plat *p = plat_create(&cfg, &b.gfx, msg, sizeof msg);
    if (!p || bind_register(&b, vm)) {
        say(p ? "raymite: out of memory\n" : msg);
        plat_destroy(p);
        free(src);
        bas_free(vm);
        bind_free(&b);
        return 1;
    }
    ch.plat = p;
    bind_set_platform(&b, p);
    char lerr[128];
    size_t tlen = 0;
    char *text = bind_files_load_text(&b, src, len, &tlen, lerr, sizeof lerr);
    free(src);
    bas_status st = BAS_ERROR;
    if (!text) {
        /* as the firmware's loader reports it: no program line yet */
        snprintf(msg, sizeof msg, "Error : %s\n", lerr);
        say(msg);
    } else {
        st = bas_load(vm, text, tlen, path);
        free(text);
    }
    if (st == BAS_OK) {
        bind_program_start(&b);
        st = bas_run(vm);
        bind_program_end(&b);
    }
    plat_stop stop = plat_stop_reason(p);
    int code = 1;
    if (st == BAS_OK || (st == BAS_BREAK && stop == PLAT_STOP_FRAMES))
        code = 0;
    else if (st == BAS_BREAK)
        code = 130;
    else if (st == BAS_NOMEM)
        say("raymite: out of memory\n");
    plat_finish(p, msg, sizeof msg);
    plat_destroy(p);
    bas_free(vm);
    bind_free(&b);
    return code;
}

int main(void)
{
    return 0; /* the page calls raymite_web_run */
}
