/* Helpers shared by the stand-in's own files (not by the tests or the
 * adapter): character classes, names and the variable registry. */
#ifndef STANDIN_INTERNAL_H
#define STANDIN_INTERNAL_H

#include <stddef.h>

/* MMBasic's name characters: letters, digits, '_' and '.'
 * (core/MMBasic.c name_char_tbl). */
int standin_is_name_char(int c);
unsigned char *standin_skip_blanks(unsigned char *p);
/* Reads a name with its optional suffix at p into out; returns the text
 * after it, or NULL when p does not start with a name. */
unsigned char *standin_read_name(unsigned char *p, char *out, size_t cap);
/* The scalar registered as `name`: its type and data; raises findvar's
 * errors for an unknown name or an array. Returns its index. */
int standin_scalar(const char *name, int *type, void **data);
/* Frees every registered variable and array. */
void standin_forget_vars(void);

#endif
