SUB counter
  STATIC n = 10
  n = n + 1
  PRINT n;
END SUB
counter
counter
counter
PRINT
