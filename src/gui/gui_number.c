/* gui_number.c - numbers as the GUI shows them: the firmware's FloatToStr
 * rules (read for behaviour): n decimals, or "auto" (9 significant digits)
 * and "float" (7) precision that drop trailing zeros; the automatic ones
 * switch to d.ddde+XX below 0.0001 and from 1000000 on. */
#include "gui.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void gui_fmt(double f, int n, char *out, size_t cap)
{
    char t[400];
    if (isinf(f) && f > 0) {
        snprintf(out, cap, "INF");
        return;
    }
    if (isnan(f) || isinf(f)) {
        snprintf(out, cap, f != f ? "NAN" : "-INF");
        return;
    }
    bool automatic = n == GUI_FMT_AUTO || n == GUI_FMT_FLOAT;
    int ex = f == 0 ? 0 : (int)floor(log10(fabs(f)));
    if (automatic && f != 0 && (fabs(f) < 0.0001 || fabs(f) >= 1000000)) {
        double m = f / pow(10, ex);
        if (fabs(m) >= 10) {
            m /= 10;
            ex++;
        }
        char mant[200];
        gui_fmt(m, n, mant, sizeof mant);
        snprintf(t, sizeof t, "%se%c%02d", mant, ex >= 0 ? '+' : '-', ex >= 0 ? ex : -ex);
        snprintf(out, cap, "%s", t);
        return;
    }
    bool trim = automatic;
    if (n == GUI_FMT_AUTO)
        n = 9 - ex;
    else if (n == GUI_FMT_FLOAT)
        n = 6 - ex;
    if (n < 0)
        n = 0;
    if (n > 300)
        n = 300;
    double r = n > 0 ? 0.5 / pow(10, n) : 0.5; /* the firmware's rounding */
    if (f > 0)
        f += r;
    if (f < 0)
        f -= r;
    size_t k = 0;
    double a = fabs(f);
    if (f < 0)
        t[k++] = '-';
    if (a >= 9.2e18) { /* past what an integer part holds: as printf has it */
        k += (size_t)snprintf(t + k, sizeof t - k, "%.0f", floor(a));
    } else {
        k += (size_t)snprintf(t + k, sizeof t - k, "%lld", (long long)a);
    }
    if (n > 0) {
        size_t dot = k;
        t[k++] = '.';
        double fr = a - floor(a);
        for (int i = 0; i < n && k < sizeof t - 1; i++) {
            fr *= 10;
            int d = (int)floor(fr);
            d = d < 0 ? 0 : d > 9 ? 9 : d;
            fr -= d;
            t[k++] = (char)('0' + d);
        }
        if (trim) { /* no trailing zeros, no lone point */
            while (k > dot + 1 && t[k - 1] == '0')
                k--;
            if (k == dot + 1)
                k = dot;
        }
    }
    t[k] = 0;
    snprintf(out, cap, "%s", t);
}
