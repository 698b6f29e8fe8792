' BLIT x1, y1, x2, y2, w, h (overlap both ways, clipping at every edge),
' BLIT READ / WRITE (mirrors, black transparent, clipped), CLOSE, LOAD,
' RESIZE (nearest neighbour: source column floor((x - dx) * sw / dw) for
' the exact ratios used here). Expected pixels come from the formula the
' screen was drawn with.
OPTION CONSOLE SERIAL
MODE 2
DIM col(7) = (0, RGB(BLUE), RGB(GREEN), RGB(CYAN), RGB(RED), RGB(MAGENTA), RGB(YELLOW), RGB(WHITE))
FUNCTION f(x, y)
  f = col((x * 3 + y * 5 + (x \ 7)) MOD 8)
END FUNCTION
SUB fillin
  LOCAL x, y
  FOR y = 0 TO 239 : FOR x = 0 TO 319 : PIXEL x, y, f(x, y) : NEXT : NEXT
END SUB
' g(x, y): what a copy of the w x h area at (x1, y1) to (x2, y2) leaves
FUNCTION g(x, y, x1, y1, x2, y2, w, h)
  IF x >= x2 AND x < x2 + w AND y >= y2 AND y < y2 + h THEN
    g = f(x - x2 + x1, y - y2 + y1)
  ELSE
    g = f(x, y)
  ENDIF
END FUNCTION
FUNCTION badcopy(x1, y1, x2, y2, w, h)
  LOCAL x, y, n = 0
  FOR y = 0 TO 239 : FOR x = 0 TO 319
    IF PIXEL(x, y) <> g(x, y, x1, y1, x2, y2, w, h) THEN n = n + 1
  NEXT : NEXT
  badcopy = n
END FUNCTION
fillin
BLIT 10, 10, 13, 12, 20, 15
PRINT "down-right overlap"; badcopy(10, 10, 13, 12, 20, 15)
fillin
BLIT 13, 12, 10, 10, 20, 15
PRINT "up-left overlap"; badcopy(13, 12, 10, 10, 20, 15)
fillin
' clipped: source off the left/top moves both corners, the size shrinks
BLIT -5, -3, 100, 100, 10, 10
PRINT "clip source"; badcopy(0, 0, 105, 103, 5, 7)
fillin
BLIT 300, 200, 315, 235, 30, 30
PRINT "clip right/bottom"; badcopy(300, 200, 315, 235, 5, 5)
BLIT 0, 0, 10, 10, 0, 5
BLIT 0, 0, 10, 10, 5, -1
PRINT "empty"; badcopy(300, 200, 315, 235, 5, 5)
' READ / WRITE
fillin
BLIT READ #1, 20, 30, 6, 4
BLIT WRITE #1, 200, 100
BLIT WRITE 1, 210, 100, 1
BLIT WRITE 1, 220, 100, 2
BLIT WRITE 1, 230, 100, 3
BLIT WRITE 1, 240, 100, 4
n = 0
FOR j = 0 TO 3 : FOR i = 0 TO 5
  IF PIXEL(200 + i, 100 + j) <> f(20 + i, 30 + j) THEN n = n + 1
  IF PIXEL(210 + i, 100 + j) <> f(25 - i, 30 + j) THEN n = n + 1
  IF PIXEL(220 + i, 100 + j) <> f(20 + i, 33 - j) THEN n = n + 1
  IF PIXEL(230 + i, 100 + j) <> f(25 - i, 33 - j) THEN n = n + 1
  w = f(20 + i, 30 + j)
  IF w = 0 THEN w = f(240 + i, 100 + j)
  IF PIXEL(240 + i, 100 + j) <> w THEN n = n + 1
NEXT : NEXT
PRINT "write modes bad"; n
' partly off the screen, both sides
BLIT WRITE 1, -2, 50
BLIT WRITE 1, 317, 50, 1
n = 0
FOR j = 0 TO 3 : FOR i = 0 TO 3
  IF PIXEL(i, 50 + j) <> f(22 + i, 30 + j) THEN n = n + 1
NEXT : NEXT
FOR j = 0 TO 3 : FOR i = 0 TO 2
  IF PIXEL(317 + i, 50 + j) <> f(25 - i, 30 + j) THEN n = n + 1
NEXT : NEXT
PRINT "write clipped bad"; n
' READ trims to the screen: a 10 x 10 read at (-4, -6) is 6 x 4
BLIT READ 2, -4, -6, 10, 10
BLIT WRITE 2, 100, 200, 0
n = 0
FOR j = 0 TO 3 : FOR i = 0 TO 5
  IF PIXEL(100 + i, 200 + j) <> f(i, j) THEN n = n + 1
NEXT : NEXT
PRINT "read trimmed bad"; n; PIXEL(106, 200) = f(106, 200); PIXEL(100, 204) = f(100, 204)
BLIT CLOSE 2
BLIT LOAD #2, "sprite_img", 1, 0, 2, 2
BLIT WRITE 2, 0, 0
PIXEL 300, 230, &H7FBF7F
PRINT "load"; PIXEL(0, 0) = RGB(GREEN); PIXEL(1, 0) = RGB(BLUE); PIXEL(0, 1) = PIXEL(300, 230); PIXEL(1, 1)
' RESIZE F -> N, 2x up, 1/2 down, 3/4 and 8/5
FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F
fillin
FRAMEBUFFER WRITE N
CLS
FUNCTION badsize(sx, sy, sw, sh, dx, dy, dw, dh)
  LOCAL x, y, n = 0, w
  FOR y = 0 TO 239 : FOR x = 0 TO 319
    w = 0
    IF x >= dx AND x < dx + dw AND y >= dy AND y < dy + dh THEN
      w = f(sx + (x - dx) * sw \ dw, sy + (y - dy) * sh \ dh)
    ENDIF
    IF PIXEL(x, y) <> w THEN n = n + 1
  NEXT : NEXT
  badsize = n
END FUNCTION
BLIT RESIZE F, N, 10, 20, 16, 8, 30, 40, 32, 16
PRINT "resize 2x bad"; badsize(10, 20, 16, 8, 30, 40, 32, 16)
CLS
BLIT RESIZE F, N, 10, 20, 40, 30, 30, 40, 20, 15
PRINT "resize 1/2 bad"; badsize(10, 20, 40, 30, 30, 40, 20, 15)
CLS
BLIT RESIZE F, N, 0, 0, 24, 15, -4, -2, 32, 24
PRINT "resize 3/4 + 5/8 clipped bad"; badsize(0, 0, 24, 15, -4, -2, 32, 24)
CLS RGB(WHITE)
BLIT RESIZE F, N, 0, 0, 8, 8, 100, 100, 16, 16, 0
n = 0
FOR y = 100 TO 115 : FOR x = 100 TO 115
  w = f((x - 100) \ 2, (y - 100) \ 2)
  IF w = 0 THEN w = RGB(WHITE)
  IF PIXEL(x, y) <> w THEN n = n + 1
NEXT : NEXT
PRINT "resize skip 0 bad"; n
ON ERROR SKIP 1
BLIT RESIZE F, N, 310, 0, 11, 8, 0, 0, 8, 8
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT RESIZE F, L, 0, 0, 8, 8, 0, 0, 8, 8
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT RESIZE L, F, 0, 0, 8, 8, 0, 0, 8, 8
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT RESIZE F, N, 0, 0, 8, 8, 0, 0, 8
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT RESIZE F, N, 0, 0, 8, 8, 0, 0, 8, 8, 16
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT READ 1, 0, 0, 5, 5
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT WRITE 3, 0, 0
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT WRITE 1, -6, 0
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT WRITE 1, 0, 0, 8
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT CLOSE 3
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT LOAD 1, "sprite_img"
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT LOAD 3, "sprite_img", 0, 0, 6, 1
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT 1, 2, 3, 4, 5
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT 1, 2, 3, 4, 5, 6, 7
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT FRAMEBUFFER F, F, 0, 0, 0, 0, 5, 5
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT FRAMEBUFFER L, T, 0, 0, 0, 0, 5, 5
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT FRAMEBUFFER 2, N, 0, 0, 0, 0, 5, 5
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT MERGE 0, 0, 0, 320, 32
PRINT MM.ERRMSG$
ON ERROR SKIP 1
BLIT MEMORY332 0, 0, 0
PRINT MM.ERRMSG$
