' INTERRUPT: a software interrupt (manual); runs at the next statement
' boundary, never nested, once however often it was set off meanwhile
INTERRUPT
PRINT "no routine yet"
INTERRUPT soft
PRINT "set"
INTERRUPT
PRINT "after trigger"
n = 0
INTERRUPT twice
INTERRUPT
x = 0
PRINT "done twice"; n
INTERRUPT lab
INTERRUPT
PRINT "x"
INTERRUPT 0
INTERRUPT
PRINT "off"
ON ERROR SKIP : INTERRUPT nowhere : PRINT MM.ERRMSG$
ON ERROR SKIP : INTERRUPT soft, 2 : PRINT MM.ERRMSG$
END
SUB soft
  PRINT "soft ran"
END SUB
SUB twice
  n = n + 1
  PRINT "twice"; n
  IF n = 1 THEN INTERRUPT : INTERRUPT
END SUB
lab:
  PRINT "label ran"
  IRETURN
