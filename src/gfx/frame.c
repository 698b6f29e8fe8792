/* frame.c - FRAME's cells, panels, overlays and virtual buffers
 * (gfx_frame.h). The only code that writes frame cells; it draws nothing. */
#include "gfx_frame.h"

#include <stdlib.h>
#include <string.h>

/* A write clipped to the main frame. */
static void put_main(gfx_frame *fr, int x, int y, uint16_t c)
{
    if (x >= 0 && x < fr->w && y >= 0 && y < fr->h)
        fr->cells[y * fr->w + x] = c;
}

gfx_frame_status gfx_frame_create(gfx_frame *fr, int w, int h)
{
    memset(fr, 0, sizeof *fr);
    size_t n = (size_t)w * (size_t)h;
    fr->cells = calloc(n ? n : 1, sizeof *fr->cells);
    fr->out = malloc((n ? n : 1) * sizeof *fr->out);
    if (!fr->cells || !fr->out) {
        gfx_frame_close(fr);
        return GFX_FRAME_NO_MEMORY;
    }
    memset(fr->out, 0xFF, n * sizeof *fr->out);
    fr->w = w;
    fr->h = h;
    fr->lcd_x = fr->lcd_y = -1;
    return GFX_FRAME_OK;
}

static void free_vbuf(gfx_frame *fr, gfx_frame_panel *p)
{
    if (!p->vbuf)
        return;
    fr->vbuf_cells -= (size_t)p->vw * (size_t)p->vh;
    free(p->vbuf);
    p->vbuf = NULL;
}

static void free_overlays(gfx_frame *fr)
{
    for (int i = 0; i < fr->novs; i++)
        free(fr->ovs[i].buffer);
    free(fr->ovs);
    fr->ovs = NULL;
    fr->novs = fr->cap_ovs = fr->zcounter = 0;
}

static void free_panels(gfx_frame *fr)
{
    for (int i = 0; i < fr->npanels; i++)
        free_vbuf(fr, &fr->panels[i]);
    free(fr->panels);
    fr->panels = NULL;
    fr->npanels = fr->cap_panels = 0;
}

void gfx_frame_close(gfx_frame *fr)
{
    free_overlays(fr);
    free_panels(fr);
    free(fr->cells);
    free(fr->out);
    memset(fr, 0, sizeof *fr);
    fr->lcd_x = fr->lcd_y = -1;
}

void gfx_frame_clear(gfx_frame *fr)
{
    memset(fr->cells, 0, (size_t)fr->w * (size_t)fr->h * sizeof *fr->cells);
    free_overlays(fr);
    free_panels(fr);
}

/* Room for `needed` panels; new ones zeroed (inactive). */
static gfx_frame_status ensure_panels(gfx_frame *fr, int needed)
{
    if (needed <= fr->cap_panels)
        return GFX_FRAME_OK;
    int cap = (needed + 7) & ~7;
    gfx_frame_panel *np = realloc(fr->panels, (size_t)cap * sizeof *np);
    if (!np)
        return GFX_FRAME_NO_MEMORY;
    memset(np + fr->cap_panels, 0, (size_t)(cap - fr->cap_panels) * sizeof *np);
    fr->panels = np;
    fr->cap_panels = cap;
    return GFX_FRAME_OK;
}

gfx_frame_panel *gfx_frame_panel_get(gfx_frame *fr, int id)
{
    return id >= 1 && id <= fr->npanels ? &fr->panels[id - 1] : NULL;
}

gfx_frame_overlay *gfx_frame_overlay_get(gfx_frame *fr, int id)
{
    for (int i = 0; i < fr->novs; i++)
        if (fr->ovs[i].id == id)
            return &fr->ovs[i];
    return NULL;
}

/* ---- grids, panels, overlays ---------------------------------------------- */

/* The glyph of the grid's junction at column c of cols, row r of rows. */
static int junction(int c, int cols, int r, int rows, bool d)
{
    if (r == 0)
        return c == 0 ? (d ? GFX_BOX_DTL : GFX_BOX_TL)
               : c == cols ? (d ? GFX_BOX_DTR : GFX_BOX_TR)
                           : (d ? GFX_BOX_DTDOWN : GFX_BOX_TDOWN);
    if (r == rows)
        return c == 0 ? (d ? GFX_BOX_DBL : GFX_BOX_BL)
               : c == cols ? (d ? GFX_BOX_DBR : GFX_BOX_BR)
                           : (d ? GFX_BOX_DTUP : GFX_BOX_TUP);
    return c == 0 ? (d ? GFX_BOX_DTLEFT : GFX_BOX_TLEFT)
           : c == cols ? (d ? GFX_BOX_DTRIGHT : GFX_BOX_TRIGHT)
                       : (d ? GFX_BOX_DCROSS : GFX_BOX_CROSS);
}

/* Line positions of a grid side: n cells of (span - n) / n interior, the
 * remainder one each to the first ones; pos[0] = 0, pos[n] = the far edge. */
static int *grid_lines(int span, int n)
{
    int *pos = malloc((size_t)(n + 1) * sizeof *pos);
    if (!pos)
        return NULL;
    int base = (span - n) / n, rem = (span - n) % n;
    pos[0] = 0;
    for (int i = 0; i < n; i++)
        pos[i + 1] = pos[i] + base + (i < rem) + 1;
    return pos;
}

gfx_frame_status gfx_frame_box(gfx_frame *fr, int x, int y, int w, int h,
                               int cols, int rows, int fc, bool dbl,
                               int panel_fc)
{
    int *cp = grid_lines(w, cols), *rp = grid_lines(h, rows);
    if (!cp || !rp || ensure_panels(fr, fr->npanels + cols * rows)) {
        free(cp);
        free(rp);
        return GFX_FRAME_NO_MEMORY;
    }
    int hch = dbl ? GFX_BOX_DH : GFX_BOX_H, vch = dbl ? GFX_BOX_DV : GFX_BOX_V;
    for (int r = 0; r <= rows; r++) {
        int yy = y + rp[r];
        for (int c = 0; c <= cols; c++)
            put_main(fr, x + cp[c], yy,
                     gfx_frame_cell(junction(c, cols, r, rows, dbl), fc, 0));
        for (int c = 0; c < cols; c++)
            for (int xx = x + cp[c] + 1; xx < x + cp[c + 1]; xx++)
                put_main(fr, xx, yy, gfx_frame_cell(hch, fc, 0));
    }
    for (int r = 0; r < rows; r++)
        for (int yy = y + rp[r] + 1; yy < y + rp[r + 1]; yy++)
            for (int c = 0; c <= cols; c++)
                put_main(fr, x + cp[c], yy, gfx_frame_cell(vch, fc, 0));
    for (int r = 0; r < rows; r++)
        for (int c = 0; c < cols; c++) {
            gfx_frame_panel *p = &fr->panels[fr->npanels++];
            free_vbuf(fr, p); /* slots past npanels are fresh; kept safe */
            memset(p, 0, sizeof *p);
            p->x1 = x + cp[c] + 1;
            p->y1 = y + rp[r] + 1;
            p->x2 = x + cp[c + 1] - 1;
            p->y2 = y + rp[r + 1] - 1;
            p->active = true;
            p->fc = (uint8_t)panel_fc;
        }
    free(cp);
    free(rp);
    return GFX_FRAME_OK;
}

gfx_frame_status gfx_frame_panel_define(gfx_frame *fr, int id, int x, int y,
                                        int w, int h, int panel_fc)
{
    if (ensure_panels(fr, id))
        return GFX_FRAME_NO_MEMORY;
    gfx_frame_panel *p = &fr->panels[id - 1];
    free_vbuf(fr, p);
    /* redefining an overlay's panel detaches it from the overlay's cells,
     * as on the firmware; the overlay stays, showing its border */
    memset(p, 0, sizeof *p);
    p->x1 = x;
    p->y1 = y;
    p->x2 = x + w - 1;
    p->y2 = y + h - 1;
    p->active = true;
    p->fc = (uint8_t)panel_fc;
    if (id > fr->npanels)
        fr->npanels = id;
    return GFX_FRAME_OK;
}

gfx_frame_status gfx_frame_overlay_new(gfx_frame *fr, int id, int w, int h,
                                       int fc, bool dbl, int panel_fc)
{
    if (ensure_panels(fr, id))
        return GFX_FRAME_NO_MEMORY;
    if (fr->panels[id - 1].active)
        return GFX_FRAME_PANEL_IN_USE;
    if (gfx_frame_overlay_get(fr, id))
        return GFX_FRAME_OVERLAY_EXISTS;
    if (fr->novs == fr->cap_ovs) {
        int cap = fr->cap_ovs + 8;
        gfx_frame_overlay *n = realloc(fr->ovs, (size_t)cap * sizeof *n);
        if (!n)
            return GFX_FRAME_NO_MEMORY;
        fr->ovs = n;
        fr->cap_ovs = cap;
    }
    uint16_t *buf = calloc((size_t)w * (size_t)h, sizeof *buf);
    if (!buf)
        return GFX_FRAME_NO_MEMORY;
    gfx_frame_overlay *ov = &fr->ovs[fr->novs++];
    memset(ov, 0, sizeof *ov);
    ov->buffer = buf;
    ov->w = w;
    ov->h = h;
    ov->id = id;
    int hch = dbl ? GFX_BOX_DH : GFX_BOX_H, vch = dbl ? GFX_BOX_DV : GFX_BOX_V;
    buf[0] = gfx_frame_cell(dbl ? GFX_BOX_DTL : GFX_BOX_TL, fc, 0);
    buf[w - 1] = gfx_frame_cell(dbl ? GFX_BOX_DTR : GFX_BOX_TR, fc, 0);
    buf[(h - 1) * w] = gfx_frame_cell(dbl ? GFX_BOX_DBL : GFX_BOX_BL, fc, 0);
    buf[(h - 1) * w + w - 1] = gfx_frame_cell(dbl ? GFX_BOX_DBR : GFX_BOX_BR, fc, 0);
    for (int x = 1; x < w - 1; x++) {
        buf[x] = gfx_frame_cell(hch, fc, 0);
        buf[(h - 1) * w + x] = gfx_frame_cell(hch, fc, 0);
    }
    for (int y = 1; y < h - 1; y++) {
        buf[y * w] = gfx_frame_cell(vch, fc, 0);
        buf[y * w + w - 1] = gfx_frame_cell(vch, fc, 0);
        for (int x = 1; x < w - 1; x++)
            buf[y * w + x] = ' '; /* opaque: hides the frame below */
    }
    gfx_frame_panel *p = &fr->panels[id - 1];
    free_vbuf(fr, p);
    memset(p, 0, sizeof *p);
    p->x1 = 1;
    p->y1 = 1;
    p->x2 = w - 2;
    p->y2 = h - 2;
    p->active = true;
    p->buffer = buf;
    p->stride = w;
    p->fc = (uint8_t)panel_fc;
    if (id > fr->npanels)
        fr->npanels = id;
    return GFX_FRAME_OK;
}

void gfx_frame_show(gfx_frame *fr, gfx_frame_overlay *ov, int x, int y)
{
    ov->ox = x;
    ov->oy = y;
    ov->visible = true;
    ov->z = ++fr->zcounter;
    fr->last_panel = ov->id;
}

void gfx_frame_hide(gfx_frame *fr, gfx_frame_overlay *ov)
{
    ov->visible = false;
    if (fr->last_panel == ov->id)
        fr->last_panel = 0;
}

void gfx_frame_destroy(gfx_frame *fr, gfx_frame_overlay *ov)
{
    gfx_frame_panel *p = &fr->panels[ov->id - 1];
    free_vbuf(fr, p);
    p->active = false;
    p->buffer = NULL;
    free(ov->buffer);
    int i = (int)(ov - fr->ovs);
    memmove(ov, ov + 1, (size_t)(fr->novs - i - 1) * sizeof *ov);
    fr->novs--;
}

gfx_frame_status gfx_frame_vbuf(gfx_frame *fr, gfx_frame_panel *p, int vw,
                                int vh)
{
    size_t n = (size_t)vw * (size_t)vh;
    free_vbuf(fr, p);
    if (fr->vbuf_cells + n > GFX_FRAME_VBUF_CELLS)
        return GFX_FRAME_NO_MEMORY;
    p->vbuf = malloc(n * sizeof *p->vbuf);
    if (!p->vbuf)
        return GFX_FRAME_NO_MEMORY;
    fr->vbuf_cells += n;
    p->vw = vw;
    p->vh = vh;
    p->sx = p->sy = 0;
    uint16_t blank = gfx_frame_cell(' ', p->fc, p->bc);
    for (size_t i = 0; i < n; i++)
        p->vbuf[i] = blank;
    p->cx = p->cy = 0;
    return GFX_FRAME_OK;
}

/* ---- writing into panels ---------------------------------------------------- */

/* Where panel writes go: the vbuf, else the overlay's or the main cells. */
static uint16_t *write_buf(gfx_frame *fr, gfx_frame_panel *p, int *stride)
{
    if (p->vbuf) {
        *stride = p->vw;
        return p->vbuf;
    }
    return (*stride = p->buffer ? p->stride : fr->w), p->buffer ? p->buffer : fr->cells;
}

/* Where the border is: the overlay's or the main cells, never the vbuf. */
static uint16_t *border_buf(gfx_frame *fr, gfx_frame_panel *p, int *stride)
{
    *stride = p->buffer ? p->stride : fr->w;
    return p->buffer ? p->buffer : fr->cells;
}

void gfx_frame_area(const gfx_frame_panel *p, int *w, int *h)
{
    *w = p->vbuf ? p->vw : p->x2 - p->x1 + 1;
    *h = p->vbuf ? p->vh : p->y2 - p->y1 + 1;
}

/* The write area: buffer, stride, origin and size. */
typedef struct area {
    uint16_t *buf;
    int stride, ox, oy, w, h;
} area;

static area area_of(gfx_frame *fr, gfx_frame_panel *p)
{
    area a;
    a.buf = write_buf(fr, p, &a.stride);
    a.ox = p->vbuf ? 0 : p->x1;
    a.oy = p->vbuf ? 0 : p->y1;
    gfx_frame_area(p, &a.w, &a.h);
    return a;
}

static void area_put(const area *a, int x, int y, uint16_t c)
{
    a->buf[(a->oy + y) * a->stride + a->ox + x] = c;
}

/* Up one line, the bottom line filled with `fill`, cursor on it. */
static void scroll_up(gfx_frame_panel *p, const area *a, uint16_t fill)
{
    for (int y = 1; y < a->h; y++)
        memmove(&a->buf[(a->oy + y - 1) * a->stride + a->ox],
                &a->buf[(a->oy + y) * a->stride + a->ox],
                (size_t)a->w * sizeof *a->buf);
    for (int x = 0; x < a->w; x++)
        area_put(a, x, a->h - 1, fill);
    p->cy = a->h - 1;
}

void gfx_frame_print(gfx_frame *fr, gfx_frame_panel *p, const char *text,
                     size_t len, int fc, bool wrap)
{
    area a = area_of(fr, p);
    uint16_t fill = gfx_frame_cell(' ', fc, p->bc);
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)text[i];
        if (p->cy >= a.h) {
            if (!wrap)
                break;
            scroll_up(p, &a, fill);
            p->cx = 0;
        }
        if (c == '\n') {
            p->cx = 0;
            p->cy++;
            continue;
        }
        if (c == '\r') {
            p->cx = 0;
            continue;
        }
        if (p->cx >= a.w) {
            if (!wrap)
                continue;
            p->cx = 0;
            if (++p->cy >= a.h)
                scroll_up(p, &a, fill);
        }
        area_put(&a, p->cx++, p->cy, gfx_frame_cell(c, fc, p->bc));
    }
}

void gfx_frame_input_prompt(gfx_frame *fr, gfx_frame_panel *p,
                            const char *text, size_t len, int fc)
{
    area a = area_of(fr, p);
    uint16_t fill = gfx_frame_cell(' ', fc, p->bc);
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)text[i];
        if (c == '\n') {
            p->cx = 0;
            p->cy++;
            continue;
        }
        if (c == '\r') {
            p->cx = 0;
            continue;
        }
        if (p->cx >= a.w) {
            p->cx = 0;
            p->cy++;
        }
        if (p->cy >= a.h) {
            scroll_up(p, &a, fill);
            p->cx = 0;
        }
        area_put(&a, p->cx++, p->cy, gfx_frame_cell(c, fc, p->bc));
    }
}

void gfx_frame_input_char(gfx_frame *fr, gfx_frame_panel *p, int c, int fc)
{
    area a = area_of(fr, p);
    if (p->cy >= a.h) {
        scroll_up(p, &a, gfx_frame_cell(' ', fc, p->bc));
        p->cx = 0;
    }
    area_put(&a, p->cx++, p->cy, gfx_frame_cell(c, fc, p->bc));
    if (p->cx >= a.w) {
        p->cx = 0;
        p->cy++;
    }
}

void gfx_frame_input_back(gfx_frame *fr, gfx_frame_panel *p, int fc)
{
    area a = area_of(fr, p);
    if (p->cx > 0) {
        p->cx--;
    } else if (p->cy > 0) {
        p->cy--;
        p->cx = a.w - 1;
    }
    /* the cursor can sit one row below the area after a wrap on the last
     * row; the firmware then writes there (into the next row of its
     * buffer): here the cell is only written inside the area */
    if (p->cy < a.h)
        area_put(&a, p->cx, p->cy, gfx_frame_cell(' ', fc, p->bc));
}

void gfx_frame_cls_panel(gfx_frame *fr, gfx_frame_panel *p)
{
    uint16_t fill = gfx_frame_cell(' ', p->fc, p->bc);
    if (p->vbuf) {
        for (size_t i = 0; i < (size_t)p->vw * (size_t)p->vh; i++)
            p->vbuf[i] = fill;
    } else {
        int stride;
        uint16_t *buf = border_buf(fr, p, &stride);
        for (int y = p->y1; y <= p->y2; y++)
            for (int x = p->x1; x <= p->x2; x++)
                buf[y * stride + x] = fill;
    }
    p->cx = p->cy = 0;
}

void gfx_frame_cls(gfx_frame *fr)
{
    memset(fr->cells, 0, (size_t)fr->w * (size_t)fr->h * sizeof *fr->cells);
    for (int i = 0; i < fr->npanels; i++) {
        gfx_frame_panel *p = &fr->panels[i];
        p->cx = p->cy = 0;
        if (p->vbuf) {
            uint16_t fill = gfx_frame_cell(' ', p->fc, p->bc);
            for (size_t k = 0; k < (size_t)p->vw * (size_t)p->vh; k++)
                p->vbuf[k] = fill;
        }
    }
}

void gfx_frame_title(gfx_frame *fr, gfx_frame_panel *p, const char *text,
                     size_t len, int fc)
{
    int stride;
    uint16_t *buf = border_buf(fr, p, &stride);
    int pw = p->x2 - p->x1 + 1;
    int n = (int)len > pw - 2 ? pw - 2 : (int)len;
    if (n < 0)
        n = 0;
    int start = (pw - n) / 2, by = p->y1 - 1;
    if (by < 0 || p->x1 < 1)
        return; /* a FRAME PANEL at the frame's edge has no border row */
    bool dbl = (buf[by * stride + p->x1 - 1] & 0xFF) == GFX_BOX_DTL;
    int bc = p->bc;
    int bx = p->x1 + start - 1;
    if (bx >= p->x1)
        buf[by * stride + bx] = gfx_frame_cell(dbl ? GFX_BOX_DS_TRIGHT : GFX_BOX_TRIGHT, fc, bc);
    for (int i = 0; i < n; i++)
        buf[by * stride + p->x1 + start + i] =
            gfx_frame_cell((unsigned char)text[i], fc, bc);
    bx = p->x1 + start + n;
    if (bx <= p->x2)
        buf[by * stride + bx] = gfx_frame_cell(dbl ? GFX_BOX_DS_TLEFT : GFX_BOX_TLEFT, fc, bc);
}

void gfx_frame_hline(gfx_frame *fr, gfx_frame_panel *p, int row, int fc,
                     bool dbl)
{
    int stride;
    uint16_t *buf = border_buf(fr, p, &stride);
    int hy = p->y1 + row;
    bool bdbl = p->y1 >= 1 && p->x1 >= 1 &&
                (buf[(p->y1 - 1) * stride + p->x1 - 1] & 0xFF) == GFX_BOX_DTL;
    int l, r;
    if (bdbl)
        l = dbl ? GFX_BOX_DTLEFT : GFX_BOX_SD_TLEFT,
        r = dbl ? GFX_BOX_DTRIGHT : GFX_BOX_SD_TRIGHT;
    else
        l = dbl ? GFX_BOX_DS_TLEFT : GFX_BOX_TLEFT,
        r = dbl ? GFX_BOX_DS_TRIGHT : GFX_BOX_TRIGHT;
    int bc = p->bc;
    /* the junctions sit in the side borders: clipped when a FRAME PANEL
     * touches the frame's edge (nothing outside the buffer is written) */
    int width = p->buffer ? p->stride : fr->w;
    if (p->x1 - 1 >= 0)
        buf[hy * stride + p->x1 - 1] = gfx_frame_cell(l, fc, bc);
    if (p->x2 + 1 < width)
        buf[hy * stride + p->x2 + 1] = gfx_frame_cell(r, fc, bc);
    for (int x = p->x1; x <= p->x2; x++)
        buf[hy * stride + x] = gfx_frame_cell(dbl ? GFX_BOX_DH : GFX_BOX_H, fc, bc);
}

void gfx_frame_text(gfx_frame *fr, int x, int y, const char *text, size_t len,
                    int fc, int bc)
{
    for (size_t i = 0; i < len; i++) {
        if (x == fr->w) {
            y++;
            x = 0;
        }
        if (y == fr->h)
            return;
        put_main(fr, x++, y, gfx_frame_cell((unsigned char)text[i], fc, bc));
    }
}

uint16_t gfx_frame_pcell(gfx_frame *fr, gfx_frame_panel *p, int x, int y)
{
    area a = area_of(fr, p);
    return a.buf[(a.oy + y) * a.stride + a.ox + x];
}

/* ---- the screen ------------------------------------------------------------- */

bool gfx_frame_cursor_at(gfx_frame *fr, int id, int *x, int *y,
                         gfx_frame_overlay **ovp)
{
    gfx_frame_panel *p = gfx_frame_panel_get(fr, id);
    if (!p || !p->active)
        return false;
    *x = p->x1 + p->cx - (p->vbuf ? p->sx : 0);
    *y = p->y1 + p->cy - (p->vbuf ? p->sy : 0);
    gfx_frame_overlay *ov = gfx_frame_overlay_get(fr, id);
    if (ov && ov->visible) {
        *x += ov->ox;
        *y += ov->oy;
    }
    *ovp = ov;
    return true;
}

bool gfx_frame_obscured(gfx_frame *fr, const gfx_frame_overlay *ov, int x,
                        int y)
{
    for (int i = 0; i < fr->novs; i++) {
        const gfx_frame_overlay *o = &fr->ovs[i];
        if (o == ov || !o->visible || o->z <= ov->z)
            continue;
        if (x >= o->ox && x < o->ox + o->w && y >= o->oy && y < o->oy + o->h)
            return true;
    }
    return false;
}

/* The vbuf's viewport into the panel's interior; outside the vbuf the
 * panel's blank. */
static void flush_vbuf(gfx_frame *fr, gfx_frame_panel *p)
{
    int stride;
    uint16_t *dst = border_buf(fr, p, &stride);
    int pw = p->x2 - p->x1 + 1, ph = p->y2 - p->y1 + 1;
    uint16_t blank = gfx_frame_cell(' ', p->fc, p->bc);
    for (int y = 0; y < ph; y++) {
        int sy = p->sy + y;
        for (int x = 0; x < pw; x++) {
            int sx = p->sx + x;
            bool in = sx >= 0 && sx < p->vw && sy >= 0 && sy < p->vh;
            dst[(p->y1 + y) * stride + p->x1 + x] = in ? p->vbuf[sy * p->vw + sx] : blank;
        }
    }
}

int gfx_frame_render(gfx_frame *fr,
                     void (*fn)(void *ctx, int x, int y, uint16_t cell),
                     void *ctx)
{
    for (int i = 0; i < fr->npanels; i++)
        if (fr->panels[i].active && fr->panels[i].vbuf)
            flush_vbuf(fr, &fr->panels[i]);
    int changed = 0;
    for (int y = 0; y < fr->h; y++)
        for (int x = 0; x < fr->w; x++) {
            uint16_t c = fr->cells[y * fr->w + x];
            int best = -1;
            for (int i = 0; i < fr->novs; i++) {
                const gfx_frame_overlay *o = &fr->ovs[i];
                if (!o->visible || x < o->ox || x >= o->ox + o->w ||
                    y < o->oy || y >= o->oy + o->h || o->z <= best)
                    continue;
                best = o->z;
                c = o->buffer[(y - o->oy) * o->w + x - o->ox];
            }
            if (c == fr->out[y * fr->w + x])
                continue;
            fr->out[y * fr->w + x] = c;
            changed++;
            if (fn)
                fn(ctx, x, y, c);
        }
    return changed;
}
