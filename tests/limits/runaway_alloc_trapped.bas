' Arrays up to the 256 MB the variables may hold; a DIM past it is refused
' and leaves no name behind; ERASE gives the memory back, so the same DIM
' then works. String arrays count too.
DIM a(8000000), b(8000000), c(8000000), d(8000000)
ON ERROR SKIP
DIM e(8000000)
PRINT "refused: "; MM.ERRMSG$
ON ERROR SKIP
e(1) = 1
PRINT "e: "; MM.ERRMSG$
ERASE a
DIM e(8000000)
e(8000000) = 7
PRINT "after ERASE:"; e(8000000)
ERASE b, c, d, e
DIM s1$(999999)
ON ERROR SKIP
DIM s2$(999999)
PRINT "strings: "; MM.ERRMSG$
DIM s3$(10) LENGTH 10
s3$(10) = "ok"
PRINT s3$(10)
