/* The RAY command set for the PicoMite firmware: parses every RAY command and
 * RAY() function the firmware's way (docs/ray-commands.md) and hands all the
 * work to the raymite engine. Draws nothing itself; the only static is the
 * state pointer. */
#include "MMBasic_Includes.h"
#include "Hardware_Includes.h"
#include "Draw.h"
#include "Turtle.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "raymite/ray.h"
#include "raymite/ray_messages.h"

#include "Raycaster.h"

/* The engine's ray_patterns is the Turtle table in a firmware build
 * (raymite.cmake: -Dray_patterns=fill_patterns), so both must agree. */
_Static_assert(NUM_PATTERNS == RAY_PATTERNS, "pattern tables differ in size");
_Static_assert(MAXBLITBUF == RAY_MAX_BUFFERS, "sprite buffer counts differ");

static ray_state *rstate;

/* The firmware's own text for a structure member where a command takes
 * none (core/MMBasic.c errorstring[47]). */
#define MSG_STRUCT_MEMBER "Struct member arrays not supported for this command"

/* ---- memory: the engine allocates through the BASIC heap ---------------- */
static void *heap_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    if (bytes > INT_MAX)
        return NULL; /* the engine reports RAY_ERR_NO_MEMORY */
    return GetMemory((int)bytes);
}

static void heap_release(void *ctx, void *block)
{
    (void)ctx;
    FreeMemory(block);
}

void ray_close(void)
{
    ray_state *st = rstate;
    if (st == NULL)
        return;
    rstate = NULL;
    ray_shutdown(st);
    FreeMemory(st);
}

/* ---- state, and failures that need no context --------------------------- */
static void raise_status(ray_status s)
{
    switch (s) {
    case RAY_OK:
        return;
    case RAY_ERR_NOT_INITIALISED:
        error(RAY_MSG_NOT_INITIALISED);
        break;
    case RAY_ERR_NO_MAP:
        error(RAY_MSG_NO_MAP);
        break;
    case RAY_ERR_NO_MEMORY:
        /* only a request beyond int (heap_alloc) gets here; GetMemory
         * itself raises this text (core/Memory.c) */
        error("Not enough Heap memory");
        break;
    case RAY_ERR_NOT_FINITE:
        error(RAY_MSG_NOT_FINITE);
        break;
    case RAY_ERR_TOO_MANY_DOORS:
        error(RAY_MSG_TOO_MANY_DOORS, RAY_MAX_DOORS);
        break;
    case RAY_ERR_NO_FRAMEBUFFER:
        error(RAY_MSG_NO_FRAMEBUFFER);
        break;
    default:
        /* Range statuses cannot arrive (getint checked first); what is left
         * is the engine refusing a display size (RAY_ERR_FB_SIZE). */
        error("$", (char *)ray_status_text(s));
        break;
    }
}

/* The state of a command that opens a fresh one when closed (MAP, CAMERA,
 * COLOUR, DEFINE, SPRITE id): allocated on first use, after the arguments
 * were checked, so a rejected command allocates nothing. */
static ray_state *state_to_open(void)
{
    if (rstate == NULL) {
        ray_alloc heap = {heap_alloc, heap_release, NULL};
        ray_state *st = GetMemory((int)sizeof *st);
        ray_init(st, &heap);
        rstate = st;
    }
    return rstate;
}

static ray_state *open_state(void)
{
    if (rstate == NULL || !ray_is_open(rstate))
        error(RAY_MSG_NOT_INITIALISED);
    return rstate;
}

/* An open state with a map; *w, *h receive its size. */
static ray_state *mapped_state(int *w, int *h)
{
    ray_state *st = open_state();
    raise_status(ray_map_size(st, w, h));
    return st;
}

/* ---- arguments -------------------------------------------------------------- */
/* The arguments of a command, from the rp2350 splitter's slots
 * (MakeCommaSeparatedArgs, core/MMBasic.c). It gives every argument and
 * every comma a slot of its own and makes an empty argument between two
 * commas, but none before a leading comma or after a trailing one ("5,"
 * is "5" ","). take_args counts those too, so an argument list means what
 * it means on the desktop (docs/ray-commands.md): "RAY TURN 5," is two
 * arguments, "RAY CAMERA 1, 2, 3," three and an empty fourth, which an
 * optional argument takes as omitted and a required one as missing
 * ("Argument count"). */
#define RAY_MAX_ARGS 6

typedef struct ray_args {
    int n;
    unsigned char *text[RAY_MAX_ARGS]; /* NULL: empty */
} ray_args;

static void add_arg(ray_args *a, int hi, unsigned char *text)
{
    if (a->n >= hi || a->n >= RAY_MAX_ARGS)
        error("Argument count");
    a->text[a->n++] = text;
}

/* Arguments lo..hi, else "Argument count". argv is sized (ARGS below) for
 * hi + 1 arguments and a trailing comma, so up to one argument too many
 * is counted here; beyond that the splitter, finding argv full, raises
 * "Invalid syntax" itself before the command runs. */
static void take_args(unsigned char **argv, int argc, int lo, int hi, ray_args *a)
{
    bool expect = true; /* an argument is due: none since the last comma */
    a->n = 0;
    for (int i = 0; i < argc; i++) {
        if (argv[i][0] == ',' && argv[i][1] == '\0') {
            if (expect)
                add_arg(a, hi, NULL);
            expect = true;
        } else {
            add_arg(a, hi, argv[i][0] ? argv[i] : NULL);
            expect = false;
        }
    }
    if (argc > 0 && expect)
        add_arg(a, hi, NULL);
    if (a->n < lo)
        error("Argument count");
}

/* getcsargs must be expanded in the command's own scope (it declares argv). */
#define ARGS(p, lo, hi, a)                                                     \
    getcsargs(&(p), 2 * (hi) + 2);                                             \
    ray_args a;                                                                \
    take_args(argv, argc, lo, hi, &a)

/* Argument i, which must be there and not empty. */
static unsigned char *arg(const ray_args *a, int i)
{
    if (i >= a->n || a->text[i] == NULL)
        error("Argument count");
    return a->text[i];
}

static bool present(const ray_args *a, int i)
{
    return i < a->n && a->text[i] != NULL;
}

static int int_arg(unsigned char *p, int lo, int hi)
{
    return (int)getint(p, lo, hi);
}

static double finite_arg(unsigned char *p)
{
    MMFLOAT v = getnumber(p);
    if (!isfinite(v))
        error(RAY_MSG_NOT_FINITE);
    return v;
}

/* An int for an error message, saturated instead of truncated. */
static int shown(long long v)
{
    return v > INT_MAX ? INT_MAX : v < INT_MIN ? INT_MIN : (int)v;
}

/* A wall type lo..31 given as a number or as one map character ("7", "A",
 * "v"). Evaluated once: the argument may have side effects. A number is an
 * integer argument like any other: a float becomes an integer as getint
 * makes it (FloatToInt64, MMBasic.h: rounded half away from zero, beyond
 * the int64 range "Number too large", which NaN and the infinities are
 * too, as on the desktop) and the range message is getint's, with the
 * 64-bit value (core/MMBasic.c getint). */
static int wall_arg(unsigned char *p, int lo)
{
    MMFLOAT f = 0;
    long long int i = 0;
    unsigned char *s = NULL;
    int type = T_NOTYPE;
    long long v;
    evaluate(p, &f, &i, &s, &type, E_ERROR);
    if (type & T_STR) {
        if (s[0] != 1)
            error(RAY_MSG_WALL_STRING);
        v = ray_map_char_value((char)s[1]);
        if (v < 0)
            error(RAY_MSG_WALL_CHAR, s[1]);
    } else if (type & T_INT) {
        v = i;
    } else {
        if (!(f > -9223372036854775808.0 && f < 9223372036854775808.0))
            error("Number too large");
        if (f > -4503599627370496.0 && f < 4503599627370496.0)
            f = f >= 0 ? floor(f + 0.5) : ceil(f - 0.5);
        v = (long long)f;
    }
    if (v < lo || v > RAY_WALL_TYPES)
        error("~ is invalid (valid is ~ to ~)", (int64_t)v, (int64_t)lo,
              (int64_t)RAY_WALL_TYPES);
    return (int)v;
}

/* ---- drawing targets ------------------------------------------------------- */
/* The current write target, read at call time: MODE 2 packs two pixels a
 * byte, so a row is HRes / 2 bytes. */
static ray_fb framebuffer(void)
{
    ray_fb fb = {WriteBuf, HRes, VRes, HRes / 2};
    if (WriteBuf == NULL)
        error(RAY_MSG_NO_FRAMEBUFFER);
    return fb;
}

static bool sprite_image(void *ctx, int n, ray_image *img)
{
    (void)ctx;
    if (n < 1 || n > MAXBLITBUF)
        return false;
    const struct spritebuffer *b = spritebuff[n];
    if (b == NULL || b->spritebuffptr == NULL || b->w < 1 || b->h < 1)
        return false;
    img->w = b->w;
    img->h = b->h;
    img->pixels = (const uint8_t *)b->spritebuffptr;
    return true;
}

/* Sprite buffers and the transparent colour as they are at call time. */
static ray_sprite_src sprites(void)
{
    ray_sprite_src src = {sprite_image, NULL, sprite_transparent};
    return src;
}

/* ---- RAY MAP --------------------------------------------------------------- */
static void raise_map(ray_status s, const ray_map_error *e)
{
    switch (s) {
    case RAY_ERR_MAP_TOO_SMALL:
        error(RAY_MSG_MAP_TOO_SMALL, shown(e->need));
        break;
    case RAY_ERR_MAP_VALUE:
        error(RAY_MSG_MAP_VALUE, shown(e->value), shown(e->index));
        break;
    case RAY_ERR_MAP_ROWS:
        error(RAY_MSG_MAP_ROWS, shown(e->need));
        break;
    case RAY_ERR_MAP_ROW_SHORT:
        error(RAY_MSG_MAP_ROW_SHORT, e->row, shown(e->need));
        break;
    case RAY_ERR_MAP_CHAR:
        error(RAY_MSG_MAP_CHAR, (unsigned char)e->ch, e->row, e->col);
        break;
    default:
        raise_status(s);
        break;
    }
}

/* Rows of a STRING array: element r at base + r * (length + 1). */
typedef struct string_rows {
    const unsigned char *base;
    int step;
} string_rows;

static int string_row(void *ctx, int row, const char **chars)
{
    const string_rows *r = ctx;
    const unsigned char *e = r->base + (long)row * r->step;
    *chars = (const char *)e + 1;
    return e[0];
}

/* An INTEGER array whose elements are not contiguous: parseintegerarray's
 * stride is in bytes (core/MATHS.c), sizeof(int64_t) for a plain array and
 * the structure's size for a member of a structure array (s().m). Cells are
 * copied out with memcpy, since a member need not be 8-byte aligned; the
 * checked cells go to the engine as rows of map characters, because
 * ray_map_cells wants them contiguous. */
typedef struct strided_rows {
    const unsigned char *base;
    long stride;
    int w;
    char row[RAY_MAP_MAX];
} strided_rows;

static int64_t strided_cell(const unsigned char *base, long stride, long i)
{
    int64_t v;
    memcpy(&v, base + i * stride, sizeof v);
    return v;
}

static int strided_row(void *ctx, int row, const char **chars)
{
    static const char digits[] = "0123456789ABCDEFGHIJKLMNOPQRSTUV";
    strided_rows *r = ctx;
    for (int x = 0; x < r->w; x++)
        r->row[x] = digits[strided_cell(r->base, r->stride, (long)row * r->w + x)];
    *chars = r->row;
    return r->w;
}

static ray_status map_strided(int w, int h, const unsigned char *base, int count,
                              long stride, ray_map_error *err)
{
    long need = (long)w * h;
    if (count < need) {
        err->need = need;
        return RAY_ERR_MAP_TOO_SMALL;
    }
    for (long i = 0; i < need; i++) {
        int64_t v = strided_cell(base, stride, i);
        if (v < 0 || v > RAY_WALL_TYPES) {
            err->index = i;
            err->value = (long)(v > LONG_MAX ? LONG_MAX : v < LONG_MIN ? LONG_MIN : v);
            return RAY_ERR_MAP_VALUE;
        }
    }
    strided_rows rows = {base, stride, w, {0}};
    return ray_map_rows(state_to_open(), w, h, h, strided_row, &rows, err);
}

/* The type of the array named at p: the member's type for a member of a
 * structure array (findvar leaves it in g_StructMemberType), else the
 * variable's. */
static int array_type(unsigned char *p, bool *member)
{
    findvar(p, V_FIND | V_EMPTY_OK | V_NOFIND_ERR);
    int type = g_vartbl[g_VarIndex].type;
    *member = false;
#ifdef STRUCTENABLED
    if ((type & T_STRUCT) && g_StructMemberType != 0) {
        type = g_StructMemberType;
        *member = true;
    }
#endif
    return type;
}

/* RAY MAP w, h, a(): a() is an INTEGER array of w * h cells (row by row),
 * also an INTEGER member of a structure array (s().m), or a STRING array of
 * h rows of w map characters. */
static void cmd_ray_map(unsigned char *p)
{
    ARGS(p, 3, 3, a);
    int w = int_arg(arg(&a, 0), 1, RAY_MAP_MAX);
    int h = int_arg(arg(&a, 1), 1, RAY_MAP_MAX);
    int dims[MAXDIM] = {0};
    ray_map_error err = {0};
    ray_status s;
    bool member;
    int type = array_type(arg(&a, 2), &member);
    if ((type & T_STR) && member) {
        /* parsestringarray takes no structure member (core/MATHS.c) */
        error(MSG_STRUCT_MEMBER);
        return;
    } else if (type & T_STR) {
        unsigned char *base = NULL, length = 0;
        int count = parsestringarray(arg(&a, 2), &base, 3, 1, dims, false, &length);
        string_rows rows = {base, length + 1};
        s = ray_map_rows(state_to_open(), w, h, count, string_row, &rows, &err);
    } else if (type & T_INT) {
        int64_t *cells = NULL;
        int stride = (int)sizeof(int64_t);
        int count = parseintegerarray(arg(&a, 2), &cells, 3, 1, dims, false, &stride);
        /* a member array counts the whole structure array, so it must start
         * in element 0: the same rule parseintegerarray applies to a plain
         * array (findvar's pointer must be the array's data) */
        const unsigned char *first = g_vartbl[g_VarIndex].val.s;
        if (member && ((const unsigned char *)cells < first ||
                       (const unsigned char *)cells >= first + stride))
            SyntaxError();
        if (stride == (int)sizeof(int64_t) && (uintptr_t)cells % _Alignof(int64_t) == 0)
            s = ray_map_cells(state_to_open(), w, h, cells, count, &err);
        else
            s = map_strided(w, h, (const unsigned char *)cells, count, stride, &err);
    } else {
        error(RAY_MSG_MAP_ARRAY);
        return;
    }
    raise_map(s, &err);
}

/* ---- camera and movement ------------------------------------------------- */
/* RAY CAMERA x, y, angle [, fov] */
static void cmd_ray_camera(unsigned char *p)
{
    ARGS(p, 3, 4, a);
    double x = finite_arg(arg(&a, 0));
    double y = finite_arg(arg(&a, 1));
    double angle = finite_arg(arg(&a, 2));
    bool fov_given = present(&a, 3);
    double fov = fov_given ? finite_arg(arg(&a, 3)) : 0.0;
    raise_status(ray_camera(state_to_open(), x, y, angle, fov_given, fov));
}

/* RAY MOVE speed [, strafe] */
static void cmd_ray_move(unsigned char *p)
{
    ARGS(p, 1, 2, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    double forward = finite_arg(arg(&a, 0));
    double strafe = present(&a, 1) ? finite_arg(arg(&a, 1)) : 0.0;
    raise_status(ray_move(st, forward, strafe));
}

/* RAY TURN degrees */
static void cmd_ray_turn(unsigned char *p)
{
    ARGS(p, 1, 1, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    raise_status(ray_turn(st, finite_arg(arg(&a, 0))));
}

/* RAY CAST angle */
static void cmd_ray_cast(unsigned char *p)
{
    ARGS(p, 1, 1, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    raise_status(ray_cast(st, finite_arg(arg(&a, 0))));
}

/* ---- appearance and the map's cells --------------------------------------- */
/* RAY COLOUR floor, ceiling [, floor_bg, ceil_bg, floor_pat, ceil_pat] */
static void cmd_ray_colour(unsigned char *p)
{
    ARGS(p, 2, 6, a);
    int n = a.n;
    if (n != 2 && n != 6)
        error("Argument count");
    int v[6];
    for (int i = 0; i < n; i++)
        v[i] = int_arg(arg(&a, i), 0, i < 4 ? RAY_COLOURS - 1 : RAY_PATTERNS - 1);
    ray_state *st = state_to_open();
    if (n == 2)
        raise_status(ray_colour(st, v[0], v[1]));
    else
        raise_status(ray_colour_pattern(st, v[0], v[1], v[2], v[3], v[4], v[5]));
}

/* RAY DEFINE type, fg, bg, pattern [, door] */
static void cmd_ray_define(unsigned char *p)
{
    ARGS(p, 4, 5, a);
    int type = wall_arg(arg(&a, 0), 1);
    int fg = int_arg(arg(&a, 1), 0, RAY_COLOURS - 1);
    int bg = int_arg(arg(&a, 2), 0, RAY_COLOURS - 1);
    int pattern = int_arg(arg(&a, 3), 0, RAY_PATTERNS - 1);
    int door = present(&a, 4) ? int_arg(arg(&a, 4), 0, 1) : 0;
    raise_status(ray_define(state_to_open(), type, fg, bg, pattern, door));
}

/* RAY CELL x, y, value */
static void cmd_ray_cell(unsigned char *p)
{
    ARGS(p, 3, 3, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    int x = int_arg(arg(&a, 0), 0, w - 1);
    int y = int_arg(arg(&a, 1), 0, h - 1);
    int v = wall_arg(arg(&a, 2), 0);
    raise_status(ray_cell_set(st, x, y, v));
}

/* ---- sprites ------------------------------------------------------------------ */
/* RAY SPRITE REMOVE id */
static void sprite_remove(unsigned char *p)
{
    ARGS(p, 1, 1, a);
    ray_state *st = open_state();
    raise_status(ray_sprite_remove(st, int_arg(arg(&a, 0), 0, RAY_MAX_SPRITES - 1)));
}

/* RAY SPRITE CLEAR */
static void sprite_clear(unsigned char *p)
{
    ARGS(p, 0, 0, a);
    raise_status(ray_sprite_clear(open_state()));
}

/* RAY SPRITE id, buffer, x, y */
static void sprite_place(unsigned char *p)
{
    ARGS(p, 4, 4, a);
    int id = int_arg(arg(&a, 0), 0, RAY_MAX_SPRITES - 1);
    int buffer = int_arg(arg(&a, 1), 1, RAY_MAX_BUFFERS);
    double x = finite_arg(arg(&a, 2));
    double y = finite_arg(arg(&a, 3));
    ray_sprite_src src = sprites();
    ray_status s = ray_sprite_set(state_to_open(), id, buffer, x, y, &src);
    if (s == RAY_ERR_SPRITE_NOT_LOADED)
        error(RAY_MSG_SPRITE_NOT_LOADED, buffer);
    raise_status(s);
}

static void cmd_ray_sprite(unsigned char *p)
{
    unsigned char *q;
    if ((q = checkstring(p, (unsigned char *)"REMOVE")) != NULL)
        sprite_remove(q);
    else if ((q = checkstring(p, (unsigned char *)"CLEAR")) != NULL)
        sprite_clear(q);
    else
        sprite_place(p);
}

/* ---- doors ---------------------------------------------------------------------- */
static void raise_door(ray_state *st, ray_status s, int x, int y)
{
    if (s == RAY_ERR_NOT_A_DOOR) {
        int type = 0;
        ray_cell_get(st, x, y, &type);
        error(RAY_MSG_NOT_A_DOOR, x, y, type);
    }
    raise_status(s);
}

/* RAY DOOR x, y, offset */
static void door_set(unsigned char *p)
{
    ARGS(p, 3, 3, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    int x = int_arg(arg(&a, 0), 0, w - 1);
    int y = int_arg(arg(&a, 1), 0, h - 1);
    double offset = finite_arg(arg(&a, 2));
    raise_door(st, ray_door_set(st, x, y, offset), x, y);
}

/* RAY DOOR CLOSE x, y */
static void door_close(unsigned char *p)
{
    ARGS(p, 2, 2, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    int x = int_arg(arg(&a, 0), 0, w - 1);
    int y = int_arg(arg(&a, 1), 0, h - 1);
    raise_door(st, ray_door_close(st, x, y), x, y);
}

/* RAY DOOR CLEAR */
static void door_clear(unsigned char *p)
{
    ARGS(p, 0, 0, a);
    raise_status(ray_door_clear(open_state()));
}

static void cmd_ray_door(unsigned char *p)
{
    unsigned char *q;
    if ((q = checkstring(p, (unsigned char *)"CLOSE")) != NULL)
        door_close(q);
    else if ((q = checkstring(p, (unsigned char *)"CLEAR")) != NULL)
        door_clear(q);
    else
        door_set(p);
}

/* ---- drawing and closing ------------------------------------------------------- */
/* RAY MINIMAP x, y, size */
static void cmd_ray_minimap(unsigned char *p)
{
    ARGS(p, 3, 3, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    int x = int_arg(arg(&a, 0), 0, HRes - 1);
    int y = int_arg(arg(&a, 1), 0, VRes - 1);
    int size = int_arg(arg(&a, 2), RAY_MINIMAP_MIN, RAY_MINIMAP_MAX);
    ray_fb fb = framebuffer();
    raise_status(ray_minimap(st, &fb, x, y, size));
}

/* RAY RENDER */
static void cmd_ray_render(unsigned char *p)
{
    ARGS(p, 0, 0, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    ray_fb fb = framebuffer();
    /* the resolution may have grown since the last render (MODE) */
    raise_status(ray_reserve_columns(st, fb.width));
    ray_sprite_src src = sprites();
    raise_status(ray_render(st, &fb, &src));
}

/* RAY CLOSE */
static void cmd_ray_close(unsigned char *p)
{
    ARGS(p, 0, 0, a);
    ray_close();
}

static const struct {
    const char *name;
    void (*run)(unsigned char *args);
} commands[] = {
    {"MAP", cmd_ray_map},         {"CAMERA", cmd_ray_camera},
    {"COLOUR", cmd_ray_colour},   {"COLOR", cmd_ray_colour},
    {"DEFINE", cmd_ray_define},   {"CELL", cmd_ray_cell},
    {"MOVE", cmd_ray_move},       {"TURN", cmd_ray_turn},
    {"CAST", cmd_ray_cast},       {"SPRITE", cmd_ray_sprite},
    {"DOOR", cmd_ray_door},       {"MINIMAP", cmd_ray_minimap},
    {"RENDER", cmd_ray_render},   {"CLOSE", cmd_ray_close},
};

void cmd_ray(void)
{
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++) {
        unsigned char *p = checkstring(cmdline, (unsigned char *)commands[i].name);
        if (p != NULL) {
            commands[i].run(p);
            return;
        }
    }
    SyntaxError();
}

/* ---- RAY() functions --------------------------------------------------------------- */
static void return_int(long long v)
{
    iret = v;
    targ = T_INT;
}

static void return_float(float v)
{
    fret = (MMFLOAT)v;
    targ = T_NBR;
}

/* RAY(MAPW), RAY(MAPH) */
static void fun_ray_map(unsigned char *p, int which)
{
    ARGS(p, 0, 0, a);
    int w, h;
    mapped_state(&w, &h);
    return_int(which == 0 ? w : h);
}

/* RAY(CAMX), RAY(CAMY), RAY(CAMA) */
static void fun_ray_camera(unsigned char *p, int which)
{
    ARGS(p, 0, 0, a);
    float v[4];
    raise_status(ray_camera_get(open_state(), &v[0], &v[1], &v[2], &v[3]));
    return_float(v[which]);
}

/* RAY(DIST col), RAY(WALL col) */
static void fun_ray_column(unsigned char *p, int which)
{
    ARGS(p, 1, 1, a);
    ray_state *st = open_state();
    int columns = ray_column_count(st);
    if (columns == 0)
        error(RAY_MSG_NO_RENDER);
    float dist = 0;
    int wall = 0;
    raise_status(ray_column_get(st, int_arg(arg(&a, 0), 0, columns - 1), &dist, &wall));
    if (which == 0)
        return_float(dist);
    else
        return_int(wall);
}

/* RAY(CELL x, y), RAY(DOOR x, y) */
static void fun_ray_cell(unsigned char *p, int which)
{
    ARGS(p, 2, 2, a);
    int w, h;
    ray_state *st = mapped_state(&w, &h);
    int x = int_arg(arg(&a, 0), 0, w - 1);
    int y = int_arg(arg(&a, 1), 0, h - 1);
    if (which == 0) {
        int v = 0;
        raise_status(ray_cell_get(st, x, y, &v));
        return_int(v);
    } else {
        float offset = -1.0f;
        raise_status(ray_door_get(st, x, y, &offset));
        return_float(offset);
    }
}

/* RAY(CASTDIST), RAY(CASTWALL), RAY(CASTSIDE), RAY(CASTX), RAY(CASTY) */
static void fun_ray_cast(unsigned char *p, int which)
{
    ARGS(p, 0, 0, a);
    ray_cast_result r;
    raise_status(ray_cast_get(open_state(), &r));
    if (which == 0)
        return_float(r.dist);
    else
        return_int(which == 1 ? r.wall : which == 2 ? r.side : which == 3 ? r.cell_x : r.cell_y);
}

/* RAY(SPRITES) */
static void fun_ray_sprites(unsigned char *p, int which)
{
    (void)which;
    ARGS(p, 0, 0, a);
    int count = 0;
    raise_status(ray_sprite_count(open_state(), &count));
    return_int(count);
}

/* RAY(SPRITEX id), RAY(SPRITEY id) */
static void fun_ray_sprite(unsigned char *p, int which)
{
    ARGS(p, 1, 1, a);
    ray_state *st = open_state();
    float x = 0, y = 0;
    bool active = false;
    raise_status(ray_sprite_get(st, int_arg(arg(&a, 0), 0, RAY_MAX_SPRITES - 1), &x, &y, &active));
    return_float(which == 0 ? x : y);
}

/* RAY(DEFINE type, field): field 0 fg, 1 bg, 2 pattern, 3 door */
static void fun_ray_define(unsigned char *p, int which)
{
    (void)which;
    ARGS(p, 2, 2, a);
    ray_state *st = open_state();
    int type = wall_arg(arg(&a, 0), 1);
    int field = int_arg(arg(&a, 1), 0, 3);
    int v = 0;
    raise_status(ray_define_get(st, type, field, &v));
    return_int(v);
}

static const struct {
    const char *name;
    void (*run)(unsigned char *args, int which);
    int which;
} functions[] = {
    {"MAPW", fun_ray_map, 0},          {"MAPH", fun_ray_map, 1},
    {"CAMX", fun_ray_camera, 0},       {"CAMY", fun_ray_camera, 1},
    {"CAMA", fun_ray_camera, 2},       {"DIST", fun_ray_column, 0},
    {"WALL", fun_ray_column, 1},       {"CELL", fun_ray_cell, 0},
    {"DOOR", fun_ray_cell, 1},         {"CASTDIST", fun_ray_cast, 0},
    {"CASTWALL", fun_ray_cast, 1},     {"CASTSIDE", fun_ray_cast, 2},
    {"CASTX", fun_ray_cast, 3},        {"CASTY", fun_ray_cast, 4},
    {"SPRITES", fun_ray_sprites, 0},   {"SPRITEX", fun_ray_sprite, 0},
    {"SPRITEY", fun_ray_sprite, 1},    {"DEFINE", fun_ray_define, 0},
};

void fun_ray(void)
{
    for (size_t i = 0; i < sizeof functions / sizeof functions[0]; i++) {
        unsigned char *p = checkstring(ep, (unsigned char *)functions[i].name);
        if (p != NULL) {
            functions[i].run(p, functions[i].which);
            return;
        }
    }
    SyntaxError();
}
