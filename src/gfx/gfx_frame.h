/* gfx_frame.h - FRAME's character-cell buffer (docs/FRAME_User_Manual.md of
 * the firmware): the frame of w x h cells, the shadow of what was last
 * rendered, panels (the interiors of FRAME BOX grids, FRAME PANEL, the
 * overlays), overlays with their own cells and z-order, and virtual
 * buffers. Pure data: no drawing, no I/O, no BASIC errors; src/bind/
 * cmd_frame.c checks the arguments as the firmware does, calls these and
 * turns gfx_frame_render's changed cells into pixels and the serial
 * stream.
 *
 * A cell is 16 bits: the character (bits 0-7), the RGB121 foreground
 * (8-11) and background (12-15); 0 is an empty cell, drawn as a space. */
#ifndef RAYMITE_GFX_FRAME_H
#define RAYMITE_GFX_FRAME_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* CP437 box-drawing characters FRAME draws with. */
enum {
    GFX_BOX_V = 179, GFX_BOX_H = 196, GFX_BOX_TL = 218, GFX_BOX_TR = 191,
    GFX_BOX_BL = 192, GFX_BOX_BR = 217, GFX_BOX_CROSS = 197,
    GFX_BOX_TDOWN = 194, GFX_BOX_TUP = 193, GFX_BOX_TLEFT = 195,
    GFX_BOX_TRIGHT = 180,
    GFX_BOX_DV = 186, GFX_BOX_DH = 205, GFX_BOX_DTL = 201, GFX_BOX_DTR = 187,
    GFX_BOX_DBL = 200, GFX_BOX_DBR = 188, GFX_BOX_DCROSS = 206,
    GFX_BOX_DTDOWN = 203, GFX_BOX_DTUP = 202, GFX_BOX_DTLEFT = 204,
    GFX_BOX_DTRIGHT = 185,
    GFX_BOX_DS_TLEFT = 198,  /* single vertical, double horizontal right */
    GFX_BOX_DS_TRIGHT = 181, /* single vertical, double horizontal left */
    GFX_BOX_SD_TLEFT = 199,  /* double vertical, single horizontal right */
    GFX_BOX_SD_TRIGHT = 182  /* double vertical, single horizontal left */
};

/* The largest virtual buffer side (FRAME VBUF's range) and the cells all
 * virtual buffers together may hold: the device's heap is a few hundred
 * KB, so a vbuf that could never be allocated there is refused here as
 * "Not enough memory" instead of taking gigabytes of host memory. */
#define GFX_FRAME_VBUF_MAX 10000
#define GFX_FRAME_VBUF_CELLS (4u * 1024u * 1024u)

static inline uint16_t gfx_frame_cell(int ch, int fc, int bc)
{
    return (uint16_t)((ch & 0xFF) | ((fc & 15) << 8) | ((bc & 15) << 12));
}

typedef struct gfx_frame_panel {
    int x1, y1, x2, y2; /* interior, inclusive, in its buffer's cells */
    int cx, cy;         /* cursor, relative to the interior (or the vbuf) */
    bool active;
    uint16_t *buffer;   /* an overlay's cells; NULL: the main frame */
    int stride;         /* the overlay's width */
    uint8_t fc, bc;     /* default colours, RGB121 */
    uint16_t *vbuf;     /* virtual buffer (NULL: none) */
    int vw, vh, sx, sy; /* its size and the viewport's offset */
} gfx_frame_panel;

typedef struct gfx_frame_overlay {
    uint16_t *buffer;   /* w x h cells, border included */
    int w, h, id;       /* id: its panel */
    int ox, oy;         /* where it shows on the main frame */
    bool visible;
    int z;              /* higher is on top */
} gfx_frame_overlay;

typedef struct gfx_frame {
    int w, h;           /* 0 x 0 and cells NULL: no frame */
    uint16_t *cells;    /* w x h */
    uint16_t *out;      /* what the last render drew (0xFFFF: unknown) */
    gfx_frame_panel *panels; /* panels[id - 1], id 1..npanels */
    int npanels, cap_panels;
    gfx_frame_overlay *ovs;
    int novs, cap_ovs, zcounter;
    size_t vbuf_cells;  /* cells of all vbufs (GFX_FRAME_VBUF_CELLS) */
    /* FRAME CURSOR ON and the panel it follows (the last printed / shown) */
    bool cursor_on;
    int last_panel;
    /* the inverted cell of the screen cursor and its blink */
    bool lcd_active;
    int lcd_x, lcd_y;
    double blink_ms;
    bool blink_on;
} gfx_frame;

/* Results of the calls that can fail. */
typedef enum gfx_frame_status {
    GFX_FRAME_OK = 0,
    GFX_FRAME_NO_MEMORY,
    GFX_FRAME_PANEL_IN_USE,  /* "Panel ID already in use" */
    GFX_FRAME_OVERLAY_EXISTS /* "Overlay already exists" */
} gfx_frame_status;

/* FRAME CREATE: a w x h frame of empty cells, no panels, the shadow all
 * unknown (so the first render draws every cell). fr must be closed. */
gfx_frame_status gfx_frame_create(gfx_frame *fr, int w, int h);
/* FRAME CLOSE (and the end of a program): everything freed, fr zeroed.
 * Safe on a closed frame. */
void gfx_frame_close(gfx_frame *fr);
/* FRAME CLEAR: every cell empty, every panel, overlay and vbuf gone. */
void gfx_frame_clear(gfx_frame *fr);

/* The panel id (1..npanels), or NULL. */
gfx_frame_panel *gfx_frame_panel_get(gfx_frame *fr, int id);
/* The overlay of panel id, or NULL. */
gfx_frame_overlay *gfx_frame_overlay_get(gfx_frame *fr, int id);

/* FRAME BOX: the grid of cols x rows (ranges checked by the caller: the
 * box fits, w >= 2 cols, h >= 2 rows) in colour fc, double lines if dbl;
 * its interiors become the next panels, row by row, with foreground
 * panel_fc and background 0. */
gfx_frame_status gfx_frame_box(gfx_frame *fr, int x, int y, int w, int h,
                               int cols, int rows, int fc, bool dbl,
                               int panel_fc);
/* FRAME PANEL id, x, y, w, h: defines or redefines panel id (its vbuf
 * freed), extending the panel list. */
gfx_frame_status gfx_frame_panel_define(gfx_frame *fr, int id, int x, int y,
                                        int w, int h, int panel_fc);
/* FRAME OVERLAY id, w, h: a hidden overlay with a border in fc (double if
 * dbl) and an interior of spaces; panel id its interior. */
gfx_frame_status gfx_frame_overlay_new(gfx_frame *fr, int id, int w, int h,
                                       int fc, bool dbl, int panel_fc);
/* FRAME SHOW id, x, y (on top) / FRAME HIDE / FRAME DESTROY of overlay ov. */
void gfx_frame_show(gfx_frame *fr, gfx_frame_overlay *ov, int x, int y);
void gfx_frame_hide(gfx_frame *fr, gfx_frame_overlay *ov);
void gfx_frame_destroy(gfx_frame *fr, gfx_frame_overlay *ov);
/* FRAME VBUF: panel p gets a vw x vh buffer of spaces in its colours,
 * scroll and cursor at 0. */
gfx_frame_status gfx_frame_vbuf(gfx_frame *fr, gfx_frame_panel *p, int vw,
                                int vh);

/* FRAME TITLE: text centred in the panel's top border between tees. */
void gfx_frame_title(gfx_frame *fr, gfx_frame_panel *p, const char *text,
                     size_t len, int fc);
/* FRAME HLINE: a divider across the interior at row, tees in the borders. */
void gfx_frame_hline(gfx_frame *fr, gfx_frame_panel *p, int row, int fc,
                     bool dbl);
/* FRAME PRINT: text at the panel's cursor in fc on the panel's background;
 * "\n" and "\r" move the cursor; without wrap what passes the right edge
 * or the bottom is dropped, with wrap it wraps and scrolls. */
void gfx_frame_print(gfx_frame *fr, gfx_frame_panel *p, const char *text,
                     size_t len, int fc, bool wrap);
/* FRAME CLS id: the interior (or the whole vbuf) filled with spaces in
 * the panel's colours, the cursor at 0, 0. */
void gfx_frame_cls_panel(gfx_frame *fr, gfx_frame_panel *p);
/* FRAME CLS: every main cell empty, every cursor at 0, 0, vbufs blanked. */
void gfx_frame_cls(gfx_frame *fr);
/* FRAME x, y, text: written across rows (wrapping at the right edge),
 * dropped past the bottom. */
void gfx_frame_text(gfx_frame *fr, int x, int y, const char *text, size_t len,
                    int fc, int bc);

/* FRAME INPUT's steps: the prompt (wraps, scrolls), one typed character
 * (wraps after it, scrolls before it when the cursor is past the bottom)
 * and a backspace over the last of n typed characters. */
void gfx_frame_input_prompt(gfx_frame *fr, gfx_frame_panel *p,
                            const char *text, size_t len, int fc);
void gfx_frame_input_char(gfx_frame *fr, gfx_frame_panel *p, int c, int fc);
void gfx_frame_input_back(gfx_frame *fr, gfx_frame_panel *p, int fc);

/* The cell of the panel's buffer at (x, y) of its write area (the vbuf's
 * coordinates when it has one), x, y in range (FRAME(PCELL)). */
uint16_t gfx_frame_pcell(gfx_frame *fr, gfx_frame_panel *p, int x, int y);
/* The write area's size: the vbuf's, else the interior's. */
void gfx_frame_area(const gfx_frame_panel *p, int *w, int *h);

/* Where panel id's cursor is on the screen, in cells: its interior plus
 * the cursor, minus the scroll, plus its overlay's position when shown.
 * *ov gets its overlay (NULL for a main panel). false if id is no active
 * panel. */
bool gfx_frame_cursor_at(gfx_frame *fr, int id, int *x, int *y,
                         gfx_frame_overlay **ov);
/* true if a visible overlay above ov covers (x, y). */
bool gfx_frame_obscured(gfx_frame *fr, const gfx_frame_overlay *ov, int x,
                        int y);

/* FRAME WRITE's composition: vbuf viewports copied into their panels,
 * then every cell whose composite (the main cell, or the highest visible
 * overlay's) differs from the shadow is handed to fn in row order, with
 * the shadow updated. Returns the number of changed cells. */
int gfx_frame_render(gfx_frame *fr,
                     void (*fn)(void *ctx, int x, int y, uint16_t cell),
                     void *ctx);

#ifdef __cplusplus
}
#endif
#endif
