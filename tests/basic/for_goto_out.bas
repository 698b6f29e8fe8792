start:
n = n + 1
DO
  FOR i = 1 TO 10
    FOR j = 1 TO 10
      IF j = 2 THEN GOTO done
    NEXT j
  NEXT i
LOOP
done:
IF n < 30 THEN GOTO start
PRINT n; i; j
