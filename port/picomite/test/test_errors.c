/* Every error text of docs/ray-commands.md through cmd_ray()/fun_ray(), as
 * the firmware's error() renders it, in the documented order of checks;
 * and that a rejected command changes nothing. */
#include "fixture.h"

#include <math.h>
#include <string.h>

enum setup { CLOSED, NOMAP, MAPPED, NOFB, RENDERED };

typedef struct error_case {
    enum setup setup;
    int fun; /* 0: RAY <text>, 1: RAY(<text>) */
    const char *text;
    const char *expected;
} error_case;

static const char *const room_rows[] = {"1111", "1001", "1G21", "1111"};

/* Arrays and variables every case may name, then the setup's state. */
static void prepare(enum setup s)
{
    standin_float_var("inf!", INFINITY);
    standin_float_var("ninf!", -INFINITY);
    standin_float_var("nan!", NAN);
    standin_str_var("s$", "x");
    standin_str_array("r$", room_rows, 4, 4);
    int64_t cells[16] = {0};
    standin_int_array("short%", cells, 15);
    cells[5] = 32;
    standin_int_array("bad%", cells, 16);
    cells[5] = 0;
    cells[0] = -1;
    standin_int_array("neg%", cells, 16);
    cells[0] = 0;
    cells[3] = (int64_t)1 << 40;
    standin_int_array("big%", cells, 16);
    /* structure arrays of 16 bytes, the INTEGER member at byte 8 */
    standin_struct_array("sl", 8, 16);
    standin_struct_member("sl", "c", T_INT, 8);
    unsigned char *sl2 = standin_struct_array("sl2", 9, 16);
    standin_struct_member("sl2", "c", T_INT, 8);
    int64_t forty = 40; /* element 4's member */
    memcpy(sl2 + 4 * 16 + 8, &forty, sizeof forty);
    const double f[16] = {0};
    standin_float_array("f!", f, 16);
    int64_t sq[16] = {0};
    standin_int_array_2d("sq%", sq, 4, 4);
    standin_int_var("k%", 1);
    const char *wz[] = {"1111", "10W1", "1001", "1111"};
    standin_str_array("wz$", wz, 4, 4);
    const char *lz[] = {"1111", "1001", "1z01", "1111"};
    standin_str_array("lz$", lz, 4, 4);
    const char *hash[] = {"#111", "1111"};
    standin_str_array("hash$", hash, 2, 4);
    if (s == CLOSED)
        return;
    CMD_OK("CAMERA 1.5, 1.5, 0");
    if (s == NOMAP)
        return;
    CMD_OK("MAP 4, 4, r$()");
    if (s == NOFB) {
        standin_display_none(320, 240);
        return;
    }
    standin_display(320, 240);
    if (s == RENDERED)
        CMD_OK("RENDER");
}

static void run_cases(const error_case *cases, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        const error_case *c = &cases[i];
        ray_close();
        standin_reset();
        prepare(c->setup);
        if (c->fun)
            FUN_FAILS(c->expected, "%s", c->text);
        else
            CMD_FAILS(c->expected, "%s", c->text);
    }
}

#define RUN(cases) run_cases(cases, sizeof cases / sizeof cases[0])

static void unknown_keywords_are_syntax_errors(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "", "Invalid syntax"},
        {CLOSED, 0, "FOO 1", "Invalid syntax"},
        {MAPPED, 0, "MAPS 1, 1, r$()", "Invalid syntax"},
        {MAPPED, 0, "RENDERING", "Invalid syntax"},
        {CLOSED, 1, "FOO", "Invalid syntax"},
        {MAPPED, 1, "", "Invalid syntax"},
    };
    RUN(cases);
}

static void wrong_argument_counts_come_before_everything_else(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "MAP 4, 4", "Argument count"},
        {CLOSED, 0, "MAP 4, 4, r$(), 1", "Argument count"},
        {CLOSED, 0, "CAMERA 1, 2", "Argument count"},
        {CLOSED, 0, "CAMERA 1, 2, 3, 4, 5", "Argument count"},
        /* two too many: argv is full, the splitter raises (MMBasic.c
         * MakeCommaSeparatedArgs calls SyntaxError) */
        {CLOSED, 0, "CAMERA 1, 2, 3, 4, 5, 6", "Invalid syntax"},
        {CLOSED, 0, "TURN 1, 2, 3", "Invalid syntax"},
        {CLOSED, 0, "RENDER 1, 2", "Invalid syntax"},
        /* the splitter makes no empty argument for a trailing or leading
         * comma (argc is even); the adapter counts one, as the desktop does */
        {CLOSED, 0, "TURN 5,", "Argument count"},
        {CLOSED, 0, "TURN ,5", "Argument count"},
        {CLOSED, 0, "CAMERA ,2, 3", "Argument count"},
        {CLOSED, 0, "CAMERA 1,, 3", "Argument count"},
        {CLOSED, 0, "CAMERA 1, 2,", "Argument count"},
        {CLOSED, 0, "COLOUR 1, 2, 3, 4, 5,", "Argument count"},
        {CLOSED, 0, "MAP 4, 4, r$(),", "Argument count"},
        {CLOSED, 0, "RENDER ,", "Argument count"},
        {CLOSED, 1, "DIST 1,", "Argument count"},
        {CLOSED, 0, "COLOUR 1", "Argument count"},
        {CLOSED, 0, "COLOUR 1, 2, 3", "Argument count"},
        {CLOSED, 0, "COLOUR 1, 2, 3, 4", "Argument count"},
        {CLOSED, 0, "COLOUR 1, 2, 3, 4, 5", "Argument count"},
        {CLOSED, 0, "COLOUR 1, 2, 3, 4, 5, 6, 7", "Argument count"},
        {CLOSED, 0, "COLOR 1, 2, 3", "Argument count"},
        {CLOSED, 0, "DEFINE 1, 2, 3", "Argument count"},
        {CLOSED, 0, "DEFINE 1, 2, 3, 4, 5, 6", "Argument count"},
        {CLOSED, 0, "CELL 1, 1", "Argument count"},
        {CLOSED, 0, "CELL 1, 1, 1, 1", "Argument count"},
        {CLOSED, 0, "MOVE", "Argument count"},
        {CLOSED, 0, "MOVE 1, 2, 3", "Argument count"},
        {CLOSED, 0, "TURN", "Argument count"},
        {CLOSED, 0, "TURN 1, 2", "Argument count"},
        {CLOSED, 0, "CAST", "Argument count"},
        {CLOSED, 0, "CAST 1, 2", "Argument count"},
        {CLOSED, 0, "SPRITE 1, 1, 1", "Argument count"},
        {CLOSED, 0, "SPRITE 1, 1, 1, 1, 1", "Argument count"},
        {CLOSED, 0, "SPRITE REMOVE", "Argument count"},
        {CLOSED, 0, "SPRITE REMOVE 1, 2", "Argument count"},
        {CLOSED, 0, "SPRITE CLEAR 1", "Argument count"},
        {CLOSED, 0, "DOOR 1, 1", "Argument count"},
        {CLOSED, 0, "DOOR 1, 1, 1, 1", "Argument count"},
        {CLOSED, 0, "DOOR CLOSE 1", "Argument count"},
        {CLOSED, 0, "DOOR CLOSE 1, 1, 1", "Argument count"},
        {CLOSED, 0, "DOOR CLEAR 1", "Argument count"},
        {CLOSED, 0, "MINIMAP 1, 1", "Argument count"},
        {CLOSED, 0, "MINIMAP 1, 1, 1, 1", "Argument count"},
        {CLOSED, 0, "RENDER 1", "Argument count"},
        {CLOSED, 0, "CLOSE 1", "Argument count"},
        {CLOSED, 1, "MAPW 1", "Argument count"},
        {CLOSED, 1, "MAPH 1", "Argument count"},
        {CLOSED, 1, "CAMX 1", "Argument count"},
        {CLOSED, 1, "CAMY 1", "Argument count"},
        {CLOSED, 1, "CAMA 1", "Argument count"},
        {CLOSED, 1, "DIST", "Argument count"},
        {CLOSED, 1, "DIST 1, 2", "Argument count"},
        {CLOSED, 1, "WALL", "Argument count"},
        {CLOSED, 1, "CELL 1", "Argument count"},
        {CLOSED, 1, "CELL 1, 2, 3", "Argument count"},
        {CLOSED, 1, "DOOR 1", "Argument count"},
        {CLOSED, 1, "CASTDIST 1", "Argument count"},
        {CLOSED, 1, "CASTWALL 1", "Argument count"},
        {CLOSED, 1, "CASTSIDE 1", "Argument count"},
        {CLOSED, 1, "CASTX 1", "Argument count"},
        {CLOSED, 1, "CASTY 1", "Argument count"},
        {CLOSED, 1, "SPRITES 1", "Argument count"},
        {CLOSED, 1, "SPRITEX", "Argument count"},
        {CLOSED, 1, "SPRITEY 1, 2", "Argument count"},
        {CLOSED, 1, "DEFINE 1", "Argument count"},
        {CLOSED, 1, "DEFINE 1, 2, 3", "Argument count"},
    };
    RUN(cases);
}

static void commands_that_need_a_state_say_not_initialised(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "CELL 99, 99, 99", "Raycaster not initialised"},
        {CLOSED, 0, "MOVE 1", "Raycaster not initialised"},
        {CLOSED, 0, "TURN 1", "Raycaster not initialised"},
        {CLOSED, 0, "CAST 1", "Raycaster not initialised"},
        {CLOSED, 0, "SPRITE REMOVE 99", "Raycaster not initialised"},
        {CLOSED, 0, "SPRITE CLEAR", "Raycaster not initialised"},
        {CLOSED, 0, "DOOR 0, 0, 0", "Raycaster not initialised"},
        {CLOSED, 0, "DOOR CLOSE 0, 0", "Raycaster not initialised"},
        {CLOSED, 0, "DOOR CLEAR", "Raycaster not initialised"},
        {CLOSED, 0, "MINIMAP 0, 0, 4", "Raycaster not initialised"},
        {CLOSED, 0, "RENDER", "Raycaster not initialised"},
        {CLOSED, 1, "MAPW", "Raycaster not initialised"},
        {CLOSED, 1, "MAPH", "Raycaster not initialised"},
        {CLOSED, 1, "CAMX", "Raycaster not initialised"},
        {CLOSED, 1, "CAMY", "Raycaster not initialised"},
        {CLOSED, 1, "CAMA", "Raycaster not initialised"},
        {CLOSED, 1, "DIST 0", "Raycaster not initialised"},
        {CLOSED, 1, "WALL 0", "Raycaster not initialised"},
        {CLOSED, 1, "CELL 0, 0", "Raycaster not initialised"},
        {CLOSED, 1, "DOOR 0, 0", "Raycaster not initialised"},
        {CLOSED, 1, "CASTDIST", "Raycaster not initialised"},
        {CLOSED, 1, "CASTWALL", "Raycaster not initialised"},
        {CLOSED, 1, "CASTSIDE", "Raycaster not initialised"},
        {CLOSED, 1, "CASTX", "Raycaster not initialised"},
        {CLOSED, 1, "CASTY", "Raycaster not initialised"},
        {CLOSED, 1, "SPRITES", "Raycaster not initialised"},
        {CLOSED, 1, "SPRITEX 99", "Raycaster not initialised"},
        {CLOSED, 1, "SPRITEY 0", "Raycaster not initialised"},
        {CLOSED, 1, "DEFINE 1, 0", "Raycaster not initialised"},
    };
    RUN(cases);
}

static void commands_that_need_a_map_say_no_map_defined(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {NOMAP, 0, "CELL 99, 0, 0", "No map defined"},
        {NOMAP, 0, "MOVE 1", "No map defined"},
        {NOMAP, 0, "TURN 1", "No map defined"},
        {NOMAP, 0, "CAST 1", "No map defined"},
        {NOMAP, 0, "DOOR 0, 0, 0", "No map defined"},
        {NOMAP, 0, "DOOR CLOSE 0, 0", "No map defined"},
        {NOMAP, 0, "MINIMAP 999, 0, 4", "No map defined"},
        {NOMAP, 0, "RENDER", "No map defined"},
        {NOMAP, 1, "MAPW", "No map defined"},
        {NOMAP, 1, "MAPH", "No map defined"},
        {NOMAP, 1, "CELL 0, 0", "No map defined"},
        {NOMAP, 1, "DOOR 0, 0", "No map defined"},
    };
    RUN(cases);
}

static void state_only_commands_work_without_a_map(void **state)
{
    (void)state;
    prepare(NOMAP);
    CMD_OK("SPRITE CLEAR");
    CMD_OK("SPRITE REMOVE 31");
    CMD_OK("DOOR CLEAR");
    CMD_OK("COLOUR 1, 2");
    CMD_OK("DEFINE 1, 2, 3, 4");
    assert_int_equal(FUN_INT("SPRITES"), 0);
    assert_int_equal(FUN_INT("CASTWALL"), 0);
    FUN_FAILS("No columns: use RAY RENDER first", "DIST 0");
}

static void integers_outside_their_range_give_the_firmware_message(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "MAP 0, 4, r$()", "0 is invalid (valid is 1 to 256)"},
        {CLOSED, 0, "MAP 4, 257, r$()", "257 is invalid (valid is 1 to 256)"},
        /* getint prints the int64 value (~), not an int cut from it */
        {CLOSED, 0, "MAP 4294967297, 4, r$()", "4294967297 is invalid (valid is 1 to 256)"},
        {MAPPED, 0, "CELL -5000000000, 0, 1", "-5000000000 is invalid (valid is 0 to 3)"},
        {MAPPED, 0, "CELL 4, 0, 1", "4 is invalid (valid is 0 to 3)"},
        {MAPPED, 0, "CELL 0, -1, 1", "-1 is invalid (valid is 0 to 3)"},
        {MAPPED, 0, "CELL 0, 0, 32", "32 is invalid (valid is 0 to 31)"},
        {MAPPED, 0, "CELL 0, 0, -1", "-1 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "COLOUR 16, 0", "16 is invalid (valid is 0 to 15)"},
        {CLOSED, 0, "COLOR 0, -1", "-1 is invalid (valid is 0 to 15)"},
        {CLOSED, 0, "COLOUR 0, 0, 16, 0, 0, 0", "16 is invalid (valid is 0 to 15)"},
        {CLOSED, 0, "COLOUR 0, 0, 0, 16, 0, 0", "16 is invalid (valid is 0 to 15)"},
        {CLOSED, 0, "COLOUR 0, 0, 0, 0, 32, 0", "32 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "COLOUR 0, 0, 0, 0, 0, 32", "32 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "COLOUR 15.5, 0", "16 is invalid (valid is 0 to 15)"},
        {CLOSED, 0, "DEFINE 0, 1, 1, 1", "0 is invalid (valid is 1 to 31)"},
        {CLOSED, 0, "DEFINE 32, 1, 1, 1", "32 is invalid (valid is 1 to 31)"},
        {CLOSED, 0, "DEFINE 31.5, 1, 1, 1", "32 is invalid (valid is 1 to 31)"},
        {CLOSED, 0, "DEFINE 0.4, 1, 1, 1", "0 is invalid (valid is 1 to 31)"},
        {CLOSED, 0, "DEFINE 1e12, 1, 1, 1", "1000000000000 is invalid (valid is 1 to 31)"},
        {CLOSED, 0, "DEFINE 1e30, 1, 1, 1", "Number too large"},
        {CLOSED, 0, "DEFINE -5000000000.4, 1, 1, 1", "-5000000000 is invalid (valid is 1 to 31)"},
        {CLOSED, 0, "DEFINE \"0\", 1, 1, 1", "0 is invalid (valid is 1 to 31)"},
        {CLOSED, 0, "DEFINE 1, 16, 1, 1", "16 is invalid (valid is 0 to 15)"},
        {CLOSED, 0, "DEFINE 1, 1, 16, 1", "16 is invalid (valid is 0 to 15)"},
        {CLOSED, 0, "DEFINE 1, 1, 1, 32", "32 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "DEFINE 1, 1, 1, 1, 2", "2 is invalid (valid is 0 to 1)"},
        {CLOSED, 0, "DEFINE 1, 1, 1, 1, -1", "-1 is invalid (valid is 0 to 1)"},
        {CLOSED, 0, "SPRITE 32, 1, 1, 1", "32 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "SPRITE -1, 1, 1, 1", "-1 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "SPRITE 0, 0, 1, 1", "0 is invalid (valid is 1 to 64)"},
        {CLOSED, 0, "SPRITE 0, 65, 1, 1", "65 is invalid (valid is 1 to 64)"},
        {MAPPED, 0, "SPRITE REMOVE 32", "32 is invalid (valid is 0 to 31)"},
        {MAPPED, 0, "DOOR 4, 0, 0", "4 is invalid (valid is 0 to 3)"},
        {MAPPED, 0, "DOOR 0, 4, 0", "4 is invalid (valid is 0 to 3)"},
        {MAPPED, 0, "DOOR CLOSE -1, 0", "-1 is invalid (valid is 0 to 3)"},
        {MAPPED, 0, "DOOR CLOSE 0, 4", "4 is invalid (valid is 0 to 3)"},
        {MAPPED, 0, "MINIMAP 320, 0, 10", "320 is invalid (valid is 0 to 319)"},
        {MAPPED, 0, "MINIMAP -1, 0, 10", "-1 is invalid (valid is 0 to 319)"},
        {MAPPED, 0, "MINIMAP 0, 240, 10", "240 is invalid (valid is 0 to 239)"},
        {MAPPED, 0, "MINIMAP 0, 0, 3", "3 is invalid (valid is 4 to 256)"},
        {MAPPED, 0, "MINIMAP 0, 0, 257", "257 is invalid (valid is 4 to 256)"},
        {MAPPED, 1, "CELL 4, 0", "4 is invalid (valid is 0 to 3)"},
        {MAPPED, 1, "CELL 0, 4", "4 is invalid (valid is 0 to 3)"},
        {MAPPED, 1, "DOOR 0, -1", "-1 is invalid (valid is 0 to 3)"},
        {MAPPED, 1, "SPRITEX 32", "32 is invalid (valid is 0 to 31)"},
        {MAPPED, 1, "SPRITEY -1", "-1 is invalid (valid is 0 to 31)"},
        {MAPPED, 1, "DEFINE 0, 0", "0 is invalid (valid is 1 to 31)"},
        {MAPPED, 1, "DEFINE 32, 0", "32 is invalid (valid is 1 to 31)"},
        {MAPPED, 1, "DEFINE 1, 4", "4 is invalid (valid is 0 to 3)"},
        {MAPPED, 1, "DEFINE 1, -1", "-1 is invalid (valid is 0 to 3)"},
        {RENDERED, 1, "DIST 320", "320 is invalid (valid is 0 to 319)"},
        {RENDERED, 1, "DIST -1", "-1 is invalid (valid is 0 to 319)"},
        {RENDERED, 1, "WALL 320", "320 is invalid (valid is 0 to 319)"},
    };
    RUN(cases);
}

static void nan_and_infinite_numbers_are_rejected(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "CAMERA nan!, 1, 1", "Number is not finite"},
        {MAPPED, 0, "CAMERA inf!, 1, 1", "Number is not finite"},
        {MAPPED, 0, "CAMERA 1, nan!, 1", "Number is not finite"},
        {MAPPED, 0, "CAMERA 1, 1, ninf!", "Number is not finite"},
        {MAPPED, 0, "CAMERA 1, 1, 1, nan!", "Number is not finite"},
        {MAPPED, 0, "MOVE inf!", "Number is not finite"},
        {MAPPED, 0, "MOVE 0.1, nan!", "Number is not finite"},
        {MAPPED, 0, "TURN nan!", "Number is not finite"},
        {MAPPED, 0, "TURN -inf!", "Number is not finite"},
        {MAPPED, 0, "CAST inf!", "Number is not finite"},
        {MAPPED, 0, "SPRITE 0, 7, inf!, 1", "Number is not finite"},
        {MAPPED, 0, "SPRITE 0, 7, 1, nan!", "Number is not finite"},
        {MAPPED, 0, "DOOR 1, 2, nan!", "Number is not finite"},
        {MAPPED, 0, "DEFINE nan!, 1, 1, 1", "Number too large"},
        {MAPPED, 0, "CELL 0, 0, inf!", "Number too large"},
        {MAPPED, 1, "DEFINE ninf!, 0", "Number too large"},
    };
    RUN(cases);
}

static void strings_where_numbers_belong_are_the_interpreters_error(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "CAMERA \"a\", 1, 1", "Expected a number"},
        {MAPPED, 0, "MOVE s$", "Expected a number"},
        {MAPPED, 0, "TURN \"5\"", "Expected a number"},
        {CLOSED, 0, "COLOUR \"1\", 2", "Expected a number"},
        {MAPPED, 0, "CELL \"1\", 1, 1", "Expected a number"},
        {MAPPED, 1, "CELL 1, s$", "Expected a number"},
    };
    RUN(cases);
}

static void bad_maps_name_the_problem(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "MAP 4, 4, short%()", "Map array too small: need 16 elements"},
        {CLOSED, 0, "MAP 4, 4, bad%()", "Map value 32 at element 5 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "MAP 4, 4, neg%()", "Map value -1 at element 0 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "MAP 4, 4, big%()", "Map value 2147483647 at element 3 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "MAP 3, 3, sl().c", "Map array too small: need 9 elements"},
        {CLOSED, 0, "MAP 3, 3, sl2().c", "Map value 40 at element 4 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "MAP 4, 4, f!()", "Argument 3 must be an integer or string array"},
        {CLOSED, 0, "MAP 4, 4, nope%()", "Cannot find NOPE"},
        /* the firmware's own checks (core/MATHS.c, core/MMBasic.c findvar) */
        {CLOSED, 0, "MAP 4, 4, sq%()", "Argument 3 must be a 1D integer point array"},
        {CLOSED, 0, "MAP 4, 4, k%", "Invalid syntax"},
        {CLOSED, 0, "MAP 4, 4, k%()", "Array dimensions"},
        {CLOSED, 0, "MAP 4, 4, r$", "Array dimensions"},
        {CLOSED, 0, "MAP 4, 5, r$()", "String array too small: need 5 rows"},
        {CLOSED, 0, "MAP 5, 4, r$()", "Row 0 string too short: need 5 chars"},
        {CLOSED, 0, "MAP 4, 4, wz$()", "Invalid map character W at row 1 column 2"},
        {CLOSED, 0, "MAP 4, 4, lz$()", "Invalid map character z at row 2 column 1"},
        {CLOSED, 0, "MAP 4, 1, hash$()", "Invalid map character # at row 0 column 0"},
    };
    RUN(cases);
}

static void wall_type_strings_must_be_one_map_character(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "DEFINE \"AB\", 1, 1, 1", "Wall type string must be one character"},
        {CLOSED, 0, "DEFINE \"\", 1, 1, 1", "Wall type string must be one character"},
        {MAPPED, 0, "CELL 0, 0, \"12\"", "Wall type string must be one character"},
        {MAPPED, 1, "DEFINE \"AB\", 0", "Wall type string must be one character"},
        {CLOSED, 0, "DEFINE \"W\", 1, 1, 1", "Invalid wall type character W"},
        {MAPPED, 0, "CELL 0, 0, \"#\"", "Invalid wall type character #"},
        {MAPPED, 1, "DEFINE \"z\", 0", "Invalid wall type character z"},
    };
    RUN(cases);
}

static void doors_need_a_door_cell_and_a_free_slot(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {MAPPED, 0, "DOOR 1, 1, 0.5", "Cell 1,1 is not a door (wall type 0 has no door flag)"},
        {MAPPED, 0, "DOOR 2, 2, 1", "Cell 2,2 is not a door (wall type 2 has no door flag)"},
        {MAPPED, 0, "DOOR CLOSE 2, 2", "Cell 2,2 is not a door (wall type 2 has no door flag)"},
    };
    RUN(cases);
    standin_reset();
    ray_close();
    const char *rows[] = {"GGGGGGGGG", ""};
    standin_str_array("doors$", rows, 2, 9);
    CMD_OK("MAP 9, 1, doors$()");
    for (int x = 0; x < 8; x++)
        CMD_OK("DOOR %d, 0, 0.5", x);
    CMD_OK("DOOR 7, 0, 0.75"); /* an active door reuses its slot */
    CMD_FAILS("Maximum 8 active doors exceeded", "DOOR 8, 0, 0.5");
    CMD_OK("DOOR CLOSE 0, 0");
    CMD_OK("DOOR 8, 0, 0.5");
}

static void sprites_need_a_loaded_buffer(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {CLOSED, 0, "SPRITE 0, 7, 1, 1", "Sprite buffer 7 not loaded"},
        {MAPPED, 0, "SPRITE 31, 64, 1, 1", "Sprite buffer 64 not loaded"},
    };
    RUN(cases);
    /* a buffer emptied after RAY SPRITE is skipped, not an error */
    ray_close();
    standin_reset();
    prepare(MAPPED);
    const uint8_t px[4] = {1, 2, 3, 4};
    fixture_sprite(3, 2, 2, px);
    CMD_OK("SPRITE 0, 3, 2.5, 1.5");
    fixture_sprite_free(3);
    CMD_OK("RENDER");
    assert_int_equal(FUN_INT("SPRITES"), 1);
}

static void drawing_needs_a_framebuffer_checked_after_the_arguments(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {NOFB, 0, "RENDER", "No framebuffer: use FRAMEBUFFER CREATE first"},
        {NOFB, 0, "MINIMAP 0, 0, 4", "No framebuffer: use FRAMEBUFFER CREATE first"},
        {NOFB, 0, "MINIMAP 999, 0, 4", "999 is invalid (valid is 0 to 319)"},
        {MAPPED, 1, "DIST 0", "No columns: use RAY RENDER first"},
        {MAPPED, 1, "WALL 999", "No columns: use RAY RENDER first"},
    };
    RUN(cases);
}

static void arguments_are_checked_left_to_right(void **state)
{
    (void)state;
    static const error_case cases[] = {
        {MAPPED, 0, "CELL 9, 9, 99", "9 is invalid (valid is 0 to 3)"},
        {MAPPED, 0, "CELL 0, 9, 99", "9 is invalid (valid is 0 to 3)"},
        {CLOSED, 0, "SPRITE 40, 0, inf!, 1", "40 is invalid (valid is 0 to 31)"},
        {CLOSED, 0, "SPRITE 0, 7, nan!, 0", "Number is not finite"},
        {CLOSED, 0, "DEFINE \"W\", 16, 1, 1", "Invalid wall type character W"},
        {CLOSED, 0, "MAP 0, 0, f!()", "0 is invalid (valid is 1 to 256)"},
        {CLOSED, 0, "MAP 4, 4, f!()", "Argument 3 must be an integer or string array"},
        {CLOSED, 0, "COLOUR 1, 2, 3, 4, 5, 99", "99 is invalid (valid is 0 to 31)"},
    };
    RUN(cases);
}

static void the_engines_display_check_is_reported_in_its_words(void **state)
{
    (void)state;
    prepare(MAPPED);
    standin_display(RAY_SCREEN_MAX + 2, 2);
    CMD_FAILS(ray_status_text(RAY_ERR_FB_SIZE), "RENDER");
}

static void a_rejected_command_changes_nothing(void **state)
{
    (void)state;
    prepare(CLOSED);
    CMD_FAILS("Number is not finite", "CAMERA nan!, 1, 1");
    assert_int_equal(standin_heap_blocks(), 0);
    FUN_FAILS("Raycaster not initialised", "CAMX");
    CMD_FAILS("Invalid map character W at row 1 column 2", "MAP 4, 4, wz$()");
    FUN_FAILS("Raycaster not initialised", "MAPW");
    FUN_FAILS("Raycaster not initialised", "DIST 0");
    CMD_FAILS("Sprite buffer 3 not loaded", "SPRITE 0, 3, 1, 1");
    FUN_FAILS("Raycaster not initialised", "SPRITES");
    CMD_FAILS("Raycaster not initialised", "SPRITE CLEAR");

    CMD_OK("MAP 4, 4, r$()");
    CMD_OK("DEFINE 2, 9, 9, 9, 1");
    CMD_OK("DOOR 2, 2, 0.5");
    CMD_OK("CAMERA 1.5, 1.5, 45");
    CMD_FAILS("Map value 32 at element 5 is invalid (valid is 0 to 31)", "MAP 4, 4, bad%()");
    CMD_FAILS("Row 0 string too short: need 5 chars", "MAP 5, 4, r$()");
    assert_int_equal(FUN_INT("MAPW"), 4);
    assert_int_equal(FUN_INT("CELL 1, 2"), 16);
    assert_int_equal(FUN_INT("DEFINE 2, 0"), 9);
    assert_true(FUN_FLOAT("DOOR 2, 2") == 0.5);
    CMD_FAILS("Number is not finite", "CAMERA 2, 2, nan!");
    CMD_FAILS("Number is not finite", "CAMERA 2, 2, 2, inf!");
    assert_true(FUN_FLOAT("CAMX") == 1.5);
    assert_true(FUN_FLOAT("CAMA") == 45.0);
    CMD_FAILS("16 is invalid (valid is 0 to 15)", "DEFINE 2, 1, 16, 1");
    assert_int_equal(FUN_INT("DEFINE 2, 1"), 9);
    CMD_FAILS("Number is not finite", "MOVE 1, nan!");
    assert_true(FUN_FLOAT("CAMX") == 1.5);
}

static void running_out_of_heap_raises_and_keeps_the_state(void **state)
{
    (void)state;
    prepare(CLOSED);
    standin_heap_limit(0);
    CMD_FAILS("Not enough Heap memory", "CAMERA 1, 1, 0");
    FUN_FAILS("Raycaster not initialised", "CAMX");
    standin_heap_limit((size_t)-1);

    CMD_OK("MAP 4, 4, r$()");
    CMD_OK("CAMERA 1.5, 1.5, 0");
    static int64_t huge[256 * 256];
    standin_int_array("huge%", huge, 256 * 256);
    standin_heap_limit(standin_heap_bytes());
    CMD_FAILS("Not enough Heap memory", "MAP 256, 256, huge%()");
    assert_int_equal(FUN_INT("MAPW"), 4);
    standin_display(320, 240);
    CMD_FAILS("Not enough Heap memory", "RENDER");
    FUN_FAILS("No columns: use RAY RENDER first", "DIST 0");
    standin_heap_limit((size_t)-1);
    CMD_OK("RENDER");
    CMD_OK("MAP 256, 256, huge%()");
    assert_int_equal(FUN_INT("MAPW"), 256);
}

#define T(name) cmocka_unit_test_setup_teardown(name, fixture_setup, fixture_teardown)

int main(void)
{
    const struct CMUnitTest tests[] = {
        T(unknown_keywords_are_syntax_errors),
        T(wrong_argument_counts_come_before_everything_else),
        T(commands_that_need_a_state_say_not_initialised),
        T(commands_that_need_a_map_say_no_map_defined),
        T(state_only_commands_work_without_a_map),
        T(integers_outside_their_range_give_the_firmware_message),
        T(nan_and_infinite_numbers_are_rejected),
        T(strings_where_numbers_belong_are_the_interpreters_error),
        T(bad_maps_name_the_problem),
        T(wall_type_strings_must_be_one_map_character),
        T(doors_need_a_door_cell_and_a_free_slot),
        T(sprites_need_a_loaded_buffer),
        T(drawing_needs_a_framebuffer_checked_after_the_arguments),
        T(arguments_are_checked_left_to_right),
        T(the_engines_display_check_is_reported_in_its_words),
        T(a_rejected_command_changes_nothing),
        T(running_out_of_heap_raises_and_keeps_the_state),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
