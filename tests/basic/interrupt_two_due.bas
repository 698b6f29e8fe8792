' Two interrupts due at one statement boundary: the firmware checks for
' interrupts after every statement, the IRETURN of the first routine too,
' so the second starts straight after the first returns and no statement
' of the program runs between them (both routines see the same count)
n = 0
INTERRUPT tc
SETTICK 10, ta, 1
SETTICK 10, tb, 2
DO
  n = n + 1 : n = n + 1 : n = n + 1 : n = n + 1 : n = n + 1 : n = n + 1
LOOP UNTIL got = 3 OR n > 100000
PRINT "got"; got
PRINT "b - a ="; b - a
PRINT "c - b ="; c - b
END
ta:
  a = n
  got = got + 1
  SETTICK 0, ta, 1
IRETURN
SUB tb
  b = n
  got = got + 1
  SETTICK 0, tb, 2
  ' a software interrupt made due inside a routine runs after it returns
  INTERRUPT
END SUB
SUB tc
  c = n
  got = got + 1
END SUB
