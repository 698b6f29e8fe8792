' A built-in function call (its "(" is part of its token) inside the
' brackets of a user FUNCTION, a SUB call, an array subscript, CHOICE, a
' NEXT variable and an extension function: the brackets must still pair up
' (found by the bad-input matrix: RAY(DIST EXP(1000)) said "Expression
' syntax").
FUNCTION f(x)
  f = x * 2
END FUNCTION
FUNCTION g(x, y)
  g = x + y
END FUNCTION
SUB s(x)
  PRINT "s"; x
END SUB
PRINT f(ABS(-2)); f(ABS(-2) + 1); g(ABS(-2), MAX(1, 5))
s(ABS(-3))
s ABS(-4)
DIM a(ABS(-3))
a(ABS(-1)) = 5
PRINT BOUND(a()); a(1)
PRINT CHOICE(0, ABS(-1), ABS(-2)); CHOICE(1, ABS(-1), ABS(-2))
FOR a(ABS(-2)) = 1 TO 2: NEXT a(ABS(-2))
PRINT a(2)
PRINT RGB(ABS(-1), INT(2.5), 3)
MODE 2
DIM INTEGER m%(3)
m%(2) = 7
RAY MAP 2, 2, m%()
PRINT RAY(CELL ABS(0), INT(1.2)); RAY(CELL 0, ABS(1))
