FOR i = 1 TO 9
  IF i MOD 3 = 0 THEN
    IF i MOD 2 = 0 THEN
      PRINT "six";
    ELSE
      PRINT i;
    END IF
  END IF
NEXT
PRINT
