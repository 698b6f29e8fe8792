' FONT 3 of the HDMI (and LCD) build is Hom_16x24, not the VGA build's
' arial_bold 16x16: glyphs read back with PIXEL() as in font_glyphs.bas;
' the expected rows are tools/fonts/check_fonts.py --expect's.
MODE 2
DIM INTEGER n, c, w, h, x, y
DIM r$(31)
PRINT MM.INFO(FONTWIDTH); MM.INFO(FONTHEIGHT);
FONT 3
PRINT MM.INFO(FONTWIDTH); MM.INFO(FONTHEIGHT)
DO
  READ n, c, w, h
  IF n = 0 THEN EXIT DO
  CLS
  FONT n
  TEXT 100, 20, CHR$(c)
  FOR y = 0 TO h - 1
    r$(y) = ""
    FOR x = 0 TO w - 1
      IF PIXEL(100 + x, 20 + y) THEN r$(y) = r$(y) + "#" ELSE r$(y) = r$(y) + "."
    NEXT x
  NEXT y
  CLS
  FONT 7
  ? "font"; n; " chr"; c
  FOR y = 0 TO h - 1: ? r$(y): NEXT y
LOOP
DATA 3, 81, 16, 24, 3, 103, 16, 24, 0, 0, 0, 0
