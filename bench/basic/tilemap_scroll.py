"""bench/basic/tilemap_scroll.py DIR: writes DIR/tilemap_scroll.bas and its
expected output, the checksum worked out by a per-pixel model of TILEMAP
DRAW (the rule of tests/pixels/tilemap.py), not by raymite."""
import sys
COLS, ROWS, T = 40, 30, 16
# tile t (1..8): a 1-pixel border in BORDER[t], the inside in FILL[t]
NAMES = ["RED", "GREEN", "YELLOW", "CYAN", "MAGENTA", "WHITE", "BLACK", "RED"]
FILLS = ["GREEN", "YELLOW", "CYAN", "MAGENTA", "WHITE", "BLACK", "RED", "CYAN"]
RGB = {"BLACK": 0, "RED": 0xFF0000, "GREEN": 0x00FF00, "BLUE": 0x0000FF, "YELLOW": 0xFFFF00,
       "CYAN": 0x00FFFF, "MAGENTA": 0xFF00FF, "WHITE": 0xFFFFFF}


def cell(c, r):
    return 0 if (c + 2 * r) % 7 == 0 else 1 + (c * 3 + r * 5) % 8


FRAMES = 60
lines = [
    "' TILEMAP speed: a full-screen map of 16 x 16 tiles (40 x 30 cells) scrolled",
    "' diagonally for 60 frames into F and copied to N; prints a pixel checksum.",
    "' Expected output: bench/basic/tilemap_scroll.py's per-pixel model.",
    "OPTION EXPLICIT",
    "DIM INTEGER t, f, x, y, s",
    "MODE 2",
    "CLS",
]
for t in range(8):
    lines.append("BOX %d, %d, 16, 16, 1, RGB(%s), RGB(%s)" % ((t % 4) * 16, (t // 4) * 16,
                                                           NAMES[t], FILLS[t]))
lines += [
    'SAVE IMAGE "A:/tm_bench.bmp", 0, 0, 64, 32',
    'FLASH LOAD IMAGE 1, "A:/tm_bench.bmp", O',
    "TILEMAP CREATE world, 1, 1, 16, 16, 4, %d, %d" % (COLS, ROWS),
    "FRAMEBUFFER CREATE",
    "FRAMEBUFFER WRITE F",
    "FOR f = 0 TO %d" % (FRAMES - 1),
    "  CLS RGB(BLUE)",
    "  TILEMAP DRAW 1, F, f * 5, f * 3, 0, 0, 320, 240",
    "  FRAMEBUFFER COPY F, N",
    "NEXT",
    "FOR y = 0 TO 239 STEP 5 : FOR x = 0 TO 319 STEP 7",
    "  s = s + (PIXEL(x, y) MOD 9973)",
    "NEXT : NEXT",
    "PRINT s",
    "END",
    "world:",
]
for r in range(ROWS):
    lines.append("DATA " + ",".join(str(cell(c, r)) for c in range(COLS)))
vx, vy = (FRAMES - 1) * 5, (FRAMES - 1) * 3
s = 0
for y in range(0, 240, 5):
    for x in range(0, 320, 7):
        wx, wy = x + vx, y + vy
        c, r = wx // T, wy // T
        v = RGB["BLUE"]
        if c < COLS and r < ROWS and cell(c, r):
            t = cell(c, r) - 1
            u, w = wx % T, wy % T
            v = RGB[NAMES[t]] if u in (0, 15) or w in (0, 15) else RGB[FILLS[t]]
        s += v % 9973
open(sys.argv[1] + "/tilemap_scroll.bas", "w").write("\n".join(lines) + "\n")
open(sys.argv[1] + "/tilemap_scroll.expected", "w").write(" %d\n" % s)
