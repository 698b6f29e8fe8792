/* The headless key script: items, names, holds, order, and the one-line
 * errors naming the bad item. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>

#include "keyscript.h"

static void script_of_the_brief_parses(void **state)
{
    (void)state;
    plat_key_script s;
    char err[128] = "";
    assert_int_equal(plat_key_script_parse("30:w 31:w*10 60:ESC", &s, err,
                                           sizeof err), 0);
    assert_int_equal(s.count, 3);
    assert_int_equal(s.events[0].tick, 30);
    assert_int_equal(s.events[0].code, 'w');
    assert_int_equal(s.events[0].hold, 1);
    assert_int_equal(s.events[1].tick, 31);
    assert_int_equal(s.events[1].hold, 10);
    assert_int_equal(s.events[2].code, 27);
    plat_key_script_free(&s);
    assert_null(s.events);
}

static void names_any_case_and_special_characters(void **state)
{
    (void)state;
    plat_key_script s;
    char err[128];
    assert_int_equal(plat_key_script_parse(
                         "0:enter 1:Space 2:TAB 3:backspace 4:UP 5:down "
                         "6:left 7:right 8:F1 9:f12 10:* 11:**3 12::  13:W "
                         "14:delete 15:home 16:End 17:pgup 18:PGDN 19:insert",
                         &s, err, sizeof err), 0);
    const int codes[20] = {13,  32,  9,   8,   128, 129, 130, 131, 145, 156,
                           '*', '*', ':', 'W', 127, 134, 135, 136, 137, 132};
    assert_int_equal(s.count, 20);
    for (int i = 0; i < 20; i++)
        assert_int_equal(s.events[i].code, codes[i]);
    assert_int_equal(s.events[11].hold, 3);
    plat_key_script_free(&s);
}

static void items_are_sorted_by_tick_keeping_script_order(void **state)
{
    (void)state;
    plat_key_script s;
    assert_int_equal(plat_key_script_parse("9:a 2:b 9:c 2:d\n0:e", &s, NULL, 0),
                     0);
    const char want[6] = "ebdac";
    for (int i = 0; i < 5; i++)
        assert_int_equal(s.events[i].code, want[i]);
    plat_key_script_free(&s);
    assert_int_equal(plat_key_script_parse("", &s, NULL, 0), 0);
    assert_int_equal(s.count, 0);
    assert_int_equal(plat_key_script_parse(NULL, &s, NULL, 0), 0);
    assert_int_equal(s.count, 0);
}

static void bad_items_are_named_in_one_line(void **state)
{
    (void)state;
    plat_key_script s;
    char err[128];
    const struct {
        const char *script, *msg;
    } cases[] = {
        {"30:w 31:xyz", "bad key script item '31:xyz': unknown key"},
        {"w", "bad key script item 'w': expected T:KEY"},
        {"x:w", "bad key script item 'x:w': T must be a number of ticks"},
        {"-1:w", "bad key script item '-1:w': T must be a number of ticks"},
        {"5:", "bad key script item '5:': missing key"},
        {"5:w*", "bad key script item '5:w*': *N must be a number of ticks"},
        {"5:w*0", "bad key script item '5:w*0': *N must be at least 1"},
        {"5:w*x", "bad key script item '5:w*x': *N must be a number of ticks"},
        {"5:F13", "bad key script item '5:F13': unknown key"},
        {"5:\x01", "bad key script item '5:\x01': unknown key"},
        {"99999999999:w",
         "bad key script item '99999999999:w': T must be a number of ticks"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        err[0] = 0;
        assert_int_equal(plat_key_script_parse(cases[i].script, &s, err,
                                               sizeof err), -1);
        assert_string_equal(err, cases[i].msg);
        assert_null(s.events);
    }
}

static void text_items_queue_each_character_unheld(void **state)
{
    (void)state;
    plat_key_script s;
    char err[128] = "";
    assert_int_equal(plat_key_script_parse("5:\"a b\\n\" 1:x 5:\"\\t\\e\\b\\\\\\\"\" 7:\"", &s,
                                           err, sizeof err), 0);
    /* 1:x, then a ' ' 'b' Enter TAB ESC BS '\\' '"' at tick 5, then the
     * quote key itself at 7 */
    const int codes[10] = {'x', 'a', ' ', 'b', 13, 9, 27, 8, '\\', '"'};
    assert_int_equal(s.count, 11);
    for (int i = 0; i < 10; i++)
        assert_int_equal(s.events[i].code, codes[i]);
    assert_int_equal(s.events[0].hold, 1);
    assert_int_equal(s.events[1].hold, 0);
    assert_int_equal(s.events[1].tick, 5);
    assert_int_equal(s.events[10].code, '"');
    assert_int_equal(s.events[10].hold, 1);
    plat_key_script_free(&s);
}

static void bad_text_items_are_named(void **state)
{
    (void)state;
    plat_key_script s;
    char err[160];
    assert_int_equal(plat_key_script_parse("1:\"abc", &s, err, sizeof err), -1);
    assert_non_null(strstr(err, "'1:\"abc'"));
    assert_int_equal(plat_key_script_parse("x:\"abc\"", &s, err, sizeof err), -1);
    assert_non_null(strstr(err, "T must be"));
    assert_int_equal(plat_key_script_parse("1:\"a\\qb\"", &s, err, sizeof err), -1);
    assert_non_null(strstr(err, "text must be"));
}

static void gamepad_items(void **state)
{
    (void)state;
    plat_key_script s;
    char err[128] = "";
    assert_int_equal(plat_key_script_parse("5:pad3.a*4 6:PAD1.LX=255 7:PAD4.off 8:w "
                                           "9:PAD2.Cross 9:PAD2.r=0 10:PAD2.ON",
                                           &s, err, sizeof err), 0);
    assert_int_equal(s.count, 7);
    assert_int_equal(s.events[0].pad, 3);
    assert_int_equal(s.events[0].pad_kind, PLAT_PAD_BUTTON);
    assert_int_equal(s.events[0].pad_what, 13); /* A: bit 13 */
    assert_int_equal(s.events[0].hold, 4);
    assert_int_equal(s.events[1].pad, 1);
    assert_int_equal(s.events[1].pad_kind, PLAT_PAD_AXIS);
    assert_int_equal(s.events[1].pad_what, 0);
    assert_int_equal(s.events[1].pad_value, 255);
    assert_int_equal(s.events[2].pad_kind, PLAT_PAD_OFF);
    assert_int_equal(s.events[3].pad, 0); /* a key again */
    assert_int_equal(s.events[3].code, 'w');
    assert_int_equal(s.events[4].pad_what, 13); /* CROSS = A */
    assert_int_equal(s.events[5].pad_what, 5);  /* R: the sixth axis */
    assert_int_equal(s.events[5].pad_value, 0);
    assert_int_equal(s.events[6].pad_kind, PLAT_PAD_ON);
    plat_key_script_free(&s);
    const char *bad[] = {"1:PAD0.A", "1:PAD5.A", "1:PAD3.Q", "1:PAD3.LX=256",
                         "1:PAD3.LX=", "1:PAD3.ZZ=4", "1:PAD3.A*0", "1:PAD3.A*x",
                         "1:PAD3."};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = 0;
        assert_int_equal(plat_key_script_parse(bad[i], &s, err, sizeof err), -1);
        assert_non_null(strstr(err, bad[i]));
        assert_null(s.events);
    }
}

static void mouse_items(void **state)
{
    (void)state;
    plat_key_script s;
    char err[128] = "";
    assert_int_equal(plat_key_script_parse("1:MOUSE.X=4095 2:mouse.y=0 3:MOUSE.W=-1000 "
                                           "3:MOUSE.W=+7 4:MOUSE.L*9 5:MOUSE.m",
                                           &s, err, sizeof err), 0);
    assert_int_equal(s.count, 6);
    for (int i = 0; i < 6; i++)
        assert_int_equal(s.events[i].pad, PLAT_EV_MOUSE);
    assert_int_equal(s.events[0].pad_kind, PLAT_PAD_AXIS);
    assert_int_equal(s.events[0].pad_what, 0);
    assert_int_equal(s.events[0].pad_value, 4095);
    assert_int_equal(s.events[1].pad_what, 1);
    assert_int_equal(s.events[2].pad_what, 2);
    assert_int_equal(s.events[2].pad_value, -1000);
    assert_int_equal(s.events[3].pad_value, 7);
    assert_int_equal(s.events[4].pad_kind, PLAT_PAD_BUTTON);
    assert_int_equal(s.events[4].pad_what, 0);
    assert_int_equal(s.events[4].hold, 9);
    assert_int_equal(s.events[5].pad_what, 2);
    plat_key_script_free(&s);
    const char *bad[] = {"1:MOUSE.X=4096", "1:MOUSE.X=-1", "1:MOUSE.W=1001", "1:MOUSE.W=",
                         "1:MOUSE.Z=1", "1:MOUSE.Q", "1:MOUSE.L*0", "1:MOUSE."};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = 0;
        assert_int_equal(plat_key_script_parse(bad[i], &s, err, sizeof err), -1);
        assert_non_null(strstr(err, bad[i]));
        assert_null(s.events);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(script_of_the_brief_parses),
        cmocka_unit_test(names_any_case_and_special_characters),
        cmocka_unit_test(items_are_sorted_by_tick_keeping_script_order),
        cmocka_unit_test(bad_items_are_named_in_one_line),
        cmocka_unit_test(text_items_queue_each_character_unheld),
        cmocka_unit_test(bad_text_items_are_named),
        cmocka_unit_test(gamepad_items),
        cmocka_unit_test(mouse_items),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
