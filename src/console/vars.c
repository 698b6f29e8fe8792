/* vars.c - LIST VARIABLES [s%()] and VAR SAVE / RESTORE / CLEAR.
 *
 * LIST VARIABLES prints every variable as the firmware does: "DIM " (a
 * global or constant) or "LOCAL ", the type word when the name was made
 * without a suffix ("DIM INTEGER N") or the suffix after it ("DIM N%"),
 * the upper bounds of an array ("DIM FLOAT A(10,2)"), sorted without
 * regard to case; into s%() as a LONGSTRING of lines ending "\r\n".
 *
 * VAR SAVE keeps global variables and arrays as the firmware keeps them in
 * flash: in $XDG_STATE_HOME/raymite/savedvars (16 KB at most), each entry a
 * type byte (1 INTEGER, 2 FLOAT, 3 STRING, + 0x80 for an array, + 0x40
 * made with its suffix), the name and a zero, the
 * data's length (4 bytes, little-endian) and the data as the interpreter
 * holds it. A new SAVE of a name replaces its entry. VAR RESTORE puts them
 * back (scalars made when missing, arrays must exist with the same size),
 * VAR CLEAR and NEW / LOAD / AUTOSAVE erase them. */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"

#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define SAVED_MAX 16384 /* the firmware's saved-variable flash */

/* ---- LIST VARIABLES ---------------------------------------------------- */

typedef struct vlist {
    char **v;
    size_t n, cap;
    int failed;
} vlist;

static void list_one(void *ctx, const bas_var *v)
{
    vlist *l = ctx;
    char line[160];
    int o = snprintf(line, sizeof line, "%s", v->local ? "LOCAL " : "DIM ");
    const char *word = v->type == 'i' ? "INTEGER " : v->type == 's' ? "STRING " : "FLOAT ";
    const char *suffix = v->type == 'i' ? "%" : v->type == 's' ? "$" : "!";
    o += snprintf(line + o, sizeof line - (size_t)o, "%s%s%s", v->suffix ? "" : word, v->name,
                  v->suffix ? suffix : "");
    if (v->ndim) {
        for (int k = 0; k < v->ndim; k++)
            o += snprintf(line + o, sizeof line - (size_t)o, "%c%d", k ? ',' : '(',
                          v->ubound[k]);
        snprintf(line + o, sizeof line - (size_t)o, ")");
    }
    if (l->n == l->cap) {
        size_t cap = l->cap ? l->cap * 2 : 64;
        char **nv = realloc(l->v, cap * sizeof *nv);
        if (!nv) {
            l->failed = 1;
            return;
        }
        l->v = nv;
        l->cap = cap;
    }
    char *d = strdup(line);
    if (!d) {
        l->failed = 1;
        return;
    }
    l->v[l->n++] = d;
}

static int cmp(const void *a, const void *b)
{
    return strcasecmp(*(char *const *)a, *(char *const *)b);
}

void con_list_vars(console *c, bas_args *a)
{
    bas_vm *vm = c->cfg.vm;
    bas_array dest;
    int to_array = 0;
    if (!bas_arg_empty(a)) {
        bas_arg_check(a, 1, 1);
        if (!bas_arg_array(a, 0, &dest) || dest.type != BAS_INTEGER || dest.count < 1)
            bas_error(vm, "Argument 1 must be integer array");
        to_array = 1;
    }
    vlist l = {NULL, 0, 0, 0};
    bas_each_var(vm, list_one, &l);
    size_t total = 0;
    if (!l.failed)
        qsort(l.v, l.n, sizeof *l.v, cmp);
    for (size_t i = 0; i < l.n; i++)
        total += strlen(l.v[i]) + 2;
    char *buf = l.failed ? NULL : malloc(total + 1);
    size_t len = 0;
    if (buf) {
        for (size_t i = 0; i < l.n; i++)
            len += (size_t)sprintf(buf + len, "%s%s", l.v[i], to_array ? "\r\n" : "\n");
    }
    for (size_t i = 0; i < l.n; i++)
        free(l.v[i]);
    free(l.v);
    if (!buf)
        bas_error(vm, "Not enough memory");
    if (to_array) {
        /* a LONGSTRING: the length in element 0, the bytes after it */
        size_t room = (dest.count - 1) * 8;
        if (len > room) {
            free(buf);
            bas_error(vm, "Destination array too small");
        }
        int64_t *d = dest.ints;
        d[0] = (int64_t)len;
        memcpy(d + 1, buf, len);
    } else if (len) {
        con_list_paged(c, buf, len);
    }
    free(buf);
}

/* ---- the saved variables' file ---------------------------------------- */

static int saved_path(char *out, size_t cap)
{
    char dir[CON_PATH_MAX];
    if (con_state_dir(dir, sizeof dir, 0))
        return -1;
    int n = snprintf(out, cap, "%s/savedvars", dir);
    return n > 0 && (size_t)n < cap ? 0 : -1;
}

/* The file's bytes into buf (SAVED_MAX); the length, 0 when none. */
static size_t saved_read(unsigned char *buf)
{
    char path[CON_PATH_MAX + 16];
    if (saved_path(path, sizeof path))
        return 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    size_t n = fread(buf, 1, SAVED_MAX, f);
    fclose(f);
    return n;
}

static const char *saved_write(const unsigned char *buf, size_t n)
{
    char dir[CON_PATH_MAX], path[CON_PATH_MAX + 16];
    if (con_state_dir(dir, sizeof dir, 1) || saved_path(path, sizeof path))
        return "Cannot keep the saved variables (no state folder)";
    return con_write_file(path, (const char *)buf, n);
}

void con_saved_vars_clear(void)
{
    char path[CON_PATH_MAX + 16];
    if (!saved_path(path, sizeof path))
        remove(path);
}

/* One entry at buf[p]: its parts; 0 when the bytes do not make one. */
typedef struct entry {
    int type, array, suffix;
    const char *name;
    size_t nlen;
    const unsigned char *data;
    size_t dlen;
    size_t next;
} entry;

static int entry_at(const unsigned char *buf, size_t n, size_t p, entry *e)
{
    if (p >= n)
        return 0;
    int t = buf[p] & 0x3f;
    e->type = t == 1 ? 'i' : t == 2 ? 'f' : t == 3 ? 's' : 0;
    e->array = (buf[p] & 0x80) != 0;
    e->suffix = (buf[p] & 0x40) != 0;
    if (e->type != 'i' && e->type != 'f' && e->type != 's')
        return 0;
    size_t q = p + 1;
    e->name = (const char *)buf + q;
    while (q < n && buf[q])
        q++;
    e->nlen = q - (p + 1);
    if (q >= n || e->nlen == 0 || e->nlen > 32 || q + 5 > n)
        return 0;
    q++;
    e->dlen = (size_t)buf[q] | (size_t)buf[q + 1] << 8 | (size_t)buf[q + 2] << 16 |
              (size_t)buf[q + 3] << 24;
    q += 4;
    if (e->dlen > n - q)
        return 0;
    e->data = buf + q;
    e->next = q + e->dlen;
    return 1;
}

/* A VAR argument: the name (no suffix, no brackets) and whether it names
 * an array. -1 when it is no variable name. */
static int arg_name(const char *t, size_t len, char *name, int *array, int *suffix)
{
    while (len && t[len - 1] == ' ')
        len--;
    *array = 0;
    if (len >= 2 && t[len - 1] == ')') {
        size_t k = len - 1;
        while (k && t[k - 1] == ' ')
            k--;
        if (!k || t[k - 1] != '(')
            return -1;
        len = k - 1;
        while (len && t[len - 1] == ' ')
            len--;
        *array = 1;
    }
    *suffix = 0;
    if (len && strchr("$%!", t[len - 1]))
        *suffix = t[--len];
    if (!len || len > 32 || !(isalpha((unsigned char)t[0]) || t[0] == '_'))
        return -1;
    for (size_t i = 0; i < len; i++) {
        if (!(isalnum((unsigned char)t[i]) || t[i] == '_' || t[i] == '.'))
            return -1;
        name[i] = (char)toupper((unsigned char)t[i]);
    }
    name[len] = 0;
    return (int)len;
}

typedef struct find_local {
    const char *name;
    int found;
} find_local;

static void is_local(void *ctx, const bas_var *v)
{
    find_local *f = ctx;
    if (v->local && strcmp(v->name, f->name) == 0)
        f->found = 1;
}

static size_t data_bytes(const bas_var *v)
{
    if (v->type == 's')
        return v->ndim ? v->count * (size_t)(v->cap + 1)
                       : (size_t)((unsigned char *)v->data)[0] + 1;
    return v->count * 8;
}

static void var_save(console *c, bas_args *a)
{
    bas_vm *vm = c->cfg.vm;
    int n = bas_arg_count(a);
    if (n < 1)
        bas_error(vm, "Argument count");
    bas_var vars[64];
    char names[64][40];
    if (n > 64)
        bas_error(vm, "Argument count");
    /* every argument is checked before anything is written */
    for (int i = 0; i < n; i++) {
        size_t len;
        const char *t = bas_arg_text(a, i, &len);
        int array, suffix;
        if (!t || arg_name(t, len, names[i], &array, &suffix) < 0)
            bas_error(vm, "Invalid variable");
        find_local fl = {names[i], 0};
        bas_each_var(vm, is_local, &fl);
        if (fl.found)
            bas_error(vm, "Invalid variable");
        if (!bas_global_var(vm, names[i], strlen(names[i]), &vars[i]))
            bas_error(vm, "Cannot find %s", names[i]);
        char want = suffix == '$' ? 's' : suffix == '%' ? 'i' : suffix == '!' ? 'f' : 0;
        if (vars[i].is_const || (want && want != vars[i].type) || array != (vars[i].ndim > 0))
            bas_error(vm, "Invalid variable");
    }
    unsigned char *old = malloc(SAVED_MAX), *buf = malloc(SAVED_MAX + 64);
    if (!old || !buf) {
        free(old);
        free(buf);
        bas_error(vm, "Not enough memory");
    }
    size_t on = saved_read(old), o = 0;
    entry e;
    for (size_t p = 0; entry_at(old, on, p, &e); p = e.next) {
        int again = 0; /* saved again now: the old entry goes */
        for (int i = 0; i < n; i++)
            if (strlen(names[i]) == e.nlen && memcmp(names[i], e.name, e.nlen) == 0)
                again = 1;
        if (!again) {
            memcpy(buf + o, old + p, e.next - p);
            o += e.next - p;
        }
    }
    const char *msg = NULL;
    for (int i = 0; i < n && !msg; i++) {
        size_t dl = data_bytes(&vars[i]), nl = strlen(names[i]);
        if (o + 1 + nl + 1 + 4 + dl > SAVED_MAX) {
            msg = "Not enough memory";
            break;
        }
        int t = vars[i].type == 'i' ? 1 : vars[i].type == 'f' ? 2 : 3;
        buf[o++] = (unsigned char)(t | (vars[i].ndim ? 0x80 : 0) |
                                   (vars[i].suffix ? 0x40 : 0));
        memcpy(buf + o, names[i], nl + 1);
        o += nl + 1;
        for (int k = 0; k < 4; k++)
            buf[o++] = (unsigned char)(dl >> (8 * k));
        memcpy(buf + o, vars[i].data, dl);
        o += dl;
    }
    if (!msg)
        msg = saved_write(buf, o);
    free(old);
    free(buf);
    if (msg)
        bas_error(vm, "%s", msg);
}

static void var_restore(console *c)
{
    bas_vm *vm = c->cfg.vm;
    unsigned char *buf = malloc(SAVED_MAX);
    if (!buf)
        bas_error(vm, "Not enough memory");
    size_t n = saved_read(buf);
    entry e;
    char name[40], msg[80] = "";
    for (size_t p = 0; !msg[0] && entry_at(buf, n, p, &e); p = e.next) {
        memcpy(name, e.name, e.nlen);
        name[e.nlen] = 0;
        bas_var v;
        if (!bas_global_var(vm, name, e.nlen, &v)) {
            if (e.array) {
                snprintf(msg, sizeof msg, "Cannot find %s", name);
                break;
            }
            if (bas_new_global_var(vm, name, e.nlen, (char)e.type, e.suffix, &v)) {
                snprintf(msg, sizeof msg, "Not enough memory");
                break;
            }
        }
        if (v.type != e.type || (v.ndim > 0) != e.array) {
            snprintf(msg, sizeof msg, "%s type conflict", name);
            break;
        }
        if (v.is_const) {
            snprintf(msg, sizeof msg, "%s is a constant", name);
            break;
        }
        if (e.array && data_bytes(&v) != e.dlen) {
            snprintf(msg, sizeof msg, "Array size");
            break;
        }
        if (!e.array && e.type == 's') {
            if (e.dlen < 1 || e.data[0] + 1u != e.dlen || e.data[0] > v.cap) {
                snprintf(msg, sizeof msg, "String too long");
                break;
            }
        } else if (!e.array && e.dlen != 8) {
            snprintf(msg, sizeof msg, "Array size");
            break;
        }
        memcpy(v.data, e.data, e.dlen);
    }
    free(buf);
    if (msg[0])
        bas_error(vm, "%s", msg);
}

static void cmd_var(bas_vm *vm, bas_args *a, void *ud)
{
    console *c = ud;
    if (bas_arg_word(a, "CLEAR")) {
        if (!bas_arg_empty(a))
            bas_error(vm, "Syntax");
        con_saved_vars_clear();
        return;
    }
    if (bas_arg_word(a, "RESTORE")) {
        if (!bas_arg_empty(a))
            bas_error(vm, "Syntax");
        var_restore(c);
        return;
    }
    if (bas_arg_word(a, "SAVE")) {
        var_save(c, a);
        return;
    }
    bas_error(vm, "Unknown command");
}

int con_vars_register(console *c)
{
    return bas_add_command(c->cfg.vm, "VAR", cmd_var, c);
}
