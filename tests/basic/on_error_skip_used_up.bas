' ON ERROR SKIP 1 is used up by the called FUNCTION's first statement, so
' the calling statement's own error stops the program (the firmware's
' count runs the same way)
FUNCTION g(a)
  g = a
  PRINT "in g"
END FUNCTION
ON ERROR SKIP
y = g(2) + "a"
PRINT "not reached"
