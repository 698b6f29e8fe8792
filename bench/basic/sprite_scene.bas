' SPRITE speed: 32 sprites of 16 x 16 on one layer bounce for 60 frames;
' each frame SPRITE NEXT moves every one, SPRITE MOVE redraws them all
' (background restored, collisions checked, SPRITE INTERRUPT counting).
' Expected output: bench/basic/sprite_scene.py's model of the last frame.
OPTION EXPLICIT
DIM INTEGER i, f, x, y, s, hits
DIM INTEGER px(32), py(32), dx(32), dy(32)
MODE 2
CLS RGB(BLUE)
BOX 0, 0, 16, 16, 1, RGB(GREEN), RGB(RED)
SPRITE READ 1, 0, 0, 16, 16
BOX 20, 0, 16, 16, 1, RGB(YELLOW), RGB(WHITE)
SPRITE READ 2, 20, 0, 16, 16
BOX 40, 0, 16, 16, 1, RGB(CYAN), RGB(MAGENTA)
SPRITE READ 3, 40, 0, 16, 16
BOX 60, 0, 16, 16, 1, RGB(MAGENTA), RGB(CYAN)
SPRITE READ 4, 60, 0, 16, 16
BOX 80, 0, 16, 16, 1, RGB(WHITE), RGB(YELLOW)
SPRITE READ 5, 80, 0, 16, 16
BOX 100, 0, 16, 16, 1, RGB(RED), RGB(GREEN)
SPRITE READ 6, 100, 0, 16, 16
BOX 120, 0, 16, 16, 1, RGB(GREEN), RGB(RED)
SPRITE READ 7, 120, 0, 16, 16
BOX 140, 0, 16, 16, 1, RGB(YELLOW), RGB(WHITE)
SPRITE READ 8, 140, 0, 16, 16
BOX 160, 0, 16, 16, 1, RGB(CYAN), RGB(MAGENTA)
SPRITE READ 9, 160, 0, 16, 16
BOX 180, 0, 16, 16, 1, RGB(MAGENTA), RGB(CYAN)
SPRITE READ 10, 180, 0, 16, 16
BOX 200, 0, 16, 16, 1, RGB(WHITE), RGB(YELLOW)
SPRITE READ 11, 200, 0, 16, 16
BOX 220, 0, 16, 16, 1, RGB(RED), RGB(GREEN)
SPRITE READ 12, 220, 0, 16, 16
BOX 240, 0, 16, 16, 1, RGB(GREEN), RGB(RED)
SPRITE READ 13, 240, 0, 16, 16
BOX 260, 0, 16, 16, 1, RGB(YELLOW), RGB(WHITE)
SPRITE READ 14, 260, 0, 16, 16
BOX 280, 0, 16, 16, 1, RGB(CYAN), RGB(MAGENTA)
SPRITE READ 15, 280, 0, 16, 16
BOX 300, 0, 16, 16, 1, RGB(MAGENTA), RGB(CYAN)
SPRITE READ 16, 300, 0, 16, 16
BOX 0, 20, 16, 16, 1, RGB(WHITE), RGB(YELLOW)
SPRITE READ 17, 0, 20, 16, 16
BOX 20, 20, 16, 16, 1, RGB(RED), RGB(GREEN)
SPRITE READ 18, 20, 20, 16, 16
BOX 40, 20, 16, 16, 1, RGB(GREEN), RGB(RED)
SPRITE READ 19, 40, 20, 16, 16
BOX 60, 20, 16, 16, 1, RGB(YELLOW), RGB(WHITE)
SPRITE READ 20, 60, 20, 16, 16
BOX 80, 20, 16, 16, 1, RGB(CYAN), RGB(MAGENTA)
SPRITE READ 21, 80, 20, 16, 16
BOX 100, 20, 16, 16, 1, RGB(MAGENTA), RGB(CYAN)
SPRITE READ 22, 100, 20, 16, 16
BOX 120, 20, 16, 16, 1, RGB(WHITE), RGB(YELLOW)
SPRITE READ 23, 120, 20, 16, 16
BOX 140, 20, 16, 16, 1, RGB(RED), RGB(GREEN)
SPRITE READ 24, 140, 20, 16, 16
BOX 160, 20, 16, 16, 1, RGB(GREEN), RGB(RED)
SPRITE READ 25, 160, 20, 16, 16
BOX 180, 20, 16, 16, 1, RGB(YELLOW), RGB(WHITE)
SPRITE READ 26, 180, 20, 16, 16
BOX 200, 20, 16, 16, 1, RGB(CYAN), RGB(MAGENTA)
SPRITE READ 27, 200, 20, 16, 16
BOX 220, 20, 16, 16, 1, RGB(MAGENTA), RGB(CYAN)
SPRITE READ 28, 220, 20, 16, 16
BOX 240, 20, 16, 16, 1, RGB(WHITE), RGB(YELLOW)
SPRITE READ 29, 240, 20, 16, 16
BOX 260, 20, 16, 16, 1, RGB(RED), RGB(GREEN)
SPRITE READ 30, 260, 20, 16, 16
BOX 280, 20, 16, 16, 1, RGB(GREEN), RGB(RED)
SPRITE READ 31, 280, 20, 16, 16
BOX 300, 20, 16, 16, 1, RGB(YELLOW), RGB(WHITE)
SPRITE READ 32, 300, 20, 16, 16
CLS RGB(BLUE)
px(1) = 37 : py(1) = 53 : dx(1) = 2 : dy(1) = 2
SPRITE SHOW 1, 37, 53, 1
px(2) = 74 : py(2) = 106 : dx(2) = -3 : dy(2) = -1
SPRITE SHOW 2, 74, 106, 1
px(3) = 111 : py(3) = 159 : dx(3) = 1 : dy(3) = -2
SPRITE SHOW 3, 111, 159, 1
px(4) = 148 : py(4) = 212 : dx(4) = -2 : dy(4) = 1
SPRITE SHOW 4, 148, 212, 1
px(5) = 185 : py(5) = 41 : dx(5) = 3 : dy(5) = 2
SPRITE SHOW 5, 185, 41, 1
px(6) = 222 : py(6) = 94 : dx(6) = -1 : dy(6) = -1
SPRITE SHOW 6, 222, 94, 1
px(7) = 259 : py(7) = 147 : dx(7) = 2 : dy(7) = -2
SPRITE SHOW 7, 259, 147, 1
px(8) = 296 : py(8) = 200 : dx(8) = -3 : dy(8) = 1
SPRITE SHOW 8, 296, 200, 1
px(9) = 29 : py(9) = 29 : dx(9) = 1 : dy(9) = 2
SPRITE SHOW 9, 29, 29, 1
px(10) = 66 : py(10) = 82 : dx(10) = -2 : dy(10) = -1
SPRITE SHOW 10, 66, 82, 1
px(11) = 103 : py(11) = 135 : dx(11) = 3 : dy(11) = -2
SPRITE SHOW 11, 103, 135, 1
px(12) = 140 : py(12) = 188 : dx(12) = -1 : dy(12) = 1
SPRITE SHOW 12, 140, 188, 1
px(13) = 177 : py(13) = 17 : dx(13) = 2 : dy(13) = 2
SPRITE SHOW 13, 177, 17, 1
px(14) = 214 : py(14) = 70 : dx(14) = -3 : dy(14) = -1
SPRITE SHOW 14, 214, 70, 1
px(15) = 251 : py(15) = 123 : dx(15) = 1 : dy(15) = -2
SPRITE SHOW 15, 251, 123, 1
px(16) = 288 : py(16) = 176 : dx(16) = -2 : dy(16) = 1
SPRITE SHOW 16, 288, 176, 1
px(17) = 21 : py(17) = 5 : dx(17) = 3 : dy(17) = 2
SPRITE SHOW 17, 21, 5, 1
px(18) = 58 : py(18) = 58 : dx(18) = -1 : dy(18) = -1
SPRITE SHOW 18, 58, 58, 1
px(19) = 95 : py(19) = 111 : dx(19) = 2 : dy(19) = -2
SPRITE SHOW 19, 95, 111, 1
px(20) = 132 : py(20) = 164 : dx(20) = -3 : dy(20) = 1
SPRITE SHOW 20, 132, 164, 1
px(21) = 169 : py(21) = 217 : dx(21) = 1 : dy(21) = 2
SPRITE SHOW 21, 169, 217, 1
px(22) = 206 : py(22) = 46 : dx(22) = -2 : dy(22) = -1
SPRITE SHOW 22, 206, 46, 1
px(23) = 243 : py(23) = 99 : dx(23) = 3 : dy(23) = -2
SPRITE SHOW 23, 243, 99, 1
px(24) = 280 : py(24) = 152 : dx(24) = -1 : dy(24) = 1
SPRITE SHOW 24, 280, 152, 1
px(25) = 13 : py(25) = 205 : dx(25) = 2 : dy(25) = 2
SPRITE SHOW 25, 13, 205, 1
px(26) = 50 : py(26) = 34 : dx(26) = -3 : dy(26) = -1
SPRITE SHOW 26, 50, 34, 1
px(27) = 87 : py(27) = 87 : dx(27) = 1 : dy(27) = -2
SPRITE SHOW 27, 87, 87, 1
px(28) = 124 : py(28) = 140 : dx(28) = -2 : dy(28) = 1
SPRITE SHOW 28, 124, 140, 1
px(29) = 161 : py(29) = 193 : dx(29) = 3 : dy(29) = 2
SPRITE SHOW 29, 161, 193, 1
px(30) = 198 : py(30) = 22 : dx(30) = -1 : dy(30) = -1
SPRITE SHOW 30, 198, 22, 1
px(31) = 235 : py(31) = 75 : dx(31) = 2 : dy(31) = -2
SPRITE SHOW 31, 235, 75, 1
px(32) = 272 : py(32) = 128 : dx(32) = -3 : dy(32) = 1
SPRITE SHOW 32, 272, 128, 1
SPRITE INTERRUPT collided
FOR f = 1 TO 60
  FOR i = 1 TO 32
    px(i) = px(i) + dx(i) : IF px(i) < 0 OR px(i) > 304 THEN dx(i) = -dx(i) : px(i) = px(i) + 2 * dx(i)
    py(i) = py(i) + dy(i) : IF py(i) < 0 OR py(i) > 224 THEN dy(i) = -dy(i) : py(i) = py(i) + 2 * dy(i)
    SPRITE NEXT i, px(i), py(i)
  NEXT
  SPRITE MOVE
NEXT
FOR y = 0 TO 239 STEP 3 : FOR x = 0 TO 319 STEP 5
  s = s + (PIXEL(x, y) MOD 9973)
NEXT : NEXT
PRINT s
END
SUB collided
  hits = hits + 1
END SUB
