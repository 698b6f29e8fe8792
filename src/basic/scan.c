/* scan.c - static structure of the program: where a block's matching
 * ENDIF / LOOP / NEXT / CASE / END SELECT is, and where jumps land. Each
 * answer is found by static nesting the first time a statement runs; the
 * callers cache it in the statement's token. */
#include "bas_int.h"

#include <string.h>

int bas_stmt_end(const tok *t)
{
    return t->k == TK_COLON || t->k == TK_EOL || t->k == TK_END ||
           (t->k == TK_KW && t->x == KW_ELSE);
}

int bas_skip_stmt(const bas_vm *vm, int pc)
{
    while (vm->toks[pc].k != TK_COLON && vm->toks[pc].k != TK_EOL &&
           vm->toks[pc].k != TK_END)
        pc++;
    return pc;
}

int bas_next_stmt(const bas_vm *vm, int pc)
{
    pc = bas_skip_stmt(vm, pc);
    return vm->toks[pc].k == TK_END ? pc : pc + 1;
}

/* Does a statement start at q? (line start, after ':', THEN or ELSE) */
static int stmt_start(const bas_vm *vm, int q)
{
    if (q == 0)
        return 1;
    const tok *p = &vm->toks[q - 1];
    return p->k == TK_EOL || p->k == TK_COLON ||
           (p->k == TK_KW && (p->x == KW_THEN || p->x == KW_ELSE));
}

/* IF at q starts a block (THEN is the last thing on the line)? */
static int block_if(const bas_vm *vm, int q)
{
    while (vm->toks[q].k != TK_EOL && vm->toks[q].k != TK_END) {
        if (bas_is_kw(&vm->toks[q], KW_THEN))
            return vm->toks[q + 1].k == TK_EOL;
        q++;
    }
    return 0;
}

/* mode 0: next ELSEIF / ELSE / ENDIF of this block; mode 1: its ENDIF. */
int bas_find_endif(bas_vm *vm, int pc, int *kind)
{
    int mode = *kind, depth = 0;
    for (int q = pc + 1; vm->toks[q].k != TK_END; q++) {
        const tok *t = &vm->toks[q];
        if (t->k != TK_KW || !stmt_start(vm, q))
            continue;
        if (t->x == KW_IF) {
            if (block_if(vm, q))
                depth++;
        } else if (t->x == KW_ENDIF) {
            if (depth == 0) {
                *kind = KW_ENDIF;
                return q;
            }
            depth--;
        } else if ((t->x == KW_ELSEIF || t->x == KW_ELSE) && depth == 0 &&
                   mode == 0) {
            *kind = t->x;
            return q;
        }
    }
    bas_raise(vm, "No matching ENDIF");
}

int bas_find_loop(bas_vm *vm, int do_pc)
{
    int depth = 0;
    for (int q = do_pc + 1; vm->toks[q].k != TK_END; q++) {
        const tok *t = &vm->toks[q];
        if (t->k != TK_KW || !stmt_start(vm, q))
            continue;
        if (t->x == KW_DO)
            depth++;
        else if (t->x == KW_LOOP) {
            if (depth == 0)
                return q;
            depth--;
        }
    }
    bas_raise(vm, "No matching LOOP");
}

/* The NEXT closing the FOR at for_pc: *next_pc gets the NEXT token and
 * *name_pc the token naming our variable in it, or -1 for a bare NEXT. */
void bas_find_next(bas_vm *vm, int for_pc, int32_t *next_pc, int32_t *name_pc)
{
    int32_t stack[64];
    int depth = 0;
    int mine = vm->toks[for_pc + 1].k == TK_NAME ? vm->toks[for_pc + 1].x : -1;
    for (int q = for_pc + 1; vm->toks[q].k != TK_END; q++) {
        const tok *t = &vm->toks[q];
        if (t->k != TK_KW || !stmt_start(vm, q))
            continue;
        if (t->x == KW_FOR) {
            int s = vm->toks[q + 1].k == TK_NAME ? vm->toks[q + 1].x : -1;
            if (depth < 64)
                stack[depth] = s;
            depth++;
        } else if (t->x == KW_NEXT) {
            int r = q + 1;
            if (vm->toks[r].k != TK_NAME) {
                if (depth == 0) {
                    *next_pc = q;
                    *name_pc = -1;
                    return;
                }
                depth--;
                continue;
            }
            for (;;) {
                if (vm->toks[r].k != TK_NAME)
                    break;
                int s = vm->toks[r].x, hit = -1;
                for (int d = (depth < 64 ? depth : 64) - 1; d >= 0; d--)
                    if (stack[d] == s) {
                        hit = d;
                        break;
                    }
                if (hit >= 0)
                    depth = hit;
                else if (depth == 0 && s == mine) {
                    *next_pc = q;
                    *name_pc = r;
                    return;
                } else if (depth > 0)
                    depth--;
                /* skip subscripts of an element loop variable */
                r++;
                if (vm->toks[r].k == TK_LP) {
                    int b = 1;
                    for (r++; b && !bas_stmt_end(&vm->toks[r]); r++)
                        b += TOK_OPENS(&vm->toks[r]) ? 1 : vm->toks[r].k == TK_RP ? -1 : 0;
                }
                if (vm->toks[r].k != TK_COMMA)
                    break;
                r++;
            }
        }
    }
    bas_raise(vm, "No matching NEXT");
}

int bas_find_endselect(bas_vm *vm, int pc)
{
    int depth = 0;
    for (int q = pc + 1; vm->toks[q].k != TK_END; q++) {
        const tok *t = &vm->toks[q];
        if (t->k != TK_KW || !stmt_start(vm, q))
            continue;
        if (t->x == KW_SELECT)
            depth++;
        else if (t->x == KW_ENDSELECT) {
            if (depth == 0)
                return q;
            depth--;
        }
    }
    bas_raise(vm, "No matching END SELECT");
}

/* The next CASE, CASE ELSE or END SELECT at this SELECT's level. */
int bas_find_case(bas_vm *vm, int pc)
{
    int depth = 0;
    for (int q = pc + 1; vm->toks[q].k != TK_END; q++) {
        const tok *t = &vm->toks[q];
        if (t->k != TK_KW || !stmt_start(vm, q))
            continue;
        if (t->x == KW_SELECT)
            depth++;
        else if (t->x == KW_ENDSELECT) {
            if (depth == 0)
                return q;
            depth--;
        } else if ((t->x == KW_CASE || t->x == KW_CASEELSE) && depth == 0)
            return q;
    }
    bas_raise(vm, "No matching END SELECT");
}

int bas_find_else(bas_vm *vm, int then_pc)
{
    for (int q = then_pc + 1; vm->toks[q].k != TK_EOL && vm->toks[q].k != TK_END; q++)
        if (bas_is_kw(&vm->toks[q], KW_ELSE))
            return q;
    return -1;
}

int bas_number_pc(bas_vm *vm, int64_t n)
{
    for (int li = 0; li < vm->nlines; li++)
        if (vm->lines[li].number == n && n > 0)
            return vm->lines[li].first;
    bas_raise(vm, "Line number");
}

int bas_label_pc(bas_vm *vm, const char *name, int len)
{
    char up[MAXNAME + 1];
    if (len > MAXNAME)
        bas_raise(vm, "Cannot find label");
    for (int i = 0; i < len; i++)
        up[i] = (char)(name[i] >= 'a' && name[i] <= 'z' ? name[i] - 32 : name[i]);
    int s = bas_find_sym(vm, up, len);
    if (s < 0 || vm->syms[s].label < 0)
        bas_raise(vm, "Cannot find label");
    return vm->lines[vm->syms[s].label].first;
}

int bas_line_target(bas_vm *vm, int pc)
{
    const tok *t = &vm->toks[pc];
    if (t->k == TK_INT)
        return bas_number_pc(vm, t->v.i);
    if (t->k == TK_NAME) {
        if (vm->syms[t->x].label < 0)
            bas_raise(vm, "Cannot find label");
        return vm->lines[vm->syms[t->x].label].first;
    }
    bas_raise(vm, "Invalid syntax");
}

int bas_line_of(const bas_vm *vm, int pc)
{
    int lo = 0, hi = vm->nlines - 1;
    if (hi < 0)
        return -1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (vm->lines[mid].first <= pc)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}
