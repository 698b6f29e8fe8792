' ARRAY SLICE / INSERT (the manual's examples), SET and ADD on strings
OPTION BASE 1
DIM a(3, 4, 5), b(4)
FOR i = 1 TO 3 : FOR j = 1 TO 4 : FOR k = 1 TO 5
  a(i, j, k) = i * 100 + j * 10 + k
NEXT : NEXT : NEXT
ARRAY SLICE a(), 2, , 3, b()
MATH V_PRINT b()
DIM c%(4) = (1, 2, 3, 4)
ARRAY INSERT a(), 2, , 3, c%()
PRINT a(2, 1, 3); a(2, 2, 3); a(2, 4, 3); a(2, 1, 4)
DIM r$(2, 3) LENGTH 5, col$(3) LENGTH 5
ARRAY SET "x", r$()
ARRAY ADD r$(), "y", r$()
r$(1, 2) = "mid"
ARRAY SLICE r$(), 1, , col$()
PRINT col$(1); col$(2); col$(3)
col$(3) = "new"
ARRAY INSERT r$(), 2, , col$()
PRINT r$(2, 3); r$(2, 2)
ON ERROR SKIP
ARRAY SLICE a(), , , 3, b()
PRINT MM.ERRMSG$
ON ERROR SKIP
ARRAY SLICE a(), 2, 3, b()
PRINT MM.ERRMSG$
ON ERROR SKIP
ARRAY SLICE a(), , 1, 3, b()
PRINT MM.ERRMSG$
ON ERROR SKIP
ARRAY SLICE b(), , b()
PRINT MM.ERRMSG$
DIM w$(3) LENGTH 9
ON ERROR SKIP
ARRAY SLICE r$(), 1, , w$()
PRINT MM.ERRMSG$
ON ERROR SKIP
ARRAY FOO a()
PRINT MM.ERRMSG$
