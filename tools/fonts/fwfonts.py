#!/usr/bin/env python3
"""Font generator: reads the glyph tables of the PicoMite firmware's
built-in fonts (the firmware's fonts/*.h, C array initialisers of glyph
values) and writes raymite's font data file, src/gfx/font_data.c.

Run by hand (the build never needs it, nor the firmware source):

  fwfonts.py FONTS_DIR OUTPUT.c
  fwfonts.py --git FIRMWARE_GIT_DIR OUTPUT.c   (reads HEAD:fonts/*.h)

Only the numbers are taken: the array's values (hex, binary or decimal
literals; `int` / `uint32_t` arrays are laid out as the little-endian
RP2350 stores them, which is how the firmware reads them byte by byte),
checked against the 4-byte font header (width, height, first character,
character count) and cut to the length the header gives. The origin
lines of each header are quoted in the generated file's comments.

raymite's format (src/gfx/font_data.h) is the firmware's in-memory font
layout: the 4 header bytes, then the glyphs' bits row by row, most
significant bit first, glyph k starting at bit k * width * height.
"""
import re
import subprocess
import sys

# FONT n of the VGA edition and, where the HDMI and LCD builds differ
# (font 3), theirs; (slot, header file, array name).
VGA = [(1, "font1.h", "font1"), (2, "Misc_12x20_LE.h", "Misc_12x20_LE"),
       (3, "arial_bold.h", "arial_bold"), (4, "Fnt_10x16.h", "Fnt_10x16"),
       (5, "Inconsola.h", "Inconsola"), (6, "ArialNumFontPlus.h", "ArialNumFontPlus"),
       (7, "Font_8x6.h", "F_6x8_LE"), (8, "smallfont.h", "TinyFont"),
       (9, "font-8x10.h", "font8x10")]
HDMI3 = ("Hom_16x24_LE.h", "Hom_16x24_LE")
# what the quoted header lines do not say (or say wrongly)
NOTES = {"smallfont.h": "(these lines are copied from ArialNumFontPlus.h; the "
                        "table is a 4x6 font)",
         "Font_8x6.h": "(no origin given)", "font-8x10.h": "(no origin given)"}


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def origin_lines(text):
    """The header's own description lines (the // comments before the
    array), e.g. `// Font adapted from: ...`, for the generated comment."""
    out = []
    for line in text.splitlines():
        s = line.strip()
        if re.match(r"(const|fontdatatype|unsigned)\b", s):
            break
        if s.startswith("//"):
            s = s[2:].strip()
            if s and not s.startswith(("0x", "const")):
                out.append(s)
    return out


def parse_array(text, name):
    """(element size in bytes, list of values) of `name`'s initialiser."""
    body = strip_comments(text)
    m = re.search(r"\b(unsigned\s+char|uint8_t|int|uint32_t|fontdatatype)\s+"
                  + re.escape(name) + r"\s*\[[^\]]*\]\s*(?:PROGMEM\s*)?=\s*\{(.*?)\}",
                  body, re.S)
    if not m:
        sys.exit("fwfonts: no array %s" % name)
    size = 4 if m.group(1) in ("int", "uint32_t") else 1
    vals = []
    for tok in m.group(2).split(","):
        tok = tok.strip()
        if not tok:
            continue
        if re.fullmatch(r"0[xX][0-9a-fA-F]+", tok):
            vals.append(int(tok, 16))
        elif re.fullmatch(r"0[bB][01]+", tok):
            vals.append(int(tok[2:], 2))
        elif re.fullmatch(r"\d+", tok):
            vals.append(int(tok))
        else:
            sys.exit("fwfonts: %s: unexpected value %r" % (name, tok))
    return size, vals


def to_bytes(size, vals):
    out = bytearray()
    for v in vals:
        if v >= 1 << (8 * size):
            sys.exit("fwfonts: value %#x too big for its element" % v)
        out += v.to_bytes(size, "little")
    return bytes(out)


def font_bytes(text, name):
    data = to_bytes(*parse_array(text, name))
    w, h, first, count = data[:4]
    need = 4 + (count * w * h + 7) // 8
    if w == 0 or h == 0 or count == 0 or len(data) < need:
        sys.exit("fwfonts: %s: header %dx%d %d+%d wants %d bytes, has %d"
                 % (name, w, h, first, count, need, len(data)))
    return data[:need]


def emit(cname, data, origin, fname):
    w, h, first, count = data[:4]
    lines = ["/* %s: %dx%d, characters %d-%d (%d), from the firmware's fonts/%s"
             % (cname, w, h, first, first + count - 1, count, fname)]
    for o in origin:
        lines.append(" *   \"%s\"" % o.replace("*/", "* /"))
    if fname in NOTES:
        lines.append(" *   " + NOTES[fname])
    lines.append(" */")
    lines.append("static const uint8_t %s[%d] = {" % (cname, len(data)))
    for i in range(0, len(data), 12):
        lines.append("    " + " ".join("0x%02X," % b for b in data[i:i + 12]))
    lines.append("};")
    return "\n".join(lines) + "\n"


def main():
    args = sys.argv[1:]
    if len(args) == 3 and args[0] == "--git":
        def read(f):
            return subprocess.run(["git", "-C", args[1], "show", "HEAD:fonts/" + f],
                                  check=True, capture_output=True, text=True).stdout
        out_path = args[2]
    elif len(args) == 2:
        def read(f):
            with open(args[0] + "/" + f, encoding="latin-1") as fh:
                return fh.read()
        out_path = args[1]
    else:
        sys.exit(__doc__)
    parts = ["""/* The firmware's built-in fonts in the firmware's font layout (see
 * font_data.h). GENERATED by tools/fonts/fwfonts.py from the glyph tables
 * of the PicoMite firmware's fonts/ headers; do not edit. Origins (quoted from
 * each header) and the licence situation: docs/gfx.md "Fonts". */
#include "font_data.h"

"""]
    for slot, fname, aname in VGA:
        text = read(fname)
        parts.append(emit("font%d_data" % slot, font_bytes(text, aname),
                          origin_lines(text), fname) + "\n")
    text = read(HDMI3[0])
    parts.append(emit("font3_hdmi_data", font_bytes(text, HDMI3[1]),
                      origin_lines(text), HDMI3[0]) + "\n")
    parts.append("const uint8_t *const gfx_font_data[GFX_FONT_SLOTS + 1] = {\n")
    for slot, _, _ in VGA:
        parts.append("    [%d] = font%d_data,\n" % (slot, slot))
    parts.append("};\n\n/* FONT 3 of the HDMI and LCD builds */\n"
                 "const uint8_t *const gfx_font3_hdmi = font3_hdmi_data;\n")
    with open(out_path, "w") as fh:
        fh.write("".join(parts))


if __name__ == "__main__":
    main()
