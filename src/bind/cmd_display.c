/* cmd_display.c - the device's display: the edition and resolution chosen
 * at start (bind_configure_display: --edition, --resolution), MODE with
 * each edition's range, the HDMI build's RESOLUTION command, and
 * MM.DEVICE$ / MM.INFO(DEVICE) naming the edition (docs/gfx.md
 * "Editions"). */
#include "bind_int.h"

#include <string.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

static const char *device_name(const bind_ctx *b)
{
    switch (b->gfx.edition) {
    case GFX_ED_HDMI: return "PicoMiteHDMI";
    case GFX_ED_LCD: return "PicoMite";
    default: return "PicoMiteVGA";
    }
}

int bind_configure_display(bind_ctx *b, gfx_edition ed, int res_w, int res_h)
{
    return gfx_configure(&b->gfx, ed, res_w, res_h) == GFX_OK ? 0 : -1;
}

/* MODE n: 1..3 (VGA) or 1..5 (HDMI; MODE 4 only at 640x480 and 720x400,
 * else `Mode not available in this resolution`). An LCD panel has no
 * modes: the RP2350 firmware's MODE (graphics/SSD1963.c) is for the
 * buffered SSD1963 panels and says `Invalid Display` to every other. */
static void cmd_mode(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    if (gs->edition == GFX_ED_LCD)
        bas_error(vm, "Invalid Display");
    bas_arg_check(a, 1, 1);
    int n = (int)bas_arg_int(a, 0, GFX_MODE_MIN, gfx_mode_max(gs->edition));
    gfx_status st = gfx_mode(gs, n);
    if (st == GFX_ERR_MODE_RES)
        bas_error(vm, "Mode not available in this resolution");
    bind_gfx_check(vm, st);
}

/* RESOLUTION res [, speed] (HDMI build): a live switch, then MODE 1. res
 * is 640[x480], 720[x400], 800[x600], 848[x480], 800x480, 1024x600,
 * 1280[x720] or 1024[x768]; speed (640x480 only) 252000, 315000 or
 * 378000 kHz, which changes nothing here. The VGA and LCD builds have no
 * such command. */
static void cmd_resolution(bas_vm *vm, bas_args *a, void *ud)
{
    gfx_state *gs = &ctx(ud)->gfx;
    if (gs->edition != GFX_ED_HDMI)
        bas_error(vm, "Unknown command");
    int n = bas_arg_check(a, 1, 2);
    size_t len = 0;
    const char *t = bas_arg_text(a, 0, &len);
    static const struct {
        const char *name;
        int w, h;
    } res[] = {
        {"640", 640, 480},       {"640X480", 640, 480},   {"720", 720, 400},
        {"720X400", 720, 400},   {"800", 800, 600},       {"800X600", 800, 600},
        {"848", 848, 480},       {"848X480", 848, 480},   {"800X480", 800, 480},
        {"1024X600", 1024, 600}, {"1280", 1280, 720},     {"1280X720", 1280, 720},
        {"1024", 1024, 768},     {"1024X768", 1024, 768},
    };
    int w = 0, h = 0;
    for (size_t i = 0; i < sizeof res / sizeof res[0]; i++) {
        size_t k = strlen(res[i].name);
        if (k != len)
            continue;
        size_t j = 0;
        while (j < k && (t[j] == res[i].name[j] ||
                         (t[j] == 'x' && res[i].name[j] == 'X')))
            j++;
        if (j == k) {
            w = res[i].w;
            h = res[i].h;
            break;
        }
    }
    if (!w)
        bas_error(vm, "Invalid resolution");
    if (n == 2) {
        if (w != 640)
            bas_error(vm, "Invalid syntax");
        int64_t sp = bas_arg_int(a, 1, 252000, 378000);
        if (sp != 252000 && sp != 315000 && sp != 378000)
            bas_error(vm, "Invalid speed");
    }
    bind_gfx_check(vm, gfx_configure(gs, GFX_ED_HDMI, w, h));
}

static bas_value fun_device(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    const char *s = device_name(ctx(ud));
    return bas_string(s, strlen(s));
}

/* CAMERA (the HDMI build's OV7670 camera module on GPIO pins): a word of
 * the HDMI edition only, as RESOLUTION; there, it needs the module. */
static void cmd_camera(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a;
    if (ctx(ud)->gfx.edition != GFX_ED_HDMI)
        bas_error(vm, "Unknown command");
    bas_error(vm, "CAMERA needs PicoMite hardware (an OV7670 camera module)");
}

/* REFRESH (the non-VGA builds): writes the buffered screen of the
 * monochrome panels (N5110, SSD1306, ST7920) under OPTION AUTOREFRESH OFF.
 * The LCD editions here are colour panels the firmware draws on at once,
 * where its Display_Refresh returns without doing anything, and so does
 * REFRESH here (its arguments are not read, as the firmware's). The VGA
 * and HDMI builds have no such command. */
static void cmd_refresh(bas_vm *vm, bas_args *a, void *ud)
{
    (void)a;
    if (ctx(ud)->gfx.edition != GFX_ED_LCD)
        bas_error(vm, "Unknown command");
}

int bind_display_register(bind_ctx *b, bas_vm *vm)
{
    if (bas_add_command(vm, "MODE", cmd_mode, b) ||
        bas_add_command(vm, "RESOLUTION", cmd_resolution, b) ||
        bas_add_command(vm, "CAMERA", cmd_camera, b) ||
        bas_add_command(vm, "REFRESH", cmd_refresh, b) ||
        bas_add_function(vm, "MM.DEVICE$", fun_device, b, BAS_FN_BARE) ||
        bas_add_info(vm, "DEVICE", fun_device, b))
        return -1;
    return 0;
}
