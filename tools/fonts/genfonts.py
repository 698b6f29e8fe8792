#!/usr/bin/env python3
"""Font generator: turns freely licensed Debian bitmap fonts into the C
tables of src/gfx/font_data.c, in exactly the PicoMite built-in cell sizes.
Run by hand (the build never needs it); see tools/fonts/README.md.

Usage: genfonts.py [--preview N] OUTPUT.c

Sources (installed with `apt-get install xfonts-base pcf2bdf
console-setup-linux`):
  xfonts-base  /usr/share/fonts/X11/misc/*.pcf.gz  (converted with pcf2bdf)
  console-setup-linux /usr/share/consolefonts/*.psf.gz (Terminus, PSF2)
"""
import gzip
import os
import subprocess
import sys
import tempfile

MISC = "/usr/share/fonts/X11/misc"
CONSOLE = "/usr/share/consolefonts"

FIRST, LAST = 32, 127  # the characters every generated font carries
DEGREE = 96            # the firmware draws the back-quote as a degree sign


def read_bdf(path):
    """Returns (cell_w, cell_h, glyphs) with glyphs[code] = rows of a
    cell_w x cell_h bitmap (lists of 0/1), placed by the font bounding box."""
    if path.endswith(".pcf.gz"):
        with tempfile.NamedTemporaryFile(suffix=".bdf") as tmp:
            subprocess.run(["pcf2bdf", "-o", tmp.name, path], check=True)
            with open(tmp.name, encoding="latin-1") as f:
                text = f.read()
    else:
        with open(path, encoding="latin-1") as f:
            text = f.read()
    fbb = None
    ascent = None
    glyphs = {}
    lines = iter(text.splitlines())
    for line in lines:
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "FONTBOUNDINGBOX":
            fbb = [int(v) for v in parts[1:5]]
        elif parts[0] == "FONT_ASCENT":
            ascent = int(parts[1])
        elif parts[0] == "STARTCHAR":
            code, bbx, rows = None, None, []
            for line2 in lines:
                p = line2.split()
                if p[0] == "ENCODING":
                    code = int(p[1])
                elif p[0] == "BBX":
                    bbx = [int(v) for v in p[1:5]]
                elif p[0] == "BITMAP":
                    for line3 in lines:
                        if line3.strip() == "ENDCHAR":
                            break
                        rows.append(line3.strip())
                    break
            glyphs[code] = (bbx, rows)
    cw, ch, fx, fy = fbb
    if ascent is None:
        ascent = ch + fy
    out = {}
    for code, (bbx, rows) in glyphs.items():
        if code is None or code < 0:
            continue
        gw, gh, gx, gy = bbx
        cell = [[0] * cw for _ in range(ch)]
        top = ascent - (gy + gh)
        for r, hexrow in enumerate(rows):
            bits = int(hexrow, 16) if hexrow else 0
            nbits = len(hexrow) * 4
            for c in range(gw):
                if bits >> (nbits - 1 - c) & 1:
                    x, y = gx - fx + c, top + r
                    if 0 <= x < cw and 0 <= y < ch:
                        cell[y][x] = 1
        out[code] = cell
    return cw, ch, out


def read_psf(path):
    """PSF2 console font (Terminus): returns (w, h, glyphs by code point)."""
    with gzip.open(path, "rb") as f:
        data = f.read()
    assert data[:4] == b"\x72\xb5\x4a\x86", "PSF2 only"
    hdr = [int.from_bytes(data[i:i + 4], "little") for i in range(0, 32, 4)]
    _, _, hsize, flags, count, gsize, h, w = hdr
    row_bytes = (w + 7) // 8
    glyph_rows = []
    for k in range(count):
        g = data[hsize + k * gsize: hsize + (k + 1) * gsize]
        rows = []
        for y in range(h):
            bits = int.from_bytes(g[y * row_bytes:(y + 1) * row_bytes], "big")
            rows.append([(bits >> (row_bytes * 8 - 1 - x)) & 1 for x in range(w)])
        glyph_rows.append(rows)
    out = {}
    if flags & 1:  # unicode table: UTF-8 sequences, 0xFE starts, 0xFF ends
        pos = hsize + count * gsize
        k = 0
        while k < count and pos < len(data):
            end = data.index(b"\xff", pos)
            entry = data[pos:end].split(b"\xfe")[0]
            for ch in entry.decode("utf-8", "replace"):
                out.setdefault(ord(ch), glyph_rows[k])
            pos = end + 1
            k += 1
    else:
        for k in range(count):
            out[k] = glyph_rows[k]
    return w, h, out


def place(src, cw, ch, xoff, yoff, sx=1, sy=None):
    """Scales a glyph (sx whole columns; sy a list giving how many output rows
    each source row becomes) and places it at (xoff, yoff) in a cw x ch cell."""
    cell = [[0] * cw for _ in range(ch)]
    rows = []
    for r, row in enumerate(src):
        n = sy[r] if sy else 1
        for _ in range(n):
            rows.append(row)
    for y, row in enumerate(rows):
        for x, bit in enumerate(row):
            for k in range(sx):
                X, Y = xoff + x * sx + k, yoff + y
                if bit and 0 <= X < cw and 0 <= Y < ch:
                    cell[Y][X] = 1
    return cell


def stretch_cols(src, pattern):
    """Widens a glyph: source column c becomes pattern[c % len(pattern)]
    output columns (e.g. [2, 1] turns 16 columns into 24)."""
    out = []
    for row in src:
        new = []
        for c, bit in enumerate(row):
            new += [bit] * pattern[c % len(pattern)]
        out.append(new)
    return out


def squash_rows(src):
    """Halves a glyph's height: output row r is source rows 2r and 2r+1
    OR-ed, so no horizontal stroke is lost."""
    return [[a | b for a, b in zip(src[2 * r], src[2 * r + 1])]
            for r in range(len(src) // 2)]


def degree(cw, ch):
    """A degree ring for fonts that have no U+00B0: a hollow square with
    cut corners, about half the cell wide, at the top of the cell."""
    d = max(3, (cw + 1) // 2)
    if d > ch // 2:
        d = max(3, ch // 2)
    x0 = (cw - d) // 2
    y0 = 1 if ch >= 8 else 0
    cell = [[0] * cw for _ in range(ch)]
    for i in range(d):
        for j in range(d):
            edge = i in (0, d - 1) or j in (0, d - 1)
            corner = i in (0, d - 1) and j in (0, d - 1)
            if edge and not (corner and d > 3):
                cell[y0 + i][x0 + j] = 1
    return cell


def block(cw, ch):
    """Code 127: a solid cell, the usual rendering of DEL on a console."""
    return [[1] * cw for _ in range(ch)]


def make(spec):
    n, cw, ch, loader = spec["n"], spec["w"], spec["h"], spec["load"]
    sw, sh, glyphs = loader()
    out = {}
    for code in range(FIRST, LAST + 1):
        if code == DEGREE:
            src = glyphs.get(0xB0)
            out[code] = spec["fit"](src) if src and spec.get("has_degree") \
                else degree(cw, ch)
        elif code == 127:
            out[code] = block(cw, ch)
        else:
            src = glyphs.get(code)
            out[code] = spec["fit"](src) if src else [[0] * cw for _ in range(ch)]
        assert len(out[code]) == ch and all(len(r) == cw for r in out[code])
    return out


def spread(n_src, n_dst):
    """Row repeat counts turning n_src rows into n_dst (n_dst >= n_src),
    spreading the extra rows evenly."""
    counts, acc = [], 0
    for r in range(n_src):
        nxt = (r + 1) * n_dst // n_src
        counts.append(nxt - acc)
        acc = nxt
    return counts


def bdf(name):
    return lambda: read_bdf(os.path.join(MISC, name + ".pcf.gz"))


def psf(name):
    return lambda: read_psf(os.path.join(CONSOLE, name + ".psf.gz"))


FONTS = [
    dict(n=1, w=8, h=12, load=bdf("clR8x12"),
         fit=lambda g: place(g, 8, 12, 0, 0),
         origin="Schumacher Clean clR8x12 (xfonts-base, font-schumacher-misc)",
         licence="Copyright 1989 Dale Schumacher; permission to use, copy, "
                 "modify and distribute with this notice (HPND-style)"),
    dict(n=2, w=12, h=20, load=bdf("10x20"), has_degree=True,
         fit=lambda g: place(g, 12, 20, 1, 0),
         origin="misc-fixed 10x20 (xfonts-base, font-misc-misc), 1 blank "
                "column each side",
         licence="public domain"),
    dict(n=3, w=16, h=16, load=psf("Uni2-TerminusBold32x16"), has_degree=True,
         fit=lambda g: place(squash_rows(g), 16, 16, 0, 0),
         origin="Terminus Bold 16x32 (console-setup-linux), row pairs "
                "OR-ed to 16 rows",
         licence="SIL Open Font License 1.1, Copyright Dimitar Zhekov"),
    dict(n=4, w=10, h=16, load=bdf("9x15"), has_degree=True,
         fit=lambda g: place(g, 10, 16, 0, 1),
         origin="misc-fixed 9x15 (xfonts-base), 1 blank column right and "
                "row on top",
         licence="public domain"),
    dict(n=5, w=24, h=32, load=psf("Uni2-TerminusBold32x16"), has_degree=True,
         fit=lambda g: place(stretch_cols(g, [2, 1]), 24, 32, 0, 0),
         origin="Terminus Bold 16x32 (console-setup-linux), columns "
                "alternately doubled to 24",
         licence="SIL Open Font License 1.1, Copyright Dimitar Zhekov"),
    dict(n=7, w=6, h=8, load=bdf("clR6x8"),
         fit=lambda g: place(g, 6, 8, 0, 0),
         origin="Schumacher Clean clR6x8 (xfonts-base)",
         licence="Copyright 1989 Dale Schumacher (HPND-style, as font 1)"),
    dict(n=8, w=4, h=6, load=bdf("4x6"), has_degree=True,
         fit=lambda g: place(g, 4, 6, 0, 0),
         origin="misc-fixed 4x6 (xfonts-base)",
         licence="public domain"),
    dict(n=9, w=8, h=10, load=bdf("clR8x10"),
         fit=lambda g: place(g, 8, 10, 0, 0),
         origin="Schumacher Clean clR8x10 (xfonts-base)",
         licence="Copyright 1989 Dale Schumacher (HPND-style, as font 1)"),
]


def pack(spec, glyphs):
    """Firmware layout: w, h, first, count, then each glyph's bits row by
    row, most significant bit first, glyph k at bit k * w * h."""
    bits = []
    for code in range(FIRST, LAST + 1):
        for row in glyphs[code]:
            bits += row
    while len(bits) % 8:
        bits.append(0)
    data = [spec["w"], spec["h"], FIRST, LAST - FIRST + 1]
    for i in range(0, len(bits), 8):
        v = 0
        for b in bits[i:i + 8]:
            v = v << 1 | b
        data.append(v)
    return data


def preview(spec, glyphs, text):
    for y in range(spec["h"]):
        print("".join("".join("#" if glyphs[ord(c)][y][x] else "."
                              for x in range(spec["w"])) + " " for c in text))


def main(argv):
    if len(argv) >= 3 and argv[1] == "--preview":
        n = int(argv[2])
        spec = next(s for s in FONTS if s["n"] == n)
        text = argv[3] if len(argv) > 3 else "Ag`9;~"
        preview(spec, make(spec), text)
        return 0
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = [
        "/* Built-in bitmap fonts in the firmware's layout (see font_data.h).",
        " * GENERATED by tools/fonts/genfonts.py from Debian's font packages;",
        " * do not edit. Origins and licences are listed per font below and",
        " * in docs/gfx.md. */",
        '#include "font_data.h"',
        "",
    ]
    names = []
    for spec in FONTS:
        data = pack(spec, make(spec))
        name = "font%d_data" % spec["n"]
        names.append((spec["n"], name))
        out.append("/* Font %d, %dx%d: %s.\n * Licence: %s. */"
                   % (spec["n"], spec["w"], spec["h"], spec["origin"],
                      spec["licence"]))
        out.append("static const uint8_t %s[%d] = {" % (name, len(data)))
        for i in range(0, len(data), 12):
            out.append("    " + ", ".join("0x%02X" % v for v in data[i:i + 12])
                       + ",")
        out.append("};")
        out.append("")
    out.append("const uint8_t *const gfx_font_data[GFX_FONT_SLOTS + 1] = {")
    for n, name in names:
        out.append("    [%d] = %s," % (n, name))
    out.append("};")
    with open(argv[1], "w") as f:
        f.write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
