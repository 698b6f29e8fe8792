FUNCTION f(n)
  IF n = 0 THEN f = 0 ELSE f = ((((((((((((((((((f(n - 1))))))))))))))))))) + 1
END FUNCTION
PRINT f(10)
PRINT f(45)
