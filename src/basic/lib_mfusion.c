/* lib_mfusion.c - MATH SENSORFUSION MADGWICK / MAHONY: one orientation
 * quaternion kept between calls (reset by RUN), updated from accelerometer,
 * gyroscope and (optional) magnetometer readings by Madgwick's gradient
 * descent filter or Mahony's complementary filter, and given back as
 * pitch, roll and yaw. The time step is the whole milliseconds since the
 * previous call (at most 1 s), as the firmware's millisecond counter. */
#include "lib_marr.h"

#include <math.h>
#include <string.h>

#define DEG_PER_RAD 57.2957795130823229

typedef struct reading {
    double a[3], g[3], m[3];
    int use_mag;
} reading;

/* The published forms of the two filters, followed where the firmware
 * follows them: the reference field of Madgwick's filter is the earth-frame
 * field's horizontal magnitude and vertical part, each used with the
 * "0.5 -" matrix terms (half the field, as in Madgwick's own code); Mahony's
 * integral adds the raw error each call (not times dt); and Mahony's
 * integration uses the freshly updated scalar part for the vector part. */

static int unit(double v[3])
{
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (n == 0.0)
        return 0;
    for (int i = 0; i < 3; i++)
        v[i] /= n;
    return 1;
}

/* Normalise q; a filter that diverged starts again from the identity. */
static void store(bas_vm *vm, double q[4])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!isfinite(n) || n == 0.0) {
        q[0] = 1.0;
        q[1] = q[2] = q[3] = 0.0;
    } else {
        for (int i = 0; i < 4; i++)
            q[i] /= n;
    }
    memcpy(vm->ahrs.q, q, sizeof vm->ahrs.q);
}

/* The earth-frame magnetic field h = q m q* (w, x, y, z = q[0..3]). */
static void earth_field(const double q[4], const double m[3], double h[3])
{
    double w = q[0], x = q[1], y = q[2], z = q[3];
    h[0] = m[0] * (w * w + x * x - y * y - z * z) + 2 * m[1] * (x * y - w * z) +
           2 * m[2] * (x * z + w * y);
    h[1] = 2 * m[0] * (x * y + w * z) + m[1] * (w * w - x * x + y * y - z * z) +
           2 * m[2] * (y * z - w * x);
    h[2] = 2 * m[0] * (x * z - w * y) + 2 * m[1] * (y * z + w * x) +
           m[2] * (w * w - x * x - y * y + z * z);
}

/* One Madgwick step; 0 when a reading or the gradient is zero (nothing
 * changes, as on the firmware). */
static int madgwick(bas_vm *vm, reading *r, double beta, double dt, double q[4])
{
    if (!unit(r->a) || (r->use_mag && !unit(r->m)))
        return 0;
    double w = q[0], x = q[1], y = q[2], z = q[3];
    /* objective f (sensor-frame gravity, then field, minus the readings)
     * and its Jacobian J; the step is J^T f normalised */
    double f[6], J[6][4];
    int rows = 3;
    f[0] = 2 * (x * z - w * y) - r->a[0];
    f[1] = 2 * (w * x + y * z) - r->a[1];
    f[2] = 2 * (0.5 - x * x - y * y) - r->a[2];
    double j3[3][4] = {{-2 * y, 2 * z, -2 * w, 2 * x},
                       {2 * x, 2 * w, 2 * z, 2 * y},
                       {0, -4 * x, -4 * y, 0}};
    memcpy(J, j3, sizeof j3);
    if (r->use_mag) {
        double h[3];
        earth_field(q, r->m, h);
        double bx = sqrt(h[0] * h[0] + h[1] * h[1]), bz = h[2];
        f[3] = bx * (0.5 - y * y - z * z) + bz * (x * z - w * y) - r->m[0];
        f[4] = bx * (x * y - w * z) + bz * (w * x + y * z) - r->m[1];
        f[5] = bx * (w * y + x * z) + bz * (0.5 - x * x - y * y) - r->m[2];
        double jm[3][4] = {
            {-bz * y, bz * z, -2 * bx * y - bz * w, -2 * bx * z + bz * x},
            {-bx * z + bz * x, bx * y + bz * w, bx * x + bz * z, -bx * w + bz * y},
            {bx * y, bx * z - 2 * bz * x, bx * w - 2 * bz * y, bx * x}};
        memcpy(J[3], jm, sizeof jm);
        rows = 6;
    }
    double s[4] = {0, 0, 0, 0};
    for (int k = 0; k < rows; k++)
        for (int i = 0; i < 4; i++)
            s[i] += J[k][i] * f[k];
    double n = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
    if (n == 0.0)
        return 0;
    /* q' = q (0, g) / 2 - beta * step */
    const double *g = r->g;
    double d[4] = {0.5 * (-x * g[0] - y * g[1] - z * g[2]), 0.5 * (w * g[0] + y * g[2] - z * g[1]),
                   0.5 * (w * g[1] - x * g[2] + z * g[0]), 0.5 * (w * g[2] + x * g[1] - y * g[0])};
    for (int i = 0; i < 4; i++)
        q[i] += (d[i] - beta * s[i] / n) * dt;
    store(vm, q);
    return 1;
}

static void cross(const double u[3], const double v[3], double out[3])
{
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
}

static int mahony(bas_vm *vm, reading *r, double kp, double ki, double dt, double q[4])
{
    if (!unit(r->a))
        return 0;
    double w = q[0], x = q[1], y = q[2], z = q[3];
    /* gravity as the orientation predicts it, in the sensor frame */
    double v[3] = {2 * (x * z - w * y), 2 * (w * x + y * z), w * w - x * x - y * y + z * z};
    double e[3];
    cross(r->a, v, e);
    if (r->use_mag) {
        if (!unit(r->m))
            return 0;
        double h[3];
        earth_field(q, r->m, h);
        double bx = sqrt(h[0] * h[0] + h[1] * h[1]), bz = h[2];
        /* the reference field (bx, 0, bz) back in the sensor frame */
        double fw[3] = {bx * (1 - 2 * (y * y + z * z)) + 2 * bz * (x * z - w * y),
                        2 * bx * (x * y - w * z) + 2 * bz * (w * x + y * z),
                        2 * bx * (w * y + x * z) + bz * (1 - 2 * (x * x + y * y))};
        double em[3];
        cross(r->m, fw, em);
        for (int i = 0; i < 3; i++)
            e[i] += em[i];
    }
    double g[3];
    for (int i = 0; i < 3; i++) {
        vm->ahrs.eint[i] = ki > 0.0 ? vm->ahrs.eint[i] + e[i] : 0.0;
        g[i] = r->g[i] + kp * e[i] + ki * vm->ahrs.eint[i];
    }
    double h = 0.5 * dt;
    double nw = w + (-x * g[0] - y * g[1] - z * g[2]) * h;
    double nx = x + (nw * g[0] + y * g[2] - z * g[1]) * h;
    double ny = y + (nw * g[1] - x * g[2] + z * g[0]) * h;
    double nz = z + (nw * g[2] + x * g[1] - y * g[0]) * h;
    q[0] = nw;
    q[1] = nx;
    q[2] = ny;
    q[3] = nz;
    store(vm, q);
    return 1;
}

/* Argument i: a float variable to receive an angle ("Invalid variable"
 * otherwise, as the firmware's check of its type). */
static void check_out(bas_vm *vm, bas_args *a, int i)
{
    if (bas_arg_var_type(a, i) != BAS_FLOAT)
        bas_raise(vm, "Invalid variable");
}

void bas_math_fusion(bas_vm *vm, bas_args *a)
{
    int madg = bas_arg_word(a, "MADGWICK");
    if (!madg && !bas_arg_word(a, "MAHONY"))
        bas_raise(vm, "Invalid command");
    int n = bas_arg_count(a);
    if (n < 12)
        bas_raise(vm, "Incorrect number of parameters");
    if (n > (madg ? 13 : 14))
        bas_raise(vm, "Argument count");
    double unit_angle = vm->opt_degrees ? DEG_PER_RAD : 1.0;
    reading r;
    for (int i = 0; i < 3; i++) {
        r.a[i] = bas_arg_float(a, i);
        r.g[i] = bas_arg_float(a, 3 + i) / unit_angle;
    }
    /* no magnetometer (mx left empty): the six-axis update */
    r.use_mag = bas_arg_present(a, 6);
    for (int i = 0; i < 3; i++)
        r.m[i] = bas_arg_present(a, 6 + i) ? bas_arg_float(a, 6 + i) : 0.0;
    for (int i = 9; i < 12; i++)
        check_out(vm, a, i);
    double p1 = madg ? 0.5 : 10.0, p2 = 0.0;
    if (n >= 13)
        p1 = bas_arg_float(a, 12);
    if (n >= 14)
        p2 = bas_arg_float(a, 13);
    int64_t now = (int64_t)floor(bas_now_ms(vm));
    int64_t ticks = now - vm->ahrs.last_ms;
    vm->ahrs.last_ms = now;
    double dt = ticks < 0 ? 0.0 : ticks > 1000 ? 1.0 : (double)ticks / 1000.0;
    double q[4];
    memcpy(q, vm->ahrs.q, sizeof q);
    if (!(madg ? madgwick(vm, &r, p1, dt, q) : mahony(vm, &r, p1, p2, dt, q)))
        return;
    double w = q[0], x = q[1], y = q[2], z = q[3];
    double sp = 2 * (w * y - z * x);
    sp = sp > 1.0 ? 1.0 : sp < -1.0 ? -1.0 : sp;
    double pitch = asin(sp);
    double roll = atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    double yaw = atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    bas_arg_store(a, 9, bas_float(pitch * unit_angle));
    bas_arg_store(a, 10, bas_float(roll * unit_angle));
    bas_arg_store(a, 11, bas_float(yaw * unit_angle));
}
