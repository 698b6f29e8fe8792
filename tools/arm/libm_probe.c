/* libm probe, built for the host (cc) and for the target (runner flags):
 * prints the bit patterns of cosf, sinf and tanf at every whole degree from
 * -360 to 360, the angle converted to radians in single precision the way
 * src/engine/render.c does. scripts/target-bench compares the two outputs to
 * tell whether host/target frame differences come from the C libraries. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#ifdef PROBE_HOST
#include <stdio.h>
static void out(const char *s) { fputs(s, stdout); }
#else
#include "semihost.h"
static void out(const char *s) { sh_write0(s); }
#endif

int main(void);

static void put_hex(char *p, float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    for (int i = 0; i < 8; i++)
        p[i] = "0123456789abcdef"[(u >> (28 - 4 * i)) & 15];
}

int main(void)
{
    /* "ddd cccccccc ssssssss tttttttt\n": degree + 360, cos, sin, tan */
    char line[32];
    for (int d = -360; d <= 360; d++) {
        volatile float a = (float)d * (3.14159265358979f / 180.0f);
        int k = d + 360;
        line[0] = (char)('0' + k / 100);
        line[1] = (char)('0' + k / 10 % 10);
        line[2] = (char)('0' + k % 10);
        line[3] = line[12] = line[21] = ' ';
        put_hex(line + 4, cosf(a));
        put_hex(line + 13, sinf(a));
        put_hex(line + 22, tanf(a * 0.5f));
        line[30] = '\n';
        line[31] = '\0';
        out(line);
    }
    return 0;
}
