/* fun_ray.c - the RAY(...) functions (docs/ray-commands.md): a keyword,
 * then for some arguments after a space (RAY(DIST 5), RAY(CELL 3, 4)).
 * Floats are the engine's single-precision values. */
#include "ray_common.h"

#include "raymite/ray_messages.h"

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* RAY(MAPW), RAY(MAPH) */
static bas_value fun_ray_map(bas_vm *vm, bas_args *a, bind_ctx *b, int which)
{
    bas_arg_check(a, 0, 0);
    int w, h;
    bind_ray_mapped(vm, b, &w, &h);
    return bas_int(which == 0 ? w : h);
}

/* RAY(CAMX), RAY(CAMY), RAY(CAMA) */
static bas_value fun_ray_camera(bas_vm *vm, bas_args *a, bind_ctx *b, int which)
{
    bas_arg_check(a, 0, 0);
    float v[4];
    bind_ray_check(vm, ray_camera_get(bind_ray_open(vm, b), &v[0], &v[1], &v[2], &v[3]));
    return bas_float(v[which]);
}

/* RAY(DIST col), RAY(WALL col) */
static bas_value fun_ray_column(bas_vm *vm, bas_args *a, bind_ctx *b, int which)
{
    bas_arg_check(a, 1, 1);
    ray_state *st = bind_ray_open(vm, b);
    int columns = ray_column_count(st);
    if (columns == 0)
        bind_fail(vm, RAY_MSG_NO_RENDER);
    float dist = 0;
    int wall = 0;
    int col = (int)bas_arg_int(a, 0, 0, columns - 1);
    bind_ray_check(vm, ray_column_get(st, col, &dist, &wall));
    return which == 0 ? bas_float(dist) : bas_int(wall);
}

/* RAY(CELL x, y), RAY(DOOR x, y) */
static bas_value fun_ray_cell(bas_vm *vm, bas_args *a, bind_ctx *b, int which)
{
    bas_arg_check(a, 2, 2);
    int w, h;
    ray_state *st = bind_ray_mapped(vm, b, &w, &h);
    int x = (int)bas_arg_int(a, 0, 0, w - 1);
    int y = (int)bas_arg_int(a, 1, 0, h - 1);
    if (which == 0) {
        int v = 0;
        bind_ray_check(vm, ray_cell_get(st, x, y, &v));
        return bas_int(v);
    }
    float offset = -1.0f;
    bind_ray_check(vm, ray_door_get(st, x, y, &offset));
    return bas_float(offset);
}

/* RAY(CASTDIST), RAY(CASTWALL), RAY(CASTSIDE), RAY(CASTX), RAY(CASTY) */
static bas_value fun_ray_cast(bas_vm *vm, bas_args *a, bind_ctx *b, int which)
{
    bas_arg_check(a, 0, 0);
    ray_cast_result r;
    bind_ray_check(vm, ray_cast_get(bind_ray_open(vm, b), &r));
    switch (which) {
    case 0:
        return bas_float(r.dist);
    case 1:
        return bas_int(r.wall);
    case 2:
        return bas_int(r.side);
    case 3:
        return bas_int(r.cell_x);
    default:
        return bas_int(r.cell_y);
    }
}

/* RAY(SPRITES) */
static bas_value fun_ray_sprites(bas_vm *vm, bas_args *a, bind_ctx *b, int which)
{
    (void)which;
    bas_arg_check(a, 0, 0);
    int count = 0;
    bind_ray_check(vm, ray_sprite_count(bind_ray_open(vm, b), &count));
    return bas_int(count);
}

/* RAY(SPRITEX id), RAY(SPRITEY id) */
static bas_value fun_ray_sprite(bas_vm *vm, bas_args *a, bind_ctx *b, int which)
{
    bas_arg_check(a, 1, 1);
    ray_state *st = bind_ray_open(vm, b);
    int id = (int)bas_arg_int(a, 0, 0, RAY_MAX_SPRITES - 1);
    float x = 0, y = 0;
    bool active = false;
    bind_ray_check(vm, ray_sprite_get(st, id, &x, &y, &active));
    return bas_float(which == 0 ? x : y);
}

/* RAY(DEFINE type, field): field 0 fg, 1 bg, 2 pattern, 3 door */
static bas_value fun_ray_define(bas_vm *vm, bas_args *a, bind_ctx *b, int which)
{
    (void)which;
    bas_arg_check(a, 2, 2);
    ray_state *st = bind_ray_open(vm, b);
    int type = bind_ray_wall(vm, a, 0, 1);
    int field = (int)bas_arg_int(a, 1, 0, 3);
    int v = 0;
    bind_ray_check(vm, ray_define_get(st, type, field, &v));
    return bas_int(v);
}

static bas_value fun_ray(bas_vm *vm, bas_args *a, void *ud)
{
    static const struct {
        const char *word;
        bas_value (*run)(bas_vm *vm, bas_args *a, bind_ctx *b, int which);
        int which;
    } fns[] = {
        {"MAPW", fun_ray_map, 0},        {"MAPH", fun_ray_map, 1},
        {"CAMX", fun_ray_camera, 0},     {"CAMY", fun_ray_camera, 1},
        {"CAMA", fun_ray_camera, 2},     {"DIST", fun_ray_column, 0},
        {"WALL", fun_ray_column, 1},     {"CELL", fun_ray_cell, 0},
        {"DOOR", fun_ray_cell, 1},       {"CASTDIST", fun_ray_cast, 0},
        {"CASTWALL", fun_ray_cast, 1},   {"CASTSIDE", fun_ray_cast, 2},
        {"CASTX", fun_ray_cast, 3},      {"CASTY", fun_ray_cast, 4},
        {"SPRITES", fun_ray_sprites, 0}, {"SPRITEX", fun_ray_sprite, 0},
        {"SPRITEY", fun_ray_sprite, 1},  {"DEFINE", fun_ray_define, 0},
    };
    bind_ctx *b = ctx(ud);
    for (size_t i = 0; i < sizeof fns / sizeof fns[0]; i++)
        if (bas_arg_word(a, fns[i].word))
            return fns[i].run(vm, a, b, fns[i].which);
    bas_error(vm, "Invalid syntax"); /* the firmware's SyntaxError() text */
}

int bind_ray_fun_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_function(vm, "RAY", fun_ray, b, BAS_FN_BRACKETS);
}
