' SPRITE LOADBMP (whole image and an area of it), SPRITE READ, COPY,
' WRITE and SWAP, pixels checked: each BMP colour must become the pixel
' PIXEL draws for the same 24-bit colour (RGB121 of it), and READ must
' give back exactly what was on the screen. sprite_img.bmp is 5 x 3,
' 24-bit, written by a script with these colours (top row first).
OPTION CONSOLE SERIAL
MODE 2
DIM c%(14) = (&HFF0000, &H00FF00, &H0000FF, 0, &HFFFFFF, &H804080, &H7FBF7F, &H101010, &HFF8000, &H004000, &H010203, &HC0C0C0, &H800080, &H00C080, &HFFFF00)
FOR i = 0 TO 14 : PIXEL 200 + i, 200, c%(i) : NEXT
SPRITE LOADBMP 1, "sprite_img"
PRINT "size"; SPRITE(W, 1); SPRITE(H, 1)
SPRITE SHOW 1, 10, 10, 1, 4
n = 0
FOR y = 0 TO 2 : FOR x = 0 TO 4
  IF PIXEL(10 + x, 10 + y) <> PIXEL(200 + y * 5 + x, 200) THEN n = n + 1
NEXT : NEXT
PRINT "whole bad"; n
SPRITE LOADBMP #2, "sprite_img.bmp", 1, 1, 3, 2
PRINT "area"; SPRITE(W, 2); SPRITE(H, 2)
SPRITE SHOW 2, 30, 10, 1, 4
n = 0
FOR y = 0 TO 1 : FOR x = 0 TO 2
  IF PIXEL(30 + x, 10 + y) <> PIXEL(200 + (y + 1) * 5 + x + 1, 200) THEN n = n + 1
NEXT : NEXT
PRINT "area bad"; n
' READ what SHOW drew, then WRITE it elsewhere (default rot 4: transparent)
SPRITE READ 3, 9, 9, 7, 5
CLS RGB(GREEN)
SPRITE WRITE 3, 100, 100, 0
n = 0
FOR y = 0 TO 4 : FOR x = 0 TO 6
  w = 0
  IF x >= 1 AND x <= 5 AND y >= 1 AND y <= 3 THEN w = c%((y - 1) * 5 + x - 1)
  IF PIXEL(100 + x, 100 + y) <> RGB121(w) THEN n = n + 1
NEXT : NEXT
PRINT "read+write opaque bad"; n
SPRITE WRITE 3, 120, 100
n = 0
FOR y = 0 TO 4 : FOR x = 0 TO 6
  w = RGB(GREEN)
  IF x >= 1 AND x <= 5 AND y >= 1 AND y <= 3 THEN
    IF RGB121(c%((y - 1) * 5 + x - 1)) <> 0 THEN w = RGB121(c%((y - 1) * 5 + x - 1))
  ENDIF
  IF PIXEL(120 + x, 100 + y) <> w THEN n = n + 1
NEXT : NEXT
PRINT "write transparent bad"; n
FUNCTION RGB121(v)
  PIXEL 300, 230, v
  RGB121 = PIXEL(300, 230)
END FUNCTION
' SWAP: a copy takes the shown sprite's place and background store
SPRITE CLOSE 1 : SPRITE CLOSE 2
DIM b%(3) = (&HFF, &HFF, &HFF, &HFF), yl%(3) = (&HFFFF00, &HFFFF00, &HFFFF00, &HFFFF00)
SPRITE LOADARRAY 1, 2, 2, b%()
SPRITE LOADARRAY 2, 2, 2, yl%()
SPRITE SHOW 1, 50, 50, 1
SPRITE SWAP 1, 2
PRINT "swap"; SPRITE(X, 2); SPRITE(Y, 2); SPRITE(L, 2); SPRITE(X, 1); PIXEL(50, 50) = &HFFFF00
SPRITE HIDE 2
PRINT "swap hidden"; PIXEL(50, 50) = RGB(GREEN); PIXEL(51, 51) = RGB(GREEN)
SPRITE CLOSE 1
PRINT "closed"; SPRITE(W, 1)
ON ERROR SKIP 1
SPRITE LOADBMP 4, "no_such_file"
PRINT MM.ERRMSG$
ON ERROR SKIP 1
SPRITE LOADBMP 4, "sprite_img", 3, 0, 3, 1
PRINT MM.ERRMSG$
ON ERROR SKIP 1
SPRITE LOADBMP 4, "sprite_img", -1, 0
PRINT MM.ERRMSG$
ON ERROR SKIP 1
SPRITE LOADBMP 4, "sprite_errors.bas"
PRINT MM.ERRMSG$
