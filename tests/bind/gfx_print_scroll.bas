' The screen console scrolls: in MODE 2 (30 rows of 6x8 text) a "#" on
' the first row stays through 28 more lines and is scrolled off when the
' 30th line ends; text wraps at the right edge (53 columns), at the bottom
' row after the scroll
MODE 2
DIM INTEGER i, before, after
PRINT "#"
FOR i = 1 TO 28: PRINT: NEXT i
before = Lit()
PRINT
after = Lit()
PRINT STRING$(54, "x");
PRINT MM.INFO(HPOS); MM.INFO(VPOS); before > 0; after

' white pixels in the top-left character cell
FUNCTION Lit() AS INTEGER
  LOCAL INTEGER x, y
  FOR y = 0 TO 7: FOR x = 0 TO 5
    IF PIXEL(x, y) = &HFFFFFF THEN Lit = Lit + 1
  NEXT x: NEXT y
END FUNCTION
