/* The headless key script (--keys): space-separated `T:KEY[*N]` items, T
 * in ticks of 1/60 s, KEY a single character or a key name, N the ticks
 * the key stays held for KEYDOWN (default 1); and text items `T:"text"`
 * (blanks allowed inside the quotes), each character queued at tick T for
 * INKEY$ and INPUT, not held. Gamepad items (the channels 1..4 of
 * DEVICE(GAMEPAD n, ...)): `T:PADn.BUTTON[*N]` presses a button for N
 * ticks (R1 START HOME SELECT L1 DOWN RIGHT UP LEFT R2 Y B X A L2 TOUCH,
 * also RB BACK LB RT TRIANGLE CIRCLE SQUARE CROSS LT), `T:PADn.AXIS=V`
 * sets LX LY RX RY (sticks) or L R (triggers) to V (0..255) from tick T
 * on, `T:PADn.OFF` unplugs and `T:PADn.ON` plugs the pad back in. A pad
 * the script names is plugged in from the start, sticks centred (128).
 * Mouse items (pad = PLAT_EV_MOUSE): `T:MOUSE.X=V` / `T:MOUSE.Y=V` put
 * the pointer at V (0..4095), `T:MOUSE.W=V` turns the wheel by V notches
 * (-1000..1000), `T:MOUSE.L[*N]` / R / M hold a button N ticks. */
#ifndef RAYMITE_KEYSCRIPT_H
#define RAYMITE_KEYSCRIPT_H

#include <stddef.h>

typedef struct plat_key_event {
    long tick;  /* when the press happens: the clock reaches tick / 60 s */
    int code;   /* INKEY$ / KEYDOWN code (spec 11.1) */
    long hold;  /* ticks held, >= 1; 0: queued only (a text item) */
    int pad;    /* 0: a key; 1..4: a gamepad item on that channel */
    int pad_what; /* PLAT_PAD_BUTTON: bit 0..15; _AXIS: 0..5 = LX LY RX
                     RY L R; _ON / _OFF */
    int pad_kind, pad_value;
} plat_key_event;

enum { PLAT_PAD_BUTTON = 1, PLAT_PAD_AXIS, PLAT_PAD_ON, PLAT_PAD_OFF };
/* ev->pad of a mouse item; pad_what: buttons 0 L, 1 R, 2 M; axes 0 X,
 * 1 Y, 2 W (the wheel, a relative turn) */
#define PLAT_EV_MOUSE 5

typedef struct plat_key_script {
    plat_key_event *events; /* sorted by tick (stable) */
    size_t count;
} plat_key_script;

/* Parses `text`. Names (any case): ESC, ENTER, SPACE, TAB, BACKSPACE, UP,
 * DOWN, LEFT, RIGHT, F1-F12, DELETE, INSERT, HOME, END, PGUP, PGDN,
 * CTRL-A .. CTRL-Z (codes 1..26; CTRL-C breaks unless OPTION BREAK moved
 * the break key); any
 * other single printable character stands for itself (so `30:*` is the
 * star key and `30:**3` holds it 3 ticks). T and N are decimal, T >= 0,
 * 1 <= N <= 1000000. Text: printable characters and the escapes \n or \r
 * (Enter, 13), \t, \e (ESC), \b (backspace), \\ and \", at most 512
 * characters an item. Returns 0, or -1 with one line naming the bad item
 * in err ("bad key script item '30:xyz': unknown key"). The events are
 * malloc'ed; free them with plat_key_script_free. */
int plat_key_script_parse(const char *text, plat_key_script *out, char *err,
                          size_t err_len);
void plat_key_script_free(plat_key_script *s);

#endif
