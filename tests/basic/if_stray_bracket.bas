' the firmware cuts IF at THEN and lets an expression end at a ')': the rest
' up to THEN is not read (splib has IF LEN(a$(i%))) > n%) THEN)
IF LEN("ab")) > 5) THEN PRINT "yes"
IF 0) THEN PRINT "no" ELSE PRINT "else"
x = 0
IF x) THEN
 PRINT "a"
ELSEIF 1 + 1) = 7 THEN
 PRINT "b"
ENDIF
IF 1) GOTO 10
PRINT "skipped"
10 PRINT "end"
