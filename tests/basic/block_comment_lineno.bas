FOR i = 1 TO 2
/*
PRINT "no"
*/
PRINT i
NEXT
GOTO 20
PRINT "skipped"
20 /* the line number stays a GOTO target
PRINT "no"
*/ text after the end is a comment too
PRINT "ok"
