/* regex_posix.c - the regular-expression search of INSTR(..., size) and
 * LINSTR(..., size): POSIX basic regular expressions through the C
 * library's regcomp / regexec, the syntax the manual describes (\+ \?
 * \{n,m\} \| \( \) \< \> \b \w and the [:class:] names, GNU extensions of
 * glibc's BRE). */
#include "bas_int.h"

#include <regex.h>
#include <stdlib.h>
#include <string.h>

int64_t bas_regex_find(bas_vm *vm, const uint8_t *s, size_t n, const uint8_t *pat,
                       size_t pn, int64_t *mlen)
{
    char pbuf[MAXSTR + 1];
    if (pn > MAXSTR)
        pn = MAXSTR;
    memcpy(pbuf, pat, pn);
    pbuf[pn] = 0; /* as the firmware's C string: a NUL ends the pattern */
    regex_t re;
    int rc = regcomp(&re, pbuf, 0);
    if (rc != 0) {
        char why[48];
        regerror(rc, &re, why, sizeof why);
        regfree(&re);
        bas_raisef(vm, "Regular expression: %s", why);
    }
    /* regexec needs a terminated text: a copy (a long string can be long) */
    char *text = malloc(n + 1);
    if (!text) {
        regfree(&re);
        bas_raise(vm, "Not enough memory");
    }
    memcpy(text, s, n);
    text[n] = 0;
    regmatch_t m;
    rc = regexec(&re, text, 1, &m, 0);
    free(text);
    regfree(&re);
    if (rc != 0 || m.rm_so < 0) {
        *mlen = 0;
        return -1;
    }
    *mlen = (int64_t)(m.rm_eo - m.rm_so);
    return (int64_t)m.rm_so;
}

void bas_regex_size(bas_vm *vm, int pc, int end, int64_t size)
{
    int p = pc;
    lval lv;
    bas_lvalue(vm, &p, &lv);
    if (p != end)
        bas_raise(vm, "Invalid variable");
    if (lv.type == T_STR)
        bas_raise(vm, "Invalid variable");
    val v = {T_INT, size, 0, NULL, 0};
    bas_store(vm, &lv, &v);
}
