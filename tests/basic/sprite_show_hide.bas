' SPRITE SHOW / HIDE / rotations / transparency, every pixel checked
' against the definition: the background is a formula, the sprite a
' table, and the screen must be the sprite's opaque pixels over the
' background, flipped as the rotation says; after HIDE the background
' exactly (issue 14, SPRITE_User_Manual.md "SPRITE SHOW").
MODE 2
CONST X0 = 100, Y0 = 100
FUNCTION bg(x, y)
  bg = RGB(WHITE) * ((x + y) MOD 2)
  IF y > 110 AND (x \ 3) MOD 2 = 0 THEN bg = RGB(RED)
END FUNCTION
FOR y = 90 TO 130 : FOR x = 90 TO 130 : PIXEL x, y, bg(x, y) : NEXT : NEXT
' 5 x 3 sprite, 0 = transparent (the default SET TRANSPARENT 0)
DIM c%(14) = (RGB(RED), 0, RGB(BLUE), RGB(GREEN), RGB(CYAN), 0, RGB(RED), RGB(RED), 0, RGB(YELLOW), RGB(YELLOW), 0, RGB(CYAN), RGB(BLUE), RGB(MAGENTA))
SPRITE LOADARRAY #1, 5, 3, c%()
FUNCTION spr(i, j, rot)
  LOCAL a = i, b = j
  IF rot AND 1 THEN a = 4 - i
  IF rot AND 2 THEN b = 2 - j
  spr = c%(b * 5 + a)
END FUNCTION
FUNCTION check(sx, sy, rot, opaque)
  LOCAL x, y, want, n = 0
  FOR y = 90 TO 130 : FOR x = 90 TO 130
    want = bg(x, y)
    IF sx >= 0 AND x >= sx AND x < sx + 5 AND y >= sy AND y < sy + 3 THEN
      IF spr(x - sx, y - sy, rot) <> 0 OR opaque THEN want = spr(x - sx, y - sy, rot)
    ENDIF
    IF PIXEL(x, y) <> want THEN n = n + 1
  NEXT : NEXT
  check = n
END FUNCTION
PRINT "before"; check(-1, 0, 0, 0)
FOR r = 0 TO 7
  SPRITE SHOW #1, X0 + r, Y0 + r * 2, 1, r
  PRINT "rot"; r; " bad"; check(X0 + r, Y0 + r * 2, r AND 3, r > 3)
NEXT
SPRITE HIDE #1
PRINT "hidden bad"; check(-1, 0, 0, 0)
' another transparent index
SPRITE SET TRANSPARENT 9
DIM d%(3) = (RGB(RED), RGB(MAGENTA), 0, RGB(MAGENTA)) ' MAGENTA is index 9
SPRITE LOADARRAY #2, 2, 2, d%()
SPRITE SHOW #2, 120, 120, 2
PRINT PIXEL(120, 120) = RGB(RED), PIXEL(121, 120) = bg(121, 120), PIXEL(120, 121) = 0, PIXEL(121, 121) = bg(121, 121)
SPRITE HIDE 2
PRINT "bad"; check(-1, 0, 0, 0)
PRINT SPRITE(X, 2), SPRITE(Y, 2), SPRITE(L, 2), SPRITE(W, 2), SPRITE(H, 3), SPRITE(X, 3)
