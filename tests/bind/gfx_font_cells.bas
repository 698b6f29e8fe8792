' MM.FONTWIDTH / MM.FONTHEIGHT (and MM.INFO(FONTWIDTH / FONTHEIGHT)): the
' current font's cell times its scale. Cell sizes from the firmware's own
' font headers (fonts/*.h, first two bytes; VGA edition): 1 font1 8x12,
' 2 Misc_12x20 12x20, 3 arial_bold 16x16, 4 Fnt_10x16 10x16, 5 Inconsola
' 24x32, 7 F_6x8 6x8, 8 TinyFont 4x6, 9 font8x10 8x10; 10-16 are empty
' until DEFINEFONT fills them. (Font 6, the 32x50 numerals, is not built
' in here: docs/gfx.md.)
MODE 2
PRINT MM.FONTWIDTH; MM.FONTHEIGHT
FOR i = 1 TO 9
  IF i <> 6 THEN FONT i : PRINT i; MM.FONTWIDTH; MM.FONTHEIGHT; MM.INFO(FONTWIDTH); MM.INFO(FONTHEIGHT)
NEXT
FONT 2, 3
PRINT MM.FONTWIDTH; MM.FONTHEIGHT
FONT #8, 15
PRINT MM.FONTWIDTH; MM.FONTHEIGHT
' MODE resets the font: 7 in MODE 2, 1 in MODE 1
MODE 1
PRINT MM.FONTWIDTH; MM.FONTHEIGHT
ON ERROR SKIP
FONT 10
PRINT MM.ERRMSG$
ON ERROR SKIP
FONT 1, 16
PRINT MM.ERRMSG$
ON ERROR SKIP
FONT 17
PRINT MM.ERRMSG$
