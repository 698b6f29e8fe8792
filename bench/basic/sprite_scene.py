"""bench/basic/sprite_scene.py DIR: writes DIR/sprite_scene.bas and its
expected output. 32 sprites of 16 x 16 on layer 1 bounce around the screen
for 60 frames (SPRITE NEXT for each, then one SPRITE MOVE: every sprite
hidden, its background restored, then redrawn over a fresh copy of what
is under it, with the collision check and SPRITE INTERRUPT running). The
checksum of the last frame is worked out here from the sprites' final
positions: the blue background with each sprite drawn in the order shown
(the last on top), as the SPRITE manual says MOVE redraws them; nothing
of raymite's is used."""
import sys

N, S, W, H, FRAMES = 32, 16, 320, 240, 60
RGB = {"BLUE": 0x0000FF, "RED": 0xFF0000, "GREEN": 0x00FF00, "YELLOW": 0xFFFF00,
       "CYAN": 0x00FFFF, "MAGENTA": 0xFF00FF, "WHITE": 0xFFFFFF}
COLS = ["RED", "GREEN", "YELLOW", "CYAN", "MAGENTA", "WHITE"]


def look(i):
    """sprite i (1..32): a 1-pixel border and a fill of two different colours"""
    return COLS[i % 6], COLS[(i * 5 + 1) % 6] if (i * 5 + 1) % 6 != i % 6 else COLS[(i + 3) % 6]


def start(i):
    return (i * 37) % (W - S), (i * 53) % (H - S), (1 + i % 3) * (1 if i % 2 else -1), \
        (1 + i % 2) * (1 if i % 4 < 2 else -1)


lines = [
    "' SPRITE speed: 32 sprites of 16 x 16 on one layer bounce for 60 frames;",
    "' each frame SPRITE NEXT moves every one, SPRITE MOVE redraws them all",
    "' (background restored, collisions checked, SPRITE INTERRUPT counting).",
    "' Expected output: bench/basic/sprite_scene.py's model of the last frame.",
    "OPTION EXPLICIT",
    "DIM INTEGER i, f, x, y, s, hits",
    "DIM INTEGER px(%d), py(%d), dx(%d), dy(%d)" % (N, N, N, N),
    "MODE 2",
    "CLS RGB(BLUE)",
]
for i in range(1, N + 1):
    b, f = look(i)
    bx, by = ((i - 1) % 16) * 20, ((i - 1) // 16) * 20
    lines.append("BOX %d, %d, 16, 16, 1, RGB(%s), RGB(%s)" % (bx, by, b, f))
    lines.append("SPRITE READ %d, %d, %d, 16, 16" % (i, bx, by))
lines.append("CLS RGB(BLUE)")
for i in range(1, N + 1):
    x, y, dx, dy = start(i)
    lines.append("px(%d) = %d : py(%d) = %d : dx(%d) = %d : dy(%d) = %d" % (i, x, i, y, i, dx, i, dy))
    lines.append("SPRITE SHOW %d, %d, %d, 1" % (i, x, y))
lines += [
    "SPRITE INTERRUPT collided",
    "FOR f = 1 TO %d" % FRAMES,
    "  FOR i = 1 TO %d" % N,
    "    px(i) = px(i) + dx(i) : IF px(i) < 0 OR px(i) > %d THEN dx(i) = -dx(i) : px(i) = px(i) + 2 * dx(i)" % (W - S),
    "    py(i) = py(i) + dy(i) : IF py(i) < 0 OR py(i) > %d THEN dy(i) = -dy(i) : py(i) = py(i) + 2 * dy(i)" % (H - S),
    "    SPRITE NEXT i, px(i), py(i)",
    "  NEXT",
    "  SPRITE MOVE",
    "NEXT",
    "FOR y = 0 TO 239 STEP 3 : FOR x = 0 TO 319 STEP 5",
    "  s = s + (PIXEL(x, y) MOD 9973)",
    "NEXT : NEXT",
    "PRINT s",
    "END",
    "SUB collided",
    "  hits = hits + 1",
    "END SUB",
]
pos = []
for i in range(1, N + 1):
    x, y, dx, dy = start(i)
    for _ in range(FRAMES):
        x += dx
        if x < 0 or x > W - S:
            dx = -dx
            x += 2 * dx
        y += dy
        if y < 0 or y > H - S:
            dy = -dy
            y += 2 * dy
    pos.append((x, y))
screen = [[RGB["BLUE"]] * W for _ in range(H)]
for i in range(1, N + 1):
    b, f = look(i)
    x0, y0 = pos[i - 1]
    for v in range(S):
        for u in range(S):
            edge = u in (0, S - 1) or v in (0, S - 1)
            screen[y0 + v][x0 + u] = RGB[b] if edge else RGB[f]
s = sum(screen[y][x] % 9973 for y in range(0, H, 3) for x in range(0, W, 5))
open(sys.argv[1] + "/sprite_scene.bas", "w").write("\n".join(lines) + "\n")
open(sys.argv[1] + "/sprite_scene.expected", "w").write(" %d\n" % s)
