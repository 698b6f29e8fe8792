' LINE, BOX and CIRCLE, counted through PIXEL(): both line ends, a skipped
' width, the last position for an empty end point, a vertical width, the
' outline inside a box, a filled box, a filled circle (the pixels within
' r + 0.5 of the centre: 349 for r = 10). Results are printed at the end,
' since PRINT draws on the screen too.
MODE 2
DIM INTEGER x, y, n_line, n_box, n_fill, n_circle
DIM r$
LINE 0, 0, 9, 0, , RGB(WHITE)
FOR x = 0 TO 11: IF PIXEL(x, 0) = &HFFFFFF THEN n_line = n_line + 1
NEXT x
LINE 0, 5, 4, 9, 1, RGB(RED)
r$ = HEX$(PIXEL(0, 5)) + " " + HEX$(PIXEL(2, 7)) + " " + HEX$(PIXEL(4, 9))
LINE 20, 20, , , 1, RGB(GREEN)
' (20, 20) back to (4, 9): at x = 12 the walk from (20, 20) has moved
' floor((2 * 8 * 11 + 16) / 32) = 6 rows, a tie rounded away from the
' first end: (12, 14) lights and (12, 15) does not
r$ = r$ + " " + HEX$(PIXEL(20, 20)) + " " + HEX$(PIXEL(4, 9)) + " " + HEX$(PIXEL(12, 14)) + " " + HEX$(PIXEL(12, 15))
LINE 30, 0, 30, 3, 3, RGB(BLUE)
r$ = r$ + " " + HEX$(PIXEL(32, 3)) + " " + HEX$(PIXEL(33, 3))
BOX 50, 50, 10, 8, 2, RGB(YELLOW)
FOR y = 48 TO 60: FOR x = 48 TO 62
  IF PIXEL(x, y) = &HFFFF00 THEN n_box = n_box + 1
NEXT x: NEXT y
r$ = r$ + " " + HEX$(PIXEL(52, 52))
BOX 70, 70, 4, 4, 0, , RGB(CYAN)
FOR y = 68 TO 76: FOR x = 68 TO 76
  IF PIXEL(x, y) = &HFFFF THEN n_fill = n_fill + 1
NEXT x: NEXT y
CIRCLE 150, 120, 10, 1, 1, RGB(MAGENTA), RGB(MAGENTA)
FOR y = 105 TO 135: FOR x = 135 TO 165
  IF PIXEL(x, y) = &HFF00FF THEN n_circle = n_circle + 1
NEXT x: NEXT y
r$ = r$ + " " + HEX$(PIXEL(150, 110)) + " " + HEX$(PIXEL(150, 109))
PRINT "line"; n_line; " box"; n_box; " filled"; n_fill; " circle"; n_circle
PRINT r$
