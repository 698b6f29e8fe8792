DIM seq$, c$
DIM INTEGER i%, n%
seq$ = "W22P3D16"
i% = 1
DO WHILE i% <= LEN(seq$)
  c$ = MID$(seq$, i%, 1): i% = i% + 1
  n% = 0
  DO WHILE i% <= LEN(seq$) AND MID$(seq$, i%, 1) >= "0" AND MID$(seq$, i%, 1) <= "9"
    n% = n% * 10 + VAL(MID$(seq$, i%, 1)): i% = i% + 1
  LOOP
  SELECT CASE c$
    CASE "W": PRINT "walk"; n%
    CASE "D": PRINT "turn"; n%
    CASE ELSE: PRINT c$; n%
  END SELECT
LOOP
