/* Fuzz target 2: sequences of engine calls with arbitrary arguments
 * (engine_ops.h), each checked against the fuzzer's model of the state
 * (engine_model.h): the status every call returns, the values the queries
 * give back, a moved collision box never overlapping a solid cell,
 * framebuffer writes inside the view (guard bytes, row padding, spare
 * nibbles, the minimap's rectangle) and every engine allocation returned. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine_model.h"
#include "engine_ops.h"
#include "engine_rig.h"
#include "raymite/ray.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_OPS 400

/* ---- the run --------------------------------------------------------------- */

typedef struct run {
    reader in;
    ray_state st;
    fuzz_mem mem;
    images img;
    int transparent;
    model m;
    int64_t *cells;   /* OP_MAP_CELLS scratch */
    char *rows[RAY_MAP_MAX];
    int row_len[RAY_MAP_MAX];
    int rows_made;
} run;

static uint32_t lcg(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

/* The value a FILL_* mode gives cell (x, y) of a w x h map (-1: take an
 * input byte). */
static int fill_cell(unsigned fill, uint32_t *seed, int x, int y, int w, int h)
{
    bool edge = x == 0 || y == 0 || x == w - 1 || y == h - 1;
    switch (fill & 3) {
    case FILL_BORDER:
        return edge ? (int)((fill >> 2) % 32) : 0;
    case FILL_MAZE: {
        if (edge)
            return 1;
        uint32_t r = lcg(seed);
        return r % 100 < 25 ? (int)(r % 31) + 1 : 0;
    }
    case FILL_EMPTY:
        return 0;
    default:
        return -1;
    }
}

static int64_t byte_cell(unsigned b)
{
    static const int64_t odd[8] = {-1, 32, 33, -128, INT64_MAX, INT64_MIN,
                                   2147483648LL, 255};
    if (b < 0x80)
        return 0;
    if (b < 0xF8)
        return (int64_t)(b % 31) + 1;
    return odd[b - 0xF8];
}

static void check_map_in_engine(run *r)
{
    /* the whole grid, through the public query */
    int w = -1, h = -1;
    CHECK(ray_map_size(&r->st, &w, &h) == RAY_OK);
    CHECK(w == r->m.w && h == r->m.h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int v = -1;
            CHECK(ray_cell_get(&r->st, x, y, &v) == RAY_OK);
            CHECK(v == model_cell(&r->m, x, y));
        }
}

static void op_map_cells(run *r)
{
    int w = rig_int(&r->in), h = rig_int(&r->in), count = rig_int(&r->in);
    unsigned fill = rig_u8(&r->in);
    bool size_ok = w >= 1 && w <= RAY_MAP_MAX && h >= 1 && h <= RAY_MAP_MAX;
    long need = size_ok ? (long)w * h : 0;
    /* the array holds exactly what `count` promises (or exactly w*h when
     * count promises more than that), so a read past it is caught */
    long have = count >= 0 && count <= RAY_MAP_MAX * RAY_MAP_MAX ? count
                : count > 0 ? need : 0;
    int64_t *cells = have > 0 ? malloc((size_t)have * sizeof *cells) : NULL;
    uint32_t seed = fill * 2654435761u;
    long first_bad = -1;
    for (long i = 0; i < have; i++) {
        int x = w > 0 ? (int)(i % w) : 0, y = w > 0 ? (int)(i / w) : 0;
        int v = size_ok ? fill_cell(fill, &seed, x, y, w, h) : 0;
        cells[i] = v >= 0 ? v : byte_cell(rig_u8(&r->in));
        if (first_bad < 0 && i < need && (cells[i] < 0 || cells[i] > 31))
            first_bad = i;
    }
    ray_status want;
    if (!size_ok)
        want = RAY_ERR_MAP_SIZE;
    else if (!cells || count < need)
        want = RAY_ERR_MAP_TOO_SMALL;
    else if (first_bad >= 0)
        want = RAY_ERR_MAP_VALUE;
    else if (r->mem.fail)
        want = RAY_ERR_NO_MEMORY;
    else
        want = RAY_OK;
    ray_map_error err;
    memset(&err, 0x7F, sizeof err);
    ray_status got = ray_map_cells(&r->st, w, h, cells, count, &err);
    CHECK(got == want);
    if (want == RAY_ERR_MAP_TOO_SMALL)
        CHECK(err.need == need);
    if (want == RAY_ERR_MAP_VALUE) {
        int64_t v = cells[first_bad];
        long clamped = v > 2147483647 ? 2147483647
                       : v < -2147483647 ? -2147483647 : (long)v;
        CHECK(err.index == first_bad && err.value == clamped);
    }
    if (want == RAY_OK) {
        model_install_map(&r->m, w, h); /* may open: do it first */
        for (long i = 0; i < need; i++)
            r->m.cells[i] = (uint8_t)cells[i];
    }
    free(cells);
}

static int get_row(void *ctx, int row, const char **chars)
{
    run *r = ctx;
    CHECK(row >= 0 && row < r->rows_made);
    CHECK(chars != NULL);
    *chars = r->rows[row];
    return r->row_len[row];
}

static int char_value(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'V')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'v')
        return c - 'a' + 10;
    return -1;
}

static void op_map_rows(run *r)
{
    int w = rig_int(&r->in), h = rig_int(&r->in), rows = rig_int(&r->in);
    unsigned fill = rig_u8(&r->in);
    unsigned damage = rig_u8(&r->in); /* bit 0: one row short; bit 1: a bad char */
    unsigned where = rig_u8(&r->in);
    bool size_ok = w >= 1 && w <= RAY_MAP_MAX && h >= 1 && h <= RAY_MAP_MAX;
    r->rows_made = size_ok && rows > 0 ? (rows < h ? rows : h) : 0;
    uint32_t seed = fill * 2246822519u;
    for (int y = 0; y < r->rows_made; y++) {
        int len = w;
        if ((damage & 1) && y == (int)(where % (unsigned)h))
            len = (int)(rig_u8(&r->in) % (unsigned)w);
        /* exactly len bytes (at least 1 to have a pointer), not terminated */
        char *s = malloc((size_t)(len > 0 ? len : 1));
        for (int x = 0; x < len; x++) {
            int v = fill_cell(fill, &seed, x, y, w, h);
            if (v < 0)
                s[x] = (char)rig_u8(&r->in);
            else
                s[x] = v < 10 ? (char)('0' + v)
                       : (char)(((x + y) & 1 ? 'a' : 'A') + v - 10);
        }
        if ((damage & 2) && len > 0 && y == (int)(where % (unsigned)h))
            s[where % (unsigned)len] = (char)("W Zz-/:@"[where % 8]);
        r->rows[y] = s;
        r->row_len[y] = len;
    }
    ray_status want = RAY_OK;
    int bad_row = -1, bad_col = -1;
    if (!size_ok)
        want = RAY_ERR_MAP_SIZE;
    else if (rows < h)
        want = RAY_ERR_MAP_ROWS;
    else {
        for (int y = 0; y < h && want == RAY_OK; y++) {
            if (r->row_len[y] < w) {
                want = RAY_ERR_MAP_ROW_SHORT;
                bad_row = y;
                break;
            }
            for (int x = 0; x < w; x++)
                if (char_value(r->rows[y][x]) < 0) {
                    want = RAY_ERR_MAP_CHAR;
                    bad_row = y;
                    bad_col = x;
                    break;
                }
        }
        if (want == RAY_OK && r->mem.fail)
            want = RAY_ERR_NO_MEMORY;
    }
    ray_map_error err;
    memset(&err, 0x7F, sizeof err);
    ray_status got = ray_map_rows(&r->st, w, h, rows, get_row, r, &err);
    CHECK(got == want);
    if (want == RAY_ERR_MAP_ROWS)
        CHECK(err.need == h);
    if (want == RAY_ERR_MAP_ROW_SHORT)
        CHECK(err.row == bad_row && err.need == w);
    if (want == RAY_ERR_MAP_CHAR)
        CHECK(err.row == bad_row && err.col == bad_col &&
              err.ch == r->rows[bad_row][bad_col]);
    if (want == RAY_OK) {
        model_install_map(&r->m, w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                r->m.cells[y * w + x] = (uint8_t)char_value(r->rows[y][x]);
    }
    for (int y = 0; y < r->rows_made; y++)
        free(r->rows[y]);
    r->rows_made = 0;
}

/* The camera as the engine reports it equals the model's. */
static void check_camera(run *r)
{
    float x, y, a, f;
    ray_status s = ray_camera_get(&r->st, &x, &y, &a, &f);
    CHECK(s == model_need_open(&r->m));
    if (s != RAY_OK)
        return;
    CHECK(a >= 0.0f && a < 360.0f);
    CHECK(f >= RAY_FOV_MIN && f <= RAY_FOV_MAX);
    CHECK(x == r->m.cam_x && y == r->m.cam_y && f == r->m.fov);
    CHECK(a == r->m.angle);
}

/* |a - b| on the circle, degrees. */
static double angle_gap(double a, double b)
{
    double d = fabs(a - b);
    return d > 180.0 ? 360.0 - d : d;
}

static void op_camera(run *r)
{
    double x = rig_double(&r->in), y = rig_double(&r->in);
    double a = rig_double(&r->in);
    bool fov_given = rig_u8(&r->in) & 1;
    double fov = rig_double(&r->in);
    ray_status want = RAY_OK;
    if (!isfinite(x) || !isfinite(y) || !isfinite(a) ||
        (fov_given && !isfinite(fov)))
        want = RAY_ERR_NOT_FINITE;
    CHECK(ray_camera(&r->st, x, y, a, fov_given, fov) == want);
    if (want != RAY_OK)
        return;
    if (!r->m.open)
        model_open_defaults(&r->m);
    r->m.cam_x = model_to_float(x);
    r->m.cam_y = model_to_float(y);
    if (fov_given) {
        float f = model_to_float(fov);
        r->m.fov = f < RAY_FOV_MIN ? RAY_FOV_MIN : f > RAY_FOV_MAX ? RAY_FOV_MAX : f;
    }
    float got;
    CHECK(ray_camera_get(&r->st, NULL, NULL, &got, NULL) == RAY_OK);
    CHECK(got >= 0.0f && got < 360.0f);
    CHECK(angle_gap(got, model_wrap_degrees(a)) < 1e-3);
    r->m.angle = got;
}

static void op_turn(run *r)
{
    double d = rig_double(&r->in);
    ray_status want = model_need_map(&r->m);
    if (want == RAY_OK && !isfinite(d))
        want = RAY_ERR_NOT_FINITE;
    CHECK(ray_turn(&r->st, d) == want);
    if (want != RAY_OK)
        return;
    float got;
    CHECK(ray_camera_get(&r->st, NULL, NULL, &got, NULL) == RAY_OK);
    CHECK(got >= 0.0f && got < 360.0f);
    /* exact folding is checked for amounts where a float heading plus d is
     * still meaningful */
    if (fabs(d) < 1e6)
        CHECK(angle_gap(got, model_wrap_degrees((double)r->m.angle + d)) < 1e-2);
    r->m.angle = got;
}

static void op_move(run *r)
{
    double fwd = rig_double(&r->in), strafe = rig_double(&r->in);
    ray_status want = model_need_map(&r->m);
    if (want == RAY_OK && (!isfinite(fwd) || !isfinite(strafe)))
        want = RAY_ERR_NOT_FINITE;
    CHECK(ray_move(&r->st, fwd, strafe) == want);
    if (want != RAY_OK)
        return;
    float x, y, a, f;
    CHECK(ray_camera_get(&r->st, &x, &y, &a, &f) == RAY_OK);
    CHECK(a == r->m.angle && f == r->m.fov);
    if (x != r->m.cam_x || y != r->m.cam_y) {
        /* the invariant: a move that changed the position ends with the box
         * clear of every solid cell */
        CHECK(isfinite(x) && isfinite(y));
        CHECK(!model_box_hits(&r->m, x, y));
        /* and it went no further than asked (clamped to the diagonal), up
         * to float rounding of the steps */
        double asked = hypot(fwd, strafe);
        double diag = hypot(r->m.w, r->m.h);
        double limit = asked < diag ? asked : diag;
        double went = hypot((double)x - r->m.cam_x, (double)y - r->m.cam_y);
        CHECK(went <= limit * (1 + 1e-4) + 0.05);
    }
    r->m.cam_x = x;
    r->m.cam_y = y;
}

static void op_cast(run *r)
{
    double a = rig_double(&r->in);
    ray_status want = model_need_map(&r->m);
    if (want == RAY_OK && !isfinite(a))
        want = RAY_ERR_NOT_FINITE;
    CHECK(ray_cast(&r->st, a) == want);
    if (want != RAY_OK)
        return;
    ray_cast_result c;
    CHECK(ray_cast_get(&r->st, &c) == RAY_OK);
    CHECK(c.wall >= 1 && c.wall <= RAY_WALL_TYPES);
    CHECK(c.side == 0 || c.side == 1);
    CHECK(isfinite(c.dist) && c.dist >= 0);
    CHECK(c.cell_x >= -1 && c.cell_x <= r->m.w);
    CHECK(c.cell_y >= -1 && c.cell_y <= r->m.h);
    if (!model_camera_in_map(&r->m)) {
        CHECK(c.dist == 0 && c.wall == 1);
        return;
    }
    bool in_map = c.cell_x >= 0 && c.cell_y >= 0 && c.cell_x < r->m.w &&
                  c.cell_y < r->m.h;
    if (in_map)
        CHECK(model_cell(&r->m, c.cell_x, c.cell_y) == c.wall);
    else
        CHECK(c.wall == 1);
    /* the hit point lies on the cell that was hit */
    double rad = model_wrap_degrees(a) * 3.14159265358979323846 / 180.0;
    double hx = r->m.cam_x + c.dist * cos(rad), hy = r->m.cam_y + c.dist * sin(rad);
    double eps = 1e-3 + 1e-4 * c.dist;
    CHECK(hx >= c.cell_x - eps && hx <= c.cell_x + 1 + eps);
    CHECK(hy >= c.cell_y - eps && hy <= c.cell_y + 1 + eps);
}

static void check_doors(run *r, int x, int y)
{
    float off = -2;
    ray_status s = ray_door_get(&r->st, x, y, &off);
    CHECK(s == model_check_cell(&r->m, x, y));
    if (s != RAY_OK)
        return;
    int d = model_door_slot(&r->m, x, y);
    CHECK(off == (d >= 0 ? r->m.doors[d].offset : -1.0f));
}

static void op_door_set(run *r)
{
    int x = rig_int(&r->in), y = rig_int(&r->in);
    double off = rig_double(&r->in);
    ray_status want = model_check_cell(&r->m, x, y);
    int slot = -1;
    if (want == RAY_OK && !isfinite(off))
        want = RAY_ERR_NOT_FINITE;
    if (want == RAY_OK && !r->m.walls[model_cell(&r->m, x, y)].door)
        want = RAY_ERR_NOT_A_DOOR;
    if (want == RAY_OK) {
        slot = model_door_slot(&r->m, x, y);
        for (int i = 0; slot < 0 && i < RAY_MAX_DOORS; i++)
            if (!r->m.doors[i].active)
                slot = i;
        if (slot < 0)
            want = RAY_ERR_TOO_MANY_DOORS;
    }
    CHECK(ray_door_set(&r->st, x, y, off) == want);
    if (want == RAY_OK)
        r->m.doors[slot] = (model_door){true, x, y,
                                        off < 0 ? 0.0f : off > 1 ? 1.0f : (float)off};
    check_doors(r, x, y);
}

static void op_door_close(run *r)
{
    int x = rig_int(&r->in), y = rig_int(&r->in);
    ray_status want = model_check_cell(&r->m, x, y);
    if (want == RAY_OK && !r->m.walls[model_cell(&r->m, x, y)].door)
        want = RAY_ERR_NOT_A_DOOR;
    CHECK(ray_door_close(&r->st, x, y) == want);
    if (want == RAY_OK) {
        int d = model_door_slot(&r->m, x, y);
        if (d >= 0)
            r->m.doors[d].active = false;
    }
    check_doors(r, x, y);
}

static void op_sprite_set(run *r)
{
    int id = rig_int(&r->in), buf = rig_int(&r->in);
    double x = rig_double(&r->in), y = rig_double(&r->in);
    bool no_src = rig_u8(&r->in) & 1;
    ray_sprite_src src = {rig_image_get, &r->img, r->transparent};
    ray_status want = RAY_OK;
    if (id < 0 || id >= RAY_MAX_SPRITES)
        want = RAY_ERR_SPRITE_ID;
    else if (buf < 1 || buf > RAY_MAX_BUFFERS)
        want = RAY_ERR_SPRITE_BUFFER;
    else if (no_src || !r->img.pix[buf])
        want = RAY_ERR_SPRITE_NOT_LOADED;
    else if (!isfinite(x) || !isfinite(y))
        want = RAY_ERR_NOT_FINITE;
    CHECK(ray_sprite_set(&r->st, id, buf, x, y, no_src ? NULL : &src) == want);
    if (want != RAY_OK)
        return;
    if (!r->m.open)
        model_open_defaults(&r->m);
    r->m.sprites[id] = (model_sprite){true, buf, model_to_float(x),
                                      model_to_float(y)};
}

static void check_sprite(run *r, int id)
{
    float x = -1, y = -1;
    bool active = false;
    ray_status want = model_need_open(&r->m);
    if (want == RAY_OK && (id < 0 || id >= RAY_MAX_SPRITES))
        want = RAY_ERR_SPRITE_ID;
    CHECK(ray_sprite_get(&r->st, id, &x, &y, &active) == want);
    if (want != RAY_OK)
        return;
    const model_sprite *s = &r->m.sprites[id];
    CHECK(active == s->active && x == s->x && y == s->y);
}

static void check_sprite_count(run *r)
{
    int n = -1;
    ray_status s = ray_sprite_count(&r->st, &n);
    CHECK(s == model_need_open(&r->m));
    if (s != RAY_OK)
        return;
    int want = 0;
    for (int i = 0; i < RAY_MAX_SPRITES; i++)
        want += r->m.sprites[i].active;
    CHECK(n == want);
}

static void check_columns(run *r)
{
    CHECK(ray_column_count(&r->st) == (r->m.open ? r->m.columns_used : 0));
    for (int col = -1; r->m.open && col <= r->m.columns_used; col++) {
        float d = -1;
        int wall = -1;
        ray_status s = ray_column_get(&r->st, col, &d, &wall);
        bool inside = col >= 0 && col < r->m.columns_used;
        CHECK(s == (inside ? RAY_OK : RAY_ERR_COLUMN));
        if (inside)
            CHECK(isfinite(d) && d >= 0 && wall >= 1 && wall <= RAY_WALL_TYPES);
    }
}

static void op_reserve(run *r)
{
    int w = rig_int(&r->in);
    ray_status want = model_need_open(&r->m);
    if (want == RAY_OK && (w < 1 || w > RAY_SCREEN_MAX))
        want = RAY_ERR_FB_SIZE;
    bool grows = want == RAY_OK && w > r->m.columns_cap;
    if (grows && r->mem.fail)
        want = RAY_ERR_NO_MEMORY;
    int before = ray_column_count(&r->st);
    CHECK(ray_reserve_columns(&r->st, w) == want);
    if (want == RAY_OK && grows) {
        r->m.columns_cap = w;
        /* new memory holds no render yet: the record may be dropped */
        int after = ray_column_count(&r->st);
        CHECK(after == before || after == 0);
        r->m.columns_used = after;
    }
}

static void op_render(run *r)
{
    int w = rig_int(&r->in), h = rig_int(&r->in);
    unsigned extra = rig_u8(&r->in), flags = rig_u8(&r->in);
    guarded_fb g;
    if (!rig_fb_make(&g, w, h, extra, flags)) {
        rig_fb_free(&g);
        return;
    }
    ray_sprite_src src = {rig_image_get, &r->img, r->transparent};
    ray_status want = model_need_map(&r->m);
    if (want == RAY_OK && ((flags & FB_NULL) || (flags & FB_NULL_PIXELS)))
        want = RAY_ERR_NO_FRAMEBUFFER;
    if (want == RAY_OK && (!g.valid || g.fb.width > r->m.columns_cap))
        want = RAY_ERR_FB_SIZE;
    ray_status got = ray_render(&r->st, (flags & FB_NULL) ? NULL : &g.fb,
                                (flags & FB_NO_SPRITES) ? NULL : &src);
    CHECK(got == want);
    rig_fb_check(&g, got == RAY_OK, 0, 0, g.fb.width, g.fb.height);
    if (got == RAY_OK)
        r->m.columns_used = g.fb.width;
    rig_fb_free(&g);
    check_columns(r);
}

static void op_minimap(run *r)
{
    int w = rig_int(&r->in), h = rig_int(&r->in);
    unsigned extra = rig_u8(&r->in), flags = rig_u8(&r->in);
    int x = rig_int(&r->in), y = rig_int(&r->in), size = rig_int(&r->in);
    guarded_fb g;
    if (!rig_fb_make(&g, w, h, extra, flags)) {
        rig_fb_free(&g);
        return;
    }
    ray_status want = model_need_map(&r->m);
    if (want == RAY_OK && ((flags & FB_NULL) || (flags & FB_NULL_PIXELS)))
        want = RAY_ERR_NO_FRAMEBUFFER;
    if (want == RAY_OK && !g.valid)
        want = RAY_ERR_FB_SIZE;
    if (want == RAY_OK && (size < RAY_MINIMAP_MIN || size > RAY_MINIMAP_MAX))
        want = RAY_ERR_MINIMAP_SIZE;
    ray_status got = ray_minimap(&r->st, (flags & FB_NULL) ? NULL : &g.fb, x, y,
                                 size);
    CHECK(got == want);
    /* ray.h: the longer axis is `size` pixels, aspect kept, plus a
     * one-pixel border; nothing outside that rectangle changes */
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (got == RAY_OK) {
        int n = r->m.w > r->m.h ? r->m.w : r->m.h;
        int mw = r->m.w * size / n, mh = r->m.h * size / n;
        mw = mw < 1 ? 1 : mw;
        mh = mh < 1 ? 1 : mh;
        long lx0 = (long)x - 1, ly0 = (long)y - 1;
        long lx1 = (long)x + mw + 1, ly1 = (long)y + mh + 1;
        x0 = lx0 < 0 ? 0 : lx0 > INT_MAX ? INT_MAX : (int)lx0;
        y0 = ly0 < 0 ? 0 : ly0 > INT_MAX ? INT_MAX : (int)ly0;
        x1 = lx1 < 0 ? 0 : lx1 > INT_MAX ? INT_MAX : (int)lx1;
        y1 = ly1 < 0 ? 0 : ly1 > INT_MAX ? INT_MAX : (int)ly1;
    }
    rig_fb_check(&g, got == RAY_OK, x0, y0, x1, y1);
    rig_fb_free(&g);
}

static void op_define(run *r)
{
    int t = rig_int(&r->in), fg = rig_int(&r->in), bg = rig_int(&r->in);
    int pat = rig_int(&r->in), door = rig_int(&r->in);
    ray_status want = RAY_OK;
    if (t < 1 || t > RAY_WALL_TYPES)
        want = RAY_ERR_WALL_TYPE;
    else if (!model_colour_ok(fg) || !model_colour_ok(bg))
        want = RAY_ERR_COLOUR;
    else if (!model_pattern_ok(pat))
        want = RAY_ERR_PATTERN;
    else if (door != 0 && door != 1)
        want = RAY_ERR_DOOR_FLAG;
    CHECK(ray_define(&r->st, t, fg, bg, pat, door) == want);
    if (want != RAY_OK)
        return;
    if (!r->m.open)
        model_open_defaults(&r->m);
    r->m.walls[t] = (ray_wall_def){(uint8_t)fg, (uint8_t)bg, (uint8_t)pat,
                                   (uint8_t)door};
}

static void op_define_get(run *r)
{
    int t = rig_int(&r->in), field = rig_int(&r->in);
    ray_status want = model_need_open(&r->m);
    if (want == RAY_OK && (t < 1 || t > RAY_WALL_TYPES))
        want = RAY_ERR_WALL_TYPE;
    if (want == RAY_OK && (field < 0 || field > 3))
        want = RAY_ERR_DEFINE_FIELD;
    int v = -1;
    CHECK(ray_define_get(&r->st, t, field, &v) == want);
    if (want != RAY_OK)
        return;
    const ray_wall_def *d = &r->m.walls[t];
    const int fields[4] = {d->fg, d->bg, d->pattern, d->door};
    CHECK(v == fields[field]);
}

static void op_colour(run *r, bool six)
{
    int a[6];
    for (int i = 0; i < (six ? 6 : 2); i++)
        a[i] = rig_int(&r->in);
    if (!six) {
        a[2] = a[0];
        a[3] = a[1];
        a[4] = a[5] = 0;
    }
    ray_status want = RAY_OK;
    if (!model_colour_ok(a[0]) || !model_colour_ok(a[1]) ||
        !model_colour_ok(a[2]) || !model_colour_ok(a[3]))
        want = RAY_ERR_COLOUR;
    else if (!model_pattern_ok(a[4]) || !model_pattern_ok(a[5]))
        want = RAY_ERR_PATTERN;
    ray_status got = six ? ray_colour_pattern(&r->st, a[0], a[1], a[2], a[3],
                                              a[4], a[5])
                         : ray_colour(&r->st, a[0], a[1]);
    CHECK(got == want);
    if (want == RAY_OK && !r->m.open)
        model_open_defaults(&r->m);
}

static void op_cell_set(run *r)
{
    int x = rig_int(&r->in), y = rig_int(&r->in), v = rig_int(&r->in);
    ray_status want = model_check_cell(&r->m, x, y);
    if (want == RAY_OK && (v < 0 || v > RAY_WALL_TYPES))
        want = RAY_ERR_CELL_VALUE;
    CHECK(ray_cell_set(&r->st, x, y, v) == want);
    if (want == RAY_OK)
        r->m.cells[y * r->m.w + x] = (uint8_t)v;
}

static void op_cell_get(run *r)
{
    int x = rig_int(&r->in), y = rig_int(&r->in), v = -1;
    ray_status want = model_check_cell(&r->m, x, y);
    CHECK(ray_cell_get(&r->st, x, y, &v) == want);
    if (want == RAY_OK)
        CHECK(v == model_cell(&r->m, x, y));
}

static void op_shutdown(run *r)
{
    ray_shutdown(&r->st);
    model_close(&r->m);
    CHECK(r->mem.live == 0);
    CHECK(!ray_is_open(&r->st));
}

static void step(run *r)
{
    unsigned op = rig_u8(&r->in) % OP_COUNT;
    switch (op) {
    case OP_SHUTDOWN: op_shutdown(r); break;
    case OP_MAP_CELLS: op_map_cells(r); break;
    case OP_MAP_ROWS: op_map_rows(r); break;
    case OP_CELL_SET: op_cell_set(r); break;
    case OP_CELL_GET: op_cell_get(r); break;
    case OP_MAP_SIZE: {
        int w = -1, h = -1;
        ray_status s = ray_map_size(&r->st, &w, &h);
        CHECK(s == model_need_map(&r->m));
        if (s == RAY_OK)
            CHECK(w == r->m.w && h == r->m.h);
        break;
    }
    case OP_CAMERA: op_camera(r); break;
    case OP_TURN: op_turn(r); break;
    case OP_MOVE: op_move(r); break;
    case OP_CAMERA_GET: check_camera(r); break;
    case OP_COLOUR: op_colour(r, false); break;
    case OP_COLOUR_PATTERN: op_colour(r, true); break;
    case OP_DEFINE: op_define(r); break;
    case OP_DEFINE_GET: op_define_get(r); break;
    case OP_DOOR_SET: op_door_set(r); break;
    case OP_DOOR_CLOSE: op_door_close(r); break;
    case OP_DOOR_CLEAR:
        CHECK(ray_door_clear(&r->st) == model_need_open(&r->m));
        if (r->m.open)
            memset(r->m.doors, 0, sizeof r->m.doors);
        break;
    case OP_DOOR_GET: {
        int x = rig_int(&r->in), y = rig_int(&r->in);
        check_doors(r, x, y);
        break;
    }
    case OP_SPRITE_SET: op_sprite_set(r); break;
    case OP_SPRITE_REMOVE: {
        int id = rig_int(&r->in);
        ray_status want = model_need_open(&r->m);
        if (want == RAY_OK && (id < 0 || id >= RAY_MAX_SPRITES))
            want = RAY_ERR_SPRITE_ID;
        CHECK(ray_sprite_remove(&r->st, id) == want);
        if (want == RAY_OK)
            r->m.sprites[id].active = false;
        check_sprite(r, id);
        break;
    }
    case OP_SPRITE_CLEAR:
        CHECK(ray_sprite_clear(&r->st) == model_need_open(&r->m));
        for (int i = 0; r->m.open && i < RAY_MAX_SPRITES; i++)
            r->m.sprites[i].active = false;
        check_sprite_count(r);
        break;
    case OP_SPRITE_COUNT: check_sprite_count(r); break;
    case OP_SPRITE_GET: check_sprite(r, rig_int(&r->in)); break;
    case OP_CAST: op_cast(r); break;
    case OP_RESERVE: op_reserve(r); break;
    case OP_RENDER: op_render(r); break;
    case OP_COLUMN_GET: check_columns(r); break;
    case OP_MINIMAP: op_minimap(r); break;
    case OP_IMAGE: {
        int n = rig_int(&r->in), w = rig_int(&r->in), h = rig_int(&r->in);
        rig_image_set(&r->img, n, w, h, rig_u8(&r->in));
        break;
    }
    case OP_ALLOC_FAIL: r->mem.fail = rig_u8(&r->in) & 1; break;
    case OP_TRANSPARENT: r->transparent = (int)(rig_u8(&r->in) & 15); break;
    case OP_STATUS_TEXT: CHECK(ray_status_text((ray_status)rig_int(&r->in)) != NULL); break;
    }
    /* after every call: the open flag, the camera and the sprite table */
    CHECK(ray_is_open(&r->st) == r->m.open);
    check_camera(r);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    return 0;
}

/* The model is 64 KB: one, reused. */
static run the_run;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    run *r = &the_run;
    memset(r, 0, sizeof *r);
    r->in = (reader){data, data + size};
    ray_alloc hooks = {rig_alloc, rig_release, &r->mem};
    ray_init(&r->st, &hooks);
    model_close(&r->m);
    for (int n = 0; r->in.p < r->in.end && n < MAX_OPS; n++)
        step(r);
    if (r->m.has_map)
        check_map_in_engine(r);
    for (int id = 0; id < RAY_MAX_SPRITES; id++)
        check_sprite(r, id);
    op_shutdown(r);
    rig_images_free(&r->img);
    return 0;
}
