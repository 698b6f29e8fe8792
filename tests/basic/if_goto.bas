IF 1 GOTO here
PRINT "no"
here: PRINT "yes"
IF 0 GOTO there : PRINT "skipped"
PRINT "after"
there:
