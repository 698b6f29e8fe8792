PRINT "a"
SUB x
  PRINT "never by falling"
END SUB
PRINT "b"
x
