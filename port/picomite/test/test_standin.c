/* The firmware stand-in itself: error()'s format language, the comma
 * splitter's argv layout, checkstring, evaluate and its conversions, the
 * array parsers and the heap. The adapter's tests rest on these. */
#include "fixture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *fmt_text;

static void raise_fixed(void)
{
    error((char *)fmt_text, 42, (int64_t)-1234567890123LL, "str", 'Q', 2.5);
}

static void format_language_inserts_int_int64_string_char_double(void **state)
{
    (void)state;
    fmt_text = "i=% l=~ s=$ c=@ d=&!";
    assert_string_equal(standin_catch(raise_fixed),
                        "i=42 l=-1234567890123 s=str c=Q d=2.5!");
}

static void raise_sprite(void)
{
    error("Sprite buffer %d not loaded", 7);
}

static void printf_style_percent_d_leaves_a_stray_d(void **state)
{
    (void)state;
    assert_string_equal(standin_catch(raise_sprite), "Sprite buffer 7d not loaded");
}

static void raise_long(void)
{
    error("$$", "0123456789012345678901234567890123456789",
          "0123456789012345678901234567890123456789");
}

static void messages_are_cut_to_63_characters(void **state)
{
    (void)state;
    const char *m = standin_catch(raise_long);
    assert_int_equal(strlen(m), 63);
    assert_memory_equal(m, "01234567890123456789012345678901234567890123456789", 50);
}

static void nothing(void)
{
}

static void raise_hex_and_token(void)
{
    error("h=\\ t=$", (int64_t)0x1F, "ab\x81" "cd");
}

/* error() also prints an int64 in hex (\\) and stops the message at the
 * first byte >= 127 (core/MMBasic.c error: a token would start there). */
static void hex_is_printed_and_a_token_byte_ends_the_message(void **state)
{
    (void)state;
    const char *m = standin_catch(raise_hex_and_token);
    assert_string_equal(m, "h=1F t=ab");
}

static void catch_returns_null_when_nothing_is_raised(void **state)
{
    (void)state;
    assert_null(standin_catch(nothing));
}

static unsigned char *split_text;
static int split_argc;
static char split_out[8][64];

static void split7(void)
{
    unsigned char *p = split_text;
    getcsargs(&p, 7);
    split_argc = argc;
    for (int i = 0; i < argc; i++)
        snprintf(split_out[i], sizeof split_out[i], "%s", (char *)argv[i]);
}

static const char *split(const char *s)
{
    static unsigned char buf[256];
    snprintf((char *)buf, sizeof buf, "%s", s);
    split_text = buf;
    split_argc = -1;
    return standin_catch(split7);
}

static void getcsargs_puts_arguments_in_even_slots(void **state)
{
    (void)state;
    assert_null(split("  1 , \"a,b\" , f(2, 3)"));
    assert_int_equal(split_argc, 5);
    assert_string_equal(split_out[0], "1");
    assert_string_equal(split_out[1], ",");
    assert_string_equal(split_out[2], "\"a,b\"");
    assert_string_equal(split_out[3], ",");
    assert_string_equal(split_out[4], "f(2, 3)");
    assert_null(split("   "));
    assert_int_equal(split_argc, 0);
    assert_null(split("1,,3"));
    assert_int_equal(split_argc, 5);
    assert_string_equal(split_out[2], "");
    assert_string_equal(split_out[3], ",");
    /* spaces inside an argument stay, around it they go; ' ends the text */
    assert_null(split(" a b ,c ' d, e"));
    assert_int_equal(split_argc, 3);
    assert_string_equal(split_out[0], "a b");
    assert_string_equal(split_out[2], "c");
}

/* MakeCommaSeparatedArgs (core/MMBasic.c, rp2350): no empty argument is
 * made after a trailing comma or before a leading one, so argc is even. */
static void getcsargs_makes_no_empty_argument_at_either_end(void **state)
{
    (void)state;
    assert_null(split("x,"));
    assert_int_equal(split_argc, 2);
    assert_string_equal(split_out[0], "x");
    assert_string_equal(split_out[1], ",");
    assert_null(split(",x"));
    assert_int_equal(split_argc, 2);
    assert_string_equal(split_out[0], ",");
    assert_string_equal(split_out[1], "x");
    assert_null(split(","));
    assert_int_equal(split_argc, 1);
}

/* A slot beyond maxargs, or a quote left open, is the splitter's own
 * SyntaxError(); a bracket left open is getclosebracket's message. */
static void getcsargs_beyond_its_slots_is_invalid_syntax(void **state)
{
    (void)state;
    assert_null(split("1,2,3,4"));
    assert_int_equal(split_argc, 7);
    assert_string_equal(split("1,2,3,4,"), "Invalid syntax");
    assert_string_equal(split("1,2,3,4,5"), "Invalid syntax");
    assert_string_equal(split("1,\"ab"), "Invalid syntax");
    assert_string_equal(split("f(1,2"), "Expected closing bracket");
}

static void checkstring_matches_whole_keywords_without_case(void **state)
{
    (void)state;
    unsigned char text[] = "  colour 1, 2";
    unsigned char *p = checkstring(text, (unsigned char *)"COLOUR");
    assert_non_null(p);
    assert_string_equal((char *)p, "1, 2");
    unsigned char longer[] = "SPRITES";
    assert_null(checkstring(longer, (unsigned char *)"SPRITE"));
    unsigned char bare[] = "CLEAR";
    p = checkstring(bare, (unsigned char *)"CLEAR");
    assert_non_null(p);
    assert_string_equal((char *)p, "");
    unsigned char other[] = "COLOR 1";
    assert_null(checkstring(other, (unsigned char *)"COLOUR"));
}

static unsigned char eval_text[64];
static int eval_want;
static MMFLOAT eval_f;
static long long eval_i;
static unsigned char *eval_s;

static void eval_once(void)
{
    evaluate(eval_text, &eval_f, &eval_i, &eval_s, &eval_want, 0);
}

static const char *eval(const char *s, int want)
{
    snprintf((char *)eval_text, sizeof eval_text, "%s", s);
    eval_want = want;
    return standin_catch(eval_once);
}

static void evaluate_literals_signs_brackets_and_variables(void **state)
{
    (void)state;
    assert_null(eval("-12", T_NOTYPE));
    assert_int_equal(eval_want, T_INT);
    assert_int_equal(eval_i, -12);
    assert_null(eval(" (2.5e1) ", T_NOTYPE));
    assert_int_equal(eval_want, T_NBR);
    assert_true(eval_f == 25.0);
    assert_null(eval("\"Hi, there\"", T_NOTYPE));
    assert_int_equal(eval_want, T_STR);
    assert_int_equal(eval_s[0], 9);
    assert_memory_equal(eval_s + 1, "Hi, there", 9);
    standin_float_var("big!", INFINITY);
    standin_int_var("n%", 77);
    standin_str_var("s$", "V");
    assert_null(eval("-BIG!", T_NOTYPE));
    assert_true(isinf(eval_f) && eval_f < 0);
    /* asked for a float, an integer is converted into *fa but *ta reports
     * the type found (core/MMBasic.c evaluate: *ta = t) */
    assert_null(eval("n%", T_NBR));
    assert_int_equal(eval_want, T_INT);
    assert_true(eval_f == 77.0);
    assert_null(eval("s$", T_STR));
    assert_int_equal(eval_s[0], 1);
    assert_string_equal(eval("nope", T_NOTYPE), "NOPE is not declared");
    assert_string_equal(eval("1 2", T_NOTYPE), "Expression syntax");
    assert_string_equal(eval("", T_NOTYPE), "Invalid syntax");
    /* followed by ',' ')' or '\'' is the end of an expression */
    assert_null(eval("7 , 8", T_NOTYPE));
    assert_null(eval("7)", T_NOTYPE));
    assert_null(eval("7 ' note", T_NOTYPE));
    standin_reset();
}

static void evaluate_converts_or_rejects_the_requested_type(void **state)
{
    (void)state;
    assert_null(eval("2.5", T_INT));
    assert_int_equal(eval_i, 3);
    assert_null(eval("-2.5", T_INT));
    assert_int_equal(eval_i, -3);
    assert_string_equal(eval("\"a\"", T_NBR), "Expected a number");
    assert_string_equal(eval("1", T_STR), "Expected a string");
    assert_string_equal(eval("1e300", T_INT), "Number too large");
}

static void eval_noerror(void)
{
    evaluate(eval_text, &eval_f, &eval_i, &eval_s, &eval_want, E_NOERROR);
}

/* evaluate's last argument is a flags word: E_NOERROR only skips the check
 * of what follows the expression; type errors are raised all the same
 * (core/MMBasic.c evaluate). */
static void e_noerror_skips_only_the_end_check(void **state)
{
    (void)state;
    snprintf((char *)eval_text, sizeof eval_text, "1 2");
    eval_want = T_NOTYPE;
    assert_null(standin_catch(eval_noerror));
    assert_int_equal(eval_i, 1);
    snprintf((char *)eval_text, sizeof eval_text, "\"a\"");
    eval_want = T_NBR;
    assert_string_equal(standin_catch(eval_noerror), "Expected a number");
}

static unsigned char int_text[32];
static long long int_lo, int_hi, int_got;

static void getint_once(void)
{
    int_got = getint(int_text, int_lo, int_hi);
}

static void getint_raises_the_firmware_range_message(void **state)
{
    (void)state;
    snprintf((char *)int_text, sizeof int_text, "300");
    int_lo = 0;
    int_hi = 255;
    assert_string_equal(standin_catch(getint_once), "300 is invalid (valid is 0 to 255)");
    snprintf((char *)int_text, sizeof int_text, "-1");
    assert_string_equal(standin_catch(getint_once), "-1 is invalid (valid is 0 to 255)");
    snprintf((char *)int_text, sizeof int_text, "254.6");
    assert_null(standin_catch(getint_once));
    assert_int_equal(int_got, 255);
    /* the value and the bounds are int64 (~), not cut to int */
    snprintf((char *)int_text, sizeof int_text, "4294967297");
    assert_string_equal(standin_catch(getint_once),
                        "4294967297 is invalid (valid is 0 to 255)");
    snprintf((char *)int_text, sizeof int_text, "-9000000000");
    int_lo = -5000000000LL;
    int_hi = 5000000000LL;
    assert_string_equal(standin_catch(getint_once),
                        "-9000000000 is invalid (valid is -5000000000 to 5000000000)");
}

static unsigned char array_text[32];
static int array_count, array_stride, array_type;
static int64_t *array_ints;
static unsigned char *array_strs, array_length;

static void parse_int_array(void)
{
    int dims[8];
    findvar(array_text, V_FIND | V_EMPTY_OK | V_NOFIND_ERR);
    array_type = g_vartbl[g_VarIndex].type;
    array_count = parseintegerarray(array_text, &array_ints, 3, 1, dims, false,
                                    &array_stride);
}

static void parse_str_array(void)
{
    int dims[8];
    findvar(array_text, V_FIND | V_EMPTY_OK | V_NOFIND_ERR);
    array_type = g_vartbl[g_VarIndex].type;
    array_count = parsestringarray(array_text, &array_strs, 3, 1, dims, false,
                                   &array_length);
}

static void arrays_are_found_by_name_with_their_type_and_layout(void **state)
{
    (void)state;
    const int64_t ints[] = {5, 6, 7, 8};
    standin_int_array("Map%", ints, 4);
    const char *rows[] = {"ab", "", "xyz"};
    standin_str_array("rows$", rows, 3, 5);
    const double fl[] = {1.5, 2.5};
    standin_float_array("f!", fl, 2);

    snprintf((char *)array_text, sizeof array_text, "map%%()");
    assert_null(standin_catch(parse_int_array));
    assert_int_equal(array_type & T_INT, T_INT);
    assert_int_equal(array_count, 4);
    assert_int_equal(array_stride, 8); /* bytes: sizeof(int64_t) */
    assert_int_equal(array_ints[3], 8);

    snprintf((char *)array_text, sizeof array_text, "ROWS$( )");
    assert_null(standin_catch(parse_str_array));
    assert_int_equal(array_type & T_STR, T_STR);
    assert_int_equal(array_count, 3);
    assert_int_equal(array_length, 5);
    assert_int_equal(array_strs[2 * 6], 3);
    assert_memory_equal(array_strs + 2 * 6 + 1, "xyz", 3);

    snprintf((char *)array_text, sizeof array_text, "f!()");
    assert_string_equal(standin_catch(parse_int_array),
                        "Argument 3 must be an integer array");
    snprintf((char *)array_text, sizeof array_text, "gone%%()");
    assert_string_equal(standin_catch(parse_int_array), "Cannot find GONE");
    standin_int_var("k%", 1);
    snprintf((char *)array_text, sizeof array_text, "k%%()");
    assert_string_equal(standin_catch(parse_int_array), "Array dimensions");
    snprintf((char *)array_text, sizeof array_text, "k%%");
    assert_string_equal(standin_catch(parse_int_array), "Invalid syntax");
    snprintf((char *)array_text, sizeof array_text, "map%%");
    assert_string_equal(standin_catch(parse_int_array), "Array dimensions");
    const int64_t sq[6] = {0};
    standin_int_array_2d("sq%", sq, 2, 3);
    snprintf((char *)array_text, sizeof array_text, "sq%%()");
    assert_string_equal(standin_catch(parse_int_array),
                        "Argument 3 must be a 1D integer point array");
    snprintf((char *)array_text, sizeof array_text, "map%%()");
    assert_string_equal(standin_catch(parse_str_array),
                        "Argument 3 must be a string array");
    standin_reset();
}

/* A structure array's INTEGER member: element 0's member, the structure's
 * size as the stride in bytes, the array's element count
 * (core/MATHS.c parseintegerarray, STRUCTENABLED). */
static void struct_member_arrays_report_the_structure_size(void **state)
{
    (void)state;
    unsigned char *data = standin_struct_array("pts", 5, 24);
    standin_struct_member("pts", "x", T_NBR, 0);
    standin_struct_member("pts", "id", T_INT, 8);
    standin_struct_member("pts", "tag", T_STR, 16);
    snprintf((char *)array_text, sizeof array_text, "pts().id");
    assert_null(standin_catch(parse_int_array));
    assert_int_equal(array_type, T_STRUCT);
    assert_int_equal(g_StructMemberType, T_INT);
    assert_int_equal(array_stride, 24);
    assert_int_equal(array_count, 5);
    assert_ptr_equal(array_ints, data + 8);
    snprintf((char *)array_text, sizeof array_text, "pts().x");
    assert_string_equal(standin_catch(parse_int_array),
                        "Argument 3 must be an integer array");
    snprintf((char *)array_text, sizeof array_text, "pts()");
    assert_string_equal(standin_catch(parse_int_array),
                        "Argument 3 must be an integer array");
    snprintf((char *)array_text, sizeof array_text, "pts().tag");
    assert_string_equal(standin_catch(parse_str_array),
                        "Argument 3 must be a string array");
    standin_reset();
}

static void *got_block;
static int get_size;

static void get_block(void)
{
    got_block = GetMemory(get_size);
}

static void heap_zeroes_counts_and_enforces_its_cap(void **state)
{
    (void)state;
    get_size = 100;
    assert_null(standin_catch(get_block));
    unsigned char *b = got_block;
    for (int i = 0; i < 100; i++)
        assert_int_equal(b[i], 0);
    assert_int_equal(standin_heap_blocks(), 1);
    assert_int_equal(standin_heap_bytes(), 100);
    standin_heap_limit(150);
    get_size = 51;
    assert_string_equal(standin_catch(get_block), "Not enough Heap memory");
    get_size = 50;
    assert_null(standin_catch(get_block));
    FreeMemory(got_block);
    FreeMemory(b);
    assert_int_equal(standin_heap_blocks(), 0);
    standin_reset();
}

static void sprites_are_packed_continuously_across_rows(void **state)
{
    (void)state;
    const uint8_t px[] = {1, 2, 3, 4, 5, 6, 7, 8, 9}; /* 3 x 3 */
    standin_sprite_load(5, 3, 3, px);
    const unsigned char *d = (const unsigned char *)spritebuff[5]->spritebuffptr;
    assert_int_equal(spritebuff[5]->w, 3);
    assert_int_equal(spritebuff[5]->h, 3);
    assert_int_equal(d[0], 0x21);
    assert_int_equal(d[1], 0x43); /* pixel 3 = row 1, x 0 shares byte 1 */
    assert_int_equal(d[4], 0x09);
    standin_reset();
    assert_null(spritebuff[5]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(format_language_inserts_int_int64_string_char_double),
        cmocka_unit_test(printf_style_percent_d_leaves_a_stray_d),
        cmocka_unit_test(messages_are_cut_to_63_characters),
        cmocka_unit_test(hex_is_printed_and_a_token_byte_ends_the_message),
        cmocka_unit_test(catch_returns_null_when_nothing_is_raised),
        cmocka_unit_test(getcsargs_puts_arguments_in_even_slots),
        cmocka_unit_test(getcsargs_makes_no_empty_argument_at_either_end),
        cmocka_unit_test(getcsargs_beyond_its_slots_is_invalid_syntax),
        cmocka_unit_test(checkstring_matches_whole_keywords_without_case),
        cmocka_unit_test(evaluate_literals_signs_brackets_and_variables),
        cmocka_unit_test(evaluate_converts_or_rejects_the_requested_type),
        cmocka_unit_test(e_noerror_skips_only_the_end_check),
        cmocka_unit_test(getint_raises_the_firmware_range_message),
        cmocka_unit_test(arrays_are_found_by_name_with_their_type_and_layout),
        cmocka_unit_test(struct_member_arrays_report_the_structure_size),
        cmocka_unit_test(heap_zeroes_counts_and_enforces_its_cap),
        cmocka_unit_test(sprites_are_packed_continuously_across_rows),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
