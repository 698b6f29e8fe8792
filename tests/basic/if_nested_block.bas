a = 1: b = 0
IF a THEN
  IF b THEN
    PRINT "ab"
  ELSE
    PRINT "a only"
  ENDIF
  PRINT "in a"
ELSE
  PRINT "not a"
ENDIF
IF b THEN
  IF a THEN
    PRINT "x"
  ENDIF
ELSEIF a THEN
  PRINT "elseif"
ENDIF
