SUB r(n)
  IF n > 0 THEN r(n - 1)
END SUB
r(100)
FUNCTION f(x)
  f = f(x + 1)
END FUNCTION
PRINT f(1)
