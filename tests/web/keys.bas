' tests/web/keys.bas - the browser test sends ten keys; their INKEY$ codes
' are printed on one line, then KEYDOWN(1) must see "h" held, then "q" ends.
DIM s$, k$, n%
DO WHILE n% < 10
  k$ = INKEY$
  IF k$ <> "" THEN
    s$ = s$ + STR$(ASC(k$)) + " "
    n% = n% + 1
  ENDIF
LOOP
PRINT s$
DO WHILE KEYDOWN(1) <> ASC("h")
LOOP
PRINT "held"; KEYDOWN(1)
DO WHILE KEYDOWN(1) <> ASC("q")
LOOP
PRINT "done"
