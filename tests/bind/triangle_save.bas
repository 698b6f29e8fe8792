' TRIANGLE SAVE / RESTORE (manual: saves a triangular area of the screen
' to buffer #n; RESTORE puts it back and deletes the buffer). Expected by
' hand: the triangle (100,100) (110,100) (100,110) covers, row y, x = 100
' to 210 - y (the long edge is a 45 degree diagonal), 66 pixels; the
' collinear corners (200,50) (210,55) (220,60) save the line between the
' ends, one pixel a column: 21 pixels.
MODE 2
DIM r$(14)
DIM INTEGER x, y, n
CLS RGB(BLUE)
TRIANGLE SAVE #1, 100, 100, 110, 100, 100, 110
TRIANGLE SAVE 2, 210, 55, 200, 50, 220, 60
CLS RGB(RED)
TRIANGLE RESTORE #1
TRIANGLE RESTORE 2
FOR y = 98 TO 112
  FOR x = 98 TO 112
    IF PIXEL(x, y) = RGB(BLUE) THEN r$(y - 98) = r$(y - 98) + "b" ELSE r$(y - 98) = r$(y - 98) + "."
  NEXT x
NEXT y
n = 0
FOR y = 40 TO 70: FOR x = 190 TO 230
  IF PIXEL(x, y) = RGB(BLUE) THEN n = n + 1
NEXT x: NEXT y
PRINT n; PIXEL(200, 50) = RGB(BLUE); PIXEL(220, 60) = RGB(BLUE)
n = 0
FOR y = 0 TO MM.VRES - 1: FOR x = 0 TO MM.HRES - 1
  IF PIXEL(x, y) = RGB(BLUE) THEN n = n + 1
NEXT x: NEXT y
PRINT n
FOR y = 0 TO 14: PRINT r$(y): NEXT y
' the buffers are gone after RESTORE; BLIT's buffers are the same store
ON ERROR SKIP: TRIANGLE RESTORE 1: PRINT MM.ERRMSG$
BLIT READ 3, 0, 0, 4, 4
ON ERROR SKIP: TRIANGLE SAVE 3, 0, 0, 1, 1, 2, 0: PRINT MM.ERRMSG$
ON ERROR SKIP: TRIANGLE RESTORE 3: PRINT MM.ERRMSG$
TRIANGLE SAVE 4, 0, 0, 10, 0, 0, 10
ON ERROR SKIP: BLIT READ 4, 0, 0, 4, 4: PRINT MM.ERRMSG$
BLIT CLOSE 4
TRIANGLE SAVE 4, -1e9, -1e9, 1e9, -1e9, 0, 1e9
TRIANGLE RESTORE 4
ON ERROR SKIP: TRIANGLE SAVE 65, 0, 0, 1, 1, 2, 0: PRINT MM.ERRMSG$
ON ERROR SKIP: TRIANGLE SAVE 0, 0, 0, 1, 1, 2, 0: PRINT MM.ERRMSG$
ON ERROR SKIP: TRIANGLE SAVE 5, 0, 0, 1, 1, 2: PRINT MM.ERRMSG$
ON ERROR SKIP: TRIANGLE SAVE 5, 0, 0, 1, 1, 2, 0, 3: PRINT MM.ERRMSG$
ON ERROR SKIP: TRIANGLE RESTORE: PRINT MM.ERRMSG$
PRINT "done"
