/* st_input.c - channels and input: the channel hook of the files layer,
 * console input through host->in (with the firmware's echo and line
 * editing), INPUT, LINE INPUT, PRINT #n's destination, and the functions
 * INKEY$, INPUT$(n, #ch) and EOF(#ch). The only code that reads input. */
#include "bas_int.h"

#include <stdlib.h>
#include <string.h>

void bas_set_channels(bas_vm *vm, const bas_channels *hook)
{
    if (hook) {
        vm->chans = *hook;
        vm->have_chans = 1;
    } else {
        memset(&vm->chans, 0, sizeof vm->chans);
        vm->have_chans = 0;
    }
}

/* A channel number as the firmware checks it: 0..10, and 1..10 only when
 * something can be open there. */
static int chan_check(bas_vm *vm, int64_t n)
{
    if (n < 0 || n > BAS_MAX_CHANNEL)
        bas_raise(vm, "File number");
    if (n > 0 && !vm->have_chans)
        bas_raise(vm, "File number is not open");
    return (int)n;
}

void bas_chan_out(bas_vm *vm, int ch, const char *s, size_t n)
{
    if (ch == 0) {
        bas_output(vm, s, n);
        return;
    }
    if (vm->chans.write)
        vm->chans.write(vm->chans.ctx, vm, ch, s, n);
    else
        bas_raise(vm, "File number is not open");
}

void bas_channel_write(bas_vm *vm, int ch, const char *s, size_t n)
{
    bas_chan_out(vm, chan_check(vm, ch), s, n);
    if (ch == 0)
        bas_flush(vm);
}

/* ---- console input ------------------------------------------------------- */

/* The next console byte; wait = 0 gives BAS_IN_NONE when none is pending.
 * Waiting ends the run (THROW_NOINPUT) when the host says no byte can come,
 * or breaks. Interrupts do not run meanwhile, as on the firmware. */
/* host->in with ON KEY ascii's key taken out of the stream (it only
 * flags its interrupt, as the firmware's console receiver does) */
static int host_in(bas_vm *vm, int wait)
{
    for (;;) {
        int c = vm->host.in ? vm->host.in(vm->host.ctx, wait) : wait ? BAS_IN_EOF : BAS_IN_NONE;
        if (c >= 0 && vm->onkey_one.on && (c & 255) == vm->key_select) {
            vm->key_hit = 1;
            continue;
        }
        return c;
    }
}

int bas_con_pending(bas_vm *vm)
{
    if (vm->in_peek >= 0)
        return 1;
    int c = host_in(vm, 0);
    if (c < 0)
        return 0;
    vm->in_peek = c & 255;
    return 1;
}

static int con_getc(bas_vm *vm, int wait)
{
    if (vm->in_peek >= 0) {
        int c = vm->in_peek;
        vm->in_peek = -1;
        return c;
    }
    if (!wait)
        return host_in(vm, 0);
    bas_flush(vm); /* the prompt is shown before the wait */
    for (;;) {
        int c = host_in(vm, 1);
        if (c >= 0)
            return c & 255;
        if (vm->brk)
            bas_throw(vm, THROW_BREAK);
        if (c == BAS_IN_EOF)
            bas_throw(vm, THROW_NOINPUT);
    }
}

int bas_console_getc(bas_vm *vm, int wait)
{
    int c = con_getc(vm, wait);
    return c >= 0 ? c & 255 : BAS_IN_NONE;
}

int bas_console_key(bas_vm *vm)
{
    if (vm->in_peek >= 0) {
        int c = vm->in_peek;
        vm->in_peek = -1;
        return c;
    }
    bas_flush(vm);
    for (;;) {
        int c = vm->host.in ? vm->host.in(vm->host.ctx, 1) : BAS_IN_EOF;
        if (c >= 0)
            return c & 255;
        if (vm->brk)
            bas_throw(vm, THROW_BREAK);
        if (c == BAS_IN_EOF)
            return BAS_IN_EOF;
    }
}

int bas_at_prompt(const bas_vm *vm)
{
    return vm->stmt_pc >= vm->imm_first;
}

static int chan_getc(bas_vm *vm, int ch)
{
    if (!vm->chans.read)
        bas_raise(vm, "File number is not open");
    int c = vm->chans.read(vm->chans.ctx, vm, ch);
    return c < 0 ? BAS_IN_EOF : c & 255;
}

int bas_channel_getc(bas_vm *vm, int ch)
{
    if (ch < 1 || ch > BAS_MAX_CHANNEL || !vm->have_chans)
        bas_raise(vm, "File number is not open");
    return chan_getc(vm, ch);
}

static int is_print(int c)
{
    return c >= 32 && c <= 126;
}

/* One line from channel ch into buf (MAXSTR bytes, no terminator); returns
 * its length. The console echoes printable bytes, expands a tab to spaces
 * up to the next multiple of 4, takes backspace as an edit, ends the line
 * at CR or LF (a LF straight after a CR-ended line is dropped) and ignores
 * other control and key codes. A file line ends at LF or at the end of the
 * file; CR is dropped. */
static int read_line(bas_vm *vm, int ch, uint8_t *buf)
{
    int n = 0;
    for (;;) {
        int c = ch ? chan_getc(vm, ch) : con_getc(vm, 1);
        if (ch) {
            if (c == BAS_IN_EOF || c == '\n')
                break;
            if (c == '\r')
                continue;
        } else {
            if (vm->skip_lf) {
                vm->skip_lf = 0;
                if (c == '\n')
                    continue;
            }
            if (c == '\t') {
                do {
                    if (++n > MAXSTR)
                        bas_raise(vm, "Line is too long");
                    buf[n - 1] = ' ';
                    bas_output(vm, " ", 1);
                } while (n % 4);
                continue;
            }
            if (c == '\b') {
                if (n) {
                    bas_output(vm, "\b \b", 3);
                    n--;
                }
                continue;
            }
            if (c == '\r' || c == '\n') {
                vm->skip_lf = c == '\r';
                bas_output(vm, "\n", 1); /* [compat] the firmware echoes \r\n */
                break;
            }
            if (!is_print(c))
                continue;
            bas_output(vm, (const char *)&(char){(char)c}, 1);
        }
        if (++n > MAXSTR)
            bas_raise(vm, "Line is too long");
        buf[n - 1] = (uint8_t)c;
        if (!ch && n % 16 == 0)
            bas_flush(vm);
    }
    bas_flush(vm);
    return n;
}

/* ---- INPUT ---------------------------------------------------------------- */

static int sep(const tok *t)
{
    return t->k == TK_COMMA || t->k == TK_SEMI;
}

/* Field k of an INPUT line: leading blanks skipped; a quoted field is the
 * text up to the next quote (anything up to the comma after it is dropped);
 * otherwise the text up to the comma, trailing blanks removed. *pos moves
 * past the field's comma. */
static int next_field(const uint8_t *lbuf, int n, int *pos, uint8_t *out)
{
    int p = *pos, k = 0;
    while (p < n && lbuf[p] == ' ')
        p++;
    if (p < n && lbuf[p] == '"') {
        p++;
        while (p < n && lbuf[p] != '"')
            out[k++] = lbuf[p++];
        while (p < n && lbuf[p] != ',')
            p++;
    } else {
        while (p < n && lbuf[p] != ',')
            out[k++] = lbuf[p++];
        while (k > 0 && out[k - 1] == ' ')
            k--;
    }
    if (p < n && lbuf[p] == ',')
        p++;
    *pos = p;
    return k;
}

/* A field as the firmware converts it: strtoll for an integer, atof for a
 * float (so "12abc" is 12 and "abc" is 0, never an error). */
static void store_field(bas_vm *vm, const lval *lv, const uint8_t *f, int k)
{
    char z[MAXSTR + 1];
    memcpy(z, f, (size_t)k);
    z[k] = 0;
    val x;
    if (lv->type == T_STR) {
        if (k > lv->cap)
            bas_raise(vm, "String too long");
        x.t = T_STR;
        x.s = f;
        x.n = k;
    } else if (lv->type == T_INT) {
        x.t = T_INT;
        x.i = strtoll(z, NULL, 10);
    } else {
        x.t = T_FLT;
        x.f = strtod(z, NULL);
    }
    bas_store(vm, lv, &x);
}

/* INPUT ["prompt" ,|;] var [,|; var ...]  and  INPUT #n, var [, var ...] */
static int st_input(bas_vm *vm, int pc)
{
    int p = pc + 1, ch = 0;
    if (vm->toks[p].k == TK_HASH) {
        p++;
        ch = chan_check(vm, bas_eval_int(vm, &p));
        if (!sep(&vm->toks[p]))
            bas_raise(vm, "Invalid syntax");
        p++;
    } else if (vm->toks[p].k == TK_STR) {
        /* the firmware takes a first item that starts with a quote and is
         * followed by a separator as the prompt; ';' adds "? " */
        int q = p;
        val pr;
        bas_eval_str(vm, &q, &pr);
        if (sep(&vm->toks[q]) && !bas_stmt_end(&vm->toks[q + 1])) {
            bas_output(vm, (const char *)pr.s, (size_t)pr.n);
            if (vm->toks[q].k == TK_SEMI)
                bas_output(vm, "? ", 2);
            p = q + 1;
        } else {
            bas_output(vm, "? ", 2);
        }
    } else {
        bas_output(vm, "? ", 2);
    }
    if (bas_stmt_end(&vm->toks[p]))
        bas_raise(vm, "Invalid syntax");
    uint8_t lbuf[MAXSTR + 1], field[MAXSTR + 1];
    int n = read_line(vm, ch, lbuf), pos = 0;
    while (!bas_stmt_end(&vm->toks[p])) {
        if (sep(&vm->toks[p])) {
            p++;
            continue;
        }
        int k = next_field(lbuf, n, &pos, field);
        lval lv;
        bas_lvalue(vm, &p, &lv);
        store_field(vm, &lv, field, k);
        if (!bas_stmt_end(&vm->toks[p]) && !sep(&vm->toks[p]))
            bas_raise(vm, "Invalid syntax");
    }
    return p;
}

/* LINE INPUT [prompt$ ,|;] var$  and  LINE INPUT #n, var$ */
static int st_line_input(bas_vm *vm, int pc)
{
    int p = pc + 1, ch = 0;
    if (bas_stmt_end(&vm->toks[p]))
        bas_raise(vm, "Invalid syntax");
    /* one item, or prompt / channel, separator, item */
    int q = p, depth = 0, split = -1;
    for (; !bas_stmt_end(&vm->toks[q]); q++) {
        const tok *t = &vm->toks[q];
        depth += TOK_OPENS(t) ? 1 : t->k == TK_RP ? -1 : 0;
        if (depth == 0 && sep(t)) {
            if (split >= 0)
                bas_raise(vm, "Invalid syntax");
            split = q;
        }
    }
    if (split >= 0) {
        if (split == p || bas_stmt_end(&vm->toks[split + 1]))
            bas_raise(vm, "Invalid syntax");
        if (vm->toks[p].k == TK_HASH && vm->toks[split].k == TK_COMMA) {
            int r = p + 1;
            ch = chan_check(vm, bas_eval_int(vm, &r));
            if (r != split)
                bas_raise(vm, "Invalid syntax");
        } else {
            int r = p;
            val pr;
            bas_eval(vm, &r, &pr);
            if (pr.t != T_STR)
                bas_raise(vm, "Expected a string");
            if (r != split)
                bas_raise(vm, "Invalid syntax");
            bas_output(vm, (const char *)pr.s, (size_t)pr.n);
        }
        p = split + 1;
    }
    lval lv;
    bas_lvalue(vm, &p, &lv);
    bas_expect_end(vm, p);
    if (lv.type != T_STR)
        bas_raise(vm, "Invalid variable");
    uint8_t lbuf[MAXSTR + 1];
    int n = read_line(vm, ch, lbuf);
    val x;
    x.t = T_STR;
    x.s = lbuf;
    x.n = n;
    bas_store(vm, &lv, &x);
    return p;
}

int bas_st_input(bas_vm *vm, int kw, int pc)
{
    return kw == KW_INPUT ? st_input(vm, pc) : st_line_input(vm, pc);
}

int bas_print_channel(bas_vm *vm, int *pc)
{
    int p = *pc;
    if (vm->toks[p].k != TK_HASH)
        return 0;
    p++;
    int ch = chan_check(vm, bas_eval_int(vm, &p));
    if (vm->toks[p].k == TK_COMMA)
        p++;
    else if (!bas_stmt_end(&vm->toks[p]))
        bas_raise(vm, "Invalid syntax");
    *pc = p;
    return ch;
}

/* ---- INKEY$, INPUT$(n, #ch), EOF(#ch) ----------------------------------- */

static bas_value fun_inkey(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    int c = con_getc(vm, 0);
    if (c < 0)
        return bas_string("", 0);
    vm->in_char = (char)c;
    return bas_string(&vm->in_char, 1);
}

static bas_value fun_input_str(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_count(a) != 2)
        bas_raise(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 0, 1, MAXSTR);
    int ch = chan_check(vm, bas_arg_int(a, 1, INT64_MIN, INT64_MAX));
    char *buf = (char *)bas_alloc(vm, MAXSTR);
    int k = 0;
    while (k < n) {
        int c = ch ? chan_getc(vm, ch) : con_getc(vm, 0);
        if (c < 0)
            break;
        buf[k++] = (char)c;
    }
    return bas_string(buf, (size_t)k);
}

static bas_value fun_eof(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_count(a) < 1)
        bas_raise(vm, "Invalid syntax");
    bas_arg_check(a, 1, 1);
    int ch = chan_check(vm, bas_arg_int(a, 0, INT64_MIN, INT64_MAX));
    if (ch == 0) {
        /* the firmware: no key waiting in the console's buffer */
        if (vm->in_peek >= 0)
            return bas_int(0);
        int c = con_getc(vm, 0);
        if (c < 0)
            return bas_int(1);
        vm->in_peek = c;
        return bas_int(0);
    }
    if (!vm->chans.eof)
        bas_raise(vm, "File number is not open");
    return bas_int(vm->chans.eof(vm->chans.ctx, vm, ch) ? 1 : 0);
}

int bas_input_register(bas_vm *vm)
{
    if (bas_add_function(vm, "INKEY$", fun_inkey, NULL, BAS_FN_BARE) ||
        bas_add_function(vm, "INPUT$", fun_input_str, NULL, BAS_FN_BRACKETS) ||
        bas_add_function(vm, "EOF", fun_eof, NULL, BAS_FN_BRACKETS))
        return -1;
    return 0;
}
