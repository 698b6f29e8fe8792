/* cmd_gamepad.c - game controllers (Game_Input_Devices_Manual.md): the
 * DEVICE() function (GAMEPAD from the platform's pads, MOUSE through
 * cmd_mouse.c, the Wii controllers) and the USB editions' GAMEPAD command. The window maps SDL
 * game controllers to the HID channels, a headless run the key script's
 * PADn items (plat.h). */
#include "bind_int.h"

#include <string.h>
#include <strings.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* The parameter of DEVICE(GAMEPAD n, p): a bare word as the firmware
 * reads it, or a string as the manual writes it ("B"). */
static const char *param(bas_args *a, int i, size_t *len)
{
    if (bas_arg_is_word(a, i))
        return bas_arg_text(a, i, len);
    return bas_arg_str(a, i, len);
}

static bool is(const char *t, size_t len, const char *w)
{
    return len == strlen(w) && strncasecmp(t, w, len) == 0;
}

/* DEVICE(GAMEPAD n, p): unknown parameters read 0, as on the device. */
static bas_value dev_gamepad(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    (void)vm;
    bas_arg_check(a, 2, 2);
    int n = (int)bas_arg_int(a, 0, 1, PLAT_PADS);
    size_t len = 0;
    const char *t = param(a, 1, &len);
    plat_pad pd;
    plat_pad_get(b->plat, n, &pd);
    if (is(t, len, "RAW"))
        /* the HID report of a USB edition; SDL gives no raw report */
        return bas_string("", 0);
    static const char *const names[] = {"LX", "LY", "RX", "RY", "L", "R", "B", "T"};
    int v[] = {pd.lx, pd.ly, pd.rx, pd.ry, pd.l, pd.r, (int)pd.buttons, pd.type};
    for (int i = 0; i < 8; i++)
        if (is(t, len, names[i]))
            return bas_int(v[i]);
    /* H (hat), GX..AZ (PS4 motion): no such sensor on these pads */
    return bas_int(0);
}

static bas_value fun_device(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (bas_arg_word(a, "GAMEPAD"))
        return dev_gamepad(vm, a, b);
    if (bas_arg_word(a, "MOUSE"))
        return bind_dev_mouse(vm, a, b);
    /* the Wii controllers are opened with WII / NUNCHUCK OPEN on I2C
     * pins, which a desktop has not: never open */
    if (bas_arg_word(a, "WII") || bas_arg_word(a, "CLASSIC") || bas_arg_word(a, "NUNCHUCK"))
        bas_error(vm, "Not open");
    bas_error(vm, "Invalid syntax");
}

void bind_pad_poll(bind_ctx *b)
{
    if (!b->plat || !b->vm)
        return;
    for (int n = 1; n <= PLAT_PADS; n++) {
        if (!b->pad_irq[n])
            continue;
        plat_pad pd;
        plat_pad_get(b->plat, n, &pd);
        /* fires when (new XOR old) AND mask is not 0 */
        if ((pd.buttons ^ b->pad_last[n]) & b->pad_mask[n])
            bas_post_interrupt(b->vm, b->pad_irq[n] - 1, 0.0);
        b->pad_last[n] = pd.buttons;
    }
}

static int counts(bas_vm *vm, bas_args *a, int max, unsigned ok)
{
    int n = bas_arg_count(a);
    if (n > max)
        bas_error(vm, "Argument count");
    if (!(ok & (1u << n)))
        bas_error(vm, "Invalid syntax");
    return n;
}

/* GAMEPAD INTERRUPT ENABLE n, routine [, mask] / INTERRUPT DISABLE n /
 * HAPTIC / COLOUR / MONITOR / CONFIGURE. [compat] GAMEPAD is a command of
 * the USB editions; raymite has it in every run, since its pads come from
 * SDL or the key script. */
static void cmd_gamepad(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    if (bas_arg_words(a, "INTERRUPT ENABLE")) {
        int na = counts(vm, a, 3, 1u << 2 | 1u << 3);
        int n = (int)bas_arg_int(a, 0, 1, PLAT_PADS);
        int h = bas_arg_interrupt(a, 1);
        unsigned mask = na == 3 ? (unsigned)bas_arg_int(a, 2, 0, 0xFFFF) : 0xFFFF;
        plat_pad pd;
        plat_pad_get(b->plat, n, &pd);
        b->pad_irq[n] = h + 1;
        b->pad_mask[n] = mask;
        b->pad_last[n] = pd.buttons;
    } else if (bas_arg_words(a, "INTERRUPT DISABLE")) {
        bas_arg_check(a, 1, 1);
        b->pad_irq[bas_arg_int(a, 0, 1, PLAT_PADS)] = 0;
    } else if (bas_arg_word(a, "HAPTIC")) {
        counts(vm, a, 3, 1u << 3);
        bas_arg_int(a, 0, 1, PLAT_PADS);
        /* the firmware drives motors and the light bar of a PS4 pad only;
         * the pads here are "Xbox-style" (type 131) */
        bas_error(vm, "PS4 only");
    } else if (bas_arg_word(a, "COLOUR") || bas_arg_word(a, "COLOR")) {
        counts(vm, a, 2, 1u << 2);
        bas_arg_int(a, 0, 1, PLAT_PADS);
        bas_error(vm, "PS4 only");
    } else if (bas_arg_word(a, "MONITOR") || bas_arg_word(a, "CONFIGURE")) {
        bas_error(vm, "Not applicable here: SDL maps every game controller's buttons");
    } else {
        bas_error(vm, "Invalid syntax");
    }
}

int bind_gamepad_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_function(vm, "DEVICE", fun_device, b, BAS_FN_BRACKETS) ||
                   bas_add_command(vm, "GAMEPAD", cmd_gamepad, b)
               ? -1
               : 0;
}
