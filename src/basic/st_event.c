/* st_event.c - SETTICK timers and IRETURN: interrupt routines run between
 * statements (and during PAUSE), one at a time, never nested, with the
 * program's ON ERROR state kept aside while they run, as the firmware's
 * CheckInterrupts does. */
#include "bas_int.h"

#include <string.h>

#define NTICKS 4

#define NIRQS ((int)(sizeof vm->irqs / sizeof vm->irqs[0]))

static void count_on(bas_vm *vm)
{
    int n = 0;
    for (int i = 0; i < NTICKS; i++)
        n += vm->ticks[i].on && !vm->ticks[i].paused;
    for (int i = 0; i < vm->nirqs; i++)
        n += vm->irqs[i].posted;
    n += vm->onkey_any.on + vm->onkey_one.on;
    vm->ticks_on = n;
    if (n)
        bas_attend(vm);
}

void bas_key_count(bas_vm *vm)
{
    count_on(vm);
}

/* The target of an interrupt, tokens [start, end): a SUB without
 * parameters (*sub its index), else a label or line number (*pc). */
static void parse_target(bas_vm *vm, int start, int end, int32_t *subp, int32_t *pcp)
{
    const tok *t = &vm->toks[start];
    *subp = -1;
    *pcp = -1;
    /* `name()` names the SUB as `name` does: the firmware looks the name
     * up and ignores what follows it (splib writes ON KEY 3, cb$ + "()") */
    int empty_call = end == start + 3 && vm->toks[start + 1].k == TK_LP &&
                      vm->toks[start + 2].k == TK_RP;
    if (t->k == TK_NAME && (end == start + 1 || empty_call) && vm->syms[t->x].sub >= 0 &&
        !vm->subs[vm->syms[t->x].sub].is_fn)
        *subp = vm->syms[t->x].sub;
    else
        *pcp = bas_line_target(vm, start);
}

int bas_irq_register(bas_vm *vm, int start, int end)
{
    int32_t si, pc;
    parse_target(vm, start, end, &si, &pc);
    for (int i = 0; i < vm->nirqs; i++)
        if (vm->irqs[i].sub == si && vm->irqs[i].target_pc == pc)
            return i;
    /* one slot a distinct target: a program names few */
    if (vm->nirqs >= NIRQS)
        bas_raise(vm, "Too many interrupts");
    struct irq *q = &vm->irqs[vm->nirqs];
    memset(q, 0, sizeof *q);
    q->sub = si;
    q->target_pc = pc;
    return vm->nirqs++;
}

void bas_post_interrupt_every(bas_vm *vm, int handle, double due_ms, double every_ms)
{
    if (handle < 0 || handle >= vm->nirqs)
        return;
    vm->irqs[handle].posted = 1;
    vm->irqs[handle].due_ms = due_ms;
    vm->irqs[handle].every_ms = every_ms;
    count_on(vm);
}

void bas_post_interrupt(bas_vm *vm, int handle, double due_ms)
{
    bas_post_interrupt_every(vm, handle, due_ms, 0);
}

double bas_clock_ms(bas_vm *vm)
{
    return bas_now_ms(vm);
}

void bas_cancel_interrupt(bas_vm *vm, int handle)
{
    if (handle < 0 || handle >= vm->nirqs)
        return;
    vm->irqs[handle].posted = 0;
    vm->irqs[handle].every_ms = 0;
    count_on(vm);
}

/* SETTICK period, target [, nbr]   SETTICK PAUSE | RESUME, target [, nbr]
 * period in ms (0 turns the timer off); target a SUB without parameters
 * to call, or a label / line number that ends in IRETURN. */
static int st_settick(bas_vm *vm, int pc)
{
    int p = pc + 1;
    int ends[3], starts[3], n = 0, depth = 0;
    starts[0] = p;
    for (int q = p;; q++) {
        const tok *t = &vm->toks[q];
        if (bas_stmt_end(t) || (depth == 0 && t->k == TK_COMMA)) {
            ends[n++] = q;
            if (bas_stmt_end(t))
                break;
            if (n >= 3) /* a fourth argument follows */
                bas_raise(vm, "Argument count");
            starts[n] = q + 1;
            continue;
        }
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
    if (n != 2 && n != 3)
        bas_raise(vm, "Argument count");
    int irq = 0;
    if (n == 3) {
        int q = starts[2];
        int64_t k = bas_eval_int(vm, &q);
        if (q != ends[2])
            bas_raise(vm, "Expression syntax");
        if (k < 1 || k > NTICKS)
            bas_range(vm, k, 1, NTICKS);
        irq = (int)k - 1;
    }
    struct tick *tk = &vm->ticks[irq];
    const tok *a0 = &vm->toks[starts[0]];
    if (ends[0] == starts[0] + 1 && a0->k == TK_NAME && a0->sub == 0 &&
        (!strcmp(vm->syms[a0->x].name, "PAUSE") || !strcmp(vm->syms[a0->x].name, "RESUME"))) {
        tk->paused = vm->syms[a0->x].name[0] == 'P';
        count_on(vm);
        return ends[n - 1];
    }
    if (a0->k == TK_KW && a0->x == KW_PAUSE && ends[0] == starts[0] + 1) {
        tk->paused = 1;
        count_on(vm);
        return ends[n - 1];
    }
    int q = starts[0];
    int64_t period = bas_eval_int(vm, &q);
    if (q != ends[0])
        bas_raise(vm, "Expression syntax");
    if (period < -1 || period > 2147483647)
        bas_range(vm, period, -1, 2147483647);
    if (period <= 0) {
        memset(tk, 0, sizeof *tk);
        count_on(vm);
        return ends[n - 1];
    }
    int32_t subi, target;
    parse_target(vm, starts[1], ends[1], &subi, &target);
    tk->period_ms = (double)period;
    tk->next_ms = bas_now_ms(vm) + (double)period;
    tk->sub = subi;
    tk->target_pc = target;
    tk->on = 1;
    tk->paused = 0;
    count_on(vm);
    return ends[n - 1];
}

double bas_next_tick_ms(const bas_vm *vm)
{
    double due = -1;
    for (int i = 0; i < NTICKS; i++) {
        const struct tick *tk = &vm->ticks[i];
        if (tk->on && !tk->paused && (due < 0 || tk->next_ms < due))
            due = tk->next_ms;
    }
    for (int i = 0; i < vm->nirqs; i++)
        if (vm->irqs[i].posted && (due < 0 || vm->irqs[i].due_ms < due))
            due = vm->irqs[i].due_ms;
    return due;
}

/* Runs one interrupt routine: the routine's errors are its own, so the
 * program's ON ERROR state is set aside while it runs. */
static void run_routine(bas_vm *vm, int32_t si, int32_t target_pc)
{
    int on_error = vm->on_error;
    int64_t skip = vm->skip, err = vm->errno_;
    char msg[MAXERRMSG + 1];
    memcpy(msg, vm->errmsg, sizeof msg);
    vm->in_int = 1;
    int at = vm->stmt_pc;
    if (si >= 0)
        bas_call_sub(vm, si, at, at);
    else
        bas_gosub(vm, target_pc);
    vm->stmt_pc = at;
    vm->in_int = 0;
    bas_attend(vm); /* another may be due already */
    vm->on_error = on_error;
    vm->skip = skip;
    vm->errno_ = err;
    memcpy(vm->errmsg, msg, sizeof msg);
}

/* Runs the first routine that is due and returns 1, or returns 0: the
 * embedder's posted interrupts first, then the timers, in the order the
 * firmware's CheckInterrupts tests them (its PLAY interrupt comes before
 * SETTICK). */
int bas_check_ticks(bas_vm *vm)
{
    /* the firmware's CheckInterrupts tests the keys first: ON KEY ascii,
     * then ON KEY (a key waiting; the routine should read it, or it runs
     * again straight after) */
    if (vm->onkey_one.on && (vm->key_hit || (bas_con_pending(vm), vm->key_hit))) {
        vm->key_hit = 0;
        run_routine(vm, vm->onkey_one.sub, vm->onkey_one.target_pc);
        return 1;
    }
    if (vm->onkey_any.on && bas_con_pending(vm)) {
        run_routine(vm, vm->onkey_any.sub, vm->onkey_any.target_pc);
        return 1;
    }
    double now = bas_now_ms(vm);
    for (int i = 0; i < vm->nirqs; i++) {
        struct irq *q = &vm->irqs[i];
        if (!q->posted || now < q->due_ms)
            continue;
        q->posted = q->every_ms > 0;
        q->due_ms = now + q->every_ms;
        count_on(vm);
        run_routine(vm, q->sub, q->target_pc);
        return 1;
    }
    for (int i = 0; i < NTICKS; i++) {
        struct tick *tk = &vm->ticks[i];
        if (!tk->on || tk->paused || now < tk->next_ms)
            continue;
        tk->next_ms = now + tk->period_ms;
        run_routine(vm, tk->sub, tk->target_pc);
        return 1;
    }
    return 0;
}

/* 1 if tokens [s, e) are the number 0 (which turns the interrupt off) */
static int is_zero(const bas_vm *vm, int s, int e)
{
    return e == s + 1 && vm->toks[s].k == TK_INT && vm->toks[s].v.i == 0;
}

/* ON KEY target | ON KEY 0 | ON KEY ascii, target | ON KEY ascii, 0;
 * pc is at KEY. A target is a SUB without parameters or a label / line
 * number whose routine ends in IRETURN, as SETTICK's. */
int bas_st_onkey(bas_vm *vm, int pc)
{
    int p = pc + 1;
    int starts[2] = {p, p}, ends[2] = {p, p}, n = 0, depth = 0;
    for (int q = p;; q++) {
        const tok *t = &vm->toks[q];
        if (bas_stmt_end(t) || (depth == 0 && t->k == TK_COMMA)) {
            ends[n++] = q;
            if (bas_stmt_end(t))
                break;
            if (n >= 2) /* a third argument follows */
                bas_raise(vm, "Invalid syntax");
            starts[n] = q + 1;
            continue;
        }
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
    if (starts[0] == ends[0])
        bas_raise(vm, "Invalid syntax");
    if (n == 1) {
        struct onkey *k = &vm->onkey_any;
        if (is_zero(vm, starts[0], ends[0])) {
            k->on = 0;
        } else {
            parse_target(vm, starts[0], ends[0], &k->sub, &k->target_pc);
            k->on = 1;
        }
        count_on(vm);
        return ends[0];
    }
    int q = starts[0];
    int64_t code = bas_eval_int(vm, &q);
    if (q != ends[0])
        bas_raise(vm, "Expression syntax");
    if (code < 0 || code > 255)
        bas_range(vm, code, 0, 255);
    struct onkey *k = &vm->onkey_one;
    if (code == 0 || is_zero(vm, starts[1], ends[1])) {
        k->on = 0;
    } else {
        if (starts[1] == ends[1])
            bas_raise(vm, "Invalid syntax");
        parse_target(vm, starts[1], ends[1], &k->sub, &k->target_pc);
        k->on = 1;
        vm->key_select = (int)code;
    }
    vm->key_hit = 0;
    count_on(vm);
    return ends[1];
}

/* ON PS2 target | ON PS2 0; pc is at PS2. The routine runs on every PS/2
 * keyboard event; the embedder, which sees the keys, posts it
 * (bas_on_ps2). */
int bas_st_onps2(bas_vm *vm, int pc)
{
    int s = pc + 1, e = s, depth = 0;
    for (; !bas_stmt_end(&vm->toks[e]); e++) {
        const tok *t = &vm->toks[e];
        if (depth == 0 && t->k == TK_COMMA) /* getcsargs(&p, 1) */
            bas_raise(vm, "Invalid syntax");
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
    if (s == e)
        bas_raise(vm, "Argument count");
    if (is_zero(vm, s, e)) {
        vm->ps2_irq = 0;
        return e;
    }
    vm->ps2_irq = bas_irq_register(vm, s, e) + 1;
    return e;
}

int bas_on_ps2(const bas_vm *vm)
{
    return vm->ps2_irq - 1;
}

int bas_st_event(bas_vm *vm, int kw, int pc)
{
    if (kw == KW_SETTICK)
        return st_settick(vm, pc);
    /* IRETURN ends the label routine of an interrupt */
    if (!vm->in_int || vm->nframes == 0)
        bas_raise(vm, "Not in interrupt");
    bas_expect_end(vm, pc + 1);
    return -1;
}
