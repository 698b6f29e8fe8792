/* Helpers shared by the stand-in's own files (not by the tests or the
 * adapter): character classes and the variable registry's reset. */
#ifndef STANDIN_INTERNAL_H
#define STANDIN_INTERNAL_H

/* MMBasic's name characters: letters, digits, '_' and '.'. */
int standin_is_name_char(int c);
unsigned char *standin_skip_blanks(unsigned char *p);
/* Frees every registered variable and array. */
void standin_forget_vars(void);

#endif
