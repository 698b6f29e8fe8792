' ON KEY target runs its routine (SUB or label ending in IRETURN) while a
' key waits; ON KEY ascii, target takes that key out of the input stream
' and runs its own routine; 0 turns either off
ON KEY 27, esc
ON KEY lab
DO : PAUSE 5 : LOOP UNTIL cnt >= 2
ON KEY 0
PRINT "off"
PAUSE 500
a$ = INKEY$ : PRINT "left: "; a$
ON KEY 27, 0
PAUSE 500
PRINT ASC(INKEY$)
END
lab:
  k$ = INKEY$ : PRINT "lab "; k$ : cnt = cnt + 1
  IRETURN
SUB esc
  PRINT "esc"
END SUB
