FUNCTION d(n)
  IF n = 0 THEN d = 0 ELSE d = 1 + d(n - 1)
END FUNCTION
PRINT d(49)
