/* bind.h - the BASIC commands and functions of the display, sprites,
 * keyboard and the RAY engine, registered into an interpreter VM. The
 * embedder (the CLI, a fuzz harness) owns one bind_ctx per VM; handlers
 * reach it through the registration user pointer. Nothing global. */
#ifndef RAYMITE_BIND_H
#define RAYMITE_BIND_H

#include <stddef.h>

#include "audio.h"
#include "bas.h"
#include "fs.h"
#include "gfx.h"
#include "gfx_blit.h"
#include "gfx_sprite.h"
#include "gfx_draw3d.h"
#include "gfx_frame.h"
#include "gfx_paint.h"
#include "gfx_tilemap.h"
#include "plat.h"
#include "raymite/ray.h"

typedef struct bind_ctx {
    ray_state ray;       /* the engine (malloc hooks) */
    gfx_state gfx;       /* display: MODE, N/F/L/T/2, drawing state */
    uint8_t *fonts[GFX_FONT_SLOTS + 1]; /* the program's DEFINEFONT data
                                           gfx.fonts points at (fonts.c) */
    gfx_sprites sprites; /* sprite buffers 1-64, shared with RAY SPRITE */
    gfx_blits blits;     /* BLIT READ / LOAD buffers 1-64 (cmd_blit.c) */
    plat *plat;          /* clock, keys, frames; NULL: INKEY$ is always
                            empty, KEYDOWN 0, waits return at once */
    au_mixer *audio;     /* PLAY's state; the platform pulls its samples */
    char play_mod[FS_NAME_MAX + 4]; /* the playing MOD's name (MM.INFO(TRACK)) */
    char play_text[FS_NAME_MAX + 4]; /* an MM.INFO string until the core copies it */
    /* PLAY's end-of-play interrupt (cmd_play.c): handle + 1 (0 = none);
     * timed: posted for play_due (a tone's duration, ARRAY), else found
     * by bind_play_poll when au_ended grows past play_ended */
    int play_irq;
    bool play_timed;
    double play_due;
    uint64_t play_ended;
    /* SPRITE INTERRUPT / STINTERRUPT routines: handle + 1 (0 = none),
     * posted when the engine reports a collision (cmd_sprite.c) */
    int spr_irq, spr_st_irq;
    /* GAMEPAD INTERRUPT ENABLE n (cmd_gamepad.c): handle + 1, the mask,
     * the buttons last seen */
    int pad_irq[PLAT_PADS + 1];
    unsigned pad_mask[PLAT_PADS + 1], pad_last[PLAT_PADS + 1];
    /* the mouse of HID channel 2 (cmd_mouse.c): what DEVICE(MOUSE 2, ...)
     * reads, the platform's state when last seen, the double-click walk */
    struct bind_mouse {
        int x, y, wheel;
        int px, py, pwheel;
        unsigned buttons;
        int click;          /* 0 idle, 1 pressed, 2 released, 3 second press */
        double click_ms;    /* when the walk last moved */
        bool dbl;           /* DEVICE(MOUSE n, D): a double click, till read */
        int irq[PLAT_PADS + 1]; /* MOUSE INTERRUPT ENABLE n: handle + 1 */
        bool open;          /* MOUSE OPEN (the PS2 build's form) */
    } mouse;
    /* MM.INFO(PS2) (cmd_ps2.c): the last event's value, the held keys
     * (KEYDOWN 1..6) and modifiers (KEYDOWN 7) at the last read */
    struct bind_ps2 {
        int64_t last;
        int held[6], nheld, mods;
    } ps2;
    bas_vm *vm;          /* set by bind_register */
    char *base_dir;      /* folder relative file names start from ("" =
                            the current folder); owned */
    fs_ctx fs;           /* drives A: and B:, cwd, sandbox (bind_files.h) */
    struct bind_files *files; /* open files #1-#10, DIR$ state; owned */
    struct bind_flash *flash; /* flash slots, the prompt's program memory
                                 (bind_flash.h); owned */
    char *prog_text;     /* the program running now, as loaded (RUN alone); owned */
    size_t prog_len;
    char cmdline[256];   /* MM.CMDLINE$ (cmd_chain.c) */
    char current[FS_NAME_MAX + 4]; /* MM.INFO$(CURRENT): the program's file
                                      as "B:/dir/f.bas", "" = NONE */
    char prog_dir[FS_NAME_MAX + 8]; /* MM.INFO$(PATH): "B:/DIR/", the folder of
                                       the program's file; "" unknown */
    int64_t persistent;  /* SAVE PERSISTENT's value: kept while raymite
                            runs, as the device keeps it across a reset
                            but not a power cycle (cmd_context.c) */
    gfx_tilemaps tilemaps; /* TILEMAP maps and tile sprites (cmd_tilemap.c) */
    int64_t *tm_data;    /* TILEMAP's DATA being read (freed at program end) */
    gfx_3d d3;           /* DRAW3D objects and cameras (cmd_draw3d.c) */
    gfx_mandel mandel;   /* MANDELBROT's view: kept across RUN, as the
                            firmware keeps it (cmd_paint.c) */
    uint32_t map_pending[16]; /* MAP(n) = rgb values until MAP SET (cmd_map.c) */
    gfx_frame frame;     /* FRAME's cells and panels (cmd_frame.c) */
    /* the GUI controls (src/gui, cmd_gui.c): the table (made at the first
     * RUN), GUI INTERRUPT's routines (handle + 1, 0 = none), whether the
     * program uses them (only then is the pointer followed) */
    struct gui_state *gui;
    int gui_irq_down, gui_irq_up;
    bool gui_used;
    bool gui_modal;      /* a MSGBOX is waiting: the poll leaves the pointer alone */
    struct bind_gui_list *gui_lists; /* each LISTBOX's bound array (cmd_gui.c); owned */
    /* GUI CLICK: a click made by the program at the GUI's pointer
     * position (gui_cx, gui_cy), held until gui_click_until (0: until
     * GUI CLICK UP) */
    bool gui_click;
    double gui_click_until;
    int gui_cx, gui_cy;
    /* FRAMEBUFFER MERGE col, R on an LCD edition: the device's second CPU
     * merging F and L onto the panel continuously, here at polls once
     * due_ms is reached (cmd_framebuffer_lcd.c) */
    bool merge_on;
    int merge_colour;
    double merge_rate_ms, merge_due_ms;
    /* The serial console: bytes the firmware sends to the serial port
     * only, whatever OPTION CONSOLE says (FRAME's VT100 rendering). The
     * embedder sets it (the CLI: stdout); NULL drops them. */
    void (*serial)(void *ctx, const char *s, size_t n);
    void *serial_ctx;
} bind_ctx;

/* Prepares b in the boot mode (MODE 1) with empty sprites and a closed
 * engine. Returns 0, or -1 when out of memory (bind_free is still safe). */
int bind_init(bind_ctx *b);

/* The device raymite is (--edition, --resolution): gfx_configure, and
 * MM.DEVICE$ / MM.INFO(DEVICE) follow ("PicoMiteVGA", "PicoMiteHDMI",
 * "PicoMite" for an LCD panel). Call before bind_register and the
 * platform. Returns 0, or -1 for a resolution the edition has not (or no
 * memory); b is unchanged then. */
int bind_configure_display(bind_ctx *b, gfx_edition ed, int res_w, int res_h);

/* Frees everything bind_init and the program allocated. Safe twice. */
void bind_free(bind_ctx *b);

/* The platform the handlers use (not owned; may be NULL). The platform
 * pulls the mixer's audio from then on (plat_audio_source). */
void bind_set_platform(bind_ctx *b, plat *p);

/* File names in SPRITE LOAD are relative to the folder of prog_path (the
 * .bas file). Returns 0, or -1 when out of memory. */
int bind_set_program_path(bind_ctx *b, const char *prog_path);

/* Registers every command and function (MODE, CLS, PIXEL, LINE, BOX,
 * CIRCLE, TEXT, COLOUR/COLOR, FONT, RGB(), PIXEL(), MM.HRES, MM.VRES,
 * MM.INFO(), FRAMEBUFFER, BLIT, SPRITE, INKEY$, KEYDOWN(), RAY, RAY()) into
 * vm with b as the user pointer. Returns 0, or -1 when out of memory. */
int bind_register(bind_ctx *b, bas_vm *vm);

/* RUN's fresh state (spec 15.3): sprite buffers freed and SPRITE SET
 * TRANSPARENT 0, the raycaster closed. Call before bas_run. */
void bind_program_start(bind_ctx *b);

/* The program text about to run (copied: what RUN without a name runs
 * again) and its MM.CMDLINE$ (NULL: empty). 0, or -1 when out of memory. */
int bind_set_program_text(bind_ctx *b, const char *text, size_t len, const char *cmdline);

/* Program end, also after an error or a break (spec 4.9, 12.3): the
 * framebuffers and layers are closed (writing to N again, the screen
 * unchanged), sprite buffers freed, the raycaster closed. */
void bind_program_end(bind_ctx *b);

/* A run at the prompt stopped by an error or a break: files closed and the
 * sound stopped, but the RAY engine, framebuffers, sprites, tile maps, 3D
 * objects and blit buffers are kept, as the firmware keeps them until
 * END, RUN, NEW or LOAD (its CloseAllFiles), so the prompt can read RAY()
 * and CONTINUE goes on drawing; writing goes to N (the prompt's screen). */
void bind_program_stopped(bind_ctx *b);

/* Screen PRINT: the interpreter's PRINT bytes drawn on the screen console
 * of the current write target ("\n" starts a new line at column 0). */
void bind_print(bind_ctx *b, const char *text, size_t len);

/* PRINT @(x, y, m)'s pixel mode (bas_host.print_mode; gfx_print_mode). */
void bind_print_mode(bind_ctx *b, int mode);

/* PRINT @(x, y): the screen console's cursor moves to pixel (x, y)
 * (y = BAS_AT_KEEP_Y: the row stays). */
void bind_print_at(bind_ctx *b, int x_px, int y_px);

/* Console input from the platform's keys, for bas_host.in: the next
 * queued key code; wait = 1 waits (the window in real time, headless on the
 * virtual clock, a tick at a time) and gives BAS_IN_EOF when no scripted
 * key is left to come, BAS_IN_NONE after a stop request. */
int bind_console_in(bind_ctx *b, int wait);

/* Stops the VM (bas_break) when the platform says the program must end:
 * Ctrl-C, a closed window, or the headless frame limit. Returns the
 * reason. Called from the host's poll and pause callbacks. */
plat_stop bind_check_stop(bind_ctx *b);

/* The same from inside a command that waited on the platform (a frame, a
 * refresh), for Ctrl-C and a closed window only: the VM stops when the
 * command returns, not up to BAS_POLL_INTERVAL statements later (in a
 * window, 256 FRAMEBUFFER WAITs are four seconds). The headless frame
 * limit is a normal end and stays with bind_check_stop, noticed where the
 * interpreter polls and at PAUSE, so an N-frame run ends exactly where it
 * always did (the e2e runs' frame counts and GIF timings rely on it). */
void bind_check_break(bind_ctx *b);

/* SAVE's image forms (cmd_image.c): when a's first word is IMAGE (or
 * COMPRESSED IMAGE) runs SAVE IMAGE and returns 1 (or raises its error);
 * else returns 0 with a untouched. The prompt's SAVE calls this first. */
int bind_save_image(bind_ctx *b, bas_vm *vm, bas_args *a);
/* The same for LOAD BMP / LOAD IMAGE f$ [, x, y, dither, xr, yr]. */
int bind_load_image(bind_ctx *b, bas_vm *vm, bas_args *a);
/* The SAVE / LOAD forms of files and memory (cmd_context.c): SAVE DATA /
 * CONTEXT / PERSISTENT and LOAD DATA / CONTEXT; 1 when a's first word was
 * one (done, or its error raised), else 0 with a untouched.
 * bind_save_image / bind_load_image try these first. */
int bind_save_forms(bind_ctx *b, bas_vm *vm, bas_args *a);
int bind_load_forms(bind_ctx *b, bas_vm *vm, bas_args *a);

#endif
