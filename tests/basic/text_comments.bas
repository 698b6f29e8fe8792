' a comment line
PRINT "a" ' trailing comment : PRINT "no"
REM PRINT "no"
PRINT "b": REM PRINT "no"
x = 1 : ' comment after colon
PRINT x
