/* cmd_ps2.c - MM.INFO(PS2) and MM.PS2: the last PS/2 keyboard event as the
 * PS/2-keyboard editions report it (scan code set 2: the make code of a
 * press, &HF000 + code of a release, &HE000 / &HE0F000 + code for the
 * extended keys). The desktop has no PS/2 wire, so the events are worked
 * out from the held keys (KEYDOWN's list) each time the value is read: a
 * key pressed and released between two reads is not seen ([compat]).
 * ON PS2's routine runs for each event (bind_ps2_poll). */
#include "bind_int.h"

#include <string.h>

/* set-2 make code of a held-key code (spec 11.1's codes, US layout), with
 * 0x100 set for an E0-prefixed key; 0 when the key has none */
static int ps2_make(int code)
{
    static const char row_keys[] = "abcdefghijklmnopqrstuvwxyz0123456789`-=[]\\;',./ ";
    static const unsigned char row_codes[] = {
        0x1C, 0x32, 0x21, 0x23, 0x24, 0x2B, 0x34, 0x33, 0x43, 0x3B, 0x42, 0x4B, 0x3A,
        0x31, 0x44, 0x4D, 0x15, 0x2D, 0x1B, 0x2C, 0x3C, 0x2A, 0x1D, 0x22, 0x35, 0x1A,
        0x45, 0x16, 0x1E, 0x26, 0x25, 0x2E, 0x36, 0x3D, 0x3E, 0x46,
        0x0E, 0x4E, 0x55, 0x54, 0x5B, 0x5D, 0x4C, 0x52, 0x41, 0x49, 0x4A, 0x29};
    static const char shifted[] = "~!@#$%^&*()_+{}|:\"<>?";
    static const char unshifted[] = "`1234567890-=[]\\;',./";
    static const unsigned char fkeys[12] = {0x05, 0x06, 0x04, 0x0C, 0x03, 0x0B,
                                            0x83, 0x0A, 0x01, 0x09, 0x78, 0x07};
    if (code >= 'A' && code <= 'Z')
        code += 'a' - 'A';
    if (code >= 1 && code <= 26)
        code += 'a' - 1; /* Ctrl-letter: the letter's key */
    if (code >= 145 + 64 && code < 157 + 64)
        code -= 64; /* Shift-F1..F12 */
    switch (code) {
    case 8: return 0x66;
    case 9: case 159: return 0x0D;
    case 13: return 0x5A;
    case 27: return 0x76;
    case 127: case 160: return 0x171;
    case 128: return 0x175;
    case 129: case 161: return 0x172;
    case 130: return 0x16B;
    case 131: case 163: return 0x174;
    case 132: return 0x170;
    case 134: return 0x16C;
    case 135: return 0x169;
    case 136: return 0x17D;
    case 137: return 0x17A;
    default: break;
    }
    if (code >= 145 && code <= 156)
        return fkeys[code - 145];
    for (int i = 0; shifted[i]; i++)
        if (code == shifted[i])
            code = unshifted[i];
    for (int i = 0; row_keys[i]; i++)
        if (code == row_keys[i])
            return row_codes[i];
    return 0;
}

/* the modifiers of KEYDOWN(7), bit i: left Alt, Ctrl, GUI, Shift, then the
 * right ones */
static const int mod_make[8] = {0x11, 0x14, 0x11F, 0x12, 0x111, 0x114, 0x127, 0x59};

static int64_t event_value(int make, bool release)
{
    int64_t v = make & 0xFF;
    if (make & 0x100)
        return v | (release ? 0xE0F000 : 0xE000);
    return release ? v | 0xF000 : v;
}

static bool holds(const int *codes, int n, int c)
{
    for (int i = 0; i < n; i++)
        if (codes[i] == c)
            return true;
    return false;
}

/* Works out the newest event since the last look (a new key, the last in
 * press order; a new modifier; then a released key or modifier) and keeps
 * it in s->last; true when there was one. */
static bool ps2_update(bind_ctx *b)
{
    struct bind_ps2 *s = &b->ps2;
    if (!b->plat)
        return false;
    int cur[6], n = plat_keydown(b->plat, 0);
    if (n > 6)
        n = 6;
    for (int i = 0; i < n; i++)
        cur[i] = plat_keydown(b->plat, i + 1);
    int mods = plat_keydown(b->plat, 7);
    int make = 0;
    bool release = false;
    for (int i = 0; i < n; i++)
        if (!holds(s->held, s->nheld, cur[i]) && ps2_make(cur[i]))
            make = ps2_make(cur[i]);
    for (int bit = 0; !make && bit < 8; bit++)
        if ((mods & ~s->mods) >> bit & 1)
            make = mod_make[bit];
    for (int i = 0; !make && i < s->nheld; i++)
        if (!holds(cur, n, s->held[i]) && ps2_make(s->held[i])) {
            make = ps2_make(s->held[i]);
            release = true;
        }
    for (int bit = 0; !make && bit < 8; bit++)
        if ((s->mods & ~mods) >> bit & 1) {
            make = mod_make[bit];
            release = true;
        }
    if (make)
        s->last = event_value(make, release);
    memcpy(s->held, cur, sizeof cur);
    s->nheld = n;
    s->mods = mods;
    return make != 0;
}

static bas_value fun_ps2(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm;
    (void)a;
    bind_ctx *b = ud;
    ps2_update(b);
    return bas_int(b->ps2.last);
}

/* ON PS2: its routine runs once for each event seen. Only with ON PS2 set
 * are the keys looked at here (as MOUSE INTERRUPT's poll). */
void bind_ps2_poll(bind_ctx *b)
{
    if (!b->vm)
        return;
    int h = bas_on_ps2(b->vm);
    if (h >= 0 && ps2_update(b))
        bas_post_interrupt(b->vm, h, 0.0);
}

int bind_ps2_register(bind_ctx *b, bas_vm *vm)
{
    b->ps2 = (struct bind_ps2){0};
    if (bas_add_info(vm, "PS2", fun_ps2, b) ||
        bas_add_function(vm, "MM.PS2", fun_ps2, b, BAS_FN_BARE))
        return -1;
    return 0;
}
