/* listcmd.c - LIST COMMANDS and LIST FUNCTIONS: every command (or function
 * and operator) raymite accepts at the prompt, in the firmware's layout:
 * sorted without regard to case, five to a line, each but the last of a
 * line padded to 15 characters, then "Total of N commands" ("... functions
 * and operators"); the words spelt as LIST spells keywords (OPTION CASE),
 * a page at a time in a terminal. */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct names {
    char **v;
    size_t n, cap;
    int want; /* 'c' commands (and core keywords), 'f' functions */
    int failed;
} names;

/* The operators the firmware lists with its functions. */
static const char *const operators[] = {
    "^", "*", "/", "\\", "Mod", "+", "-", "<<", ">>", "<>", "<", ">", "<=",
    "=<", ">=", "=>", "=", "And", "Or", "Xor", "Not", "Inv",
};

static void add(names *ns, const char *name)
{
    for (size_t i = 0; i < ns->n; i++)
        if (strcasecmp(ns->v[i], name) == 0)
            return; /* a keyword the core and an extension both know */
    if (ns->n == ns->cap) {
        size_t cap = ns->cap ? ns->cap * 2 : 256;
        char **v = realloc(ns->v, cap * sizeof *v);
        if (!v) {
            ns->failed = 1;
            return;
        }
        ns->v = v;
        ns->cap = cap;
    }
    char *d = strdup(name);
    if (!d) {
        ns->failed = 1;
        return;
    }
    ns->v[ns->n++] = d;
}

/* Each word of name spelt as LIST spells a keyword. */
static void spell(const char *name, char *out, size_t cap, int listcase)
{
    size_t o = 0, i = 0, n = strlen(name);
    while (i < n && o + 1 < cap) {
        if (isalpha((unsigned char)name[i]) || name[i] == '_') {
            size_t j = i;
            while (j < n && (isalnum((unsigned char)name[j]) || name[j] == '_' ||
                             name[j] == '.' || name[j] == '$'))
                j++;
            const char *kw = con_keyword(name + i, j - i);
            for (size_t k = 0; k < j - i && o + 1 < cap; k++) {
                char ch = kw ? kw[k] : name[i + k];
                out[o++] = listcase == 1   ? (char)tolower((unsigned char)ch)
                           : listcase == 2 ? (char)toupper((unsigned char)ch)
                                           : ch;
            }
            i = j;
            continue;
        }
        out[o++] = name[i++];
    }
    out[o] = 0;
}

static void collect(void *ctx, const char *name, char kind)
{
    names *ns = ctx;
    if ((ns->want == 'c') == (kind == 'c' || kind == 'k'))
        add(ns, name);
}

static int cmp(const void *a, const void *b)
{
    return strcasecmp(*(char *const *)a, *(char *const *)b);
}

void con_list_names(console *c, int functions)
{
    names ns = {NULL, 0, 0, functions ? 'f' : 'c', 0};
    bas_list_names(c->cfg.vm, collect, &ns);
    if (functions)
        for (size_t i = 0; i < sizeof operators / sizeof *operators; i++)
            add(&ns, operators[i]);
    char *buf = NULL;
    size_t len = 0, cap = 0;
    if (!ns.failed) {
        qsort(ns.v, ns.n, sizeof *ns.v, cmp);
        cap = ns.n * 40 + 64;
        buf = malloc(cap);
    }
    if (buf) {
        for (size_t i = 0; i < ns.n; i++) {
            char w[64];
            spell(ns.v[i], w, sizeof w, c->opt.listcase);
            int last = i % 5 == 4 || i + 1 == ns.n;
            len += (size_t)snprintf(buf + len, cap - len, last ? "%s\n" : "%-15s", w);
        }
        len += (size_t)snprintf(buf + len, cap - len, "Total of %zu %s\n", ns.n,
                                functions ? "functions and operators" : "commands");
        con_list_paged(c, buf, len);
    }
    for (size_t i = 0; i < ns.n; i++)
        free(ns.v[i]);
    free(ns.v);
    free(buf);
    if (ns.failed || !buf)
        bas_error(c->cfg.vm, "Not enough memory");
}
