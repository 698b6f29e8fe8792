FUNCTION fact(n)
  IF n <= 1 THEN
    fact = 1
  ELSE
    fact = n * fact(n - 1)
  ENDIF
END FUNCTION
PRINT fact(10)
FUNCTION fib%(n%)
  IF n% < 2 THEN fib% = n% ELSE fib% = fib%(n% - 1) + fib%(n% - 2)
END FUNCTION
PRINT fib%(15)
