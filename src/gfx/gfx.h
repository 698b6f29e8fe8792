/* raymite gfx: the display model of an RP2350 VGA PicoMite — modes, the
 * buffers N/F/L/T/2, drawing primitives, TEXT, the screen console.
 * Pure C11: no I/O, no globals; all state lives in a gfx_state the caller
 * owns. Every call returns a gfx_status and never prints or exits. */
#ifndef RAYMITE_GFX_H
#define RAYMITE_GFX_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "raymite/ray.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- status codes --------------------------------------------------------
 * Each status names the firmware message the binder raises for it
 * (spec mmbasic-subset.md 8-12). `n`, `v`, `lo`, `hi` are filled in by the
 * binder from the arguments it passed. */
typedef enum gfx_status {
    GFX_OK = 0,
    GFX_ERR_NO_MEMORY,    /* allocation failed: `Not enough memory` */
    GFX_ERR_MODE,         /* MODE n outside 1..gfx_mode_max: `n is invalid
                             (valid is 1 to max)` */
    GFX_ERR_RANGE,        /* an argument outside its documented range (the
                             binder range-checks first and raises
                             `v is invalid (valid is lo to hi)`; gfx still
                             refuses, changing nothing) */
    GFX_ERR_BAD_BUFFER,   /* a buffer code not allowed here (e.g. CLOSE N):
                             `Invalid syntax` */
    GFX_ERR_FB_EXISTS,    /* CREATE / LAYER / LAYER TOP of an existing
                             buffer: `Framebuffer already exists` */
    GFX_ERR_FB2_EXISTS,   /* CREATE 2 again: `Framebuffer 2 already exists` */
    GFX_ERR_NO_F,         /* WRITE F without F: `Frame buffer not created` */
    GFX_ERR_NO_L,         /* WRITE L without L: `Layer not created` */
    GFX_ERR_NO_T,         /* WRITE T without T: `Layer 2 not created`
                             (`Layer Top not created` for the string form) */
    GFX_ERR_NO_2,         /* WRITE 2 without 2: `Frame 2 not created` */
    GFX_ERR_SAME_BUFFER,  /* COPY whose source and destination are the same
                             memory: `Buffer not created` */
    GFX_ERR_NO_FONT,      /* empty font slot: `Invalid font #n` (TEXT) or
                             `Invalid font number #n` (FONT) */
    GFX_ERR_JUSTIFY,      /* bad TEXT justification letters: `Justification` */
    GFX_ERR_MONO,         /* a 4-bit view of a 1-bit mode was asked for
                             (RAY RENDER in MODE 1): RAY_MSG_MODE */
    GFX_ERR_SPRITE_IN_USE,   /* LOADARRAY into a loaded buffer:
                                `Buffer already in use` */
    GFX_ERR_SPRITE_NOT_IN_USE, /* SPRITE CLOSE of an empty buffer:
                                  `Buffer not in use` */
    GFX_ERR_SPRITE_MAX,   /* .spr start + count - 1 > 64: `Maximum of 64 sprites` */
    GFX_ERR_SPR_SYNTAX,   /* .spr header not `w, count [, h]` numbers:
                             `Invalid syntax` (gfx_spr_error.line says where) */
    GFX_ERR_SPR_SIZE,     /* .spr width/height outside 1..HRES / 1..VRES or
                             count < 1: `v is invalid (valid is lo to hi)`
                             with gfx_spr_error.value/lo/hi */
    GFX_ERR_SPR_SHORT,    /* .spr ends before `count` images are complete:
                             the firmware reads past the end silently;
                             suggested text `Sprite file too short at line n` */
    GFX_ERR_FILE_NOT_FOUND, /* SPRITE LOAD of a missing file: `File not found` */
    GFX_ERR_FILE_READ,    /* a file that exists but cannot be read (a
                             directory, I/O error, over 16 MB): `File error` */
    GFX_ERR_SPRITE_MSG,   /* the sprite engine refused: the message is in
                             gfx_sprites.err (fwfmt, % = err_n) */
    GFX_ERR_MODE_RES,     /* a MODE the resolution has not: `Mode not
                             available in this resolution` */
    GFX_STATUS_COUNT
} gfx_status;

/* A short English description of a status ("layer not created"). Never NULL. */
const char *gfx_status_text(gfx_status status);

/* ---- display geometry ------------------------------------------------------ */
#define GFX_MODE_MIN 1
#define GFX_FONT_SLOTS 16   /* FONT 1..16 */
#define GFX_MODE_MAX 3      /* the VGA edition's; gfx_mode_max() per edition */
#define GFX_MODE_BOOT 1     /* the start-up mode (spec 8.1) */
#define GFX_MAX_W 1280      /* widest display of any edition */
#define GFX_MAX_H 768

/* The device raymite is (docs/gfx.md "Editions"): the RP2350 VGA build
 * (the default), the HDMI build, or an LCD-panel PicoMite such as the
 * ClockworkPi PicoCalc (OPTION LCDPANEL ST7796SP: 320 x 320, RGB565, no
 * MODE). */
typedef enum gfx_edition {
    GFX_ED_VGA = 0,
    GFX_ED_HDMI,
    GFX_ED_LCD,
} gfx_edition;

/* How a buffer stores a pixel. */
typedef enum gfx_fmt {
    GFX_FMT_MONO = 1, /* MODE 1: 1 bit, shown in its tile's colours */
    GFX_FMT_121,      /* 4 bits: RGB121 index (MODE 2, 3) */
    GFX_FMT_332,      /* 8 bits: RGB332 (HDMI MODE 5) */
    GFX_FMT_555,      /* 16 bits: RGB555 (HDMI MODE 4) */
    GFX_FMT_565,      /* 16 bits: RGB565 (SPI LCD panels) */
} gfx_fmt;

/* The size and format of MODE n at the resolution res_w x res_h of
 * `edition`. Returns GFX_OK, GFX_ERR_MODE (n outside 1..gfx_mode_max) or
 * GFX_ERR_MODE_RES (the firmware's `Mode not available in this
 * resolution`: MODE 4 off the full-colour HDMI resolutions). */
gfx_status gfx_mode_geometry(gfx_edition edition, int res_w, int res_h, int n,
                             int *w, int *h, gfx_fmt *fmt);
/* The highest MODE of an edition: 3 (VGA), 5 (HDMI), 0 (LCD: no MODE). */
int gfx_mode_max(gfx_edition edition);
/* Whether res_w x res_h is one of the edition's OPTION RESOLUTION values
 * (VGA: 640x480 720x400 800x600 848x480; HDMI also 800x480 1024x600
 * 1280x720 1024x768; LCD: any panel size 8..1280 x 8..768). */
bool gfx_resolution_ok(gfx_edition edition, int res_w, int res_h);

/* Buffer codes of FRAMEBUFFER (spec 9.1). */
typedef enum gfx_buf {
    GFX_BUF_N = 0, /* the display, always present */
    GFX_BUF_F,     /* FRAMEBUFFER CREATE */
    GFX_BUF_L,     /* FRAMEBUFFER LAYER */
    GFX_BUF_T,     /* FRAMEBUFFER LAYER TOP */
    GFX_BUF_2,     /* FRAMEBUFFER CREATE 2 */
    GFX_BUF_COUNT
} gfx_buf;

/* Parses a buffer letter (N, F, L, T, 2, any case) into *out. Returns
 * GFX_ERR_BAD_BUFFER for anything else (`Invalid syntax`). */
gfx_status gfx_buf_from_char(char c, gfx_buf *out);

/* ---- state ------------------------------------------------------------------
 * Read fields directly where convenient (mode, hres, vres, fg, bg, font,
 * font_scale, cursor_x/y, last_x/y); change them only through the calls. */
typedef struct gfx_state {
    ray_alloc mem;               /* allocation hooks (copied at init) */
    gfx_edition edition;         /* gfx_configure; VGA after gfx_init */
    int res_w, res_h;            /* OPTION RESOLUTION (LCD: the panel) */
    int mode;                    /* 1..gfx_mode_max (LCD: 1) */
    int hres, vres;              /* MM.HRES, MM.VRES */
    gfx_fmt fmt;                 /* how N stores a pixel */
    int bpp;                     /* 1 (MODE 1), 4, 8 or 16 */
    int stride;                  /* bytes a row: hres * bpp / 8 */
    size_t bytes;                /* bytes of one buffer: stride * vres */
    uint8_t *buf[GFX_BUF_COUNT]; /* NULL = not created; buf[N] never NULL
                                    after a successful gfx_init */
    gfx_buf target;              /* FRAMEBUFFER WRITE target, always an
                                    existing buffer */
    uint8_t transparent[GFX_BUF_COUNT]; /* L and T: layer transparent index */
    int32_t fg, bg;              /* COLOUR, RGB888 (0..&HFFFFFFF accepted) */
    int font, font_scale;        /* FONT n, scale */
    /* FONT n's data in the firmware's font layout (font_data.h), NULL =
     * empty slot: the edition's built-in fonts (gfx_fonts_builtin). */
    const uint8_t *fonts[GFX_FONT_SLOTS + 1];
    size_t font_bytes[GFX_FONT_SLOTS + 1]; /* bytes of each, header incl. */
    int cursor_x, cursor_y;      /* console/text cursor, pixels (MM.INFO(HPOS)) */
    int print_mode;              /* PRINT @(x, y, m)'s m for the rest of that
                                    PRINT: 0 normal, 1 transparent, 2 inverse,
                                    5 background colour, transparent */
    bool at_nowrap;              /* in a PRINT that used @(): no line wrap */
    int last_x, last_y;          /* graphics position (PIXEL, LINE end) */
    bool n_drawn;                /* N (or a layer over it) changed since
                                    gfx_take_n_drawn */
    unsigned long copies_to_n;   /* FRAMEBUFFER COPY ... , N count */
    /* MODE 1's colour tiles, 8 pixels wide and tile_h rows tall (80 x 40
     * at the boot font): the RGB121 index a set / a clear pixel of the tile
     * shows. NULL in the 4-bit modes. */
    uint8_t *tile_fg, *tile_bg;
    int tiles_x, tiles_y, tile_h;
    size_t tiles_cap;            /* entries of each tile array */
    /* MAP (VGA edition): code i of the 16-colour modes is shown as code
     * map16[i] when map_on (gfx_map_set); the stored pixels and PIXEL()
     * are not changed */
    bool map_on;
    uint8_t map16[16];
} gfx_state;

/* Prepares `gs` in the boot mode (MODE 1, white on black, font 1) with the
 * allocation hooks `mem` (NULL: malloc/free). Allocates N; on failure
 * returns GFX_ERR_NO_MEMORY and leaves nothing to free (gfx_free is still
 * safe). */
gfx_status gfx_init(gfx_state *gs, const ray_alloc *mem);

/* Chooses the device: edition and resolution (res_w x res_h; 0 x 0 the
 * edition's default: 640 x 480, the LCD edition 320 x 320), then starts
 * it as at power-on (gfx_mode of the boot mode). GFX_ERR_RANGE for a
 * resolution the edition has not (gfx_resolution_ok), GFX_ERR_NO_MEMORY;
 * on failure nothing changes. */
gfx_status gfx_configure(gfx_state *gs, gfx_edition edition, int res_w,
                         int res_h);

/* Frees every buffer. Safe twice and after a failed gfx_init. */
void gfx_free(gfx_state *gs);

/* MODE n (spec 8.2): n 1..gfx_mode_max (else GFX_ERR_MODE or
 * GFX_ERR_MODE_RES, nothing changes; the LCD edition has mode 1 only,
 * its panel). Geometry and format from gfx_mode_geometry. Closes
 * F, L, T and 2, writes to N, clears N to black, resets the colours to
 * white on black, the cursor to (0, 0), the font to 7 (MODE 2) or 1
 * (MODE 1 and 3) with scale 1. The new display is allocated before the old
 * one is freed, so GFX_ERR_NO_MEMORY also leaves everything unchanged.
 * MODE 1 is 640 x 480 at 1 bit a pixel with the firmware's colour tiles:
 * a pixel is set when its colour is not 0 and shows its tile's foreground,
 * a clear one the tile's background (all white on black after MODE 1);
 * CLS, TILE and text drawn on tile boundaries colour tiles (docs/gfx.md). */
gfx_status gfx_mode(gfx_state *gs, int n);

/* ---- FRAMEBUFFER (spec 9.2) ------------------------------------------------ */
/* FRAMEBUFFER CREATE (which = F) / CREATE 2 (which = 2): a buffer of the
 * mode's size and format, filled with 0. GFX_ERR_FB_EXISTS /
 * GFX_ERR_FB2_EXISTS when it exists, GFX_ERR_BAD_BUFFER for N, L, T. */
gfx_status gfx_fb_create(gfx_state *gs, gfx_buf which);

/* FRAMEBUFFER LAYER [c] (top = false) / LAYER TOP [c] (top = true): a layer
 * filled with its transparent colour c (palette index 0..15, else
 * GFX_ERR_RANGE). Exists already: GFX_ERR_FB_EXISTS. */
gfx_status gfx_fb_layer(gfx_state *gs, bool top, int transparent);

/* FRAMEBUFFER WRITE which: the buffer must exist (GFX_ERR_NO_F, _NO_L,
 * _NO_T, _NO_2). N always works. */
gfx_status gfx_fb_write(gfx_state *gs, gfx_buf which);

/* The buffer a code refers to: itself when created, else N (spec 9.2). */
gfx_buf gfx_fb_resolve(const gfx_state *gs, gfx_buf which);

/* FRAMEBUFFER COPY from, to: a plain copy of the whole buffer after
 * gfx_fb_resolve of both codes; GFX_ERR_SAME_BUFFER when they resolve to
 * the same buffer. A copy into N counts in copies_to_n and marks N drawn;
 * *to_n (may be NULL) says whether it went to N, so the binder can tell
 * the platform (plat_copy_to_n). The write target does not change. The `B`
 * option's wait is the platform's (plat_frame_wait). */
gfx_status gfx_fb_copy(gfx_state *gs, gfx_buf from, gfx_buf to, bool *to_n);

/* The LCD editions' FRAMEBUFFER (the firmware's non-VGA build): F and L
 * hold RGB121 nibbles over the RGB565 panel N and are never composited
 * onto it. gfx_lcd_copy copies a whole existing buffer into another
 * (from != to), converting as the device does: a nibble to the panel as
 * its palette colour, a panel pixel to the RGB121 index of the colour it
 * reads back. gfx_lcd_merge is FRAMEBUFFER MERGE: N becomes F with every
 * pixel of L that is not `colour` (0..15) on top; F and L must exist. */
void gfx_lcd_copy(gfx_state *gs, gfx_buf from, gfx_buf to);
void gfx_lcd_merge(gfx_state *gs, int colour);

/* FRAMEBUFFER CLOSE which (F, L, T or 2; GFX_ERR_BAD_BUFFER for N): frees
 * it if it exists (no error otherwise); a write target that was the freed
 * buffer reverts to N. [compat] the firmware swaps L and T here; we close
 * what was named. gfx_fb_close_all is CLOSE without an argument: frees all
 * four and writes to N. */
gfx_status gfx_fb_close(gfx_state *gs, gfx_buf which);
void gfx_fb_close_all(gfx_state *gs);

/* BLIT FRAMEBUFFER from, to, xin, yin, xout, yout, w, h [, c]: copies the
 * w x h area at (xin, yin) of `from` to (xout, yout) of `to` (codes
 * resolved as for COPY; from = to is allowed and overlap is handled).
 * Clipped against both buffers; w or h <= 0 copies nothing. Source pixels
 * whose palette index equals `skip` (0..15) are not copied; skip < 0 copies
 * all. Any int arguments are safe. */
gfx_status gfx_blit(gfx_state *gs, gfx_buf from, gfx_buf to, int xin, int yin,
                    int xout, int yout, int w, int h, int skip);

/* A ray_fb view of the current write target for the engine (RAY RENDER,
 * RAY MINIMAP). GFX_ERR_MONO unless the mode stores 4-bit pixels. Marks N drawn when the target is
 * N, L or T, because the caller is about to draw into it. */
gfx_status gfx_target_view(gfx_state *gs, ray_fb *out);

/* What the screen shows: T over L over N per pixel (a layer pixel equal to
 * its transparent index lets the one below show), as a 4-bit image of
 * hres x vres with rows hres / 2 bytes apart, even x in the low nibble, into
 * `out` (at least gfx_composite_bytes). MODE 1 pixels come out as 0 or 15
 * and are not composited ([compat] layers only composite in 16-colour
 * modes). */
size_t gfx_composite_bytes(const gfx_state *gs);
void gfx_composite(const gfx_state *gs, uint8_t *out);

/* MAP SET / MAXIMITE / RESET: the code each of the 16 codes is shown as
 * (m[16], each 0..15), or NULL for each code as itself. Marks N drawn. */
void gfx_map_set(gfx_state *gs, const uint8_t *m);

/* Whether the display needs more than the 16 colours of gfx_composite
 * (the 8- and 16-bit formats); the platform then takes
 * gfx_composite_rgb. */
bool gfx_deep(const gfx_state *gs);
/* What the screen shows as 0x00RRGGBB a pixel, hres x vres, rows hres
 * apart, into `out` (hres * vres entries): layers composited as in
 * gfx_composite; 4-bit indexes in the display colours `pal16`, RGB332 as
 * the HDMI firmware's default 256-colour map (levels k * 255 / 7 and
 * k * 255 / 3), RGB555 / RGB565 with each field's top bits repeated
 * into the low ones. */
void gfx_composite_rgb(const gfx_state *gs, const uint8_t pal16[16][3],
                       uint32_t *out);

/* Returns whether N was drawn on since the previous call, and clears the
 * flag (the headless platform's "N was drawn on in this tick"). Drawing
 * into L or T, closing them, MODE and COPY/BLIT into N, L or T count too,
 * since each changes what the screen shows. */
bool gfx_take_n_drawn(gfx_state *gs);

/* ---- colours (spec 6.6, 8.4) ------------------------------------------------ */
/* The RGB121 index of a 24-bit colour by the firmware's bit extraction:
 * bit 23 -> bit 3, bits 15-14 -> bits 2-1, bit 7 -> bit 0. Only those four
 * bits matter, so small numbers are black (`CLS 15` is black). */
uint8_t gfx_rgb121(uint32_t rgb);

/* The nominal RGB888 value of each index (BLACK &H000000, MYRTLE &H004000,
 * ..., WHITE &HFFFFFF): what RGB(name) and PIXEL() return. */
extern const uint32_t gfx_palette_nominal[16];

/* RGB(name): the colour word `name` (len bytes, any case; not quoted) in
 * *rgb. Returns false for an unknown word (`Invalid colour: <text>`). */
bool gfx_colour_by_name(const char *name, size_t len, uint32_t *rgb);

/* The colour-name table of spec 6.6, for listings and tests. */
typedef struct gfx_colour_name {
    const char *name; /* upper case */
    uint32_t rgb;
} gfx_colour_name;
extern const gfx_colour_name gfx_colour_names[];
extern const size_t gfx_colour_name_count;

/* ---- drawing into the current write target ----------------------------------
 * Coordinates are plain ints in pixels (the binder rounds them from
 * doubles); anything off the target is clipped silently, whatever the
 * values. Colours are RGB888 int32 values reduced with gfx_rgb121; where a
 * colour is optional, a negative value means "none". */

/* COLOUR fg [, bg] (spec 8.11): bg is left unchanged when has_bg is false. */
void gfx_colour(gfx_state *gs, int32_t fg, bool has_bg, int32_t bg);

/* CLS [c] (spec 8.5): fills the write target with c, or with no colour
 * (c < 0) with the background colour — or, when the target is a layer L or
 * T in a 16-colour mode, with that layer's transparent index. Resets the
 * cursor to (0, 0). */
void gfx_cls(gfx_state *gs, int32_t c);

/* PIXEL x, y [, c]: c < 0 draws nothing; the graphics position becomes
 * (x, y) either way. */
void gfx_pixel(gfx_state *gs, int x, int y, int32_t c);

/* PIXEL(x, y): the nominal 24-bit value of the pixel in the write target
 * (spec 6.5); GFX_ERR_RANGE when (x, y) is off the target. */
gfx_status gfx_pixel_get(const gfx_state *gs, int x, int y, uint32_t *rgb);

/* LINE x1, y1, x2, y2, lw, c (spec 8.7): lw -100..100 (else GFX_ERR_RANGE),
 * 0 draws nothing. Horizontal with lw > 0: lw rows from y1 down;
 * vertical with lw > 0: lw columns from x1 right; |lw| = 1: Bresenham with
 * both ends. Other widths draw a run of |lw| pixels across the minor axis
 * at every Bresenham point: below / right of the line for lw > 0, centred
 * (from -|lw|/2) for lw < 0. [compat] the firmware fills a polygon for
 * thick diagonals; this gives the same thickness measured along the minor
 * axis. The graphics position becomes (x2, y2). */
gfx_status gfx_line(gfx_state *gs, int x1, int y1, int x2, int y2, int lw,
                    int32_t c);

/* BOX x, y, w, h, lw, c, fill (spec 8.8): w > 0 covers x..x+w-1, w < 0
 * covers x+w+1..x (likewise h); w or h = 0 draws nothing. lw 0..100 (else
 * GFX_ERR_RANGE) is drawn inside and limited to |w|-1 and |h|-1; fill < 0
 * = no fill. */
gfx_status gfx_box(gfx_state *gs, int x, int y, int w, int h, int lw,
                   int32_t c, int32_t fill);

/* CIRCLE x, y, r, lw, aspect, c, fill (spec 8.9): an ellipse of vertical
 * radius r and horizontal radius round(r * aspect); a pixel at offset
 * (dx, dy) is inside when (dx / (rx + 0.5))^2 + (dy / (r + 0.5))^2 <= 1.
 * The ring is the pixels inside that ellipse but not inside the one of
 * radii rx - lw, r - lw; fill (>= 0) colours the inner one. r < 0 draws
 * nothing, r = 0 one pixel. lw 0..100, aspect finite and >= 0 (else
 * GFX_ERR_RANGE). */
gfx_status gfx_circle(gfx_state *gs, int x, int y, int r, int lw,
                      double aspect, int32_t c, int32_t fill);

/* RBOX x, y, w, h, r, c, fill: the box of BOX x, y, w, h with corners of
 * radius r (0..100, else GFX_ERR_RANGE; limited to half the shorter
 * side), drawn as the firmware's DrawRBox (docs/gfx.md). */
gfx_status gfx_rbox(gfx_state *gs, int x, int y, int w, int h, int r,
                    int32_t c, int32_t fill);

/* TRIANGLE x0, y0, x1, y1, x2, y2, c, fill: the outline as three width-1
 * lines over the fill (fill < 0: none) of the firmware's scan-line edge
 * walk; collinear corners draw one line. GFX_ERR_NO_MEMORY when the span
 * table (16 bytes a visible row) cannot be had. */
gfx_status gfx_triangle(gfx_state *gs, int x0, int y0, int x1, int y1,
                        int x2, int y2, int32_t c, int32_t fill);

/* ARC x, y, r1, r2, a1, a2, c: the pixels of rows y-r2..y+r2 between the
 * radii (per row: x +- (int)sqrtf(r^2 - dy^2)) whose whole-degree angle,
 * clockwise from up, lies from a1 to a2 (0..359, a1 != a2; the sweep
 * passes 0 when a2 < a1). r2 >= r1. Else GFX_ERR_RANGE. */
gfx_status gfx_arc(gfx_state *gs, int x, int y, int r1, int r2, int a1,
                   int a2, int32_t c);

/* POLYGON with a fill: n corners x[], y[] (floats, as the firmware keeps
 * them), closed back to the first, outline c, fill f; 5+ corners are
 * filled by scan lines, 4 as two triangles, 3 as a triangle
 * (docs/gfx.md). GFX_ERR_NO_MEMORY when its tables cannot be had. The
 * outline-only POLYGON is width-1 LINEs, drawn by the binder. */
gfx_status gfx_polygon_fill(gfx_state *gs, const float *x, const float *y,
                            int n, int32_t c, int32_t f);

/* TILE x, y, fc, bc, w, h (MODE 1 only, else GFX_ERR_MODE): tiles x..x+w-1,
 * y..y+h-1 (clipped to the tile grid) get foreground fc and background bc
 * (RGB888; < 0 leaves that colour). gfx_tile_reset: every tile to the
 * current COLOUR. gfx_tile_height: TILE HEIGHT h (12..VRES, else
 * GFX_ERR_RANGE): a new grid, the display cleared. */
gfx_status gfx_tile(gfx_state *gs, int x, int y, int32_t fc, int32_t bc, int w,
                    int h);
gfx_status gfx_tile_reset(gfx_state *gs);
gfx_status gfx_tile_height(gfx_state *gs, int h);

/* ---- fonts and TEXT (spec 8.10, 8.12) ------------------------------------------ */
#define GFX_SCALE_MAX 15

/* Cell size of font n (1..16) at scale 1; false when the slot is empty. */
bool gfx_font_cell(const gfx_state *gs, int n, int *w, int *h);

/* Fills gs->fonts with the edition's built-in fonts (FONT 1-9; 10-16
 * empty). gfx_init calls it; gfx_configure swaps font 3 for the new
 * edition's unless a program redefined it. */
void gfx_fonts_builtin(gfx_state *gs);

/* DEFINEFONT: slot n (1..16) uses `data` (len bytes in the firmware's
 * font layout, kept by the caller until replaced); data NULL restores
 * the built-in font (or the empty slot). Glyph bits past len read as
 * clear, a header with a zero width, height or count makes the slot
 * empty. GFX_ERR_RANGE for n outside 1..16. */
gfx_status gfx_font_define(gfx_state *gs, int n, const uint8_t *data, size_t len);

/* FONT n [, scale]: n 1..16 with data (else GFX_ERR_NO_FONT), scale 1..15
 * (else GFX_ERR_RANGE). */
gfx_status gfx_font(gfx_state *gs, int n, int scale);

/* MM.INFO(FONTWIDTH) / (FONTHEIGHT): the current cell times the scale. */
int gfx_font_width(const gfx_state *gs);
int gfx_font_height(const gfx_state *gs);

typedef struct gfx_text_style {
    char h;          /* 'L' left edge at x, 'C' centre, 'R' right edge */
    char v;          /* 'T' top at y, 'M' middle, 'B' bottom */
    char o;          /* 'N' normal, 'V' stacked downwards, 'I' inverted
                        (180 degrees), 'U' 90 anticlockwise, 'D' 90 clockwise */
    int font, scale; /* 1..16 with data, 1..15 */
    int32_t fc, bc;  /* RGB888; bc < 0 leaves the background untouched */
} gfx_text_style;

/* The TEXT defaults: LT normal, the current font, scale and colours. */
void gfx_text_style_default(const gfx_state *gs, gfx_text_style *st);

/* Applies justification letters `just` (len bytes, any case, up to three:
 * horizontal, vertical, orientation; an empty or skipped letter keeps the
 * default) to *st. GFX_ERR_JUSTIFY (st unchanged) for anything else. */
gfx_status gfx_text_justify(gfx_text_style *st, const char *just, size_t len);

/* TEXT x, y, s (len bytes): the string's box (n cells wide for N and I, one
 * cell wide and n tall for V, rotated for U and D) is placed by the
 * justification: C puts its left edge at x - width / 2, R at x - width
 * (likewise M, B with the height). Characters outside the font are skipped
 * (their cell stays untouched). No wrapping, clipped silently. Does not
 * move the console cursor. GFX_ERR_NO_FONT, GFX_ERR_RANGE (scale) and
 * GFX_ERR_JUSTIFY (a style letter not listed above) change nothing. */
gfx_status gfx_text(gfx_state *gs, int x, int y, const char *s, size_t len,
                    const gfx_text_style *st);

/* ---- the screen console (spec 7.1) ---------------------------------------------- */
/* Screen PRINT: draws s (len bytes) at the cursor into the write target in
 * the current font, scale and colours (background opaque). '\r' returns to
 * column 0, '\n' moves down a line, '\t' advances with spaces to the next
 * multiple of 2 columns, '\b' moves back one cell; other bytes are glyphs
 * (those outside the font advance blank). A glyph that would cross the
 * right edge wraps to the next line first; a line that would cross the
 * bottom scrolls the whole target up, filling the new rows with the
 * background colour. Text for stdout is the caller's business. */
void gfx_print(gfx_state *gs, const char *s, size_t len);

/* PRINT @(x, y): moves the cursor to pixel (x, y) (any ints; later output
 * clips). */
void gfx_print_at(gfx_state *gs, int x, int y);

/* PRINT @(...)'s pixel mode m 0..7 (3, 4, 6, 7 draw as 0, as the
 * firmware) for the text that follows, with the line wrap off; m = -1
 * when that PRINT ends: mode 0, wrap on. */
void gfx_print_mode(gfx_state *gs, int m);

/* The 0-based character column of the cursor (cursor_x / cell width), for
 * TAB(). */
int gfx_console_column(const gfx_state *gs);

#ifdef __cplusplus
}
#endif
#endif
