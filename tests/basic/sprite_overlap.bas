' Overlapping sprites: SHOW SAFE / HIDE SAFE keep every background store
' exact; plain HIDE of the lower sprite leaves the firmware's artefact
' (the upper sprite's store still holds the lower one's pixels); NEXT +
' MOVE, HIDE ALL + RESTORE, layer 0 below the other layers. Expected
' screens are painted here from the definition, in the draw order.
MODE 2
FUNCTION bg(x, y)
  bg = RGB(GREEN) * ((x * 7 + y * 3) MOD 5 = 0)
END FUNCTION
FOR y = 90 TO 130 : FOR x = 90 TO 130 : PIXEL x, y, bg(x, y) : NEXT : NEXT
DIM a%(15), b%(15), c%(15)
FOR i = 0 TO 15 : a%(i) = RGB(RED) : b%(i) = RGB(BLUE) : c%(i) = RGB(YELLOW) : NEXT
c%(5) = 0 ' one transparent pixel in the middle of C
SPRITE LOADARRAY 1, 4, 4, a%()
SPRITE LOADARRAY 2, 4, 4, b%()
SPRITE LOADARRAY 3, 4, 4, c%()
' the painter: n entries of (colour array id, x, y), first at the bottom
DIM px(9), py(9), pid(9), pn
FUNCTION want(x, y)
  LOCAL k, v = bg(x, y), i, j
  FOR k = 1 TO pn
    i = x - px(k) : j = y - py(k)
    IF i >= 0 AND i < 4 AND j >= 0 AND j < 4 THEN
      IF pid(k) = 1 THEN v = a%(j * 4 + i)
      IF pid(k) = 2 THEN v = b%(j * 4 + i)
      IF pid(k) = 3 AND c%(j * 4 + i) <> 0 THEN v = c%(j * 4 + i)
      IF pid(k) = 9 THEN v = RGB(RED) ' the artefact, see below
    ENDIF
  NEXT
  want = v
END FUNCTION
FUNCTION bad()
  LOCAL x, y, n = 0
  FOR y = 90 TO 130 : FOR x = 90 TO 130
    IF PIXEL(x, y) <> want(x, y) THEN n = n + 1
  NEXT : NEXT
  bad = n
END FUNCTION
SUB paint(n, i1, x1, y1, i2, x2, y2, i3, x3, y3)
  pn = n
  pid(1) = i1 : px(1) = x1 : py(1) = y1
  pid(2) = i2 : px(2) = x2 : py(2) = y2
  pid(3) = i3 : px(3) = x3 : py(3) = y3
END SUB
SPRITE SHOW 1, 100, 100, 1
SPRITE SHOW 2, 102, 102, 1
paint 2, 1, 100, 100, 2, 102, 102
PRINT "shown"; bad()
SPRITE HIDE SAFE 1
paint 1, 2, 102, 102
PRINT "hide safe"; bad()
SPRITE HIDE 2
paint 0
PRINT "all gone"; bad()
' plain HIDE of the lower one: its store covers the upper one, and the
' upper one's store still has the lower one's red in the overlap
SPRITE SHOW 1, 100, 100, 1
SPRITE SHOW 2, 102, 102, 1
SPRITE HIDE 1
SPRITE HIDE 2
paint 0
PRINT "artefact pixels"; bad()
PRINT PIXEL(102, 102) = RGB(RED), PIXEL(103, 103) = RGB(RED), PIXEL(104, 104) = bg(104, 104)
FOR y = 90 TO 130 : FOR x = 90 TO 130 : PIXEL x, y, bg(x, y) : NEXT : NEXT
' SHOW SAFE moves the lower one under the upper one
SPRITE SHOW 1, 100, 100, 1
SPRITE SHOW 2, 102, 102, 1
SPRITE SHOW SAFE 1, 101, 103, 1
paint 2, 1, 101, 103, 2, 102, 102
PRINT "show safe"; bad()
' layer 0 is drawn below the others when everything is redrawn (MOVE),
' whatever the order of showing; a plain SHOW draws where it is now
SPRITE SHOW 3, 120, 120, 0
paint 3, 1, 101, 103, 2, 102, 102, 3, 120, 120
PRINT "layer 0"; bad(); SPRITE(N); SPRITE(N, 0); SPRITE(N, 1)
SPRITE NEXT 1, 110, 110
SPRITE NEXT 3, 103, 101
SPRITE MOVE
paint 3, 3, 103, 101, 1, 110, 110, 2, 102, 102
PRINT "move"; bad()
SPRITE HIDE ALL
paint 0
PRINT "hide all"; bad(); SPRITE(N)
SPRITE RESTORE
paint 3, 3, 103, 101, 1, 110, 110, 2, 102, 102
PRINT "restore"; bad()
SPRITE HIDE SAFE 3
SPRITE HIDE SAFE 2
SPRITE HIDE SAFE 1
paint 0
PRINT "end"; bad(); SPRITE(N)
