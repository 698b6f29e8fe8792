SUB s
  GOSUB inner
  PRINT "s done"
  EXIT SUB
inner:
  PRINT "inner"
  RETURN
END SUB
s
