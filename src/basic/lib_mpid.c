/* lib_mpid.c - MATH PID INIT / START / STOP and MATH(PID ...): up to 8
 * PID controllers whose callback SUB runs every sample time T as an
 * interrupt, and which compute their output from the parameter array the
 * program keeps (manual: elements 0-8 the settings Kp, Ki, Kd, tau, limMin,
 * limMax, limMinInt, limMaxInt, T in seconds; 9-13 the controller's memory,
 * written back into the array). The controller is the usual discrete one:
 * trapezoidal integral clamped to its limits, a band-limited derivative of
 * the measurement, the sum clamped to the output limits. */
#include "lib_marr.h"

#include <stdio.h>
#include <string.h>

enum { KP, KI, KD, TAU, LIM_MIN, LIM_MAX, LIM_MIN_INT, LIM_MAX_INT, T_S, INTEGRATOR, PREV_ERROR,
       DIFFERENTIATOR, PREV_MEASUREMENT, OUT, NPARAMS };

static int channel(bas_args *a, int i)
{
    return (int)bas_arg_int(a, i, 1, 8);
}

/* The channel's parameter array, looked up again each time (it is the
 * program's own array: ERASE or a new RUN must not leave a stale pointer). */
static double *params(bas_vm *vm, const struct pidchan *c)
{
    bas_var v;
    if (!bas_global_var(vm, c->name, strlen(c->name), &v) || v.type != 'f' || v.ndim != 1 ||
        v.count != NPARAMS)
        bas_raise(vm, "Argument 2 must be a 14 element floating point array");
    return v.data;
}

static void pid_init(bas_vm *vm, bas_args *a)
{
    if (bas_arg_count(a) != 3)
        bas_raise(vm, "Syntax");
    int ch = channel(a, 0);
    bas_array p;
    if (bas_marr(vm, a, 1, 2, MA_FLT, 1, &p) != NPARAMS)
        bas_raise(vm, "Argument 2 must be a 14 element floating point array");
    bas_var g;
    /* [compat] the firmware keeps a pointer to any array; the callback
     * runs long after INIT, so here it must be a global one */
    if (!bas_global_var(vm, p.name, strlen(p.name), &g) || g.data != (void *)p.floats)
        bas_raise(vm, "Argument 2 must be a global array");
    if (p.floats[T_S] < 0.001)
        bas_raise(vm, "Invalid update rate");
    int h = bas_arg_interrupt(a, 2);
    struct pidchan *c = &vm->pid[ch];
    if (c->active)
        bas_cancel_interrupt(vm, c->handle);
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "%s", p.name);
    c->handle = h;
    c->init = 1;
}

void bas_math_pid(bas_vm *vm, bas_args *a)
{
    if (bas_arg_word(a, "INIT")) {
        pid_init(vm, a);
        return;
    }
    int start = bas_arg_word(a, "START");
    if (!start && !bas_arg_word(a, "STOP"))
        bas_raise(vm, "Syntax");
    bas_arg_check(a, 1, 1);
    struct pidchan *c = &vm->pid[channel(a, 0)];
    if (!c->init)
        bas_raise(vm, "Channel not initialised");
    if (start) {
        /* [compat] the firmware waits T milliseconds before the first
         * call (T * 1000 us) and T seconds between calls; the manual's T
         * is seconds, used for both here */
        double t_ms = params(vm, c)[T_S] * 1000.0;
        bas_post_interrupt_every(vm, c->handle, bas_clock_ms(vm) + t_ms, t_ms);
        c->active = 1;
    } else {
        bas_cancel_interrupt(vm, c->handle);
        memset(c, 0, sizeof *c);
    }
}

static double clamp(double v, double lo, double hi)
{
    return v > hi ? hi : v < lo ? lo : v;
}

/* MATH(PID channel, setpoint, measurement): one controller step. */
bas_value bas_math_pid_fn(bas_vm *vm, bas_args *a)
{
    if (bas_arg_count(a) != 3)
        bas_lib_syntax(vm);
    struct pidchan *c = &vm->pid[channel(a, 0)];
    double sp = bas_arg_float(a, 1), meas = bas_arg_float(a, 2);
    if (!c->init)
        bas_raise(vm, "Channel not configured");
    if (!c->active)
        bas_raise(vm, "Channel not active");
    double *p = params(vm, c);
    double err = sp - meas, t = p[T_S];
    p[INTEGRATOR] = clamp(p[INTEGRATOR] + 0.5 * p[KI] * t * (err + p[PREV_ERROR]), p[LIM_MIN_INT],
                          p[LIM_MAX_INT]);
    p[DIFFERENTIATOR] = -(2.0 * p[KD] * (meas - p[PREV_MEASUREMENT]) +
                          (2.0 * p[TAU] - t) * p[DIFFERENTIATOR]) /
                        (2.0 * p[TAU] + t);
    p[OUT] = clamp(p[KP] * err + p[INTEGRATOR] + p[DIFFERENTIATOR], p[LIM_MIN], p[LIM_MAX]);
    p[PREV_ERROR] = err;
    p[PREV_MEASUREMENT] = meas;
    return bas_float(p[OUT]);
}
