#!/usr/bin/env python3
"""TILEMAP (the firmware's docs/TILEMAP_User_Manual.md): a tile set BMP built
here is put in flash slot 1 with FLASH LOAD IMAGE, a map of known tiles
(with empty cells and a tile beyond the picture) is drawn at sub-tile view
offsets, with viewports clipped at the screen's edges, negative views and
screen positions, transparency, into N and through F; then tile sprites,
also off the edges and with the 16-bit coordinate wrap. The screenshot is
compared pixel for pixel with the model below, which works per screen
pixel (world pixel -> cell -> tile -> tile set pixel), not per tile as
raymite does. Then the functions (TILE, COLLISION with and without a mask,
ATTR, VIEWX/VIEWY after SCROLL's clamping, COLS, ROWS, SPRITE X/Y/TILE/W/H/HIT)
against values worked out by hand from the map, and the error texts.

usage: tilemap.py RAYMITE
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402
from load_bmp import bmp  # noqa: E402
from run_pixels import decode_png  # noqa: E402

W, H = 320, 240
TW, TH, TPR = 8, 6, 4          # tiles 8 x 6, four across: the picture is 32 x 18
COLS, ROWS = 10, 7
COLOURS = [0x000000, 0xFF0000, 0x00FF00, 0x0000FF, 0xFFFF00, 0x00FFFF, 0xFF00FF,
           0xFFFFFF, 0x804000, 0x408080, 0x7F7F7F, 0xC0C0C0, 0x004000, 0x008000,
           0xFF8000, 0x123456]

# the picture: every pixel of every tile different from its neighbours
PIC = [[COLOURS[(x * 3 + y * 5 + (y // TH) * 7 + (x // TW) * 11) % 16] for x in range(32)]
       for y in range(18)]
IDX = [[fwdraw.rgb121(c) for c in row] for row in PIC]

# the map: 0 = empty, 13 is a tile beyond the 12 of the picture
MAP = [
    [1, 2, 3, 4, 5, 6, 7, 8, 9, 10],
    [11, 12, 0, 0, 1, 2, 0, 3, 4, 5],
    [6, 0, 7, 8, 9, 0, 10, 11, 12, 13],
    [1, 1, 1, 0, 0, 0, 2, 2, 2, 2],
    [3, 0, 3, 0, 3, 0, 3, 0, 3, 0],
    [12, 11, 10, 9, 8, 7, 6, 5, 4, 3],
    [2, 1, 0, 65535, 1, 2, 3, 4, 5, 6],
]

# TILEMAP DRAW id, dest, vx, vy, sx, sy, vw, vh [, transparent]
DRAWS = [
    ("N", 0, 0, 0, 0, 80, 42, None),        # the whole map at the corner
    ("N", 13, 5, 100, 10, 37, 29, None),    # sub-tile offsets, a viewport inside
    ("N", -20, -9, 150, 10, 90, 70, 0),     # a view left of / above the map, colour 0 clear
    ("N", 40, 20, 290, 215, 64, 64, None),  # clipped by the right and bottom edges
    ("N", 5, 3, -7, -4, 50, 40, 7),         # a screen position off the top left
    ("F", 3, 1, 20, 120, 77, 41, 10),       # into F, copied to N at the end
    ("N", 0, 0, 200, 100, 3840, 2160, None),  # a viewport far bigger than the screen
]

# TILEMAP SPRITE CREATE id, 1, tile, x, y (drawn with transparency 4)
SPRITES = [(1, 5, 240, 200), (2, 12, 316, 100), (3, 7, -3, 236), (5, 1, 65536 + 250, 60),
           (4, 9, 245, 203)]
SPR_TR = 4


RUNS = [0]


def fresh_run(d, args, **kw):
    """raymite with its own erased flash slots (XDG_STATE_HOME in d), so no
    run sees what an earlier one (or the user) left in the slots."""
    RUNS[0] += 1
    env = dict(os.environ, XDG_STATE_HOME=os.path.join(d, "state%d" % RUNS[0]))
    return subprocess.run(args, env=env, **kw)


def tile_pixel(tile, u, v):
    """The picture's index for pixel (u, v) of tile, or None beyond it."""
    x = (tile - 1) % TPR * TW + u
    y = (tile - 1) // TPR * TH + v
    if 0 <= x < 32 and 0 <= y < 18:
        return IDX[y][x]
    return None


def draw_model(buf, vx, vy, sx, sy, vw, vh, tr):
    for y in range(max(sy, 0), min(sy + vh, H)):
        for x in range(max(sx, 0), min(sx + vw, W)):
            wx, wy = x - sx + vx, y - sy + vy
            c, r = wx // TW, wy // TH
            if not (0 <= c < COLS and 0 <= r < ROWS) or MAP[r][c] == 0:
                continue
            p = tile_pixel(MAP[r][c], wx % TW, wy % TH)
            if p is not None and p != tr:
                buf[y][x] = p


def s16(v):
    v &= 0xFFFF
    return v - 65536 if v >= 32768 else v


def main():
    exe = sys.argv[1]
    bad = 0
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "tiles.bmp"), "wb") as f:
            f.write(bmp(PIC, 24))
        n = [[0] * W for _ in range(H)]
        fb = [[0] * W for _ in range(H)]
        lines = ["MODE 2", "CLS", "FRAMEBUFFER CREATE",
                 'FLASH LOAD IMAGE 1, "tiles"',
                 "TILEMAP CREATE world, 1, 1, %d, %d, %d, %d, %d" % (TW, TH, TPR, COLS, ROWS)]
        for dest, vx, vy, sx, sy, vw, vh, tr in DRAWS:
            lines.append("TILEMAP DRAW 1, %s, %d, %d, %d, %d, %d, %d%s"
                         % (dest, vx, vy, sx, sy, vw, vh, "" if tr is None else ", %d" % tr))
            draw_model(n if dest == "N" else fb, vx, vy, sx, sy, vw, vh,
                       -1 if tr is None else tr)
        for sid, tile, x, y in SPRITES:
            lines.append("TILEMAP SPRITE CREATE %d, 1, %d, %d, %d" % (sid, tile, x, y))
        lines.append("TILEMAP SPRITE DRAW N, %d" % SPR_TR)
        for sid, tile, x, y in sorted(SPRITES):
            x, y = s16(x), s16(y)
            for v in range(TH):
                for u in range(TW):
                    p = tile_pixel(tile, u, v)
                    if p is not None and p != SPR_TR and 0 <= x + u < W and 0 <= y + v < H:
                        n[y + v][x + u] = p
        # F over N where F's pixels are not 0 would need a layer; COPY a band
        lines.append("BLIT FRAMEBUFFER F, N, 0, 120, 0, 120, 100, 45")
        for y in range(120, 165):
            n[y][0:100] = fb[y][0:100]
        lines += ["END", "world:"]
        for row in MAP:
            lines.append("DATA " + ", ".join(str(v) for v in row))
        bas = os.path.join(d, "prog.bas")
        png = os.path.join(d, "shot.png")
        with open(bas, "w") as f:
            f.write("\n".join(lines) + "\n")
        r = fresh_run(d, [exe, "--headless", "--screenshot", png, bas],
                           capture_output=True, text=True, timeout=60)
        if r.returncode != 0:
            print("draw run failed:", r.stdout, r.stderr)
            return 1
        w, h, got = decode_png(png)
        diffs = [(x, y) for y in range(H) for x in range(W) if got[y][x] != n[y][x]]
        if (w, h) != (W, H) or diffs:
            x, y = diffs[0] if diffs else (0, 0)
            print("draw: %d pixels differ, first at (%d, %d): got %d want %d"
                  % (len(diffs), x, y, got[y][x], n[y][x]))
            bad += 1
        bad += functions(exe, d)
        bad += errors(exe, d)
    print("tilemap: %s" % ("FAIL" if bad else "ok"))
    return 1 if bad else 0


# The functions, each line with its value worked out from MAP by hand.
QUERIES = [
    ("TILEMAP(TILE 1, 0, 0)", 1),
    ("TILEMAP(TILE 1, 7, 5)", 1),
    ("TILEMAP(TILE 1, 8, 5)", 2),
    ("TILEMAP(TILE 1, 79, 41)", 6),            # last pixel of the map: cell (9, 6)
    ("TILEMAP(TILE 1, 80, 0)", 0),             # right of the map
    ("TILEMAP(TILE 1, -1, 0)", 0),             # left of it (floor division)
    ("TILEMAP(TILE 1, 0, 42)", 0),
    ("TILEMAP(TILE 1, 3 * 8 + 1, 6 * 6)", 65535),
    ("TILEMAP(TILE 1, 2 * 8, 1 * 6)", 0),      # an empty cell
    ("TILEMAP(COLLISION 1, 16, 6, 16, 6)", 0),   # cells (2,1), (3,1): both empty
    ("TILEMAP(COLLISION 1, 16, 6, 17, 6)", 1),   # reaches (4,1) = 1
    ("TILEMAP(COLLISION 1, 17, 7, 16, 6)", 1),   # (2..4, 1..2): row 1 first
    ("TILEMAP(COLLISION 1, 17, 7, 8, 6)", 7),    # (2..3, 1..2): row 1 empty, then 7
    ("TILEMAP(COLLISION 1, 24, 18, 24, 6)", 0),  # (3..5, 3) empty
    ("TILEMAP(COLLISION 1, -100, -100, 101, 101)", 1),
    ("TILEMAP(COLLISION 1, 0, 0, 0, 10)", 0),
    ("TILEMAP(COLLISION 1, 0, 0, 80, 42, 2)", 11),  # attr of 11 has bit 1 first
    ("TILEMAP(COLLISION 1, 0, 0, 80, 42, 4)", 0),   # no tile has bit 2
    ("TILEMAP(COLLISION 1, 0, 0, 80, 42, 1)", 1),
    ("TILEMAP(COLLISION 1, 8, 0, 72, 42, 1)", 3),   # 2 is not solid, 3 is
    ("TILEMAP(COLLISION 1, 72, 12, 8, 6, 3)", 0),   # tile 13: beyond the table
    ("TILEMAP(ATTR 1, 1)", 1),
    ("TILEMAP(ATTR 1, 2)", 0),
    ("TILEMAP(ATTR 1, 11)", 3),
    ("TILEMAP(ATTR 1, 12)", 0),                     # beyond the 11 entries
    ("TILEMAP(COLS 1)", COLS),
    ("TILEMAP(ROWS 1)", ROWS),
]

# attributes of tiles 1..11: 1 solid, 3 solid, 11 solid + bit 1, 7 bit 3
ATTRS = [1, 0, 1, 0, 0, 0, 8, 0, 0, 0, 3]

# (statement, VIEWX, VIEWY): screen 320 x 240, map 80 x 42 pixels is smaller
# than the screen, so SCROLL clamps only at 0; the 8 x 6 tiles of a 100 x 60
# map (800 x 360 pixels) clamp at 480, 120
VIEWS = [
    ("TILEMAP VIEW 1, 33, -7", 33, -7),
    ("TILEMAP SCROLL 1, 5, 2", 38, 0),
    ("TILEMAP SCROLL 1, -50, 10", 0, 10),
    ("TILEMAP DRAW 1, N, 17, 19, 0, 0, 8, 8", 17, 19),
    ("TILEMAP SCROLL 2, 1000, 1000", 480, 120),
    ("TILEMAP SCROLL 2, -481, -5", 0, 115),
]


def mm(*vals):
    """PRINT a; b; ... as MMBasic prints numbers (a blank before each one
    that is not negative), without the leading blank."""
    return "".join((" " if v >= 0 else "") + str(v) for v in vals).strip()


def functions(exe, d):
    lines = ["MODE 2", 'FLASH LOAD IMAGE 2, "tiles"',
             "TILEMAP CREATE world, 1, 2, %d, %d, %d, %d, %d" % (TW, TH, TPR, COLS, ROWS),
             "TILEMAP CREATE big, 2, 2, 8, 6, 4, 100, 60",
             "READ first", "TILEMAP ATTR attrs, 1, %d" % len(ATTRS), "READ second",
             "PRINT first; second"]
    want = [mm(MAP[0][0], MAP[0][1])]  # READ carries on where it was
    for q, v in QUERIES:
        lines.append("PRINT %s" % q)
        want.append("%d" % v)
    for st, vx, vy in VIEWS:
        n = st.split(",")[0].split()[-1]
        lines.append(st)
        lines.append("PRINT TILEMAP(VIEWX %s); TILEMAP(VIEWY %s)" % (n, n))
        want.append(mm(vx, vy))
    # sprites: positions keep 16 bits; W/H are the map's tile size
    lines += ["TILEMAP SPRITE CREATE 1, 1, 5, 100, 50",
              "TILEMAP SPRITE CREATE 2, 1, 6, 107, 55",
              "TILEMAP SPRITE CREATE 3, 1, 6, 108, 50",
              "TILEMAP SPRITE CREATE 4, 1, 6, 70000, -40000",
              "PRINT TILEMAP(SPRITE HIT 1, 2); TILEMAP(SPRITE HIT 1, 3); TILEMAP(SPRITE HIT 2, 1)",
              "TILEMAP SPRITE MOVE 2, 100, 56",
              "PRINT TILEMAP(SPRITE HIT 1, 2)",
              "TILEMAP SPRITE SET 1, 9",
              "PRINT TILEMAP(SPRITE X 4); TILEMAP(SPRITE Y 4); TILEMAP(SPRITE TILE 1)",
              "PRINT TILEMAP(SPRITE W 1); TILEMAP(SPRITE H 1)",
              "TILEMAP SET 1, 9, 6, 0",
              "PRINT TILEMAP(TILE 1, 79, 41)",
              "TILEMAP DESTROY 2",
              "ON ERROR SKIP", "PRINT TILEMAP(COLS 2)", "PRINT MM.ERRMSG$",
              "TILEMAP SPRITE DESTROY 1",
              "ON ERROR SKIP", "PRINT TILEMAP(SPRITE X 1)", "PRINT MM.ERRMSG$",
              "TILEMAP CLOSE",
              "ON ERROR SKIP", "PRINT TILEMAP(SPRITE X 2)", "PRINT MM.ERRMSG$",
              "END", "world:"]
    want += [mm(1, 0, 1), "0", mm(s16(70000), s16(-40000), 9), mm(TW, TH), "0"]
    for row in MAP:
        lines.append("DATA " + ", ".join(str(v) for v in row))
    lines.append("big:")
    for k in range(120):
        lines.append("DATA " + ", ".join(["1"] * 50))
    lines.append("attrs:")
    lines.append("DATA " + ", ".join(str(v) for v in ATTRS))
    bas = os.path.join(d, "fun.bas")
    with open(bas, "w") as f:
        f.write("\n".join(lines) + "\n")
    r = fresh_run(d, [exe, "--headless", bas], capture_output=True, text=True, timeout=60)
    got = [ln.strip() for ln in r.stdout.splitlines()]
    errs = [ln for ln in got if "not created" in ln]
    fixed = [ln for ln in got if "not created" not in ln]
    bad = 0
    if fixed != want:
        print("functions: got", fixed, "want", want, r.stderr)
        bad += 1
    if len(errs) != 3 or not all(e.endswith(t) for e, t in
                                 zip(errs, ["Tilemap 2 not created", "Sprite 1 not created",
                                            "Sprite 2 not created"])):
        print("functions: errors", errs, r.stderr)
        bad += 1
    return bad


# (program lines, error text): each must end the run with "Error : text"
ERRORS = [
    (["MODE 1", "TILEMAP CLOSE"], "Requires RGB121 mode (MODE 2/3)"),
    (["MODE 2", "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2, 2", "m:", "DATA 1,2,3,4"],
     "Invalid flash image in slot 1"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2, 2",
      "m:", "DATA 1,2,3"], "Not enough DATA for tilemap (need 4, found 3)"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE nolabel, 1, 1, 8, 8, 4, 2, 2"],
     "Cannot find label"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', 'TILEMAP CREATE "m", 1, 1, 8, 8, 4, 2, 2'],
     "Expected label"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2",
      "m:", "DATA 1"], "Invalid syntax"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2, 2, 9",
      "m:", "DATA 1"], "Invalid syntax"),
    (["MODE 2", "TILEMAP CREATE m, 5, 1, 8, 8, 4, 2, 2"], "5 is invalid (valid is 1 to 4)"),
    (["MODE 2", "TILEMAP CREATE m, 1, 4, 8, 8, 4, 2, 2"], "4 is invalid (valid is 1 to 3)"),
    (["MODE 2", "TILEMAP CREATE m, 1, 1, 257, 8, 4, 2, 2"],
     "257 is invalid (valid is 1 to 256)"),
    (["MODE 2", "TILEMAP CREATE m, 1, 1, 8, 8, 4, 10001, 2"],
     "10001 is invalid (valid is 1 to 10000)"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 10000, 10000",
      "m:", "DATA 1"],
     "Not enough memory"),
    (["MODE 2", "TILEMAP DRAW 1, N, 0, 0, 0, 0, 10, 10"], "Tilemap 1 not created"),
    (["MODE 2", "TILEMAP SET 3, 0, 0, 1"], "Tilemap 3 not created"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2, 2",
      "TILEMAP SET 1, 2, 0, 1", "m:", "DATA 1,2,3,4"], "2 is invalid (valid is 0 to 1)"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2, 2",
      "TILEMAP DRAW 1, X, 0, 0, 0, 0, 10, 10", "m:", "DATA 1,2,3,4"], "Invalid syntax"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2, 2",
      "TILEMAP DRAW 1, N, 0, 0, 0, 0, 10", "m:", "DATA 1,2,3,4"], "Invalid syntax"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2, 2",
      "TILEMAP DRAW 1, N, 0, 0, 0, 0, 10, 10, 16", "m:", "DATA 1,2,3,4"],
     "16 is invalid (valid is -1 to 15)"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', "TILEMAP CREATE m, 1, 1, 8, 8, 4, 2, 2",
      "TILEMAP DRAW 1, N, 0, 0, 0, 0, 0, 10", "m:", "DATA 1,2,3,4"],
     "0 is invalid (valid is 1 to 3840)"),
    (["MODE 2", "TILEMAP SPRITE CREATE 1, 1, 1, 0, 0"], "Tilemap 1 not created"),
    (["MODE 2", "TILEMAP SPRITE CREATE 65, 1, 1, 0, 0"], "65 is invalid (valid is 1 to 64)"),
    (["MODE 2", "TILEMAP SPRITE MOVE 3, 0, 0"], "Sprite 3 not created"),
    (["MODE 2", "TILEMAP SPRITE DRAW N"], "Invalid syntax"),
    (["MODE 2", "TILEMAP SPRITE JUMP 1"], "Invalid syntax"),
    (["MODE 2", "TILEMAP FROB 1"], "Invalid syntax"),
    (["PRINT TILEMAP(TILE 1, 0)"], "Invalid syntax"),
    (["PRINT TILEMAP(COLS 1)"], "Tilemap 1 not created"),
    (["PRINT TILEMAP(SPRITE HIT 1, 2)"], "Sprite 1 not created"),
    (["PRINT TILEMAP(WIDTH 1)"], "Invalid syntax"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles"', 'FLASH LOAD IMAGE 1, "tiles"'],
     "Already programmed"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "nosuch"'], "Could not find the file"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "tiles", X'], "Invalid syntax"),
    (["MODE 2", 'FLASH LOAD IMAGE 0, "tiles"'], "0 is invalid (valid is 1 to 3)"),
    (["MODE 2", 'FLASH LOAD IMAGE 1, "notbmp"'], "BMP: Invalid file signature (not a BMP file)"),
]


def errors(exe, d):
    with open(os.path.join(d, "notbmp.bmp"), "wb") as f:
        f.write(b"GIF89a" + b"\0" * 60)
    bad = 0
    for k, (lines, msg) in enumerate(ERRORS):
        bas = os.path.join(d, "err%d.bas" % k)
        with open(bas, "w") as f:
            f.write("\n".join(lines) + "\n")
        r = fresh_run(d, [exe, "--headless", bas], capture_output=True, text=True,
                           timeout=60)
        if "Error : " + msg not in r.stdout + r.stderr:
            print("error case %d %r: want %r, got %r %r" % (k, lines, msg, r.stdout, r.stderr))
            bad += 1
    # overwriting with O works, and a second load replaces the tile set
    bas = os.path.join(d, "ow.bas")
    with open(bas, "w") as f:
        f.write('MODE 2\nFLASH LOAD IMAGE 1, "tiles"\nFLASH LOAD IMAGE 1, "tiles", O\n'
                'FLASH LOAD IMAGE 1, "tiles", OVERWRITE\nPRINT "ok"\n')
    r = fresh_run(d, [exe, "--headless", bas], capture_output=True, text=True, timeout=60)
    if r.stdout.strip() != "ok":
        print("overwrite:", r.stdout, r.stderr)
        bad += 1
    return bad


if __name__ == "__main__":
    sys.exit(main())
