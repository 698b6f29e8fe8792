' the library in flash slot 3 is every program's: its code outside SUBs
' runs first, its SUBs, FUNCTIONs and CONSTs are the program's, and an
' error on its lines is reported as [LIBRARY]; LIBRARY itself is for the
' prompt only
PRINT TRUE; Twice(4)
Greet "B:"
ON ERROR SKIP
LIBRARY LIST
PRINT MM.ERRMSG$
ON ERROR SKIP
LIBRARY DELETE
PRINT MM.ERRMSG$
Boom
