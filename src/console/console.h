/* console.h - the PicoMite prompt on the desktop: the banner and "> ",
 * lines typed (or piped) at it run at once (immediate mode) against the
 * program in memory and its stopped state, and the commands that work on
 * that program (RUN, NEW, LIST, CONTINUE, LOAD, SAVE, AUTOSAVE). Talks
 * VT100 on stdin/stdout when they are a terminal; reads plain lines when
 * stdin is not one. */
#ifndef RAYMITE_CONSOLE_H
#define RAYMITE_CONSOLE_H

#include "bas.h"
#include "bind.h"
#include "console_host.h"
#include "plat.h"

typedef struct console_cfg {
    bas_vm *vm;             /* registered with bind (bind_register) */
    bind_ctx *bind;
    plat *plat;
    console_host *host;     /* the VM's host context */
    const char *prog_path;  /* --prompt PROG.bas: loaded and run first, or NULL */
    int nargs;              /* its arguments (MM.CMDLINE$) */
    char **args;
} console_cfg;

/* Runs the prompt until the end of input (Ctrl-D on an empty line in a
 * terminal). Registers the program commands into cfg->vm. Returns the exit
 * status: 0 at the end of input, 1 when out of memory. */
int console_run(const console_cfg *cfg);

#endif
