/* Firmware stand-in, text: checkstring() and the comma splitter behind
 * getcsargs() (makeargs), with the firmware's argv layout. */
#include "MMBasic_Includes.h"
#include "standin_internal.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>

int standin_is_name_char(int c)
{
    return isalnum(c) || c == '_' || c == '.';
}

unsigned char *standin_skip_blanks(unsigned char *p)
{
    while (*p == ' ' || *p == '\t')
        p++;
    return p;
}

unsigned char *checkstring(unsigned char *p, unsigned char *keyword)
{
    p = standin_skip_blanks(p);
    while (*keyword && toupper(*keyword) == toupper(*p)) {
        keyword++;
        p++;
    }
    if (*keyword || standin_is_name_char(*p))
        return NULL;
    return standin_skip_blanks(p);
}

/* Copies text[from, to) without surrounding blanks into the buffer and makes
 * it the next argv slot. */
static void push(unsigned char **argv, int *argc, int maxargs, unsigned char *buf,
                 size_t *used, size_t cap, const unsigned char *from,
                 const unsigned char *to)
{
    while (from < to && (*from == ' ' || *from == '\t'))
        from++;
    while (to > from && (to[-1] == ' ' || to[-1] == '\t'))
        to--;
    if (*argc >= maxargs)
        error("Argument count");
    size_t n = (size_t)(to - from);
    if (*used + n + 1 > cap) {
        /* the firmware's buffer holds a whole statement; tests stay far below */
        fprintf(stderr, "standin: getcsargs buffer overflow\n");
        abort();
    }
    unsigned char *dst = buf + *used;
    for (size_t i = 0; i < n; i++)
        dst[i] = from[i];
    dst[n] = '\0';
    *used += n + 1;
    argv[(*argc)++] = dst;
}

/* [stand-in] splits at commas outside quotes and brackets; more slots than
 * maxargs raise "Argument count". */
void makeargs(unsigned char **p, int maxargs, unsigned char *argbuf,
              unsigned char *argv[], int *argc, unsigned char *delim)
{
    static const unsigned char separator[] = ",";
    const size_t cap = STRINGSIZE + STRINGSIZE / 2;
    size_t used = 0;
    unsigned char *tp = standin_skip_blanks(*p);
    *argc = 0;
    if (*tp == '\0')
        return;
    unsigned char *start = tp;
    int depth = 0, quoted = 0;
    for (; *tp; tp++) {
        if (*tp == '"')
            quoted = !quoted;
        else if (!quoted && *tp == '(')
            depth++;
        else if (!quoted && *tp == ')' && depth > 0)
            depth--;
        else if (!quoted && depth == 0 && *tp == delim[0]) {
            push(argv, argc, maxargs, argbuf, &used, cap, start, tp);
            push(argv, argc, maxargs, argbuf, &used, cap, separator,
                 separator + 1);
            start = tp + 1;
        }
    }
    push(argv, argc, maxargs, argbuf, &used, cap, start, tp);
}
