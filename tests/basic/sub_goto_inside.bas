SUB s
  GOTO lab
  PRINT "no"
lab:
  PRINT "yes"
END SUB
s
