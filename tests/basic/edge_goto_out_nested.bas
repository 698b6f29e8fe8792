DO
  DO
    FOR i = 1 TO 5
      IF i = 3 THEN GOTO Done
    NEXT i
  LOOP
LOOP
Done:
PRINT "done"; i
DO
  k = k + 1
  IF k = 2 THEN EXIT DO
LOOP
PRINT k
