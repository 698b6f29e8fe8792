SUB s(n)
  IF n > 1 THEN EXIT SUB
  PRINT "small"
END SUB
FUNCTION f(n)
  f = 1
  IF n > 1 THEN EXIT FUNCTION
  f = 2
END FUNCTION
s 1: s 2
PRINT f(1); f(2)
