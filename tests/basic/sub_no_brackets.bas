SUB hello name$
  PRINT "hello "; name$
END SUB
hello "x"
