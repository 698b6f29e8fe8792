/* Helpers shared by the sprite files (sprite.c, spr_parse.c). */
#ifndef RAYMITE_GFX_SPRITE_INTERNAL_H
#define RAYMITE_GFX_SPRITE_INTERNAL_H

#include "gfx_sprite.h"

/* A zeroed pixel block for a w x h image (w, h already range-checked), or
 * NULL. */
uint8_t *gfx_sprite_alloc(gfx_sprites *sp, int w, int h);
/* Sets nibble i of a packed image. */
void gfx_sprite_set_pixel(uint8_t *pixels, long i, uint8_t v);
/* Puts a w x h image `p` (ownership passes) into buffer n, freeing what
 * was there. */
void gfx_sprite_replace(gfx_sprites *sp, int n, int w, int h, uint8_t *p);

/* Frees buffer n (a copy leaves its master's pixels alone) and takes it
 * out of the display order; with gs (may be NULL) a shown sprite is
 * hidden first, its background put back. The caller checked copies. */
void gfx_sprite_release(gfx_sprites *sp, gfx_state *gs, int n);

#endif
