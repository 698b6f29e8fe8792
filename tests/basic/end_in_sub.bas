SUB s
  PRINT "s"
  END
END SUB
s
PRINT "not"
