FOR i = 1 TO 6
  SELECT CASE i
    CASE 1
      PRINT "one";
    CASE 2, 3
      PRINT "two-three";
    CASE 4 TO 5
      PRINT "four-five";
    CASE ELSE
      PRINT "else";
  END SELECT
  PRINT
NEXT
