/* beautify.c - the editor's F12 / Ctrl-A: the program re-indented by its
 * block structure, as the firmware's editor does it (facts of its
 * behaviour, own code): blank lines dropped (or, when kept, runs of them
 * made one empty line), one empty line after each END SUB / END FUNCTION
 * (unless the text ends there or one follows), every line indented two
 * spaces a level; labels ("name:") and line numbers start in column 0,
 * the statement after a line number at the column past the longest
 * number. A line's statements are read up to a ' comment, split at ':'
 * outside strings: FOR, DO, SUB, FUNCTION, TYPE, SELECT CASE and an IF
 * ending in THEN open a block; NEXT, LOOP, ENDIF and END IF / SELECT /
 * SUB / FUNCTION / TYPE close one; ELSE, ELSEIF and CASE first on a line
 * sit one level out. Only the first statement's close or middle word moves
 * its own line; the rest count after it (a whole FOR ... NEXT on one line
 * changes nothing); a line whose statements change the level at all
 * raises it by one afterwards (so does one that closes a block after its
 * first statement), as the device's editor counts. */
#include "console_int.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct span {
    const char *s;
    size_t n;
} span;

/* Is word w (upper case) at position i of the upper-cased u, followed by
 * the end, a blank or ':'? */
static int word_at(const char *u, size_t un, size_t i, const char *w)
{
    size_t k = strlen(w);
    if (i + k > un || memcmp(u + i, w, k) != 0)
        return 0;
    return i + k == un || u[i + k] == ' ' || u[i + k] == '\t' || u[i + k] == ':';
}

static size_t upper_copy(const char *s, size_t n, char *u, size_t cap)
{
    size_t k = n < cap ? n : cap;
    for (size_t i = 0; i < k; i++)
        u[i] = (char)toupper((unsigned char)s[i]);
    return k;
}

static size_t skip_blank(const char *s, size_t n, size_t i)
{
    while (i < n && (s[i] == ' ' || s[i] == '\t'))
        i++;
    return i;
}

static int is_blank(span l)
{
    return skip_blank(l.s, l.n, 0) == l.n;
}

static int is_comment(span l)
{
    size_t i = skip_blank(l.s, l.n, 0);
    char u[8];
    size_t un = upper_copy(l.s + i, l.n - i, u, sizeof u);
    return (un && u[0] == '\'') || word_at(u, un, 0, "REM");
}

/* the length of a leading line number (digits then a blank, ':' or the
 * end), 0 when there is none */
static size_t number_len(span l)
{
    size_t i = skip_blank(l.s, l.n, 0), j = i;
    while (j < l.n && isdigit((unsigned char)l.s[j]))
        j++;
    if (j > i && (j == l.n || l.s[j] == ' ' || l.s[j] == '\t' || l.s[j] == ':'))
        return j - i;
    return 0;
}

static int is_label(span l)
{
    size_t i = skip_blank(l.s, l.n, 0);
    if (i >= l.n || !(isalpha((unsigned char)l.s[i]) || l.s[i] == '_'))
        return 0;
    while (i < l.n && (isalnum((unsigned char)l.s[i]) || l.s[i] == '_'))
        i++;
    return i < l.n && l.s[i] == ':';
}

static int is_end_routine(span l)
{
    size_t i = skip_blank(l.s, l.n, 0);
    char u[16];
    size_t un = upper_copy(l.s + i, l.n - i, u, sizeof u);
    return word_at(u, un, 0, "END") && (word_at(u, un, 4, "SUB") || word_at(u, un, 4, "FUNCTION"));
}

/* How line l moves the indent: *self (it sits one level out), *after
 * (the level changes after it). */
static void classify(span l, size_t from, int *self, int *after)
{
    *self = *after = 0;
    int first = 1, in_str = 0;
    size_t i = from;
    while (i < l.n) {
        i = skip_blank(l.s, l.n, i);
        size_t st = i, en;
        int comment = 0;
        while (i < l.n) {
            char ch = l.s[i];
            if (ch == '"')
                in_str = !in_str;
            else if (ch == '\'' && !in_str) {
                comment = 1;
                break;
            } else if (ch == ':' && !in_str)
                break;
            i++;
        }
        en = i;
        if (comment)
            i = l.n;
        else if (i < l.n)
            i++; /* the ':' */
        if (en <= st) {
            first = 0;
            continue;
        }
        char u[40];
        size_t un = upper_copy(l.s + st, en - st, u, sizeof u);
        int close = word_at(u, un, 0, "ENDIF") || word_at(u, un, 0, "NEXT") ||
                    word_at(u, un, 0, "LOOP") ||
                    (word_at(u, un, 0, "END") &&
                     (word_at(u, un, 4, "IF") || word_at(u, un, 4, "SELECT") ||
                      word_at(u, un, 4, "FUNCTION") || word_at(u, un, 4, "SUB") ||
                      word_at(u, un, 4, "TYPE")));
        int middle = !close && (word_at(u, un, 0, "ELSE") || word_at(u, un, 0, "ELSEIF") ||
                                word_at(u, un, 0, "CASE"));
        int open = word_at(u, un, 0, "FOR") || word_at(u, un, 0, "DO") ||
                   word_at(u, un, 0, "FUNCTION") || word_at(u, un, 0, "SUB") ||
                   word_at(u, un, 0, "TYPE") ||
                   (word_at(u, un, 0, "SELECT") && word_at(u, un, 7, "CASE"));
        if (!open && word_at(u, un, 0, "IF")) {
            /* a block IF: THEN is the statement's last word */
            const char *s = l.s + st;
            size_t n = en - st;
            while (n && (s[n - 1] == ' ' || s[n - 1] == '\t'))
                n--;
            open = n >= 7 && strncasecmp(s + n - 4, "THEN", 4) == 0 &&
                   (s[n - 5] == ' ' || s[n - 5] == '\t');
        }
        if (first) {
            if (close || middle)
                *self = 1;
            *after += middle + open;
        } else {
            *after += open - close;
        }
        first = 0;
    }
}

static int put(char **o, size_t *n, size_t *cap, const char *s, size_t k)
{
    if (*n + k + 1 > *cap) {
        size_t c = *cap ? *cap : 4096;
        while (c < *n + k + 1)
            c *= 2;
        char *q = realloc(*o, c);
        if (!q)
            return -1;
        *o = q;
        *cap = c;
    }
    memcpy(*o + *n, s, k);
    *n += k;
    return 0;
}

static size_t split(const char *t, size_t n, span **out)
{
    size_t cnt = 0;
    for (size_t i = 0; i < n; i++)
        cnt += t[i] == '\n';
    cnt += n && t[n - 1] != '\n';
    span *L = malloc((cnt + 1) * sizeof *L);
    if (!L)
        return (size_t)-1;
    size_t k = 0, p = 0;
    while (p < n) {
        const char *e = memchr(t + p, '\n', n - p);
        size_t len = e ? (size_t)(e - (t + p)) : n - p;
        L[k].s = t + p;
        L[k].n = len;
        k++;
        p += len + 1;
    }
    *out = L;
    return k;
}

int con_beautify_stray_blanks(const char *t, size_t n)
{
    span *L;
    size_t k = split(t, n, &L);
    if (k == (size_t)-1)
        return 0;
    int after_end = 0, stray = 0;
    for (size_t i = 0; i < k && !stray; i++) {
        if (is_blank(L[i])) {
            stray = !after_end;
            after_end = 0; /* a second one is not free */
        } else {
            after_end = is_end_routine(L[i]);
        }
    }
    free(L);
    return stray;
}

char *con_beautify(const char *t, size_t n, int keep_blanks, size_t *out_len)
{
    span *L;
    size_t k = split(t, n, &L);
    if (k == (size_t)-1)
        return NULL;
    /* pass 1: the lines kept, and the numbering */
    size_t m = 0, maxnum = 0;
    int seen = 0, numbered = 0, prev_blank = 0;
    for (size_t i = 0; i < k; i++) {
        if (is_blank(L[i])) {
            if (keep_blanks && !prev_blank) {
                L[m++] = (span){"", 0};
                prev_blank = 1;
            }
            continue;
        }
        size_t nl = number_len(L[i]);
        if (!seen && !is_comment(L[i])) {
            seen = 1;
            numbered = nl > 0;
        }
        if (numbered && nl > maxnum)
            maxnum = nl;
        L[m++] = L[i];
        prev_blank = 0;
    }
    size_t base = numbered ? maxnum + 1 : 0;
    char *o = NULL;
    size_t on = 0, cap = 0;
    int level = 0, bad = 0;
    static const char spaces[] = "                                                                ";
    for (size_t i = 0; i < m && !bad; i++) {
        span l = L[i];
        size_t lead = skip_blank(l.s, l.n, 0);
        int self = 0, after = 0;
        int blank = lead == l.n, comment = !blank && is_comment(l);
        size_t nl = blank || comment ? 0 : number_len(l);
        int label = !blank && !comment && !nl && is_label(l);
        if (!blank && !comment)
            classify(l, lead + nl, &self, &after);
        int ind = level - self;
        if (ind < 0)
            ind = 0;
        size_t want = blank || label || nl ? 0 : base + (size_t)ind * 2;
        for (size_t w = want; w && !bad; w -= w < 64 ? w : 64)
            bad = put(&o, &on, &cap, spaces, w < 64 ? w : 64);
        if (nl) { /* the number, then the statement at its column */
            bad |= put(&o, &on, &cap, l.s + lead, nl);
            size_t rest = skip_blank(l.s, l.n, lead + nl);
            if (rest < l.n) {
                size_t col = base + (size_t)ind * 2;
                size_t gap = col > nl ? col - nl : 1;
                for (size_t w = gap; w && !bad; w -= w < 64 ? w : 64)
                    bad = put(&o, &on, &cap, spaces, w < 64 ? w : 64);
                bad |= put(&o, &on, &cap, l.s + rest, l.n - rest);
            }
        } else {
            bad |= put(&o, &on, &cap, l.s + lead, l.n - lead);
        }
        bad |= put(&o, &on, &cap, "\n", 1);
        /* pass 2's empty line after a routine's end */
        if (!bad && is_end_routine(l) && i + 1 < m && !is_blank(L[i + 1]))
            bad = put(&o, &on, &cap, "\n", 1);
        if (self)
            level--;
        if (after)
            level++;
        if (level < 0)
            level = 0;
    }
    free(L);
    if (bad) {
        free(o);
        return NULL;
    }
    if (!o && put(&o, &on, &cap, "", 0)) /* an empty text stays empty */
        return NULL;
    *out_len = on;
    return o;
}
