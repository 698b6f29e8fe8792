' OPTION BREAK n: the key that stops a run (manual: "OPTION BREAK 4 will set
' the break key to the CTRL-D key"); Ctrl-C is then an ordinary key 3, and
' 0 disables breaking. The key script types CTRL-C, a, CTRL-D, b.
PRINT MM.INFO(OPTION BREAK)
OPTION BREAK 0
PRINT MM.INFO(OPTION BREAK)
OPTION BREAK 4
PRINT MM.INFO(OPTION BREAK)
t = TIMER
DO
  k$ = INKEY$
  IF k$ <> "" THEN PRINT "key"; ASC(k$)
LOOP UNTIL TIMER - t > 2000
PRINT "not reached"
