/* The editions' display modes: which MODE numbers each build has at each
 * OPTION RESOLUTION, their sizes and pixel formats (the main manual's
 * "Graphics Functions / Supported Hardware" tables and MODE entries,
 * settled by the firmware's graphics/Screens.h sizes and setmode()). */
#include "gfx.h"

typedef struct res_def {
    int w, h;
    bool vga;        /* the VGA build has it too */
    bool full;       /* HDMI "FullColour": MODE 4 exists */
    int div2, div3;  /* MODE 2 / 5 and MODE 3 divide both sides by this */
} res_def;

static const res_def resolutions[] = {
    {640, 480, true, true, 2, 1},   {720, 400, true, true, 2, 1},
    {800, 600, true, false, 2, 1},  {848, 480, true, false, 2, 1},
    {800, 480, false, false, 2, 1}, {1024, 600, false, false, 4, 2},
    {1280, 720, false, false, 4, 2}, {1024, 768, false, false, 4, 2},
};

static const res_def *find(gfx_edition ed, int w, int h)
{
    for (size_t i = 0; i < sizeof resolutions / sizeof resolutions[0]; i++) {
        const res_def *r = &resolutions[i];
        if (r->w == w && r->h == h && (ed == GFX_ED_HDMI || r->vga))
            return r;
    }
    return NULL;
}

bool gfx_resolution_ok(gfx_edition ed, int w, int h)
{
    if (ed == GFX_ED_LCD)
        return w >= 8 && h >= 8 && w <= GFX_MAX_W && h <= GFX_MAX_H;
    return find(ed, w, h) != NULL;
}

int gfx_mode_max(gfx_edition ed)
{
    return ed == GFX_ED_HDMI ? 5 : ed == GFX_ED_LCD ? 0 : 3;
}

gfx_status gfx_mode_geometry(gfx_edition ed, int rw, int rh, int n, int *w,
                             int *h, gfx_fmt *fmt)
{
    if (ed == GFX_ED_LCD) { /* the panel itself, RGB565 */
        if (n != 1 || !gfx_resolution_ok(ed, rw, rh))
            return GFX_ERR_MODE;
        *w = rw;
        *h = rh;
        *fmt = GFX_FMT_565;
        return GFX_OK;
    }
    const res_def *r = find(ed, rw, rh);
    if (!r || n < 1 || n > gfx_mode_max(ed))
        return GFX_ERR_MODE;
    if (n == 4 && !r->full)
        return GFX_ERR_MODE_RES;
    int d = n == 1 ? 1 : n == 3 ? r->div3 : r->div2;
    *w = rw / d;
    *h = rh / d;
    *fmt = n == 1 ? GFX_FMT_MONO : n == 4 ? GFX_FMT_555 : n == 5 ? GFX_FMT_332 : GFX_FMT_121;
    return GFX_OK;
}
