' SPRITE SCROLL: the whole write target shifts (x > 0 right, y > 0 up,
' as the firmware moves it), what comes in wraps round (default), is
' filled with a colour, or (-1) keeps what was there; layer 0 sprites and
' static objects move with it (their centres wrap), other layers stay.
' Every pixel of the screen is checked against the shifted formula.
OPTION CONSOLE SERIAL
MODE 2
DIM col(3) = (RGB(BLUE), RGB(GREEN), RGB(WHITE), RGB(MAGENTA))
DIM ox = 0, oy = 0
FUNCTION bg(x, y)
  bg = col(((x - ox + 3200) MOD 320 * 3 + (y + oy + 2400) MOD 240 * 5) MOD 4)
END FUNCTION
FOR y = 0 TO 239 : FOR x = 0 TO 319 : PIXEL x, y, bg(x, y) : NEXT : NEXT
FUNCTION bad(sx, sy)
  LOCAL x, y, n = 0, w
  FOR y = 0 TO 239 : FOR x = 0 TO 319
    w = bg(x, y)
    IF x >= sx AND x < sx + 3 AND y >= sy AND y < sy + 3 THEN w = RGB(RED)
    IF PIXEL(x, y) <> w THEN n = n + 1
  NEXT : NEXT
  bad = n
END FUNCTION
DIM r%(8)
FOR i = 0 TO 8 : r%(i) = RGB(RED) : NEXT
SPRITE LOADARRAY 1, 3, 3, r%()
SPRITE COPY 1, 2, 1
SPRITE SHOW 1, 10, 20, 1
SPRITE SHOW 2, 318, 100, 0
SPRITE STATIC 1, 315, 0, 10, 4
SPRITE HIDE 2
SPRITE SHOW 2, 318, 100, 0
SPRITE SCROLL 5, 0
ox = 5
PRINT "layer 0 at"; SPRITE(X, 2); SPRITE(Y, 2); " static at"; SPRITE(ST, 1, X); SPRITE(ST, 1, Y)
SPRITE HIDE 2
PRINT "right 5 wrap"; bad(10, 20)
SPRITE SCROLL 0, 3
oy = 3
PRINT "up 3 wrap"; bad(10, 20); SPRITE(ST, 1, Y)
SPRITE SCROLL -7, 0, RGB(RED)
ox = ox - 7
FUNCTION bad2(sx, sy)
  LOCAL x, y, n = 0, w
  FOR y = 0 TO 239 : FOR x = 0 TO 319
    w = bg(x, y)
    IF x >= 313 THEN w = RGB(RED)
    IF x >= sx AND x < sx + 3 AND y >= sy AND y < sy + 3 THEN w = RGB(RED)
    IF PIXEL(x, y) <> w THEN n = n + 1
  NEXT : NEXT
  bad2 = n
END FUNCTION
PRINT "left 7 filled"; bad2(10, 20)
SPRITE HIDE 1
SPRITE SCROLL 0, -2, -1
' no fill: rows 0 and 1 keep what they had (the old rows 0 and 1)
n = 0
FOR y = 2 TO 239 : FOR x = 0 TO 312
  IF PIXEL(x, y) <> col(((x - ox + 3200) MOD 320 * 3 + (y - 2 + oy + 2400) MOD 240 * 5) MOD 4) THEN n = n + 1
NEXT : NEXT
FOR y = 0 TO 1 : FOR x = 0 TO 312
  IF PIXEL(x, y) <> bg(x, y) THEN n = n + 1
NEXT : NEXT
PRINT "down 2 no fill"; n
