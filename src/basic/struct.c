/* struct.c - user-defined structures as firmware 6.03 has them
 * (docs/MMBasic_Structures_Manual.md): the TYPE table built when the
 * program is loaded, the member layout (numbers and nested structures on
 * 8-byte boundaries, strings LENGTH + 1 bytes unaligned, the whole padded
 * to a multiple of 8), and member paths p.x, ps(i).x, a.b(2).c resolved to
 * a place in the variable's one contiguous block. */
#include "bas_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the TYPE table ------------------------------------------------------ */

int bas_find_type(const bas_vm *vm, const char *name, int len)
{
    for (int i = 0; i < vm->ntypes; i++)
        if ((int)strlen(vm->types[i].name) == len && memcmp(vm->types[i].name, name, (size_t)len) == 0)
            return i;
    return -1;
}

int bas_type_word(bas_vm *vm, const tok *t)
{
    if (t->k != TK_NAME || t->sub || !vm->ntypes)
        return -1;
    const sym *s = &vm->syms[t->x];
    return bas_find_type(vm, s->name, s->len);
}

void bas_types_free(bas_vm *vm)
{
    free(vm->types);
    vm->types = NULL;
    vm->ntypes = 0;
}

size_t bas_var_esize(const bas_vm *vm, const var *v)
{
    if (v->type == T_STR)
        return (size_t)v->cap + 1;
    if (v->type == T_STRUCT) /* a CHAINed program may not have the TYPE any more */
        return v->stype >= 0 && v->stype < vm->ntypes ? (size_t)vm->types[v->stype].size : 0;
    return 8;
}

static int line_first(const bas_vm *vm, int li)
{
    return vm->lines[li].first;
}

static int is_end_type(const bas_vm *vm, int pc)
{
    return bas_is_kw(&vm->toks[pc], KW_END) && bas_is_word(&vm->toks[pc + 1], W_TYPE);
}

/* TYPE name at a statement start (not "type = 1", an assignment). */
static int is_type_stmt(const bas_vm *vm, int pc)
{
    const tok *t = &vm->toks[pc];
    return bas_is_word(t, W_TYPE) && !(t->flags & TF_PAREN) &&
           !(t[1].k == TK_OP && t[1].x == OP_EQ);
}

/* One member definition at *pc: name[(ub [, ub ...])] AS type [LENGTH n].
 * Returns NULL or the firmware's message. */
static const char *parse_member(bas_vm *vm, stype *sd, int *pc)
{
    int p = *pc;
    const tok *t = &vm->toks[p];
    if (sd->nmem >= MAXMEMBERS)
        return "Too many members in TYPE";
    if (t->k != TK_NAME || t->sub)
        return "Invalid member definition in TYPE";
    smember m;
    memset(&m, 0, sizeof m);
    memcpy(m.name, vm->syms[t->x].name, (size_t)vm->syms[t->x].len + 1);
    p++;
    int64_t count = 1;
    if (vm->toks[p].k == TK_LP) {
        p++;
        while (vm->toks[p].k != TK_RP) {
            const tok *d = &vm->toks[p];
            if (m.ndim >= MAXDIM || d->k != TK_INT || d->v.i <= 0 || d->v.i > 0x7fffffff)
                return "Dimensions";
            m.ub[m.ndim++] = (int32_t)d->v.i;
            count *= d->v.i + 1;
            if (count > ((int64_t)1 << 28))
                return "Not enough memory";
            p++;
            if (vm->toks[p].k == TK_COMMA)
                p++;
            else if (vm->toks[p].k != TK_RP)
                return "Dimensions";
        }
        if (!m.ndim)
            return "Dimensions";
        p++;
    }
    if (!bas_is_kw(&vm->toks[p], KW_AS))
        return "Invalid member definition in TYPE";
    p++;
    t = &vm->toks[p];
    int esize;
    if (bas_is_word(t, W_INTEGER) || bas_is_word(t, W_INT)) {
        m.type = T_INT;
        esize = 8;
        p++;
    } else if (bas_is_word(t, W_FLOAT)) {
        m.type = T_FLT;
        esize = 8;
        p++;
    } else if (bas_is_word(t, W_STRING)) {
        m.type = T_STR;
        m.cap = MAXSTR;
        p++;
        if (bas_is_word(&vm->toks[p], W_LENGTH)) {
            /* the firmware clamps the length into 1..255 here */
            p++;
            int64_t l = vm->toks[p].k == TK_INT ? vm->toks[p].v.i : 0;
            if (vm->toks[p].k == TK_INT)
                p++;
            m.cap = (uint8_t)(l < 1 ? 1 : l > MAXSTR ? MAXSTR : l);
        }
        esize = m.cap + 1;
    } else {
        int ty = bas_type_word(vm, t);
        if (ty < 0)
            return "Unknown type in TYPE definition";
        m.type = T_STRUCT;
        m.stype = (int16_t)ty;
        esize = vm->types[ty].size;
        p++;
    }
    int64_t off = sd->size;
    if (m.type != T_STR)
        off = (off + 7) & ~(int64_t)7;
    if (off + esize * count > ((int64_t)1 << 28))
        return "Not enough memory";
    m.off = (int32_t)off;
    m.count = (int32_t)count;
    m.esize = esize;
    sd->m[sd->nmem++] = m;
    sd->size = (int32_t)(off + esize * count);
    *pc = p;
    return NULL;
}

static int scan_error(bas_vm *vm, int li, const char *msg)
{
    return (int)bas_prerun_error(vm, li, msg);
}

int bas_types_scan(bas_vm *vm)
{
    bas_types_free(vm);
    for (int li = 0; li < vm->nlines; li++) {
        int pc = line_first(vm, li);
        if (!is_type_stmt(vm, pc))
            continue;
        const tok *nm = &vm->toks[pc + 1];
        if (nm->k != TK_NAME || nm->sub || !bas_stmt_end(&vm->toks[pc + 2]))
            return scan_error(vm, li, "Invalid TYPE name");
        const sym *ns = &vm->syms[nm->x];
        if (bas_find_type(vm, ns->name, ns->len) >= 0)
            return scan_error(vm, li, "TYPE already defined");
        if (vm->ntypes >= MAXTYPES)
            return scan_error(vm, li, "Too many structure types");
        if (!vm->types && !(vm->types = calloc(MAXTYPES, sizeof(stype))))
            return BAS_NOMEM;
        stype *sd = &vm->types[vm->ntypes];
        memset(sd, 0, sizeof *sd);
        memcpy(sd->name, ns->name, (size_t)ns->len + 1);
        sd->def_line = li;
        int lj = li + 1, done = 0;
        for (; lj < vm->nlines && !done; lj++) {
            int p = line_first(vm, lj);
            /* [manual] members may share a line, separated by ':' (its
             * TriDef example); the firmware reads one member a line */
            while (vm->toks[p].k != TK_EOL && vm->toks[p].k != TK_END) {
                if (vm->toks[p].k == TK_COLON) {
                    p++;
                    continue;
                }
                if (is_end_type(vm, p)) {
                    if (!sd->nmem)
                        return scan_error(vm, lj, "TYPE has no members");
                    done = 1;
                    break;
                }
                if (is_type_stmt(vm, p) && vm->toks[p + 1].k == TK_NAME)
                    return scan_error(vm, lj, "Nested TYPE not allowed");
                if (vm->toks[p].k == TK_KW)
                    return scan_error(vm, lj, "Invalid statement inside TYPE block");
                const char *err = parse_member(vm, sd, &p);
                if (err)
                    return scan_error(vm, lj, err);
                if (!bas_stmt_end(&vm->toks[p]))
                    return scan_error(vm, lj, "Invalid member definition in TYPE");
            }
        }
        if (!done)
            return scan_error(vm, vm->nlines - 1, "No matching END TYPE");
        /* [manual] the end padding makes the size a multiple of 8 (the
         * firmware pads to the largest member alignment, so a type of
         * strings only is not padded there) */
        sd->size = (sd->size + 7) & ~7;
        vm->ntypes++;
        li = lj - 1;
    }
    /* CHAIN keeps the variables: a structure whose TYPE the new program
     * does not define the same size any more can no longer be used */
    for (int pass = 0; pass < 2; pass++)
        for (var *v = pass ? vm->statics : vm->globals; v; v = v->gnext)
            if (v->type == T_STRUCT && v->stype >= 0 &&
                (v->stype >= vm->ntypes ||
                 (size_t)vm->types[v->stype].size * (size_t)((v->flags & V_ARRAY) ? v->count : 1) != v->bytes))
                v->stype = -1;
    return BAS_OK;
}

/* ---- member paths ---------------------------------------------------------- */

static const smember *find_member(bas_vm *vm, int st, const char *name, int len)
{
    const stype *sd = &vm->types[st];
    for (int i = 0; i < sd->nmem; i++)
        if ((int)strlen(sd->m[i].name) == len && memcmp(sd->m[i].name, name, (size_t)len) == 0)
            return &sd->m[i];
    bas_raise(vm, "Unknown structure member");
}

/* (i [, j ...]) at *pc into member m: the element's byte offset. */
static size_t member_index(bas_vm *vm, const smember *m, int *pc)
{
    int p = *pc + 1;
    int64_t ix[MAXDIM];
    int n = 0;
    if (vm->toks[p].k == TK_RP)
        bas_raise(vm, "Dimensions");
    for (;;) {
        int64_t v = bas_eval_int(vm, &p);
        if (n >= MAXDIM)
            bas_raise(vm, "Dimensions");
        ix[n++] = v;
        if (vm->toks[p].k == TK_COMMA) {
            p++;
            continue;
        }
        if (vm->toks[p].k != TK_RP)
            bas_raise(vm, "No closing bracket");
        break;
    }
    *pc = p + 1;
    if (n != m->ndim)
        bas_raise(vm, "Wrong number of dimensions");
    int64_t lin = 0, mul = 1;
    for (int k = 0; k < n; k++) {
        if (ix[k] < vm->opt_base || ix[k] > m->ub[k])
            bas_raise(vm, "Index out of bounds");
        lin += (ix[k] - vm->opt_base) * mul;
        mul *= m->ub[k] + 1 - vm->opt_base;
    }
    return (size_t)lin * (size_t)m->esize;
}

static int dot_next(const bas_vm *vm, int pc)
{
    return vm->toks[pc].k == TK_CHAR && vm->toks[pc].x == '.' && vm->toks[pc + 1].k == TK_NAME;
}

/* Member path from a structure of TYPE st at ptr: path is the rest of a
 * dotted name token (or NULL: look for ". name" tokens at *pc). */
static void walk(bas_vm *vm, int st, uint8_t *ptr, const char *path, int *pc, var *v, lval *out)
{
    int depth = 0;
    for (;;) {
        if (!path) {
            if (!dot_next(vm, *pc)) {
                out->type = T_STRUCT;
                out->stype = (int16_t)st;
                out->cap = 0;
                out->p = ptr;
                out->v = v;
                return;
            }
            path = vm->syms[vm->toks[*pc + 1].x].name;
            *pc += 2;
        }
        while (path) {
            if (++depth > MAXNEST)
                bas_raisef(vm, "Structure nesting too deep (max %d)", MAXNEST);
            const char *d = strchr(path, '.');
            int len = d ? (int)(d - path) : (int)strlen(path);
            const smember *m = find_member(vm, st, path, len);
            uint8_t *mp = ptr + m->off;
            path = d ? d + 1 : NULL;
            if (m->ndim) {
                if (!path && vm->toks[*pc].k == TK_LP)
                    mp += member_index(vm, m, pc);
                else if (m->type == T_STRUCT && (path || dot_next(vm, *pc)))
                    bas_raise(vm, "Array of nested structures requires index");
                else if (m->type != T_STRUCT)
                    bas_raise(vm, "Array member requires index");
            } else if (!path && vm->toks[*pc].k == TK_LP) {
                bas_raise(vm, "Not an array member");
            }
            if (m->type == T_STRUCT) {
                st = m->stype;
                ptr = mp;
                continue;
            }
            if (path || dot_next(vm, *pc))
                bas_raise(vm, "Not a nested structure");
            out->type = m->type;
            out->cap = m->cap;
            out->p = mp;
            out->v = v;
            out->stype = -1;
            return;
        }
    }
}

void bas_struct_resolve(bas_vm *vm, var *v, const char *path, int *pc, lval *out)
{
    if (v->stype < 0 || v->stype >= vm->ntypes)
        bas_raise(vm, "Invalid structure type");
    uint8_t *ptr = v->data;
    if (v->flags & V_ARRAY) {
        if (path || vm->toks[*pc].k != TK_LP)
            bas_raise(vm, "Array dimensions");
        ptr = bas_element(vm, v, pc);
    } else if (vm->toks[*pc].k == TK_LP && !path) {
        bas_raise(vm, "Array dimensions");
    }
    walk(vm, v->stype, ptr, path, pc, v, out);
}

int bas_struct_ref(bas_vm *vm, int *pc, sref *out)
{
    memset(out, 0, sizeof *out);
    const tok *t = &vm->toks[*pc];
    if (t->k != TK_NAME)
        return 0;
    int p = *pc;
    if (t[1].k == TK_LP && t[2].k == TK_RP) {
        var *v = bas_find_var(vm, t->x);
        if (!v || v->type != T_STRUCT || !(v->flags & V_ARRAY)) {
            if (!v && !vm->syms[t->x].global)
                bas_raise_name(vm, t->x, " is not declared");
            return 0;
        }
        if (v->stype < 0 || v->stype >= vm->ntypes)
            bas_raise(vm, "Invalid structure type");
        out->v = v;
        out->whole = 1;
        out->count = v->count;
        out->stride = (size_t)vm->types[v->stype].size;
        p += 3;
        if (dot_next(vm, p)) {
            walk(vm, v->stype, v->data, NULL, &p, v, &out->lv);
            out->member = 1;
            out->off = (size_t)((uint8_t *)out->lv.p - (uint8_t *)v->data);
        } else {
            out->lv.type = T_STRUCT;
            out->lv.stype = v->stype;
            out->lv.p = v->data;
            out->lv.v = v;
        }
        *pc = p;
        return 1;
    }
    if (!bas_struct_place(vm, &p, &out->lv))
        return 0;
    out->v = out->lv.v;
    out->count = 1;
    out->member = out->lv.type != T_STRUCT;
    out->stride = out->member ? 0 : (size_t)vm->types[out->lv.stype].size;
    *pc = p;
    return 1;
}

int bas_struct_place(bas_vm *vm, int *pc, lval *out)
{
    if (!vm->ntypes)
        return 0;
    const tok *t = &vm->toks[*pc];
    const sym *s = &vm->syms[t->x];
    var *v;
    const char *path = NULL;
    if (s->base >= 0) {
        v = bas_find_var(vm, s->base);
        if (!v || v->type != T_STRUCT) {
            v = bas_find_var(vm, t->x);
            if (!v || v->type != T_STRUCT)
                return 0;
        } else {
            path = s->name + s->dot + 1;
        }
    } else {
        v = bas_find_var(vm, t->x);
        if (!v || v->type != T_STRUCT)
            return 0;
    }
    (*pc)++;
    bas_struct_resolve(vm, v, path, pc, out);
    return 1;
}

/* ---- whole structures ------------------------------------------------------ */

void bas_struct_assign(bas_vm *vm, const lval *dst, int *pc)
{
    const tok *t = &vm->toks[*pc];
    int st = -1;
    const uint8_t *src = NULL;
    if (t->k == TK_NAME) {
        const sym *s = &vm->syms[t->x];
        lval lv;
        if (s->sub >= 0 && vm->subs[s->sub].is_fn && (t->flags & TF_PAREN)) {
            val v;
            if (++vm->depth > MAXDEPTH)
                bas_raise(vm, "Expression too complex");
            bas_call_fn(vm, s->sub, pc, &v);
            vm->depth--;
            if (v.t == T_STRUCT) {
                st = (int)v.i;
                src = v.s;
            }
        } else if (bas_struct_place(vm, pc, &lv) && lv.type == T_STRUCT) {
            st = lv.stype;
            src = lv.p;
        }
    }
    if (!src)
        bas_raise(vm, "Expected a structure value");
    if (st != dst->stype)
        bas_raise(vm, "Structure types must match");
    memmove(dst->p, src, (size_t)vm->types[st].size);
}

/* TYPE met while running: the definition was read at load time, so step
 * over it to the statement after END TYPE. */
int bas_struct_skip_type(bas_vm *vm, int pc)
{
    for (int p = pc + 1; vm->toks[p].k != TK_END; p++) {
        const tok *u = &vm->toks[p];
        int start = u[-1].k == TK_EOL || u[-1].k == TK_COLON;
        if (!start)
            continue;
        if (is_end_type(vm, p))
            return p + 2;
        if (is_type_stmt(vm, p) && vm->toks[p + 1].k == TK_NAME)
            bas_raise(vm, "Nested TYPE not allowed");
    }
    bas_raise(vm, "No matching END TYPE");
}

/* ---- NAME().member as an array argument -------------------------------------- */

int bas_struct_view(bas_vm *vm, int pc, int end, bas_array *out)
{
    if (!vm->ntypes || end < pc + 5 || !dot_next(vm, pc + 3))
        return 0;
    int p = pc;
    sref r;
    if (!bas_struct_ref(vm, &p, &r) || !r.whole || !r.member || p != end)
        return 0;
    if (r.lv.type == T_STRUCT || r.lv.type == T_STR)
        /* the firmware's array parsers take numeric members only (its
         * parsestringarray has no stride): its StandardError 47 */
        bas_raise(vm, "Struct member arrays not supported for this command");
    size_t es = r.lv.type == T_STR ? (size_t)r.lv.cap + 1 : 8;
    struct mview *mv = NULL;
    for (int i = 0; i < vm->nmviews; i++)
        if (vm->mviews[i].v == r.v && vm->mviews[i].off == r.off && vm->mviews[i].es == es)
            mv = &vm->mviews[i]; /* the same member twice: one copy, as in place */
    if (!mv) {
        if (vm->nmviews >= (int)(sizeof vm->mviews / sizeof vm->mviews[0]))
            bas_raise(vm, "Too many structure member arrays");
        mv = &vm->mviews[vm->nmviews];
        mv->v = r.v;
        mv->off = r.off;
        mv->stride = r.stride;
        mv->es = es;
        mv->count = r.count;
        mv->tmp = bas_alloc(vm, es * (size_t)r.count);
        const uint8_t *src = (const uint8_t *)r.v->data + r.off;
        for (int i = 0; i < r.count; i++)
            memcpy(mv->tmp + (size_t)i * es, src + (size_t)i * r.stride, es);
        vm->nmviews++;
    }
    memset(out, 0, sizeof *out);
    out->type = r.lv.type == T_INT ? BAS_INTEGER : r.lv.type == T_FLT ? BAS_FLOAT : BAS_STRING;
    out->name = vm->syms[r.v->sym].name;
    out->ndim = 1;
    out->dim[0] = r.count;
    out->base = vm->opt_base;
    out->count = (size_t)r.count;
    if (r.lv.type == T_INT)
        out->ints = (int64_t *)(void *)mv->tmp;
    else if (r.lv.type == T_FLT)
        out->floats = (double *)(void *)mv->tmp;
    else {
        out->strings = mv->tmp;
        out->stride = es;
    }
    return 1;
}

void bas_struct_views_done(bas_vm *vm, int base)
{
    for (int k = base; k < vm->nmviews; k++) {
        const struct mview *mv = &vm->mviews[k];
        uint8_t *dst = (uint8_t *)mv->v->data + mv->off;
        for (int i = 0; i < mv->count; i++)
            memcpy(dst + (size_t)i * mv->stride, mv->tmp + (size_t)i * mv->es, mv->es);
    }
    vm->nmviews = base;
}
