/* info.c - MM.INFO( ) / MM.INFO$( ): the property registry other families
 * add to (bas_add_info), the dispatcher, and the core's own properties, with
 * MM.DEVICE$ and MM.VER. Answers as a PicoMite RP2350 VGA edition (firmware
 * 6.03.00) would, where a desktop has the same thing to say. */
#include "bas_int.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define INFO_NAME 40

struct info_prop {
    char name[INFO_NAME]; /* upper case, words separated by one blank */
    int words;
    bas_fun_fn fn;
    void *ud;
};

/* The edition raymite is (firmware fun_device for PICOMITEVGA on rp2350). */
#define DEVICE_NAME "PicoMiteVGA"
#define FIRMWARE_VERSION 6.03 /* "6.03.00" as MM.VER computes it */
/* The RP2350 VGA build's heap (configuration.h: HEAP_MEMORY_SIZE). */
#define HEAP_BYTES (168 * 1024)

int bas_add_info(bas_vm *vm, const char *name, bas_fun_fn fn, void *ud)
{
    char up[INFO_NAME];
    size_t n = strlen(name);
    if (!fn || n == 0 || n >= INFO_NAME || name[0] == ' ' || name[n - 1] == ' ')
        return -1;
    int words = 1;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)name[i];
        if (c == ' ') {
            if (name[i + 1] == ' ')
                return -1;
            words++;
        } else if (!(isalnum(c) || c == '_' || c == '.')) {
            return -1;
        }
        up[i] = (char)toupper(c);
    }
    up[n] = 0;
    for (int i = 0; i < vm->ninfos; i++)
        if (strcmp(vm->infos[i].name, up) == 0) {
            vm->infos[i].fn = fn;
            vm->infos[i].ud = ud;
            return 0;
        }
    if (vm->ninfos == vm->capinfos) {
        int cap = vm->capinfos ? vm->capinfos * 2 : 32;
        struct info_prop *p = realloc(vm->infos, (size_t)cap * sizeof *p);
        if (!p)
            return -1;
        vm->infos = p;
        vm->capinfos = cap;
    }
    struct info_prop *p = &vm->infos[vm->ninfos++];
    memcpy(p->name, up, n + 1);
    p->words = words;
    p->fn = fn;
    p->ud = ud;
    return 0;
}

void bas_info_free(bas_vm *vm)
{
    free(vm->infos);
    vm->infos = NULL;
    vm->ninfos = vm->capinfos = 0;
}

/* The manual's properties that only the device can answer (its pins,
 * peripherals, network and memory map), named in one clear error when no
 * family registered them; longer names first. */
static const char *const device_props[] = {
    "ADC DMA", "ADC", "SYSTEM I2C", "IP ADDRESS", "PIO RX DMA", "PIO TX DMA", "PWM COUNT",
    "PWM DUTY", "SPI SPEED", "TOUCH", "USB VID", "USB PID", "USB", "VALID CPU", "TCP PORT",
    "TCP REQUEST", "MAX CONNECTIONS", "WIFI STATUS", "TCPIP STATUS", "LCD320", "LCDPANEL",
    "SYSTEM HEAP", "SYSTICK", "WRITEBUFF", "FONT ADDRESS", "FONT POINTER", "MODBUFF ADDRESS",
    "MODBUFF", "PROGRAM", "BATTERY", "CHARGING", "PIN", "CALLTABLE", "FLASHTOP", "HEAPEND",
};

/* MM.INFO(name ...): the longest registered name that the tokens start
 * with. */
static bas_value fun_info(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    int best = -1;
    for (int i = 0; i < vm->ninfos; i++) {
        if (best >= 0 && vm->infos[i].words <= vm->infos[best].words)
            continue;
        if (bas_args_match(a, vm->infos[i].name))
            best = i;
    }
    if (best < 0) {
        for (size_t i = 0; i < sizeof device_props / sizeof device_props[0]; i++)
            if (bas_args_match(a, device_props[i]))
                bas_raisef(vm, "MM.INFO(%s) needs PicoMite hardware", device_props[i]);
        bas_raise(vm, "Invalid syntax");
    }
    bas_arg_words(a, vm->infos[best].name);
    return vm->infos[best].fn(vm, a, vm->infos[best].ud);
}

/* ---- the core's properties ----------------------------------------------- */

static bas_value info_device(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_string(DEVICE_NAME, strlen(DEVICE_NAME));
}

static bas_value info_version(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_float(FIRMWARE_VERSION);
}

/* seconds since the host's clock started (the CLI: since the run began) */
static bas_value info_uptime(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    return bas_float(bas_now_ms(vm) / 1000.0);
}

/* [compat] the free heap of the RP2350 VGA build less what the program's
 * arrays and strings take here: the layouts differ, so it is a model of
 * the figure, falling as the program allocates and never below 0 */
static bas_value info_heap(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    size_t used = vm->var_bytes;
    return bas_int(used >= HEAP_BYTES ? 0 : (int64_t)(HEAP_BYTES - used));
}

/* the VGA edition's default OPTION CPUSPEED, 252000 kHz, in Hz, as a string */
static bas_value info_cpuspeed(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_string("252000000", 9);
}

/* OPTION PLATFORM is not set on a fresh device */
static bas_value info_platform(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_string("", 0);
}

/* [compat] the flash chip's unique ID: one fixed value on every desktop */
static bas_value info_id(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_string("E6632C85934B5F2E", 16);
}

/* the highest GP number of an RP2350A (the Pico 2's chip) */
static bas_value info_max_gp(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_int(29);
}

/* MAXGLOBALVARS + MAXLOCALVARS of the RP2350 VGA build */
static bas_value info_max_vars(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_int(480 + 256);
}

static bas_value info_line(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    int li = bas_line_of(vm, vm->stmt_pc);
    char *buf = (char *)bas_alloc(vm, 16);
    if (li < 0)
        return bas_string("UNKNOWN", 7);
    if (vm->lines[li].src_no < 0)
        return bas_string("LIBRARY", 7);
    int n = snprintf(buf, 16, "%d", (int)vm->lines[li].src_no);
    return bas_string(buf, (size_t)n);
}

static bas_value info_errno(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    return bas_int(vm->errno_);
}

static bas_value info_errmsg(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    return bas_string(vm->errmsg, strlen(vm->errmsg));
}

/* the variables that exist now: globals and the locals in scope */
static bas_value info_varcnt(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a, (void)ud;
    int64_t n = vm->nlocals;
    for (const var *v = vm->globals; v; v = v->gnext)
        n++;
    return bas_int(n);
}

static bas_value info_boot(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_string("Power On", 8);
}

/* MM.INFO(OPTION name): the options a program sets, in the firmware's
 * words and case */
static bas_value info_option(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "BASE"))
        return bas_int(vm->opt_base);
    if (bas_arg_word(a, "ANGLE"))
        return vm->opt_degrees ? bas_string("DEGREES", 7) : bas_string("RADIANS", 7);
    if (bas_arg_word(a, "DEFAULT")) {
        switch (vm->opt_default) {
        case T_INT: return bas_string("Integer", 7);
        case T_FLT: return bas_string("Float", 5);
        case T_STR: return bas_string("String", 6);
        default: return bas_string("None", 4);
        }
    }
    if (bas_arg_word(a, "EXPLICIT"))
        return vm->opt_explicit ? bas_string("On", 2) : bas_string("Off", 3);
    if (bas_arg_word(a, "BREAK"))
        return bas_int(vm->opt_break);
    if (bas_arg_word(a, "AUTORUN"))
        return bas_string("Off", 3);
    if (bas_arg_word(a, "CONSOLE"))
        return bas_string("Both", 4); /* OPTION DISPLAY CONSOLE: the VGA default */
    bas_raise(vm, "Invalid syntax");
}

static bas_value fun_device_var(bas_vm *vm, bas_args *a, void *ud)
{
    return info_device(vm, a, ud);
}

static bas_value fun_ver(bas_vm *vm, bas_args *a, void *ud)
{
    return info_version(vm, a, ud);
}

int bas_info_register(bas_vm *vm)
{
    static const struct {
        const char *name;
        bas_fun_fn fn;
    } props[] = {
        {"DEVICE", info_device},     {"VERSION", info_version},
        {"UPTIME", info_uptime},     {"HEAP", info_heap},
        {"CPUSPEED", info_cpuspeed}, {"PLATFORM", info_platform},
        {"ID", info_id},             {"MAX GP", info_max_gp},
        {"MAX VARS", info_max_vars}, {"LINE", info_line},
        {"ERRNO", info_errno},       {"ERRMSG", info_errmsg},
        {"VARCNT", info_varcnt},     {"BOOT", info_boot},
        {"OPTION", info_option},
    };
    for (size_t i = 0; i < sizeof props / sizeof props[0]; i++)
        if (bas_add_info(vm, props[i].name, props[i].fn, NULL))
            return -1;
    if (bas_add_function(vm, "MM.INFO", fun_info, NULL, BAS_FN_BRACKETS) ||
        bas_add_function(vm, "MM.DEVICE$", fun_device_var, NULL, BAS_FN_BARE) ||
        bas_add_function(vm, "MM.VER", fun_ver, NULL, BAS_FN_BARE))
        return -1;
    return 0;
}
