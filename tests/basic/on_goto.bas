FOR n = 0 TO 4
  ON n GOTO a1, a2, a3
  PRINT "none"; n
  GOTO nxt
a1: PRINT "a1": GOTO nxt
a2: PRINT "a2": GOTO nxt
a3: PRINT "a3"
nxt:
NEXT
