/* cmd_draw3d.c - the DRAW3D command and DRAW3D() function (the main
 * manual's Appendix J and the firmware's graphics/Draw3D.c, which settle
 * the argument counts, ranges, the order of the checks and the texts;
 * docs/3d.md says where the newer 3D_Graphics_User_Manual.md differs).
 * The engine is src/gfx/draw3d.c. */
#include "bind_int.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gfx_draw3d.h"

static bind_ctx *ctx(void *ud)
{
    return ud;
}

static gfx_3dobj *obj_arg(bas_vm *vm, bas_args *a, int i, bind_ctx *b, int *n)
{
    *n = (int)bas_arg_int(a, i, 1, GFX_3D_OBJECTS);
    gfx_3dobj *o = b->d3.obj[*n];
    if (!o)
        bind_fail(vm, "Object % does not exist", *n);
    return o;
}

/* A whole integer array NAME() of one dimension (parseintegerarray's texts). */
static const int64_t *int_array(bas_vm *vm, bas_args *a, int i, int argno, size_t *count)
{
    bas_array arr;
    if (!bas_arg_array(a, i, &arr) || arr.type != BAS_INTEGER)
        bind_fail(vm, "Argument % must be an integer array", argno);
    if (arr.ndim != 1)
        bind_fail(vm, "Argument % must be a 1D integer point array", argno);
    *count = arr.count;
    return arr.ints;
}

/* n, x, y, z [, nonormals [, depthmode]] of SHOW and WRITE */
static void show(bas_vm *vm, bas_args *a, bind_ctx *b, bool clear)
{
    int argc = bas_arg_count(a);
    if (argc < 4)
        bas_error(vm, "Argument count");
    if (argc > 6)
        bas_error(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 0, 1, GFX_3D_OBJECTS);
    int x = (int)bas_arg_int(a, 1, -32766, 32766);
    int y = (int)bas_arg_int(a, 2, -32766, 32766);
    int z = bind_coord_clip(bas_arg_int(a, 3, INT64_MIN, INT64_MAX));
    int nonormals = (int)bind_arg_int_or(a, 4, 0, 1, 0);
    int depthmode = argc == 6 ? (int)bas_arg_int(a, 5, 0, 2) : 0;
    gfx_3dobj *o = b->d3.obj[n];
    if (!o)
        bind_fail(vm, "Object % does not exist", n);
    if (!b->d3.cam[o->camera].set)
        bas_error(vm, "Camera position not defined");
    bind_gfx_check(vm, gfx_3d_display(&b->gfx, &b->d3, n, (float)x, (float)y, (float)z, clear,
                                      nonormals, depthmode));
}

static void create(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int argc = bas_arg_count(a);
    if (argc < 9)
        bas_error(vm, "Argument count");
    if (argc > 10)
        bas_error(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 0, 1, GFX_3D_OBJECTS);
    if (b->d3.obj[n])
        bas_error(vm, "Object already exists");
    int64_t nv = bas_arg_int(a, 1, INT64_MIN, INT64_MAX);
    if (nv < 3)
        bas_error(vm, "3D object must have a minimum of 3 vertices");
    int64_t nf = bas_arg_int(a, 2, INT64_MIN, INT64_MAX);
    if (nf < 1)
        bas_error(vm, "3D object must have a minimum of 1 face");
    int cam = (int)bas_arg_int(a, 3, 1, GFX_3D_CAMERAS);
    bas_array va;
    if (!bas_arg_array(a, 4, &va) || va.type != BAS_FLOAT)
        bind_fail(vm, "Argument % must be a floating point array", 5);
    if (va.ndim != 2)
        bind_fail(vm, "Argument % must be a 2D floating point array", 5);
    /* [compat] the firmware asks for nv elements and then reads 3 * nv */
    if (va.count / 3 < (size_t)nv)
        bas_error(vm, "Vertex array too small");
    size_t nfc, nfaces, ncol, nl = 0, nfl = 0;
    const int64_t *fc = int_array(vm, a, 5, 6, &nfc);
    if (nfc < (size_t)nf)
        bas_error(vm, "Vertex count array too small");
    long long tot = 0;
    for (int64_t f = 0; f < nf; f++)
        tot += fc[f] > 0 && fc[f] < 65536 ? fc[f] : 0;
    const int64_t *faces = int_array(vm, a, 6, 7, &nfaces);
    if ((long long)nfaces < tot)
        bas_error(vm, "Face/vertex array too small");
    const int64_t *cols = int_array(vm, a, 7, 8, &ncol);
    const int64_t *line = NULL, *fill = NULL;
    if (bas_arg_present(a, 8)) {
        line = int_array(vm, a, 8, 9, &nl);
        if (nl < (size_t)nf)
            bas_error(vm, "Line colour  array too small");
    }
    if (argc == 10) {
        fill = int_array(vm, a, 9, 10, &nfl);
        if (nfl < (size_t)nf)
            bas_error(vm, "Fill colour array too small");
    }
    if (ncol > 0x7FFFFFFF)
        bas_error(vm, "Not enough memory");
    int which = 0;
    gfx_3d_err e = gfx_3d_create(&b->d3, n, (int)nv, (int)nf, cam, va.floats, fc, faces, cols,
                                 (int)ncol, line, fill, va.base, (uint32_t)b->gfx.fg, &which);
    switch (e) {
    case GFX_3D_OK:
        return;
    case GFX_3D_NO_MEMORY:
        bas_error(vm, "Not enough memory");
    case GFX_3D_FACE_SHORT:
        bind_fail(vm, "Vertex count less than 3 for face %", which);
    case GFX_3D_FACE_LONG:
        bind_fail(vm, "Vertex count more than 20 for face %", which);
    case GFX_3D_VERTEX_INDEX:
        bind_fail(vm, "Vertex index % is invalid (valid is 0 to %)", which, (int)nv - 1);
    case GFX_3D_EDGE_INDEX:
        bind_fail(vm, "Edge colour Index %", which);
    case GFX_3D_FILL_INDEX:
        bind_fail(vm, "Fill colour Index %", which);
    }
}

static void camera(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int argc = bas_arg_count(a);
    if (argc < 2)
        bas_error(vm, "Argument count");
    if (argc > 6)
        bas_error(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 0, 1, GFX_3D_CAMERAS);
    gfx_camera c = {true, gfx_3d_float(bas_arg_float(a, 1)), 0, 0, 0, 0, 0};
    if (bas_arg_present(a, 2))
        c.x = gfx_3d_float(bas_arg_float(a, 2));
    if (!(c.x <= 32766 && c.x >= -32766))
        bas_error(vm, "Valid is -32766 to 32766");
    if (bas_arg_present(a, 3))
        c.y = gfx_3d_float(bas_arg_float(a, 3));
    if (!(c.y <= 32766 && c.y >= -32766))
        bas_error(vm, "Valid is -32766 to 32766");
    if (bas_arg_present(a, 4))
        c.panx = (float)bas_arg_int(a, 4, (int64_t)(-32766 - c.x), (int64_t)(32766 - c.x));
    if (argc == 6)
        c.pany = (float)bas_arg_int(a, 5, (int64_t)(-32766 - c.y), (int64_t)(32766 - c.y));
    if (!isfinite(c.viewplane))
        bas_error(vm, "Number too large");
    b->d3.cam[n] = c;
}

/* PFlt: the firmware's FloatToStr(s, f, 4, 4, ' ') */
static int pflt(char *out, size_t cap, double f)
{
    char body[64];
    snprintf(body, sizeof body, "%.4f", f);
    const char *dot = strchr(body, '.');
    int before = dot ? (int)(dot - body) : (int)strlen(body);
    int pad = before < 4 ? 4 - before : 0;
    return snprintf(out, cap, "%*s%s", pad, "", body);
}

static void diagnose(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int argc = bas_arg_count(a);
    if (argc < 4)
        bas_error(vm, "Argument count");
    if (argc > 5)
        bas_error(vm, "Invalid syntax");
    int n = (int)bas_arg_int(a, 0, 1, GFX_3D_OBJECTS);
    int x = (int)bas_arg_int(a, 1, -32766, 32766);
    int y = (int)bas_arg_int(a, 2, -32766, 32766);
    int z = bind_coord_clip(bas_arg_int(a, 3, INT64_MIN, INT64_MAX));
    int sort = argc == 5 ? (int)bas_arg_int(a, 4, 0, 1) : 1;
    gfx_3dobj *o = b->d3.obj[n];
    if (!o)
        bind_fail(vm, "Object % does not exist", n);
    if (!b->d3.cam[o->camera].set)
        bas_error(vm, "Camera position not defined");
    gfx_3d_diagnose(&b->d3, n, (float)x, (float)y, (float)z);
    for (int f = 0; f < o->nf; f++) {
        int fi = sort ? o->order[f] : f;
        char line[200], d1[64], d2[64];
        /* [compat] as the firmware: the distance printed is the f-th of the
         * sorted list, also when the faces are listed unsorted */
        pflt(d1, sizeof d1, o->depth[f]);
        pflt(d2, sizeof d2, o->dots[fi]);
        int len = snprintf(line, sizeof line, "Face %d at distance %s dot product is %s so the face is %s\n",
                           fi, d1, d2, o->dots[fi] > 0 ? "Hidden" : "Showing");
        bas_channel_write(vm, 0, line, (size_t)len);
    }
}

enum { OP_ROTATE, OP_RESET, OP_HIDE, OP_RESTORE, OP_CLOSE };

/* n1 [, n2 ...] from argument `from`: each an existing object, acted on in
 * turn (as the firmware: an error at one leaves those before it done) */
static void each_object(bas_vm *vm, bas_args *a, bind_ctx *b, int from, int op,
                        const gfx_quat *q)
{
    int argc = bas_arg_count(a);
    if (argc < from + 1)
        bas_error(vm, "Argument count");
    for (int i = from; i < argc; i++) {
        int n;
        gfx_3dobj *o = obj_arg(vm, a, i, b, &n);
        switch (op) {
        case OP_ROTATE:
            gfx_3d_rotate(&b->d3, n, q);
            break;
        case OP_RESET:
            gfx_3d_reset(&b->d3, n);
            break;
        case OP_HIDE:
            gfx_3d_hide(&b->gfx, &b->d3, n);
            break;
        case OP_RESTORE:
            if (o->xmin != GFX_3D_NO_BOX)
                bind_fail(vm, "Object % is not hidden", n);
            bind_gfx_check(vm, gfx_3d_display(&b->gfx, &b->d3, n, o->cur_x, o->cur_y,
                                              o->cur_z, true, o->nonormals, o->depthmode));
            break;
        default:
            gfx_3d_hide(&b->gfx, &b->d3, n);
            gfx_3d_free(&b->d3, n);
            break;
        }
    }
}

static void set_flags(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int argc = bas_arg_count(a);
    if (argc < 2 || argc % 2)
        bas_error(vm, "Invalid syntax");
    int n;
    gfx_3dobj *o = obj_arg(vm, a, 0, b, &n);
    int flag = (int)bas_arg_int(a, 1, 0, 255);
    for (int i = 2; i < argc; i += 2) {
        int64_t face = bas_arg_int(a, i, INT64_MIN, INT64_MAX);
        int64_t nbr = bas_arg_int(a, i + 1, INT64_MIN, INT64_MAX);
        /* [compat] a negative face is refused too (the firmware writes
         * before the table) */
        if (face < 0 || nbr <= 0 || nbr > o->nf - face)
            bas_error(vm, "Invalid syntax");
        while (--nbr >= 0)
            o->flags[face + nbr] = (uint8_t)flag;
    }
}

static void cmd_draw3d(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    int n;
    if (bas_arg_word(a, "CREATE")) {
        create(vm, a, b);
    } else if (bas_arg_word(a, "DIAGNOSE")) {
        diagnose(vm, a, b);
    } else if (bas_arg_word(a, "LIGHT")) {
        if (bas_arg_count(a) != 5)
            bas_error(vm, "Argument count");
        gfx_3dobj *o = obj_arg(vm, a, 0, b, &n);
        gfx_vec3 l = {(float)bas_arg_int(a, 1, -32766, 32766),
                      (float)bas_arg_int(a, 2, -32766, 32766),
                      (float)bas_arg_int(a, 3, -32766, 32766)};
        o->ambient = (float)((double)bas_arg_int(a, 4, 0, 100) / 100.0);
        o->light = l;
    } else if (bas_arg_word(a, "SHOW")) {
        show(vm, a, b, true);
    } else if (bas_arg_words(a, "SET FLAGS") == 2) {
        set_flags(vm, a, b);
    } else if (bas_arg_word(a, "ROTATE")) {
        if (bas_arg_count(a) < 2)
            bas_error(vm, "Argument count");
        bas_array q;
        if (!bas_arg_array(a, 0, &q) || q.type != BAS_FLOAT || q.ndim != 1 || q.count != 5)
            bind_fail(vm, "Argument % must be a 5 element floating point array", 1);
        gfx_quat r = {gfx_3d_float(q.floats[0]), gfx_3d_float(q.floats[1]), gfx_3d_float(q.floats[2]),
                      gfx_3d_float(q.floats[3]), gfx_3d_float(q.floats[4])};
        each_object(vm, a, b, 1, OP_ROTATE, &r);
    } else if (bas_arg_words(a, "HIDE ALL") == 2) {
        for (int i = 1; i <= GFX_3D_OBJECTS; i++)
            if (b->d3.obj[i])
                gfx_3d_hide(&b->gfx, &b->d3, i);
    } else if (bas_arg_word(a, "RESET")) {
        each_object(vm, a, b, 0, OP_RESET, NULL);
    } else if (bas_arg_word(a, "HIDE")) {
        each_object(vm, a, b, 0, OP_HIDE, NULL);
    } else if (bas_arg_word(a, "RESTORE")) {
        each_object(vm, a, b, 0, OP_RESTORE, NULL);
    } else if (bas_arg_word(a, "WRITE")) {
        show(vm, a, b, false);
    } else if (bas_arg_words(a, "CLOSE ALL") == 2) {
        gfx_3d_close_all(&b->d3);
    } else if (bas_arg_word(a, "CLOSE")) {
        each_object(vm, a, b, 0, OP_CLOSE, NULL);
    } else if (bas_arg_word(a, "CAMERA")) {
        camera(vm, a, b);
    } else {
        bas_error(vm, "Invalid syntax");
    }
}

static bas_value fun_draw3d(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    static const char *const words[] = {"XMIN", "XMAX", "YMIN", "YMAX", "X", "Y", "DISTANCE", "Z"};
    for (int k = 0; k < 8; k++)
        if (bas_arg_word(a, words[k])) {
            if (bas_arg_count(a) != 1)
                bas_error(vm, "Invalid syntax");
            int n;
            const gfx_3dobj *o = obj_arg(vm, a, 0, b, &n);
            double v[8] = {o->xmin, o->xmax, o->ymin, o->ymax, o->cur_x, o->cur_y,
                           o->distance, o->cur_z};
            return bas_float(v[k]);
        }
    bas_error(vm, "Invalid syntax");
}

int bind_draw3d_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "DRAW3D", cmd_draw3d, b) ||
           bas_add_function(vm, "DRAW3D", fun_draw3d, b, BAS_FN_BRACKETS);
}
