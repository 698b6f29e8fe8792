' An interrupt target may be written as a call with empty brackets:
' `ON KEY 27, esc()` names the SUB esc, as the firmware looks the name up
' and ignores what follows it (splib builds this text for EXECUTE)
ON KEY 27, esc()
PAUSE 200
cb$ = "esc2"
EXECUTE "ON KEY 27, " + cb$ + "()"
PAUSE 200
PRINT n
END
SUB esc
  PRINT "esc" : n = n + 1
END SUB
SUB esc2
  PRINT "esc2" : n = n + 10
END SUB
