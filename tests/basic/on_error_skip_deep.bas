' ON ERROR SKIP counts statements at every call level, as the firmware's
' statement loop does: an error in a called SUB's or FUNCTION's first
' statement is skipped there (the rest of the routine runs); with a count
' large enough an error of the calling statement after the call returned
' is skipped too
SUB deep
  x = 1 / 0
  PRINT "after"
END SUB
FUNCTION f(a)
  f = a / 0
END FUNCTION
FUNCTION g(a)
  g = a
  PRINT "in g"
END FUNCTION
ON ERROR SKIP
deep
PRINT "s1"; MM.ERRNO
ON ERROR SKIP
PRINT f(3); " printed"
ON ERROR SKIP 5
y = g(2) + "a"
PRINT "s2 "; MM.ERRMSG$
