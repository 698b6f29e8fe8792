' REDIM [PRESERVE]: new dimensions for an existing array; PRESERVE keeps
' the elements in storage order (first subscript fastest), so only the last
' dimension may change; without it every element is 0 / ""; LENGTH stays;
' a by-reference parameter of the array sees the new shape
DIM a(3) = (1, 2, 3, 4)
REDIM PRESERVE a(5)
PRINT a(0); a(3); a(5); BOUND(a())
REDIM a(2)
PRINT a(0); BOUND(a())
DIM q$(1) LENGTH 5
q$(0) = "ab" : q$(1) = "cd"
REDIM PRESERVE q$(2)
PRINT q$(1); "|"; q$(2); "|"
ON ERROR SKIP
q$(2) = "toolong"
PRINT MM.ERRMSG$
DIM m(2, 3)
m(1, 2) = 7
REDIM PRESERVE m(2, 4)
PRINT m(1, 2); BOUND(m(), 2)
ON ERROR SKIP
REDIM PRESERVE m(3, 4)
PRINT MM.ERRMSG$
SUB grow(b())
  REDIM a(10)
  PRINT BOUND(b()); b(0)
END SUB
a(0) = 9
grow a()
DIM c(1), d%(1)
REDIM c(4), d%(6)
PRINT BOUND(c()); BOUND(d%())
x = 1
ON ERROR SKIP
REDIM x(3)
PRINT MM.ERRMSG$
REDIM y(3)
