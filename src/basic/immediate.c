/* immediate.c - lines typed at the prompt and CONTINUE: a typed line is
 * tokenised after the program's end marker, run against the state the
 * program left (variables, options, open loops), and cut off again, so the
 * program's tokens and their cached jumps are never touched. */
#include "bas_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Report an error of the prompt itself ("Cannot continue") in the firmware's
 * prompt form. */
static bas_status prompt_error(bas_vm *vm, const char *msg)
{
    snprintf(vm->lasterr, sizeof vm->lasterr, "%s", msg);
    vm->lasterr_line = 0;
    char buf[128];
    int n = snprintf(buf, sizeof buf, "Error : %s\n", msg);
    if (vm->host.err)
        vm->host.err(vm->host.ctx, buf, (size_t)n);
    return BAS_ERROR;
}

/* Loops begun on the typed line point into tokens that are about to be cut
 * off: drop them (the firmware forgets them at the next prompt too). */
static void drop_loops(bas_vm *vm, int first)
{
    while (vm->nfors > 0 && vm->fors[vm->nfors - 1].for_pc >= first)
        vm->nfors--;
    while (vm->ndos > 0 && vm->dos[vm->ndos - 1].do_pc >= first)
        vm->ndos--;
    if (vm->for_base > vm->nfors)
        vm->for_base = vm->nfors;
    if (vm->do_base > vm->ndos)
        vm->do_base = vm->ndos;
}

static int grow_toks(bas_vm *vm)
{
    int32_t cap = vm->captoks ? vm->captoks * 2 : 4096;
    tok *t = realloc(vm->toks, (size_t)cap * sizeof *t);
    if (!t)
        return -1;
    vm->toks = t;
    vm->captoks = cap;
    return 0;
}

bas_status bas_exec_line(bas_vm *vm, const char *text, size_t len)
{
    vm->trace_prompt = 1; /* TRACE LIST may be typed after a RUN from here */
    if (!vm->loaded) {
        bas_status st = bas_load(vm, "", 0, NULL);
        if (st != BAS_OK)
            return st;
    }
    /* at a kept stop (susp.c) the stopped run's C frames point into the
     * buffers and may be inside an EVAL line: the typed line goes after
     * them into the room kept free, nothing moves */
    const int kept = vm->susp_depth > 0;
    if (!kept)
        bas_eval_cleanup(vm);
    char buf[MAXLINE + 2];
    int n = bas_clean_line(text, len, buf, MAXLINE + 1);
    if (n > MAXLINE)
        return prompt_error(vm, "Line is too long");
    const int32_t ntoks = vm->ntoks, nlines = vm->nlines;
    const size_t ntext = vm->ntext, nstrpool = vm->nstrpool;
    const uint32_t gen = vm->load_gen;
    const int first = vm->ntoks;
    bas_status st = BAS_NOMEM;
    vm->frozen = kept;
    int lexed = bas_add_line(vm, 0, buf, n) == 0 && bas_lex_line(vm, buf, n, 1) == 0;
    vm->frozen = 0;
    if (lexed) {
        /* the typed line ends like a program: in a TK_END of its own */
        if (vm->ntoks < vm->captoks || (!kept && grow_toks(vm) == 0)) {
            memset(&vm->toks[vm->ntoks], 0, sizeof(tok));
            vm->toks[vm->ntoks++].k = TK_END;
            if (!kept && bas_eval_reserve(vm))
                goto out;
            vm->imm_first = first;
            vm->stmt_pc = first;
            vm->brk = 0;
            vm->then_else = 0;
            vm->err_pc = -1;
            vm->noend = 1; /* END typed at the prompt does not run MM.END */
            vm->poll_at = vm->nstmt + 1;
            bas_attend(vm);
            st = bas_run_at(vm, first);
            vm->noend = 0;
            drop_loops(vm, first);
            vm->imm_first = INT32_MAX;
        }
    }
out:
    if (vm->load_gen == gen) { /* else the line loaded a program (CHAIN) */
        vm->ntoks = ntoks;
        vm->nlines = nlines;
        vm->ntext = ntext;
        vm->nstrpool = nstrpool;
    }
    return st;
}

bas_status bas_continue(bas_vm *vm)
{
    if (vm->susp_depth) /* the embedder resumes a kept stop itself */
        return prompt_error(vm, "Cannot continue");
    bas_eval_cleanup(vm);
    if (!vm->loaded || vm->cont_pc < 0 || vm->cont_pc >= vm->ntoks)
        return prompt_error(vm, "Cannot continue");
    vm->stmt_pc = vm->cont_pc;
    vm->brk = 0;
    vm->then_else = 0;
    vm->err_pc = -1;
    vm->poll_at = vm->nstmt + 1;
    bas_attend(vm);
    return bas_run_at(vm, vm->cont_pc);
}
