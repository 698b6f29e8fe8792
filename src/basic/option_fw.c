/* option_fw.c - the OPTION names the core does not keep itself, answered
 * as the firmware's cmd_option sorts them: the device-configuration options
 * it refuses while a program runs ("Invalid in a program"; at the prompt
 * they would configure the hardware and restart: a clear hardware error
 * here), the ones a program may set that need the device, and the
 * firmware's own speed and logging switches raymite has no counterpart
 * for. Every name after its SDCARD test, and any unknown name, is "Invalid
 * in a program" in a program, as there. The prompt's saved options (CASE,
 * TAB, LIST, AUTORUN, ...) are left to the embedder's OPTION command. */
#include "bas_int.h"

#include <string.h>

enum { CONFIG, HARDWARE, UNSUPPORTED, PROMPT };

static const struct {
    const char *words;
    int kind;
} names[] = {
    /* longer names before their first word's own entry */
    {"LOCAL KEYBOARD", HARDWARE},     {"KEYBOARD REPEAT", HARDWARE},
    {"MOUSE SENSITIVITY", HARDWARE},  {"SCREEN KEYBOARD", UNSUPPORTED},
    {"LCDPANEL CONSOLE", CONFIG},     {"LCDPANEL NOCONSOLE", CONFIG},
    {"SERIAL CONSOLE", CONFIG},       {"PICO PLUS 2", HARDWARE},
    {"CACHE DEBUG", UNSUPPORTED},     {"CACHE SUB", UNSUPPORTED},
    {"CDC POLL RATE", HARDWARE},      {"LOCAL VARIABLES", UNSUPPORTED},
    {"DEFAULT COLOURS", UNSUPPORTED}, {"DEFAULT COLORS", UNSUPPORTED},
    {"FAST AUDIO", UNSUPPORTED},      {"HDMI PINS", CONFIG},
    {"PSRAM PIN", CONFIG},            {"PS2 PINS", CONFIG},
    {"KEYBOARD PINS", CONFIG},        {"TCP SERVER PORT", CONFIG},
    {"UDP SERVER PORT", CONFIG},      {"TELNET CONSOLE", CONFIG},
    {"VGA PINS", CONFIG},             {"GUI CONTROLS", CONFIG},
    {"SYSTEM I2C", CONFIG},           {"SYSTEM SPI", CONFIG},
    {"LCD SPI", CONFIG},              {"RTC AUTO", HARDWARE},
    {"WEB MESSAGES", HARDWARE},       {"BACKLIGHT", HARDWARE},
    {"DISK", PROMPT},                 {"DEFAULT MODE", PROMPT},
    {"MOUSE", CONFIG},                {"KEYBOARD", CONFIG},
    {"BAUDRATE", CONFIG},             {"GPS", CONFIG},
    {"TFTP", CONFIG},                 {"RESOLUTION", CONFIG},
    {"CPUSPEED", CONFIG},             {"LCDPANEL", CONFIG},
    {"TOUCH", CONFIG},                {"MODBUFF", CONFIG},
    {"AUDIO", CONFIG},                {"SDCARD", CONFIG},
    {"TRACECACHE", UNSUPPORTED},      {"PROFILING", UNSUPPORTED},
    {"MILLISECONDS", UNSUPPORTED},    {"LOGGING", UNSUPPORTED},
    {"LEGACY", UNSUPPORTED},          {"PLATFORM", UNSUPPORTED},
    {"DISPLAY", HARDWARE},            {"AUTOREFRESH", HARDWARE},
    {"HEARTBEAT", HARDWARE},          {"PICO", HARDWARE},
    {"WIFI", HARDWARE},               {"VCC", HARDWARE},
    {"PIN", HARDWARE},                {"POWER", HARDWARE},
    {"COUNT", HARDWARE},              {"LIST", PROMPT},
    {"RESET", PROMPT},                {"AUTORUN", PROMPT},
    {"CASE", PROMPT},                 {"TAB", PROMPT},
    {"COLOURCODE", PROMPT},           {"COLORCODE", PROMPT},
    {"F1", PROMPT},                   {"F5", PROMPT},
    {"F6", PROMPT},                   {"F7", PROMPT},
    {"F8", PROMPT},                   {"F9", PROMPT},
};

/* "OPTION WORD needs PicoMite hardware", naming the first word as the
 * prompt's own OPTION does (src/console/options.c) */
static _Noreturn void hardware(bas_vm *vm, const char *words)
{
    int n = (int)strcspn(words, " ");
    bas_raisef(vm, "OPTION %.*s needs PicoMite hardware", n, words);
}

int bas_option_fw(bas_vm *vm, int p, int end, int have_embedder)
{
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        if (!bas_words_at(vm, p, end, names[i].words))
            continue;
        switch (names[i].kind) {
        case CONFIG:
            /* the firmware configures the device and restarts */
            if (!bas_at_prompt(vm))
                bas_raise(vm, "Invalid in a program");
            hardware(vm, names[i].words);
        case HARDWARE:
            hardware(vm, names[i].words);
        case UNSUPPORTED:
            bas_raisef(vm, "OPTION %s is not supported by raymite", names[i].words);
        default:
            if (have_embedder)
                return 0;
            if (!bas_at_prompt(vm) &&
                (!strcmp(names[i].words, "DISK") || !strcmp(names[i].words, "RESET")))
                bas_raise(vm, "Invalid in a program");
            bas_raisef(vm, "OPTION %s is kept by the prompt (not in a program run from a file)",
                       names[i].words);
        }
    }
    if (!bas_at_prompt(vm))
        bas_raise(vm, "Invalid in a program");
    if (have_embedder)
        return 0;
    bas_raise(vm, "Invalid Option");
}
