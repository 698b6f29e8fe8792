' a command word later in a statement is a name, as the firmware tokenises
' commands only at the start of a statement (CONST RETURN = 13 for a key code)
CONST RETURN = 13, LOOP = 2, NEXT = 3
GOSUB 10
PRINT RETURN + LOOP * NEXT
DO: k = k + 1: LOOP UNTIL k = NEXT
FOR i = 1 TO 2: PRINT i;: NEXT: PRINT
END
10 PRINT "sub": RETURN
