/* The bare-metal scene runner: renders every pose of the compiled-in scenes
 * (scene_table.h) with the engine built for the RP2350's CPU type, counts
 * the instructions of each ray_render call with SysTick, checksums the
 * frames as raymite-scene does (FNV-1a) and writes each frame's bytes,
 * distances and wall types to out/SCENE/poseNN.{fb,dist,wall} on the host. */
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "raymite/ray.h"
#include "scene_run.h"
#include "scene_table.h"
#include "semihost.h"
#include "phases.h"
#include "systick.h"

/* The firmware figure of merit: 150 MHz at 1.3 cycles per instruction. */
#define CPU_HZ 150000000u
#define CPI_X10 13u

/* ---- output -------------------------------------------------------------- */

static char line[256];
static size_t line_len;

static void put(const char *s)
{
    while (*s && line_len < sizeof line - 1)
        line[line_len++] = *s++;
}

static void put_u64(uint64_t v)
{
    char buf[24];
    int n = 0;
    do {
        buf[n++] = (char)('0' + v % 10);
        v /= 10;
    } while (v);
    while (n && line_len < sizeof line - 1)
        line[line_len++] = buf[--n];
}

static void put_hex32(uint32_t v)
{
    for (int shift = 28; shift >= 0; shift -= 4)
        if (line_len < sizeof line - 1)
            line[line_len++] = "0123456789abcdef"[(v >> shift) & 15];
}

/* "q.ddd": v / div with three decimals. */
static void put_fixed3(uint64_t v, uint64_t div)
{
    uint64_t milli = (v * 1000 + div / 2) / div;
    put_u64(milli / 1000);
    put(".");
    char frac[4] = {(char)('0' + milli / 100 % 10), (char)('0' + milli / 10 % 10),
                    (char)('0' + milli % 10), 0};
    put(frac);
}

static void flush(void)
{
    line[line_len++] = '\n';
    line[line_len] = '\0';
    sh_write0(line);
    line_len = 0;
}

/* ---- memory: a bump arena, enough for the map and column memory ---------- */

static uint8_t arena[256 * 1024] __attribute__((aligned(8)));
static size_t arena_used;

static void *arena_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    size_t need = (bytes + 7) & ~(size_t)7;
    if (need > sizeof arena - arena_used)
        return NULL;
    void *p = arena + arena_used;
    arena_used += need;
    return p;
}

/* Blocks are reclaimed all at once between scenes (arena_used = 0). */
static void arena_release(void *ctx, void *block)
{
    (void)ctx;
    (void)block;
}

/* ---- calibration ---------------------------------------------------------- */

typedef struct calibration {
    uint64_t instr, ticks; /* instructions per tick = instr / ticks */
    uint32_t empty_ticks;  /* a measurement around nothing */
} calibration;

static uint32_t measure_spin(uint32_t n)
{
    bool wrapped;
    uint32_t t0 = systick_begin();
    systick_spin(n);
    return systick_elapsed(t0, &wrapped);
}

/* Two loop lengths, so the call and read overhead cancels out of the
 * ratio. */
static calibration calibrate(void)
{
    enum { SHORT = 100000, LONG = 1100000 };
    calibration c;
    uint32_t a = measure_spin(SHORT), b = measure_spin(LONG);
    c.instr = 2u * (uint64_t)(LONG - SHORT);
    c.ticks = b - a;
    bool wrapped;
    uint32_t t0 = systick_begin();
    c.empty_ticks = systick_elapsed(t0, &wrapped);
    put("calibration: loop of ");
    put_u64(c.instr);
    put(" instructions = ");
    put_u64(c.ticks);
    put(" SysTick ticks -> ");
    put_fixed3(c.instr, c.ticks ? c.ticks : 1);
    put(" instructions per tick; empty measurement = ");
    put_u64(c.empty_ticks);
    put(" ticks");
    flush();
    return c;
}

/* ---- frames --------------------------------------------------------------- */

/* Frame buffers for scenes up to 1 MB a frame (the benchmark's 320x240 is
 * 38,400 bytes); bigger scenes are refused, not overrun. */
#define FRAME_BYTES_MAX (1u << 20)
static uint8_t pixels[FRAME_BYTES_MAX];
static uint8_t dist_bytes[RAY_SCREEN_MAX * 4];
static uint8_t walls[RAY_SCREEN_MAX];

static int write_file(const char *name, int pose, const char *ext,
                      const void *bytes, size_t n)
{
    char path[96];
    size_t len = 0;
    const char *parts[3] = {"out/", name, "/pose"};
    for (int i = 0; i < 3; i++)
        for (const char *s = parts[i]; *s && len < sizeof path - 12; s++)
            path[len++] = *s;
    /* pose%02d, as the host tool names them */
    char digits[8];
    int nd = 0;
    do {
        digits[nd++] = (char)('0' + pose % 10);
        pose /= 10;
    } while (pose || nd < 2);
    while (nd)
        path[len++] = digits[--nd];
    path[len++] = '.';
    for (const char *s = ext; *s; s++)
        path[len++] = *s;
    path[len] = '\0';
    int h = sh_open_write(path);
    if (h < 0)
        return -1;
    int bad = sh_write(h, bytes, n);
    sh_close(h);
    return bad;
}

static int fail(const char *name, const char *what, ray_status s)
{
    put("runner: ");
    put(name);
    put(": ");
    put(what);
    if (s != RAY_OK) {
        put(": ");
        put(ray_status_text(s));
    }
    flush();
    return 1;
}

static int run_scene(const scene_entry *e, const calibration *cal)
{
    const scene *sc = &e->sc;
    size_t bytes = scene_frame_bytes(sc);
    if (bytes > sizeof pixels)
        return fail(e->name, "scene too large for the runner's buffers", RAY_OK);
    arena_used = 0;
    ray_alloc mem = {arena_alloc, arena_release, NULL};
    ray_state st;
    ray_init(&st, &mem);
    ray_sprite_src src;
    scene_sprite_source(sc, &src);
    const char *step;
    ray_status s = scene_load(sc, &st, &src, &step);
    if (s != RAY_OK)
        return fail(e->name, step, s);
    ray_fb fb = scene_frame_view(sc, pixels);
    uint32_t sum = SCENE_FNV_INIT;
    uint64_t instr_total = 0;
    phase_totals = (phase_ticks){0, 0, 0, 0};
    for (int p = 0; p < sc->pose_count; p++) {
        memset(pixels, 0, bytes);
        s = scene_pose_set(sc, p, &st);
        if (s != RAY_OK)
            return fail(e->name, "camera", s);
        bool wrapped;
        uint32_t t0 = systick_begin();
        s = ray_render(&st, &fb, &src);
        uint32_t ticks = systick_elapsed(t0, &wrapped);
        if (s != RAY_OK)
            return fail(e->name, "render", s);
        if (wrapped)
            return fail(e->name, "render longer than 2^24 SysTick ticks", RAY_OK);
        ticks = ticks > cal->empty_ticks ? ticks - cal->empty_ticks : 0;
        uint64_t instr = (ticks * cal->instr + cal->ticks / 2) / cal->ticks;
        instr_total += instr;
        for (int c = 0; c < sc->screen_w; c++) {
            float d = 0;
            int w = 0;
            ray_column_get(&st, c, &d, &w);
            uint32_t u;
            memcpy(&u, &d, sizeof u);
            for (int k = 0; k < 4; k++)
                dist_bytes[4 * c + k] = (uint8_t)(u >> (8 * k));
            walls[c] = (uint8_t)w;
        }
        sum = scene_fnv1a(sum, pixels, bytes);
        if (write_file(e->name, p, "fb", pixels, bytes) ||
            write_file(e->name, p, "dist", dist_bytes, (size_t)sc->screen_w * 4) ||
            write_file(e->name, p, "wall", walls, (size_t)sc->screen_w))
            return fail(e->name, "cannot write out/SCENE/poseNN.* on the host "
                                 "(does the folder exist?)", RAY_OK);
        put("pose scene=");
        put(e->name);
        put(" pose=");
        put_u64((uint64_t)p);
        put(" ticks=");
        put_u64(ticks);
        put(" instr=");
        put_u64(instr);
        flush();
    }
    ray_shutdown(&st);
    uint64_t frames = (uint64_t)sc->pose_count;
    uint64_t ipf = (instr_total + frames / 2) / frames;
    /* ns = instr * CPI / f = instr * 13 / 10 / 150e6 s */
    uint64_t ns = (ipf * CPI_X10 * 1000000000u / 10 + CPU_HZ / 2) / CPU_HZ;
    const uint64_t split[4] = {phase_totals.floor, phase_totals.cast,
                               phase_totals.walls, phase_totals.sprites};
    const char *const split_names[4] = {" floor=", " cast=", " walls=",
                                        " sprites="};
    put("phases scene=");
    put(e->name);
    for (int i = 0; i < 4; i++) {
        put(split_names[i]);
        put_u64((split[i] * cal->instr / cal->ticks + frames / 2) / frames);
    }
    flush();
    put("scene=");
    put(e->name);
    put(" cpu=m33 instr_per_frame=");
    put_u64(ipf);
    put(" ns_per_frame=");
    put_u64(ns);
    put(" checksum=");
    put_hex32(sum);
    flush();
    put("fps scene=");
    put(e->name);
    put(" fps_150mhz_cpi1.3=");
    put_fixed3(1000000000u, ns ? ns : 1);
    flush();
    return 0;
}

int main(void)
{
    systick_start();
    calibration cal = calibrate();
    if (cal.ticks == 0) {
        put("runner: SysTick does not count");
        flush();
        return 1;
    }
    int bad = 0;
    for (int i = 0; i < scene_table_count; i++)
        bad |= run_scene(&scene_table[i], &cal);
    return bad;
}
