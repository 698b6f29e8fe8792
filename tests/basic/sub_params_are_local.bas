x = 1
SUB s(x)
  x = 50
END SUB
s 2
PRINT x
