SUB r(n)
  LOCAL v
  v = n * 10
  IF n < 3 THEN r n + 1
  PRINT v;
END SUB
r 1
PRINT
