' The firmware's built-in glyphs, pixel for pixel: each glyph is drawn
' white on black (TEXT, or PRINT @ where p = 1) and read back row by row
' with PIXEL(). The expected rows were printed by the independent
' tools/fonts/check_fonts.py --expect from the firmware's own font headers.
' Font 1's box-drawing codes are FRAME's; FONT 6's '+' is font 1's at 4x.
MODE 2
DIM INTEGER n, c, w, h, p, x, y
DIM r$(63)
DO
  READ n, c, w, h, p
  IF n = 0 THEN EXIT DO
  CLS
  FONT n
  IF p THEN PRINT @(100, 20) CHR$(c); ELSE TEXT 100, 20, CHR$(c)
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
DATA 1, 65, 8, 12, 1, 1, 179, 8, 12, 0, 1, 196, 8, 12, 0, 1, 218, 8, 12, 0
DATA 1, 201, 8, 12, 0, 1, 255, 8, 12, 0
DATA 2, 103, 12, 20, 0, 3, 81, 16, 16, 0, 4, 200, 10, 16, 0, 4, 65, 10, 16, 1
DATA 5, 64, 24, 32, 0, 6, 53, 32, 50, 0, 6, 58, 32, 50, 1, 6, 43, 32, 48, 0
DATA 7, 126, 6, 8, 0, 8, 77, 4, 6, 1, 9, 122, 8, 10, 0
DATA 0, 0, 0, 0, 0
