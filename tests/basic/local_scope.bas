x = 1
SUB s
  LOCAL x
  x = 5
  PRINT x;
END SUB
s
PRINT x
