' SORT: numbers and strings, index array, flags (reverse, case, empties),
' start and count; stable for equal keys as the firmware's exchange sort
DIM a%(5) = (5, 3, 9, 1, 3, 7), ix%(5)
SORT a%(), ix%()
MATH V_PRINT a%()
MATH V_PRINT ix%()
DIM f(4) = (2.5, -1, 2.5, 0, 10), fi%(4)
SORT f(), fi%(), 1
MATH V_PRINT f()
MATH V_PRINT fi%()
DIM s$(5) = ("pear", "Apple", "fig", "", "apple", "Fig")
DIM t$(5), si%(5)
MATH SET "", t$()
ARRAY ADD s$(), "", t$()
SORT t$()
FOR i = 0 TO 5 : PRINT "[" + t$(i) + "]"; : NEXT : PRINT
ARRAY ADD s$(), "", t$()
SORT t$(), si%(), 2
FOR i = 0 TO 5 : PRINT "[" + t$(i) + "]"; : NEXT : PRINT
MATH V_PRINT si%()
ARRAY ADD s$(), "", t$()
SORT t$(), , 4
FOR i = 0 TO 5 : PRINT "[" + t$(i) + "]"; : NEXT : PRINT
ARRAY ADD s$(), "", t$()
SORT t$(), , 5
FOR i = 0 TO 5 : PRINT "[" + t$(i) + "]"; : NEXT : PRINT
DIM g%(7) = (8, 7, 6, 5, 4, 3, 2, 1)
SORT g%(), , , 2
MATH V_PRINT g%()
DIM h%(7) = (8, 7, 6, 5, 4, 3, 2, 1)
SORT h%(), , , 2, 3
MATH V_PRINT h%()
DIM k%(7) = (8, 7, 6, 5, 4, 3, 2, 1)
SORT k%(), , , , 4
MATH V_PRINT k%()
ON ERROR SKIP
SORT a%(), fi%()
PRINT MM.ERRMSG$
ON ERROR SKIP
SORT a%(), , 8
PRINT MM.ERRMSG$
ON ERROR SKIP
SORT x
PRINT MM.ERRMSG$
