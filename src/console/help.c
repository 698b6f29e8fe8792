/* help.c - HELP [searchtext$]: the entries of A:/help.txt (a file of the
 * user's or the community's, as on the device) whose "~key" line matches
 * the search text (FatFs wildcards: ? one character, * any run, letters
 * without case), each entry's lines after its key printed word-wrapped to
 * the screen width less one, empty lines left out, an empty line after
 * each entry, a page at a time in a terminal (the manual's HELP entry and
 * the firmware's layout). */
#include "console_int.h"

#include "bind_files.h"
#include "fs.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HELP_WIDTH 79 /* the console's 80 columns less one */

typedef struct outbuf {
    char *p;
    size_t n, cap;
} outbuf;

static int put(outbuf *o, const char *s, size_t n)
{
    if (o->n + n + 1 > o->cap) {
        size_t cap = o->cap ? o->cap : 4096;
        while (cap < o->n + n + 1)
            cap *= 2;
        char *p = realloc(o->p, cap);
        if (!p)
            return -1;
        o->p = p;
        o->cap = cap;
    }
    memcpy(o->p + o->n, s, n);
    o->n += n;
    return 0;
}

/* One line of an entry, broken at the last space that keeps a piece within
 * the width (or cut at the width when there is none). */
static int wrapped(outbuf *o, const char *s, size_t n)
{
    size_t start = 0;
    while (start < n) {
        size_t end = start + HELP_WIDTH;
        if (end >= n)
            return put(o, s + start, n - start) || put(o, "\n", 1);
        size_t sp = (size_t)-1;
        for (size_t i = start; i < end; i++)
            if (s[i] == ' ')
                sp = i;
        size_t piece = sp != (size_t)-1 ? sp - start : HELP_WIDTH;
        if (put(o, s + start, piece) || put(o, "\n", 1))
            return -1;
        start = sp != (size_t)-1 ? sp + 1 : start + HELP_WIDTH;
    }
    return 0;
}

static void cmd_help(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    int n = bas_arg_count(a);
    if (n > 1)
        bas_error(vm, "Argument count");
    FILE *probe = NULL;
    char *path = bind_file_path(c->cfg.bind, "A:/help.txt", 11, 0, NULL);
    if (path)
        probe = fopen(path, "rb");
    free(path);
    if (!probe)
        bas_error(vm, "A:/help.txt not found");
    fclose(probe);
    if (n == 0) {
        con_print(c, "Enter help and the name of the command or function\n"
                     "Use * for multicharacter wildcard or ? for single character wildcard\n");
        return;
    }
    size_t plen;
    const char *ps = bas_arg_str(a, 0, &plen);
    char pat[CON_LINE_MAX + 1];
    while (plen && *ps == ' ')
        ps++, plen--;
    snprintf(pat, sizeof pat, "%.*s", (int)plen, ps);
    size_t len;
    char *text = bind_file_read_all(c->cfg.bind, "A:/help.txt", 11, NULL, &len);
    outbuf o = {NULL, 0, 0};
    int in_entry = 0, bad = 0;
    char key[CON_LINE_MAX + 1];
    for (size_t i = 0; i < len && !bad;) {
        size_t j = i;
        while (j < len && text[j] != '\n')
            j++;
        if (j >= len)
            break; /* the firmware stops at a last line without its end */
        size_t k = i, e = j;
        char line[CON_LINE_MAX + 1];
        size_t m = 0;
        for (; k < e && m < CON_LINE_MAX; k++)
            if (text[k] != '\r')
                line[m++] = text[k];
        line[m] = 0;
        i = j + 1;
        if (line[0] == '~') {
            if (in_entry)
                bad = put(&o, "\n", 1);
            snprintf(key, sizeof key, "%s", line + 1);
            in_entry = fs_match(pat, key);
        } else if (in_entry && m) {
            bad = wrapped(&o, line, m);
        }
    }
    free(text);
    if (bad) {
        free(o.p);
        bas_error(vm, "Not enough memory");
    }
    if (o.n)
        con_list_paged(c, o.p, o.n);
    free(o.p);
}

int con_help_register(console *c)
{
    return bas_add_command(c->cfg.vm, "HELP", cmd_help, c);
}
