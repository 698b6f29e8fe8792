/* test_api.c - the binding seen by an embedder: the firmware message
 * formatter, registering into a VM, RUN's fresh state and program end
 * closing the raycaster, sprites and framebuffers (also after an error),
 * a non-finite number reaching RAY through an extra function, and screen
 * PRINT drawing into the write target. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "bind.h"
#include "fwfmt.h"

typedef struct capture {
    char err[512];
    size_t nerr;
    bind_ctx *b;
} capture;

static void cap_err(void *ctx, const char *s, size_t n)
{
    capture *c = ctx;
    if (c->nerr + n < sizeof c->err) {
        memcpy(c->err + c->nerr, s, n);
        c->nerr += n;
        c->err[c->nerr] = 0;
    }
}

static void cap_out(void *ctx, const char *s, size_t n)
{
    capture *c = ctx;
    bind_print(c->b, s, n);
}

static bas_value fun_inf(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_float(INFINITY);
}

static bas_vm *vm_with_bind(capture *c, bind_ctx *b)
{
    memset(c, 0, sizeof *c);
    c->b = b;
    assert_int_equal(bind_init(b), 0);
    bas_host h;
    memset(&h, 0, sizeof h);
    h.ctx = c;
    h.err = cap_err;
    h.out = cap_out;
    bas_vm *vm = bas_new(&h);
    assert_non_null(vm);
    assert_int_equal(bind_register(b, vm), 0);
    assert_int_equal(bas_add_function(vm, "INF", fun_inf, NULL, BAS_FN_BARE), 0);
    return vm;
}

static bas_status run(bas_vm *vm, bind_ctx *b, const char *src)
{
    bas_status st = bas_load(vm, src, strlen(src), "test");
    if (st != BAS_OK)
        return st;
    bind_program_start(b);
    st = bas_run(vm);
    bind_program_end(b);
    return st;
}

static void fw_format_inserts_int_string_char(void **state)
{
    (void)state;
    char out[64];
    assert_int_equal(fw_format(out, sizeof out, "Cell %,% is $ @!", 3, -4, "odd", 'x'), 19);
    assert_string_equal(out, "Cell 3,-4 is odd x!");
    /* a printf-style %d is the number and a literal d, as on the device */
    fw_format(out, sizeof out, "Sprite buffer %d not loaded", 7);
    assert_string_equal(out, "Sprite buffer 7d not loaded");
    /* cut to the buffer, always terminated */
    assert_int_equal(fw_format(out, 6, "abc % def", 12345), 5);
    assert_string_equal(out, "abc 1");
    fw_format(out, sizeof out, "[$]", (const char *)NULL);
    assert_string_equal(out, "[]");
}

static void program_end_closes_ray_sprites_and_framebuffers(void **state)
{
    (void)state;
    capture c;
    bind_ctx b;
    bas_vm *vm = vm_with_bind(&c, &b);
    const char *prog = "MODE 2\nDIM INTEGER m%(3)\nRAY MAP 2, 2, m%()\n"
                       "DIM INTEGER p%(3)\nSPRITE LOADARRAY 4, 2, 2, p%()\n"
                       "FRAMEBUFFER CREATE\nFRAMEBUFFER WRITE F\n";
    assert_int_equal(run(vm, &b, prog), BAS_OK);
    assert_false(ray_is_open(&b.ray));
    ray_image img;
    assert_false(gfx_sprite_get(&b.sprites, 4, &img));
    assert_null(b.gfx.buf[GFX_BUF_F]);
    assert_int_equal(b.gfx.target, GFX_BUF_N);
    assert_int_equal(b.gfx.mode, 2); /* the mode stays, as on the device */
    bas_free(vm);
    bind_free(&b);
}

static void error_also_closes_and_the_next_run_starts_fresh(void **state)
{
    (void)state;
    capture c;
    bind_ctx b;
    bas_vm *vm = vm_with_bind(&c, &b);
    assert_int_equal(run(vm, &b, "RAY CAMERA 1, 1, 0\nSPRITE SET TRANSPARENT 5\nRAY MOVE 1\n"),
                     BAS_ERROR);
    assert_string_equal(c.err, "[3] RAY MOVE 1\nError : No map defined\n");
    assert_false(ray_is_open(&b.ray));
    assert_int_equal(b.sprites.transparent, 0);
    c.nerr = 0;
    assert_int_equal(run(vm, &b, "PRINT RAY(CAMX)\n"), BAS_ERROR);
    assert_string_equal(c.err, "[1] PRINT RAY(CAMX)\nError : Raycaster not initialised\n");
    bas_free(vm);
    bind_free(&b);
}

static void infinite_number_is_not_finite(void **state)
{
    (void)state;
    capture c;
    bind_ctx b;
    bas_vm *vm = vm_with_bind(&c, &b);
    assert_int_equal(run(vm, &b, "RAY TURN 5\n"), BAS_ERROR);
    c.nerr = 0;
    assert_int_equal(run(vm, &b, "DIM INTEGER m%(3)\nRAY MAP 2, 2, m%()\nRAY TURN INF\n"),
                     BAS_ERROR);
    assert_string_equal(c.err, "[3] RAY TURN INF\nError : Number is not finite\n");
    bas_free(vm);
    bind_free(&b);
}

static void print_draws_on_the_write_target(void **state)
{
    (void)state;
    capture c;
    bind_ctx b;
    bas_vm *vm = vm_with_bind(&c, &b);
    /* without a platform: no keys, and waits return at once */
    assert_int_equal(run(vm, &b, "MODE 2\nFRAMEBUFFER WAIT\nPRINT \"#\"\nIF INKEY$ <> \"\" THEN ERROR\n"),
                     BAS_OK);
    int lit = 0;
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 6; x++) {
            uint32_t rgb = 0;
            assert_int_equal(gfx_pixel_get(&b.gfx, x, y, &rgb), GFX_OK);
            lit += rgb == 0xFFFFFF;
        }
    assert_true(lit > 8);
    /* the newline returned the cursor to column 0 of the next row */
    assert_int_equal(b.gfx.cursor_x, 0);
    assert_int_equal(b.gfx.cursor_y, 8);
    bas_free(vm);
    bind_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fw_format_inserts_int_string_char),
        cmocka_unit_test(program_end_closes_ray_sprites_and_framebuffers),
        cmocka_unit_test(error_also_closes_and_the_next_run_starts_fresh),
        cmocka_unit_test(infinite_number_is_not_finite),
        cmocka_unit_test(print_draws_on_the_write_target),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
