/* susp.c - CONTINUE after a stop inside a SUB, FUNCTION or GOSUB.
 *
 * The routines' frames are C frames (a FUNCTION runs inside the expression
 * that calls it), so they cannot outlive a jump back to the prompt. Instead
 * the stop is kept where it happened: a break, an untrapped error or END
 * inside a routine jumps only to the innermost statement block
 * (THROW_SUSPEND), which abandons the stopped statement as ON ERROR SKIP
 * would and calls the embedder's suspend hook there, on top of the intact
 * routine. The hook is the prompt: it runs typed lines (bas_exec_line) in
 * the stopped state and returns 1 for CONTINUE, and the block goes on at
 * the continue point as though the stop had not happened; 0 gives the stop
 * up, and the run ends at its own bas_run_at as a break. While a stop is
 * kept, nothing may move the buffers the kept C frames point into: typed
 * lines use the room bas_eval_reserve keeps (as EVAL does), and a program
 * loaded at that prompt ends the kept run. */
#include "bas_int.h"

#include <stdlib.h>
#include <string.h>

#define MAX_SUSPEND 8 /* kept stops inside one another (prompt lines calling
                         routines that stop again) */

void bas_set_suspend(bas_vm *vm, int (*fn)(void *ctx, bas_status why), void *ctx)
{
    vm->suspend = fn;
    vm->suspend_ctx = ctx;
}

int bas_suspended(const bas_vm *vm)
{
    return vm->susp_depth;
}

int bas_suspend_alive(const bas_vm *vm, uint32_t gen)
{
    return vm->load_gen == gen && !vm->repl;
}

uint32_t bas_load_generation(const bas_vm *vm)
{
    return vm->load_gen;
}

int bas_can_suspend(bas_vm *vm, int code)
{
    return vm->suspend && vm->blk_catch && vm->nframes > vm->frame_floor &&
           vm->susp_depth < MAX_SUSPEND &&
           (code == THROW_BREAK || code == THROW_ERROR || code == THROW_END);
}

/* Where the run resumes after the kept stop (as continue_point in vm.c):
 * the statement a break stopped before, else the one after the stopping
 * statement. */
static int resume_point(bas_vm *vm, int code)
{
    if (code == THROW_BREAK && vm->brk_pc >= 0)
        return vm->brk_pc;
    return bas_next_stmt(vm, vm->stmt_pc);
}

int bas_suspend_here(bas_vm *vm)
{
    const int code = vm->susp_code;
    const int resume = resume_point(vm, code);
    bas_status why = code == THROW_ERROR ? BAS_ERROR : code == THROW_BREAK ? BAS_BREAK : BAS_OK;
    if (code == THROW_ERROR)
        bas_report(vm);
    if (code == THROW_END && !vm->noend && bas_call_mm_end(vm)) {
        /* END: a SUB MM.END runs, as at the end of a run, and wins over
         * END cmd$; a stop inside it is kept (or ends the run) the same way */
        free(vm->end_cmd);
        vm->end_cmd = NULL;
    }
    bas_flush(vm);
    /* the run's context, which the prompt's own runs overwrite */
    catcher *const top = vm->top_catch, *const blk = vm->blk_catch;
    const int32_t imm_first = vm->imm_first, cont_pc = vm->cont_pc;
    const int stmt_pc = vm->stmt_pc, floor = vm->frame_floor, noend = vm->noend;
    const int nmviews = vm->nmviews;
    const amark m = vm->amk;
    const uint32_t gen = vm->load_gen;
    vm->brk_pc = -1;
    vm->susp_depth++;
    vm->frame_floor = vm->nframes;
    int r = vm->suspend(vm->suspend_ctx, why);
    vm->susp_depth--;
    vm->frame_floor = floor;
    vm->top_catch = top;
    vm->catch = vm->blk_catch = blk;
    vm->imm_first = imm_first;
    vm->cont_pc = cont_pc;
    vm->stmt_pc = stmt_pc;
    vm->noend = noend;
    vm->nmviews = nmviews;
    vm->amk = m;
    vm->brk = 0;
    vm->brk_pc = -1;
    vm->then_else = 0;
    vm->err_pc = -1;
    if (vm->repl)
        longjmp(top->jb, THROW_REPLACE); /* RUN f$ / CHAIN typed there */
    if (!r || vm->load_gen != gen)
        longjmp(top->jb, THROW_ABANDON);
    vm->poll_at = vm->nstmt + 1;
    bas_attend(vm);
    return resume;
}
