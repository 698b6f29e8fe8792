/* lib_astro.c - LOCATION date$, lat, long [, lst]: the place and time that
 * the firmware's ASTRO computes for, kept per run, and the local sidereal
 * time there (hours 0-24, from the usual GMST polynomial of Meeus 12.4). */
#include "lib.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Day number from the civil date (the Fliegel-Van Flandern integer form). */
static long day_number(int d, int m, int y)
{
    long a = (14 - m) / 12, yy = y + 4800 - a, mm = m + 12 * a - 3;
    return d + (153 * mm + 2) / 5 + 365 * yy + yy / 4 - yy / 100 + yy / 400 - 32045;
}

static double sidereal_hours(int d, int m, int y, int h, int mi, int s, double lon)
{
    double days = (double)(day_number(d, m, y) - 2451545) + (h - 12.0 + mi / 60.0 + s / 3600.0) / 24.0;
    double t = days / 36525.0;
    double deg = 280.46061837 + 360.98564736629 * days + t * t * (0.000387933 - t / 38710000.0);
    deg = fmod(deg + lon, 360.0);
    if (deg < 0.0)
        deg += 360.0;
    return deg / 15.0;
}

/* The date$ fields split at '-', '/', ':' and ' ' as the firmware's
 * getargs does (six of them, each read as atoi reads it). */
static void date_fields(bas_vm *vm, const char *s, size_t n, int f[6])
{
    int k = 0;
    size_t i = 0;
    for (;;) {
        if (k == 6)
            bas_raise(vm, "Invalid syntax");
        char buf[32];
        size_t j = 0;
        while (i < n && !strchr("-/: ", s[i])) {
            if (j < sizeof buf - 1)
                buf[j++] = s[i];
            i++;
        }
        buf[j] = 0;
        f[k++] = atoi(buf);
        if (i >= n)
            break;
        i++; /* the separator */
    }
    if (k != 6)
        bas_raise(vm, "Invalid syntax");
}

static void cmd_location(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n != 3 && n != 4)
        bas_raise(vm, "Invalid syntax");
    size_t len;
    const char *ds = bas_arg_str(a, 0, &len);
    double lat = bas_arg_float(a, 1);
    if (!(lat >= -90.0 && lat <= 90.0))
        bas_raise(vm, "Invalid latitude");
    double lon = bas_arg_float(a, 2);
    if (!(lon >= -180.0 && lon <= 180.0))
        bas_raise(vm, "Invalid longitude");
    if (n == 4 && bas_arg_var_type(a, 3) != BAS_FLOAT)
        bas_raise(vm, "Invalid variable");
    int f[6];
    date_fields(vm, ds, len, f);
    int d = f[0], m = f[1], y = f[2];
    if (d > 1000) { /* yyyy-mm-dd */
        int t = d;
        d = y;
        y = t;
    }
    if (y >= 0 && y < 100)
        y += 2000;
    if (d < 1 || d > 31 || m < 1 || m > 12 || y < 1902 || y > 2999)
        bas_raise(vm, "Invalid date");
    if (f[3] < 0 || f[3] > 23 || f[4] < 0 || f[4] > 59 || f[5] < 0 || f[5] > 59)
        bas_raise(vm, "Invalid time");
    if (n == 4)
        bas_arg_store(a, 3, bas_float(sidereal_hours(d, m, y, f[3], f[4], f[5], lon)));
}

int bas_lib_astro_register(bas_vm *vm)
{
    return bas_add_command(vm, "LOCATION", cmd_location, NULL);
}
