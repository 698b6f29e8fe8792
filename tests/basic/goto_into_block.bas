GOTO inside
IF 0 THEN
inside:
  PRINT "inside"
ENDIF
PRINT "after"
