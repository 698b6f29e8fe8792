SUB s
  DO
    FOR i = 1 TO 3
      IF i = 2 THEN EXIT SUB
    NEXT
  LOOP
END SUB
FOR j = 1 TO 3
  s
NEXT
PRINT j; i
