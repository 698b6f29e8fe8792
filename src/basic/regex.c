/* regex.c - the small regular expressions of STRUCT(FIND arr().m, pat$,
 * start, matchlen) as the Structures manual lists them: '.', '^' and '$'
 * anchors, greedy '*' and '+', '?' (zero first, then one), classes
 * [abc] [a-z] [^...], \s \S \w \W \d \D, word boundaries \b \B, and '\'
 * before any other character for that character. A backtracking matcher
 * over a compiled node list; patterns longer than 255 bytes cannot occur
 * (BASIC strings). */
#include "lib_struct.h"

#include <ctype.h>
#include <string.h>

enum { N_CHAR, N_DOT, N_CLASS, N_NCLASS, N_DIGIT, N_NDIGIT, N_WORD, N_NWORD,
       N_SPACE, N_NSPACE, N_BEGIN, N_END, N_WB, N_NWB };
enum { Q_ONE, Q_STAR, Q_PLUS, Q_QUEST };

typedef struct node {
    unsigned char kind, quant, c;
    unsigned short cls, ncls; /* N_CLASS: the class text in the pattern */
} node;

static int is_word(int c)
{
    return isalnum(c) || c == '_';
}

static int meta(int e, int c)
{
    switch (e) {
    case 'd': return isdigit(c) != 0;
    case 'D': return !isdigit(c);
    case 'w': return is_word(c);
    case 'W': return !is_word(c);
    case 's': return isspace(c) != 0;
    case 'S': return !isspace(c);
    default: return c == e;
    }
}

static int in_class(const char *p, size_t n, int c)
{
    for (size_t i = 0; i < n; i++) {
        if (p[i] == '\\' && i + 1 < n) {
            if (meta((unsigned char)p[i + 1], c))
                return 1;
            i++;
        } else if (i + 2 < n && p[i + 1] == '-') {
            if (c >= (unsigned char)p[i] && c <= (unsigned char)p[i + 2])
                return 1;
            i += 2;
        } else if (c == (unsigned char)p[i]) {
            return 1;
        }
    }
    return 0;
}

static int one(const char *pat, const node *nd, int c)
{
    switch (nd->kind) {
    case N_CHAR: return c == nd->c;
    case N_DOT: return 1;
    case N_CLASS: return in_class(pat + nd->cls, nd->ncls, c);
    case N_NCLASS: return !in_class(pat + nd->cls, nd->ncls, c);
    case N_DIGIT: return isdigit(c) != 0;
    case N_NDIGIT: return !isdigit(c);
    case N_WORD: return is_word(c);
    case N_NWORD: return !is_word(c);
    case N_SPACE: return isspace(c) != 0;
    case N_NSPACE: return !isspace(c);
    default: return 0;
    }
}

typedef struct rx {
    const char *pat;
    const node *nd;
    int nn;
    const unsigned char *s;
    int len;
    int budget; /* backtracking steps left: a pathological pattern ends */
} rx;

/* Match nodes [k, nn) at text position i; returns the end position or -1. */
static int match_at(rx *r, int k, int i)
{
    if (--r->budget < 0)
        return -1;
    if (k == r->nn)
        return i;
    const node *nd = &r->nd[k];
    if (nd->kind == N_END)
        return i == r->len ? match_at(r, k + 1, i) : -1;
    if (nd->kind == N_BEGIN)
        return i == 0 ? match_at(r, k + 1, i) : -1;
    if (nd->kind == N_WB || nd->kind == N_NWB) {
        int a = i > 0 && is_word(r->s[i - 1]), b = i < r->len && is_word(r->s[i]);
        return ((a != b) == (nd->kind == N_WB)) ? match_at(r, k + 1, i) : -1;
    }
    if (nd->quant == Q_ONE)
        return i < r->len && one(r->pat, nd, r->s[i]) ? match_at(r, k + 1, i + 1) : -1;
    if (nd->quant == Q_QUEST) {
        int e = match_at(r, k + 1, i);
        if (e >= 0)
            return e;
        return i < r->len && one(r->pat, nd, r->s[i]) ? match_at(r, k + 1, i + 1) : -1;
    }
    int j = i;
    while (j < r->len && one(r->pat, nd, r->s[j]))
        j++;
    int lo = nd->quant == Q_PLUS ? i + 1 : i;
    for (; j >= lo; j--) {
        int e = match_at(r, k + 1, j);
        if (e >= 0)
            return e;
    }
    return -1;
}

int bas_regex_match(const char *pat, size_t n, const char *s, size_t len, int *mlen)
{
    node nd[256];
    int nn = 0;
    for (size_t i = 0; i < n && nn < 256; i++) {
        node x = {N_CHAR, Q_ONE, (unsigned char)pat[i], 0, 0};
        int c = (unsigned char)pat[i];
        if (c == '.') {
            x.kind = N_DOT;
        } else if (c == '^') {
            x.kind = N_BEGIN;
        } else if (c == '$') {
            x.kind = N_END;
        } else if (c == '\\' && i + 1 < n) {
            int e = (unsigned char)pat[++i];
            x.kind = e == 'd' ? N_DIGIT : e == 'D' ? N_NDIGIT : e == 'w' ? N_WORD
                   : e == 'W' ? N_NWORD : e == 's' ? N_SPACE : e == 'S' ? N_NSPACE
                   : e == 'b' ? N_WB : e == 'B' ? N_NWB : N_CHAR;
            x.c = (unsigned char)e;
        } else if (c == '[') {
            size_t j = i + 1;
            x.kind = N_CLASS;
            if (j < n && pat[j] == '^') {
                x.kind = N_NCLASS;
                j++;
            }
            size_t k = j;
            while (k < n && pat[k] != ']') {
                if (pat[k] == '\\')
                    k++;
                k++;
            }
            if (k > n)
                k = n;
            x.cls = (unsigned short)j;
            x.ncls = (unsigned short)(k - j);
            i = k; /* on the ']' (or the end) */
        } else if ((c == '*' || c == '+' || c == '?') && nn > 0 &&
                   nd[nn - 1].quant == Q_ONE && nd[nn - 1].kind < N_BEGIN) {
            nd[nn - 1].quant = c == '*' ? Q_STAR : c == '+' ? Q_PLUS : Q_QUEST;
            continue;
        }
        nd[nn++] = x;
    }
    rx r = {pat, nd, nn, (const unsigned char *)s, (int)len, 100000};
    for (int i = 0; i <= (int)len; i++) {
        int e = match_at(&r, 0, i);
        if (e >= 0) {
            *mlen = e - i;
            return i;
        }
        if (r.budget < 0 || (nn && nd[0].kind == N_BEGIN))
            break;
    }
    *mlen = 0;
    return -1;
}
