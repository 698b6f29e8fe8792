/* vm.c - the bas_vm lifecycle, the statement loop, error raising and
 * trapping, the statement arena and buffered output. The only file that
 * uses setjmp/longjmp; errors never leave bas_run as jumps. */
#include "bas_int.h"
#include "lib.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ARENA_BLOCK 65536


bas_vm *bas_new(const bas_host *host)
{
    bas_vm *vm = calloc(1, sizeof *vm);
    if (!vm)
        return NULL;
    if (host)
        vm->host = *host;
    vm->hash = malloc(1024 * sizeof *vm->hash);
    vm->locals = calloc(MAXLOCALS, sizeof *vm->locals);
    vm->arena = malloc(sizeof(ablock) + ARENA_BLOCK);
    vm->strpool = malloc(4096); /* never NULL: empty literals point into it */
    vm->imm_first = INT32_MAX;
    vm->cont_pc = -1;
    vm->capstrpool = 4096;
    if (!vm->hash || !vm->locals || !vm->arena || !vm->strpool) {
        bas_free(vm);
        return NULL;
    }
    for (int i = 0; i < 1024; i++)
        vm->hash[i] = -1;
    vm->arena->next = NULL;
    vm->arena->size = ARENA_BLOCK;
    vm->arena->used = 0;
    vm->amk.b = vm->arena;
    vm->amk.used = 0;
    vm->in_peek = -1;
    vm->opt_break = 3; /* Ctrl-C from power-up */
    if (bas_intern_words(vm) || bas_input_register(vm) || bas_lib_register(vm) ||
        bas_info_register(vm)) {
        bas_free(vm);
        return NULL;
    }
    vm->timer_base = vm->host.now_ms ? vm->host.now_ms(vm->host.ctx)
                                     : bas_default_now_ms();
    return vm;
}

void bas_free(bas_vm *vm)
{
    if (!vm)
        return;
    free(vm->end_cmd);
    vm->font_hook = NULL;
    bas_fonts_clear(vm);
    bas_pop_locals(vm, 0);
    bas_free_globals(vm);
    for (int i = 0; i < vm->nsubs; i++)
        free(vm->subs[i].params);
    free(vm->subs);
    bas_types_free(vm);
    free(vm->toks);
    free(vm->lines);
    free(vm->text);
    free(vm->strpool);
    free(vm->datas);
    free(vm->lib);
    free(vm->syms);
    free(vm->repl);
    free(vm->hash);
    free(vm->exts);
    bas_info_free(vm);
    bas_mem_free(vm);
    free(vm->locals);
    for (ablock *b = vm->arena, *n; b; b = n) {
        n = b->next;
        free(b);
    }
    free(vm);
}

void bas_set_budget(bas_vm *vm, uint64_t max_statements)
{
    vm->budget = max_statements;
}

int bas_break_key(const bas_vm *vm)
{
    return vm->opt_break;
}

uint64_t bas_statements(const bas_vm *vm)
{
    return vm->nstmt;
}

void bas_break(bas_vm *vm)
{
    vm->brk = 1;
}

void bas_set_option(bas_vm *vm, bas_option opt, int on)
{
    if (opt == BAS_OPT_CONTINUATION)
        vm->opt_continuation = on != 0;
    else if (opt == BAS_OPT_STRICT)
        vm->opt_strict = on != 0;
}

const char *bas_error_message(const bas_vm *vm)
{
    return vm->lasterr;
}

int bas_error_line(const bas_vm *vm)
{
    return vm->lasterr_line;
}

void bas_set_userdata(bas_vm *vm, void *user)
{
    vm->user = user;
}

void *bas_userdata(const bas_vm *vm)
{
    return vm->user;
}

/* ---- memory -------------------------------------------------------------- */

uint8_t *bas_alloc(bas_vm *vm, size_t n)
{
    n = (n + 7) & ~(size_t)7;
    ablock *b = vm->amk.b;
    if (vm->amk.used + n > b->size) {
        if (!b->next || b->next->size < n) {
            size_t sz = n > ARENA_BLOCK ? n : ARENA_BLOCK;
            ablock *nb = malloc(sizeof(ablock) + sz);
            if (!nb)
                bas_raise(vm, "Not enough memory");
            nb->size = sz;
            nb->next = b->next;
            b->next = nb;
        }
        b = b->next;
        vm->amk.b = b;
        vm->amk.used = 0;
    }
    uint8_t *p = b->mem + vm->amk.used;
    vm->amk.used += n;
    return p;
}

void *bas_xmalloc(bas_vm *vm, size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p)
        bas_raise(vm, "Not enough memory");
    return p;
}

void *bas_xcalloc(bas_vm *vm, size_t n)
{
    void *p = calloc(1, n ? n : 1);
    if (!p)
        bas_raise(vm, "Not enough memory");
    return p;
}

/* ---- output -------------------------------------------------------------- */

void bas_flush(bas_vm *vm)
{
    int n = vm->nobuf;
    vm->nobuf = 0;
    if (!n)
        return;
    if (vm->out_ch)
        bas_chan_out(vm, vm->out_ch, vm->obuf, (size_t)n);
    else if (vm->host.out)
        vm->host.out(vm->host.ctx, vm->obuf, (size_t)n);
}

/* An error or a jump out of PRINT #n: its unwritten bytes are dropped, so
 * that they can never reach the console. */
static void drop_channel_output(bas_vm *vm)
{
    if (vm->out_ch) {
        vm->out_ch = 0;
        vm->nobuf = 0;
        vm->col = vm->out_col_save;
    }
}

void bas_output(bas_vm *vm, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        char c = s[i];
        if (vm->nobuf == (int)sizeof vm->obuf)
            bas_flush(vm);
        vm->obuf[vm->nobuf++] = c;
        /* a TAB counts to the next 14-column zone, as the firmware's
         * PRINT tracker does (POS and TAB() see that column; a terminal
         * shows the TAB at its own stops, on the device too) */
        if (c == '\n' || c == '\r')
            vm->col = 0;
        else if (c == '\t')
            vm->col = (vm->col / 14 + 1) * 14;
        else
            vm->col++;
    }
}

/* ---- random numbers: xoshiro256** seeded through splitmix64 -------------- */

void bas_srand(bas_vm *vm, uint64_t seed)
{
    for (int i = 0; i < 4; i++) {
        uint64_t z = (seed += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        vm->rng[i] = z ^ (z >> 31);
    }
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

double bas_rnd(bas_vm *vm)
{
    uint64_t *s = vm->rng;
    uint64_t r = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return (double)(r >> 11) * (1.0 / 9007199254740992.0);
}

double bas_now_ms(bas_vm *vm)
{
    return vm->host.now_ms ? vm->host.now_ms(vm->host.ctx) : bas_default_now_ms();
}

/* ---- errors ------------------------------------------------------------- */

_Noreturn void bas_throw(bas_vm *vm, int code)
{
    drop_channel_output(vm);
    if (!vm->top_catch)
        abort(); /* a handler API was used outside bas_run */
    if (bas_can_suspend(vm, code)) {
        vm->susp_code = code;
        longjmp(vm->blk_catch->jb, THROW_SUSPEND);
    }
    longjmp(vm->top_catch->jb, code);
}

_Noreturn void bas_raise(bas_vm *vm, const char *msg)
{
    snprintf(vm->lasterr, sizeof vm->lasterr, "%s", msg);
    drop_channel_output(vm);
    if (!vm->top_catch)
        abort();
    if (vm->on_error || vm->skip > 0) {
        vm->errno_ = 16;
        memcpy(vm->errmsg, vm->lasterr, sizeof vm->errmsg);
        longjmp(vm->catch->jb, THROW_TRAP);
    }
    if (bas_can_suspend(vm, THROW_ERROR)) {
        vm->susp_code = THROW_ERROR;
        longjmp(vm->blk_catch->jb, THROW_SUSPEND);
    }
    longjmp(vm->top_catch->jb, THROW_ERROR);
}

_Noreturn void bas_raisef(bas_vm *vm, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    bas_raise(vm, buf);
}

_Noreturn void bas_error(bas_vm *vm, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    bas_raise(vm, buf);
}

_Noreturn void bas_range(bas_vm *vm, int64_t v, int64_t lo, int64_t hi)
{
    bas_raisef(vm, "%lld is invalid (valid is %lld to %lld)", (long long)v,
               (long long)lo, (long long)hi);
}

void bas_report(bas_vm *vm)
{
    bas_flush(vm);
    int pc = vm->err_pc >= 0 ? vm->err_pc : vm->stmt_pc;
    int li = bas_line_of(vm, pc);
    const line *L = li >= 0 ? &vm->lines[li] : NULL;
    vm->lasterr_line = L && L->src_no > 0 ? L->src_no : 0;
    char buf[400];
    int n;
    if (pc >= vm->imm_first) {
        /* a statement typed at the prompt: the firmware has no line to show */
        vm->lasterr_line = 0;
        n = snprintf(buf, sizeof buf, vm->lasterr[0] ? "Error : %s\n" : "Error\n",
                     vm->lasterr);
    } else if (L && L->src_no < 0) /* a library line: the firmware's [LIBRARY] */
        n = snprintf(buf, sizeof buf, vm->lasterr[0] ? "[LIBRARY] %.*s\nError : %s\n"
                                                     : "[LIBRARY] %.*s\nError\n",
                     (int)L->text_len, vm->text + L->text, vm->lasterr);
    else if (vm->lasterr[0])
        n = snprintf(buf, sizeof buf, "[%d] %.*s\nError : %s\n",
                     (int)vm->lasterr_line, L ? (int)L->text_len : 0,
                     L ? vm->text + L->text : "", vm->lasterr);
    else
        n = snprintf(buf, sizeof buf, "[%d] %.*s\nError\n", (int)vm->lasterr_line,
                     L ? (int)L->text_len : 0, L ? vm->text + L->text : "");
    if (n >= (int)sizeof buf)
        n = (int)sizeof buf - 1;
    if (vm->host.err)
        vm->host.err(vm->host.ctx, buf, (size_t)n);
}

/* ---- the statement loop ------------------------------------------------ */

/* pc: the statement about to run, where CONTINUE resumes after a break. */
void bas_attend(bas_vm *vm)
{
    if (vm->check_at > vm->nstmt + 1)
        vm->check_at = vm->nstmt + 1;
}

/* Off the hot path: the periodic poll, and the interrupt check, which
 * runs before every statement only while a timer or interrupt is on (one
 * counter compare a statement instead of a compare per concern). */
static void slow_check(bas_vm *vm, int pc)
{
    if (vm->nstmt >= vm->poll_at) {
        vm->brk_pc = pc;
        if (vm->brk)
            bas_throw(vm, THROW_BREAK);
        if (vm->budget && vm->nstmt > vm->budget)
            bas_throw(vm, THROW_BUDGET);
        if (vm->host.poll) {
            vm->host.poll(vm->host.ctx);
            if (vm->brk)
                bas_throw(vm, THROW_BREAK);
        }
        vm->brk_pc = -1;
        vm->poll_at = vm->nstmt + BAS_POLL_INTERVAL;
        if (vm->budget && vm->budget + 1 < vm->poll_at)
            vm->poll_at = vm->budget + 1;
    }
    vm->check_at = vm->poll_at;
    if (vm->ticks_on && !vm->in_int && !vm->opt_nocheck) {
        vm->stmt_pc = pc;
        /* the firmware checks again after the IRETURN statement, so a
         * second routine that is due runs before the program goes on */
        while (bas_check_ticks(vm))
            ;
        bas_attend(vm);
    }
}

/* Run statements from pc until a RETURN-like statement ends the frame this
 * block belongs to (a handler returns -1). An error trapped by ON ERROR
 * abandons the failing statement and continues with the next one here. */
void bas_exec_block(bas_vm *vm, int pc)
{
    catcher c;
    c.outer = vm->catch;
    const amark m = vm->amk;
    const int nframes = vm->nframes, depth = vm->depth, nmviews = vm->nmviews;
    catcher *const outer_blk = vm->blk_catch;
    volatile int resume = pc;
    vm->catch = vm->blk_catch = &c;
    int code = setjmp(c.jb);
    if (code) {
        vm->catch = vm->blk_catch = &c;
        vm->nmviews = nmviews; /* a failed command's member copies are dropped */
        bas_unwind_frames(vm, nframes);
        vm->amk = m;
        vm->depth = depth;
        vm->err_pc = -1;
        if (code == THROW_SUSPEND) {
            /* a stop inside a routine, kept: the prompt runs here, on top
             * of this routine's frames, until CONTINUE comes back */
            resume = bas_suspend_here(vm);
        } else {
            if (vm->skip)
                vm->skip--;
            resume = bas_next_stmt(vm, vm->stmt_pc);
        }
    }
    pc = resume;
    int else_ok = 0;
    for (;;) {
        const tok *t = &vm->toks[pc];
        if (t->k <= TK_COLON) {
            if (t->k == TK_END)
                bas_throw(vm, THROW_END);
            if (t->flags & TF_LSTART) /* a blank or comment-only line */
                bas_trace_line(vm, pc);
            pc++;
            else_ok = 0;
            continue;
        }
        if (else_ok && t->k == TK_KW && t->x == KW_ELSE) {
            /* end of the THEN branch of IF ... THEN a ELSE b : c */
            pc = bas_skip_stmt(vm, pc + 1);
            else_ok = 0;
            continue;
        }
        if (t->flags & TF_LSTART)
            bas_trace_line(vm, pc);
        if (++vm->nstmt >= vm->check_at)
            slow_check(vm, pc);
        vm->stmt_pc = pc;
        pc = bas_exec_stmt(vm, pc);
        vm->amk = m;
        if (vm->skip)
            vm->skip--;
        if (pc < 0)
            break;
        if (else_ok)
            else_ok--;
        if (vm->then_else) {
            else_ok = 2;
            vm->then_else = 0;
        }
    }
    vm->catch = c.outer;
    vm->blk_catch = outer_blk;
}

/* RUN's fresh state; keep (CHAIN) keeps the global variables, constants
 * and OPTION BASE, as the firmware's SaveContext / RestoreContext do around
 * its ClearRuntime. STATIC variables belong to the old program's routines
 * and go. */
static void reset_state(bas_vm *vm, int keep)
{
    bas_pop_locals(vm, 0);
    if (keep) {
        for (var *v = vm->statics, *n; v; v = n) {
            n = v->gnext;
            bas_free_var(vm, v);
            free(v);
        }
        vm->statics = NULL;
    } else {
        bas_free_globals(vm);
        vm->opt_base = 0;
        vm->array_made = 0;
    }
    vm->level = 0;
    vm->opt_explicit = 0;
    vm->opt_default = T_FLT;
    vm->opt_degrees = 0;
    vm->opt_escape = 0;
    vm->opt_break = 3; /* Ctrl-C at every RUN, as the manual says */
    vm->nfors = vm->ndos = vm->nframes = vm->ncalls = vm->ngosubs = 0;
    vm->for_base = vm->do_base = 0;
    vm->depth = 0;
    vm->stmt_pc = 0;
    vm->err_pc = -1;
    vm->then_else = 0;
    vm->noend = 0;
    vm->nstmt = 0;
    vm->brk = 0;
    vm->check_at = vm->poll_at = 1;
    vm->cont_pc = -1;
    vm->on_error = 0;
    vm->skip = 0;
    vm->errno_ = 0;
    vm->errmsg[0] = 0;
    vm->lasterr[0] = 0;
    vm->lasterr_line = 0;
    vm->data_idx = vm->lib_datas; /* the program's DATA, not the library's */
    vm->data_pc = -1;
    vm->nsave = 0;
    vm->col = 0;
    vm->nobuf = 0;
    vm->out_ch = 0;
    vm->in_peek = -1;
    memset(vm->ticks, 0, sizeof vm->ticks);
    memset(vm->irqs, 0, sizeof vm->irqs);
    vm->nirqs = 0;
    memset(&vm->onkey_any, 0, sizeof vm->onkey_any);
    memset(&vm->onkey_one, 0, sizeof vm->onkey_one);
    vm->key_hit = 0;
    vm->ps2_irq = 0;
    /* PEEK(VARHEADER) entries are numbered afresh each RUN, as the
     * firmware's table fills from the start */
    memset(vm->vh_data, 0, sizeof vm->vh_data);
    vm->vh_next = 0;
    vm->ticks_on = 0;
    vm->in_int = 0;
    if (vm->host.console)
        vm->host.console(vm->host.ctx, 3);
    vm->skip_lf = 0;
    vm->amk.b = vm->arena;
    vm->amk.used = 0;
    bas_lib_pins_reset(vm);
    bas_srand(vm, vm->host.seed ? vm->host.seed(vm->host.ctx) : bas_default_seed());
    vm->lib_mt_seeded = 0; /* MATH(RAND) reseeds from the run's seed too */
    vm->lib_flags = 0;     /* FLAGS: the firmware's ClearRuntime clears them */
    vm->soft_int = -1;     /* INTERRUPT's routine (lib_trace.c) */
    /* [compat] TRACE ON and TRACE LIST's log start afresh at every RUN, so
     * two RUNs of a program print the same; the firmware keeps both until
     * a program is loaded (ClearProgram) */
    vm->trace_on = 0;
    memset(vm->trace_ring, 0, sizeof vm->trace_ring);
    vm->trace_at = 0;
    memset(vm->pid, 0, sizeof vm->pid); /* MATH PID channels (lib_mpid.c) */
    memset(&vm->ahrs, 0, sizeof vm->ahrs); /* MATH SENSORFUSION (lib_mfusion.c) */
    vm->ahrs.q[0] = 1.0;
    free(vm->end_cmd);
    vm->end_cmd = NULL;
}

static void reset_run(bas_vm *vm)
{
    reset_state(vm, 0);
}

_Noreturn void bas_replace_program(bas_vm *vm, const char *src, size_t len, int keep)
{
    if (!vm->top_catch)
        abort(); /* only from a handler during a run */
    char *copy = malloc(len ? len : 1);
    if (!copy)
        bas_raise(vm, "Not enough memory");
    memcpy(copy, src, len);
    free(vm->repl);
    vm->repl = copy;
    vm->repl_len = len;
    vm->repl_keep = keep;
    bas_throw(vm, THROW_REPLACE);
}

bas_status bas_run(bas_vm *vm)
{
    if (!vm->loaded) {
        snprintf(vm->lasterr, sizeof vm->lasterr, "No program loaded");
        return BAS_ERROR;
    }
    reset_run(vm);
    bas_eval_cleanup(vm);
    return bas_run_at(vm, 0);
}

/* Where CONTINUE resumes after the stop just caught (code), or -1: only a
 * stop in the program itself at the main level, whose call frames are
 * still there (a SUB's frames live on the C stack and are gone now). */
static int32_t continue_point(bas_vm *vm, int code)
{
    if (vm->nframes != 0 || code == THROW_ABANDON)
        return -1;
    int pc = vm->stmt_pc;
    if (code == THROW_BREAK && vm->brk_pc >= 0)
        pc = vm->brk_pc;
    else if (code == THROW_BREAK || code == THROW_ERROR ||
             (code == THROW_END && bas_is_kw(&vm->toks[pc], KW_END)))
        pc = bas_next_stmt(vm, pc);
    else
        return -1;
    return vm->toks[pc].k == TK_END ? -1 : pc;
}

bas_status bas_run_at(bas_vm *vm, int pc)
{
    catcher top;
    top.outer = NULL;
    vm->top_catch = vm->catch = &top;
    vm->blk_catch = NULL;
    vm->brk_pc = -1;
    /* a run started at the prompt of a kept stop: a program replaced there
     * (RUN f$, CHAIN) is carried out by the kept run's own bas_run_at */
    const int nested = vm->susp_depth > 0;
    volatile int ran_end = 0;
    volatile int start = pc;
    int code;
again:
    code = setjmp(top.jb);
    if (code == 0) {
        bas_exec_block(vm, start);
        code = THROW_END;
    }
    vm->catch = &top;
    vm->blk_catch = NULL;
    vm->nmviews = 0;
    if (code == THROW_REPLACE && nested) {
        bas_unwind_frames(vm, vm->frame_floor);
        vm->top_catch = vm->catch = NULL;
        return BAS_BREAK; /* vm->repl stays for the kept run */
    }
    if (code == THROW_REPLACE) {
        /* RUN "file" / CHAIN: the old program is gone, the new one starts
         * at its first line; a problem found while loading it ends the run
         * as bas_load reports it */
        bas_unwind_frames(vm, 0);
        char *src = vm->repl;
        size_t len = vm->repl_len;
        int keep = vm->repl_keep;
        vm->repl = NULL;
        uint64_t nstmt = vm->nstmt;
        int brk = vm->brk;
        bas_status ls = bas_load(vm, src, len, NULL);
        free(src);
        if (ls != BAS_OK) {
            vm->top_catch = vm->catch = NULL;
            return ls;
        }
        reset_state(vm, keep);
        vm->nstmt = nstmt; /* the budget and the virtual clock go on */
        vm->brk = brk;
        vm->brk_pc = -1;
        start = 0;
        goto again;
    }
    if (vm->stmt_pc < vm->imm_first && !nested)
        vm->cont_pc = continue_point(vm, code);
    bas_unwind_frames(vm, vm->frame_floor);
    if (code == THROW_END && !vm->noend && !ran_end) {
        /* a SUB named MM.END runs at END (not after an error or break) */
        ran_end = 1;
        code = setjmp(top.jb);
        if (code == 0) {
            if (bas_call_mm_end(vm)) { /* MM.END wins over END cmd$ */
                free(vm->end_cmd);
                vm->end_cmd = NULL;
            }
            code = THROW_END;
        }
        vm->catch = &top;
        vm->blk_catch = NULL;
        bas_unwind_frames(vm, vm->frame_floor);
    }
    bas_status st = BAS_OK;
    if (code == THROW_ERROR) {
        bas_report(vm);
        st = BAS_ERROR;
    } else if (code == THROW_BREAK || code == THROW_ABANDON) {
        st = BAS_BREAK;
    } else if (code == THROW_BUDGET) {
        st = BAS_BUDGET;
    } else if (code == THROW_NOINPUT) {
        st = BAS_NOINPUT;
    }
    bas_flush(vm);
    vm->top_catch = vm->catch = NULL;
    return st;
}

void bas_expect_end(bas_vm *vm, int pc)
{
    if (!bas_stmt_end(&vm->toks[pc]))
        bas_raise(vm, "Expression syntax");
}

int bas_exec_stmt(bas_vm *vm, int pc)
{
    const tok *t = &vm->toks[pc];
    switch (t->k) {
    case TK_NAME:
        return bas_st_name(vm, pc);
    case TK_KW:
        switch (t->x) {
        case KW_PRINT:
        case KW_DATA:
        case KW_READ:
        case KW_RESTORE:
        case KW_PAUSE:
        case KW_RANDOMIZE:
        case KW_ERROR:
        case KW_REM:
            return bas_st_io(vm, t->x, pc);
        case KW_INPUT:
        case KW_LINEINPUT:
            return bas_st_input(vm, t->x, pc);
        case KW_SETTICK:
        case KW_IRETURN:
            return bas_st_event(vm, t->x, pc);
        case KW_LET:
        case KW_DIM:
        case KW_LOCAL:
        case KW_STATIC:
        case KW_CONST:
        case KW_ERASE:
        case KW_OPTION:
        case KW_INC:
        case KW_REDIM:
            return bas_st_decl(vm, t->x, pc);
        case KW_CALL:
            return bas_st_call(vm, pc);
        default:
            return bas_st_flow(vm, t->x, pc);
        }
    case TK_FN:
        return bas_st_io(vm, KW_NONE, pc);
    case TK_BAD:
        bas_raise(vm, bas_badtok_text(t->x));
    case TK_CHAR:
        bas_raisef(vm, "Invalid character: %c", (char)t->x);
    default:
        bas_raise(vm, "Unknown command");
    }
}

char *bas_take_end_command(bas_vm *vm)
{
    char *c = vm->end_cmd;
    vm->end_cmd = NULL;
    return c;
}
