#!/usr/bin/env python3
"""BLIT MEMORY, BLIT COMPRESSED and BLIT FLASH (BLIT_User_Manual.md): image
data built here is put in integer arrays (eight little-endian bytes an
element) or, for FLASH, in slot 1 with FLASH LOAD IMAGE, drawn at
positions on and off every edge, with and without a colour to skip, and
the screenshot compared pixel for pixel with this file's model. The model
works per image pixel from the manual's formats: a 4-byte header (16-bit
width, 16-bit height, little endian); packed pixels two a byte, the even
one low, rows not padded; run-length bytes with the colour in the high
nibble and the count in the low one, runs crossing rows, where (the
firmware's decoder, graphics/Blit.c read for behaviour) a count of 0
lasts 256 pixels but is skipped when it is the first byte; BLIT MEMORY
takes run-length data when bit 15 of either size is set; BLIT MEMORY332
(HDMI MODE 5) reads [count][value] RGB332 byte pairs. Then the error
texts: sizes too large for COMPRESSED, data that runs past its array,
flash areas outside the image, an erased slot.

usage: blit_mem.py RAYMITE
"""
import os
import struct
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402
from load_bmp import bmp  # noqa: E402
from run_pixels import decode_png, decode_png_rgb  # noqa: E402

W, H = 320, 240
BG = 3


def header(w, h):
    return struct.pack("<HH", w, h)


def packed(pix):
    if len(pix) & 1:
        pix = pix + [0]
    return bytes(pix[i] | pix[i + 1] << 4 for i in range(0, len(pix), 2))


def rle(runs):
    """runs: (colour, count 0..15) bytes as given."""
    return bytes(c << 4 | n for c, n in runs)


def rle_pixels(data, total):
    out, first = [], True
    for b in data:
        n = b & 15
        if n == 0:
            if first:
                first = False
                continue
            n = 256
        first = False
        out += [b >> 4] * n
        if len(out) >= total:
            break
    return out[:total]


def array_line(name, data):
    data = data + b"\0" * (-len(data) % 8)
    if len(data) < 16:  # two elements at least: DIM a%(0) is not allowed
        data += b"\0" * 8
    vals = [struct.unpack("<q", data[i:i + 8])[0] for i in range(0, len(data), 8)]
    return "DIM %s(%d) = (%s)" % (name, len(vals) - 1, ", ".join(str(v) for v in vals))


def draw(screen, pix, w, h, x0, y0, skip):
    for i, v in enumerate(pix[:w * h]):
        x, y = x0 + i % w, y0 + i // w
        if v != skip and 0 <= x < W and 0 <= y < H:
            screen[y][x] = v


RUNS = [0]


def run(exe, d, lines, shot=None):
    RUNS[0] += 1
    env = dict(os.environ, XDG_STATE_HOME=os.path.join(d, "state%d" % RUNS[0]))
    bas = os.path.join(d, "t.bas")
    with open(bas, "w") as f:
        f.write("\n".join(lines) + "\n")
    cmd = [exe, "--headless"] + (["--screenshot", shot] if shot else []) + [bas]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=60, cwd=d, env=env)


def main():
    exe = sys.argv[1]
    bad = 0
    with tempfile.TemporaryDirectory() as d:
        # images: a packed 7 x 5 (odd width: rows continue mid-byte), a
        # packed 8 x 3, run-length 13 x 6 with long and zero-count runs
        p1 = [(x * 3 + y * 5) % 16 for y in range(5) for x in range(7)]
        p2 = [(x + 2 * y) % 16 for y in range(3) for x in range(8)]
        runs = [(5, 0), (1, 3), (2, 15), (9, 1), (0, 4), (14, 7), (7, 0), (6, 2)]
        r1 = rle(runs) + rle([(4, 15)] * 30)
        arrays = {
            "p1%": header(7, 5) + packed(p1),
            "p2%": header(8, 3) + packed(p2),
            "r1%": header(13, 6) + r1,
            "r2%": header(13 | 0x8000, 6) + r1,     # BLIT MEMORY's flag
            "r3%": header(40, 10) + r1,             # runs over 256 pixels
        }
        pr1 = rle_pixels(r1, 13 * 6)
        pr3 = rle_pixels(r1, 400)
        blits = [  # (command, name, pixels, w, h, x, y, skip)
            ("MEMORY", "p1%", p1, 7, 5, 10, 10, -1),
            ("MEMORY", "p1%", p1, 7, 5, 31, 10, 0),
            ("MEMORY", "p1%", p1, 7, 5, -3, 100, 4),
            ("MEMORY", "p1%", p1, 7, 5, 316, 237, -1),
            ("MEMORY", "p2%", p2, 8, 3, 40, 10, -1),
            ("MEMORY", "p2%", p2, 8, 3, -5, -1, -1),
            ("COMPRESSED", "r1%", pr1, 13, 6, 60, 10, -1),
            ("COMPRESSED", "r1%", pr1, 13, 6, 80, 10, 2),
            ("COMPRESSED", "r1%", pr1, 13, 6, -6, 200, -1),
            ("COMPRESSED", "r1%", pr1, 13, 6, 311, -2, 14),
            ("MEMORY", "r2%", pr1, 13, 6, 100, 10, -1),
            ("COMPRESSED", "r3%", pr3, 40, 10, 120, 30, -1),
            ("MEMORY", "p1%", p1, 7, 5, 5000, 10, -1),
            ("COMPRESSED", "r1%", pr1, 13, 6, 0, -100, -1),
        ]
        lines = ["MODE 2", "CLS &H0040FF"]  # colour code 3
        lines += [array_line(k, v) for k, v in arrays.items()]
        screen = [[BG] * W for _ in range(H)]
        for cmd, name, pix, w, h, x, y, skip in blits:
            line = "BLIT %s PEEK(VARADDR %s()), %d, %d" % (cmd, name, x, y)
            if skip >= 0 or (x + y) % 2:
                line += ", %d" % skip
            lines.append(line)
            draw(screen, pix, w, h, x, y, skip)
        # BLIT FLASH from a 22 x 9 image into N and into F (then copied to
        # N); even, since FLASH LOAD IMAGE stores w / 2 bytes a row
        nominal = [0x000000, 0x0000FF, 0x004000, 0x0040FF, 0x008000, 0x0080FF, 0x00FF00,
                   0x00FFFF, 0xFF0000, 0xFF00FF, 0xFF4000, 0xFF40FF, 0xFF8000, 0xFF80FF,
                   0xFFFF00, 0xFFFFFF]
        img = [[(x * 7 + y * 3) % 16 for x in range(22)] for y in range(9)]
        with open(os.path.join(d, "img.bmp"), "wb") as f:
            f.write(bmp([[nominal[v] for v in row] for row in img], 24))
        lines.append('FLASH LOAD IMAGE 1, "img"')
        flashes = [  # (to, x1, y1, x2, y2, w, h, skip)
            ("N", 0, 0, 150, 100, 22, 9, -1),
            ("N", 3, 2, 180, 100, 11, 5, 0),
            ("N", 1, 1, 314, 236, 21, 8, 7),
            ("N", 4, 0, -2, 150, 10, 9, -1),
            ("N", 0, 0, 20, 20, 0, 5, -1),
        ]
        for to, x1, y1, x2, y2, w, h, skip in flashes:
            lines.append("BLIT FLASH 1, %s, %d, %d, %d, %d, %d, %d%s" % (
                to, x1, y1, x2, y2, w, h, ", %d" % skip if skip >= 0 else ""))
            for r in range(h):
                for c in range(w):
                    v = img[y1 + r][x1 + c]
                    x, y = x2 + c, y2 + r
                    if v != skip and 0 <= x < W and 0 <= y < H:
                        screen[y][x] = v
        lines += ["FRAMEBUFFER CREATE", "FRAMEBUFFER WRITE F", "CLS 0",
                  "BLIT FLASH 1, F, 2, 3, 5, 5, 15, 6", "FRAMEBUFFER WRITE N",
                  "BLIT FRAMEBUFFER F, N, 0, 0, 200, 150, 30, 20"]
        for r in range(20):
            for c in range(30):
                v = img[3 + r - 5][2 + c - 5] if 5 <= c < 20 and 5 <= r < 11 else 0
                screen[150 + r][200 + c] = v
        shot = os.path.join(d, "s.png")
        r = run(exe, d, lines, shot)
        if r.returncode != 0:
            bad += 1
            print("drawing run: exit %d %s" % (r.returncode, r.stdout + r.stderr))
        else:
            gw, gh, got = decode_png(shot)
            diff = [(x, y, got[y][x], screen[y][x]) for y in range(H) for x in range(W)
                    if got[y][x] != screen[y][x]]
            if diff:
                bad += 1
                print("%d pixels differ; first %s" % (len(diff), ", ".join(
                    "(%d,%d) got %d want %d" % t for t in diff[:8])))
        # BLIT MEMORY332 on the HDMI edition's MODE 5 (RGB332): [count][value]
        # byte pairs, runs crossing rows, count 0 no pixel, skip an RGB332 value
        from editions import FORMATS
        store, _, show = FORMATS["332"]
        pairs = [(3, 0xE0), (0, 0x1C), (20, 0x03), (7, 0xFF), (1, 0x92), (255, 0x49)]
        d332 = bytes(v for p in pairs for v in p)
        arr = header(11, 5) + d332
        lines332 = ["MODE 5", "CLS &H00FF00", array_line("m%", arr)]
        want332 = [[store(0x00FF00)] * W for _ in range(H)]
        pix332 = []
        for n, v in pairs:
            pix332 += [v] * n
        for x0, y0, skip in [(10, 10, -1), (30, 10, 0x03), (-4, 100, -1), (313, 237, 0xFF)]:
            lines332.append("BLIT MEMORY332 PEEK(VARADDR m%%()), %d, %d%s" % (
                x0, y0, ", %d" % skip if skip >= 0 else ""))
            for i, v in enumerate(pix332[:55]):
                x, y = x0 + i % 11, y0 + i // 11
                if v != skip and 0 <= x < W and 0 <= y < H:
                    want332[y][x] = (v >> 5, (v >> 2) & 7, v & 3)
        shot = os.path.join(d, "s332.png")
        bas = os.path.join(d, "t.bas")
        with open(bas, "w") as f:
            f.write("\n".join(lines332) + "\n")
        r = subprocess.run([exe, "--headless", "--edition", "hdmi", "--screenshot", shot, bas],
                           capture_output=True, text=True, timeout=60, cwd=d)
        if r.returncode != 0:
            bad += 1
            print("MEMORY332 run: exit %d %s" % (r.returncode, r.stdout + r.stderr))
        else:
            gw, gh, got = decode_png_rgb(shot)
            diff = [(x, y) for y in range(H) for x in range(W) if got[y][x] != show(want332[y][x])]
            if diff:
                bad += 1
                print("MEMORY332: %d pixels differ; first %s" % (len(diff), diff[:5]))
        for args, lines, msg in [
                (["--edition", "hdmi"], ["MODE 2", "BLIT MEMORY332 0, 0, 0"], "Only available with an RGB332 display"),
                ([], ["BLIT MEMORY332 0, 0, 0"], "Only available with an RGB332 display"),
                (["--edition", "hdmi"], ["MODE 5", array_line("m%", header(321, 1) + d332),
                                         "BLIT MEMORY332 PEEK(VARADDR m%()), 0, 0"], "Invalid dimensions, w=321, h=1"),
                (["--edition", "hdmi"], ["MODE 5", array_line("m%", header(11, 5) + d332),
                                         "BLIT MEMORY332 PEEK(VARADDR m%()), 0, 0, -1"], "-1 is invalid (valid is 0 to 255)"),
                (["--edition", "hdmi"], ["MODE 5", array_line("m%", header(100, 100) + d332),
                                         "BLIT MEMORY332 PEEK(VARADDR m%()), 0, 0"], "is not in a variable")]:
            with open(bas, "w") as f:
                f.write("\n".join(lines) + "\n")
            r = subprocess.run([exe, "--headless"] + args + [bas], capture_output=True, text=True,
                               timeout=60, cwd=d)
            if msg not in r.stdout + r.stderr:
                bad += 1
                print("%s: want %r, got %r" % (lines[-1], msg, r.stdout + r.stderr))
        # refusals
        short = header(7, 5) + packed(p1)[:12]  # 16 bytes of the 22 needed
        cut = header(13, 6) + rle([(1, 1)] * 12)  # 16 bytes, 12 pixels of 78
        errs = [
            ([array_line("a%", header(321, 2) + r1), "BLIT COMPRESSED PEEK(VARADDR a%()), 0, 0"],
             "Invalid dimensions, w=321, h=2"),
            ([array_line("a%", header(2, 241) + r1), "BLIT COMPRESSED PEEK(VARADDR a%()), 0, 0"],
             "Invalid dimensions, w=2, h=241"),
            ([array_line("a%", short), "BLIT MEMORY PEEK(VARADDR a%()), 0, 0"], None),
            ([array_line("a%", cut), "BLIT COMPRESSED PEEK(VARADDR a%()), 0, 0"], None),
            (["BLIT MEMORY 12345, 0, 0"], "Address &H00003039 is the boot ROM: not simulated"),
            (["BLIT MEMORY &H50000000, 0, 0"], "Address &H50000000 is hardware: needs a PicoMite"),
            ([array_line("a%", header(2, 2) + b"\x12"), "BLIT MEMORY PEEK(VARADDR a%()), 0, 0, 16"],
             "16 is invalid (valid is -1 to 15)"),
            (["BLIT MEMORY 0, 0"], "Invalid syntax"),
            (["BLIT MEMORY 0, 0, 0, 0, 0"], "Argument count"),
            (["BLIT COMPRESSED 0, 0, 0, 0, 0"], "Argument count"),
            (["BLIT FLASH 1, N, 0, 0, 0, 0, 1, 1"], "Invalid Image"),
            (["BLIT FLASH 4, N, 0, 0, 0, 0, 1, 1"], "4 is invalid (valid is 1 to 3)"),
            (['FLASH LOAD IMAGE 1, "img"', "BLIT FLASH 1, N, 1, 0, 0, 0, 22, 1"], "Number out of bounds"),
            (['FLASH LOAD IMAGE 1, "img"', "BLIT FLASH 1, N, 0, 1, 0, 0, 1, 9"], "Number out of bounds"),
            (['FLASH LOAD IMAGE 1, "img"', "BLIT FLASH 1, N, -1, 0, 0, 0, 1, 1"], "Number out of bounds"),
            (['FLASH LOAD IMAGE 1, "img"', "BLIT FLASH 1, X, 0, 0, 0, 0, 1, 1"], "Invalid syntax"),
            (['FLASH LOAD IMAGE 1, "img"', "BLIT FLASH 1, N, 0, 0, 0, 0, 1, 1, 16"], "16 is invalid (valid is -1 to 15)"),
            (["BLIT FLASH 1, N, 0, 0, 0, 0, 1"], "Invalid syntax"),
            (["BLIT FLASH 1, N, 0, 0, 0, 0, 1, 1, 1, 1"], "Argument count"),
        ]
        for lines, msg in errs:
            r = run(exe, d, ["MODE 2"] + lines + ['PRINT "drawn"'])
            out = r.stdout + r.stderr
            if msg is None:  # past the array's end: the model's error, nothing drawn
                ok = "is not in a variable" in out and "drawn" not in out
            else:
                ok = "Error : " + msg in out
            if not ok:
                bad += 1
                print("%s: want %r, got %r" % (lines[-1], msg, out))
    print("blit_mem: %d problem(s)" % bad)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
