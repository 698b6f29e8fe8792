' EXECUTE runs its text as a line of its own (the firmware tokenises it
' into a separate buffer): a loop or block statement searches that line
' for its other end and finds none, NEXT and LOOP match no loop (the
' firmware matches them by position), a return leaves the line (the
' firmware's watchdog then says "Command timeout")
SUB try(c$)
  ON ERROR SKIP
  EXECUTE c$
  IF MM.ERRNO THEN PRINT c$; ": "; MM.ERRMSG$ ELSE PRINT c$; ": ok"
END SUB
try "FOR i = 1 TO 3"
try "FOR i = 5 TO 3"
try "NEXT"
try "DO"
try "DO WHILE 0"
try "LOOP"
try "SELECT CASE 2"
try "CASE 1"
try "CASE ELSE"
try "END SELECT"
try "IF 1 THEN"
try "IF 0 THEN"
try "ELSE"
try "ELSEIF 1 THEN"
try "ENDIF"
try "SUB q"
try "FUNCTION f"
try "EXIT FOR"
try "EXIT DO"
try "CONTINUE DO"
try "IRETURN"
' the FOR sets its variable before the search fails, as on the firmware
ON ERROR SKIP
EXECUTE "FOR v = 7 TO 9"
PRINT "v ="; v
' a return from the main program: nothing to return to
ON ERROR SKIP
EXECUTE "RETURN"
PRINT MM.ERRMSG$
ON ERROR SKIP
EXECUTE "END SUB"
PRINT MM.ERRMSG$
' inside a routine a return leaves EXECUTE's line
try "END SUB"
try "EXIT SUB"
try "RETURN"
' inside a loop of the program: NEXT does not close it, EXIT DO leaves the line
FOR k = 1 TO 2
  ON ERROR SKIP
  EXECUTE "NEXT k"
  PRINT "k"; k; ": "; MM.ERRMSG$
NEXT k
n = 0
DO
  n = n + 1
  ON ERROR SKIP
  EXECUTE "EXIT DO"
  PRINT "n"; n; ": "; MM.ERRMSG$
LOOP UNTIL n >= 2
' the program's own blocks still work afterwards
SELECT CASE n
  CASE 2
    PRINT "case 2"
  CASE ELSE
    PRINT "else"
END SELECT
EXECUTE "IF n = 2 THEN PRINT " + CHR$(34) + "single-line IF" + CHR$(34)
' IRETURN in an interrupt leaves the line too
SETTICK 10, tick
PAUSE 30
EXECUTE "FOR v = 7 TO 9"
tick:
 ON ERROR SKIP
 EXECUTE "IRETURN"
 PRINT "tick: "; MM.ERRMSG$
 SETTICK 0, tick
IRETURN
