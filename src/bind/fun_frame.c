/* fun_frame.c - FRAME(): the frame's size, panels and overlays, cursor,
 * colours, cells and virtual buffers, and FRAME(INKEY), with the
 * firmware's messages ("Panel % not active", "Unknown FRAME function"). */
#include "bind_int.h"

static bas_value frame_key(bas_vm *vm, bind_ctx *b)
{
    gfx_frame *fr = &b->frame;
    if (!fr->cells)
        bas_error(vm, "Frame not created");
    int x, y;
    gfx_frame_overlay *ov;
    if (fr->cursor_on && gfx_frame_cursor_at(fr, fr->last_panel, &x, &y, &ov))
        bind_frame_blink(b, x, y);
    int c = bas_console_getc(vm, 0);
    if (c < 0)
        return bas_string("", 0);
    static char one[1]; /* the core copies a returned string at once */
    one[0] = (char)c;
    return bas_string(one, 1);
}

/* The panel id of argument 0 (1..npanels); active unless any is set. */
static gfx_frame_panel *arg_panel(bas_vm *vm, bas_args *a, gfx_frame *fr,
                                  bool any, int *idp)
{
    int id = (int)bas_arg_int(a, 0, 1, fr->npanels);
    gfx_frame_panel *p = gfx_frame_panel_get(fr, id);
    if (!any && !p->active)
        bas_error(vm, "Panel %d not active", id);
    *idp = id;
    return p;
}

static bas_value fun_frame(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ud;
    gfx_frame *fr = &b->frame;
    int id;
    if (bas_arg_word(a, "WIDTH"))
        return bas_int(fr->w);
    if (bas_arg_word(a, "HEIGHT"))
        return bas_int(fr->h);
    if (bas_arg_word(a, "PANELS")) {
        int n = 0;
        for (int i = 0; i < fr->npanels; i++)
            n += fr->panels[i].active;
        return bas_int(n);
    }
    if (bas_arg_word(a, "OVERLAYS"))
        return bas_int(fr->novs);
    if (bas_arg_word(a, "PW")) {
        gfx_frame_panel *p = arg_panel(vm, a, fr, false, &id);
        return bas_int(p->x2 - p->x1 + 1);
    }
    if (bas_arg_word(a, "PH")) {
        gfx_frame_panel *p = arg_panel(vm, a, fr, false, &id);
        return bas_int(p->y2 - p->y1 + 1);
    }
    if (bas_arg_word(a, "PX"))
        return bas_int(arg_panel(vm, a, fr, false, &id)->cx);
    if (bas_arg_word(a, "PY"))
        return bas_int(arg_panel(vm, a, fr, false, &id)->cy);
    if (bas_arg_word(a, "FC"))
        return bas_int(arg_panel(vm, a, fr, false, &id)->fc);
    if (bas_arg_word(a, "BC"))
        return bas_int(arg_panel(vm, a, fr, false, &id)->bc);
    if (bas_arg_word(a, "ACTIVE"))
        return bas_int(arg_panel(vm, a, fr, true, &id)->active);
    if (bas_arg_word(a, "VISIBLE")) {
        arg_panel(vm, a, fr, true, &id);
        gfx_frame_overlay *ov = gfx_frame_overlay_get(fr, id);
        if (!ov)
            bas_error(vm, "Panel %d is not an overlay", id);
        return bas_int(ov->visible);
    }
    if (bas_arg_word(a, "CELL")) {
        int x = (int)bas_arg_int(a, 0, 0, fr->w - 1);
        int y = (int)bas_arg_int(a, 1, 0, fr->h - 1);
        return bas_int(fr->cells[y * fr->w + x]);
    }
    if (bas_arg_word(a, "PCELL")) {
        gfx_frame_panel *p = arg_panel(vm, a, fr, false, &id);
        int pw, ph;
        gfx_frame_area(p, &pw, &ph);
        int x = (int)bas_arg_int(a, 1, 0, pw - 1);
        int y = (int)bas_arg_int(a, 2, 0, ph - 1);
        return bas_int(gfx_frame_pcell(fr, p, x, y));
    }
    if (bas_arg_word(a, "VW")) {
        gfx_frame_panel *p = arg_panel(vm, a, fr, false, &id);
        return bas_int(p->vbuf ? p->vw : 0);
    }
    if (bas_arg_word(a, "VH")) {
        gfx_frame_panel *p = arg_panel(vm, a, fr, false, &id);
        return bas_int(p->vbuf ? p->vh : 0);
    }
    if (bas_arg_word(a, "SX")) {
        gfx_frame_panel *p = arg_panel(vm, a, fr, false, &id);
        return bas_int(p->vbuf ? p->sx : 0);
    }
    if (bas_arg_word(a, "SY")) {
        gfx_frame_panel *p = arg_panel(vm, a, fr, false, &id);
        return bas_int(p->vbuf ? p->sy : 0);
    }
    if (bas_arg_word(a, "INKEY"))
        return frame_key(vm, b);
    bas_error(vm, "Unknown FRAME function");
}

int bind_frame_fun_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_function(vm, "FRAME", fun_frame, b, BAS_FN_BRACKETS) ? -1 : 0;
}
