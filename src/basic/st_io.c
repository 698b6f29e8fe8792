/* st_io.c - statements about data and the outside world: PRINT, DATA /
 * READ / RESTORE, PAUSE, RANDOMIZE, ERROR, ON ERROR, and the assignable
 * functions MID$( ) =, TIMER =, DATE$ = and TIME$ =. */
#include "bas_int.h"

#include <string.h>

/* ---- PRINT --------------------------------------------------------------- */

static void print_value(bas_vm *vm, const val *v)
{
    char buf[64];
    int n;
    if (v->t == T_STR) {
        bas_output(vm, (const char *)v->s, (size_t)v->n);
        return;
    }
    if (v->t == T_INT) {
        buf[0] = ' ';
        n = bas_fmt_int(v->i, buf + 1);
        if (v->i < 0)
            bas_output(vm, buf + 1, (size_t)n);
        else
            bas_output(vm, buf, (size_t)n + 1);
        return;
    }
    buf[0] = ' ';
    n = bas_fmt_float(v->f, buf + 1);
    if (buf[1] == '-')
        bas_output(vm, buf + 1, (size_t)n);
    else
        bas_output(vm, buf, (size_t)n + 1);
}

/* @(x [, [y] [, m]]) at p (on TK_AT): moves the screen cursor and sets
 * the pixel mode; y omitted keeps the cursor's row (BAS_AT_KEEP_Y). */
static int print_at_item(bas_vm *vm, int p)
{
    p++;
    if (vm->toks[p].k != TK_LP)
        bas_raise(vm, "Invalid syntax");
    p++;
    int64_t x = bas_eval_int(vm, &p), y = BAS_AT_KEEP_Y, m = 0;
    if (vm->toks[p].k == TK_COMMA) {
        p++;
        if (vm->toks[p].k != TK_COMMA && vm->toks[p].k != TK_RP)
            y = bas_eval_int(vm, &p);
        if (vm->toks[p].k == TK_COMMA) {
            p++;
            m = bas_eval_int(vm, &p);
            if (m < 0 || m > 7)
                bas_raise(vm, "Number out of bounds");
        }
    }
    if (vm->toks[p].k != TK_RP)
        bas_raise(vm, "No closing bracket");
    p++;
    if (x < INT32_MIN + 1)
        x = INT32_MIN + 1;
    if (x > INT32_MAX)
        x = INT32_MAX;
    if (y != BAS_AT_KEEP_Y && y < INT32_MIN + 1)
        y = INT32_MIN + 1;
    if (y > INT32_MAX)
        y = INT32_MAX;
    bas_flush(vm);
    if (vm->host.print_at)
        vm->host.print_at(vm->host.ctx, (int)x, (int)y);
    if (vm->host.print_mode)
        vm->host.print_mode(vm->host.ctx, (int)m);
    return p;
}

static int st_print(bas_vm *vm, int pc)
{
    int p = pc + 1;
    int ch = bas_print_channel(vm, &p);
    if (ch) {
        bas_flush(vm);
        vm->out_col_save = vm->col;
        vm->col = 0;
        vm->out_ch = ch;
    }
    int at_used = 0;
    if (!ch && vm->toks[p].k == TK_AT) {
        p = print_at_item(vm, p);
        at_used = 1;
        if (vm->toks[p].k == TK_COMMA || vm->toks[p].k == TK_SEMI)
            p++;
    }
    int newline = 1;
    while (!bas_stmt_end(&vm->toks[p])) {
        const tok *t = &vm->toks[p];
        if (!ch && t->k == TK_AT) { /* @() anywhere in the PRINT */
            p = print_at_item(vm, p);
            at_used = 1;
            newline = 1;
            continue;
        }
        if (t->k == TK_SEMI) {
            p++;
            newline = 0;
            continue;
        }
        if (t->k == TK_COMMA) {
            bas_output(vm, "\t", 1);
            p++;
            newline = 0;
            continue;
        }
        if (t->k == TK_KW && !(t->x == KW_CALL && vm->toks[p + 1].k == TK_LP))
            bas_raise(vm, "Attempt to print reserved word");
        val v;
        bas_eval(vm, &p, &v);
        print_value(vm, &v);
        newline = 1;
    }
    if (newline && ch)
        bas_output(vm, "\r\n", 2); /* as the firmware writes files */
    else if (newline)
        bas_output(vm, "\n", 1); /* [compat] the firmware's console sends \r\n */
    bas_flush(vm);
    if (ch) {
        vm->out_ch = 0;
        vm->col = vm->out_col_save;
    }
    if (at_used && vm->host.print_mode)
        vm->host.print_mode(vm->host.ctx, -1);
    return p;
}

/* ---- DATA / READ / RESTORE ----------------------------------------------- */

static int item_end(const bas_vm *vm, int p)
{
    int depth = 0;
    for (;; p++) {
        const tok *t = &vm->toks[p];
        if (t->k == TK_COLON || t->k == TK_EOL || t->k == TK_END)
            return p;
        if (depth == 0 && t->k == TK_COMMA)
            return p;
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
    }
}

/* The next DATA item as [*s, *e); advances the pointer. */
static void next_item(bas_vm *vm, int *s, int *e)
{
    while (vm->data_pc < 0) {
        if (vm->data_idx >= vm->ndatas)
            bas_raise(vm, "No DATA to read");
        int p = vm->datas[vm->data_idx] + 1;
        const tok *t = &vm->toks[p];
        if (t->k == TK_COLON || t->k == TK_EOL || t->k == TK_END) {
            vm->data_idx++;
            continue;
        }
        vm->data_pc = p;
    }
    *s = vm->data_pc;
    *e = item_end(vm, *s);
    if (vm->toks[*e].k == TK_COMMA) {
        vm->data_pc = *e + 1;
    } else {
        vm->data_idx++;
        vm->data_pc = -1;
    }
}

static void read_into(bas_vm *vm, const lval *lv)
{
    int s, e;
    next_item(vm, &s, &e);
    val x;
    if (lv->type != T_STR) {
        if (s == e) {
            x.t = T_INT;
            x.i = 0;
        } else {
            int p = s;
            bas_eval(vm, &p, &x);
            if (p != e)
                bas_raise(vm, "Expression syntax");
        }
        bas_store(vm, lv, &x);
        return;
    }
    if (e == s + 1 && vm->toks[s].k == TK_STR) {
        int p = s;
        bas_eval(vm, &p, &x);
    } else if (s == e) {
        x.t = T_STR;
        x.n = 0;
        x.s = (const uint8_t *)"";
    } else {
        for (int q = s; q < e; q++)
            if (vm->toks[q].k == TK_KW)
                bas_raise(vm, "Invalid character");
        int li = bas_line_of(vm, s);
        const char *txt = vm->text + vm->lines[li].text;
        int c0 = vm->toks[s].col, c1 = vm->toks[e - 1].col + vm->toks[e - 1].len;
        x.t = T_STR;
        x.s = (const uint8_t *)txt + c0;
        x.n = c1 - c0;
    }
    bas_store(vm, lv, &x);
}

static int st_read(bas_vm *vm, int pc)
{
    int p = pc + 1;
    if (bas_is_word(&vm->toks[p], W_SAVE)) {
        if (vm->nsave >= 7)
            bas_raise(vm, "Too many saves");
        vm->data_save_idx[vm->nsave] = vm->data_idx;
        vm->data_save_pc[vm->nsave++] = vm->data_pc;
        bas_expect_end(vm, p + 1);
        return p + 1;
    }
    if (bas_is_kw(&vm->toks[p], KW_RESTORE)) {
        if (vm->nsave == 0)
            bas_raise(vm, "Nothing to restore");
        vm->nsave--;
        vm->data_idx = vm->data_save_idx[vm->nsave];
        vm->data_pc = vm->data_save_pc[vm->nsave];
        bas_expect_end(vm, p + 1);
        return p + 1;
    }
    for (;;) {
        const tok *t = &vm->toks[p];
        if (t->k == TK_NAME && vm->toks[p + 1].k == TK_LP && vm->toks[p + 2].k == TK_RP) {
            var *v = bas_lookup(vm, t, 0);
            if (!(v->flags & V_ARRAY))
                bas_raise(vm, "Array dimensions");
            if (v->flags & V_CONST)
                bas_raise(vm, "Cannot change a constant");
            size_t es = v->type == T_STR ? (size_t)v->cap + 1 : 8;
            for (int k = 0; k < v->count; k++) {
                lval lv = {v->type, v->cap, (char *)v->data + (size_t)k * es, v, -1};
                read_into(vm, &lv);
            }
            p += 3;
        } else {
            lval lv;
            bas_lvalue(vm, &p, &lv);
            read_into(vm, &lv);
        }
        if (vm->toks[p].k != TK_COMMA)
            break;
        p++;
    }
    bas_expect_end(vm, p);
    return p;
}

/* Integer DATA items from the first DATA statement at or after pc `target`
 * (bas_data_ints, for TILEMAP CREATE / ATTR): the user's READ position is
 * saved and put back, so a program's own READ carries on where it was. */
size_t bas_data_ints(bas_vm *vm, int target, int64_t *out, size_t n)
{
    int32_t save_idx = vm->data_idx, save_pc = vm->data_pc;
    bas_restore_data(vm, target);
    size_t got = 0;
    while (got < n) {
        /* next_item raises at the end of the DATA; stop before that */
        while (vm->data_pc < 0 && vm->data_idx < vm->ndatas) {
            int p = vm->datas[vm->data_idx] + 1;
            const tok *t = &vm->toks[p];
            if (t->k == TK_COLON || t->k == TK_EOL || t->k == TK_END)
                vm->data_idx++;
            else
                vm->data_pc = p;
        }
        if (vm->data_pc < 0)
            break;
        int s, e;
        next_item(vm, &s, &e);
        int64_t x = 0;
        if (s != e) {
            val v;
            int p = s;
            bas_eval(vm, &p, &v);
            if (p != e)
                bas_raise(vm, "Expression syntax");
            x = bas_toint(vm, &v);
        }
        out[got++] = x;
    }
    vm->data_idx = save_idx;
    vm->data_pc = save_pc;
    return got;
}

void bas_restore_data(bas_vm *vm, int target)
{
    int i = 0;
    while (i < vm->ndatas && vm->datas[i] < target)
        i++;
    vm->data_idx = i;
    vm->data_pc = -1;
}

static int st_restore(bas_vm *vm, int pc)
{
    int p = pc + 1;
    const tok *t = &vm->toks[p];
    if (bas_stmt_end(t)) {
        vm->data_idx = 0;
        vm->data_pc = -1;
        return p;
    }
    int target;
    var *sv = t->k == TK_NAME ? bas_find_var(vm, t->x) : NULL;
    if (t->k == TK_INT && bas_stmt_end(t + 1)) {
        target = bas_line_target(vm, p);
        p++;
    } else if (t->k == TK_NAME && t->sub == 0 && bas_stmt_end(t + 1) &&
               (vm->syms[t->x].label >= 0 || !sv || sv->type != T_STR)) {
        /* a bare word is a label unless it names a string variable */
        target = bas_line_target(vm, p);
        p++;
    } else {
        val v;
        bas_eval(vm, &p, &v);
        if (v.t == T_STR)
            target = bas_label_pc(vm, (const char *)v.s, v.n);
        else
            target = bas_number_pc(vm, bas_toint(vm, &v));
    }
    bas_expect_end(vm, p);
    bas_restore_data(vm, target);
    return p;
}

/* ---- timing, random numbers, errors ------------------------------------- */

static void pause_for(bas_vm *vm, double ms)
{
    if (vm->host.pause_ms)
        vm->host.pause_ms(vm->host.ctx, ms);
    else
        bas_default_pause(vm, ms);
}

static int st_pause(bas_vm *vm, int pc)
{
    int p = pc + 1;
    double ms = bas_eval_num(vm, &p);
    bas_expect_end(vm, p);
    if (ms < 0)
        bas_raise(vm, "Number out of bounds");
    if (ms * 1000.0 > 2147483647.0)
        bas_raise(vm, "Number too large");
    bas_flush(vm);
    /* SETTICK routines run during a PAUSE, as on the firmware: the wait is
     * cut at each one's due time */
    double end = bas_now_ms(vm) + ms;
    while (vm->ticks_on && !vm->in_int) {
        double due = bas_next_tick_ms(vm), now = bas_now_ms(vm);
        if (due < 0 || due >= end)
            break;
        if (due > now) {
            pause_for(vm, due - now);
            if (bas_now_ms(vm) <= now) {
                /* a clock too coarse to reach due: no busy loop */
                ms = end - now;
                break;
            }
        }
        if (vm->brk)
            bas_throw(vm, THROW_BREAK);
        bas_check_ticks(vm);
        ms = end - bas_now_ms(vm);
    }
    if (ms >= 0.002)
        pause_for(vm, ms);
    if (vm->host.poll)
        vm->host.poll(vm->host.ctx);
    if (vm->brk)
        bas_throw(vm, THROW_BREAK);
    return p;
}

static int st_randomize(bas_vm *vm, int pc)
{
    int p = pc + 1;
    /* [compat] RP2350 ignores RANDOMIZE; we seed as the RP2040 does so
     * that a program can ask for a repeatable sequence */
    if (bas_stmt_end(&vm->toks[p])) {
        bas_srand(vm, vm->host.seed ? vm->host.seed(vm->host.ctx) : bas_default_seed());
        return p;
    }
    int64_t n = bas_eval_int(vm, &p);
    bas_expect_end(vm, p);
    /* the RP2350 build has no check either (its RANDOMIZE is cmd_null); the
     * RP2040's "Number out of bounds" for n < 0 does not apply */
    bas_srand(vm, (uint64_t)n);
    return p;
}

static int st_error(bas_vm *vm, int pc)
{
    int p = pc + 1;
    if (bas_stmt_end(&vm->toks[p]))
        bas_raise(vm, "");
    val v;
    bas_eval_str(vm, &p, &v);
    bas_expect_end(vm, p);
    /* [compat] the firmware uses the text as a format string (spec 15.2
     * #21); we print it literally */
    char msg[MAXERRMSG + 1];
    int n = v.n < MAXERRMSG ? v.n : MAXERRMSG;
    memcpy(msg, v.s, (size_t)n);
    msg[n] = 0;
    bas_raise(vm, msg);
}

static int st_on_error(bas_vm *vm, int pc)
{
    int p = pc + 2;
    const tok *t = &vm->toks[p];
    if (bas_is_word(t, W_SKIP)) {
        p++;
        int64_t n = 1;
        if (!bas_stmt_end(&vm->toks[p]))
            n = bas_eval_int(vm, &p);
        if (n < 1 || n > 10000)
            bas_range(vm, n, 1, 10000);
        vm->on_error = 0;
        vm->skip = n + 1; /* the loop counts this statement too */
        vm->errno_ = 0;
        vm->errmsg[0] = 0;
    } else if (bas_is_word(t, W_IGNORE)) {
        p++;
        vm->on_error = 1;
        vm->skip = 0;
        vm->errno_ = 0;
        vm->errmsg[0] = 0;
    } else if (bas_is_word(t, W_ABORT)) {
        p++;
        vm->on_error = 0;
        vm->skip = 0;
    } else if (bas_is_word(t, W_CLEAR)) {
        p++;
        vm->errno_ = 0;
        vm->errmsg[0] = 0;
    } else {
        bas_raise(vm, "Invalid syntax");
    }
    bas_expect_end(vm, p);
    return p;
}

/* ---- assignable functions ----------------------------------------------- */

static int st_mid(bas_vm *vm, int pc)
{
    int p = pc + 1;
    lval lv;
    if (vm->toks[p].k != TK_NAME)
        bas_raise(vm, "Not a string");
    bas_lvalue(vm, &p, &lv);
    if (lv.type != T_STR)
        bas_raise(vm, "Not a string");
    uint8_t *q = lv.p;
    int len = q[0];
    if (vm->toks[p].k != TK_COMMA)
        bas_raise(vm, "Argument count");
    p++;
    int64_t start = bas_eval_int(vm, &p);
    int64_t n = -1;
    if (vm->toks[p].k == TK_COMMA) {
        p++;
        n = bas_eval_int(vm, &p);
    }
    if (vm->toks[p].k != TK_RP)
        bas_raise(vm, "No closing bracket");
    p++;
    if (!(vm->toks[p].k == TK_OP && vm->toks[p].x == OP_EQ))
        bas_raise(vm, "Invalid syntax");
    p++;
    val nv;
    bas_eval_str(vm, &p, &nv);
    bas_expect_end(vm, p);
    if (start < 1 || start > len)
        bas_range(vm, start, 1, len);
    if (n < 0) {
        if (start - 1 + nv.n > len)
            bas_raise(vm, "Selection exceeds length of string");
        memcpy(q + start, nv.s, (size_t)nv.n);
        return p;
    }
    if (n > len)
        bas_range(vm, n, 0, len);
    if (start + n - 1 > len)
        bas_raise(vm, "Selection exceeds length of string");
    int total = len - (int)n + nv.n;
    if (total > lv.cap)
        bas_raise(vm, "String too long");
    uint8_t tmp[MAXSTR + 1];
    int k = (int)start - 1;
    memcpy(tmp, q + 1, (size_t)k);
    memcpy(tmp + k, nv.s, (size_t)nv.n);
    memcpy(tmp + k + nv.n, q + 1 + k + n, (size_t)(len - k - n));
    memcpy(q + 1, tmp, (size_t)total);
    q[0] = (uint8_t)total;
    return p;
}

static int st_fn_assign(bas_vm *vm, int pc)
{
    const tok *t = &vm->toks[pc];
    if (t->x == FN_MID && (t->flags & TF_PAREN))
        return st_mid(vm, pc);
    int p = pc + 1;
    if (!(vm->toks[p].k == TK_OP && vm->toks[p].x == OP_EQ) || (t->flags & TF_PAREN))
        bas_raise(vm, "Unknown command");
    p++;
    if (t->x == FN_TIMER) {
        double ms = bas_eval_num(vm, &p);
        bas_expect_end(vm, p);
        if (ms < 0)
            bas_raise(vm, "Number out of bounds");
        vm->timer_base = bas_now_ms(vm) - ms;
        return p;
    }
    if (t->x == FN_DATE || t->x == FN_TIME) {
        val v;
        bas_eval(vm, &p, &v);
        bas_expect_end(vm, p);
        bas_set_clock(vm, &v, t->x == FN_DATE);
        return p;
    }
    bas_raise(vm, "Unknown command");
}

int bas_st_io(bas_vm *vm, int kw, int pc)
{
    if (vm->toks[pc].k == TK_FN)
        return st_fn_assign(vm, pc);
    switch (kw) {
    case KW_PRINT:
        return st_print(vm, pc);
    case KW_DATA:
        return bas_skip_stmt(vm, pc);
    case KW_READ:
        return st_read(vm, pc);
    case KW_RESTORE:
        return st_restore(vm, pc);
    case KW_PAUSE:
        return st_pause(vm, pc);
    case KW_RANDOMIZE:
        return st_randomize(vm, pc);
    case KW_ERROR:
        return st_error(vm, pc);
    case KW_ON:
        return st_on_error(vm, pc);
    case KW_REM:
        return bas_skip_stmt(vm, pc);
    default:
        bas_raise(vm, "Unknown command");
    }
}
