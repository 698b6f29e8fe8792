/* bind_sprite.h - what the SPRITE files of src/bind share (cmd_sprite.c,
 * fun_sprite.c, sprite_image.c). */
#ifndef RAYMITE_BIND_SPRITE_H
#define RAYMITE_BIND_SPRITE_H

#include "bind_int.h"

/* Raises the error of a sprite engine status (GFX_ERR_SPRITE_MSG: the
 * engine's firmware text); GFX_OK returns. */
void bind_sprite_check(bas_vm *vm, bind_ctx *b, gfx_status s);
/* Posts SPRITE INTERRUPT / STINTERRUPT when the engine found a collision
 * and a routine is set. */
void bind_sprite_post(bind_ctx *b);
/* SPRITE LOADBMP / LOADPNG (sprite_image.c). */
void bind_sprite_loadbmp(bas_vm *vm, bas_args *a, bind_ctx *b);
void bind_sprite_loadpng(bas_vm *vm, bas_args *a, bind_ctx *b);
/* The area of a BMP file named by argument `first`, with the optional
 * x, y, w, h after it (SPRITE LOADBMP, BLIT LOAD): malloc'd packed
 * nibbles (RGB121 of each colour, rows not padded), *w x *h. Raises
 * "Coordinates" for an area outside the image, the file's errors. */
uint8_t *bind_bmp_area(bas_vm *vm, bind_ctx *b, bas_args *a, int first, int *w,
                       int *h);
/* SPRITE() (fun_sprite.c). */
int bind_sprite_fun_register(bind_ctx *b, bas_vm *vm);

#endif
