/* load.c - bas_load: splits program text into lines the way the firmware's
 * loader does (printable 7-bit ASCII, tabs to even columns, optional line
 * continuation, block comments), finds line numbers and labels, tokenises
 * each line and runs the pre-run scan (SUB/FUNCTION table, DATA list). */
#include "bas_int.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void reset_program(bas_vm *vm)
{
    vm->ntoks = vm->nlines = 0;
    vm->ntext = vm->nstrpool = 0;
    vm->ndatas = 0;
    vm->lib_end = vm->lib_datas = 0;
    for (int i = 0; i < vm->nsubs; i++)
        free(vm->subs[i].params);
    vm->nsubs = 0;
    bas_types_free(vm);
    for (int i = 0; i < vm->nsyms; i++) {
        vm->syms[i].sub = -1;
        vm->syms[i].label = -1;
    }
    vm->loaded = 0;
    vm->cont_pc = -1; /* a new program cannot be continued */
    vm->lasterr[0] = 0;
    vm->lasterr_line = 0;
}

/* growth is refused while an EVAL line is tokenised (bas_vm.frozen) */
static int grow(const bas_vm *vm, void **p, int32_t *cap, int32_t need, size_t elem)
{
    if (need <= *cap)
        return 0;
    if (vm->frozen)
        return -1;
    int32_t c = *cap ? *cap : 256;
    while (c < need)
        c *= 2;
    void *n = realloc(*p, (size_t)c * elem);
    if (!n)
        return -1;
    *p = n;
    *cap = c;
    return 0;
}

/* Pre-run error: the firmware prints "[N] line" then "Error: msg" (no space
 * before the colon on this path). [compat] the firmware's N is one lower on
 * this path (unverified, spec 15.2 #31); we print the true line number. */
bas_status bas_prerun_error(bas_vm *vm, int li, const char *msg)
{
    char buf[400];
    const line *L = &vm->lines[li];
    char no[16];
    if (L->src_no >= 0)
        snprintf(no, sizeof no, "%d", (int)L->src_no);
    else
        strcpy(no, "LIBRARY");
    int n = snprintf(buf, sizeof buf, "[%s] %.*s\nError: %s\n", no,
                     (int)L->text_len, vm->text + L->text, msg);
    if (vm->host.err)
        vm->host.err(vm->host.ctx, buf, (size_t)(n < (int)sizeof buf ? n : (int)sizeof buf - 1));
    snprintf(vm->lasterr, sizeof vm->lasterr, "%s", msg);
    vm->lasterr_line = L->src_no > 0 ? L->src_no : 0;
    return BAS_ERROR;
}

/* Copy one physical line into buf the way the loader sees it (printable
 * ASCII, tabs to even columns); returns the cleaned length, which may
 * exceed cap (the line is too long). Also used for lines typed at the
 * prompt (immediate.c). */
int bas_clean_line(const char *s, size_t n, char *buf, int cap)
{
    int o = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c == '\t') {
            do {
                if (o < cap)
                    buf[o] = ' ';
                o++;
            } while (o & 1);
        } else if (c >= 32 && c < 127) {
            if (o < cap)
                buf[o] = (char)c;
            o++;
        }
    }
    return o;
}

/* 1 + the column of the two-character marker m when it opens line s as a
   command (alone or followed by a space), else 0 */
static int comment_marker(const char *s, int n, const char *m)
{
    int i = 0;
    while (i < n && s[i] == ' ')
        i++;
    int d = i; /* an old-style line number may come first, as the firmware tokenises it */
    while (d < n && s[d] >= '0' && s[d] <= '9')
        d++;
    if (d > i && d < n && s[d] == ' ') {
        i = d;
        while (i < n && s[i] == ' ')
            i++;
    }
    if (i + 1 < n && s[i] == m[0] && s[i + 1] == m[1] && (i + 2 == n || s[i + 2] == ' '))
        return i + 1;
    return 0;
}

/* Append a line record and its text (n bytes); -1 when out of memory. */
int bas_add_line(bas_vm *vm, int src_no, const char *s, int n)
{
    if (grow(vm, (void **)&vm->lines, &vm->caplines, vm->nlines + 1, sizeof(line)))
        return -1;
    if (vm->ntext + (size_t)n + 1 > vm->captext) {
        if (vm->frozen)
            return -1;
        size_t c = vm->captext ? vm->captext * 2 : 8192;
        while (c < vm->ntext + (size_t)n + 1)
            c *= 2;
        char *t = realloc(vm->text, c);
        if (!t)
            return -1;
        vm->text = t;
        vm->captext = c;
    }
    line *L = &vm->lines[vm->nlines++];
    L->src_no = src_no;
    L->text = (int32_t)vm->ntext;
    L->text_len = n;
    L->first = vm->ntoks;
    L->number = 0;
    memcpy(vm->text + vm->ntext, s, (size_t)n);
    vm->ntext += (size_t)n;
    vm->text[vm->ntext++] = 0;
    return 0;
}

/* A line number and/or a label at the start of the line; returns the offset
 * where statements begin. */
static int line_head(bas_vm *vm, int li, const char *s, int n, int *bad)
{
    int i = 0;
    while (i < n && s[i] == ' ')
        i++;
    if (i < n && isdigit((unsigned char)s[i])) {
        int j = i;
        int64_t v = 0;
        while (j < n && isdigit((unsigned char)s[j])) {
            if (v < 1000000)
                v = v * 10 + (s[j] - '0');
            j++;
        }
        if (j == n || s[j] == ' ' || s[j] == '\'' || s[j] == ':') {
            if (v < 1 || v > MAXLINENO)
                *bad = 1;
            vm->lines[li].number = (int32_t)v;
            i = j;
            while (i < n && s[i] == ' ')
                i++;
        }
    }
    if (i < n && (isalpha((unsigned char)s[i]) || s[i] == '_')) {
        int j = i;
        char w[MAXNAME + 1];
        while (j < n && (isalnum((unsigned char)s[j]) || s[j] == '_' || s[j] == '.'))
            j++;
        if (j < n && s[j] == ':' && j - i <= MAXNAME) {
            for (int k = 0; k < j - i; k++)
                w[k] = (char)toupper((unsigned char)s[i + k]);
            int is_kw = 0;
            for (int k = 1; k < KW_COUNT; k++)
                if ((int)strlen(bas_kw_names[k]) == j - i &&
                    memcmp(bas_kw_names[k], w, j - i) == 0)
                    is_kw = 1;
            if (!is_kw) {
                int sy = bas_intern(vm, w, j - i);
                if (sy < 0)
                    return -1;
                if (vm->syms[sy].label < 0)
                    vm->syms[sy].label = li;
                i = j + 1;
            }
        }
    }
    return i;
}

static int register_subs(bas_vm *vm)
{
    for (int li = 0; li < vm->nlines; li++) {
        int pc = vm->lines[li].first;
        tok *t = &vm->toks[pc];
        if (!(bas_is_kw(t, KW_SUB) || bas_is_kw(t, KW_FUNCTION)))
            continue;
        int is_fn = t->x == KW_FUNCTION;
        tok *nm = &vm->toks[pc + 1];
        if (nm->k != TK_NAME)
            return bas_prerun_error(vm, li, "Invalid syntax");
        sym *sy = &vm->syms[nm->x];
        if (sy->sub >= 0)
            return bas_prerun_error(vm, li, "Duplicate name");
        if (grow(vm, (void **)&vm->subs, &vm->capsubs, vm->nsubs + 1, sizeof(sub)))
            return BAS_NOMEM;
        if (vm->nsubs >= 512)
            return bas_prerun_error(vm, li, "Too many subroutines and functions");
        sub *s = &vm->subs[vm->nsubs];
        memset(s, 0, sizeof *s);
        s->sym = nm->x;
        s->is_fn = (uint8_t)is_fn;
        s->suffix = nm->sub;
        s->type = nm->sub;
        s->def_pc = pc;
        s->nparams = -1;
        int endkw = is_fn ? KW_ENDFUNCTION : KW_ENDSUB;
        int found = -1;
        int hdr = bas_skip_stmt(vm, pc);
        if (vm->toks[hdr].k == TK_COLON) {
            /* a one-line definition, SUB f(): ... : END SUB (the body is
             * the statements after the header) */
            s->body_pc = hdr + 1;
            for (int q = hdr + 1; vm->toks[q].k != TK_EOL; q++)
                if (vm->toks[q].k == TK_KW && vm->toks[q].x == endkw &&
                    vm->toks[q - 1].k == TK_COLON) {
                    found = q;
                    break;
                }
        } else {
            s->body_pc = hdr + 1;
        }
        /* find the END line; a nested definition is an error */
        for (int lj = li + 1; lj < vm->nlines && found < 0; lj++) {
            for (int q = vm->lines[lj].first; vm->toks[q].k != TK_EOL; q++) {
                tok *u = &vm->toks[q];
                int st = q == vm->lines[lj].first || vm->toks[q - 1].k == TK_COLON;
                if (!st || u->k != TK_KW)
                    continue;
                if ((u->x == KW_SUB || u->x == KW_FUNCTION) && q == vm->lines[lj].first)
                    return bas_prerun_error(vm, li, "No matching END declaration");
                if (u->x == endkw) {
                    found = q;
                    break;
                }
            }
        }
        if (found < 0)
            return bas_prerun_error(vm, li, "No matching END declaration");
        s->end_pc = found;
        s->after_pc = bas_skip_stmt(vm, found);
        sy->sub = vm->nsubs++;
    }
    return BAS_OK;
}

static int collect_data(bas_vm *vm)
{
    for (int pc = 0; pc < vm->ntoks; pc++) {
        tok *t = &vm->toks[pc];
        if (!bas_is_kw(t, KW_DATA))
            continue;
        int k = pc ? vm->toks[pc - 1].k : TK_EOL;
        if (k != TK_EOL && k != TK_COLON)
            continue;
        if (grow(vm, (void **)&vm->datas, &vm->capdatas, vm->ndatas + 1, sizeof(int32_t)))
            return -1;
        vm->datas[vm->ndatas++] = pc;
    }
    return 0;
}

/* If s[*i..n) starts with word (any case) and a blank or the line's end
 * follows, move *i past it and the blanks after it. */
static int scan_word(const char *s, size_t n, size_t *i, const char *word)
{
    size_t k = 0, w = strlen(word);
    while (k < w && *i + k < n && toupper((unsigned char)s[*i + k]) == word[k])
        k++;
    if (k < w)
        return 0;
    size_t j = *i + k;
    if (j < n && s[j] != ' ' && s[j] != '\t' && s[j] != ':' && s[j] != '\'' && s[j] != '\r')
        return 0;
    while (j < n && (s[j] == ' ' || s[j] == '\t'))
        j++;
    *i = j;
    return 1;
}

/* OPTION CONTINUATION LINES ON|ENABLE|OFF|DISABLE written at the start of
 * a line of the program: the firmware keeps the option in flash and joins
 * lines when the program is saved, so a program that sets it is always
 * read with it. The last such line decides; -1 if there is none. */
static int program_continuation(const char *src, size_t len)
{
    int found = -1;
    size_t i = 0;
    while (i < len) {
        size_t j = i;
        while (j < len && src[j] != '\n')
            j++;
        size_t k = i;
        while (k < j && (src[k] == ' ' || src[k] == '\t'))
            k++;
        while (k < j && src[k] >= '0' && src[k] <= '9')
            k++;
        while (k < j && (src[k] == ' ' || src[k] == '\t'))
            k++;
        if (scan_word(src, j, &k, "OPTION") && scan_word(src, j, &k, "CONTINUATION") &&
            scan_word(src, j, &k, "LINES")) {
            size_t m = k;
            if (scan_word(src, j, &m, "ON") || (m = k, scan_word(src, j, &m, "ENABLE")))
                found = 1;
            else if ((m = k, scan_word(src, j, &m, "OFF")) || (m = k, scan_word(src, j, &m, "DISABLE")))
                found = 0;
        }
        i = j < len ? j + 1 : len;
    }
    return found;
}

/* The lines of src (len bytes) appended to the program; lib: they are the
 * library's (src_no -1, reported as [LIBRARY]). */
static bas_status load_lines(bas_vm *vm, const char *src, size_t len, int cont, int lib,
                             int trace_log)
{
    char buf[MAXLINE + 2];
    char *joined = NULL;
    size_t jlen = 0, jcap = 0;
    int src_no = 0, in_comment = 0;
    int comment_tok = -1; /* the TK_BAD of an open multi-line comment until it closes */
    bas_font_block fb = {0}; /* an open DEFINEFONT block */
    size_t i = 0;
    bas_status st = BAS_OK;
    while (i < len) {
        size_t j = i;
        while (j < len && src[j] != '\n')
            j++;
        size_t e = j;
        if (e > i && src[e - 1] == '\r')
            e--;
        src_no++;
        int first_no = lib ? -1 : src_no;
        const char *ls = src + i;
        size_t ln = e - i;
        i = j < len ? j + 1 : len;
        /* continuation: " _" at the end joins the next physical line */
        if (cont) {
            while (ln >= 2 && ls[ln - 1] == '_' && ls[ln - 2] == ' ' && i < len) {
                if (jlen + ln > jcap) {
                    jcap = (jlen + ln) * 2 + 256;
                    char *nj = realloc(joined, jcap);
                    if (!nj) {
                        free(joined);
                        return BAS_NOMEM;
                    }
                    joined = nj;
                }
                memcpy(joined + jlen, ls, ln - 2);
                jlen += ln - 2;
                j = i;
                while (j < len && src[j] != '\n')
                    j++;
                e = j;
                if (e > i && src[e - 1] == '\r')
                    e--;
                ls = src + i;
                ln = e - i;
                i = j < len ? j + 1 : len;
            }
            if (jlen) {
                if (jlen + ln > jcap) {
                    jcap = jlen + ln + 256;
                    char *nj = realloc(joined, jcap);
                    if (!nj) {
                        free(joined);
                        return BAS_NOMEM;
                    }
                    joined = nj;
                }
                memcpy(joined + jlen, ls, ln);
                ls = joined;
                ln += jlen;
                jlen = 0;
            }
        }
        int n = bas_clean_line(ls, ln, buf, MAXLINE + 1);
        int too_long = n > MAXLINE;
        if (too_long)
            n = MAXLINE;
        if (bas_add_line(vm, first_no, buf, n)) {
            st = BAS_NOMEM;
            break;
        }
        int li = vm->nlines - 1;
        if (too_long) {
            st = bas_prerun_error(vm, li, "Line is too long");
            break;
        }
        int bad = 0, at;
        if (fb.active) { /* a DEFINEFONT block's data: never run */
            if (bas_font_data(vm, li, buf, n, &fb)) {
                st = BAS_ERROR;
                break;
            }
            n = 0;
        } else if (in_comment) {
            if (comment_marker(buf, n, "*/")) {
                in_comment = 0;
                vm->toks[comment_tok].k = TK_COLON; /* closed: the opening line is empty */
            }
            n = 0;
        } else if ((at = comment_marker(buf, n, "/*")) > 0) {
            in_comment = 1;
            n = at - 1; /* keep a line number before the marker */
            bad = BADTOK_NO_END;
            comment_tok = vm->ntoks;
        }
        int h = n ? line_head(vm, li, buf, n, &bad) : 0;
        if (h < 0) {
            st = BAS_NOMEM;
            break;
        }
        if (n && !bad) {
            int fr = bas_font_start(vm, li, buf + h, n - h, &fb);
            if (fr < 0) {
                st = BAS_ERROR;
                break;
            }
            if (fr > 0)
                n = h; /* skipped when the program runs */
        }
        if (bad) {
            /* the statement fails when it runs, like other lexical errors */
            tok *t = NULL;
            if (vm->ntoks < vm->captoks || !grow(vm, (void **)&vm->toks, &vm->captoks, vm->ntoks + 1, sizeof(tok)))
                t = &vm->toks[vm->ntoks++];
            if (!t) {
                st = BAS_NOMEM;
                break;
            }
            memset(t, 0, sizeof *t);
            t->k = TK_BAD;
            t->x = bad == BADTOK_NO_END ? BADTOK_NO_END : BADTOK_LINENO;
        }
        /* tokens refer to columns of the whole line */
        int t0 = vm->ntoks;
        if (bas_lex_line(vm, buf + h, n - h, 1)) {
            st = BAS_NOMEM;
            break;
        }
        for (int k = t0; k < vm->ntoks; k++)
            vm->toks[k].col = (uint16_t)(vm->toks[k].col + h);
        if (trace_log)
            vm->toks[vm->lines[li].first].flags |= TF_LSTART;
    }
    free(joined);
    if (st != BAS_OK)
        free(fb.data);
    else if (bas_font_end_of_program(vm, &fb))
        st = BAS_ERROR;
    return st;
}

bas_status bas_load(bas_vm *vm, const char *src, size_t len, const char *name)
{
    (void)name;
    vm->load_gen++;
    bas_fonts_clear(vm);
    reset_program(vm);
    const int trace_log = bas_trace_forget(vm, src, len);
    bas_status st = BAS_OK;
    /* the library's lines first: its code outside SUBs runs before the
     * program's, and its SUBs, FUNCTIONs and labels are the program's */
    if (vm->lib && !vm->lib_off && (st = load_lines(vm, vm->lib, vm->lib_len, 0, 1, trace_log)) != BAS_OK)
        return st;
    vm->lib_end = vm->ntoks;
    int in_prog = program_continuation(src, len);
    const int cont = in_prog >= 0 ? in_prog : vm->opt_continuation;
    if ((st = load_lines(vm, src, len, cont, 0, trace_log)) != BAS_OK)
        return st;
    if (grow(vm, (void **)&vm->toks, &vm->captoks, vm->ntoks + 1, sizeof(tok)))
        return BAS_NOMEM;
    memset(&vm->toks[vm->ntoks], 0, sizeof(tok));
    vm->toks[vm->ntoks].k = TK_END;
    vm->ntoks++;
    if ((st = register_subs(vm)) != BAS_OK)
        return st;
    if ((st = bas_types_scan(vm)) != BAS_OK)
        return st;
    if (collect_data(vm))
        return BAS_NOMEM;
    vm->lib_datas = 0;
    while (vm->lib_datas < vm->ndatas && vm->datas[vm->lib_datas] < vm->lib_end)
        vm->lib_datas++;
    vm->data_idx = vm->lib_datas;
    vm->loaded = 1;
    vm->tmp_depth = 0;
    bas_fonts_publish(vm);
    return bas_eval_reserve(vm) ? BAS_NOMEM : BAS_OK;
}

int bas_set_library(bas_vm *vm, const char *src, size_t len)
{
    char *copy = NULL;
    if (src && len) {
        copy = malloc(len);
        if (!copy)
            return -1;
        memcpy(copy, src, len);
    }
    free(vm->lib);
    vm->lib = copy;
    vm->lib_len = copy ? len : 0;
    return 0;
}

void bas_use_library(bas_vm *vm, int on)
{
    vm->lib_off = !on;
}
