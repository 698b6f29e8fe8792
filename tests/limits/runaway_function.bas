' A FUNCTION that recurses without end inside an expression: the same
' limit, no C stack overflow.
FUNCTION f(n)
  f = 1 + f(n + 1) * 2
END FUNCTION
PRINT f(1)
