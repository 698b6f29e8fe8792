' PRINT goes to stdout and to the screen console of the write target:
' white 6x8 text from the top left, PRINT @(x, y) places it, CLS homes
' the cursor
MODE 2
PRINT "#"
PRINT MM.INFO(HPOS); MM.INFO(VPOS)
DIM INTEGER x, y, n
FOR y = 0 TO 7: FOR x = 0 TO 5
  IF PIXEL(x, y) = &HFFFFFF THEN n = n + 1
NEXT x: NEXT y
PRINT n > 0
PRINT @(100, 50) "X";
PRINT MM.INFO(HPOS); MM.INFO(VPOS)
CLS
PRINT MM.INFO(HPOS); MM.INFO(VPOS)
FRAMEBUFFER CREATE
FRAMEBUFFER WRITE F
PRINT "into F"
FRAMEBUFFER WRITE N
PRINT HEX$(PIXEL(1, 1))
