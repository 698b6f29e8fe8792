GOTO skip
PRINT "not here"
skip: PRINT "here"
Done:
PRINT "end"
