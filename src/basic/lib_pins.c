/* lib_pins.c - the simulated I/O pins of docs/pins.md (SETPIN, PIN(),
 * PIN() =, PORT(), PORT() =, PWM, SERVO, PULSE: checked as the firmware
 * checks them, acting on a pin table, printing nothing) and the one clear
 * error of every other hardware command ("I2C needs PicoMite hardware").
 * Pins are the RP2350A's GP0-GP29, named by physical pin number or GPn. */
#include "lib.h"

#include <ctype.h>
#include <string.h>

enum { P_OFF, P_DIN, P_DOUT, P_AIN, P_ARAW, P_COUNT, P_INT, P_PWM };

/* physical pin of GPn (the firmware's PINMAP for the RP2350A) */
static const uint8_t gp_pin[30] = {1,  2,  4,  5,  6,  7,  9,  10, 11, 12, 14, 15, 16, 17, 19,
                                   20, 21, 22, 24, 25, 26, 27, 29, 41, 42, 43, 31, 32, 34, 44};

static int pin_gp(int pin)
{
    for (int g = 0; g < 30; g++)
        if (gp_pin[g] == pin)
            return g;
    return -1;
}

static int atoi_n(const char *s, size_t n)
{
    int v = 0;
    for (size_t i = 0; i < n && isdigit((unsigned char)s[i]); i++)
        v = v * 10 + (s[i] - '0');
    return v;
}

_Noreturn static void needs_hw(bas_vm *vm, const char *what)
{
    bas_raisef(vm, "%s needs PicoMite hardware", what);
}

/* A pin argument: GPn written bare, a number (physical pin) or a string
 * "GPn". Returns the GP number; "Invalid pin" / "Invalid GPIO" as the
 * firmware. */
static int pin_arg(bas_vm *vm, bas_args *a, int i)
{
    size_t n;
    const char *t = bas_arg_text(a, i, &n);
    int gp = -1;
    if (t && n >= 3 && n <= 4 && toupper((unsigned char)t[0]) == 'G' &&
        toupper((unsigned char)t[1]) == 'P' && isdigit((unsigned char)t[2]) &&
        (n == 3 || isdigit((unsigned char)t[3]))) {
        gp = atoi_n(t + 2, n - 2);
        if (gp > 29)
            bas_raise(vm, "Invalid GPIO");
        return gp;
    }
    bas_value v = bas_arg_value(a, i);
    if (v.type == BAS_STRING) {
        if (v.len >= 3 && v.len <= 4 && toupper((unsigned char)v.s[0]) == 'G' &&
            toupper((unsigned char)v.s[1]) == 'P' && isdigit((unsigned char)v.s[2]) &&
            (v.len == 3 || isdigit((unsigned char)v.s[3]))) {
            gp = atoi_n(v.s + 2, v.len - 2);
            if (gp > 29)
                bas_raise(vm, "Invalid GPIO");
            return gp;
        }
        bas_raise(vm, "Invalid pin string");
    }
    int64_t p = v.type == BAS_INTEGER ? v.i : bas_f2i(vm, v.f);
    gp = p >= 0 && p < 64 ? pin_gp((int)p) : -1;
    if (gp < 0)
        bas_raise(vm, "Invalid pin");
    return gp;
}

_Noreturn static void pin_err(bas_vm *vm, int gp, const char *what)
{
    bas_raisef(vm, "Pin %d/GP%d is %s", gp_pin[gp], gp, what);
}

static int pin_read(bas_vm *vm, int gp)
{
    switch (vm->lib_pin_mode[gp]) {
    case P_DOUT:
        return vm->lib_pin_level[gp];
    case P_DIN:
    case P_INT:
        /* nothing drives the pin: it reads its pull-up or pull-down */
        return vm->lib_pin_pull[gp] == 1;
    case P_COUNT:
    case P_AIN:
    case P_ARAW:
        return 0;
    default:
        pin_err(vm, gp, "not an input");
    }
}

/* ---- SETPIN ------------------------------------------------------------- */

static void cmd_setpin(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n < 2)
        bas_raise(vm, "Argument count");
    static const char *const buses[] = {"COM1", "COM2", "I2C", "I2C2", "SPI", "SPI2",
                                        "PIO0", "PIO1", "PIO2", "IR", "HEARTBEAT", "FFIN"};
    for (int k = 0; k < n; k++)
        for (size_t b = 0; b < sizeof buses / sizeof buses[0]; b++)
            if (bas_arg_is(a, k, buses[b]))
                needs_hw(vm, "SETPIN for this function");
    int gp = pin_arg(vm, a, 0);
    int mode, pull = 0;
    if (bas_arg_is(a, 1, "OFF"))
        mode = P_OFF;
    else if (bas_arg_is(a, 1, "DIN"))
        mode = P_DIN;
    else if (bas_arg_is(a, 1, "DOUT"))
        mode = P_DOUT;
    else if (bas_arg_is(a, 1, "AIN"))
        mode = P_AIN;
    else if (bas_arg_is(a, 1, "ARAW"))
        mode = P_ARAW;
    else if (bas_arg_is(a, 1, "FIN") || bas_arg_is(a, 1, "PIN") || bas_arg_is(a, 1, "CIN"))
        mode = P_COUNT;
    else if (bas_arg_is(a, 1, "INTH") || bas_arg_is(a, 1, "INTL") || bas_arg_is(a, 1, "INTB"))
        mode = P_INT;
    else {
        size_t tl;
        const char *t = bas_arg_text(a, 1, &tl);
        if (t && tl >= 5 && tl <= 6 && !strncmp(t, "PWM", 3))
            mode = P_PWM;
        else if (bas_arg_present(a, 1) && !bas_arg_is_word(a, 1) &&
                 bas_arg_int(a, 1, 0, 99) == 0)
            mode = P_OFF;
        else
            bas_raise(vm, "Invalid configuration");
    }
    if (mode == P_DIN || mode == P_INT) {
        int oi = mode == P_DIN ? 2 : 3;
        if (n > oi) {
            if (bas_arg_is(a, oi, "PULLUP"))
                pull = 1;
            else if (bas_arg_is(a, oi, "PULLDOWN"))
                pull = 2;
            else if (!bas_arg_is(a, oi, "NOPULL"))
                bas_raise(vm, "Invalid configuration");
        }
        if (mode == P_INT && n < 3)
            bas_raise(vm, "Argument count");
    } else if (mode == P_DOUT) {
        if (n > 3 || (n == 3 && !bas_arg_is(a, 2, "OC")))
            bas_raise(vm, "Invalid configuration");
    } else if (n > 2 && mode != P_COUNT) {
        bas_raise(vm, "Argument count");
    }
    vm->lib_pin_mode[gp] = (uint8_t)mode;
    vm->lib_pin_pull[gp] = (uint8_t)pull;
}

/* ---- PIN() and PIN() = --------------------------------------------------- */

static bas_value fn_pin(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    bas_arg_check(a, 1, 1);
    if (bas_arg_is(a, 0, "TEMP") || bas_arg_is(a, 0, "BOOTSEL"))
        needs_hw(vm, "PIN(TEMP) and PIN(BOOTSEL)");
    int gp = pin_arg(vm, a, 0);
    int mode = vm->lib_pin_mode[gp];
    int v = pin_read(vm, gp);
    if (mode == P_AIN)
        return bas_float(0);
    return bas_int(v);
}

/* The tokens of "(args) = value": the bracket's arguments and the value. */
static bas_args *bracket_assign(bas_vm *vm, bas_args *a, int *val_pc, int *end)
{
    int pc;
    bas_args_range(a, &pc, end);
    if (pc >= *end || vm->toks[pc].k != TK_LP)
        bas_lib_syntax(vm);
    int rp = bas_match_rp(vm, pc);
    if (rp + 2 >= *end + 1 || !(vm->toks[rp + 1].k == TK_OP && vm->toks[rp + 1].x == OP_EQ) ||
        rp + 2 >= *end)
        bas_lib_syntax(vm);
    *val_pc = rp + 2;
    return bas_args_sub(a, pc + 1, rp);
}

static int64_t eval_to(bas_vm *vm, int pc, int end)
{
    val v;
    int p = pc;
    bas_eval(vm, &p, &v);
    if (p != end)
        bas_raise(vm, "Expression syntax");
    return bas_toint(vm, &v);
}

static void set_out(bas_vm *vm, int gp, int on)
{
    int mode = vm->lib_pin_mode[gp];
    if (mode != P_OFF && mode != P_DOUT) {
        if (mode == P_COUNT)
            return; /* the firmware lets a program zero a counter */
        pin_err(vm, gp, "not an output");
    }
    vm->lib_pin_level[gp] = (uint8_t)(on != 0);
}

static void cmd_pin(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int vp, end;
    bas_args *in = bracket_assign(vm, a, &vp, &end);
    bas_arg_check(in, 1, 1);
    int gp = pin_arg(vm, in, 0);
    set_out(vm, gp, eval_to(vm, vp, end) != 0);
}

/* ---- PORT(start, count [, start, count ...]) ----------------------------- */

static int port_pins(bas_vm *vm, bas_args *a, int *gps)
{
    int n = bas_arg_count(a);
    if (n < 2 || n % 2)
        bas_raise(vm, "Argument count");
    int k = 0;
    for (int i = 0; i < n; i += 2) {
        int gp = pin_arg(vm, a, i);
        int64_t c = bas_arg_int(a, i + 1, 1, 30);
        for (int64_t j = 0; j < c; j++) {
            if (gp + j > 29 || k >= 64)
                bas_raise(vm, "Invalid pin");
            gps[k++] = gp + (int)j;
        }
    }
    return k;
}

static bas_value fn_port(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int gps[64], k = port_pins(vm, a, gps);
    int64_t v = 0;
    for (int i = 0; i < k; i++)
        v |= (int64_t)pin_read(vm, gps[i]) << i;
    return bas_int(v);
}

static void cmd_port(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int vp, end;
    bas_args *in = bracket_assign(vm, a, &vp, &end);
    int gps[64], k = port_pins(vm, in, gps);
    int64_t v = eval_to(vm, vp, end);
    for (int i = 0; i < k; i++)
        set_out(vm, gps[i], (int)((v >> i) & 1));
}

/* ---- PWM, SERVO, PULSE ------------------------------------------------------ */

/* the firmware's clock at its VGA default, in kHz */
#define CPU_KHZ 252000.0

static void check_freq(bas_vm *vm, double f)
{
    if (!(f > 0) || f > CPU_KHZ / 4 * 1000)
        bas_raise(vm, "Invalid frequency");
    double wrap = CPU_KHZ * 1000 / f;
    int div = 1;
    while (wrap > 65535) {
        wrap /= 2;
        div <<= 1;
    }
    if (div > 256)
        bas_raise(vm, "Invalid frequency");
}

static void cmd_pwm(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "SYNC")) {
        for (int i = 0, n = bas_arg_count(a); i < n; i++)
            if (bas_arg_present(a, i))
                bas_arg_float(a, i);
        return;
    }
    int n = bas_arg_count(a);
    if (n < 2)
        bas_lib_syntax(vm);
    bas_arg_int(a, 0, 0, 7);
    if (bas_arg_is(a, 1, "OFF")) {
        if (n != 2)
            bas_lib_syntax(vm);
        return;
    }
    if (n < 3)
        bas_lib_syntax(vm);
    int phase = 1;
    if (n >= 5 && bas_arg_present(a, 4))
        phase += (int)bas_arg_int(a, 4, 0, 1);
    if (n >= 6)
        bas_arg_int(a, 5, 0, 1);
    if (n > 6)
        bas_raise(vm, "Argument count");
    check_freq(vm, bas_arg_float(a, 1) * phase);
    for (int i = 2; i < 4 && i < n; i++)
        if (bas_arg_present(a, i)) {
            double d = bas_arg_float(a, i);
            if (d > 100 || d < -100)
                bas_lib_syntax(vm);
        }
}

static void cmd_servo(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int n = bas_arg_count(a);
    if (n < 2)
        bas_lib_syntax(vm);
    bas_arg_int(a, 0, 0, 7);
    if (bas_arg_is(a, 1, "OFF"))
        return;
    if (n > 3)
        bas_raise(vm, "Argument count");
    for (int i = 1; i < n; i++)
        if (bas_arg_present(a, i)) {
            double p = bas_arg_float(a, i);
            if (p < -120 || p > 120)
                bas_lib_syntax(vm);
        }
}

static void cmd_pulse(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    bas_arg_check(a, 2, 2);
    int gp = pin_arg(vm, a, 0);
    double w = bas_arg_float(a, 1);
    if (vm->lib_pin_mode[gp] != P_DOUT)
        pin_err(vm, gp, "not an output");
    if (w < 0)
        bas_raise(vm, "Number out of bounds");
    /* the pulse inverts the pin and restores it: the level is unchanged */
}

/* ---- everything that needs the device ---------------------------------- */

static void cmd_hw(bas_vm *vm, bas_args *a, void *ud)
{
    const char *what = ud;
    /* the firmware's two-word tokens WII CLASSIC and WII NUNCHUCK: the
     * Wii controllers on I2C */
    if (strcmp(what, "WII") == 0) {
        if (bas_arg_word(a, "CLASSIC"))
            what = "WII CLASSIC";
        else if (bas_arg_word(a, "NUNCHUCK"))
            what = "WII NUNCHUCK";
    }
    needs_hw(vm, what);
}

static bas_value fn_hw(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a;
    needs_hw(vm, (const char *)ud);
}

static const char *const hw_commands[] = {
    "ADC", "IR", "DEVICE", "BITBANG", "I2C", "I2C2", "RTC", "WATCHDOG", "CPU", "ONEWIRE",
    "SPI", "SPI2", "WS2812", "KEYPAD", "HUMID", "LCD", "WII", "SYNC", "PIO", "BACKLIGHT",
    "WEB", "CONFIGURE", "RAM", "YMODEM", "STEPPER", "XMODEM", "I2CLCD", "BITSTREAM",
    "ONESHOT", "SLEW", "TMC22XX", "CSUB", "TEMPR", "STAR",
};
/* The PIO assembler words of the firmware's command table. On the device
 * they assemble one line of the program a _PROGRAM opened (outside one the
 * firmware says "Missing Program statement"); either way they load PIO
 * state machines, so here each stops with the hardware error, naming the
 * word as the firmware's table spells its two-word forms. As on the
 * firmware they are commands at the start of a statement (SET = 1 is not
 * an assignment there either). */
static const char *const pio_words[] = {"_WRAP", "_LINE", "_PROGRAM", "_END", "_SIDE", "_LABEL",
                                        "JMP",   "WAIT",  "IN",       "OUT",  "PUSH",  "PULL",
                                        "MOV",   "NOP",   "IRQ",      "SET"};

static void cmd_pio_word(bas_vm *vm, bas_args *a, void *ud)
{
    const char *w = ud;
    static const char *const irq_forms[] = {"SET", "WAIT", "CLEAR", "NOWAIT", "PREV", "NEXT"};
    const char *second = NULL;
    if (!strcmp(w, "_WRAP") && bas_arg_word(a, "TARGET"))
        second = "TARGET";
    else if (!strcmp(w, "_END") || !strcmp(w, "_SIDE")) {
        /* only "_END PROGRAM" and "_SIDE SET" are in the table: a bare
         * _END or _SIDE is an unknown name, as on the firmware */
        second = w[1] == 'E' ? "PROGRAM" : "SET";
        if (!bas_arg_word(a, second))
            bas_raise(vm, "Unknown command");
    } else if (!strcmp(w, "IRQ"))
        for (size_t i = 0; i < sizeof irq_forms / sizeof irq_forms[0] && !second; i++)
            if (bas_arg_word(a, irq_forms[i]))
                second = irq_forms[i];
    if (second)
        bas_raisef(vm, "%s %s needs PicoMite hardware", w, second);
    needs_hw(vm, w);
}

/* "GPn" / "GPnn" at t[0..n): n (any two digits), else -1 */
static int gp_name(const char *t, size_t n)
{
    if (!t || n < 3 || n > 4 || toupper((unsigned char)t[0]) != 'G' ||
        toupper((unsigned char)t[1]) != 'P' || !isdigit((unsigned char)t[2]) ||
        (n == 4 && !isdigit((unsigned char)t[3])))
        return -1;
    return atoi_n(t + 2, n - 2);
}

/* MM.INFO(PINNO GPn) / MM.INFO(PINNO "GPn"): the physical pin of GPn. A
 * name that is not GPn is a syntax error, a GP with no pin on the module
 * (the wireless chip's GP23-25, 29) "Invalid pin", as the firmware. */
static bas_value info_pinno(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    size_t n;
    const char *t = bas_arg_text(a, 0, &n);
    int gp = gp_name(t, n);
    if (gp < 0) {
        bas_value v = bas_arg_value(a, 0);
        if (v.type != BAS_STRING)
            bas_raise(vm, "Syntax error");
        gp = gp_name(v.s, v.len);
        if (gp < 0 && !(v.len >= 2 && toupper((unsigned char)v.s[0]) == 'G' &&
                        toupper((unsigned char)v.s[1]) == 'P'))
            bas_raise(vm, "Syntax error");
    }
    if (gp < 0 || gp > 29 || gp_pin[gp] > 40)
        bas_raise(vm, "Invalid pin");
    return bas_int(gp_pin[gp]);
}

static const char *const hw_functions[] = {"TEMPR", "SPI", "PIO", "SPI2", "DISTANCE",
                                           "PULSIN", "GPS", "JSON$"};

int bas_lib_pins_register(bas_vm *vm)
{
    int r = bas_add_command(vm, "SETPIN", cmd_setpin, NULL) |
            bas_add_function(vm, "PIN", fn_pin, NULL, BAS_FN_BRACKETS) |
            bas_add_command(vm, "PIN", cmd_pin, NULL) |
            bas_add_function(vm, "PORT", fn_port, NULL, BAS_FN_BRACKETS) |
            bas_add_command(vm, "PORT", cmd_port, NULL) |
            bas_add_command(vm, "PWM", cmd_pwm, NULL) |
            bas_add_command(vm, "SERVO", cmd_servo, NULL) |
            bas_add_command(vm, "PULSE", cmd_pulse, NULL) |
            bas_add_info(vm, "PINNO", info_pinno, NULL);
    for (size_t i = 0; i < sizeof hw_commands / sizeof hw_commands[0]; i++)
        r |= bas_add_command(vm, hw_commands[i], cmd_hw, (void *)hw_commands[i]);
    for (size_t i = 0; i < sizeof pio_words / sizeof pio_words[0]; i++)
        r |= bas_add_command(vm, pio_words[i], cmd_pio_word, (void *)pio_words[i]);
    for (size_t i = 0; i < sizeof hw_functions / sizeof hw_functions[0]; i++)
        r |= bas_add_function(vm, hw_functions[i], fn_hw, (void *)hw_functions[i],
                              BAS_FN_BRACKETS);
    return r;
}

void bas_lib_pins_reset(bas_vm *vm)
{
    memset(vm->lib_pin_mode, 0, sizeof vm->lib_pin_mode);
    memset(vm->lib_pin_level, 0, sizeof vm->lib_pin_level);
    memset(vm->lib_pin_pull, 0, sizeof vm->lib_pin_pull);
}
