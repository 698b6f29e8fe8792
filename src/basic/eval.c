/* eval.c - EVAL(s$) and EXECUTE cmd$: the text is tokenised as a line of
 * its own after the program (as a prompt line is), run or evaluated in the
 * program's state, and cut off again. Tokenising happens in the middle of
 * a statement, while expressions hold pointers into the token, text and
 * string buffers, so it only uses room reserved beforehand (bas_eval_reserve)
 * and never moves a buffer. */
#include "lib.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

/* Room kept after the program: MAX_NEST lines of up to 255 characters */
#define MAX_NEST 16
#define TOK_ROOM (MAX_NEST * (MAXLINE + 4))
#define TEXT_ROOM ((size_t)MAX_NEST * (MAXLINE + 2))
#define LINE_ROOM (MAX_NEST + 2)

static int reserve(void **p, size_t n, size_t cap_now, size_t need, size_t elem, size_t *cap)
{
    if (need <= cap_now)
        return 0;
    (void)n;
    void *q = realloc(*p, need * elem);
    if (!q)
        return -1;
    *p = q;
    *cap = need;
    return 0;
}

int bas_eval_reserve(bas_vm *vm)
{
    size_t c;
    c = (size_t)vm->captoks;
    if (reserve((void **)&vm->toks, (size_t)vm->ntoks, c, (size_t)vm->ntoks + TOK_ROOM,
                sizeof(tok), &c))
        return -1;
    vm->captoks = (int32_t)c;
    c = (size_t)vm->caplines;
    if (reserve((void **)&vm->lines, (size_t)vm->nlines, c, (size_t)vm->nlines + LINE_ROOM,
                sizeof(line), &c))
        return -1;
    vm->caplines = (int32_t)c;
    /* and names: a line typed at a kept stop may add some (susp.c) */
    if (vm->nsyms + 256 > vm->capsyms && !vm->susp_depth) {
        c = (size_t)vm->capsyms;
        if (reserve((void **)&vm->syms, (size_t)vm->nsyms, c, (size_t)vm->nsyms + 256,
                    sizeof(sym), &c))
            return -1;
        vm->capsyms = (int)c;
    }
    if (reserve((void **)&vm->text, vm->ntext, vm->captext, vm->ntext + TEXT_ROOM, 1,
                &vm->captext))
        return -1;
    if (reserve((void **)&vm->strpool, vm->nstrpool, vm->capstrpool,
                vm->nstrpool + TEXT_ROOM, 1, &vm->capstrpool))
        return -1;
    return 0;
}

typedef struct saved {
    int32_t ntoks, nlines;
    size_t ntext, nstrpool;
} saved;

static void restore(bas_vm *vm, const saved *sv)
{
    vm->ntoks = sv->ntoks;
    vm->nlines = sv->nlines;
    vm->ntext = sv->ntext;
    vm->nstrpool = sv->nstrpool;
    vm->tmp_depth--;
}

void bas_eval_cleanup(bas_vm *vm)
{
    if (vm->tmp_depth > 0) {
        vm->ntoks = vm->tmp_ntoks;
        vm->nlines = vm->tmp_nlines;
        vm->ntext = vm->tmp_ntext;
        vm->nstrpool = vm->tmp_nstrpool;
    }
    vm->tmp_depth = 0;
    vm->frozen = 0;
}

/* Tokenise s as a line after the program; returns its first token. */
static int tmp_line(bas_vm *vm, const char *s, size_t n, int stmt, saved *sv)
{
    if (vm->tmp_depth >= MAX_NEST)
        bas_raise(vm, "EVAL / EXECUTE nested too deeply");
    char buf[MAXLINE + 2];
    int m = bas_clean_line(s, n, buf, MAXLINE + 1);
    if (m > MAXLINE)
        bas_raise(vm, "Line is too long");
    sv->ntoks = vm->ntoks;
    sv->nlines = vm->nlines;
    sv->ntext = vm->ntext;
    sv->nstrpool = vm->nstrpool;
    if (vm->tmp_depth++ == 0) {
        vm->tmp_ntoks = vm->ntoks;
        vm->tmp_nlines = vm->nlines;
        vm->tmp_ntext = vm->ntext;
        vm->tmp_nstrpool = vm->nstrpool;
    }
    int first = vm->ntoks;
    vm->frozen = 1;
    int ok = bas_add_line(vm, 0, buf, m) == 0 && bas_lex_line(vm, buf, m, stmt) == 0 &&
             vm->ntoks < vm->captoks;
    vm->frozen = 0;
    if (!ok) {
        restore(vm, sv);
        bas_raise(vm, "Not enough memory");
    }
    memset(&vm->toks[vm->ntoks], 0, sizeof(tok));
    vm->toks[vm->ntoks++].k = TK_END;
    return first;
}

/* EVAL(s$): the value of the expression s$, of its own type. */
static bas_value fn_eval(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    bas_arg_check(a, 1, 1);
    size_t n;
    const char *s = bas_arg_str(a, 0, &n);
    saved sv;
    int first = tmp_line(vm, s, n, 0, &sv);
    catcher c;
    c.outer = vm->catch;
    vm->catch = &c;
    if (setjmp(c.jb)) {
        /* an error trapped by ON ERROR: cut the line off on the way out */
        vm->catch = c.outer;
        restore(vm, &sv);
        longjmp(vm->catch->jb, THROW_TRAP);
    }
    int p = first;
    val v;
    if (vm->toks[p].k <= TK_COLON)
        bas_raise(vm, "Syntax error");
    bas_eval(vm, &p, &v);
    if (vm->toks[p].k > TK_COLON)
        bas_raise(vm, "Expression syntax");
    vm->catch = c.outer;
    bas_value r;
    if (v.t == T_INT)
        r = bas_int(v.i);
    else if (v.t == T_FLT)
        r = bas_float(v.f);
    else
        r = bas_lib_string(vm, v.s, (size_t)v.n); /* before the literal goes */
    restore(vm, &sv);
    return r;
}

/* How the firmware's EXECUTE meets a loop or block statement: it runs the
 * text as a line of its own, so a search for the block's other end runs
 * off that line ("No matching NEXT"), a NEXT or LOOP matches no loop (they
 * match by position), and a return continues the program outside the line
 * until the watchdog fires (we raise that at once, leaving the loop or
 * routine as it was). Returns the error to raise before running the
 * statement, or NULL to run it. */
static const char *block_error(const bas_vm *vm, const tok *t)
{
    if (t->k != TK_KW)
        return NULL;
    switch (t->x) {
    case KW_NEXT:
        return "Cannot find a matching FOR";
    case KW_LOOP:
        return "LOOP without a matching DO";
    case KW_SUB: case KW_FUNCTION:
        return "No matching END declaration";
    case KW_RETURN: case KW_ENDSUB: case KW_ENDFUNCTION: case KW_EXITSUB:
    case KW_EXITFUNCTION:
        /* [compat] inside a routine the firmware leaves the line here and
         * runs on until its watchdog stops it; we stop at once */
        return vm->nframes ? "Command timeout" : NULL;
    case KW_EXITDO: case KW_CONTINUEDO:
        return vm->ndos > vm->do_base ? "Command timeout" : NULL;
    case KW_EXITFOR: case KW_CONTINUEFOR:
        return vm->nfors > vm->for_base ? "Command timeout" : NULL;
    default:
        return NULL;
    }
}

/* EXECUTE cmd$: one statement (':' outside quotes is refused, as the
 * firmware does, except in a RUN command) in the program's state. */
static void cmd_execute(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    bas_arg_check(a, 1, 1);
    size_t n;
    const char *s = bas_arg_str(a, 0, &n);
    size_t i = 0;
    while (i < n && s[i] == ' ')
        i++;
    int run = n - i >= 3 && toupper((unsigned char)s[i]) == 'R' &&
              toupper((unsigned char)s[i + 1]) == 'U' && toupper((unsigned char)s[i + 2]) == 'N';
    if (!run) {
        int quoted = 0;
        for (size_t k = 0; k < n; k++) {
            if (s[k] == '"')
                quoted = !quoted;
            else if (s[k] == ':' && !quoted)
                bas_raise(vm, "Only single statements allowed");
        }
    }
    saved sv;
    int first = tmp_line(vm, s, n, 1, &sv);
    catcher c;
    c.outer = vm->catch;
    vm->catch = &c;
    if (setjmp(c.jb)) {
        vm->catch = c.outer;
        restore(vm, &sv);
        longjmp(vm->catch->jb, THROW_TRAP);
    }
    /* the statement and, after a single-line IF, its branch; a jump out of
     * the line (GOTO, EXIT FOR, ...) is what the firmware's watchdog stops */
    int pc = first, else_ok = 0;
    for (;;) {
        if (pc < first || pc >= vm->ntoks)
            bas_raise(vm, "Command timeout");
        const tok *t = &vm->toks[pc];
        if (t->k <= TK_COLON) {
            if (t->k == TK_END)
                break;
            pc++;
            else_ok = 0;
            continue;
        }
        if (else_ok && t->k == TK_KW && t->x == KW_ELSE) {
            pc = bas_skip_stmt(vm, pc + 1);
            else_ok = 0;
            continue;
        }
        const char *e = block_error(vm, t);
        if (e)
            bas_raise(vm, e);
        int is_for = bas_is_kw(t, KW_FOR), ret = bas_is_kw(t, KW_IRETURN);
        pc = bas_exec_stmt(vm, pc);
        /* a loop that starts runs its search for NEXT now, as the
         * firmware's FOR always does: none is left on this line */
        if (is_for && vm->nfors > vm->for_base && vm->fors[vm->nfors - 1].body_pc >= first) {
            vm->nfors--;
            bas_raise(vm, "No matching NEXT");
        }
        if (pc < 0) {
            if (ret) /* IRETURN from an interrupt: the program goes on elsewhere */
                bas_raise(vm, "Command timeout");
            break;
        }
        if (else_ok)
            else_ok--;
        if (vm->then_else) {
            else_ok = 2;
            vm->then_else = 0;
        }
    }
    vm->catch = c.outer;
    restore(vm, &sv);
}

int bas_eval_register(bas_vm *vm)
{
    return bas_add_function(vm, "EVAL", fn_eval, NULL, BAS_FN_BRACKETS) |
           bas_add_command(vm, "EXECUTE", cmd_execute, NULL);
}
