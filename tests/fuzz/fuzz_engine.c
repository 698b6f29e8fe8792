/* Fuzz target 2: sequences of engine calls with arbitrary arguments
 * (engine_ops.h), each checked against the fuzzer's model of the state
 * (engine_model.h): the status every call returns, the values the queries
 * give back, a moved collision box never overlapping a solid cell,
 * framebuffer writes inside the view (guard bytes, row padding, spare
 * nibbles, the minimap's rectangle) and every engine allocation returned. */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine_model.h"
#include "engine_ops.h"
#include "raymite/ray.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond))                                                       \
            __builtin_trap();                                              \
    } while (0)

/* Renders larger than this are cut in height so one input stays fast. */
#define FB_AREA_MAX (320 * 240)
#define FB_GUARD 32
#define GUARD_BYTE 0xA5
#define MAX_BLOCKS 8
#define MAX_OPS 400

/* ---- input -------------------------------------------------------------- */

typedef struct reader {
    const uint8_t *p, *end;
} reader;

static unsigned u8(reader *r)
{
    return r->p < r->end ? *r->p++ : 0;
}

static const long fuzz_int_table[ARG_INT_TABLE_END - ARG_INT_SMALL_END] = {
    -1, 0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 14, 15, 16, 17, 30, 31, 32, 33, 63,
    64, 65, 127, 128, 170, 255, 256, 257, 319, 320, 321, 511, 512, 640, 1000,
    1023, 1024, 2047, 2048, 4095, 4096, 4097, 8191, 8192, 8193, 16383,
    32767, 32768, 65535, 65536, 65537, 100000, 1 << 20, 1 << 24, 1 << 30,
    INT_MAX - 1, INT_MAX, INT_MIN, INT_MIN + 1, -2, -3, -4, -8, -15, -16,
    -31, -32, -255, -256, -257, -4095, -4096, -4097, -8192, -8193, -65536,
    -1000000, -(1 << 30), 6, 12,
};

static int arg_int(reader *r)
{
    unsigned s = u8(r);
    if (s < ARG_INT_SMALL_END)
        return (int)s - 8;
    if (s < ARG_INT_TABLE_END)
        return (int)fuzz_int_table[s - ARG_INT_SMALL_END];
    uint32_t v = 0;
    for (int i = 0; i < 4; i++)
        v |= (uint32_t)u8(r) << (8 * i);
    int out;
    memcpy(&out, &v, sizeof out);
    return out;
}

static double arg_double(reader *r)
{
    static const double table[ARG_DBL_TABLE_END - ARG_DBL_FINE_END] = {
        NAN, -NAN, INFINITY, -INFINITY, 1e30, -1e30, -1e300, 1e300,
        DBL_MAX, -DBL_MAX, FLT_MAX, -FLT_MAX, 3.5e38, -3.5e38, DBL_MIN,
        4.9e-324, -0.0, 0.0, 0.25, 0.2500001, 0.2499999, 359.99999,
        360.0, -360.0, 720.5, 1e9, 89.999999, 90.0, 180.0, 270.0, 1e-7,
        0.9999999, 1.0000001, 255.75, 256.0, 256.25, 1e15, -1e15, 9.0e18,
        -9.3e18, 170.0, 170.5, 9.99, 10.0, 0.5, 1.0, -0.25, 1e-300,
    };
    unsigned s = u8(r);
    if (s < ARG_DBL_QUARTER_END)
        return ((double)s - 0x20) / 4.0;
    if (s < ARG_DBL_FINE_END)
        return ((double)s - 0xA0) + (double)u8(r) / 256.0;
    if (s < ARG_DBL_TABLE_END)
        return table[s - ARG_DBL_FINE_END];
    uint64_t v = 0;
    for (int i = 0; i < 8; i++)
        v |= (uint64_t)u8(r) << (8 * i);
    double d;
    memcpy(&d, &v, sizeof d);
    return d;
}

/* ---- allocation hooks ------------------------------------------------------ */

typedef struct fuzz_mem {
    void *blocks[MAX_BLOCKS];
    int live;
    bool fail;
} fuzz_mem;

static void *mem_alloc(void *ctx, size_t bytes)
{
    fuzz_mem *m = ctx;
    CHECK(bytes > 0 && bytes < (64u << 20));
    if (m->fail)
        return NULL;
    /* the engine holds at most a map, a new map and its columns */
    CHECK(m->live < MAX_BLOCKS);
    void *p = malloc(bytes);
    if (!p)
        return NULL;
    for (int i = 0; i < MAX_BLOCKS; i++) {
        if (!m->blocks[i]) {
            m->blocks[i] = p;
            break;
        }
    }
    m->live++;
    return p;
}

static void mem_release(void *ctx, void *block)
{
    fuzz_mem *m = ctx;
    CHECK(block != NULL); /* ray.h: release(ctx, NULL) is never called */
    for (int i = 0; i < MAX_BLOCKS; i++) {
        if (m->blocks[i] == block) {
            m->blocks[i] = NULL;
            m->live--;
            free(block);
            return;
        }
    }
    __builtin_trap(); /* not ours, or released twice */
}

/* ---- sprite images -------------------------------------------------------- */

typedef struct images {
    int w[RAY_MAX_BUFFERS + 1], h[RAY_MAX_BUFFERS + 1];
    uint8_t *pix[RAY_MAX_BUFFERS + 1]; /* exactly (w * h + 1) / 2 bytes */
} images;

static bool image_get(void *ctx, int buffer, ray_image *img)
{
    images *im = ctx;
    CHECK(buffer >= 1 && buffer <= RAY_MAX_BUFFERS);
    CHECK(img != NULL);
    if (!im->pix[buffer])
        return false;
    *img = (ray_image){im->w[buffer], im->h[buffer], im->pix[buffer]};
    return true;
}

static void image_set(images *im, int n, int w, int h, unsigned fill)
{
    if (n < 1 || n > RAY_MAX_BUFFERS)
        return;
    free(im->pix[n]);
    im->pix[n] = NULL;
    if (w < 1 || h < 1)
        return;
    w = w > 320 ? 320 : w;
    h = h > 240 ? 240 : h;
    size_t bytes = ((size_t)w * (size_t)h + 1) / 2;
    uint8_t *p = malloc(bytes);
    if (!p)
        return;
    for (size_t i = 0; i < bytes; i++)
        p[i] = (uint8_t)((i * 37u + fill * 11u) ^ (i >> 3));
    im->pix[n] = p;
    im->w[n] = w;
    im->h[n] = h;
}

static void images_free(images *im)
{
    for (int n = 0; n <= RAY_MAX_BUFFERS; n++)
        free(im->pix[n]);
}

/* ---- framebuffers with guards ------------------------------------------------- */

typedef struct guarded_fb {
    ray_fb fb;
    bool valid;      /* a view the engine must accept (size-wise) */
    uint8_t *mem;    /* FB_GUARD + body + FB_GUARD bytes */
    uint8_t *before; /* copy of mem before the call */
    size_t total;
} guarded_fb;

static bool fb_size_ok(const ray_fb *fb)
{
    return fb->width >= 1 && fb->width <= RAY_SCREEN_MAX && fb->height >= 1 &&
           fb->height <= RAY_SCREEN_MAX && fb->stride >= (fb->width + 1) / 2;
}

/* A view of w x h (cut to FB_AREA_MAX) with `extra` padding bytes a row;
 * a size the engine must refuse gets a small buffer behind the claimed
 * view, so writing to it would be caught. */
static bool fb_make(guarded_fb *g, int w, int h, unsigned extra, unsigned flags)
{
    memset(g, 0, sizeof *g);
    bool dims = w >= 1 && w <= RAY_SCREEN_MAX && h >= 1 && h <= RAY_SCREEN_MAX;
    size_t body = 64;
    g->fb.width = w;
    g->fb.height = h;
    g->fb.stride = 8;
    if (dims) {
        if ((long)w * h > FB_AREA_MAX)
            g->fb.height = h = FB_AREA_MAX / w > 0 ? FB_AREA_MAX / w : 1;
        g->fb.stride = (w + 1) / 2 + (int)(extra % 4);
        if (flags & FB_SHORT_STRIDE)
            g->fb.stride = (w + 1) / 2 - 1;
        body = (size_t)g->fb.stride * (size_t)h + 1;
    }
    g->valid = fb_size_ok(&g->fb);
    g->total = FB_GUARD + body + FB_GUARD;
    g->mem = malloc(g->total);
    g->before = malloc(g->total);
    if (!g->mem || !g->before)
        return false;
    memset(g->mem, GUARD_BYTE, g->total);
    for (size_t i = FB_GUARD; i < FB_GUARD + body; i++)
        g->mem[i] = (uint8_t)(i * 13u + extra);
    memcpy(g->before, g->mem, g->total);
    g->fb.pixels = (flags & FB_NULL_PIXELS) ? NULL : g->mem + FB_GUARD;
    return true;
}

static void fb_free(guarded_fb *g)
{
    free(g->mem);
    free(g->before);
}

static int px_at(const uint8_t *base, const ray_fb *fb, int x, int y)
{
    uint8_t b = base[FB_GUARD + (size_t)y * (size_t)fb->stride + (size_t)x / 2];
    return x & 1 ? b >> 4 : b & 15;
}

/* Every byte the engine may not touch is as it was: the guards, the row
 * padding past (width + 1) / 2, the spare high nibble of an odd-width row,
 * and - for a refused call - everything. Inside the view, pixels outside
 * [x0, x1) x [y0, y1) must be unchanged too. */
static void fb_check(const guarded_fb *g, bool drew, int x0, int y0, int x1,
                     int y1)
{
    CHECK(memcmp(g->mem, g->before, FB_GUARD) == 0);
    CHECK(memcmp(g->mem + g->total - FB_GUARD, g->before + g->total - FB_GUARD,
                 FB_GUARD) == 0);
    if (!drew || !g->valid) {
        CHECK(memcmp(g->mem, g->before, g->total) == 0);
        return;
    }
    const ray_fb *fb = &g->fb;
    size_t used = (size_t)(fb->width + 1) / 2;
    for (int y = 0; y < fb->height; y++) {
        size_t row = FB_GUARD + (size_t)y * (size_t)fb->stride;
        CHECK(memcmp(g->mem + row + used, g->before + row + used,
                     (size_t)fb->stride - used) == 0);
        if (fb->width & 1)
            CHECK((g->mem[row + used - 1] >> 4) ==
                  (g->before[row + used - 1] >> 4));
        for (int x = 0; x < fb->width; x++) {
            if (x >= x0 && x < x1 && y >= y0 && y < y1)
                continue;
            CHECK(px_at(g->mem, fb, x, y) == px_at(g->before, fb, x, y));
        }
    }
    /* the byte after the last row, part of the body */
    size_t tail = FB_GUARD + (size_t)fb->stride * (size_t)fb->height;
    CHECK(g->mem[tail] == g->before[tail]);
}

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
    int w = arg_int(&r->in), h = arg_int(&r->in), count = arg_int(&r->in);
    unsigned fill = u8(&r->in);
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
        cells[i] = v >= 0 ? v : byte_cell(u8(&r->in));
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
    int w = arg_int(&r->in), h = arg_int(&r->in), rows = arg_int(&r->in);
    unsigned fill = u8(&r->in);
    unsigned damage = u8(&r->in); /* bit 0: one row short; bit 1: a bad char */
    unsigned where = u8(&r->in);
    bool size_ok = w >= 1 && w <= RAY_MAP_MAX && h >= 1 && h <= RAY_MAP_MAX;
    r->rows_made = size_ok && rows > 0 ? (rows < h ? rows : h) : 0;
    uint32_t seed = fill * 2246822519u;
    for (int y = 0; y < r->rows_made; y++) {
        int len = w;
        if ((damage & 1) && y == (int)(where % (unsigned)h))
            len = (int)(u8(&r->in) % (unsigned)w);
        /* exactly len bytes (at least 1 to have a pointer), not terminated */
        char *s = malloc((size_t)(len > 0 ? len : 1));
        for (int x = 0; x < len; x++) {
            int v = fill_cell(fill, &seed, x, y, w, h);
            if (v < 0)
                s[x] = (char)u8(&r->in);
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
    double x = arg_double(&r->in), y = arg_double(&r->in);
    double a = arg_double(&r->in);
    bool fov_given = u8(&r->in) & 1;
    double fov = arg_double(&r->in);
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
    double d = arg_double(&r->in);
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
    double fwd = arg_double(&r->in), strafe = arg_double(&r->in);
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
    double a = arg_double(&r->in);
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
    int x = arg_int(&r->in), y = arg_int(&r->in);
    double off = arg_double(&r->in);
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
    int x = arg_int(&r->in), y = arg_int(&r->in);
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
    int id = arg_int(&r->in), buf = arg_int(&r->in);
    double x = arg_double(&r->in), y = arg_double(&r->in);
    bool no_src = u8(&r->in) & 1;
    ray_sprite_src src = {image_get, &r->img, r->transparent};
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
    int w = arg_int(&r->in);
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
    int w = arg_int(&r->in), h = arg_int(&r->in);
    unsigned extra = u8(&r->in), flags = u8(&r->in);
    guarded_fb g;
    if (!fb_make(&g, w, h, extra, flags)) {
        fb_free(&g);
        return;
    }
    ray_sprite_src src = {image_get, &r->img, r->transparent};
    ray_status want = model_need_map(&r->m);
    if (want == RAY_OK && ((flags & FB_NULL) || (flags & FB_NULL_PIXELS)))
        want = RAY_ERR_NO_FRAMEBUFFER;
    if (want == RAY_OK && (!g.valid || g.fb.width > r->m.columns_cap))
        want = RAY_ERR_FB_SIZE;
    ray_status got = ray_render(&r->st, (flags & FB_NULL) ? NULL : &g.fb,
                                (flags & FB_NO_SPRITES) ? NULL : &src);
    CHECK(got == want);
    fb_check(&g, got == RAY_OK, 0, 0, g.fb.width, g.fb.height);
    if (got == RAY_OK)
        r->m.columns_used = g.fb.width;
    fb_free(&g);
    check_columns(r);
}

static void op_minimap(run *r)
{
    int w = arg_int(&r->in), h = arg_int(&r->in);
    unsigned extra = u8(&r->in), flags = u8(&r->in);
    int x = arg_int(&r->in), y = arg_int(&r->in), size = arg_int(&r->in);
    guarded_fb g;
    if (!fb_make(&g, w, h, extra, flags)) {
        fb_free(&g);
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
    fb_check(&g, got == RAY_OK, x0, y0, x1, y1);
    fb_free(&g);
}

static void op_define(run *r)
{
    int t = arg_int(&r->in), fg = arg_int(&r->in), bg = arg_int(&r->in);
    int pat = arg_int(&r->in), door = arg_int(&r->in);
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
    int t = arg_int(&r->in), field = arg_int(&r->in);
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
        a[i] = arg_int(&r->in);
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
    int x = arg_int(&r->in), y = arg_int(&r->in), v = arg_int(&r->in);
    ray_status want = model_check_cell(&r->m, x, y);
    if (want == RAY_OK && (v < 0 || v > RAY_WALL_TYPES))
        want = RAY_ERR_CELL_VALUE;
    CHECK(ray_cell_set(&r->st, x, y, v) == want);
    if (want == RAY_OK)
        r->m.cells[y * r->m.w + x] = (uint8_t)v;
}

static void op_cell_get(run *r)
{
    int x = arg_int(&r->in), y = arg_int(&r->in), v = -1;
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
    unsigned op = u8(&r->in) % OP_COUNT;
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
        int x = arg_int(&r->in), y = arg_int(&r->in);
        check_doors(r, x, y);
        break;
    }
    case OP_SPRITE_SET: op_sprite_set(r); break;
    case OP_SPRITE_REMOVE: {
        int id = arg_int(&r->in);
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
    case OP_SPRITE_GET: check_sprite(r, arg_int(&r->in)); break;
    case OP_CAST: op_cast(r); break;
    case OP_RESERVE: op_reserve(r); break;
    case OP_RENDER: op_render(r); break;
    case OP_COLUMN_GET: check_columns(r); break;
    case OP_MINIMAP: op_minimap(r); break;
    case OP_IMAGE: {
        int n = arg_int(&r->in), w = arg_int(&r->in), h = arg_int(&r->in);
        image_set(&r->img, n, w, h, u8(&r->in));
        break;
    }
    case OP_ALLOC_FAIL: r->mem.fail = u8(&r->in) & 1; break;
    case OP_TRANSPARENT: r->transparent = (int)(u8(&r->in) & 15); break;
    case OP_STATUS_TEXT: CHECK(ray_status_text((ray_status)arg_int(&r->in)) != NULL); break;
    default: break;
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
    ray_alloc hooks = {mem_alloc, mem_release, &r->mem};
    ray_init(&r->st, &hooks);
    model_close(&r->m);
    for (int n = 0; r->in.p < r->in.end && n < MAX_OPS; n++)
        step(r);
    if (r->m.has_map)
        check_map_in_engine(r);
    for (int id = 0; id < RAY_MAX_SPRITES; id++)
        check_sprite(r, id);
    op_shutdown(r);
    images_free(&r->img);
    return 0;
}
