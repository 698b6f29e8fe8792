/* cmd_mouse.c - the mouse (the main manual's MOUSE and DEVICE(MOUSE ...),
 * Game_Input_Devices_Manual.md): the window's pointer, or the key script's
 * MOUSE items headless (plat.h), as the USB editions' mouse on HID channel
 * 2. The firmware's table is followed for what a channel reads; its USB
 * code (input/KeyboardMap.c, read for behaviour) for the wheel count and
 * the double click. */
#include "bind_int.h"

#include <string.h>
#include <strings.h>

#define MOUSE_CH 2          /* the channel a mouse is given */
#define DOUBLE_CLICK_MS 500 /* the firmware's window for a double click */

static bind_ctx *ctx(void *ud)
{
    return ud;
}

void bind_mouse_reset(bind_ctx *b)
{
    struct bind_mouse *m = &b->mouse;
    memset(m->irq, 0, sizeof m->irq);
    m->open = false;
}

/* The pointer's state into what DEVICE() reads, as one USB report is
 * taken on the device: a new position replaces the old (MOUSE SET holds
 * until the pointer moves again), the wheel adds its turn, and a second
 * left press within 500 ms of the release that followed a press within
 * 500 ms is a double click. Returns whether the left button went down. */
static bool follow(bind_ctx *b)
{
    struct bind_mouse *m = &b->mouse;
    plat_mouse pm;
    plat_mouse_get(b->plat, &pm);
    if (!pm.connected)
        return false;
    unsigned bt = pm.buttons & 7;
    if (pm.x == m->px && pm.y == m->py && pm.wheel == m->pwheel && bt == m->buttons)
        return false;
    if (pm.x != m->px || pm.y != m->py) {
        int w = b->gfx.hres, h = b->gfx.vres;
        m->x = pm.x < 0 ? 0 : pm.x >= w ? w - 1 : pm.x;
        m->y = pm.y < 0 ? 0 : pm.y >= h ? h - 1 : pm.y;
    }
    m->wheel += pm.wheel - m->pwheel;
    double now = plat_now_ms(b->plat);
    if (now - m->click_ms > DOUBLE_CLICK_MS) {
        m->click = 0;
        m->dbl = false;
    }
    bool left = bt & 1, pressed = left && !(m->buttons & 1);
    if (m->click == 0 && left) {
        m->click = 1;
        m->click_ms = now;
    } else if (m->click == 1 && !left) {
        m->click = 2;
        m->click_ms = now;
    } else if (m->click == 2 && left) {
        m->click = 3;
        m->click_ms = now;
        m->dbl = true;
    }
    m->px = pm.x;
    m->py = pm.y;
    m->pwheel = pm.wheel;
    m->buttons = bt;
    return pressed;
}

void bind_mouse_poll(bind_ctx *b)
{
    /* only with MOUSE INTERRUPT set: following the pointer reads the
     * platform's input, which the browser takes as the program reading the
     * keyboard (Esc then no longer stops a program that never reads it) */
    if (!b->plat || !b->vm || !b->mouse.irq[MOUSE_CH])
        return;
    /* the manual: the routine runs when the left button is pressed */
    if (follow(b) && b->mouse.irq[MOUSE_CH])
        bas_post_interrupt(b->vm, b->mouse.irq[MOUSE_CH] - 1, 0.0);
}

/* The parameter letter: a bare word as the firmware reads it, or a
 * string as the manual writes some ("X"). */
static const char *param(bas_args *a, int i, size_t *len)
{
    if (bas_arg_is_word(a, i))
        return bas_arg_text(a, i, len);
    return bas_arg_str(a, i, len);
}

/* DEVICE(MOUSE n, p): X Y L R M W B D T; unknown letters `Invalid
 * syntax`, as on the device. Channels other than 2 have no mouse and
 * read 0. */
bas_value bind_dev_mouse(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 2, 2);
    int n = (int)bas_arg_int(a, 0, 1, PLAT_PADS);
    size_t len = 0;
    const char *t = param(a, 1, &len);
    static const char letters[] = "XYLRMWBDT";
    const char *at = len == 1 ? strchr(letters, t[0] & ~0x20) : NULL;
    if (!at || !t[0])
        bas_error(vm, "Invalid syntax");
    struct bind_mouse *m = &b->mouse;
    if (n != MOUSE_CH)
        return bas_int(0);
    if (b->plat && follow(b) && m->irq[MOUSE_CH])
        bas_post_interrupt(vm, m->irq[MOUSE_CH] - 1, 0.0);
    switch (*at) {
    case 'X':
        return bas_int(m->x);
    case 'Y':
        return bas_int(m->y);
    case 'L':
        return bas_int(m->buttons & 1);
    case 'R':
        return bas_int(m->buttons >> 1 & 1);
    case 'M':
        return bas_int(m->buttons >> 2 & 1);
    case 'W': /* the USB mouse's count of wheel notches (MOUSE SET sets it) */
        return bas_int(m->wheel);
    case 'B':
        return bas_int(m->buttons);
    case 'D': {
        bool d = m->dbl; /* reading it clears it */
        m->dbl = false;
        return bas_int(d);
    }
    default: /* 'T': the wheel type a PS2 mouse reports; 0 on USB */
        return bas_int(0);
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

/* MOUSE INTERRUPT ENABLE n, routine / INTERRUPT DISABLE n / SET 2, x, y
 * [, wheel] (the USB editions' forms), and the PS2 build's OPEN 2, clk,
 * data / CLOSE 2. [compat] the mouse here is always there, as a USB one:
 * OPEN is accepted (its pins are not used) so PS2 programs run, and the
 * other forms do not need it. */
static void cmd_mouse(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    struct bind_mouse *m = &b->mouse;
    if (bas_arg_words(a, "INTERRUPT ENABLE")) {
        counts(vm, a, 2, 1u << 2);
        int n = (int)bas_arg_int(a, 0, 1, PLAT_PADS);
        m->irq[n] = bas_arg_interrupt(a, 1) + 1;
        if (b->plat)
            follow(b); /* a press from before does not count */
    } else if (bas_arg_words(a, "INTERRUPT DISABLE")) {
        counts(vm, a, 1, 1u << 1);
        m->irq[bas_arg_int(a, 0, 1, PLAT_PADS)] = 0;
    } else if (bas_arg_word(a, "SET")) {
        int na = counts(vm, a, 4, 1u << 3 | 1u << 4);
        bas_arg_int(a, 0, MOUSE_CH, MOUSE_CH);
        int x = (int)bas_arg_int(a, 1, 0, b->gfx.hres - 1);
        int y = (int)bas_arg_int(a, 2, 0, b->gfx.vres - 1);
        int w = na == 4 ? (int)bas_arg_int(a, 3, -1000000, 1000000) : m->wheel;
        if (b->plat)
            follow(b); /* what happened before SET is taken first */
        m->x = x;
        m->y = y;
        m->wheel = w;
    } else if (bas_arg_word(a, "OPEN")) {
        counts(vm, a, 3, 1u << 3);
        bas_arg_int(a, 0, MOUSE_CH, MOUSE_CH);
        m->open = true;
    } else if (bas_arg_word(a, "CLOSE")) {
        counts(vm, a, 1, 1u << 1);
        if (!m->open)
            bas_error(vm, "Not open");
        bas_arg_int(a, 0, MOUSE_CH, MOUSE_CH);
        m->open = false;
    } else {
        bas_error(vm, "Invalid syntax");
    }
}

int bind_mouse_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "MOUSE", cmd_mouse, b) ? -1 : 0;
}
