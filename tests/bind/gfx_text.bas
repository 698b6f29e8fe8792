' TEXT with the MODE 2 font (6x8), bare justification letters, a font and
' scale, transparent background; FONT and MM.INFO(FONTWIDTH/HEIGHT)
MODE 2
DIM INTEGER x, y, n
TEXT 0, 0, "HHHH", LT, 7, 1, RGB(WHITE), RGB(BLUE)
PRINT HEX$(PIXEL(23, 7)); " "; HEX$(PIXEL(24, 7))
TEXT 160, 100, "I", CM, , 2, RGB(RED), -1
n = 0
FOR y = 90 TO 110: FOR x = 150 TO 170
  IF PIXEL(x, y) = &HFF0000 THEN n = n + 1
NEXT x: NEXT y
PRINT "scaled"; n > 0; " "; HEX$(PIXEL(150, 90))
' right-bottom: the 8x12 cell of font 1 ends at the screen's last pixel
DIM INTEGER inside, outside
TEXT 319, 239, "A", "RB", 1
FOR y = 210 TO 239: FOR x = 290 TO 319
  IF PIXEL(x, y) = &HFFFFFF THEN
    IF x >= 312 AND y >= 228 THEN inside = inside + 1 ELSE outside = outside + 1
  ENDIF
NEXT x: NEXT y
PRINT inside > 0; outside
FONT 1
PRINT MM.INFO(FONTWIDTH); MM.INFO(FONTHEIGHT)
FONT #8, 2
PRINT MM.INFO(FONTWIDTH); MM.INFO(FONTHEIGHT)
