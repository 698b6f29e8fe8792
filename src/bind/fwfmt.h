/* fwfmt.h - the firmware's error() format language, for the RAY messages of
 * include/raymite/ray_messages.h: `%` inserts an int, `$` a C string, `@` a
 * character; every other byte is literal. Pure formatting, no BASIC. */
#ifndef RAYMITE_BIND_FWFMT_H
#define RAYMITE_BIND_FWFMT_H

#include <stdarg.h>
#include <stddef.h>

/* Formats fmt with the arguments (int for `%` and `@`, const char * for
 * `$`; a NULL string inserts nothing) into out, always NUL-terminated when
 * cap > 0 and cut to cap - 1 bytes. Returns the length written. */
size_t fw_vformat(char *out, size_t cap, const char *fmt, va_list ap);
size_t fw_format(char *out, size_t cap, const char *fmt, ...);

#endif
