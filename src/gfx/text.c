/* Fonts, glyph drawing, FONT and TEXT (spec 8.10, 8.12): justification,
 * the five orientations, scale and transparent background. */
#include "internal.h"

#include "font_data.h"

/* the bytes a built-in table holds: its header and every glyph */
static size_t builtin_bytes(const uint8_t *d)
{
    return d ? 4 + ((size_t)d[3] * d[0] * d[1] + 7) / 8 : 0;
}

static const uint8_t *builtin(const gfx_state *gs, int n)
{
    if (n == 3 && gs->edition != GFX_ED_VGA) /* the firmware's initFonts() */
        return gfx_font3_hdmi;
    return gfx_font_data[n];
}

void gfx_fonts_builtin(gfx_state *gs)
{
    for (int n = 0; n <= GFX_FONT_SLOTS; n++) {
        gs->fonts[n] = builtin(gs, n);
        gs->font_bytes[n] = builtin_bytes(gs->fonts[n]);
    }
}

void gfx_fonts_edition(gfx_state *gs)
{
    if (gs->fonts[3] == gfx_font_data[3] || gs->fonts[3] == gfx_font3_hdmi) {
        gs->fonts[3] = builtin(gs, 3);
        gs->font_bytes[3] = builtin_bytes(gs->fonts[3]);
    }
}

gfx_status gfx_font_define(gfx_state *gs, int n, const uint8_t *data, size_t len)
{
    if (n < 1 || n > GFX_FONT_SLOTS)
        return GFX_ERR_RANGE;
    if (!data) {
        data = builtin(gs, n);
        len = builtin_bytes(data);
    }
    gs->fonts[n] = data;
    gs->font_bytes[n] = len;
    return GFX_OK;
}

bool gfx_font_info_get(const gfx_state *gs, int n, gfx_font_info *out)
{
    if (n < 1 || n > GFX_FONT_SLOTS || !gs->fonts[n] || gs->font_bytes[n] < 4)
        return false;
    const uint8_t *d = gs->fonts[n];
    out->w = d[0];
    out->h = d[1];
    out->first = d[2];
    out->count = d[3];
    out->bits = d + 4;
    out->nbytes = gs->font_bytes[n] - 4;
    return out->w > 0 && out->h > 0 && out->count > 0;
}

bool gfx_glyph_font(const gfx_state *gs, int n, int ch, int scale,
                    gfx_font_info *out, int *out_scale)
{
    *out_scale = scale;
    if (n == 6 && (ch == '+' || ch == '-' || ch == '=') &&
        gfx_font_info_get(gs, 1, out)) {
        *out_scale = scale * 4;
        return true;
    }
    return gfx_font_info_get(gs, n, out);
}

bool gfx_font_cell(const gfx_state *gs, int n, int *w, int *h)
{
    gfx_font_info f;
    if (!gfx_font_info_get(gs, n, &f))
        return false;
    *w = f.w;
    *h = f.h;
    return true;
}

gfx_status gfx_font(gfx_state *gs, int n, int scale)
{
    gfx_font_info f;
    if (!gfx_font_info_get(gs, n, &f))
        return GFX_ERR_NO_FONT;
    if (scale < 1 || scale > GFX_SCALE_MAX)
        return GFX_ERR_RANGE;
    gs->font = n;
    gs->font_scale = scale;
    return GFX_OK;
}

int gfx_font_width(const gfx_state *gs)
{
    gfx_font_info f;
    return gfx_font_info_get(gs, gs->font, &f) ? f.w * gs->font_scale : 0;
}

int gfx_font_height(const gfx_state *gs)
{
    gfx_font_info f;
    return gfx_font_info_get(gs, gs->font, &f) ? f.h * gs->font_scale : 0;
}

/* The firmware's addressing: glyph k starts at byte k * w * h / 8
 * (rounded down) and pixel i = y * w + x is bit (w * h - i - 1) % 8 of
 * byte i / 8 from there, which is the most significant bit first when
 * w * h is a multiple of 8 (every built-in font). */
static bool glyph_bit(const gfx_font_info *f, int k, int gx, int gy)
{
    long wh = (long)f->w * f->h, i = (long)gy * f->w + gx;
    size_t at = (size_t)(k * wh / 8 + i / 8);
    if (at >= f->nbytes)
        return false;
    return (f->bits[at] >> ((wh - i - 1) % 8)) & 1;
}

/* What a glyph's set ("on") and clear ("off") pixels store; -1 = leave.
 * 4-bit: the colours' indexes (bc < 0 transparent). 1-bit (the firmware's
 * DrawBitmap for MODE 1): a glyph whose box lies on tile boundaries
 * colours those tiles fc on bc first; then black text on a colour outside
 * the tiles is drawn inverted, and otherwise the text's pixels are set
 * (cleared for black text) and the rest set for a colour background,
 * cleared for black, left for a transparent one. */
static void glyph_inks(const gfx_surf *s, int x, int y, int bw, int bh,
                       int scale, int32_t fc, int32_t bc, int *on, int *off)
{
    if (s->bpp != 1) {
        *on = (int)gfx_surf_colour(s, fc);
        *off = bc < 0 ? -1 : (int)gfx_surf_colour(s, bc);
        return;
    }
    bool match = s->tfg && x % 8 == 0 && y % s->th == 0 &&
                 (bw * scale) % 8 == 0 && (bh * scale) % s->th == 0;
    if (fc == 0 && bc > 0 && !match) {
        *on = 0;
        *off = 1;
        return;
    }
    if (match) {
        long long xt = x / 8, yt = y / s->th;
        long long ex = xt + (long long)bw * scale / 8, ey = yt + (long long)bh * scale / s->th;
        if (ex > s->tcols)
            ex = s->tcols;
        if (ey > s->trows)
            ey = s->trows;
        for (long long ty = yt < 0 ? 0 : yt; ty < ey; ty++)
            for (long long tx = xt < 0 ? 0 : xt; tx < ex; tx++) {
                s->tfg[ty * s->tcols + tx] = gfx_rgb121((uint32_t)fc);
                s->tbg[ty * s->tcols + tx] = gfx_rgb121((uint32_t)bc);
            }
    }
    if (fc == 0 && bc != 0 && fc != bc && bc != -1)
        fc = 1;
    if (bc <= 0 || fc == 0) {
        *on = fc ? 1 : 0;
        *off = bc > 0 ? 1 : bc == 0 ? 0 : -1;
    } else {
        *on = 1;
        *off = 0;
    }
}

bool gfx_draw_glyph(const gfx_surf *s, const gfx_font_info *f, int ch, int x,
                    int y, int scale, char o, int32_t fc, int32_t bc)
{
    int k = ch - f->first;
    bool turned = o == 'U' || o == 'D';
    int bw = turned ? f->h : f->w, bh = turned ? f->w : f->h;
    long long cw = (long long)bw * scale, chh = (long long)bh * scale;
    if (k < 0 || k >= f->count) { /* the firmware's blank: one pixel more */
        gfx_fw_rect(s, x, y, (long long)x + cw, (long long)y + chh,
                    gfx_surf_colour(s, bc));
        return false;
    }
    if ((long long)x + cw <= 0 || (long long)y + chh <= 0 || x >= s->w ||
        y >= s->h)
        return true; /* entirely off the surface */
    int on_v, off_v;
    glyph_inks(s, x, y, bw, bh, scale, fc, bc, &on_v, &off_v);
    for (int gy = 0; gy < f->h; gy++) {
        for (int gx = 0; gx < f->w; gx++) {
            bool on = glyph_bit(f, k, gx, gy);
            int v = on ? on_v : off_v;
            if (v < 0)
                continue;
            int ox, oy; /* the glyph pixel's place in the turned cell */
            switch (o) {
            case 'I': ox = f->w - 1 - gx; oy = f->h - 1 - gy; break;
            case 'U': ox = gy; oy = f->w - 1 - gx; break;
            case 'D': ox = f->h - 1 - gy; oy = gx; break;
            default: ox = gx; oy = gy; break;
            }
            long long px = (long long)x + (long long)ox * scale;
            long long py = (long long)y + (long long)oy * scale;
            if (px + scale <= 0 || py + scale <= 0 || px >= s->w || py >= s->h)
                continue;
            gfx_surf_rect(s, (int)(px < 0 ? 0 : px), (int)(py < 0 ? 0 : py),
                          (int)(px + scale - 1), (int)(py + scale - 1),
                          (gfx_ink)v);
        }
    }
    return true;
}

void gfx_text_style_default(const gfx_state *gs, gfx_text_style *st)
{
    st->h = 'L';
    st->v = 'T';
    st->o = 'N';
    st->font = gs->font;
    st->scale = gs->font_scale;
    st->fc = gs->fg;
    st->bc = gs->bg;
}

static char upper(char c)
{
    return c >= 'a' && c <= 'z' ? (char)(c - 'a' + 'A') : c;
}

static bool one_of(char c, const char *set)
{
    for (; *set; set++)
        if (c == *set)
            return true;
    return false;
}

gfx_status gfx_text_justify(gfx_text_style *st, const char *just, size_t len)
{
    static const char *const sets[3] = {"LCR", "TMB", "NVIUD"};
    char got[3] = {st->h, st->v, st->o};
    if (len > 3)
        return GFX_ERR_JUSTIFY;
    for (size_t i = 0; i < len; i++) {
        char c = upper(just[i]);
        if (c == ' ')
            continue; /* a blank keeps the default */
        if (!one_of(c, sets[i]))
            return GFX_ERR_JUSTIFY;
        got[i] = c;
    }
    st->h = got[0];
    st->v = got[1];
    st->o = got[2];
    return GFX_OK;
}

gfx_status gfx_text(gfx_state *gs, int x, int y, const char *s, size_t len,
                    const gfx_text_style *st)
{
    gfx_font_info f;
    if (!gfx_font_info_get(gs, st->font, &f))
        return GFX_ERR_NO_FONT;
    if (st->scale < 1 || st->scale > GFX_SCALE_MAX)
        return GFX_ERR_RANGE;
    if (!one_of(st->h, "LCR") || !one_of(st->v, "TMB") ||
        !one_of(st->o, "NVIUD"))
        return GFX_ERR_JUSTIFY;
    if (len == 0)
        return GFX_OK;
    gfx_surf sf = gfx_surf_target(gs);
    long long n = (long long)len, sc = st->scale;
    long long cw = f.w * sc, ch = f.h * sc; /* one upright cell */
    long long bw, bh, stepx = 0, stepy = 0; /* box and per-character step */
    char o = st->o;
    switch (o) {
    case 'V': bw = cw; bh = n * ch; stepy = ch; break;
    case 'U': case 'D': bw = ch; bh = n * cw; stepy = cw; break;
    default: bw = n * cw; bh = ch; stepx = cw; break;
    }
    long long left = x - (st->h == 'C' ? bw / 2 : st->h == 'R' ? bw : 0);
    long long top = y - (st->v == 'M' ? bh / 2 : st->v == 'B' ? bh : 0);
    /* Inverted text reads right to left and U text bottom to top, so
     * their first character sits at the far end of the box. */
    bool reverse = o == 'I' || o == 'U';
    char glyph_o = o == 'V' ? 'N' : o;
    for (long long i = 0; i < n; i++) {
        long long slot = reverse ? n - 1 - i : i;
        long long px = left + slot * stepx, py = top + slot * stepy;
        if (px >= sf.w || py >= sf.h)
            continue;
        if (px < -(long long)GFX_MAX_W * 16 || py < -(long long)GFX_MAX_H * 16)
            continue; /* far off: cannot reach the surface */
        gfx_font_info gf;
        int gscale;
        gfx_glyph_font(gs, st->font, (unsigned char)s[i], st->scale, &gf, &gscale);
        gfx_draw_glyph(&sf, &gf, (unsigned char)s[i], (int)px, (int)py,
                       gscale, glyph_o, st->fc, st->bc);
    }
    return GFX_OK;
}
