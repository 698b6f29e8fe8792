/* lib_struct.h - what STRUCT (lib_struct.c) needs besides the core: the
 * small regular-expression matcher of STRUCT(FIND ..., matchlen)
 * (regex.c). Internal to src/basic. */
#ifndef RAYMITE_LIB_STRUCT_H
#define RAYMITE_LIB_STRUCT_H

#include <stddef.h>

/* The first match of pattern pat (n bytes) in text s (len bytes), with
 * the syntax the Structures manual lists: . ^ $ * + ? [abc] [a-z] [^abc]
 * \s \S \w \W \d \D \b \B and backslash escapes. Returns the match's start
 * and puts its length in *mlen, or -1 (no match). */
int bas_regex_match(const char *pat, size_t n, const char *s, size_t len, int *mlen);

#endif
