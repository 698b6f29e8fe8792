/* keywords.c - how LIST spells the firmware's keywords in Title case: each
 * word of the firmware 6.03 command and function names, as the firmware's
 * token table spells it (a function's "(" left off; a multi-word command
 * such as "End Sub" gives its words). Sorted by the upper-case form. */
#include "console_int.h"

#include <ctype.h>
#include <string.h>

static const char *const words[] = {
    "Abs", "ACos", "ADC", "Add", "And", "Arc", "Array", "As", "Asc", "ASin",
    "Astro", "Atan2", "Atn", "Autosave", "Backlight", "base$", "Bezier",
    "Bin$", "Bin2str$", "Bit", "Bitstream", "Blit", "Bound", "Box", "Byte",
    "Calc", "Call", "Camera", "Case", "Cat", "Chain", "Chdir", "Choice",
    "Chr$", "Cint", "Circle", "Classic", "Clear", "Click", "Close", "CLS",
    "CMM2", "Color", "Colour", "Configure", "Const", "Continue", "Copy",
    "Cos", "CPU", "CSub", "CtrlVal", "Cwd$", "Data", "Date$", "DateTime$",
    "Day$", "DefineFont", "Deg", "Device", "Dim", "Dir$", "Distance", "Do",
    "Draw3D", "Drive", "Edit", "Else", "ElseIf", "End", "EndIf", "Eof",
    "Epoch", "Erase", "Error", "Eval", "Execute", "Exit", "Exp", "Field$",
    "File", "Files", "Fill", "Firmware", "Fix", "Flag", "Flags", "Flash",
    "Flush", "FM", "Font", "For", "Format$", "Frame", "FRAMEBUFFER",
    "Function", "Gamepad", "GetScanLine", "GoSub", "GoTo", "GPS", "GUI",
    "Help", "Hex$", "Humid", "I2C", "I2C2", "I2CLCD", "If", "In", "Inc",
    "Inkey$", "Input", "Input$", "Insert", "Instr", "Int", "Interrupt", "INV",
    "IR", "IReturn", "IRQ", "Jmp", "Json$", "Keyboard", "KeyDown", "Keypad",
    "Kill", "LCase$", "LCD", "LCompare", "Left$", "Len", "Let", "LGetByte",
    "LGetStr$", "Library", "Line", "LInput", "LInStr", "List", "LLen", "LMid",
    "Load", "Loc", "Local", "Location", "Lof", "Log", "LongString", "Loop",
    "Mandelbrot", "Map", "Math", "Max", "Memory", "MID$", "Min", "Mkdir",
    "MM.Info", "Mod", "MODE", "Mouse", "Mov", "MsgBox", "New", "Next", "Nop",
    "Not", "NOWAIT", "Nunchuck", "Oct$", "On", "OneShot", "OneWire", "Open", "Option",
    "Or", "Out", "Pause", "Peek", "Pi", "Pin", "PIO", "Pixel", "Play", "Poke",
    "Polygon", "Port", "Pos", "PREV", "Print", "program", "Pull", "Pulse",
    "Pulsin", "Push", "PWM", "Rad", "Ram", "Randomize", "Ray", "RBox", "Read",
    "ReDim", "Refresh", "Rem", "Rename", "RESOLUTION", "Restore", "Return",
    "RGB", "Right$", "Rmdir", "Rnd", "RTC", "Run", "Save", "SChange$", "Seek",
    "Select", "Servo", "set", "SetPin", "SetTick", "Sgn", "Sin", "Slew",
    "Slice", "Sort", "Space$", "SPI", "SPI2", "Sprite", "Sqr", "Star",
    "START", "Static", "Step", "Stepper", "Str$", "Str2bin", "String$",
    "Struct", "Sub", "SYNC", "Tab", "Tan", "target", "TEMPR", "Text", "Then",
    "TILE", "Tilemap", "Time$", "Timer", "TMC22xx", "To", "TopBottom",
    "Touch", "Trace", "Triangle", "Trim$", "Turtle", "Type", "UCase$",
    "Until", "Update", "Val", "VAR", "Wait", "WatchDog", "WEB", "While",
    "Wii", "WS2812", "XModem", "Xor", "YModem",
};

static int cmp_upper(const char *a, size_t alen, const char *b)
{
    for (size_t i = 0;; i++) {
        int ca = i < alen ? toupper((unsigned char)a[i]) : 0;
        int cb = toupper((unsigned char)b[i]);
        if (ca != cb || ca == 0)
            return ca - cb;
    }
}

const char *con_keyword(const char *w, size_t len)
{
    size_t lo = 0, hi = sizeof words / sizeof words[0];
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        int c = cmp_upper(w, len, words[mid]);
        if (c == 0)
            return words[mid];
        if (c < 0)
            hi = mid;
        else
            lo = mid + 1;
    }
    return NULL;
}
