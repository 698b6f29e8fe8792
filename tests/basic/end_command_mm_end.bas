' with a SUB MM.END, END cmd$ is ignored (the manual's note)
SUB MM.END
  PRINT "mm.end"
END SUB
END "PRINT 1"
