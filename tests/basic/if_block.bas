FOR i = 1 TO 4
  IF i = 1 THEN
    PRINT "one"
  ELSEIF i = 2 THEN
    PRINT "two"
  ELSE IF i = 3 THEN
    PRINT "three"
  ELSE
    PRINT "other"
  END IF
NEXT
