/* bind.c - the bind context (engine, display, sprites, platform), program
 * start and end, the screen side of PRINT, and the argument helpers every
 * command family shares. The only place gfx statuses become messages. */
#include "bind_int.h"
#include "bind_flash.h"
#include "files_int.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "fwfmt.h"
#include "raymite/ray_messages.h"

static void *heap_alloc(void *ctx, size_t bytes)
{
    (void)ctx;
    return malloc(bytes);
}

static void heap_release(void *ctx, void *block)
{
    (void)ctx;
    free(block);
}

/* TILEMAP CLOSE, and its DATA scratch freed. */
static void tilemap_reset(bind_ctx *b)
{
    gfx_tilemaps_close(&b->tilemaps);
    free(b->tm_data);
    b->tm_data = NULL;
}

int bind_init(bind_ctx *b)
{
    memset(b, 0, sizeof *b);
    ray_alloc heap = {heap_alloc, heap_release, NULL};
    ray_init(&b->ray, &heap);
    gfx_sprites_init(&b->sprites, &heap);
    gfx_tilemaps_init(&b->tilemaps, &heap);
    gfx_3d_init(&b->d3, &heap);
    fs_init(&b->fs);
    if (gfx_init(&b->gfx, &heap) != GFX_OK)
        return -1;
    b->audio = au_new();
    if (!b->audio)
        return -1;
    return bind_set_program_path(b, "");
}

void bind_free(bind_ctx *b)
{
    ray_shutdown(&b->ray);
    gfx_sprites_reset(&b->sprites);
    tilemap_reset(b);
    gfx_3d_close_all(&b->d3);
    gfx_blits_reset(&b->blits);
    gfx_frame_close(&b->frame);
    bind_gui_free(b);
    bind_fonts_free(b); /* (bas_free never calls the font hook) */
    gfx_free(&b->gfx);
    au_free(b->audio);
    b->audio = NULL;
    free(b->base_dir);
    b->base_dir = NULL;
    free(b->prog_text);
    b->prog_text = NULL;
    bind_files_free(b);
    bind_flash_free(b);
    fs_free(&b->fs);
}

void bind_set_platform(bind_ctx *b, plat *p)
{
    b->plat = p;
    bind_audio_attach(b);
}

int bind_set_program_path(bind_ctx *b, const char *prog_path)
{
    const char *slash = strrchr(prog_path, '/');
    size_t n = slash ? (size_t)(slash - prog_path) + 1 : 0;
    char *dir = malloc(n + 1);
    if (!dir)
        return -1;
    memcpy(dir, prog_path, n);
    dir[n] = 0;
    free(b->base_dir);
    b->base_dir = dir;
    return 0;
}

int bind_register(bind_ctx *b, bas_vm *vm)
{
    b->vm = vm;
    if (bind_graphics_register(b, vm) || bind_framebuffer_register(b, vm) ||
        bind_shapes_register(b, vm) || bind_paint_register(b, vm) || bind_map_register(b, vm) ||
        bind_sprite_register(b, vm) || bind_blit_register(b, vm) ||
        bind_gamepad_register(b, vm) || bind_mouse_register(b, vm) ||
        bind_input_register(b, vm) ||
        bind_ps2_register(b, vm) ||
        bind_ray_register(b, vm) || bind_ray_fun_register(b, vm) ||
        bind_play_register(b, vm) || bind_files_register(b, vm) ||
        bind_image_register(b, vm) || bind_display_register(b, vm) ||
        bind_chain_register(b, vm) || bind_flash_register(b, vm) ||
        bind_library_register(b, vm) || bind_cmm2_register(b, vm) ||
        bind_tilemap_register(b, vm) || bind_draw3d_register(b, vm) ||
        bind_context_register(b, vm) || bind_frame_register(b, vm) ||
        bind_gui_register(b, vm) || bind_gui_fun_register(b, vm) ||
        bind_fonts_register(b, vm))
        return -1;
    return 0;
}

/* The mixer's change under the platform's audio lock. */
static void audio_reset(bind_ctx *b, bool all)
{
    if (!b->audio)
        return;
    if (b->plat)
        plat_audio_lock(b->plat);
    if (all)
        au_reset(b->audio);
    else
        au_stop(b->audio);
    if (b->plat)
        plat_audio_unlock(b->plat);
    b->play_irq = 0;
}

void bind_program_start(bind_ctx *b)
{
    audio_reset(b, true);
    gfx_sprites_reset(&b->sprites);
    tilemap_reset(b);
    gfx_3d_close_all(&b->d3); /* objects and cameras go at every RUN */
    gfx_blits_reset(&b->blits);
    gfx_frame_close(&b->frame);
    b->spr_irq = b->spr_st_irq = 0;
    memset(b->pad_irq, 0, sizeof b->pad_irq);
    bind_mouse_reset(b);
    bind_gui_start(b);
    ray_shutdown(&b->ray);
}

/* What the firmware's CloseAllFiles closes of the display's state. */
static void close_display_state(bind_ctx *b)
{
    gfx_fb_close_all(&b->gfx);
    gfx_sprites_reset(&b->sprites);
    tilemap_reset(b);
    gfx_3d_close_all(&b->d3);
    gfx_frame_close(&b->frame);
    gfx_blits_reset(&b->blits);
}

void bind_program_end(bind_ctx *b)
{
    bind_program_stopped(b);
    close_display_state(b);
    ray_shutdown(&b->ray);
}

void bind_program_stopped(bind_ctx *b)
{
    bind_files_close_all(b); /* nothing a program wrote is lost */
    audio_reset(b, false); /* the sound stops with the program */
    b->merge_on = false;   /* a continuous MERGE stops too */
    /* the framebuffers, sprites, tile maps, 3D objects and blit buffers
     * stay, as the firmware's error and break keep them (only END, RUN,
     * NEW and LOAD close them: CloseAllFiles), so CONTINUE goes on
     * drawing; the prompt writes to the screen again */
    gfx_fb_write(&b->gfx, GFX_BUF_N);
}


void bind_print(bind_ctx *b, const char *text, size_t len)
{
    /* The interpreter ends lines with "\n" alone; the screen console, like
     * the firmware's, needs the carriage return to get back to column 0. */
    size_t start = 0;
    for (size_t i = 0; i < len; i++) {
        if (text[i] != '\n')
            continue;
        if (i > start)
            gfx_print(&b->gfx, text + start, i - start);
        gfx_print(&b->gfx, "\r\n", 2);
        start = i + 1;
    }
    if (len > start)
        gfx_print(&b->gfx, text + start, len - start);
}

void bind_print_mode(bind_ctx *b, int mode)
{
    gfx_print_mode(&b->gfx, mode);
}

void bind_print_at(bind_ctx *b, int x_px, int y_px)
{
    if (y_px == BAS_AT_KEEP_Y)
        y_px = b->gfx.cursor_y;
    gfx_print_at(&b->gfx, x_px, y_px);
}

plat_stop bind_check_stop(bind_ctx *b)
{
    if (!b->plat)
        return PLAT_RUNNING;
    bind_play_poll(b);
    bind_pad_poll(b);
    bind_merge_poll(b);
    bind_mouse_poll(b);
    bind_ps2_poll(b);
    bind_gui_poll(b);
    if (b->vm)
        plat_set_break_key(b->plat, bas_break_key(b->vm)); /* OPTION BREAK */
    plat_stop s = plat_stop_reason(b->plat);
    if (s != PLAT_RUNNING && b->vm)
        bas_break(b->vm);
    return s;
}

void bind_check_break(bind_ctx *b)
{
    if (b->plat && b->vm && plat_stop_reason(b->plat) == PLAT_STOP_BREAK)
        bas_break(b->vm);
}

void bind_presented(bind_ctx *b)
{
    if (!b->plat)
        return;
    plat_copy_to_n(b->plat);
    bind_check_break(b);
}

/* ---- errors ---------------------------------------------------------------- */
_Noreturn void bind_fail(bas_vm *vm, const char *fwfmt, ...)
{
    char msg[128];
    va_list ap;
    va_start(ap, fwfmt);
    fw_vformat(msg, sizeof msg, fwfmt, ap);
    va_end(ap);
    bas_error(vm, "%s", msg);
}

void bind_gfx_check(bas_vm *vm, gfx_status s)
{
    switch (s) {
    case GFX_OK:
        return;
    case GFX_ERR_NO_MEMORY:
        bas_error(vm, "Not enough memory");
    case GFX_ERR_BAD_BUFFER:
    case GFX_ERR_SPR_SYNTAX:
        bas_error(vm, "Invalid syntax");
    case GFX_ERR_FB_EXISTS:
        bas_error(vm, "Framebuffer already exists");
    case GFX_ERR_FB2_EXISTS:
        bas_error(vm, "Framebuffer 2 already exists");
    case GFX_ERR_NO_F:
        bas_error(vm, "Frame buffer not created");
    case GFX_ERR_NO_L:
        bas_error(vm, "Layer not created");
    case GFX_ERR_NO_T:
        bas_error(vm, "Layer 2 not created");
    case GFX_ERR_NO_2:
        bas_error(vm, "Frame 2 not created");
    case GFX_ERR_SAME_BUFFER:
        bas_error(vm, "Buffer not created");
    case GFX_ERR_JUSTIFY:
        bas_error(vm, "Justification");
    case GFX_ERR_MONO:
        bas_error(vm, "%s", RAY_MSG_MODE);
    case GFX_ERR_SPRITE_IN_USE:
        bas_error(vm, "Buffer already in use");
    case GFX_ERR_SPRITE_NOT_IN_USE:
        bas_error(vm, "Buffer not in use");
    case GFX_ERR_SPRITE_MAX:
        bas_error(vm, "Maximum of 64 sprites");
    case GFX_ERR_FILE_NOT_FOUND:
        bas_error(vm, "File not found");
    case GFX_ERR_FILE_READ:
        bas_error(vm, "File error");
    default:
        /* Range statuses: the arguments were checked before the call, so
         * what is left is gfx refusing something the checks let through. */
        bas_error(vm, "%s", gfx_status_text(s));
    }
}

/* ---- arguments -------------------------------------------------------------- */
int bind_arg_coord(bas_args *a, int i)
{
    return bind_coord_clip(bas_arg_int(a, i, INT64_MIN, INT64_MAX));
}

int bind_coord_clip(int64_t v)
{
    return v > BIND_COORD_MAX ? BIND_COORD_MAX
           : v < -BIND_COORD_MAX ? -BIND_COORD_MAX
                                 : (int)v;
}

int64_t bind_arg_int_or(bas_args *a, int i, int64_t lo, int64_t hi,
                        int64_t dflt)
{
    if (!bas_arg_present(a, i))
        return dflt;
    return bas_arg_int(a, i, lo, hi);
}

int32_t bind_arg_colour(bas_args *a, int i, int64_t lo, int64_t hi,
                        int32_t dflt)
{
    return (int32_t)bind_arg_int_or(a, i, lo, hi, dflt);
}

gfx_buf bind_arg_buffer(bas_vm *vm, bas_args *a, int i, bool *from_string)
{
    size_t len = 0;
    const char *s = bas_arg_text(a, i, &len);
    bool literal = len == 1 && (bas_arg_is_word(a, i) || s[0] == '2');
    if (!literal)
        s = bas_arg_str(a, i, &len);
    if (from_string)
        *from_string = !literal;
    gfx_buf which = GFX_BUF_N;
    if (len != 1 || gfx_buf_from_char(s[0], &which) != GFX_OK)
        bas_error(vm, "Invalid syntax");
    return which;
}
