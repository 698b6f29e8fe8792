/* fwfmt.c - the firmware's error() format language (`%` int, `$` string,
 * `@` char), so the shared RAY message texts read the same on the desktop as
 * on the device. Knows nothing of BASIC. */
#include "fwfmt.h"

#include <stdio.h>
#include <string.h>

static void put(char *out, size_t cap, size_t *n, const char *s, size_t len)
{
    if (cap == 0)
        return;
    size_t room = cap - 1 - *n;
    if (len > room)
        len = room;
    memcpy(out + *n, s, len);
    *n += len;
    out[*n] = 0;
}

size_t fw_vformat(char *out, size_t cap, const char *fmt, va_list ap)
{
    size_t n = 0;
    if (cap > 0)
        out[0] = 0;
    for (const char *p = fmt; *p; p++) {
        char num[16];
        if (*p == '%') {
            int len = snprintf(num, sizeof num, "%d", va_arg(ap, int));
            put(out, cap, &n, num, (size_t)len);
        } else if (*p == '$') {
            const char *s = va_arg(ap, const char *);
            if (s)
                put(out, cap, &n, s, strlen(s));
        } else if (*p == '@') {
            char c = (char)va_arg(ap, int);
            put(out, cap, &n, &c, 1);
        } else {
            put(out, cap, &n, p, 1);
        }
    }
    return n;
}

size_t fw_format(char *out, size_t cap, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    size_t n = fw_vformat(out, cap, fmt, ap);
    va_end(ap);
    return n;
}
