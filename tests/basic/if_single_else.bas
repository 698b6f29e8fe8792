x = 1
IF x = 1 THEN PRINT "yes" ELSE PRINT "no"
IF x = 2 THEN PRINT "yes" ELSE PRINT "no"
