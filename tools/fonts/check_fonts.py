#!/usr/bin/env python3
"""Independent check of raymite's built-in fonts against the firmware's
own font headers (run by hand; needs the firmware source, so it is not a
CTest):

  check_fonts.py RAYMITE FIRMWARE_GIT_DIR            compare every glyph
  check_fonts.py --expect FIRMWARE_GIT_DIR SPEC...   print the expected
        rows of the glyphs named by SPEC = FONT:CODE[:hdmi][:print]
        (what tests/bind/font_glyphs*.expected were made from; :print:
        drawn by PRINT @, whose character the console also echoes)

The decoder here is written apart from tools/fonts/fwfonts.py (which made
src/gfx/font_data.c) and reads the headers itself: each glyph's pixels
come from the header's numbers and the firmware's addressing (glyph k at
byte 4 + k * w * h / 8, pixel (x, y) at bit w * y + x counted from the
most significant bit). raymite then draws every character of every font
with TEXT and with PRINT @ in MODE 2 and the screenshots are compared
pixel for pixel; FONT 6's '+', '-' and '=' are font 1's at four times
the scale (the firmware's Draw.c does so).
"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "pixels"))

FILES = {1: ("font1.h", 1), 2: ("Misc_12x20_LE.h", 1), 3: ("arial_bold.h", 1),
         4: ("Fnt_10x16.h", 1), 5: ("Inconsola.h", 4),
         6: ("ArialNumFontPlus.h", 1), 7: ("Font_8x6.h", 1),
         8: ("smallfont.h", 4), 9: ("font-8x10.h", 1)}
HDMI3 = ("Hom_16x24_LE.h", 1)
SW, SH = 320, 240   # MODE 2


def header_bytes(git, fname, width):
    text = subprocess.run(["git", "-C", git, "show", "HEAD:fonts/" + fname],
                          check=True, capture_output=True, text=True).stdout
    # every literal after the first '{', comments removed
    text = re.sub(r"//.*", "", re.sub(r"/\*.*?\*/", "", text, flags=re.S))
    body = text[text.index("{") + 1:text.index("}")]
    out = []
    for lit in re.findall(r"0[xX][0-9a-fA-F]+|0[bB][01]+", body):
        v = int(lit[2:], 16 if lit[1] in "xX" else 2)
        for i in range(width):            # little-endian words
            out.append((v >> (8 * i)) & 255)
    return out


class Font:
    def __init__(self, data):
        self.w, self.h, self.first, self.count = data[:4]
        self.data = data

    def glyph(self, c):
        """rows of 0/1, or None for a code outside the font"""
        if not self.first <= c < self.first + self.count:
            return None
        base = 4 + (c - self.first) * self.w * self.h // 8
        rows = []
        for y in range(self.h):
            row = []
            for x in range(self.w):
                n = y * self.w + x
                row.append(self.data[base + n // 8] >> (7 - n % 8) & 1)
            rows.append(row)
        return rows


def fonts(git, hdmi):
    out = {n: Font(header_bytes(git, f, wd)) for n, (f, wd) in FILES.items()}
    if hdmi:
        out[3] = Font(header_bytes(git, *HDMI3))
    return out


def glyph_of(fs, n, c):
    """(rows, scale multiplier) FONT n draws code c with"""
    if n == 6 and chr(c) in "+-=":
        return fs[1].glyph(c), 4
    return fs[n].glyph(c), 1


def pages(fs, n):
    f = fs[n]
    codes = [c for c in range(32, 256) if glyph_of(fs, n, c)[0] is not None]
    per = (SW // f.w) * (SH // f.h)
    return [codes[i:i + per] for i in range(0, len(codes), per)]


def expected_screen(fs, n, codes):
    f = fs[n]
    px = [[0] * SW for _ in range(SH)]
    cols = SW // f.w
    for i, c in enumerate(codes):
        x0, y0 = i % cols * f.w, i // cols * f.h
        g, m = glyph_of(fs, n, c)
        for y, row in enumerate(g):
            for x, b in enumerate(row):
                for dy in range(m):
                    for dx in range(m):
                        yy, xx = y0 + y * m + dy, x0 + x * m + dx
                        if b and yy < SH and xx < SW:
                            px[yy][xx] = 0xFFFFFF
    return px


def program(fs, n, codes, use_print):
    f = fs[n]
    cols = SW // f.w
    lines = ["MODE 2", "FONT %d" % n]
    for i, c in enumerate(codes):
        x, y = i % cols * f.w, i // cols * f.h
        if use_print:
            lines.append("PRINT @(%d, %d) CHR$(%d);" % (x, y, c))
        else:
            lines.append("TEXT %d, %d, CHR$(%d)" % (x, y, c))
    lines.append("END")
    return "\n".join(lines) + "\n"


def compare(raymite, git):
    from run_pixels import decode_png_rgb
    bad = total = 0
    with tempfile.TemporaryDirectory() as tmp:
        for hdmi in (False, True):
            fs = fonts(git, hdmi)
            for n in sorted(fs):
                if hdmi and n != 3:
                    continue
                for p, codes in enumerate(pages(fs, n)):
                    for use_print in (False, True):
                        total += 1
                        bas = os.path.join(tmp, "f.bas")
                        png = os.path.join(tmp, "f.png")
                        open(bas, "w").write(program(fs, n, codes, use_print))
                        args = [raymite, "--headless", "--screenshot", png]
                        if hdmi:
                            args += ["--edition", "hdmi"]
                        r = subprocess.run(args + [bas], capture_output=True,
                                           text=True, errors="replace", timeout=120)
                        name = "font %d%s page %d %s" % (
                            n, " (hdmi)" if hdmi else "", p,
                            "PRINT" if use_print else "TEXT")
                        if r.returncode:
                            print(name, "raymite failed:", r.stdout, r.stderr)
                            bad += 1
                            continue
                        w, h, got = decode_png_rgb(png)
                        want = expected_screen(fs, n, codes)
                        diff = [(x, y) for y in range(SH) for x in range(SW)
                                if (got[y][x] != 0) != (want[y][x] != 0)]
                        if diff:
                            bad += 1
                            print(name, "%d pixels differ, first" % len(diff), diff[:5])
    print("%d of %d font pages match the firmware's headers" % (total - bad, total))
    return 1 if bad else 0


def expect(git, specs):
    for spec in specs:
        parts = spec.split(":")
        n, c = int(parts[0]), int(parts[1])
        fs = fonts(git, "hdmi" in parts[2:])
        g, m = glyph_of(fs, n, c)
        echo = chr(c) if "print" in parts[2:] else ""
        print("%sfont %d chr %d" % (echo, n, c))
        for row in g:
            line = "".join("#" if b else "." for b in row for _ in range(m))
            for _ in range(m):
                print(line)


def main():
    a = sys.argv[1:]
    if len(a) >= 2 and a[0] == "--expect":
        expect(a[1], a[2:])
        return 0
    if len(a) == 2:
        return compare(a[0], a[1])
    sys.exit(__doc__)


if __name__ == "__main__":
    sys.exit(main())
