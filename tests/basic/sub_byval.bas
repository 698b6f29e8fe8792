SUB s(BYVAL x, y)
  x = 100: y = 200
END SUB
a = 1: b = 2
s a, b
PRINT a; b
