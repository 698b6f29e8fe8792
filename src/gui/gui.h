/* gui.h - the GUI controls of the PicoMite's "Advanced Graphics"
 * (PDF/Advanced Graphics Functions.pdf, docs/GUI_LISTBOX_SLIDER_User_Manual.md)
 * as the RP2350 VGA GUICONTROLS build has them: the control table, how each
 * control is drawn into a gfx_state (the firmware's shapes, colours and
 * dimming, read from graphics/GUI.c for behaviour) and what a touch (the
 * mouse's left button) does to them. Pure data and drawing: no BASIC, no
 * platform. src/bind/cmd_gui.c parses the commands, fun_gui.c the
 * functions, and bind feeds the pointer in with gui_touch_down / _up.
 *
 * Coordinates are the firmware's: x1, y1, x2, y2 is the control's touch
 * area, corners included. Colours are RGB888 as the program gave them;
 * the display reduces them when drawn (gfx). */
#ifndef RAYMITE_GUI_H
#define RAYMITE_GUI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "gfx.h"

#define GUI_MAX_CTRLS 200 /* refs 1..200: the firmware's MAXCONTROLS - 1 */
#define GUI_MAX_PAGES 32
#define GUI_STR 256       /* a control's string (MAXSTRLEN) */
#define GUI_UNITS 32      /* a GAUGE's units caption, terminator included */

typedef enum gui_type {
    GUI_NONE = 0,
    GUI_BUTTON, GUI_SWITCH, GUI_RADIO, GUI_CHECKBOX, GUI_LED, GUI_SPINBOX,
    GUI_FRAME, GUI_NUMBERBOX, GUI_TEXTBOX, GUI_FORMATBOX, GUI_DISPLAYBOX,
    GUI_CAPTION, GUI_AREA, GUI_GAUGE, GUI_BARGAUGE, GUI_LISTBOX, GUI_SLIDER
} gui_type;

/* state bits (the firmware's) */
#define GUI_DISABLED 1   /* GUI DISABLE: dimmed, no touch */
#define GUI_DISABLED2 2  /* disabled while a pop-up (MSGBOX) has the focus */
#define GUI_HIDDEN 4
#define GUI_SPINUP 16    /* a SPINBOX arrow is held */
#define GUI_SPINDOWN 32
#define GUI_SELECTED 64 /* a NUMBERBOX / TEXTBOX being typed into: drawn inverted */

/* The brightness changes of the firmware's controls, in percent. */
#define GUI_SIDE_BRIGHT (-25)
#define GUI_SIDE_DULL (-50)
#define GUI_SIDE_WIDTH 4
#define GUI_CAPTION_SHIFT 2
#define GUI_DIM (-55)

typedef struct gui_ctrl {
    gui_type type;
    int x1, y1, x2, y2;  /* the touch area (CAPTION: x2 holds the justification) */
    int32_t fc, bc;      /* colours */
    int32_t fcc;         /* the caption colour: COLOUR's foreground at creation */
    float value;         /* the firmware keeps a float */
    float min, max, inc; /* SPINBOX limits and step; RADIO / LED radius in max;
                            CHECKBOX size in inc; SLIDER range and step */
    int page;            /* 0..31 */
    int state;
    int font, scale;     /* the FONT when it was made, used for redraws */
    char s[GUI_STR];     /* caption / text / units */
    char fmt[GUI_STR];   /* FORMATBOX: its format */
    /* GAUGE and BARGAUGE: the colour bands (c1 < 0: the colour), and what
     * a GAUGE drew last (it redraws only what changed; y2 holds the state
     * it was drawn in, -1 for a full draw) */
    float ta, tb, tc;
    int32_t c1, c2, c3, c4;
    int cval, laststrlen;
    int32_t lastfc, lastbc;
    /* LISTBOX: the pop-up's scroll position, row cap, rectangle, rows of
     * items shown, the item pressed (-1 none, -2 the opening tap, -3 an
     * arrow) and whether it has scroll arrows */
    int lb_top, lb_maxrows;
    int pop_x1, pop_y1, pop_x2, pop_y2, lb_rows, lb_pend;
    bool lb_arrows;
    double led_off_ms;   /* LED flashing: when it goes off (0: not flashing) */
} gui_ctrl;

/* Defaults that "take the value of the previous command" */
typedef struct gui_last {
    int x2, y2;          /* width / height (or radius) */
    int32_t fc, bc;
    float inc, min, max;
    char units[GUI_UNITS];
} gui_last;

typedef struct gui_state {
    gui_ctrl ctrl[GUI_MAX_CTRLS + 2]; /* [0] unused; [max + 1] stays empty */
    gui_last last;
    int setup_page;      /* GUI SETUP n - 1 */
    uint32_t pages;      /* GUI PAGE's bit set */
    int current_ref, last_ref; /* TOUCH(REF), TOUCH(LASTREF) */
    int last_x, last_y;  /* TOUCH(LASTX), TOUCH(LASTY): where the touch was lifted */
    int touch_x, touch_y;/* where the touch went down */
    bool down;           /* the pen (left button) is down */
    bool int_down, int_up; /* a GUI INTERRUPT is due */
    int popup;           /* the LISTBOX whose pop-up list is open (0: none):
                            it takes every touch */
    bool arrow_held;     /* a pop-up scroll arrow is held (repeats) */
    /* a LISTBOX's items, from the embedder (bind reads the bound BASIC
     * array at every use): how many control r has, and item idx's text
     * into buf (cap bytes, terminated) */
    int (*lb_count)(void *ctx, int r);
    void (*lb_item)(void *ctx, int r, int idx, char *buf, size_t cap);
    void *lb_ctx;
    /* the NUMBERBOX / TEXTBOX whose keypad is up (0: none; it takes
     * every touch), the key held (-1 none), the keypad's layer (bit 0
     * symbols, bit 1 lower case) and the entry before, for Can */
    int invoking, key_down, alt;
    char cancel[GUI_STR];
    /* FORMATBOX: where the typing is in the format and in the text, and
     * the pad's labels and enabled keys for the next character */
    int fmt_i, fmt_p;
    const char *fkey_cap[12];
    bool fkey_on[12];
    int repeat;          /* a held SPINBOX / SLIDER touches again every repeat ms */
    double repeat_due;   /* ... from this clock time */
} gui_state;

/* RUN's fresh state: every control deleted, page 1 set up and shown, the
 * defaults from COLOUR (on VGA a black background becomes CERULEAN and a
 * foreground equal to it WHITE, as the firmware picks them so buttons show
 * in the 16-colour modes). */
void gui_reset(gui_state *g, const gfx_state *gs);

/* The firmware's ChangeBright: each of R, G, B raised by pct percent of
 * itself, clipped to 0..255; pct 0 or a colour <= 0 is returned as it is. */
int32_t gui_bright(int32_t c, int pct);

/* Puts the corners of a box in order: x1 <= x2 and y1 <= y2, as the
 * firmware's drawing routines do first. */
static inline void gui_order(int *x1, int *y1, int *x2, int *y2)
{
    int t;
    if (*x2 < *x1)
        t = *x1, *x1 = *x2, *x2 = t;
    if (*y2 < *y1)
        t = *y1, *y1 = *y2, *y2 = t;
}

/* Whether control r is on a page being shown and not hidden. */
bool gui_visible(const gui_state *g, int r);

/* Draws control r as its state says (hidden: in the background colour, the
 * firmware's way of erasing it; disabled: dimmed). */
void gui_draw(gui_state *g, gfx_state *gs, int r);
/* gui_draw only when r exists, is on a shown page and is not hidden. */
void gui_update(gui_state *g, gfx_state *gs, int r);

/* Adds state bits to r and redraws it as the firmware's SetCtrlState does
 * (a held BUTTON is released first). */
void gui_set_state(gui_state *g, gfx_state *gs, int r, int state);
/* CLS: every shown control hidden (drawn out). */
void gui_hide_all(gui_state *g, gfx_state *gs);
/* GUI PAGE: shows the pages of the bit set, hiding those no longer shown. */
void gui_page(gui_state *g, gfx_state *gs, uint32_t pages);
/* Deletes r (drawn out first). */
void gui_delete(gui_state *g, gfx_state *gs, int r);

/* The pointer went down at (x, y) at clock time now_ms / was lifted: the
 * firmware's ProcessTouch. Sets int_down / int_up and current_ref /
 * last_ref. */
void gui_touch_down(gui_state *g, gfx_state *gs, int x, int y, double now_ms);
void gui_touch_up(gui_state *g, gfx_state *gs);
/* While the pointer is held at (x, y): a SPINBOX arrow repeats (after
 * 500 ms, then every 100 ms) and a SLIDER follows the pointer (every
 * 50 ms), each time as a new touch down. */
void gui_touch_held(gui_state *g, gfx_state *gs, int x, int y, double now_ms);

/* Radio buttons: r was switched on; the others of its group (its frame, or
 * the whole page) go off. */
void gui_radio_group(gui_state *g, gfx_state *gs, int r);

/* The LISTBOX pop-up: opened by a touch on control r, closed (the area
 * erased, every control redrawn) by GUI LISTBOX CANCEL or a touch outside
 * it; a touch on an item selects it at its release, which posts the up
 * routine. */
void gui_listbox_open(gui_state *g, gfx_state *gs, int r);
void gui_listbox_close(gui_state *g, gfx_state *gs);

/* LED flashes that are due at now_ms go off. */
void gui_tick(gui_state *g, gfx_state *gs, double now_ms);

/* Every control but r gets (on) or loses the pop-up dimming, redrawn. */
void gui_popup_dim(gui_state *g, gfx_state *gs, int r, bool on);

/* The firmware's DrawBasicButton (a raised or pressed face with
 * GUI_SIDE_WIDTH borders), for MSGBOX's buttons too. */
void gui_basic_button(gfx_state *gs, int x1, int y1, int x2, int y2, bool up,
                      int32_t c, int state);
/* The firmware's SpecialPrintString: '~' splits lines (up to 10), centred
 * as a block around y; dimmed / hidden by state. */
void gui_print(gfx_state *gs, int x, int y, char h, char v, char o,
               int32_t fc, int32_t bc, const char *s, int state);
/* DrawRBox with the state's colours (inclusive corners) */
void gui_rbox(gfx_state *gs, int x1, int y1, int x2, int y2, int radius,
              int32_t c, int32_t fill, int state);

/* A double as the firmware's float fields take it: beyond the float
 * range it becomes an infinity (a C conversion there is undefined). */
float gui_float(double v);

/* A control value as CTRLVAL() reads it: the float to 7 significant
 * digits (the firmware's FloatToStr at its float precision). */
double gui_float_value(float v);
/* A number as the firmware's FloatToStr writes it: n decimals, or
 * GUI_FMT_AUTO (9 significant digits) / GUI_FMT_FLOAT (7) without
 * trailing zeros and as d.de+XX below 0.0001 and from 1000000 on. */
#define GUI_FMT_AUTO 999
#define GUI_FMT_FLOAT 998
void gui_fmt(double f, int n, char *out, size_t cap);

/* The keypads of NUMBERBOX and TEXTBOX (gui_keypad.c): opened by a touch
 * on the box; gui_keypad_draw(mode) draws them (OPEN, ALL), takes a key
 * (DOWN: at touch_x / touch_y; UP) or cancels (CANCEL: the old entry
 * back, closed, no up routine). */
#define GUI_KEY_OPEN 1
#define GUI_KEY_ALL 2
#define GUI_KEY_DOWN 3
#define GUI_KEY_UP 4
#define GUI_KEY_CANCEL 5
void gui_keypad_open(gui_state *g, gfx_state *gs, int r);
void gui_keypad_draw(gui_state *g, gfx_state *gs, int mode);
/* the number pad's / keyboard's key k: its box, drawing one, erasing all */
void gui_key_box(const gui_state *g, const gfx_state *gs, int k, bool alpha, int *x1,
                 int *y1, int *x2, int *y2);
void gui_draw_key(gfx_state *gs, bool alpha, int x1, int y1, int x2, int y2, const char *s,
                  int32_t fc, int32_t bc);
void gui_keypad_erase(gui_state *g, gfx_state *gs, bool alpha);

/* FORMATBOX (gui_fmtbox.c): the format of a name (DATE1 ... ANGLE1, any
 * case; NULL when unknown), the keypad opened by a touch on the box, and
 * its keys (GUI_KEY_DOWN at touch_x / touch_y, _UP, _CANCEL). */
const char *gui_fmt_named(const char *name, size_t len);
void gui_fmtbox_open(gui_state *g, gfx_state *gs, int r);
void gui_fmtbox_key(gui_state *g, gfx_state *gs, int mode);

#endif
