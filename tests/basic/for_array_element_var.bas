DIM a(2)
FOR a(1) = 1 TO 3
  s = s + a(1)
NEXT a(1)
PRINT s; a(1)
