/* lex.c - turns one processed program line into tokens, once, at load time:
 * keywords and built-in functions to ids, numbers to values, names to
 * interned symbols. The only code that reads program characters. */
#include "bas_int.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

const char *const bas_kw_names[KW_COUNT] = {
    [KW_NONE] = "", [KW_PRINT] = "PRINT", [KW_LET] = "LET",
    [KW_DIM] = "DIM", [KW_LOCAL] = "LOCAL", [KW_STATIC] = "STATIC",
    [KW_CONST] = "CONST", [KW_ERASE] = "ERASE", [KW_OPTION] = "OPTION",
    [KW_IF] = "IF", [KW_ELSEIF] = "ELSEIF", [KW_ELSE] = "ELSE",
    [KW_ENDIF] = "ENDIF", [KW_DO] = "DO", [KW_LOOP] = "LOOP",
    [KW_EXITDO] = "EXIT DO", [KW_EXITFOR] = "EXIT FOR",
    [KW_EXITSUB] = "EXIT SUB", [KW_EXITFUNCTION] = "EXIT FUNCTION",
    [KW_CONTINUEDO] = "CONTINUE DO", [KW_CONTINUEFOR] = "CONTINUE FOR",
    [KW_FOR] = "FOR", [KW_NEXT] = "NEXT", [KW_SELECT] = "SELECT",
    [KW_CASE] = "CASE", [KW_CASEELSE] = "CASE ELSE",
    [KW_ENDSELECT] = "END SELECT", [KW_GOTO] = "GOTO", [KW_GOSUB] = "GOSUB",
    [KW_RETURN] = "RETURN", [KW_ON] = "ON", [KW_SUB] = "SUB",
    [KW_ENDSUB] = "END SUB", [KW_FUNCTION] = "FUNCTION",
    [KW_ENDFUNCTION] = "END FUNCTION", [KW_CALL] = "CALL", [KW_END] = "END",
    [KW_INC] = "INC", [KW_DATA] = "DATA", [KW_READ] = "READ",
    [KW_RESTORE] = "RESTORE", [KW_RANDOMIZE] = "RANDOMIZE",
    [KW_PAUSE] = "PAUSE", [KW_ERROR] = "ERROR", [KW_REM] = "REM",
    [KW_EXIT] = "EXIT", [KW_CONTINUE] = "CONTINUE", [KW_WHILE] = "WHILE",
    [KW_UNTIL] = "UNTIL", [KW_INPUT] = "INPUT", [KW_LINEINPUT] = "LINE INPUT",
    [KW_REDIM] = "REDIM", [KW_SETTICK] = "SETTICK", [KW_IRETURN] = "IRETURN",
    [KW_THEN] = "THEN", [KW_TO] = "TO",
    [KW_STEP] = "STEP", [KW_AS] = "AS",
};

/* Names as written in programs; '(' marks a function that needs brackets. */
const char *const bas_fn_names[FN_COUNT] = {
    [FN_ABS] = "ABS(", [FN_INT] = "INT(", [FN_FIX] = "FIX(",
    [FN_CINT] = "CINT(", [FN_SGN] = "SGN(", [FN_SQR] = "SQR(",
    [FN_SIN] = "SIN(", [FN_COS] = "COS(", [FN_TAN] = "TAN(",
    [FN_ATN] = "ATN(", [FN_ATAN2] = "ATAN2(", [FN_ASIN] = "ASIN(",
    [FN_ACOS] = "ACOS(", [FN_RAD] = "RAD(", [FN_DEG] = "DEG(",
    [FN_PI] = "PI", [FN_EXP] = "EXP(", [FN_LOG] = "LOG(", [FN_RND] = "RND",
    [FN_MAX] = "MAX(", [FN_MIN] = "MIN(", [FN_CHOICE] = "CHOICE(",
    [FN_BOUND] = "BOUND(", [FN_LEN] = "LEN(", [FN_LEFT] = "LEFT$(",
    [FN_RIGHT] = "RIGHT$(", [FN_MID] = "MID$(", [FN_INSTR] = "INSTR(",
    [FN_UCASE] = "UCASE$(", [FN_LCASE] = "LCASE$(", [FN_VAL] = "VAL(",
    [FN_STR] = "STR$(", [FN_CHR] = "CHR$(", [FN_ASC] = "ASC(",
    [FN_HEX] = "HEX$(", [FN_OCT] = "OCT$(", [FN_BIN] = "BIN$(",
    [FN_SPACE] = "SPACE$(", [FN_STRING] = "STRING$(",
    [FN_FORMAT] = "FORMAT$(", [FN_TAB] = "TAB(", [FN_TIMER] = "TIMER",
    [FN_DATE] = "DATE$", [FN_TIME] = "TIME$", [FN_POS] = "POS", [FN_ERRNO] = "MM.ERRNO",
    [FN_ERRMSG] = "MM.ERRMSG$",
};

static const char *const word_names[W_COUNT] = {
    "INTEGER", "FLOAT", "STRING", "LENGTH", "BYVAL", "BYREF", "IS",
    "NOEND", "SKIP", "ABORT", "IGNORE", "CLEAR", "EXPLICIT", "DEFAULT",
    "BASE", "ANGLE", "DEGREES", "RADIANS", "NONE", "ESCAPE",
    "CONTINUATION", "LINES", "ON", "OFF", "ENABLE", "DISABLE", "SAVE",
    "CONSOLE", "BOTH", "SERIAL", "SCREEN", "PRESERVE", "TYPE", "INT", "BREAK",
};

static unsigned hash_name(const char *s, int n)
{
    unsigned h = 2166136261u;
    for (int i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h & 1023u;
}

int bas_find_sym(const bas_vm *vm, const char *name, int len)
{
    for (int i = vm->hash[hash_name(name, len)]; i >= 0;
         i = vm->syms[i].hnext)
        if (vm->syms[i].len == len && memcmp(vm->syms[i].name, name, len) == 0)
            return i;
    return -1;
}

/* name must already be upper case and at most MAXNAME long. */
int bas_intern(bas_vm *vm, const char *name, int len)
{
    int i = bas_find_sym(vm, name, len);
    if (i >= 0)
        return i;
    /* a dotted name knows its first part, so member access p.x finds the
     * structure p without a string search at run time */
    const char *d = memchr(name, '.', (size_t)len);
    int base = -1;
    if (d && d > name && (base = bas_intern(vm, name, (int)(d - name))) < 0)
        return -1;
    if (vm->nsyms == vm->capsyms) {
        if (vm->frozen || vm->susp_depth)
            return -1; /* kept C frames may point into the table */
        int cap = vm->capsyms ? vm->capsyms * 2 : 256;
        sym *n = realloc(vm->syms, (size_t)cap * sizeof *n);
        if (!n)
            return -1;
        vm->syms = n;
        vm->capsyms = cap;
    }
    sym *s = &vm->syms[vm->nsyms];
    memset(s, 0, sizeof *s);
    memcpy(s->name, name, len);
    s->name[len] = 0;
    s->len = (uint8_t)len;
    s->sub = s->label = s->ext_cmd = s->ext_fn = s->statics = -1;
    s->base = base;
    s->dot = (uint8_t)(base >= 0 ? d - name : 0);
    unsigned h = hash_name(name, len);
    s->hnext = vm->hash[h];
    vm->hash[h] = vm->nsyms;
    return vm->nsyms++;
}

int bas_intern_words(bas_vm *vm)
{
    for (int i = 0; i < W_COUNT; i++)
        if (bas_intern(vm, word_names[i], (int)strlen(word_names[i])) != i)
            return -1;
    return 0;
}

static int find_kw(const char *w, int n)
{
    for (int k = 1; k < KW_COUNT; k++)
        if ((int)strlen(bas_kw_names[k]) == n &&
            memcmp(bas_kw_names[k], w, n) == 0)
            return k;
    /* CAT s$, n$ is the firmware's other name for INC (the same cmd_inc) */
    if (n == 3 && memcmp(w, "CAT", 3) == 0)
        return KW_INC;
    return 0;
}

/* w includes any suffix; returns the FN_ id and whether it needs '('. */
static int find_fn(const char *w, int n, int *paren)
{
    for (int f = 0; f < FN_COUNT; f++) {
        const char *s = bas_fn_names[f];
        int l = (int)strlen(s);
        int p = s[l - 1] == '(';
        if (p)
            l--;
        if (l == n && memcmp(s, w, n) == 0) {
            *paren = p;
            return f;
        }
    }
    return -1;
}

/* Commands that only ever start a statement: anywhere else the word is a
 * name, as the firmware tokenises commands only at a statement's start. */
static int stmt_only(int kw)
{
    switch (kw) {
    case KW_DATA: case KW_READ: case KW_RANDOMIZE:
    case KW_DIM: case KW_LOCAL: case KW_STATIC: case KW_CONST: case KW_LET:
    case KW_INC: case KW_PAUSE: case KW_RETURN: case KW_IRETURN: case KW_ERASE:
    case KW_REDIM: case KW_SETTICK: case KW_LOOP: case KW_NEXT:
        return 1;
    default:
        return 0;
    }
}

static int name_char(int c)
{
    return isalnum(c) || c == '_' || c == '.';
}

static tok *push(bas_vm *vm, int k, int col, int len)
{
    if (vm->ntoks == vm->captoks) {
        if (vm->frozen)
            return NULL;
        int cap = vm->captoks ? vm->captoks * 2 : 4096;
        tok *n = realloc(vm->toks, (size_t)cap * sizeof *n);
        if (!n)
            return NULL;
        vm->toks = n;
        vm->captoks = cap;
    }
    tok *t = &vm->toks[vm->ntoks++];
    memset(t, 0, sizeof *t);
    t->k = (uint8_t)k;
    t->col = (uint16_t)col;
    t->len = (uint16_t)len;
    return t;
}

static int add_string(bas_vm *vm, const char *s, int n)
{
    if (n == 0)
        return (int)vm->nstrpool;
    if (vm->nstrpool + (size_t)n > vm->capstrpool) {
        if (vm->frozen)
            return -1;
        size_t cap = vm->capstrpool ? vm->capstrpool * 2 : 4096;
        while (cap < vm->nstrpool + (size_t)n)
            cap *= 2;
        uint8_t *p = realloc(vm->strpool, cap);
        if (!p)
            return -1;
        vm->strpool = p;
        vm->capstrpool = cap;
    }
    memcpy(vm->strpool + vm->nstrpool, s, n);
    int off = (int)vm->nstrpool;
    vm->nstrpool += (size_t)n;
    return off;
}

/* Read an upper-cased word at s[i]; returns its length (without suffix). */
static int read_word(const char *s, int n, int i, char *w)
{
    int l = 0;
    while (i + l < n && name_char((unsigned char)s[i + l])) {
        if (l < 64)
            w[l] = (char)toupper((unsigned char)s[i + l]);
        l++;
    }
    return l;
}

static int skip_sp(const char *s, int n, int i)
{
    while (i < n && s[i] == ' ')
        i++;
    return i;
}

/* If the word after position i (after spaces) is `word`, return the index
 * just past it, else -1. */
static int next_word_is(const char *s, int n, int i, const char *word)
{
    int j = skip_sp(s, n, i);
    if (j == i)
        return -1; /* multi-word keywords need a space */
    char w[65];
    int l = read_word(s, n, j, w);
    if (l == (int)strlen(word) && l <= 64 && memcmp(w, word, l) == 0 &&
        !(j + l < n && (s[j + l] == '$' || s[j + l] == '%' || s[j + l] == '!')))
        return j + l;
    return -1;
}

static int lex_number(bas_vm *vm, const char *s, int n, int i)
{
    int j = i, isf = 0;
    while (j < n && isdigit((unsigned char)s[j]))
        j++;
    if (j < n && s[j] == '.') {
        isf = 1;
        j++;
        while (j < n && isdigit((unsigned char)s[j]))
            j++;
    }
    if (j < n && (s[j] == 'e' || s[j] == 'E')) {
        int k = j + 1;
        if (k < n && (s[k] == '+' || s[k] == '-'))
            k++;
        if (k < n && isdigit((unsigned char)s[k])) {
            isf = 1;
            j = k;
            while (j < n && isdigit((unsigned char)s[j]))
                j++;
        }
    }
    tok *t = push(vm, isf ? TK_FLT : TK_INT, i, j - i);
    if (!t)
        return -1;
    if (isf) {
        char buf[300];
        int l = j - i < 299 ? j - i : 299;
        memcpy(buf, s + i, l);
        buf[l] = 0;
        t->v.f = strtod(buf, NULL);
    } else {
        /* [compat] no overflow check on long literals: digits wrap */
        uint64_t u = 0;
        for (int k = i; k < j; k++)
            u = u * 10u + (uint64_t)(s[k] - '0');
        t->v.i = (int64_t)u;
    }
    return j;
}

const char *bas_badtok_text(int x)
{
    switch (x) {
    case BADTOK_NAME_LONG:
        return "Variable name too long";
    case BADTOK_TYPE_PREFIX:
        return "Type prefix";
    case BADTOK_NO_END:
        return "No matching END declaration";
    default:
        return "Line number";
    }
}

static int lex_radix(bas_vm *vm, const char *s, int n, int i)
{
    int c = i + 1 < n ? toupper((unsigned char)s[i + 1]) : 0;
    int shift = c == 'H' ? 4 : c == 'O' ? 3 : c == 'B' ? 1 : 0;
    if (!shift) {
        tok *t = push(vm, TK_BAD, i, 1);
        if (!t)
            return -1;
        t->x = BADTOK_TYPE_PREFIX;
        return i + 1;
    }
    int j = i + 2;
    uint64_t u = 0;
    for (;; j++) {
        int d = j < n ? toupper((unsigned char)s[j]) : -1;
        int v = d >= '0' && d <= '9' ? d - '0' : d >= 'A' && d <= 'F' ? d - 'A' + 10 : 99;
        if (v >= (1 << shift))
            break;
        u = (u << shift) | (uint64_t)v;
    }
    tok *t = push(vm, TK_INT, i, j - i);
    if (!t)
        return -1;
    t->v.i = (int64_t)u;
    return j;
}

static const struct {
    const char *s;
    int op;
} ops2[] = {{"<=", OP_LE}, {">=", OP_GE}, {"=<", OP_LE}, {"=>", OP_GE},
            {"<>", OP_NE}, {"<<", OP_SHL}, {">>", OP_SHR}};

/* Tokenise one line (its processed text s[0..n)) and append an EOL.
 * Returns 0, or -1 when out of memory. first_stmt: the caller already
 * removed a line number / label. */
int bas_lex_line(bas_vm *vm, const char *s, int n, int first_stmt)
{
    int i = 0, start = first_stmt;
    while (i < n) {
        int c = (unsigned char)s[i];
        if (c == ' ') {
            i++;
            continue;
        }
        if (c == '\'')
            break;
        int was_start = start;
        start = 0;
        if (c == '"') {
            int j = i + 1;
            while (j < n && s[j] != '"')
                j++;
            int off = add_string(vm, s + i + 1, j - i - 1);
            tok *t = off < 0 ? NULL : push(vm, TK_STR, i, (j < n ? j + 1 : j) - i);
            if (!t)
                return -1;
            t->x = off;
            t->v.j[0] = j - i - 1;
            i = j < n ? j + 1 : j;
            continue;
        }
        if (isdigit(c) || (c == '.' && i + 1 < n && isdigit((unsigned char)s[i + 1]))) {
            if ((i = lex_number(vm, s, n, i)) < 0)
                return -1;
            continue;
        }
        if (c == '&') {
            if ((i = lex_radix(vm, s, n, i)) < 0)
                return -1;
            continue;
        }
        if (isalpha(c) || c == '_') {
            char w[80];
            int l = read_word(s, n, i, w);
            int j = i + l;
            int suffix = 0;
            if (j < n && (s[j] == '$' || s[j] == '%' || s[j] == '!')) {
                suffix = s[j] == '$' ? T_STR : s[j] == '%' ? T_INT : T_FLT;
                if (l < 64)
                    w[l] = s[j];
                j++;
            }
            int wl = l < 64 ? l : 64;
            int paren = 0;
            int fn = find_fn(w, suffix ? wl + 1 : wl, &paren);
            if (fn >= 0) {
                int k = skip_sp(s, n, j);
                tok *t;
                if (paren && (k >= n || s[k] != '('))
                    goto plain_name; /* "sin" without '(' is a name */
                if (!(t = push(vm, TK_FN, i, j - i)))
                    return -1;
                t->x = fn;
                if (k < n && s[k] == '(' && (paren || fn == FN_RND)) {
                    t->flags |= TF_PAREN;
                    j = k + 1;
                    t->len = (uint16_t)(j - i);
                }
                i = j;
                continue;
            }
            if (!suffix) {
                int kw = find_kw(w, wl);
                int op = -1;
                if (kw == KW_NONE && wl <= 3) {
                    if (wl == 3 && !memcmp(w, "MOD", 3)) op = OP_MOD;
                    else if (wl == 3 && !memcmp(w, "AND", 3)) op = OP_AND;
                    else if (wl == 2 && !memcmp(w, "OR", 2)) op = OP_OR;
                    else if (wl == 3 && !memcmp(w, "XOR", 3)) op = OP_XOR;
                    else if (wl == 3 && !memcmp(w, "NOT", 3)) op = OP_NOT;
                    else if (wl == 3 && !memcmp(w, "INV", 3)) op = OP_INV;
                }
                if (op >= 0) {
                    tok *t = push(vm, TK_OP, i, l);
                    if (!t)
                        return -1;
                    t->x = op;
                    i = j;
                    continue;
                }
                if (kw != KW_NONE && !was_start && stmt_only(kw))
                    kw = KW_NONE; /* LOCAL data AS t: a command word later in a statement is a name */
                if (kw != KW_NONE) {
                    int e;
                    if (kw == KW_REM && was_start)
                        break;
                    if (kw == KW_END && was_start) {
                        if ((e = next_word_is(s, n, j, "IF")) >= 0) kw = KW_ENDIF, j = e;
                        else if ((e = next_word_is(s, n, j, "SUB")) >= 0) kw = KW_ENDSUB, j = e;
                        else if ((e = next_word_is(s, n, j, "FUNCTION")) >= 0) kw = KW_ENDFUNCTION, j = e;
                        else if ((e = next_word_is(s, n, j, "SELECT")) >= 0) kw = KW_ENDSELECT, j = e;
                    } else if (kw == KW_ELSE && was_start) {
                        if ((e = next_word_is(s, n, j, "IF")) >= 0) kw = KW_ELSEIF, j = e;
                    } else if (kw == KW_EXIT) {
                        if ((e = next_word_is(s, n, j, "DO")) >= 0) kw = KW_EXITDO, j = e;
                        else if ((e = next_word_is(s, n, j, "FOR")) >= 0) kw = KW_EXITFOR, j = e;
                        else if ((e = next_word_is(s, n, j, "SUB")) >= 0) kw = KW_EXITSUB, j = e;
                        else if ((e = next_word_is(s, n, j, "FUNCTION")) >= 0) kw = KW_EXITFUNCTION, j = e;
                        else kw = KW_EXITDO; /* plain EXIT leaves a DO loop */
                    } else if (kw == KW_CONTINUE) {
                        if ((e = next_word_is(s, n, j, "DO")) >= 0) kw = KW_CONTINUEDO, j = e;
                        else if ((e = next_word_is(s, n, j, "FOR")) >= 0) kw = KW_CONTINUEFOR, j = e;
                    } else if (kw == KW_CASE) {
                        if ((e = next_word_is(s, n, j, "ELSE")) >= 0) kw = KW_CASEELSE, j = e;
                    }
                    tok *t = push(vm, TK_KW, i, j - i);
                    if (!t)
                        return -1;
                    t->x = kw;
                    if (kw == KW_SELECT) {
                        if ((e = next_word_is(s, n, j, "CASE")) >= 0)
                            j = e;
                        else
                            t->sub = 1; /* SELECT without CASE */
                        t->len = (uint16_t)(j - i);
                    }
                    if (kw == KW_THEN || kw == KW_ELSE)
                        start = 1;
                    i = j;
                    continue;
                }
            }
            if (!suffix && was_start && wl == 4 && !memcmp(w, "LINE", 4)) {
                /* LINE INPUT: one keyword, so the graphics LINE command of
                 * the extension table never sees it */
                int e = next_word_is(s, n, j, "INPUT");
                if (e >= 0) {
                    tok *t = push(vm, TK_KW, i, e - i);
                    if (!t)
                        return -1;
                    t->x = KW_LINEINPUT;
                    i = e;
                    continue;
                }
            }
        plain_name:
            if (l > MAXNAME) {
                tok *t = push(vm, TK_BAD, i, j - i);
                if (!t)
                    return -1;
                t->x = BADTOK_NAME_LONG;
                i = j;
                continue;
            }
            {
                int sy = bas_intern(vm, w, l);
                tok *t = sy < 0 ? NULL : push(vm, TK_NAME, i, j - i);
                if (!t)
                    return -1;
                t->x = sy;
                t->sub = (uint8_t)suffix;
                int k = skip_sp(s, n, j);
                if (k < n && s[k] == '(')
                    t->flags |= TF_PAREN;
                i = j;
            }
            continue;
        }
        if (c == '?' && was_start) {
            tok *t = push(vm, TK_KW, i, 1);
            if (!t)
                return -1;
            t->x = KW_PRINT;
            i++;
            continue;
        }
        int op = -1, l = 1;
        for (size_t k = 0; k < sizeof ops2 / sizeof ops2[0]; k++)
            if (i + 1 < n && s[i] == ops2[k].s[0] && s[i + 1] == ops2[k].s[1]) {
                op = ops2[k].op;
                l = 2;
                break;
            }
        if (op < 0) {
            switch (c) {
            case '+': op = OP_ADD; break;
            case '-': op = OP_SUB; break;
            case '*': op = OP_MUL; break;
            case '/': op = OP_DIV; break;
            case '\\': op = OP_IDIV; break;
            case '^': op = OP_POW; break;
            case '=': op = OP_EQ; break;
            case '<': op = OP_LT; break;
            case '>': op = OP_GT; break;
            default: break;
            }
        }
        tok *t;
        if (op >= 0) {
            if (!(t = push(vm, TK_OP, i, l)))
                return -1;
            t->x = op;
        } else {
            int k = c == '(' ? TK_LP : c == ')' ? TK_RP : c == ',' ? TK_COMMA
                  : c == ';' ? TK_SEMI : c == ':' ? TK_COLON : c == '#' ? TK_HASH
                  : c == '@' ? TK_AT : TK_CHAR;
            if (!(t = push(vm, k, i, 1)))
                return -1;
            t->x = c;
            if (k == TK_COLON)
                start = 1;
        }
        i += l;
    }
    return push(vm, TK_EOL, n, 0) ? 0 : -1;
}
