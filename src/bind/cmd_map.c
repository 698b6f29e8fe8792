/* cmd_map.c - COLOUR MAP, MAP, MAP() and GETSCANLINE: the VGA and HDMI
 * editions' colour-map words (firmware Draw.c cmd_colourmap, cmd_map,
 * fun_map, fun_getscanline), argument forms and error texts. */
#include "bind_int.h"

#include <math.h>

/* The firmware's RGB121map: index -> the palette's 24-bit colour; and
 * the Colour Maximite's order of the same colours (CMM1map). */
static const uint8_t cmm1_order[16] = {0, 1, 6, 7, 8, 9, 14, 15, 2, 3, 4, 5, 10, 11, 12, 13};

/* A whole numeric array of one dimension (parsenumberarray's text). */
static bool num_array(bas_vm *vm, bas_args *a, int i, bas_array *arr)
{
    if (!bas_arg_array(a, i, arr) || arr->type == BAS_STRING)
        bind_fail(vm, "Argument % must be a numerical array", i + 1);
    if (arr->ndim != 1)
        bind_fail(vm, "Argument % must be a 1D numerical array", i + 1);
    return arr->type == BAS_INTEGER;
}

static int64_t elem(const bas_array *arr, size_t k)
{
    if (arr->type == BAS_INTEGER)
        return arr->ints[k];
    double f = arr->floats[k];
    if (!(f == f) || f > 9e18 || f < -9e18)
        return INT64_MIN; /* out of every range below */
    return (int64_t)f;    /* the firmware's (int) cast truncates */
}

/* COLOUR MAP in(), out() [, map()]: out(k) = the colour of code in(k),
 * from the 16-entry map() or the palette */
void bind_colour_map(bas_vm *vm, bas_args *a)
{
    int n = bas_arg_count(a);
    if (n != 2 && n != 3)
        bas_error(vm, "Argument count");
    int64_t map[16];
    for (int i = 0; i < 16; i++)
        map[i] = gfx_palette_nominal[i];
    bas_array in, out;
    num_array(vm, a, 0, &in);
    if (n == 3) {
        bas_array m;
        num_array(vm, a, 2, &m);
        if (m.count != 16)
            bas_error(vm, "Array size not 16 elements");
        for (int i = 0; i < 16; i++) {
            map[i] = elem(&m, (size_t)i);
            if (map[i] < 0 || map[i] > 0xFFFFFF)
                bas_error(vm, "Invalid colour");
        }
    }
    num_array(vm, a, 1, &out);
    if (out.count != in.count)
        bas_error(vm, "Array size mismatch %d, %d", (int)in.count, (int)out.count);
    for (size_t k = 0; k < in.count; k++) {
        int64_t c = elem(&in, k);
        /* [compat] a negative code reads outside the firmware's table */
        if (c >= 16 || c < 0)
            bas_error(vm, "Input range error on element %d", (int)k);
        if (out.type == BAS_INTEGER)
            out.ints[k] = map[c];
        else
            out.floats[k] = (double)map[c];
    }
}

/* MAP(n): the colour value that selects index n of the mode's palette */
static bas_value fun_map(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &((bind_ctx *)ud)->gfx;
    bas_arg_check(a, 1, 1);
    int64_t n = bas_arg_int(a, 0, 0, 255);
    if (gs->edition == GFX_ED_LCD)
        bas_error(vm, "Invalid on this display");
    if (gs->fmt == GFX_FMT_MONO || gs->fmt == GFX_FMT_555)
        bas_error(vm, "Invalid for Mode");
    if (gs->fmt == GFX_FMT_121) {
        if (n > 15)
            bas_error(vm, "Mode has 16 colours - 0 to 15");
        return bas_int((n & 8) << 20 | (n & 6) << 13 | (n & 1) << 7);
    }
    return bas_int((n & 0xE0) << 16 | (n & 0x1C) << 11 | (n & 3) << 6);
}

/* MAP RESET | MAXIMITE | SET | MAP(n) = rgb: on the VGA edition the
 * 16 codes of MODE 2 and 3 shown as other codes of the RGB121 palette
 * (MAP(n) = rgb picks RGB121(rgb) for code n, MAP SET shows it) */
static void cmd_map(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ud;
    gfx_state *gs = &b->gfx;
    if (gs->edition == GFX_ED_LCD)
        bas_error(vm, "Invalid on this display");
    if (gs->edition == GFX_ED_HDMI)
        bas_error(vm, "MAP on the HDMI edition is not supported yet");
    if (gs->fmt != GFX_FMT_121)
        bas_error(vm, "Invalid for this screen mode");
    if (bas_arg_word(a, "RESET")) {
        for (int i = 0; i < 16; i++)
            b->map_pending[i] = gfx_palette_nominal[i];
        gfx_map_set(gs, NULL);
        return;
    }
    if (bas_arg_word(a, "MAXIMITE")) {
        uint8_t m[16];
        for (int i = 0; i < 16; i++)
            b->map_pending[i] = gfx_palette_nominal[cmm1_order[i]], m[i] = cmm1_order[i];
        gfx_map_set(gs, m);
        return;
    }
    if (bas_arg_word(a, "SET")) {
        uint8_t m[16];
        for (int i = 0; i < 16; i++)
            m[i] = gfx_rgb121(b->map_pending[i]);
        gfx_map_set(gs, m);
        return;
    }
    if (bas_arg_split_at(a, "=") != 1 || bas_arg_count(a) != 2)
        bas_error(vm, "Invalid syntax");
    /* [compat] the firmware does not check n here and writes past its
     * 16-entry table */
    int n = (int)bas_arg_int(a, 0, 0, 15);
    b->map_pending[n] = (uint32_t)bas_arg_int(a, 1, 0, 0xFFFFFFF);
}

/* GETSCANLINE: the VGA line being sent now, 0 at the first visible line,
 * from the clock: 525 lines a 1/60 s frame at 640 x 480 (720 x 400: 449,
 * 800 x 600: 628, 848 x 480: 517, the VESA totals) */
static bas_value fun_getscanline(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a;
    bind_ctx *b = ud;
    gfx_state *gs = &b->gfx;
    if (gs->edition == GFX_ED_LCD)
        bas_error(vm, "Invalid on this display");
    int total = gs->res_h == 400 ? 449 : gs->res_h == 600 ? 628 : gs->res_w == 848 ? 517
                : gs->res_h == 480 ? 525 : gs->res_h + gs->res_h / 20;
    double ms = b->plat ? plat_now_ms(b->plat) : 0;
    double frame = 1000.0 / 60.0;
    double f = fmod(ms, frame) / frame;
    return bas_int((int64_t)(f * total) % total);
}

int bind_map_register(bind_ctx *b, bas_vm *vm)
{
    for (int i = 0; i < 16; i++)
        b->map_pending[i] = gfx_palette_nominal[i];
    return bas_add_command(vm, "MAP", cmd_map, b) ||
                   bas_add_function(vm, "MAP", fun_map, b, BAS_FN_BRACKETS) ||
                   bas_add_function(vm, "GETSCANLINE", fun_getscanline, b, BAS_FN_BARE)
               ? -1
               : 0;
}
