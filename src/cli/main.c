/* main.c - the raymite executable: parse the command line, load the
 * program, run it on the console host, map the end status to an exit code
 * (0 end, 1 BASIC error, 124 timeout, 130 Ctrl-C). */
#define _POSIX_C_SOURCE 200809L
#include "bas.h"
#include "console_host.h"
#include "options.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef RAYMITE_VERSION
#define RAYMITE_VERSION "0.0.0"
#endif

/* The VM a SIGINT should stop; bas_break only stores a flag. */
static bas_vm *volatile running_vm;

static void on_sigint(int sig)
{
    (void)sig;
    if (running_vm)
        bas_break(running_vm);
}

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t r = fread(buf + n, 1, cap - n, f);
        n += r;
        if (n < cap) {
            if (ferror(f)) {
                free(buf);
                buf = NULL;
            }
            break;
        }
        char *nb = realloc(buf, cap * 2);
        if (!nb) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = nb;
        cap *= 2;
    }
    int e = errno;
    fclose(f);
    errno = e;
    *len = n;
    return buf;
}

int main(int argc, char **argv)
{
    cli_opts o;
    char msg[256];
    if (cli_parse(argc, argv, &o, msg, sizeof msg)) {
        fprintf(stderr, "raymite: %s\n", msg);
        return 2;
    }
    if (o.help) {
        fputs(cli_usage(), stdout);
        return 0;
    }
    if (o.version) {
        printf("raymite %s\n", RAYMITE_VERSION);
        return 0;
    }
    if (!o.prog) {
        fputs(cli_usage(), stderr);
        return 2;
    }
    size_t len;
    errno = 0;
    char *src = read_file(o.prog, &len);
    if (!src) {
        fprintf(stderr, "raymite: cannot read '%s': %s\n", o.prog,
                strerror(errno ? errno : EIO));
        return 1;
    }
    console_host ch = {0};
    bas_host host;
    console_host_init(&ch, &host);
    ch.timeout_s = o.timeout_s;
    ch.have_seed = o.have_seed;
    ch.seed = o.seed;
    bas_vm *vm = bas_new(&host);
    if (!vm) {
        free(src);
        fprintf(stderr, "raymite: out of memory\n");
        return 1;
    }
    ch.vm = vm;
    bas_set_option(vm, BAS_OPT_CONTINUATION, o.continuation);
    bas_set_option(vm, BAS_OPT_STRICT, o.strict);
    bas_status st = bas_load(vm, src, len, o.prog);
    free(src);
    if (st == BAS_OK) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_sigint;
        sigemptyset(&sa.sa_mask);
        running_vm = vm;
        sigaction(SIGINT, &sa, NULL);
        st = bas_run(vm);
        running_vm = NULL;
    }
    fflush(stdout);
    int code = 0;
    switch (st) {
    case BAS_OK:
        code = 0;
        break;
    case BAS_BREAK:
        if (ch.timed_out) {
            fprintf(stderr, "raymite: stopped after the %g s timeout\n", o.timeout_s);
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
    bas_free(vm);
    return code;
}
