/* cmd_ray.c - the RAY commands (docs/ray-commands.md): argument count,
 * state, map, then arguments left to right with the firmware's messages;
 * the work is the engine's. RAY RENDER and RAY MINIMAP draw into the
 * current write target (N, F or L) at its size at call time. */
#include "ray_common.h"

#include <limits.h>

#include "raymite/ray_messages.h"

static bind_ctx *ctx(void *ud)
{
    return ud;
}

static int shown(long v)
{
    return v > INT_MAX ? INT_MAX : v < INT_MIN ? INT_MIN : (int)v;
}

/* ---- RAY MAP ------------------------------------------------------------------ */
static void raise_map(bas_vm *vm, ray_status s, const ray_map_error *e)
{
    switch (s) {
    case RAY_ERR_MAP_TOO_SMALL:
        bind_fail(vm, RAY_MSG_MAP_TOO_SMALL, shown(e->need));
    case RAY_ERR_MAP_VALUE:
        bind_fail(vm, RAY_MSG_MAP_VALUE, shown(e->value), shown(e->index));
    case RAY_ERR_MAP_ROWS:
        bind_fail(vm, RAY_MSG_MAP_ROWS, shown(e->need));
    case RAY_ERR_MAP_ROW_SHORT:
        bind_fail(vm, RAY_MSG_MAP_ROW_SHORT, e->row, shown(e->need));
    case RAY_ERR_MAP_CHAR:
        bind_fail(vm, RAY_MSG_MAP_CHAR, (unsigned char)e->ch, e->row, e->col);
    default:
        bind_ray_check(vm, s);
    }
}

static int string_row(void *rctx, int row, const char **chars)
{
    size_t len = 0;
    *chars = bas_array_str(rctx, (size_t)row, &len);
    return (int)len;
}

/* RAY MAP w, h, a(): an INTEGER array of w * h cells, row by row, or a
 * STRING array of h rows of w map characters. [compat] an array of more
 * dimensions counts all its elements in memory order; the firmware asks
 * for one dimension. */
static void cmd_ray_map(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 3, 3);
    int w = (int)bas_arg_int(a, 0, 1, RAY_MAP_MAX);
    int h = (int)bas_arg_int(a, 1, 1, RAY_MAP_MAX);
    bas_array arr;
    if (!bas_arg_array(a, 2, &arr) || arr.type == BAS_FLOAT)
        bind_fail(vm, RAY_MSG_MAP_ARRAY);
    ray_map_error err = {0};
    ray_status s;
    if (arr.type == BAS_INTEGER) {
        s = ray_map_cells(&b->ray, w, h, arr.ints, (long)arr.count, &err);
    } else {
        int rows = arr.count > INT_MAX ? INT_MAX : (int)arr.count;
        s = ray_map_rows(&b->ray, w, h, rows, string_row, &arr, &err);
    }
    raise_map(vm, s, &err);
}

/* ---- camera and movement ---------------------------------------------------- */
/* RAY CAMERA x, y, angle [, fov] */
static void cmd_ray_camera(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = bas_arg_check(a, 3, 4);
    double x = bind_ray_finite(vm, a, 0);
    double y = bind_ray_finite(vm, a, 1);
    double angle = bind_ray_finite(vm, a, 2);
    bool fov_given = n == 4 && bas_arg_present(a, 3);
    double fov = fov_given ? bind_ray_finite(vm, a, 3) : 0.0;
    bind_ray_check(vm, ray_camera(&b->ray, x, y, angle, fov_given, fov));
}

/* RAY MOVE speed [, strafe] */
static void cmd_ray_move(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = bas_arg_check(a, 1, 2);
    int w, h;
    ray_state *st = bind_ray_mapped(vm, b, &w, &h);
    double forward = bind_ray_finite(vm, a, 0);
    double strafe = n == 2 && bas_arg_present(a, 1) ? bind_ray_finite(vm, a, 1) : 0.0;
    bind_ray_check(vm, ray_move(st, forward, strafe));
}

/* RAY TURN degrees */
static void cmd_ray_turn(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 1, 1);
    int w, h;
    ray_state *st = bind_ray_mapped(vm, b, &w, &h);
    bind_ray_check(vm, ray_turn(st, bind_ray_finite(vm, a, 0)));
}

/* RAY CAST angle */
static void cmd_ray_cast(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 1, 1);
    int w, h;
    ray_state *st = bind_ray_mapped(vm, b, &w, &h);
    bind_ray_check(vm, ray_cast(st, bind_ray_finite(vm, a, 0)));
}

/* ---- appearance and cells ------------------------------------------------------ */
/* RAY COLOUR floor, ceiling [, floor_bg, ceil_bg, floor_pat, ceil_pat] */
static void cmd_ray_colour(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int n = bas_arg_check(a, 2, 6);
    if (n != 2 && n != 6)
        bas_error(vm, "Argument count");
    int v[6];
    for (int i = 0; i < n; i++)
        v[i] = (int)bas_arg_int(a, i, 0, i < 4 ? RAY_COLOURS - 1 : RAY_PATTERNS - 1);
    if (n == 2)
        bind_ray_check(vm, ray_colour(&b->ray, v[0], v[1]));
    else
        bind_ray_check(vm, ray_colour_pattern(&b->ray, v[0], v[1], v[2], v[3], v[4], v[5]));
}

/* RAY DEFINE type, fg, bg, pattern [, door] */
static void cmd_ray_define(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 4, 5);
    int type = bind_ray_wall(vm, a, 0, 1);
    int fg = (int)bas_arg_int(a, 1, 0, RAY_COLOURS - 1);
    int bg = (int)bas_arg_int(a, 2, 0, RAY_COLOURS - 1);
    int pattern = (int)bas_arg_int(a, 3, 0, RAY_PATTERNS - 1);
    int door = (int)bind_arg_int_or(a, 4, 0, 1, 0);
    bind_ray_check(vm, ray_define(&b->ray, type, fg, bg, pattern, door));
}

/* RAY CELL x, y, value */
static void cmd_ray_cell(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 3, 3);
    int w, h;
    ray_state *st = bind_ray_mapped(vm, b, &w, &h);
    int x = (int)bas_arg_int(a, 0, 0, w - 1);
    int y = (int)bas_arg_int(a, 1, 0, h - 1);
    int v = bind_ray_wall(vm, a, 2, 0);
    bind_ray_check(vm, ray_cell_set(st, x, y, v));
}

/* ---- sprites ---------------------------------------------------------------------- */
/* RAY SPRITE id, buffer, x, y | REMOVE id | CLEAR */
static void cmd_ray_sprite(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    if (bas_arg_word(a, "REMOVE")) {
        bas_arg_check(a, 1, 1);
        ray_state *st = bind_ray_open(vm, b);
        bind_ray_check(vm, ray_sprite_remove(st, (int)bas_arg_int(a, 0, 0, RAY_MAX_SPRITES - 1)));
        return;
    }
    if (bas_arg_word(a, "CLEAR")) {
        bas_arg_check(a, 0, 0);
        bind_ray_check(vm, ray_sprite_clear(bind_ray_open(vm, b)));
        return;
    }
    bas_arg_check(a, 4, 4);
    int id = (int)bas_arg_int(a, 0, 0, RAY_MAX_SPRITES - 1);
    int buffer = (int)bas_arg_int(a, 1, 1, RAY_MAX_BUFFERS);
    double x = bind_ray_finite(vm, a, 2);
    double y = bind_ray_finite(vm, a, 3);
    ray_sprite_src src = gfx_sprite_source(&b->sprites);
    ray_status s = ray_sprite_set(&b->ray, id, buffer, x, y, &src);
    if (s == RAY_ERR_SPRITE_NOT_LOADED)
        bind_fail(vm, RAY_MSG_SPRITE_NOT_LOADED, buffer);
    bind_ray_check(vm, s);
}

/* ---- doors ---------------------------------------------------------------------------- */
static void raise_door(bas_vm *vm, ray_state *st, ray_status s, int x, int y)
{
    if (s == RAY_ERR_NOT_A_DOOR) {
        int type = 0;
        ray_cell_get(st, x, y, &type);
        bind_fail(vm, RAY_MSG_NOT_A_DOOR, x, y, type);
    }
    bind_ray_check(vm, s);
}

/* RAY DOOR x, y, offset | CLOSE x, y | CLEAR */
static void cmd_ray_door(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    int w, h;
    if (bas_arg_word(a, "CLEAR")) {
        bas_arg_check(a, 0, 0);
        bind_ray_check(vm, ray_door_clear(bind_ray_open(vm, b)));
        return;
    }
    bool close = bas_arg_word(a, "CLOSE") != 0;
    bas_arg_check(a, close ? 2 : 3, close ? 2 : 3);
    ray_state *st = bind_ray_mapped(vm, b, &w, &h);
    int x = (int)bas_arg_int(a, 0, 0, w - 1);
    int y = (int)bas_arg_int(a, 1, 0, h - 1);
    if (close) {
        raise_door(vm, st, ray_door_close(st, x, y), x, y);
        return;
    }
    double offset = bind_ray_finite(vm, a, 2);
    raise_door(vm, st, ray_door_set(st, x, y, offset), x, y);
}

/* ---- drawing ------------------------------------------------------------------------------ */
/* The current write target as the engine's framebuffer. */
static ray_fb target(bas_vm *vm, bind_ctx *b)
{
    ray_fb fb;
    gfx_status s = gfx_target_view(&b->gfx, &fb);
    if (s == GFX_ERR_MONO)
        bind_fail(vm, RAY_MSG_MODE);
    bind_gfx_check(vm, s);
    return fb;
}

/* RAY MINIMAP x, y, size */
static void cmd_ray_minimap(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 3, 3);
    int w, h;
    ray_state *st = bind_ray_mapped(vm, b, &w, &h);
    int x = (int)bas_arg_int(a, 0, 0, b->gfx.hres - 1);
    int y = (int)bas_arg_int(a, 1, 0, b->gfx.vres - 1);
    int size = (int)bas_arg_int(a, 2, RAY_MINIMAP_MIN, RAY_MINIMAP_MAX);
    ray_fb fb = target(vm, b);
    bind_ray_check(vm, ray_minimap(st, &fb, x, y, size));
}

/* RAY RENDER */
static void cmd_ray_render(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    bas_arg_check(a, 0, 0);
    int w, h;
    ray_state *st = bind_ray_mapped(vm, b, &w, &h);
    ray_fb fb = target(vm, b);
    /* the engine never allocates while rendering: columns first, since a
     * MODE change may have widened the target */
    bind_ray_check(vm, ray_reserve_columns(st, fb.width));
    ray_sprite_src src = gfx_sprite_source(&b->sprites);
    bind_ray_check(vm, ray_render(st, &fb, &src));
}

static void cmd_ray(bas_vm *vm, bas_args *a, void *ud)
{
    static const struct {
        const char *word;
        void (*run)(bas_vm *vm, bas_args *a, bind_ctx *b);
    } sub[] = {
        {"MAP", cmd_ray_map},           {"CAMERA", cmd_ray_camera},
        {"COLOUR", cmd_ray_colour}, {"COLOR", cmd_ray_colour},
        {"DEFINE", cmd_ray_define}, {"CELL", cmd_ray_cell},
        {"MOVE", cmd_ray_move},     {"TURN", cmd_ray_turn},
        {"CAST", cmd_ray_cast},     {"SPRITE", cmd_ray_sprite},
        {"DOOR", cmd_ray_door},     {"MINIMAP", cmd_ray_minimap},
        {"RENDER", cmd_ray_render},
    };
    bind_ctx *b = ctx(ud);
    for (size_t i = 0; i < sizeof sub / sizeof sub[0]; i++) {
        if (bas_arg_word(a, sub[i].word)) {
            sub[i].run(vm, a, b);
            return;
        }
    }
    if (bas_arg_word(a, "CLOSE")) {
        bas_arg_check(a, 0, 0);
        ray_shutdown(&b->ray);
        return;
    }
    bas_error(vm, "Invalid syntax"); /* the firmware's SyntaxError() text */
}

int bind_ray_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "RAY", cmd_ray, b);
}
