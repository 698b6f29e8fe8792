/* Firmware stand-in, text: checkstring() and the comma splitter behind
 * getcsargs() (MakeCommaSeparatedArgs), with the firmware's argv layout. */
#include "MMBasic_Includes.h"
#include "standin_internal.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>

int standin_is_name_char(int c)
{
    return isalnum(c) || c == '_' || c == '.' || c == 0x1e;
}

/* The firmware skips only spaces (MMBasic.h skipspace). */
unsigned char *standin_skip_blanks(unsigned char *p)
{
    while (*p == ' ')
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

/* The end of the bracketed text starting at p (at its '('): the matching
 * ')' with quoted text skipped (MMBasic.c getclosebracket). */
static unsigned char *close_bracket(unsigned char *p)
{
    int depth = 0;
    for (;; p++) {
        if (*p == '\0')
            error("Expected closing bracket");
        if (*p == '"') {
            for (p++; *p != '"'; p++)
                if (*p == '\0')
                    error("Expected closing bracket");
        } else if (*p == '(') {
            depth++;
        } else if (*p == ')' && --depth == 0) {
            return p;
        }
    }
}

/* One more argv slot at out, or "Invalid syntax" when all maxargs are used. */
static void new_slot(unsigned char *argv[], int *argc, int maxargs,
                     unsigned char *out)
{
    if (*argc >= maxargs)
        SyntaxError();
    argv[(*argc)++] = out;
}

/* The rp2350 splitter behind getcsargs (MMBasic.c MakeCommaSeparatedArgs),
 * see MMBasic_Includes.h for the argv layout it produces. */
void MakeCommaSeparatedArgs(unsigned char **p, int maxargs, unsigned char *argbuf,
                            unsigned char *argv[], int *argc)
{
    unsigned char *in = *p, *out = argbuf;
    int in_arg = 0;
    *argc = 0;
    while (*in == ' ')
        in++;
    while (*in && *in != '\'') {
        if (*in == ',') {
            if (in_arg) {
                while (out > argbuf && out[-1] == ' ')
                    out--;
                *out++ = '\0';
            } else if (*argc > 0) {
                /* two commas in a row: an empty argument between them */
                new_slot(argv, argc, maxargs, out);
                *out++ = '\0';
            }
            in_arg = 0;
            new_slot(argv, argc, maxargs, out);
            *out++ = *in++;
            *out++ = '\0';
            continue;
        }
        if (!in_arg && *in == ' ') {
            in++;
            continue;
        }
        if (!in_arg) {
            new_slot(argv, argc, maxargs, out);
            in_arg = 1;
        }
        if (*in == '(') {
            unsigned char *end = close_bracket(in);
            while (in <= end)
                *out++ = *in++;
        } else if (*in == '"') {
            do {
                *out++ = *in++;
                if (*in == '\0')
                    SyntaxError();
            } while (*in != '"');
            *out++ = *in++;
        } else {
            *out++ = *in++;
        }
    }
    while (out - 1 > argbuf && out[-1] == ' ')
        out--;
    *out = '\0';
}
