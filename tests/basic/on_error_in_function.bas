FUNCTION f(x)
  f = 1
  f = 10 / x
  f = f + 1
END FUNCTION
ON ERROR IGNORE
PRINT f(0); f(5)
