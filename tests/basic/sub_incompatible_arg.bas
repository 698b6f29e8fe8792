FUNCTION f(a)
  f = a
END FUNCTION
PRINT f("x")
