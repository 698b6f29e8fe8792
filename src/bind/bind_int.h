/* bind_int.h - what the command families of src/bind share: the
 * registration functions of each family and the argument helpers that
 * raise the firmware's errors themselves, so handlers stay straight-line. */
#ifndef RAYMITE_BIND_INT_H
#define RAYMITE_BIND_INT_H

#include <stdbool.h>
#include <stdint.h>

#include "bind.h"

/* Each family registers its own names; 0 or -1 (out of memory). */
int bind_graphics_register(bind_ctx *b, bas_vm *vm);
int bind_framebuffer_register(bind_ctx *b, bas_vm *vm);
int bind_display_register(bind_ctx *b, bas_vm *vm); /* cmd_display.c: MODE, RESOLUTION */
int bind_shapes_register(bind_ctx *b, bas_vm *vm);
/* PIXEL, single and array forms (cmd_shapes.c). */
void bind_cmd_pixel(bas_vm *vm, bas_args *a, void *ud);
/* The array forms of CIRCLE, LINE and BOX (cmd_shapes.c): false, touching
 * nothing, when the first argument is not a whole array NAME(). */
bool bind_circle_arrays(bas_vm *vm, bas_args *a, void *ud);
bool bind_line_arrays(bas_vm *vm, bas_args *a, void *ud);
/* LINE PLOT ydata() [, nbr [, xstart [, xinc [, ystart [, yinc [, c]]]]]];
 * false when the command is not LINE PLOT */
bool bind_line_plot(bas_vm *vm, bas_args *a, void *ud);
bool bind_box_arrays(bas_vm *vm, bas_args *a, void *ud);
/* LINE AA x1, y1, x2, y2 [, lw [, c]] (cmd_paint.c) and LINE GRAPH x(),
 * y() [, c [, fill]] (cmd_shapes.c): false, touching nothing, when the
 * command is not that form */
bool bind_line_aa(bas_vm *vm, bas_args *a, void *ud);
bool bind_line_graph(bas_vm *vm, bas_args *a, void *ud);
/* MAP, MAP(), GETSCANLINE (cmd_map.c); COLOUR MAP's handler, called by
 * COLOUR after its MAP word */
int bind_map_register(bind_ctx *b, bas_vm *vm);
/* fonts.c: the program's DEFINEFONT fonts into gfx's font table */
int bind_fonts_register(bind_ctx *b, bas_vm *vm);
void bind_fonts_free(bind_ctx *b);
void bind_colour_map(bas_vm *vm, bas_args *a);
/* FILL, BEZIER, MANDELBROT (cmd_paint.c) */
int bind_paint_register(bind_ctx *b, bas_vm *vm);
int bind_sprite_register(bind_ctx *b, bas_vm *vm);
int bind_blit_register(bind_ctx *b, bas_vm *vm); /* cmd_blit.c */
/* GAMEPAD and DEVICE() (cmd_gamepad.c); bind_pad_poll posts GAMEPAD
 * INTERRUPT routines whose buttons changed (from bind_check_stop). */
int bind_gamepad_register(bind_ctx *b, bas_vm *vm);
void bind_pad_poll(bind_ctx *b);
/* MOUSE and DEVICE(MOUSE n, ...) (cmd_mouse.c); bind_mouse_poll follows
 * the platform's mouse and posts MOUSE INTERRUPT (from bind_check_stop). */
int bind_mouse_register(bind_ctx *b, bas_vm *vm);
bas_value bind_dev_mouse(bas_vm *vm, bas_args *a, bind_ctx *b);
void bind_mouse_poll(bind_ctx *b);
void bind_mouse_reset(bind_ctx *b);
int bind_input_register(bind_ctx *b, bas_vm *vm);
int bind_ps2_register(bind_ctx *b, bas_vm *vm);
/* ON PS2: posts its routine when a key event happened (cmd_ps2.c) */
void bind_ps2_poll(bind_ctx *b);
int bind_ray_register(bind_ctx *b, bas_vm *vm);
int bind_ray_fun_register(bind_ctx *b, bas_vm *vm);
int bind_play_register(bind_ctx *b, bas_vm *vm);
/* Posts PLAY's end-of-play interrupt of a file play that has ended
 * (bind_check_stop calls it after every PAUSE and poll). */
void bind_play_poll(bind_ctx *b);
/* RUN f$, CHAIN f$ and MM.CMDLINE$ in a program (cmd_chain.c). */
int bind_chain_register(bind_ctx *b, bas_vm *vm);
/* LOAD f$, R in a program: f$ (".bas" added) replaces the program and
 * runs from a fresh start, as RUN f$ (cmd_chain.c). */
_Noreturn void bind_run_file(bind_ctx *b, bas_vm *vm, const char *name, size_t nlen);
int bind_image_register(bind_ctx *b, bas_vm *vm); /* cmd_image.c: SAVE */
int bind_tilemap_register(bind_ctx *b, bas_vm *vm); /* cmd_tilemap.c: TILEMAP, TILEMAP() */
int bind_draw3d_register(bind_ctx *b, bas_vm *vm);  /* cmd_draw3d.c: DRAW3D, DRAW3D() */
/* FRAMEBUFFER on an LCD edition (cmd_framebuffer_lcd.c: the non-VGA
 * firmware's forms and messages, MERGE and SYNC) and its continuous
 * merge, run from bind_check_stop. */
void bind_framebuffer_lcd(bas_vm *vm, bas_args *a, bind_ctx *b);
void bind_merge_poll(bind_ctx *b);
int bind_frame_register(bind_ctx *b, bas_vm *vm);   /* cmd_frame.c: FRAME, FRAME() */
int bind_frame_fun_register(bind_ctx *b, bas_vm *vm); /* fun_frame.c: FRAME() */
/* FRAME(INKEY)'s cursor blink at screen cell (x, y) (cmd_frame.c). */
void bind_frame_blink(bind_ctx *b, int x, int y);

/* GUI, CTRLVAL, TOUCH(, CLICK(, MSGBOX(, TOPBOTTOM( (cmd_gui.c, fun_gui.c):
 * bind_gui_start resets the controls at RUN, bind_gui_poll follows the
 * pointer for them and posts GUI INTERRUPT (from bind_check_stop),
 * bind_gui_cls hides them (CLS). */
int bind_gui_register(bind_ctx *b, bas_vm *vm);
int bind_gui_fun_register(bind_ctx *b, bas_vm *vm);
void bind_gui_start(bind_ctx *b);
void bind_gui_poll(bind_ctx *b);
void bind_gui_cls(bind_ctx *b);
void bind_gui_free(bind_ctx *b);

/* Bytes to the serial console only (bind_ctx.serial), after the
 * interpreter's pending PRINT output so the order is kept. */
void bind_serial(bind_ctx *b, const char *s, size_t n);

/* Makes b's platform pull b's mixer (cmd_play.c). */
void bind_audio_attach(bind_ctx *b);

/* Raises a message in the firmware's format language (fwfmt.h). */
_Noreturn void bind_fail(bas_vm *vm, const char *fwfmt, ...);

/* Raises the firmware message a gfx status stands for (docs/gfx.md).
 * Statuses whose text needs the call's arguments are raised by the
 * caller before this; GFX_OK returns. */
void bind_gfx_check(bas_vm *vm, gfx_status s);

/* Argument i as a pixel coordinate: an integer argument like any other
 * (rounded half away from zero; NaN, infinities and values beyond the
 * 64-bit range raise `Number too large`, spec 3.4), then saturated to
 * +-BIND_COORD_MAX, so that any off-screen value clips instead of
 * wrapping (spec 8.3). */
#define BIND_COORD_MAX 1000000000
int bind_arg_coord(bas_args *a, int i);
int bind_coord_clip(int64_t v);

/* Argument i as a 24-bit colour in lo..hi, or `dflt` when absent/empty. */
int32_t bind_arg_colour(bas_args *a, int i, int64_t lo, int64_t hi,
                        int32_t dflt);

/* Argument i as an integer in lo..hi, or `dflt` when absent/empty. */
int64_t bind_arg_int_or(bas_args *a, int i, int64_t lo, int64_t hi,
                        int64_t dflt);

/* A FRAMEBUFFER buffer code given as a bare letter (N, F, L, T, 2) or as a
 * string expression; `Invalid syntax` for anything else. *from_string says
 * which form was used (some messages differ). */
gfx_buf bind_arg_buffer(bas_vm *vm, bas_args *a, int i, bool *from_string);

/* Tells the platform that N was written by a COPY, then stops the VM if
 * that completed the headless frame budget. */
void bind_presented(bind_ctx *b);

/* SAVE / LOAD DATA, CONTEXT, PERSISTENT; MM.PERSISTENT (cmd_context.c). */
int bind_context_register(bind_ctx *b, bas_vm *vm);

#endif
